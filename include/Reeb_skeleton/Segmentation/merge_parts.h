// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Over-segmentation under control (issue 10, item 5): a part is merged into
// the neighbour it shares the longest boundary with when that boundary is
// neither a constriction (a cut of the refinement) nor a topological event of
// the sweep, or when the part is tiny against that neighbour
// (doc/shape_quality.md).
//
// Why on the `Region_graph`, before it becomes a `Skeleton`: the region graph
// holds the sweep order (a merged node lists its vertices in sweep order) and
// the node points and arcs are drawn from it afterwards, so the skeleton, the
// vertex and face maps follow by construction.
//
// Topology: a merge contracts the only arc between two nodes.  Contracting an
// arc removes one node and one arc, so the number of independent cycles of
// the graph (cycles = genus) is unchanged; two nodes joined by two arcs (a
// cycle through both) are never merged, which would turn an arc into a loop.
// Connectivity: the two parts share at least one mesh edge, so the union of
// two edge-connected vertex sets stays edge-connected.

#ifndef REEB_SKELETON_SEGMENTATION_MERGE_PARTS_H
#define REEB_SKELETON_SEGMENTATION_MERGE_PARTS_H

#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/Skeleton.h>
#include <Reeb_skeleton/Sweep/Region_graph.h>
#include <Reeb_skeleton/exceptions.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonSegmentation
/// Which boundaries of the sweep `merge_parts()` keeps as part boundaries.
enum class Merge_rule {
  /// Every topological event (split or merge of contours) bounds parts: the
  /// rule of the issue as written.
  events,
  /// At a split (merge) of contours the branch whose boundary with the node
  /// before (after) it is at least `continuation_ratio` times as long as any
  /// other branch's continues that node, unless that branch is a leaf of the
  /// graph (a limb up to its tip, where the sweep ends or, in the ring
  /// expansion, starts): the body goes on where a limb leaves it (a branch
  /// decomposition of the contour tree, by contour length).
  branches
};

/// \ingroup PkgReebSkeletonSegmentation
/// How `merge_parts()` measures the size of a part and the length of the
/// boundary between two parts (named parameter `merge_measure`).
enum class Part_measure {
  /// The area of the faces around its vertices and the length of the mesh
  /// edges between the parts: the surface's own metric.
  geometric,
  /// The number of its vertices and of the mesh edges between the parts.
  /// Invariant under every map that keeps the connectivity, affine maps
  /// included, as the ring expansion's rings are: the default of
  /// `affine_invariant_skeleton()`, whose graph a shear must not change
  /// (areas and lengths do change under a shear, and with them merges).
  combinatorial
};

/// \ingroup PkgReebSkeletonSegmentation
/// What `merge_parts()` merges.
struct Merge_parts_options
{
  Merge_rule rule = Merge_rule::branches;
  /// With `Merge_rule::branches`: how much longer (>= 1) the boundary of the
  /// continuing branch is than that of every other branch of the event.
  double continuation_ratio = 1.5;
  /// A part whose area is below this fraction of the area of the neighbour it
  /// shares the longest boundary with is merged into it, whatever its
  /// boundary; in [0, 1), 0 merges only across boundaries that are neither a
  /// constriction nor a topological event.
  double minimum_part_area = 0.05;
  /// How areas and boundary lengths are measured.
  Part_measure measure = Part_measure::geometric;
};

namespace internal {

/// The area of the faces around every real vertex of `a`, a third of each,
/// summed in the rotation order of its outgoing halfedges (canonical, so
/// that equal meshes give equal bits whatever their storage order).
inline std::vector<double> vertex_areas(const Mesh_arrays& a)
{
  typedef Mesh_arrays::index index;
  std::vector<double> area(std::size_t(a.number_of_real_vertices), 0.);
  for(index v = 0; v < a.number_of_real_vertices; ++v)
    for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
      const index n = a.next[*h], u = a.target[*h], w = a.target[n];
      if(a.is_virtual(u) || a.is_virtual(w) || a.target[a.next[n]] != v) continue;
      const Vec3& p = a.point[v];
      const Vec3 e1 = {{a.point[u][0] - p[0], a.point[u][1] - p[1], a.point[u][2] - p[2]}};
      const Vec3 e2 = {{a.point[w][0] - p[0], a.point[w][1] - p[1], a.point[w][2] - p[2]}};
      const double cx = e1[1] * e2[2] - e1[2] * e2[1], cy = e1[2] * e2[0] - e1[0] * e2[2],
                   cz = e1[0] * e2[1] - e1[1] * e2[0];
      area[std::size_t(v)] += std::sqrt(cx * cx + cy * cy + cz * cz) / 6.;
    }
  return area;
}

/// Kind of a node made of merged nodes: the sweep's start wins; a leaf keeps
/// the end it has (terminal or boundary); otherwise a split or merge inside
/// makes it a branch (or a saddle), and parts stay parts.
inline Node_kind merged_kind(const std::vector<Node_kind>& kinds, std::size_t degree)
{
  auto has = [&](Node_kind k) { return std::find(kinds.begin(), kinds.end(), k) != kinds.end(); };
  if(has(Node_kind::root)) return Node_kind::root;
  if(degree <= 1)
    for(Node_kind k : kinds)
      if(k == Node_kind::terminal || k == Node_kind::boundary) return k;
  if(has(Node_kind::saddle)) return Node_kind::saddle;
  if(has(Node_kind::branch) || has(Node_kind::terminal) || has(Node_kind::boundary)) return Node_kind::branch;
  return Node_kind::part;
}

} // namespace internal

/// \ingroup PkgReebSkeletonSegmentation
/// Merges over-segmented parts of a region graph `g` of the mesh `a`
/// (issue 10, item 5).  A part `p` is merged into the neighbour `q` it shares
/// the longest boundary with (the length of the mesh edges between their
/// vertices; among the neighbours joined to `p` by exactly one arc) when
/// - the arc `p`–`q` is neither one of `cuts` (the (before, after) node pairs
///   of the refinement's constrictions) nor a topological event of the sweep
///   (the earlier end has several later arcs or the later end several earlier
///   arcs: the number of contours changes there; with `Merge_rule::events`
///   also an arc with an end of degree >= 3), where with
///   `Merge_rule::branches` an event arc to the branch that continues the
///   node (see `Merge_rule`) is no event,
/// - or `p`'s area is below `options.minimum_part_area` times `q`'s.
/// Areas and lengths are those of `options.measure` (with
/// `Part_measure::combinatorial`, vertex and edge counts).
/// No merge removes a leaf of the graph (a leaf is merged only into a node of
/// degree 2, which then is the leaf), and a terminal or boundary node is
/// merged only when the result is still a leaf (the ends keep their kind).
/// The smallest qualifying part (by area; ties: lowest node) is merged first,
/// then areas and boundaries are updated and the test is repeated until no
/// part qualifies; whether an arc is an event or a cut is decided on the
/// graph as it came from the sweep and the refinement.
///
/// The surviving nodes keep their order; a merged node owns the union of the
/// vertices (in sweep order), the union of the value ranges and point sums,
/// and the arcs of both.  The graph's cycles are unchanged (only an arc that
/// is the only one between its two nodes is contracted) and every part that
/// was edge-connected stays so.  Deterministic: every decision depends on
/// areas and lengths summed in sweep order and on node numbers, not on the
/// storage order of the mesh.
///
/// Returns, for every node of `g` before the call, its node after.
/// \throws Bad_input when `options.minimum_part_area` is outside [0, 1) or
/// `g` does not fit `a`.
inline std::vector<Index> merge_parts(const Mesh_arrays& a, Region_graph& g,
                                      const std::vector<std::pair<Index, Index> >& cuts,
                                      const Merge_parts_options& options = Merge_parts_options())
{
  typedef Mesh_arrays::index index;
  typedef std::pair<index, index> Key;
  const double fraction = options.minimum_part_area;
  if(!(fraction >= 0. && fraction < 1.))
    throw Bad_input(Input_problem::invalid_parameter,
                    "minimum_part_area must lie in [0, 1), not " + std::to_string(fraction));
  if(!(options.continuation_ratio >= 1.) || !std::isfinite(options.continuation_ratio))
    throw Bad_input(Input_problem::invalid_parameter,
                    "merge_continuation_ratio must be a finite number >= 1, not " +
                      std::to_string(options.continuation_ratio));
  const index n = index(g.nodes.size());
  if(g.owner.size() != std::size_t(a.number_of_real_vertices))
    throw Bad_input(Input_problem::invalid_parameter, "merge_parts: the region graph owns " +
                                                        std::to_string(g.owner.size()) + " vertices of " +
                                                        std::to_string(a.number_of_real_vertices));
  std::vector<Index> to(static_cast<std::size_t>(n));
  std::iota(to.begin(), to.end(), Index(0));
  if(n <= 1) return to;
  auto key = [](index x, index y) { return Key(std::min(x, y), std::max(x, y)); };

  // The sweep's events and the refinement's cuts, on the graph as it is.
  std::vector<int> earlier(std::size_t(n), 0), later(std::size_t(n), 0);
  for(const auto& e : g.arcs) ++later[std::size_t(e.first)], ++earlier[std::size_t(e.second)];
  std::set<Key> cut;
  for(const auto& c : cuts) cut.insert(key(c.first, c.second));
  struct Link
  {
    double length = 0.; // mesh edges between the two parts
    int arcs = 0;
    bool kept = false;  // some arc between them is a cut or an event
  };
  std::map<Key, Link> links;
  for(const auto& e : g.arcs)
    if(e.first != e.second) ++links[key(e.first, e.second)].arcs;

  // Areas and shared boundary lengths, summed in sweep order.
  std::vector<index> order(g.order.begin(), g.order.end());
  if(order.size() != g.owner.size()) {
    order.resize(g.owner.size());
    std::iota(order.begin(), order.end(), index(0));
  }
  const bool counts = options.measure == Part_measure::combinatorial;
  const std::vector<double> vertex_area =
    counts ? std::vector<double>(std::size_t(a.number_of_real_vertices), 1.) : internal::vertex_areas(a);
  std::vector<double> area(std::size_t(n), 0.);
  for(index v : order) {
    const index p = g.owner[std::size_t(v)];
    area[std::size_t(p)] += vertex_area[std::size_t(v)];
    for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
      const index u = a.target[*h];
      if(a.is_virtual(u) || g.owner[std::size_t(u)] == p) continue;
      const auto it = links.find(key(p, g.owner[std::size_t(u)]));
      if(it != links.end()) it->second.length += 0.5 * (counts ? 1. : a.length[std::size_t(*h >> 1)]);
    }
  }

  // Which arcs bound parts: the cuts, and the events (all, or the branches
  // that do not continue the node across the event).
  auto length_of = [&](index x, index y) { return links.find(key(x, y))->second.length; };
  std::vector<double> widest_later(std::size_t(n), 0.), second_later(std::size_t(n), 0.);
  std::vector<double> widest_earlier(std::size_t(n), 0.), second_earlier(std::size_t(n), 0.);
  auto note = [](double l, double& widest, double& second) {
    if(l > widest) second = widest, widest = l;
    else second = std::max(second, l);
  };
  for(const auto& e : g.arcs)
    if(e.first != e.second) {
      const double l = length_of(e.first, e.second);
      note(l, widest_later[std::size_t(e.first)], second_later[std::size_t(e.first)]);
      note(l, widest_earlier[std::size_t(e.second)], second_earlier[std::size_t(e.second)]);
    }
  for(const auto& e : g.arcs) {
    if(e.first == e.second) continue;
    const std::size_t s = std::size_t(e.first), t = std::size_t(e.second);
    const bool split = later[s] >= 2, merge = earlier[t] >= 2;
    bool event = split || merge;
    if(options.rule == Merge_rule::events) {
      event = event || earlier[s] + later[s] >= 3 || earlier[t] + later[t] >= 3;
    } else if(event) {
      const double l = length_of(e.first, e.second), r = options.continuation_ratio;
      // A branch that is a leaf (a limb up to its tip: the sweep ends there,
      // or starts there as in the ring expansion) never continues an event.
      const bool continues_split =
        !split || (later[t] > 0 && l == widest_later[s] && l >= r * second_later[s]);
      const bool continues_merge =
        !merge || (earlier[s] > 0 && l == widest_earlier[t] && l >= r * second_earlier[t]);
      event = !(l > 0. && continues_split && continues_merge);
    }
    Link& l = links[key(e.first, e.second)];
    l.kept = l.kept || event || cut.count(key(e.first, e.second)) > 0;
  }

  // Merge the smallest qualifying part, update, repeat.
  std::vector<index> rep(static_cast<std::size_t>(n));
  std::iota(rep.begin(), rep.end(), index(0));
  // Nodes holding a terminal or boundary end stay leaves (the ends of the skeleton keep their kind).
  std::vector<char> end(std::size_t(n), 0);
  for(index p = 0; p < n; ++p)
    end[std::size_t(p)] = g.nodes[std::size_t(p)].kind == Node_kind::terminal ||
                          g.nodes[std::size_t(p)].kind == Node_kind::boundary;
  std::vector<int> loops(std::size_t(n), 0);
  for(const auto& e : g.arcs)
    if(e.first == e.second) ++loops[std::size_t(e.first)];
  while(true) {
    // Degrees now; a merge never removes a leaf (a limb's tip keeps its own node).
    std::vector<int> degree(std::size_t(n), 0);
    for(index p = 0; p < n; ++p) degree[std::size_t(p)] = 2 * loops[std::size_t(p)];
    for(const auto& kl : links)
      degree[std::size_t(kl.first.first)] += kl.second.arcs, degree[std::size_t(kl.first.second)] += kl.second.arcs;
    // Each part's contractible neighbour with the longest boundary.
    std::vector<index> best(std::size_t(n), -1);
    std::vector<const Link*> best_link(std::size_t(n), nullptr);
    for(const auto& kl : links) {
      const Link& l = kl.second;
      if(l.arcs != 1 || !(l.length > 0.)) continue;
      const int da = degree[std::size_t(kl.first.first)], db = degree[std::size_t(kl.first.second)];
      if((da == 1 && db >= 3) || (db == 1 && da >= 3)) continue;
      if((end[std::size_t(kl.first.first)] || end[std::size_t(kl.first.second)]) && da + db - 2 > 1) continue;
      for(int side = 0; side < 2; ++side) {
        const index p = side ? kl.first.second : kl.first.first, q = side ? kl.first.first : kl.first.second;
        const index b = best[std::size_t(p)];
        if(b == -1 || l.length > best_link[std::size_t(p)]->length ||
           (l.length == best_link[std::size_t(p)]->length && q < b))
          best[std::size_t(p)] = q, best_link[std::size_t(p)] = &l;
      }
    }
    index pick = -1;
    for(index p = 0; p < n; ++p) {
      const index q = best[std::size_t(p)];
      if(q == -1) continue;
      const bool qualifies = !best_link[std::size_t(p)]->kept || area[std::size_t(p)] < fraction * area[std::size_t(q)];
      if(qualifies && (pick == -1 || area[std::size_t(p)] < area[std::size_t(pick)])) pick = p;
    }
    if(pick == -1) break;
    const index q = best[std::size_t(pick)];
    rep[std::size_t(pick)] = q;
    loops[std::size_t(q)] += loops[std::size_t(pick)];
    end[std::size_t(q)] = end[std::size_t(q)] || end[std::size_t(pick)];
    area[std::size_t(q)] += area[std::size_t(pick)];
    area[std::size_t(pick)] = 0.;
    // The links of `pick` become links of `q`.
    std::vector<std::pair<Key, Link> > moved;
    for(auto it = links.begin(); it != links.end();) {
      if(it->first.first == pick || it->first.second == pick) {
        const index other = it->first.first == pick ? it->first.second : it->first.first;
        if(other != q) moved.emplace_back(key(q, other), it->second);
        it = links.erase(it);
      } else {
        ++it;
      }
    }
    for(const auto& m : moved) {
      Link& l = links[m.first];
      l.length += m.second.length, l.arcs += m.second.arcs, l.kept = l.kept || m.second.kept;
    }
  }

  // Renumber: the survivors in their order.
  auto root = [&](index x) {
    while(rep[std::size_t(x)] != x) x = rep[std::size_t(x)];
    return x;
  };
  std::vector<index> new_id(std::size_t(n), -1);
  index count = 0;
  for(index p = 0; p < n; ++p)
    if(root(p) == p) new_id[std::size_t(p)] = count++;
  if(count == n) return to;
  for(index p = 0; p < n; ++p) to[std::size_t(p)] = new_id[std::size_t(root(p))];

  std::vector<index> rank(g.owner.size());
  for(std::size_t i = 0; i < order.size(); ++i) rank[std::size_t(order[i])] = index(i);
  std::vector<Region_node> nodes(static_cast<std::size_t>(count));
  std::vector<std::vector<Node_kind> > kinds(static_cast<std::size_t>(count));
  std::vector<index> first_rank(std::size_t(count), index(order.size()));
  for(index p = 0; p < n; ++p) {
    const Region_node& d = g.nodes[std::size_t(p)];
    const std::size_t t = std::size_t(to[std::size_t(p)]);
    Region_node& m = nodes[t];
    const bool first = kinds[t].empty();
    kinds[t].push_back(d.kind);
    m.vertices.insert(m.vertices.end(), d.vertices.begin(), d.vertices.end());
    m.born_at_seed = m.born_at_seed || d.born_at_seed;
    m.f_min = std::min(m.f_min, d.f_min), m.f_max = std::max(m.f_max, d.f_max);
    for(int k = 0; k < 3; ++k) m.sum[k] += d.sum[k];
    if(first) m.component = d.component, m.entry = d.entry;
    // The entry is the first contour of the member swept first.
    if(!d.vertices.empty() && rank[std::size_t(d.vertices.front())] < first_rank[t])
      first_rank[t] = rank[std::size_t(d.vertices.front())], m.entry = d.entry;
  }
  for(Region_node& m : nodes)
    std::sort(m.vertices.begin(), m.vertices.end(),
              [&](index x, index y) { return rank[std::size_t(x)] < rank[std::size_t(y)]; });

  // Arcs (and their drawings, if the builder gave some), in their order.
  const bool own_points = g.node_points.size() == g.nodes.size();
  const bool own_polylines = g.arc_polylines.size() == g.arcs.size();
  std::vector<std::pair<Index, Index> > arcs;
  std::vector<std::vector<Vec3> > polylines;
  std::vector<std::size_t> degree(std::size_t(count), 0);
  for(std::size_t i = 0; i < g.arcs.size(); ++i) {
    const auto& e = g.arcs[i];
    const Index s = to[std::size_t(e.first)], t = to[std::size_t(e.second)];
    if(s == t && e.first != e.second) continue; // the contracted arc (a loop of the builder stays)
    arcs.emplace_back(s, t);
    ++degree[std::size_t(s)], ++degree[std::size_t(t)];
    if(own_polylines) {
      std::vector<Vec3> line = g.arc_polylines[i];
      // An arc re-attached to a merged node still starts and ends at a node point.
      if(own_points && root(e.first) != e.first) line.insert(line.begin(), g.node_points[std::size_t(root(e.first))]);
      if(own_points && root(e.second) != e.second) line.push_back(g.node_points[std::size_t(root(e.second))]);
      polylines.push_back(std::move(line));
    }
  }
  std::vector<Vec3> points;
  if(own_points)
    for(index p = 0; p < n; ++p)
      if(root(p) == p) points.push_back(g.node_points[std::size_t(p)]);
  for(std::size_t t = 0; t < nodes.size(); ++t)
    nodes[t].kind = kinds[t].size() == 1 ? kinds[t][0] : internal::merged_kind(kinds[t], degree[t]);

  g.nodes = std::move(nodes);
  g.arcs = std::move(arcs);
  g.node_points = std::move(points);
  g.arc_polylines = std::move(polylines);
  for(Index& o : g.owner) o = to[std::size_t(o)];
  for(Contour_record& r : g.contours)
    if(r.node >= 0 && r.node < n) r.node = to[std::size_t(r.node)];
  return to;
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SEGMENTATION_MERGE_PARTS_H
