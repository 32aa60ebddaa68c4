// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Constriction approximation and refinement of the dual Reeb graph
// (Tierny et al. 2006, section 7; SPEC section 1 step 6), on indices.

#ifndef REEB_SKELETON_REFINEMENT_INTERNAL_CONSTRICTION_REFINEMENT_H
#define REEB_SKELETON_REFINEMENT_INTERNAL_CONSTRICTION_REFINEMENT_H

#include <Reeb_skeleton/Refinement/Constriction_options.h>
#include <Reeb_skeleton/Refinement/low_pass_filter.h>
#include <Reeb_skeleton/Refinement/internal/smooth_over_rings.h>
#include <Reeb_skeleton/Sweep/Region_graph.h>
#include <Reeb_skeleton/Sweep/internal/Dual_reeb_graph_builder.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// The concavity curve of one node of the dual Reeb graph.
struct Index_concavity_curve
{
  Mesh_arrays::index node = -1;           ///< node of the dual Reeb graph
  std::vector<std::size_t> records;       ///< indices into Region_graph::contours, in sweep order
  std::vector<double> raw, filtered;      ///< O(delta(v)) and its low-pass version
};

struct Index_constriction
{
  Mesh_arrays::index node = -1;           ///< node of the dual Reeb graph it subdivides
  std::size_t record = 0;                 ///< its contour, an index into Region_graph::contours
  std::size_t position = 0;               ///< position of its vertex in the node's vertex list
  double filtered = 0.;                   ///< filtered concavity at the constriction
  Mesh_arrays::index before = -1, after = -1; ///< the parts it separates (after refinement)
  std::vector<Mesh_arrays::index> loop;   ///< the contour's vertex loop
  double narrowing = 0.;                  ///< 1 - radius / the widest radius on its narrower side
};

/// Concavity curves: per node, the closed contours in sweep order and
/// O = min(mean Gaussian curvature, 0) (paper eq. 10).
inline std::vector<Index_concavity_curve> concavity_curves(const Region_graph& g, std::size_t cutoff)
{
  std::vector<Index_concavity_curve> curves(g.nodes.size());
  for(std::size_t n = 0; n < curves.size(); ++n) curves[n].node = Mesh_arrays::index(n);
  for(std::size_t i = 0; i < g.contours.size(); ++i) {
    const Contour_record& r = g.contours[i];
    if(!r.simple || r.size < 3) continue; // closed contours only (paper 7.1)
    Index_concavity_curve& c = curves[r.node];
    c.records.push_back(i);
    c.raw.push_back(std::min(r.mean_scalar, 0.));
  }
  for(Index_concavity_curve& c : curves) c.filtered = ideal_low_pass_filter(c.raw, cutoff);
  return curves;
}

/// Positions (in the curve) of the strong minima of a filtered curve g:
/// local minima at least `min_depth` as deep as the deepest point of g,
/// whose prominence — the rise needed, on the lower of its two sides, to
/// reach a lower point or an end — is at least `min_prominence` of that
/// depth.  The depth test discards the ripples an ideal filter leaves around
/// a sharp minimum (Gibbs side lobes are about a tenth of the main lobe).
inline std::vector<std::size_t> strong_minima(const std::vector<double>& g, double min_depth, double min_prominence)
{
  std::vector<std::size_t> result;
  const std::size_t n = g.size();
  if(n < 3) return result;
  const double deepest = *std::min_element(g.begin(), g.end());
  if(!(deepest < 0.)) return result;
  for(std::size_t t = 1; t + 1 < n; ++t) {
    if(!(g[t] <= min_depth * deepest && g[t] < g[t - 1] && g[t] <= g[t + 1])) continue;
    // Highest point on each side before a lower value (or the end).
    double left = g[t], right = g[t];
    for(std::size_t i = t; i-- > 0 && g[i] >= g[t];) left = std::max(left, g[i]);
    for(std::size_t i = t + 1; i < n && g[i] >= g[t]; ++i) right = std::max(right, g[i]);
    if(std::min(left, right) - g[t] >= -min_prominence * deepest) result.push_back(t);
  }
  return result;
}

/// The vertex loop of the contour delta(v) at the step v was swept, rebuilt
/// from the sweep order: at that step exactly the vertices of lower rank
/// were visited.
inline std::vector<Mesh_arrays::index> contour_loop(const Mesh_arrays& a, const std::vector<Mesh_arrays::index>& rank,
                                                    Mesh_arrays::index v)
{
  typedef Mesh_arrays::index index;
  const index t = rank[v];
  auto visited = [&](index u) { return !a.is_virtual(u) && rank[u] < t; };
  index start = -1;
  for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h)
    if(visited(a.target[*h])) { start = *h ^ 1; break; } // a -> v
  std::vector<index> loop;
  if(start == -1) return std::vector<index>(1, v);
  index h = start;
  do {
    const index u = a.target[h];
    if(loop.empty() || loop.back() != u) loop.push_back(u);
    const index hn = a.next[h];
    h = visited(a.target[hn]) ? (hn ^ 1) : (a.next[hn] ^ 1);
  } while(h != start);
  if(loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
  return loop;
}

/// Mean squared distance of the loop's vertices to `centre` (r^2 of a
/// circle), in the arrays' normalised unit like the curvature it is
/// multiplied with (Mesh_arrays::scale).
inline double mean_squared_radius(const Mesh_arrays& a, const std::vector<Mesh_arrays::index>& loop, const Vec3& centre)
{
  if(loop.size() < 3) return 0.;
  double s = 0.;
  for(Mesh_arrays::index v : loop)
    for(int k = 0; k < 3; ++k) s += (a.point[v][k] - centre[k]) * (a.point[v][k] - centre[k]);
  return s / double(loop.size());
}

/// Radius of a vertex loop: the root mean square distance of its vertices to their centroid.
inline double loop_radius(const Mesh_arrays& a, const std::vector<Mesh_arrays::index>& loop)
{
  if(loop.size() < 3) return 0.;
  Vec3 c = {{0., 0., 0.}};
  for(Mesh_arrays::index v : loop)
    for(int k = 0; k < 3; ++k) c[k] += a.point[v][k];
  for(int k = 0; k < 3; ++k) c[k] /= double(loop.size());
  return std::sqrt(mean_squared_radius(a, loop, c));
}

/// The widths of a node's contours, sampled: the radius (`loop_radius`) of
/// up to `samples` closed contours spread evenly over its concavity curve
/// (both ends included), each replaced by the median of itself and its two
/// sampled neighbours, so that one jagged contour of a noisy surface does
/// not make a side look wide.  Built once per node that has a candidate.
struct Width_profile
{
  std::vector<std::size_t> at;   ///< positions in the curve
  std::vector<double> width;     ///< filtered radii there

  Width_profile(const Mesh_arrays& a, const std::vector<Mesh_arrays::index>& rank, const Region_graph& g,
                const Index_concavity_curve& c, std::size_t samples)
  {
    const std::size_t m = c.records.size();
    const std::size_t k = std::min(m, std::max<std::size_t>(samples, 2));
    std::vector<double> raw;
    for(std::size_t i = 0; i < k; ++i) {
      const std::size_t t = k == 1 ? 0 : (i * (m - 1)) / (k - 1);
      if(!at.empty() && at.back() == t) continue;
      at.push_back(t);
      raw.push_back(loop_radius(a, contour_loop(a, rank, g.contours[c.records[t]].vertex)));
    }
    width = raw;
    for(std::size_t i = 1; i + 1 < raw.size(); ++i) {
      double x[3] = {raw[i - 1], raw[i], raw[i + 1]};
      std::sort(x, x + 3);
      width[i] = x[1];
    }
  }

  /// 1 - r / min(widest before t, widest after t): how much narrower a
  /// contour of radius r at position t is than both sides; <= 0 when a side
  /// is not wider.
  double narrowing(std::size_t t, double r) const
  {
    double left = 0., right = 0.;
    for(std::size_t i = 0; i < at.size(); ++i) {
      if(at[i] < t) left = std::max(left, width[i]);
      if(at[i] > t) right = std::max(right, width[i]);
    }
    const double side = std::min(left, right);
    return side > 0. ? 1. - r / side : 0.;
  }
};

/// Finds the constrictions of every node and subdivides the nodes at them.
/// `g` is rewritten into the enhanced skeleton (parts); `curves` receives
/// the concavity curves of the nodes of the dual Reeb graph.
inline std::vector<Index_constriction> refine_at_constrictions(const Mesh_arrays& a, const std::vector<double>& f,
                                                              Region_graph& g, const Constriction_options& opt,
                                                              std::vector<Index_concavity_curve>& curves)
{
  typedef Mesh_arrays::index index;
  curves = concavity_curves(g, opt.cutoff);
  const std::vector<index> rank = sweep_ranks(g);

  // Constrictions of each node, by increasing position in the node.
  std::vector<Index_constriction> all;
  std::vector<std::vector<std::size_t> > of_node(g.nodes.size());
  for(const Index_concavity_curve& c : curves) {
    // The contours of a root node are discs growing around the seed of the
    // sweep, not cross-sections of a part: a concave one is no constriction.
    if(c.records.size() < opt.min_samples || g.nodes[c.node].born_at_seed) continue;
    const Region_node& node = g.nodes[c.node];
    const std::size_t n = node.vertices.size();
    const std::size_t min_part = std::max(opt.min_part_vertices, std::size_t(opt.min_part_fraction * double(n)));
    // Position of each vertex in its node's list, for the records of this node.
    std::size_t last = 0; // position of the previous cut (0: node start)
    std::vector<std::size_t> pos_of_record;
    {
      std::size_t p = 0;
      for(std::size_t r : c.records) {
        const index v = g.contours[r].vertex;
        while(p < n && node.vertices[p] != v) ++p;
        pos_of_record.push_back(p);
      }
    }
    std::vector<Index_constriction> found;
    std::optional<Width_profile> widths; // built at the first candidate
    for(std::size_t t : strong_minima(c.filtered, opt.min_depth, opt.min_prominence)) {
      const std::size_t p = pos_of_record[t];
      if(opt.rule == Constriction_rule::concavity && p < last + min_part) continue; // greedy spacing
      // Parts would be too small.  With `narrowing`, a cut may come close to
      // a node's end (a neck just after a junction, a fingertip's last
      // joint): the narrowing test, not the part's share of the node, tells
      // it from noise there.
      const std::size_t end_part = opt.rule == Constriction_rule::narrowing ? opt.min_part_vertices : min_part;
      if(p < end_part || p + end_part > n) continue;
      Index_constriction k;
      k.node = c.node;
      k.record = c.records[t];
      k.position = p;
      k.filtered = c.filtered[t];
      k.loop = contour_loop(a, rank, g.contours[k.record].vertex);
      const double r2 = mean_squared_radius(a, k.loop, g.contours[k.record].centroid);
      if(-k.filtered * r2 < opt.min_scaled_depth) continue; // too shallow for its width
      if(opt.rule == Constriction_rule::concavity) {
        of_node[c.node].push_back(all.size());
        all.push_back(std::move(k));
        last = p;
        continue;
      }
      if(!widths) widths.emplace(a, rank, g, c, opt.width_samples);
      k.narrowing = widths->narrowing(t, loop_radius(a, k.loop));
      if(k.narrowing < opt.min_narrowing) continue;
      found.push_back(std::move(k));
    }
    if(opt.rule == Constriction_rule::narrowing) {
      // The narrowest first; a minimum is taken when it leaves parts of at
      // least min_part vertices to every constriction already taken.
      std::stable_sort(found.begin(), found.end(), [](const Index_constriction& x, const Index_constriction& y) {
        return x.narrowing > y.narrowing;
      });
      std::vector<std::size_t> taken;
      for(Index_constriction& k : found) {
        bool ok = true;
        for(std::size_t q : taken) ok = ok && (k.position >= q + min_part || q >= k.position + min_part);
        if(!ok) continue;
        taken.push_back(k.position);
        all.push_back(std::move(k));
      }
      // of_node in increasing position
      std::vector<std::size_t> mine;
      for(std::size_t i = all.size() - taken.size(); i < all.size(); ++i) mine.push_back(i);
      std::sort(mine.begin(), mine.end(), [&](std::size_t x, std::size_t y) { return all[x].position < all[y].position; });
      of_node[c.node] = mine;
    }
  }

  // Rebuild the graph: node n becomes parts[n][0 .. m].
  Region_graph refined;
  refined.owner.assign(g.owner.size(), -1);
  refined.order = g.order;
  std::vector<std::vector<index> > parts(g.nodes.size());
  for(std::size_t n = 0; n < g.nodes.size(); ++n) {
    const Region_node& old = g.nodes[n];
    std::vector<std::size_t> cuts(1, 0);
    for(std::size_t k : of_node[n]) cuts.push_back(all[k].position);
    cuts.push_back(old.vertices.size());
    const std::size_t m = cuts.size() - 1;
    for(std::size_t i = 0; i < m; ++i) {
      Region_node d;
      d.component = old.component;
      // The part that holds the node's defining end keeps its kind.
      const bool keeps_end = old.kind == Node_kind::terminal || old.kind == Node_kind::boundary;
      d.kind = m == 1 ? old.kind : ((keeps_end ? i + 1 == m : i == 0) ? old.kind : Node_kind::part);
      d.born_at_seed = old.born_at_seed && i == 0;
      d.entry = i == 0 ? old.entry : g.contours[all[of_node[n][i - 1]].record].centroid;
      if(old.vertices.empty()) d.f_min = old.f_min, d.f_max = old.f_max; // a hole's ring keeps its value
      for(std::size_t p = cuts[i]; p < cuts[i + 1]; ++p) {
        const index v = old.vertices[p];
        d.vertices.push_back(v);
        d.f_min = std::min(d.f_min, f[v]), d.f_max = std::max(d.f_max, f[v]);
        for(int k = 0; k < 3; ++k) d.sum[k] += a.point[v][k];
      }
      parts[n].push_back(index(refined.nodes.size()));
      refined.nodes.push_back(std::move(d));
    }
    for(std::size_t i = 1; i < m; ++i) {
      Index_constriction& k = all[of_node[n][i - 1]];
      k.before = parts[n][i - 1], k.after = parts[n][i];
      refined.arcs.emplace_back(k.before, k.after);
    }
  }
  for(const auto& e : g.arcs) refined.arcs.emplace_back(parts[e.first].back(), parts[e.second].front());
  std::stable_sort(refined.arcs.begin(), refined.arcs.end());
  for(std::size_t n = 0; n < refined.nodes.size(); ++n)
    for(index v : refined.nodes[n].vertices) refined.owner[v] = index(n);
  refined.contours = std::move(g.contours);
  for(Contour_record& r : refined.contours) r.node = refined.owner[r.vertex];
  g = std::move(refined);
  return all;
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_REFINEMENT_INTERNAL_CONSTRICTION_REFINEMENT_H
