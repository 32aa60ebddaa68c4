// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The interval Reeb graph of paper 002 (SPEC 3.5) on index arrays.
//
// The range of f over each connected component is cut into equal intervals;
// the pre-image of each interval is split into its connected components;
// neighbouring intervals whose pre-images have equal component counts are
// merged, pass after pass, until every two neighbours differ.  Each
// component of a final interval is a region (a node); regions are joined by
// one arc per connected level curve between them.
//
// Pre-images are those of the piecewise-linear function on the triangles,
// not sets of vertices: the pre-image of [a, b) in a triangle is a convex
// polygon, two such pieces of neighbouring triangles touch when their common
// edge meets [a, b), and a boundary between regions is a level curve.  So a
// thin band that holds no vertex is still a region, and two level curves
// one edge apart are never fused.  A level equal to a vertex value is read
// as just below it (a symbolic perturbation): vertex v lies in [a, b) when
// a <= f(v) < b.
//
// Cycles = genus.  Regions glued along level curves (circles, on a closed
// surface) satisfy genus = cycles + sum of the regions' genera.  Merging can
// put a whole handle inside one region (two saddles in one interval); such a
// region is detected from its Euler characteristic and its interval is cut
// again: first back into the intervals it was merged from, then in halves,
// and those cuts are never merged again.  On a closed surface the graph then
// has exactly genus independent cycles unless `max_cuts` runs out (a handle
// whose two saddles have the same value); `Interval_graph_statistics` says so.

#ifndef REEB_SKELETON_SWEEP_INTERNAL_INTERVAL_REGIONS_H
#define REEB_SKELETON_SWEEP_INTERNAL_INTERVAL_REGIONS_H

#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/Sweep/Region_graph.h>
#include <Reeb_skeleton/internal/Triangle_arrays.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// What the interval graph did, per call.
struct Interval_graph_statistics
{
  std::size_t initial_intervals = 0;   ///< over all components
  std::size_t final_intervals = 0;     ///< after merging and handle cuts
  std::size_t handle_cuts = 0;         ///< cuts made to take handles out of regions
  std::size_t regions_with_handles = 0; ///< left when `max_cuts` ran out (0 normally)
  std::size_t empty_regions = 0;       ///< regions that hold no vertex (thin bands)
  /// Per component: the final interval boundaries, from its minimum to its maximum.
  std::vector<std::vector<double> > levels;
};

struct Interval_graph_options
{
  std::size_t number_of_intervals = 16;
  std::size_t max_cuts = 64; ///< per component
  /// If not null: per component, the interior interval boundaries to use as
  /// they are (no equal intervals, no merging; handle cuts still apply).
  const std::vector<std::vector<double> >* levels = nullptr;
};

class Interval_regions
{
public:
  typedef Mesh_arrays::index index;

  Interval_regions(const Mesh_arrays& a, const Triangle_arrays& t, const std::vector<double>& f)
    : a_(a), t_(t), f_(f)
  {
    const index nf = t.number_of_faces();
    edge_u_.assign(t.number_of_edges, -1);
    edge_w_.assign(t.number_of_edges, -1);
    edge_faces_.assign(t.number_of_edges, {{-1, -1}});
    for(index g = 0; g < nf; ++g)
      for(int i = 0; i < 3; ++i) {
        const index e = t.edge[g][i];
        edge_u_[e] = t.vertex[g][i], edge_w_[e] = t.vertex[g][(i + 1) % 3];
        edge_faces_[e][edge_faces_[e][0] == -1 ? 0 : 1] = g;
      }
  }

  /// Builds the graph of every connected component.
  Region_graph build(const Interval_graph_options& opt, Interval_graph_statistics* stats = nullptr)
  {
    Interval_graph_statistics st;
    std::vector<index> component;
    const index nc = connected_components(a_, component);
    std::vector<std::vector<index> > faces_of(nc);
    for(index g = 0; g < t_.number_of_faces(); ++g) faces_of[component[t_.vertex[g][0]]].push_back(g);
    std::vector<std::vector<index> > vertices_of(nc);
    for(index v = 0; v < a_.number_of_real_vertices; ++v) vertices_of[component[v]].push_back(v);

    Region_graph g;
    g.owner.assign(a_.number_of_real_vertices, -1);
    for(index c = 0; c < nc; ++c) build_component(c, faces_of[c], vertices_of[c], opt, g, st);

    g.order.resize(a_.number_of_real_vertices);
    std::iota(g.order.begin(), g.order.end(), index(0));
    std::sort(g.order.begin(), g.order.end(), [&](index x, index y) { return f_[x] != f_[y] ? f_[x] < f_[y] : x < y; });
    for(Region_node& d : g.nodes)
      std::sort(d.vertices.begin(), d.vertices.end(),
                [&](index x, index y) { return f_[x] != f_[y] ? f_[x] < f_[y] : x < y; });
    if(stats) *stats = st;
    return g;
  }

private:
  // A partition of [min f, max f] of one component: interval j is
  // [levels[j], levels[j + 1]) (the last one closed).
  struct Partition
  {
    std::vector<double> levels;
    std::vector<char> locked; // per level: a cut that merging must keep
    std::size_t intervals() const { return levels.size() - 1; }
    // Interval of value x: the number of interior levels <= x.
    index of(double x) const
    {
      return index(std::upper_bound(levels.begin() + 1, levels.end() - 1, x) - (levels.begin() + 1));
    }
  };

  // The pieces (face, interval) of one component under one partition and
  // their connected components.
  struct Pieces
  {
    std::vector<index> offset;       // per local face
    std::vector<index> lo, hi;       // per local face: interval range
    std::vector<index> parent;       // union-find over pieces
    std::vector<index> region;       // per piece: region number within the component, by interval
    std::vector<index> count;        // per interval: regions
    std::vector<index> first_region; // per interval: number of the first region
  };

  static index find(std::vector<index>& p, index x)
  {
    while(p[x] != x) x = p[x] = p[p[x]];
    return x;
  }

  index piece(const Pieces& p, index local_face, index j) const { return p.offset[local_face] + (j - p.lo[local_face]); }

  Pieces evaluate(const Partition& part, const std::vector<index>& faces, const std::vector<index>& local_of_face) const
  {
    Pieces p;
    const index nf = index(faces.size());
    p.offset.resize(nf + 1);
    p.lo.resize(nf), p.hi.resize(nf);
    index total = 0;
    for(index i = 0; i < nf; ++i) {
      const auto& tri = t_.vertex[faces[i]];
      const double lo = (std::min)({f_[tri[0]], f_[tri[1]], f_[tri[2]]});
      const double hi = (std::max)({f_[tri[0]], f_[tri[1]], f_[tri[2]]});
      p.lo[i] = part.of(lo), p.hi[i] = part.of(hi);
      p.offset[i] = total;
      total += p.hi[i] - p.lo[i] + 1;
    }
    p.offset[nf] = total;
    p.parent.resize(total);
    std::iota(p.parent.begin(), p.parent.end(), index(0));
    for(index i = 0; i < nf; ++i)
      for(int s = 0; s < 3; ++s) {
        const index e = t_.edge[faces[i]][s];
        const index other = edge_faces_[e][0] == faces[i] ? edge_faces_[e][1] : edge_faces_[e][0];
        if(other == -1 || other < faces[i]) continue; // each interior edge once
        const index k = local_of_face[other];
        const index elo = part.of((std::min)(f_[edge_u_[e]], f_[edge_w_[e]]));
        const index ehi = part.of((std::max)(f_[edge_u_[e]], f_[edge_w_[e]]));
        for(index j = elo; j <= ehi; ++j) {
          const index x = find(p.parent, piece(p, i, j)), y = find(p.parent, piece(p, k, j));
          if(x != y) p.parent[(std::max)(x, y)] = (std::min)(x, y);
        }
      }
    // Regions numbered by interval, then by their first piece (smallest face).
    const index m = index(part.intervals());
    std::vector<std::vector<index> > roots(m);
    std::vector<index> root_region(total, -1);
    p.region.assign(total, -1);
    for(index i = 0; i < nf; ++i)
      for(index j = p.lo[i]; j <= p.hi[i]; ++j) {
        const index r = find(p.parent, piece(p, i, j));
        if(root_region[r] == -1) {
          root_region[r] = index(roots[j].size());
          roots[j].push_back(r);
        }
      }
    p.count.resize(m);
    p.first_region.resize(m + 1);
    index next = 0;
    for(index j = 0; j < m; ++j) {
      p.count[j] = index(roots[j].size());
      p.first_region[j] = next;
      next += p.count[j];
    }
    p.first_region[m] = next;
    for(index i = 0; i < nf; ++i)
      for(index j = p.lo[i]; j <= p.hi[i]; ++j) {
        const index q = piece(p, i, j);
        p.region[q] = p.first_region[j] + root_region[find(p.parent, q)];
      }
    return p;
  }

  // Merging passes: every unlocked level between two intervals of equal
  // counts goes, all at once; repeated until no level goes.
  Pieces merge(Partition& part, const std::vector<index>& faces, const std::vector<index>& local_of_face) const
  {
    while(true) {
      Pieces p = evaluate(part, faces, local_of_face);
      Partition next;
      next.levels.push_back(part.levels.front());
      next.locked.push_back(1);
      bool removed = false;
      for(std::size_t k = 1; k + 1 < part.levels.size(); ++k) {
        if(!part.locked[k] && p.count[k - 1] == p.count[k]) { removed = true; continue; }
        next.levels.push_back(part.levels[k]);
        next.locked.push_back(part.locked[k]);
      }
      next.levels.push_back(part.levels.back());
      next.locked.push_back(1);
      if(!removed) return p;
      part = std::move(next);
    }
  }

  struct Level_curve
  {
    index below = -1, above = -1; // regions (within the component)
    Vec3 centroid = {{0., 0., 0.}};
  };

  // The connected components of the level set at interior level k.
  std::vector<Level_curve> level_curves(const Partition& part, const Pieces& p, std::size_t k,
                                        const std::vector<index>& faces, const std::vector<index>& local_of_face) const
  {
    const double c = part.levels[k];
    const index jk = index(k);
    std::vector<index> crossed;
    for(index i = 0; i < index(faces.size()); ++i)
      if(p.lo[i] < jk && p.hi[i] >= jk) crossed.push_back(i);
    std::vector<index> slot(faces.size(), -1);
    for(index s = 0; s < index(crossed.size()); ++s) slot[crossed[s]] = s;
    std::vector<index> parent(crossed.size());
    std::iota(parent.begin(), parent.end(), index(0));
    std::vector<Vec3> sum(crossed.size(), Vec3{{0., 0., 0.}});
    std::vector<double> count(crossed.size(), 0.);
    for(index s = 0; s < index(crossed.size()); ++s) {
      const index g = faces[crossed[s]];
      for(int q = 0; q < 3; ++q) {
        const index e = t_.edge[g][q];
        const index u = edge_u_[e], w = edge_w_[e];
        const bool cut = (f_[u] < c) != (f_[w] < c);
        if(!cut) continue;
        // The crossing point, counted once per face side (twice per edge).
        const double s_uw = (c - f_[u]) / (f_[w] - f_[u]);
        for(int x = 0; x < 3; ++x) sum[s][x] += a_.point[u][x] + s_uw * (a_.point[w][x] - a_.point[u][x]);
        count[s] += 1.;
        const index other = edge_faces_[e][0] == g ? edge_faces_[e][1] : edge_faces_[e][0];
        if(other == -1) continue;
        const index o = slot[local_of_face[other]];
        const index r1 = find(parent, s), r2 = find(parent, o);
        if(r1 != r2) parent[(std::max)(r1, r2)] = (std::min)(r1, r2);
      }
    }
    std::vector<Level_curve> curves;
    std::vector<index> curve_of(crossed.size(), -1);
    std::vector<double> n(0);
    for(index s = 0; s < index(crossed.size()); ++s) {
      const index r = find(parent, s);
      if(curve_of[r] == -1) {
        curve_of[r] = index(curves.size());
        Level_curve lc;
        lc.below = p.region[piece(p, crossed[s], jk - 1)];
        lc.above = p.region[piece(p, crossed[s], jk)];
        curves.push_back(lc);
        n.push_back(0.);
      }
      const index cv = curve_of[r];
      for(int x = 0; x < 3; ++x) curves[cv].centroid[x] += sum[s][x];
      n[cv] += count[s];
    }
    for(std::size_t cv = 0; cv < curves.size(); ++cv)
      for(int x = 0; x < 3; ++x) curves[cv].centroid[x] /= (n[cv] > 0. ? n[cv] : 1.);
    return curves;
  }

  // Genus of every region of a closed component: chi = V - E + F of the
  // vertices, edges and faces that meet it, b its level curves.
  std::vector<long> region_genus(const Partition& part, const Pieces& p, const std::vector<index>& faces,
                                 const std::vector<index>& local_of_face, const std::vector<index>& vertices,
                                 const std::vector<std::vector<Level_curve> >& curves) const
  {
    const index nr = p.first_region.back();
    std::vector<long> chi(nr, 0), b(nr, 0);
    for(index v : vertices) {
      const index g = t_.faces_around[t_.face_begin[v]];
      ++chi[p.region[piece(p, local_of_face[g], part.of(f_[v]))]];
    }
    for(index i = 0; i < index(faces.size()); ++i) {
      for(index j = p.lo[i]; j <= p.hi[i]; ++j) ++chi[p.region[piece(p, i, j)]];
      for(int s = 0; s < 3; ++s) {
        const index e = t_.edge[faces[i]][s];
        if(edge_faces_[e][0] != faces[i]) continue; // each edge once
        const index elo = part.of((std::min)(f_[edge_u_[e]], f_[edge_w_[e]]));
        const index ehi = part.of((std::max)(f_[edge_u_[e]], f_[edge_w_[e]]));
        for(index j = elo; j <= ehi; ++j) --chi[p.region[piece(p, i, j)]];
      }
    }
    for(const auto& level : curves)
      for(const Level_curve& lc : level) ++b[lc.below], ++b[lc.above];
    std::vector<long> genus(nr);
    for(index r = 0; r < nr; ++r) genus[r] = (2 - b[r] - chi[r]) / 2;
    return genus;
  }

  void build_component(index c, const std::vector<index>& faces, const std::vector<index>& vertices,
                       const Interval_graph_options& opt, Region_graph& g, Interval_graph_statistics& st) const
  {
    std::vector<index> local_of_face(t_.number_of_faces() > 0 ? t_.number_of_faces() : 0, -1);
    for(index i = 0; i < index(faces.size()); ++i) local_of_face[faces[i]] = i;
    bool closed = true;
    for(index gf : faces)
      for(int s = 0; s < 3; ++s) closed = closed && t_.neighbour[gf][s] != -1;

    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for(index v : vertices) lo = (std::min)(lo, f_[v]), hi = (std::max)(hi, f_[v]);
    Partition base;
    if(opt.levels && std::size_t(c) < opt.levels->size()) {
      // Given boundaries, kept: the ones strictly inside (lo, hi), in order.
      base.levels.push_back(lo);
      std::vector<double> given = (*opt.levels)[c];
      std::sort(given.begin(), given.end());
      for(double x : given)
        if(x > lo && x < hi && x > base.levels.back()) base.levels.push_back(x);
      base.levels.push_back(hi);
      base.locked.assign(base.levels.size(), 1);
    } else {
      const std::size_t m = (hi > lo && !faces.empty()) ? (std::max)(std::size_t(1), opt.number_of_intervals) : 1;
      for(std::size_t j = 0; j <= m; ++j)
        base.levels.push_back(j == m ? hi : lo + (hi - lo) * double(j) / double(m));
      base.locked.assign(base.levels.size(), 0);
      base.locked.front() = base.locked.back() = 1;
    }
    if(!(hi > lo)) base.levels.assign(2, lo), base.locked.assign(2, 1);
    st.initial_intervals += base.levels.size() - 1;

    Partition part = base;
    Pieces p = merge(part, faces, local_of_face);
    std::vector<std::vector<Level_curve> > curves;
    std::size_t cuts = 0;
    while(true) {
      curves.assign(part.levels.size(), {});
      for(std::size_t k = 1; k + 1 < part.levels.size(); ++k) curves[k] = level_curves(part, p, k, faces, local_of_face);
      if(!closed) break;
      const std::vector<long> genus = region_genus(part, p, faces, local_of_face, vertices, curves);
      std::vector<char> bad(part.intervals(), 0);
      bool any = false;
      for(std::size_t j = 0; j < part.intervals(); ++j)
        for(index r = p.first_region[j]; r < p.first_region[j + 1]; ++r)
          if(genus[r] > 0) bad[j] = 1, any = true;
      if(!any) break;
      if(cuts >= opt.max_cuts) {
        for(long x : genus) st.regions_with_handles += x > 0 ? 1 : 0;
        break;
      }
      // Cut every bad interval: back at the base levels it holds, else in halves.
      Partition next = part;
      for(std::size_t j = 0; j < part.intervals(); ++j) {
        if(!bad[j]) continue;
        const double a = part.levels[j], b = part.levels[j + 1];
        bool restored = false;
        for(std::size_t k = 1; k + 1 < base.levels.size(); ++k)
          if(base.levels[k] > a && base.levels[k] < b) {
            next.levels.push_back(base.levels[k]);
            next.locked.push_back(1);
            restored = true;
          }
        if(!restored) {
          next.levels.push_back(0.5 * (a + b));
          next.locked.push_back(1);
        }
        ++cuts;
      }
      // Sort the levels with their locks.
      std::vector<std::size_t> ord(next.levels.size());
      std::iota(ord.begin(), ord.end(), std::size_t(0));
      std::sort(ord.begin(), ord.end(), [&](std::size_t x, std::size_t y) { return next.levels[x] < next.levels[y]; });
      part.levels.clear(), part.locked.clear();
      for(std::size_t x : ord) part.levels.push_back(next.levels[x]), part.locked.push_back(next.locked[x]);
      p = merge(part, faces, local_of_face);
    }
    st.handle_cuts += cuts;
    st.final_intervals += part.intervals();
    if(st.levels.size() <= std::size_t(c)) st.levels.resize(std::size_t(c) + 1);
    st.levels[c] = part.levels;

    // Output: regions -> nodes (numbered after those of earlier components).
    const index first = index(g.nodes.size());
    const index nr = p.first_region.back();
    g.nodes.resize(first + nr);
    std::vector<Vec3> face_sum(nr, Vec3{{0., 0., 0.}});
    std::vector<double> face_count(nr, 0.);
    for(index j = 0; j < index(part.intervals()); ++j)
      for(index r = p.first_region[j]; r < p.first_region[j + 1]; ++r) {
        Region_node& d = g.nodes[first + r];
        d.component = c;
        d.f_min = part.levels[j], d.f_max = part.levels[j + 1];
      }
    for(index i = 0; i < index(faces.size()); ++i)
      for(index j = p.lo[i]; j <= p.hi[i]; ++j) {
        const index r = p.region[piece(p, i, j)];
        const auto& tri = t_.vertex[faces[i]];
        for(int x = 0; x < 3; ++x)
          face_sum[r][x] += (a_.point[tri[0]][x] + a_.point[tri[1]][x] + a_.point[tri[2]][x]) / 3.;
        face_count[r] += 1.;
      }
    std::vector<char> has_vertex(nr, 0);
    for(index v : vertices) {
      const index gf = t_.faces_around[t_.face_begin[v]];
      const index r = p.region[piece(p, local_of_face[gf], part.of(f_[v]))];
      Region_node& d = g.nodes[first + r];
      if(!has_vertex[r]) d.f_min = f_[v], d.f_max = f_[v];
      has_vertex[r] = 1;
      d.vertices.push_back(v);
      d.f_min = (std::min)(d.f_min, f_[v]);
      d.f_max = (std::max)(d.f_max, f_[v]);
      for(int x = 0; x < 3; ++x) d.sum[x] += a_.point[v][x];
      g.owner[v] = first + r;
    }
    // Kinds: the region of the component's minimum is its root; a region
    // with one level curve is a terminal; one that meets a hole, boundary.
    std::vector<index> degree(nr, 0);
    for(const auto& level : curves)
      for(const Level_curve& lc : level) ++degree[lc.below], ++degree[lc.above];
    for(index r = 0; r < nr; ++r) {
      Region_node& d = g.nodes[first + r];
      d.kind = degree[r] <= 1 ? Node_kind::terminal : Node_kind::branch;
      if(!has_vertex[r]) ++st.empty_regions;
    }
    for(index gf : faces)
      for(int s = 0; s < 3; ++s)
        if(t_.neighbour[gf][s] == -1)
          for(int q = 0; q < 2; ++q) {
            const index v = t_.vertex[gf][(s + q) % 3];
            g.nodes[g.owner[v]].kind = Node_kind::boundary;
          }
    if(!vertices.empty()) {
      index low = vertices.front();
      for(index v : vertices)
        if(f_[v] < f_[low]) low = v;
      g.nodes[g.owner[low]].kind = Node_kind::root;
      g.nodes[g.owner[low]].born_at_seed = true;
    }
    // Drawing: nodes at the barycentre of their vertices (of their faces
    // when they have none), arcs through the centroid of their level curve.
    g.node_points.resize(g.nodes.size());
    for(index r = 0; r < nr; ++r) {
      const Region_node& d = g.nodes[first + r];
      if(has_vertex[r]) g.node_points[first + r] = d.barycentre();
      else
        for(int x = 0; x < 3; ++x) g.node_points[first + r][x] = face_sum[r][x] / (face_count[r] > 0. ? face_count[r] : 1.);
    }
    for(const auto& level : curves)
      for(const Level_curve& lc : level) {
        g.arcs.emplace_back(first + lc.below, first + lc.above);
        g.nodes[first + lc.above].entry = lc.centroid;
        g.arc_polylines.push_back({g.node_points[first + lc.below], lc.centroid, g.node_points[first + lc.above]});
      }
  }

  const Mesh_arrays& a_;
  const Triangle_arrays& t_;
  const std::vector<double>& f_;
  std::vector<index> edge_u_, edge_w_;
  std::vector<std::array<index, 2> > edge_faces_;
};

/// The interval Reeb graph of `f` (per real vertex) on the mesh `a`.
inline Region_graph build_interval_graph(const Mesh_arrays& a, const std::vector<double>& f,
                                        const Interval_graph_options& opt,
                                        Interval_graph_statistics* stats = nullptr)
{
  const Triangle_arrays t = make_triangle_arrays(a);
  Interval_regions regions(a, t, f);
  return regions.build(opt, stats);
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SWEEP_INTERNAL_INTERVAL_REGIONS_H
