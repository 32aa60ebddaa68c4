// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fast marching on the triangles of the image manifold (SPEC 4.1).
//
// Why not edge Dijkstra: distances along edge paths overestimate geodesic
// distance by up to ~15 % and depend on the triangulation's directions; a
// geodesic disk grown by edges is a polygon (a hexagon on a regular grid,
// compactness 0.072 instead of 1/(4 pi) = 0.080), which is exactly what the
// integral invariants measure.  Each triangle of the mesh maps to a flat
// triangle of R^6 with the fs lengths of its edges, so the update is planar:
// unfold the triangle (A, B, C) in the plane, place the virtual point source
// S at distances d_A, d_B from A, B on the far side of AB, and take |SC| when
// the segment SC crosses AB (exact for a point source on a planar region);
// otherwise the better of the two edge paths.  Accepted vertices only feed
// updates, as in Dijkstra.  Why not CGAL's `Surface_mesh_shortest_path`: it
// is exact in R^3 only (no metric of our own) and O(n^2) in the worst case.

#ifndef REEB_SKELETON_FEATURES_INTERNAL_FS_FAST_MARCHING_H
#define REEB_SKELETON_FEATURES_INTERNAL_FS_FAST_MARCHING_H

#include <Reeb_skeleton/Features/internal/fs_embedding.h>
#include <Reeb_skeleton/internal/Graph_distances.h>
#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/internal/Triangle_arrays.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// fs length of every edge (by edge id, halfedge >> 1); 0 for the spokes of
/// the virtual vertices, which no fs computation crosses.
inline std::vector<double> fs_edge_lengths(const Mesh_arrays& a, const Fs_embedding& e)
{
  std::vector<double> l(a.number_of_halfedges() / 2, 0.);
  for(Mesh_arrays::index h = 0; h < a.number_of_halfedges(); h += 2) {
    const Mesh_arrays::index u = a.target[h], v = a.target[h + 1];
    if(!a.is_virtual(u) && !a.is_virtual(v)) l[h >> 1] = e.length(a.point, u, v);
  }
  return l;
}

/// Distance at C of a point source seen at distances dA, dB from A, B, in
/// the planar triangle with |AB| = c, |AC| = b, |BC| = a; the better edge
/// path if the straight line from the source to C misses the segment AB.
inline double unfolded_update(double dA, double dB, double a, double b, double c)
{
  const double edge_paths = (std::min)(dA + b, dB + a);
  if(!(c > 0.)) return edge_paths;
  const double sx = (dA * dA - dB * dB + c * c) / (2. * c);
  const double sy2 = dA * dA - sx * sx;
  const double cx = (b * b - a * a + c * c) / (2. * c);
  const double cy2 = b * b - cx * cx;
  if(sy2 < 0. || cy2 <= 0.) return edge_paths; // |dA - dB| > c: no source fits
  const double sy = -std::sqrt(sy2), cy = std::sqrt(cy2);
  const double t = -sy / (cy - sy);           // where SC meets the line AB
  const double x = sx + t * (cx - sx);
  if(x < 0. || x > c) return edge_paths;
  const double dx = cx - sx, dy = cy - sy;
  return (std::min)(edge_paths, std::sqrt(dx * dx + dy * dy));
}

/// The faces around every vertex u as (p, q, |up|, |uq|, |pq|) in rotation
/// order, contiguous: the marching loop reads nothing else (a third faster
/// than going through `Triangle_arrays` and the edge lengths).
struct Fs_fans
{
  typedef Mesh_arrays::index index;
  struct Corner
  {
    index p, q;
    double up, uq, pq;
  };
  std::vector<index> begin; ///< CSR offsets, per real vertex + 1
  std::vector<Corner> corner;

  Fs_fans(const Triangle_arrays& t, const std::vector<double>& edge_length)
    : begin(t.face_begin)
  {
    corner.reserve(t.faces_around.size());
    for(index u = 0; u < t.number_of_vertices; ++u)
      for(index j = t.face_begin[u]; j < t.face_begin[u + 1]; ++j) {
        const index f = t.faces_around[j];
        const int c = t.corner(f, u);
        corner.push_back({t.vertex[f][(c + 1) % 3], t.vertex[f][(c + 2) % 3], edge_length[t.edge[f][c]],
                          edge_length[t.edge[f][(c + 2) % 3]], edge_length[t.edge[f][(c + 1) % 3]]});
      }
  }
};

/// The trial values of a front, popped least first by (value, vertex).
/// While it holds few entries (the front of a small disk) it is an array
/// kept sorted: a new value is about the largest (the front grows outwards),
/// so a push moves a few entries and a pop is a step, where a binary heap
/// pays a mispredicted branch at each of its levels.  Past `small_front`
/// live entries (a march over a whole mesh) it turns into a binary heap
/// for the rest of the run.  The order is total, so both pop the same
/// sequence and the marcher's values do not depend on the switch.
class Front_queue
{
public:
  typedef std::pair<double, Mesh_arrays::index> Entry;
  static constexpr std::size_t small_front = 64;

  bool empty() const { return head_ == q_.size(); }
  void clear() { q_.clear(), head_ = 0, heap_ = false; }

  void push(const Entry& e)
  {
    if(!heap_ && q_.size() - head_ >= small_front) {
      q_.erase(q_.begin(), q_.begin() + std::ptrdiff_t(head_)); // sorted, so already a heap
      head_ = 0, heap_ = true;
    }
    q_.push_back(e);
    if(heap_) {
      std::push_heap(q_.begin(), q_.end(), std::greater<Entry>());
      return;
    }
    std::size_t i = q_.size() - 1;
    for(; i > head_ && e < q_[i - 1]; --i) q_[i] = q_[i - 1];
    q_[i] = e;
  }

  Entry pop()
  {
    if(!heap_) return q_[head_++];
    std::pop_heap(q_.begin(), q_.end(), std::greater<Entry>());
    const Entry e = q_.back();
    q_.pop_back();
    return e;
  }

private:
  std::vector<Entry> q_; // sorted from head_ on, or a heap from 0
  std::size_t head_ = 0;
  bool heap_ = false;
};

/// Reusable fast-marching front on the real triangles of a mesh.  `run`
/// grows from sources up to a radius; the vertices it touched keep their
/// values (accepted: <= radius; trial: > radius, an upper bound from
/// accepted neighbours) until the next `run` or `reset`.
class Fs_marcher
{
public:
  typedef Mesh_arrays::index index;

  explicit Fs_marcher(const Fs_fans& fans)
    : fans_(fans), d_(fans.begin.size() - 1, infinity()), state_(fans.begin.size() - 1, 0)
  {}

  template <class SourceRange>
  void run(const SourceRange& sources, double radius)
  {
    reset();
    // Raw pointers in locals: a store through `signed char` may alias
    // anything, so the vectors' data pointers would be reloaded after each.
    double* const d = d_.data();
    signed char* const state = state_.data();
    const Fs_fans::Corner* const corner = fans_.corner.data();
    const index* const begin = fans_.begin.data();
    // A value above the radius is never accepted: it is all a caller reads,
    // and it gets no queue entry.
    auto relax = [&](index v, double value) {
      if(state[v] == 2 || !(value < d[v])) return;
      if(state[v] == 0) touched_.push_back(v), state[v] = 1;
      d[v] = value;
      if(value > radius) return;
      front_.push(Entry(value, v));
    };
    for(index s : sources) relax(s, 0.);
    while(!front_.empty()) {
      const Entry top = front_.pop();
      const index u = top.second;
      if(state[u] == 2 || top.first > d[u]) continue; // stale
      state[u] = 2;
      accepted_.push_back(u);
      const double du = d[u];
      // An accepted neighbour keeps its value: test that before the
      // unfolding (half of the updates inside a disk, most of the march's cost).
      for(const Fs_fans::Corner *c = corner + begin[u], *end = corner + begin[u + 1]; c != end; ++c) {
        const bool p_done = state[c->p] == 2, q_done = state[c->q] == 2;
        if(!p_done) relax(c->p, q_done ? unfolded_update(du, d[c->q], c->pq, c->up, c->uq) : du + c->up);
        if(!q_done) relax(c->q, p_done ? unfolded_update(du, d[c->p], c->pq, c->uq, c->up) : du + c->uq);
      }
    }
    front_.clear();
  }

  void run(index source, double radius)
  {
    const index s[1] = {source};
    run(s, radius);
  }

  /// Restores +infinity on every touched vertex.
  void reset()
  {
    for(index v : touched_) d_[v] = infinity(), state_[v] = 0;
    touched_.clear();
    accepted_.clear();
  }

  const std::vector<double>& distance() const { return d_; }
  const std::vector<index>& touched() const { return touched_; }
  /// The accepted vertices in the order of acceptance.  Their values need
  /// not increase along it: an update across an obtuse triangle can give a
  /// vertex less than the one it came from (fast marching's known
  /// non-causality), so a run to a larger radius can put vertices below a
  /// smaller one that a run to the smaller radius would not.
  const std::vector<index>& acceptance_order() const { return accepted_; }
  bool accepted(index v) const { return state_[v] == 2; }

private:
  typedef Front_queue::Entry Entry;

  const Fs_fans& fans_;
  std::vector<double> d_;
  std::vector<signed char> state_;
  std::vector<index> touched_, accepted_;
  Front_queue front_; // cleared without freeing
};

/// A sample of the vertices at spacing `spacing` in the fs metric (the
/// centres of the integral invariants at a radius large against the edges,
/// `invariant_sampling`).  Greedy Poisson-disk sampling in `order` (a
/// numbering fixed by the geometry, so that re-ordering the input picks the
/// same centres): a vertex not closer than `spacing` to a centre chosen so
/// far becomes one, so every vertex lies within `spacing` of a centre and
/// centres are at least `spacing` apart.  Costs one run per centre, to
/// `radius` (at least `spacing`), after which `on_centre(v)` may read the
/// marcher: a caller that needs a larger run about each centre gets it
/// from the same march.  The cover is read from the vertices accepted
/// before the front first passes `spacing`: exactly those, with the same
/// values, of a run to `spacing` (later ones may still fall below it,
/// `Fs_marcher::acceptance_order`), so the centres do not depend on `radius`.
template <class OnCentre>
std::vector<Mesh_arrays::index> poisson_sample(Fs_marcher& marcher, const std::vector<Mesh_arrays::index>& order,
                                               double spacing, double radius, OnCentre on_centre)
{
  typedef Mesh_arrays::index index;
  std::vector<double> cover(order.size(), infinity());
  std::vector<index> centre;
  for(index v : order) {
    if(cover[v] < spacing) continue;
    centre.push_back(v);
    marcher.run(v, (std::max)(radius, spacing));
    const std::vector<double>& d = marcher.distance();
    for(index u : marcher.acceptance_order()) {
      if(d[u] > spacing) break;
      cover[u] = (std::min)(cover[u], d[u]);
    }
    on_centre(v);
  }
  return centre;
}

inline std::vector<Mesh_arrays::index> poisson_sample(Fs_marcher& marcher, const std::vector<Mesh_arrays::index>& order,
                                                      double spacing)
{
  return poisson_sample(marcher, order, spacing, spacing, [](Mesh_arrays::index) {});
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_FEATURES_INTERNAL_FS_FAST_MARCHING_H
