// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The boundary refinement of the kinematic Reeb graph (SPEC 3.6), on index
// arrays: every boundary between two regions is moved to the level mu' near
// it whose level curve passes through the deepest concavity, i.e. which
// minimises
//
//   E(mu') = min_t (K_min o c_{mu'} * G_sigma)(t),
//
// the minimum principal curvature along the curve c_{mu'}, parameterised by
// normalised arc length and smoothed by a Gaussian of width sigma.
//
// A boundary moves only within its two regions, and only to levels where
// the band it sweeps is a collar of the boundary: the band touches no third
// region, the new boundary has as many curves as the old one and the region
// it shrinks stays connected.  So the graph does not change; only which
// vertices its two nodes own.

#ifndef REEB_SKELETON_REFINEMENT_INTERNAL_CONCAVE_BOUNDARIES_H
#define REEB_SKELETON_REFINEMENT_INTERNAL_CONCAVE_BOUNDARIES_H

#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/Refinement/Concave_boundary_options.h>
#include <Reeb_skeleton/Sweep/Region_graph.h>
#include <Reeb_skeleton/internal/Triangle_arrays.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// What happened to one boundary (a pair of adjacent regions).
struct Boundary_move
{
  Mesh_arrays::index lower = -1, upper = -1; ///< nodes, by function value
  double level = 0.;                        ///< the original level (between the two regions)
  double new_level = 0.;                    ///< the level chosen
  double energy = 0.;                       ///< E at the chosen level
  double original_energy = 0.;              ///< E at the original level
  std::size_t moved = 0;                    ///< vertices that changed node
  int step = 0;                             ///< candidate chosen: +l into the upper region, -l into the lower one
};

class Concave_boundaries
{
public:
  typedef Mesh_arrays::index index;

  /// `kmin(v)`: K_min at vertex v, asked for only at the ends of the edges
  /// the candidate curves cross (so it may be computed on demand).
  Concave_boundaries(const Mesh_arrays& a, const std::vector<double>& f, std::function<double(index)> kmin,
                     const Concave_boundary_options& opt)
    : a_(a), f_(f), k_(std::move(kmin)), opt_(opt), mark_(a.number_of_real_vertices, 0)
  {}

  /// Moves every boundary of `g` in turn (pairs of adjacent nodes, in order
  /// of their first arc) and updates the owners, the nodes' vertices and
  /// ranges and the drawing.  `forced(lower, upper, step)`, if given and
  /// true for a boundary, imposes its candidate `step` instead of the
  /// deepest concavity (the closest valid one towards the boundary if that
  /// one is not a collar): how a mesh sequence moves every frame's boundary
  /// where the sequence-wide one moved.
  ///
  /// `cost(lower, upper, band, up)`, if given, replaces the imposed step of a
  /// forced boundary: every valid candidate on either side is tried and the
  /// one of least cost kept (no move costs 0; ties: the nearer candidate,
  /// upwards first).  `band` is the set of vertices that would change node,
  /// to `lower` if `up`, else to `upper`.  A sequence uses it to move each
  /// frame's boundary to where the sequence-wide one went, vertex for vertex.
  std::vector<Boundary_move> run(Region_graph& g, std::function<bool(index, index, int&)> forced = {},
                                 std::function<long(index, index, const std::vector<index>&, bool)> cost = {})
  {
    forced_ = std::move(forced);
    cost_ = std::move(cost);
    std::vector<Boundary_move> moves;
    std::vector<std::pair<index, index> > pairs;
    for(const auto& e : g.arcs) {
      if(e.first == e.second) continue;
      const std::pair<index, index> p((std::min)(e.first, e.second), (std::max)(e.first, e.second));
      if(std::find(pairs.begin(), pairs.end(), p) == pairs.end()) pairs.push_back(p);
    }
    for(const auto& p : pairs) {
      Boundary_move m;
      if(move(g, p.first, p.second, m)) moves.push_back(m);
    }
    refresh(g);
    return moves;
  }

private:
  // The vertices of `from` with a neighbour in `to`.
  std::vector<index> interface(const Region_graph& g, index from, index to) const
  {
    std::vector<index> out;
    for(index v : g.nodes[from].vertices)
      for(const index* h = a_.out_halfedges_begin(v); h != a_.out_halfedges_end(v); ++h) {
        const index u = a_.target[*h];
        if(!a_.is_virtual(u) && g.owner[u] == to) { out.push_back(v); break; }
      }
    return out;
  }

  // The band: vertices of `region` on the near side of `level` (below it if
  // `below`), connected within that set to `seeds`.  Empty if it is not a
  // collar: it reaches a third region, or leaves `region` disconnected.
  bool band(const Region_graph& g, index region, index other, const std::vector<index>& seeds, double level,
            bool below, std::vector<index>& out)
  {
    out.clear();
    auto inside = [&](index v) { return below ? f_[v] < level : f_[v] >= level; };
    ++stamp_;
    for(index s : seeds)
      if(inside(s) && mark_[s] != stamp_) mark_[s] = stamp_, out.push_back(s);
    for(std::size_t i = 0; i < out.size(); ++i)
      for(const index* h = a_.out_halfedges_begin(out[i]); h != a_.out_halfedges_end(out[i]); ++h) {
        const index u = a_.target[*h];
        if(a_.is_virtual(u)) continue;
        const index o = g.owner[u];
        if(o != region) {
          if(o != other) return false; // a third region
          continue;
        }
        if(mark_[u] != stamp_ && inside(u)) mark_[u] = stamp_, out.push_back(u);
      }
    const std::vector<index>& all = g.nodes[region].vertices;
    if(out.size() >= all.size()) return false;
    // The rest of the region must stay connected.
    const int band_stamp = stamp_;
    ++stamp_;
    index start = -1;
    for(index v : all)
      if(mark_[v] != band_stamp) { start = v; break; }
    std::vector<index> rest(1, start);
    mark_[start] = stamp_;
    for(std::size_t i = 0; i < rest.size(); ++i)
      for(const index* h = a_.out_halfedges_begin(rest[i]); h != a_.out_halfedges_end(rest[i]); ++h) {
        const index u = a_.target[*h];
        if(a_.is_virtual(u) || g.owner[u] != region || mark_[u] == stamp_ || mark_[u] == band_stamp) continue;
        mark_[u] = stamp_;
        rest.push_back(u);
      }
    if(rest.size() + out.size() != all.size()) return false;
    // Restore the band's marks for the caller (curve extraction).
    ++stamp_;
    for(index v : out) mark_[v] = stamp_;
    return true;
  }

  // The boundary between the vertex set `in` (is_in) and `out_region`'s
  // other vertices at `level`: its curves, each ordered along itself, with
  // K_min interpolated at the crossing points; returns E (the smallest
  // smoothed K_min) and the number of curves; `centroid` gets the mean point.
  template <class In>
  double energy(const Region_graph& g, const In& is_in, index out_region, double level, std::size_t& curves,
                Vec3& centroid) const
  {
    // Crossing edges: (x in, y in out_region and not in), as halfedges x -> y.
    // Around each face with a crossing there are exactly two of them.
    std::vector<index> cross;
    for(index y : g.nodes[out_region].vertices) {
      if(is_in(y)) continue;
      for(const index* h = a_.out_halfedges_begin(y); h != a_.out_halfedges_end(y); ++h) {
        const index x = a_.target[*h];
        if(!a_.is_virtual(x) && is_in(x)) cross.push_back(*h ^ 1); // x -> y
      }
    }
    curves = 0;
    centroid = {{0., 0., 0.}};
    if(cross.empty()) return std::numeric_limits<double>::infinity();
    std::sort(cross.begin(), cross.end());
    auto slot = [&](index h) {
      auto it = std::lower_bound(cross.begin(), cross.end(), h);
      return (it != cross.end() && *it == h) ? index(it - cross.begin()) : index(-1);
    };
    // Next crossing along the curve: in the face on the left of x -> y, the
    // other side of the face that crosses; the previous one: in the face on
    // its right.  -1 at a hole (a cap face): the curve is open there.
    auto next_crossing = [&](index h) -> index {
      const index h1 = a_.next[h], h2 = a_.next[h1]; // y -> z, z -> x
      const index z = a_.target[h1];
      if(a_.is_virtual(z) || a_.is_virtual(a_.target[h])) return -1;
      return is_in(z) ? slot(h1 ^ 1) : slot(h2 ^ 1); // z -> y, or x -> z
    };
    auto prev_crossing = [&](index h) -> index {
      const index g1 = a_.next[h ^ 1], g2 = a_.next[g1]; // x -> w, w -> y
      const index w = a_.target[g1];
      if(a_.is_virtual(w)) return -1;
      return is_in(w) ? slot(g2) : slot(g1); // w -> y, or x -> w
    };
    std::vector<char> done(cross.size(), 0);
    double best = std::numeric_limits<double>::infinity();
    double cx = 0., cy = 0., cz = 0., cn = 0.;
    std::vector<Vec3> pts;
    std::vector<double> kv;
    const std::size_t guard = cross.size() + 1;
    for(std::size_t s0 = 0; s0 < cross.size(); ++s0) {
      if(done[s0]) continue;
      ++curves;
      // Back to the start of an open curve (or once around a closed one).
      index start = index(s0);
      bool closed = true;
      for(std::size_t it = 0; it < guard; ++it) {
        const index p = prev_crossing(cross[start]);
        if(p == -1) { closed = false; break; }
        if(p == index(s0) || done[p]) break;
        start = p;
      }
      pts.clear(), kv.clear();
      index s = start;
      for(std::size_t it = 0; it < guard && s != -1 && !done[s]; ++it) {
        done[s] = 1;
        const index h = cross[s];
        const index x = a_.target[h ^ 1], y = a_.target[h];
        double u = (level - f_[x]) / (f_[y] - f_[x]);
        if(!(u >= 0.)) u = 0.;
        if(u > 1.) u = 1.;
        Vec3 p;
        for(int q = 0; q < 3; ++q) p[q] = a_.point[x][q] + u * (a_.point[y][q] - a_.point[x][q]);
        pts.push_back(p);
        const double kx = k_(x);
        kv.push_back(kx + u * (k_(y) - kx));
        cx += p[0], cy += p[1], cz += p[2], cn += 1.;
        s = next_crossing(h);
      }
      best = (std::min)(best, smoothed_minimum(pts, kv, closed));
    }
    if(cn > 0.) centroid = {{cx / cn, cy / cn, cz / cn}};
    return best;
  }

  // min_i of the Gaussian-smoothed samples, by normalised arc length.
  double smoothed_minimum(const std::vector<Vec3>& p, const std::vector<double>& k, bool closed) const
  {
    const std::size_t m = p.size();
    if(m == 0) return std::numeric_limits<double>::infinity();
    std::vector<double> t(m, 0.), w(m, 0.);
    double total = 0.;
    for(std::size_t i = 1; i < m; ++i) t[i] = t[i - 1] + norm(p[i] - p[i - 1]);
    total = t[m - 1] + (closed ? norm(p[0] - p[m - 1]) : 0.);
    if(!(total > 0.)) return *std::min_element(k.begin(), k.end());
    for(std::size_t i = 0; i < m; ++i) {
      const double prev = i > 0 ? t[i] - t[i - 1] : (closed ? total - t[m - 1] : 0.);
      const double next = i + 1 < m ? t[i + 1] - t[i] : (closed ? total - t[m - 1] : 0.);
      w[i] = 0.5 * (prev + next) / total;
    }
    for(double& x : t) x /= total;
    const double s2 = 2. * opt_.smoothing * opt_.smoothing;
    double best = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < m; ++i) {
      double num = 0., den = 0.;
      for(std::size_t j = 0; j < m; ++j) {
        double d = std::abs(t[i] - t[j]);
        if(closed) d = (std::min)(d, 1. - d);
        const double gw = w[j] * std::exp(-d * d / s2);
        num += gw * k[j], den += gw;
      }
      if(den > 0.) best = (std::min)(best, num / den);
    }
    return best;
  }

  bool move(Region_graph& g, index n1, index n2, Boundary_move& m)
  {
    if(g.nodes[n1].vertices.empty() || g.nodes[n2].vertices.empty()) return false;
    std::vector<index> i1 = interface(g, n1, n2), i2 = interface(g, n2, n1);
    if(i1.empty() || i2.empty()) return false;
    auto mean = [&](const std::vector<index>& s) {
      double x = 0.;
      for(index v : s) x += f_[v];
      return x / double(s.size());
    };
    // Lower region A, upper B; the level between their interfaces.
    index A = n1, B = n2;
    if(mean(i1) > mean(i2)) std::swap(A, B), std::swap(i1, i2);
    double top_a = -std::numeric_limits<double>::infinity(), bottom_b = std::numeric_limits<double>::infinity();
    for(index v : i1) top_a = (std::max)(top_a, f_[v]);
    for(index v : i2) bottom_b = (std::min)(bottom_b, f_[v]);
    const double c0 = 0.5 * (top_a + bottom_b);
    m.lower = A, m.upper = B, m.level = c0, m.new_level = c0;

    const index nA = A;
    auto in_a = [&](index v) { return g.owner[v] == nA; };
    std::size_t curves0 = 0;
    Vec3 centroid0;
    m.original_energy = m.energy = energy(g, in_a, B, c0, curves0, centroid0);
    if(curves0 == 0) return false;

    int imposed = 0;
    const bool is_forced = forced_ && forced_(A, B, imposed);
    const bool by_cost = is_forced && bool(cost_);
    long best_cost = 0;
    std::vector<index> best_band, b;
    bool best_up = true;
    for(int side = 0; side < 2; ++side) {
      const bool up = side == 0; // up: into B, the band leaves B for A
      if(is_forced && !by_cost && (imposed == 0 || (imposed > 0) != up)) continue;
      const index region = up ? B : A, other = up ? A : B;
      const double extent = up ? g.nodes[B].f_max - c0 : c0 - g.nodes[A].f_min;
      if(!(extent > 0.)) continue;
      const std::size_t last = is_forced && !by_cost ? std::size_t(imposed > 0 ? imposed : -imposed) : opt_.levels;
      for(std::size_t l = 1; l <= last; ++l) {
        const double level = up ? c0 + opt_.window * extent * double(l) / double(opt_.levels)
                                : c0 - opt_.window * extent * double(l) / double(opt_.levels);
        if(!band(g, region, other, up ? i2 : i1, level, up, b)) break;
        const int s = stamp_;
        // The new "in" side: A plus the band (up), or A minus the band (down).
        auto in_new = [&](index v) {
          const bool banded = mark_[v] == s;
          return up ? (g.owner[v] == nA || banded) : (g.owner[v] == nA && !banded);
        };
        std::size_t curves = 0;
        Vec3 centroid;
        // Up: the curve crosses between A + band and the rest of B;
        // down: between the rest of A and B + band.  Both are read from B's
        // side (B's vertices, or A's band which then belongs to B).
        double e;
        if(up) {
          e = energy(g, in_new, B, level, curves, centroid);
        } else {
          // Read from A's side: the vertices of A not in the band are "in".
          e = energy_down(g, A, B, s, level, curves, centroid);
        }
        if(curves != curves0) break;
        const double d = std::abs(level - c0);
        if(by_cost) {
          const long c = cost_(A, B, b, up);
          if(c < best_cost || (c == best_cost && !best_band.empty() && d < std::abs(m.new_level - c0))) {
            best_cost = c;
            m.energy = e, m.new_level = level;
            best_band = b, best_up = up;
            m.step = up ? int(l) : -int(l);
          }
        } else if(is_forced || e < m.energy || (e == m.energy && d < std::abs(m.new_level - c0))) {
          m.energy = e, m.new_level = level;
          best_band = b, best_up = up;
          m.step = up ? int(l) : -int(l);
        }
      }
    }
    if(best_band.empty()) return true;
    for(index v : best_band) g.owner[v] = best_up ? A : B;
    m.moved = best_band.size();
    // Node vertex lists are rebuilt by refresh(); keep them current for the
    // next boundaries.
    rebuild_lists(g, A, B);
    return true;
  }

  // Energy of the curve between the rest of A and B + band (band marked `s`).
  double energy_down(const Region_graph& g, index A, index B, int s, double level, std::size_t& curves,
                     Vec3& centroid) const
  {
    // Crossing halfedges x -> y with x in A \ band and y in band or B.
    // Reuse energy() by viewing "in" = A \ band and the out region as the
    // union of the band and B; energy() walks `out_region`'s vertices, so
    // build a temporary node holding them.
    Region_graph& tmp = scratch_;
    tmp.nodes.resize(1);
    tmp.nodes[0].vertices.clear();
    for(index v : g.nodes[A].vertices)
      if(mark_[v] == s) tmp.nodes[0].vertices.push_back(v);
    // B's vertices adjacent to A \ band also cross.
    for(index v : g.nodes[A].vertices) {
      if(mark_[v] == s) continue;
      for(const index* h = a_.out_halfedges_begin(v); h != a_.out_halfedges_end(v); ++h) {
        const index u = a_.target[*h];
        if(!a_.is_virtual(u) && g.owner[u] == B) tmp.nodes[0].vertices.push_back(u);
      }
    }
    std::sort(tmp.nodes[0].vertices.begin(), tmp.nodes[0].vertices.end());
    tmp.nodes[0].vertices.erase(std::unique(tmp.nodes[0].vertices.begin(), tmp.nodes[0].vertices.end()),
                                tmp.nodes[0].vertices.end());
    auto in = [&](index v) { return g.owner[v] == A && mark_[v] != s; };
    return energy(tmp, in, 0, level, curves, centroid);
  }

  void rebuild_lists(Region_graph& g, index A, index B) const
  {
    std::vector<index> all;
    all.insert(all.end(), g.nodes[A].vertices.begin(), g.nodes[A].vertices.end());
    all.insert(all.end(), g.nodes[B].vertices.begin(), g.nodes[B].vertices.end());
    g.nodes[A].vertices.clear(), g.nodes[B].vertices.clear();
    for(index v : all) g.nodes[g.owner[v]].vertices.push_back(v);
  }

  // Ranges, barycentres, vertex order and drawing from the owners.
  void refresh(Region_graph& g) const
  {
    for(Region_node& d : g.nodes) {
      if(d.vertices.empty()) continue;
      std::sort(d.vertices.begin(), d.vertices.end(),
                [&](index x, index y) { return f_[x] != f_[y] ? f_[x] < f_[y] : x < y; });
      d.f_min = f_[d.vertices.front()], d.f_max = f_[d.vertices.back()];
      d.sum = {{0., 0., 0.}};
      for(index v : d.vertices)
        for(int q = 0; q < 3; ++q) d.sum[q] += a_.point[v][q];
    }
    if(g.node_points.size() == g.nodes.size())
      for(std::size_t i = 0; i < g.nodes.size(); ++i)
        if(!g.nodes[i].vertices.empty()) g.node_points[i] = g.nodes[i].barycentre();
    if(g.arc_polylines.size() == g.arcs.size() && g.node_points.size() == g.nodes.size())
      for(std::size_t i = 0; i < g.arcs.size(); ++i) {
        auto& pl = g.arc_polylines[i];
        if(pl.empty()) continue;
        pl.front() = g.node_points[g.arcs[i].first];
        pl.back() = g.node_points[g.arcs[i].second];
      }
  }

  const Mesh_arrays& a_;
  const std::vector<double>& f_;
  std::function<double(index)> k_;
  Concave_boundary_options opt_;
  std::function<bool(index, index, int&)> forced_;
  std::function<long(index, index, const std::vector<index>&, bool)> cost_;
  std::vector<int> mark_;
  int stamp_ = 0;
  mutable Region_graph scratch_;
};

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_REFINEMENT_INTERNAL_CONCAVE_BOUNDARIES_H
