// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Smoothing of a feature region's boundary in R^6 (Lai et al. 2007, section
// III-C; SPEC 4.5).  Each boundary loop, a closed polygon P_i = (x_i, W n_i)
// of the image manifold, descends the discrete tension-spline energy
//
//   E(P) = sum_i |P_{i+1} - 2 P_i + P_{i-1}|^2          (bending)
//        + tension  * sum_i |P_{i+1} - P_i|^2           (tension)
//        + fidelity * sum_i |P_i - P_i^0|^2             (stays near the input)
//
// by projected gradient steps: P <- proj(P - t grad E), the projection puts
// x on the surface (closest point of the faces near the region, CGAL's AABB
// tree) and n at the normal interpolated there, and t halves until Armijo's
// condition E(P(t)) <= E(P) + sigma grad E . (P(t) - P) holds.  Every term
// is a squared length, so the result does not depend on the model's scale.
//
// Snapping: every smoothed point goes to the nearest (in R^6) corner of the
// face it lies on, consecutive corners are joined by shortest fs edge paths
// inside the band around the region, and these edges cut the band into
// pieces; a piece belongs to the smoothed region when most of its area
// belonged to the region.  The result is again a set of faces bounded by
// mesh edges.

#ifndef REEB_SKELETON_FEATURES_INTERNAL_BOUNDARY_SMOOTHING_H
#define REEB_SKELETON_FEATURES_INTERNAL_BOUNDARY_SMOOTHING_H

#include <Reeb_skeleton/Features/internal/canonical_order.h>
#include <Reeb_skeleton/Features/internal/face_sets.h>
#include <Reeb_skeleton/Features/internal/fs_embedding.h>
#include <Reeb_skeleton/Features/internal/region_shape.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <queue>
#include <set>
#include <utility>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// The weights of the tension-spline energy and the descent.
struct Boundary_smoothing_weights
{
  unsigned iterations = 10;  ///< projected gradient steps (0: no smoothing)
  double tension = 0.5;      ///< weight of the first differences
  double fidelity = 0.1;     ///< weight of the distance to the input polygon
  unsigned band_rings = 3;   ///< rings of faces around the region a loop may move into
};

/// A point of R^6 as (x, W n).
typedef std::array<double, 6> Vec6;

inline Vec6 operator-(const Vec6& a, const Vec6& b)
{
  Vec6 c;
  for(int k = 0; k < 6; ++k) c[k] = a[k] - b[k];
  return c;
}
inline double dot6(const Vec6& a, const Vec6& b)
{
  double s = 0.;
  for(int k = 0; k < 6; ++k) s += a[k] * b[k];
  return s;
}

/// The tension-spline energy of a closed polygon and its gradient.
inline double spline_energy(const std::vector<Vec6>& p, const std::vector<Vec6>& p0,
                            const Boundary_smoothing_weights& w, std::vector<Vec6>* gradient = nullptr)
{
  const std::size_t n = p.size();
  if(gradient) gradient->assign(n, Vec6{});
  double e = 0.;
  for(std::size_t i = 0; i < n; ++i) {
    const Vec6 &a = p[(i + n - 1) % n], &b = p[i], &c = p[(i + 1) % n];
    Vec6 bend, d, f;
    for(int k = 0; k < 6; ++k) bend[k] = c[k] - 2. * b[k] + a[k], d[k] = c[k] - b[k], f[k] = b[k] - p0[i][k];
    e += dot6(bend, bend) + w.tension * dot6(d, d) + w.fidelity * dot6(f, f);
    if(gradient)
      for(int k = 0; k < 6; ++k) {
        (*gradient)[(i + n - 1) % n][k] += 2. * bend[k];
        (*gradient)[i][k] += -4. * bend[k] - 2. * w.tension * d[k] + 2. * w.fidelity * f[k];
        (*gradient)[(i + 1) % n][k] += 2. * bend[k] + 2. * w.tension * d[k];
      }
  }
  return e;
}

/// Smooths the boundary of the region `in` (faces of `t`) and snaps it back
/// to mesh edges; returns the smoothed region's face set (faces outside the
/// band keep their value, i.e. 0).  `blocked` faces (other regions) never
/// join.  Loops shorter than 4 vertices are left as they are.
class Boundary_smoother
{
public:
  typedef Mesh_arrays::index index;

  Boundary_smoother(const Mesh_arrays& a, const Triangle_arrays& t, const Canonical_order& rank,
                    const Fs_embedding& e, const Boundary_smoothing_weights& w)
    : a_(a), t_(t), rank_(rank), e_(e), w_(w)
  {}

  Face_set operator()(const std::vector<index>& faces, const Face_set& blocked) const
  {
    const index nf = t_.number_of_faces();
    Face_set in(nf, 0);
    for(index f : faces) in[f] = 1;
    if(w_.iterations == 0 || faces.empty()) return in;
    // The band: the region dilated, without other regions' faces.
    Face_set band = in;
    dilate(t_, band, w_.band_rings);
    std::vector<index> band_faces;
    for(index f = 0; f < nf; ++f) {
      if(band[f] && blocked[f] && !in[f]) band[f] = 0;
      if(band[f]) band_faces.push_back(f);
    }
    Locator locate(a_, t_, band_faces);

    std::set<std::pair<index, index> > cut; // snapped boundary edges (u < v)
    const auto loops = boundary_loops(t_, rank_, faces, in);
    for(const auto& loop : loops) {
      if(loop.size() < 4) {
        for(std::size_t i = 0; i < loop.size(); ++i) add_cut(cut, loop[i], loop[(i + 1) % loop.size()]);
        continue;
      }
      const std::vector<index> snapped = smooth_and_snap(loop, locate);
      for(std::size_t i = 0; i < snapped.size(); ++i)
        connect(snapped[i], snapped[(i + 1) % snapped.size()], band, cut);
    }
    // The band cut along the snapped loops: pieces voted in by their area.
    Face_set out(nf, 0);
    std::vector<index> piece(nf, -1), stack;
    for(index f0 : band_faces) {
      if(piece[f0] != -1) continue;
      std::vector<index> members;
      double inside = 0., total = 0.;
      piece[f0] = f0, stack.assign(1, f0);
      while(!stack.empty()) {
        const index f = stack.back();
        stack.pop_back();
        members.push_back(f);
        const double area = rank_.area(a_, f);
        total += area, inside += in[f] ? area : 0.;
        for(int k = 0; k < 3; ++k) {
          const index g = t_.neighbour[f][k];
          if(g < 0 || !band[g] || piece[g] != -1) continue;
          const index u = t_.vertex[f][k], v = t_.vertex[f][(k + 1) % 3];
          if(cut.count({std::min(u, v), std::max(u, v)})) continue;
          piece[g] = f0, stack.push_back(g);
        }
      }
      if(2. * inside > total)
        for(index f : members) out[f] = 1;
    }
    return out;
  }

private:
  typedef CGAL::Simple_cartesian<double> K;
  typedef std::vector<K::Triangle_3>::const_iterator Triangle_iterator;
  typedef CGAL::AABB_triangle_primitive<K, Triangle_iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;

  /// Closest points on the band's faces.
  struct Locator
  {
    std::vector<index> face;
    std::vector<K::Triangle_3> triangle;
    Tree tree;
    Locator(const Mesh_arrays& a, const Triangle_arrays& t, const std::vector<index>& faces) : face(faces)
    {
      auto point = [&](index v) { return K::Point_3(a.point[v][0], a.point[v][1], a.point[v][2]); };
      for(index f : faces) triangle.emplace_back(point(t.vertex[f][0]), point(t.vertex[f][1]), point(t.vertex[f][2]));
      tree.insert(triangle.begin(), triangle.end());
      tree.accelerate_distance_queries();
    }
    /// The closest point to `x` and the face it lies on.
    std::pair<Vec3, index> operator()(const Vec3& x) const
    {
      const auto r = tree.closest_point_and_primitive(K::Point_3(x[0], x[1], x[2]));
      return {Vec3{{r.first.x(), r.first.y(), r.first.z()}}, face[std::size_t(r.second - triangle.begin())]};
    }
  };

  Vec6 lift(index v) const { return lift(a_.point[v], e_.normal[v]); }
  Vec6 lift(const Vec3& x, const Vec3& n) const
  {
    const double W = e_.normal_weight();
    return Vec6{{x[0], x[1], x[2], W * n[0], W * n[1], W * n[2]}};
  }

  /// The point of the surface nearest to the R^3 part of `p`, with the
  /// normal interpolated there (barycentric); `face` receives its face.
  Vec6 project(const Vec6& p, const Locator& locate, index& face) const
  {
    const auto hit = locate(Vec3{{p[0], p[1], p[2]}});
    face = hit.second;
    const auto& fv = t_.vertex[face];
    const Vec3 &A = a_.point[fv[0]], &B = a_.point[fv[1]], &C = a_.point[fv[2]];
    const double total = norm(cross(B - A, C - A));
    Vec3 n{{0., 0., 0.}};
    if(total > 0.) {
      const double wa = norm(cross(B - hit.first, C - hit.first)) / total;
      const double wb = norm(cross(C - hit.first, A - hit.first)) / total;
      const double wc = (std::max)(0., 1. - wa - wb);
      n = wa * e_.normal[fv[0]] + wb * e_.normal[fv[1]] + wc * e_.normal[fv[2]];
    } else {
      n = e_.normal[fv[0]];
    }
    const double l = norm(n);
    return lift(hit.first, l > 0. ? (1. / l) * n : e_.normal[fv[0]]);
  }

  std::vector<index> smooth_and_snap(const std::vector<index>& loop, const Locator& locate) const
  {
    const std::size_t n = loop.size();
    std::vector<Vec6> p0(n), p(n), g, trial(n);
    std::vector<index> face(n, -1), trial_face(n, -1);
    for(std::size_t i = 0; i < n; ++i) p0[i] = p[i] = lift(loop[i]);
    // A step below 2 / L (L = 32 + 8 tension + 2 fidelity bounds the
    // Hessian's largest eigenvalue) decreases E before the projection.
    const double t_safe = 2. / (32. + 8. * w_.tension + 2. * w_.fidelity);
    const double sigma = 1e-4;
    double energy = spline_energy(p, p0, w_, &g);
    for(unsigned it = 0; it < w_.iterations; ++it) {
      double t = 4. * t_safe;
      bool accepted = false;
      for(int halving = 0; halving < 12 && !accepted; ++halving, t *= 0.5) {
        double decrease = 0.;
        for(std::size_t i = 0; i < n; ++i) {
          Vec6 q;
          for(int k = 0; k < 6; ++k) q[k] = p[i][k] - t * g[i][k];
          trial[i] = project(q, locate, trial_face[i]);
          decrease += dot6(g[i], trial[i] - p[i]);
        }
        const double e = spline_energy(trial, p0, w_);
        if(e <= energy + sigma * decrease) {
          p.swap(trial), face.swap(trial_face), energy = spline_energy(p, p0, w_, &g), accepted = true;
        }
      }
      if(!accepted) break; // a stationary point of the projected problem
    }
    // Snap: the nearest corner (R^6) of each point's face; consecutive repeats dropped.
    std::vector<index> snapped;
    for(std::size_t i = 0; i < n; ++i) {
      index best = loop[i];
      if(face[i] >= 0) {
        double best_d = infinity();
        for(index v : rank_.corners[face[i]]) { // rank order: equal distances do not follow the numbering
          const Vec6 d = lift(v) - p[i];
          if(dot6(d, d) < best_d) best_d = dot6(d, d), best = v;
        }
      }
      if(snapped.empty() || snapped.back() != best) snapped.push_back(best);
    }
    while(snapped.size() > 1 && snapped.front() == snapped.back()) snapped.pop_back();
    return snapped;
  }

  static void add_cut(std::set<std::pair<index, index> >& cut, index u, index v)
  {
    if(u != v) cut.insert({std::min(u, v), std::max(u, v)});
  }

  /// Adds the shortest fs edge path from `u` to `v` over the band's vertices to `cut`.
  void connect(index u, index v, const Face_set& band, std::set<std::pair<index, index> >& cut) const
  {
    if(u == v) return;
    std::map<index, double> dist;
    std::map<index, index> parent;
    typedef std::pair<double, index> Entry; // (distance, vertex rank)
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > heap;
    std::vector<index> by_rank_local;
    auto in_band = [&](index x) {
      for(index j = t_.face_begin[x]; j < t_.face_begin[x + 1]; ++j)
        if(band[t_.faces_around[j]]) return true;
      return false;
    };
    std::map<index, index> of_rank;
    dist[u] = 0., heap.emplace(0., rank_.vertex_rank[u]), of_rank[rank_.vertex_rank[u]] = u;
    while(!heap.empty()) {
      const Entry top = heap.top();
      heap.pop();
      const index x = of_rank[top.second];
      if(top.first > dist[x]) continue;
      if(x == v) break;
      for(index j = t_.face_begin[x]; j < t_.face_begin[x + 1]; ++j) {
        const index f = t_.faces_around[j];
        if(!band[f]) continue;
        for(index y : t_.after(f, x)) {
          if(!in_band(y)) continue;
          const double d = top.first + e_.length(a_.point, x, y);
          auto it = dist.find(y);
          if(it == dist.end() || d < it->second) {
            dist[y] = d, parent[y] = x, of_rank[rank_.vertex_rank[y]] = y;
            heap.emplace(d, rank_.vertex_rank[y]);
          }
        }
      }
    }
    if(!parent.count(v)) return; // not connected inside the band: leave the gap
    for(index x = v; x != u; x = parent[x]) add_cut(cut, x, parent[x]);
  }

  const Mesh_arrays& a_;
  const Triangle_arrays& t_;
  const Canonical_order& rank_;
  const Fs_embedding& e_;
  Boundary_smoothing_weights w_;
};

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_FEATURES_INTERNAL_BOUNDARY_SMOOTHING_H
