// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The topological ring expansion of Mortara and Patane 2002 (section 5;
// SPEC section 2 steps 3-4) as a visitor of the contour sweep, on indices.
//
// The fronts start at every feature point at once and advance in increasing
// distance to the closest one; with `Ring_distance` that distance is the ring
// index.  The sweep engine reports, vertex by vertex, how its contours (the
// curves between swept and unswept vertices) merge, split and vanish.  This
// visitor groups the vertices of one value into one *step*: with integer
// ring distances, a step is one ring level, and the order in which the
// engine sweeps the vertices of a level (by index) is invisible in the result.
//
// One step, per connected group of what it touched (the contours alive
// before it, the vertices it sweeps, the contours alive after it; the
// vertices of one group are one ring of the paper): p ring sets enter the
// group and c contours leave it.
//   p = 1, c = 1   the ring set goes on through this ring;
//   p = 1, c = 0   the ring set terminates;
//   otherwise      a branching node: union (p >= 2), split (c >= 2), both
//                  (a saddle); the p ring sets end there and c new ones start.
// A group can also hold a whole handle (the engine's events inside one step
// form a cycle); its genus, counted from the Euler characteristic of the
// swept band, becomes loops at its node, so that the graph keeps exactly
// `genus` independent cycles on a closed orientable surface.
//
// Then, as the paper says (5.2), a ring set that terminates produces no
// branch: it is removed, as is a split whose branches all terminate (its
// incoming ring set then terminates too), and a split left with a single
// branch is no branching node (its two ring sets become one).

#ifndef REEB_SKELETON_SWEEP_INTERNAL_RING_EXPANSION_BUILDER_H
#define REEB_SKELETON_SWEEP_INTERNAL_RING_EXPANSION_BUILDER_H

#include <Reeb_skeleton/Skeleton.h>
#include <Reeb_skeleton/Sweep/Contour_sweep_engine.h>
#include <Reeb_skeleton/Sweep/internal/Dual_reeb_graph_builder.h>
#include <Reeb_skeleton/internal/Graph_distances.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// What the ring expansion saw: the engine's events and what became of them.
struct Ring_expansion_statistics
{
  std::size_t steps = 0;            ///< sweep steps (ring levels with `Ring_distance`)
  std::size_t engine_events = 0;    ///< merges, splits, merge-splits and vanishings of the engine
  std::size_t branchings = 0;       ///< groups that made a branching node (before pruning)
  std::size_t terminations = 0;     ///< ring sets that terminated
  std::size_t pruned_splits = 0;    ///< splits removed because every branch terminated
  std::size_t contracted_splits = 0; ///< splits left with one branch
  std::size_t loops = 0;            ///< handles swept within one step (loops at a node)
  std::size_t inconsistent = 0;     ///< groups whose Euler count did not fit (never expected)
};

class Ring_expansion_visitor : public Default_contour_sweep_visitor
{
public:
  typedef Mesh_arrays::index index;
  typedef Contour_centroid_moment::value_type Moment;

  /// `order`: the sweep function; `representative[v]`: v is a feature point
  /// (its node is `terminal`; other seeds give `root` nodes); `whole_steps`:
  /// group the vertices of equal value (false: every vertex is a step, the
  /// engine's raw events, ties broken by vertex index).
  Ring_expansion_visitor(const Mesh_arrays& a, const std::vector<double>& order,
                         const std::vector<char>& representative, bool whole_steps, bool record)
    : a_(a), f_(order), representative_(representative), whole_steps_(whole_steps), record_(record),
      owner_ref_(a.number_of_real_vertices, none)
  {}

  // ---- engine events -------------------------------------------------------
  template <class Engine> void start_contour(index v, index c, const Engine& e)
  {
    open_step(v, e);
    label(c);
    const index g = new_group();
    add_seed(v, g, e.component(v));
    groups_[g].dchi += 1;
    stamp(c, g);
    alive_[c] = 1;
    step_vertices_.emplace_back(v, g);
    record(v, -1, e);
  }

  template <class Engine> void examine_vertex(index v, const std::vector<index>& cs, const Engine& e)
  {
    open_step(v, e);
    index g = -1;
    for(index c : cs) {
      const index gc = touch(c);
      g = g == -1 ? gc : unite(g, gc);
    }
    if(representative_[v]) add_seed(v, g, e.component(v)); // a feature point next to another
    groups_[g].dchi += euler_change(v, e);
    step_vertices_.emplace_back(v, g);
    record(v, cs.size() == 1 ? cs[0] : -1, e);
  }

  template <class Engine> void merge(index, const std::vector<index>& old, index c, const Engine&)
  {
    ++stats_.engine_events;
    const index g = find(group_of_[old[0]]);
    for(index o : old) alive_[o] = 0;
    label(c);
    stamp(c, g);
    alive_[c] = 1;
  }

  template <class Engine> void split(index, index c, const std::vector<index>& parts, const Engine&)
  {
    ++stats_.engine_events;
    const index g = find(group_of_[c]);
    alive_[c] = 0;
    for(index p : parts) label(p), stamp(p, g), alive_[p] = 1;
  }

  template <class Engine>
  void merge_split(index, const std::vector<index>& old, const std::vector<index>& parts, const Engine&)
  {
    ++stats_.engine_events;
    const index g = find(group_of_[old[0]]);
    for(index o : old) alive_[o] = 0;
    for(index p : parts) label(p), stamp(p, g), alive_[p] = 1;
  }

  template <class Engine> void vanish(index, index c, const Engine&)
  {
    ++stats_.engine_events;
    alive_[c] = 0;
  }

  template <class Engine> void finish_contour(index c, const Engine& e)
  {
    close_step(e);
    // The ring set reaches a hole of the mesh: it ends at a boundary node.
    const index s = set_of_[c];
    const index n = new_node(Node_kind::boundary, sets_[s].samples.empty() ? nodes_[sets_[s].start].point
                                                                          : sets_[s].samples.back(),
                             nodes_[sets_[s].start].component);
    nodes_[n].value_vertex = sets_[s].last_vertex;
    end_set(s, n);
  }

  /// After the sweep: closes the last step and builds the graph.
  template <class Engine>
  void finish(const Engine& e, const std::vector<double>& function, Region_graph& g)
  {
    close_step(e);
    prune_and_contract();
    output(e, function, g);
  }

  const Ring_expansion_statistics& statistics() const { return stats_; }

private:
  static constexpr index none = -1;

  struct Node_rec
  {
    Node_kind kind = Node_kind::branch;
    Vec3 point = {{0., 0., 0.}};
    index component = 0;
    index value_vertex = none; // a vertex for the function range of a node that owns none
    std::vector<index> in, out; // ring sets
    index loops = 0;
    bool seed = false, removed = false, contracted = false;
  };
  struct Set_rec
  {
    index start = none, end = none;
    bool terminated = false;
    index alias = none;        // contracted into this set
    index last_vertex = none;
    std::vector<Vec3> samples; // centroid of its contour after every step
  };
  struct Group
  {
    index parent;
    int dchi = 0;   // change of the Euler characteristic of the swept region
    index born = 0; // ring sets started at feature points in this group
    Vec3 sum = {{0., 0., 0.}};
    index count = 0;
  };

  // ---- contours and groups of one step ---------------------------------------
  void label(index c)
  {
    if(std::size_t(c) < alive_.size()) return;
    const std::size_t n = std::max<std::size_t>(2 * alive_.size(), std::size_t(c) + 1);
    alive_.resize(n, 0);
    set_of_.resize(n, none);
    group_of_.resize(n, none);
    stamp_.resize(n, none);
  }
  void stamp(index c, index g)
  {
    if(stamp_[c] != step_) stamp_[c] = step_, touched_.push_back(c);
    group_of_[c] = g;
  }
  /// The group of contour c in this step; a contour met for the first time
  /// was alive before the step: its ring set enters the group.
  index touch(index c)
  {
    label(c);
    if(stamp_[c] == step_) return find(group_of_[c]);
    CGAL_assertion(set_of_[c] != none); // alive since an earlier step, which gave it its ring set
    const index g = new_group();
    stamp(c, g);
    alive_[c] = 1;
    step_parents_.emplace_back(g, set_of_[c]);
    return g;
  }
  index new_group()
  {
    groups_.push_back(Group{index(groups_.size())});
    return index(groups_.size()) - 1;
  }
  index find(index g)
  {
    while(groups_[g].parent != g) g = groups_[g].parent = groups_[groups_[g].parent].parent;
    return g;
  }
  index unite(index x, index y)
  {
    x = find(x), y = find(y);
    if(x == y) return x;
    if(y < x) std::swap(x, y);
    groups_[y].parent = x;
    groups_[x].dchi += groups_[y].dchi;
    groups_[x].born += groups_[y].born;
    return x;
  }
  void add_seed(index v, index g, index component)
  {
    const index n = new_node(representative_[v] ? Node_kind::terminal : Node_kind::root, a_.point[v], component);
    nodes_[n].seed = true;
    const index s = new_set(n);
    groups_[g].born += 1;
    step_parents_.emplace_back(g, s);
  }

  /// 1 - (number of arcs of swept vertices in the link of v), or 1 when the
  /// whole link is swept: how sweeping v changes the Euler characteristic.
  template <class Engine> int euler_change(index v, const Engine& e) const
  {
    const index* b = a_.out_halfedges_begin(v);
    const index* end = a_.out_halfedges_end(v);
    int runs = 0;
    bool all = true;
    bool prev = e.is_visited(a_.target[*(end - 1)]);
    for(const index* h = b; h != end; ++h) {
      const bool cur = e.is_visited(a_.target[*h]);
      if(cur && !prev) ++runs;
      all = all && cur;
      prev = cur;
    }
    return all ? 1 : 1 - runs;
  }

  template <class Engine> void record(index v, index c, const Engine& e)
  {
    if(!record_) return;
    Contour_record r;
    r.vertex = v;
    if(c != -1) {
      const Moment& m = e.contour_moment(c);
      r.size = m.count;
      r.simple = e.is_simple(c);
      if(m.count > 0) {
        r.centroid = {{m.x / m.count, m.y / m.count, m.z / m.count}};
        r.mean_scalar = m.scalar / m.count;
      }
    }
    records_.push_back(r);
  }

  // ---- nodes and ring sets -------------------------------------------------
  index new_node(Node_kind k, const Vec3& p, index component)
  {
    nodes_.emplace_back();
    nodes_.back().kind = k, nodes_.back().point = p, nodes_.back().component = component;
    return index(nodes_.size()) - 1;
  }
  index new_set(index start)
  {
    sets_.emplace_back();
    sets_.back().start = start;
    nodes_[start].out.push_back(index(sets_.size()) - 1);
    return index(sets_.size()) - 1;
  }
  void end_set(index s, index n)
  {
    sets_[s].end = n;
    nodes_[n].in.push_back(s);
  }
  index alias(index s)
  {
    while(sets_[s].alias != none) s = sets_[s].alias;
    return s;
  }

  // ---- steps -----------------------------------------------------------------
  template <class Engine> void open_step(index v, const Engine& e)
  {
    const index c = e.component(v);
    if(open_ && whole_steps_ && c == component_ && f_[v] == value_) return;
    close_step(e);
    open_ = true;
    component_ = c, value_ = f_[v];
    ++step_;
  }

  template <class Engine> void close_step(const Engine& e)
  {
    if(!open_) return;
    open_ = false;
    ++stats_.steps;
    // Dense numbering of the groups of this step, in order of creation.
    std::vector<index>& local = scratch_local_;
    local.assign(groups_.size(), none);
    index n_groups = 0;
    for(index g = 0; g < index(groups_.size()); ++g)
      if(find(g) == g) local[g] = n_groups++;
    std::vector<std::vector<index> > parents(n_groups), children(n_groups), ring(n_groups);
    for(const auto& ps : step_parents_) parents[local[find(ps.first)]].push_back(ps.second);
    for(index c : touched_)
      if(alive_[c]) children[local[find(group_of_[c])]].push_back(c);
    for(const auto& vg : step_vertices_) {
      const index g = find(vg.second);
      ring[local[g]].push_back(vg.first);
      for(int k = 0; k < 3; ++k) groups_[g].sum[k] += a_.point[vg.first][k];
      groups_[g].count += 1;
    }

    for(index g = 0; g < index(groups_.size()); ++g) {
      if(local[g] == none) continue;
      const Group& gr = groups_[g];
      const std::vector<index>& in = parents[local[g]];
      const std::vector<index>& out = children[local[g]];
      const std::vector<index>& vs = ring[local[g]];
      CGAL_assertion(!in.empty() && gr.count > 0);
      const Vec3 centre = {{gr.sum[0] / gr.count, gr.sum[1] / gr.count, gr.sum[2] / gr.count}};
      // The swept band is a connected surface with (p - born) + c boundary
      // curves: chi = 2 - 2 genus - curves.
      const int twice_genus = 2 - (int(in.size()) - int(gr.born)) - int(out.size()) - gr.dchi;
      index loops = 0;
      if(twice_genus > 0 && twice_genus % 2 == 0) loops = twice_genus / 2;
      else if(twice_genus != 0) ++stats_.inconsistent;

      if(in.size() == 1 && out.size() <= 1 && loops == 0) { // the ring set goes on, or terminates
        const index s = in[0];
        own(vs, s);
        if(out.empty()) {
          sets_[s].terminated = true;
          ++stats_.terminations;
        } else {
          sets_[s].samples.push_back(contour_centroid(e, out[0], centre));
          set_of_[out[0]] = s;
        }
        continue;
      }
      // A branching node at the centre of mass of the ring.
      ++stats_.branchings;
      const index n = new_node(in.size() >= 2 && out.size() >= 2 ? Node_kind::saddle : Node_kind::branch, centre,
                               component_);
      nodes_[n].loops = loops;
      stats_.loops += std::size_t(loops);
      for(index s : in) end_set(s, n);
      // A split's ring is the last ring of the set that splits (the paper's
      // children start at the next ring); a union's ring is the first of the
      // new ring set, which the node owns.
      if(in.size() == 1 && out.size() >= 2) own(vs, in[0]);
      else own_by_node(vs, n);
      for(index c : out) {
        const index s = new_set(n);
        sets_[s].samples.push_back(contour_centroid(e, c, centre));
        sets_[s].last_vertex = vs.back();
        set_of_[c] = s;
      }
    }
    groups_.clear();
    touched_.clear();
    step_parents_.clear();
    step_vertices_.clear();
  }

  template <class Engine> static Vec3 contour_centroid(const Engine& e, index c, const Vec3& fallback)
  {
    const Moment& m = e.contour_moment(c);
    if(m.count == 0) return fallback; // a contour that only runs into holes
    return {{m.x / m.count, m.y / m.count, m.z / m.count}};
  }
  void own(const std::vector<index>& vs, index s)
  {
    for(index v : vs) owner_ref_[v] = s;
    if(!vs.empty()) sets_[s].last_vertex = vs.back();
  }
  void own_by_node(const std::vector<index>& vs, index n)
  {
    for(index v : vs) owner_ref_[v] = -2 - n;
    if(!vs.empty()) nodes_[n].value_vertex = vs.back();
  }

  // ---- the paper's termination ---------------------------------------------
  bool is_split(const Node_rec& n) const
  {
    return !n.seed && n.kind == Node_kind::branch && n.loops == 0 && n.in.size() == 1;
  }

  void prune_and_contract()
  {
    // A split whose branches all terminate is no branching: its ring set
    // terminates there.  Later nodes first, so that the deadness of a split's
    // branches is known when it is examined.
    for(index i = index(nodes_.size()) - 1; i >= 0; --i) {
      Node_rec& n = nodes_[i];
      if(!is_split(n)) continue;
      bool all = true;
      for(index s : n.out) all = all && sets_[s].terminated;
      if(!all) continue;
      n.removed = true;
      sets_[n.in[0]].terminated = true;
      ++stats_.pruned_splits;
    }
    // A split left with one branch that goes on: its two ring sets are one.
    for(index i = 0; i < index(nodes_.size()); ++i) {
      Node_rec& n = nodes_[i];
      if(n.removed || !is_split(n)) continue;
      index live = none, count = 0;
      for(index s : n.out)
        if(!sets_[s].terminated) live = s, ++count;
      if(count != 1) continue;
      const index into = alias(n.in[0]);
      Set_rec& a = sets_[into];
      Set_rec& b = sets_[live];
      b.alias = into;
      a.end = b.end;
      a.samples.insert(a.samples.end(), b.samples.begin(), b.samples.end());
      b.samples.clear();
      n.contracted = true;
      ++stats_.contracted_splits;
    }
  }

  // ---- output ------------------------------------------------------------------
  template <class Engine> void output(const Engine& e, const std::vector<double>& function, Region_graph& g)
  {
    // Final node numbers, in order of creation.  A removed or contracted
    // node hands its vertices to the node its incoming ring set belongs to
    // (created earlier, so already resolved).
    std::vector<index> final_of(nodes_.size(), none);
    index count = 0;
    for(std::size_t i = 0; i < nodes_.size(); ++i) {
      const Node_rec& n = nodes_[i];
      if(!n.removed && !n.contracted) final_of[i] = count++;
      else final_of[i] = final_of[sets_[alias(n.in[0])].start];
    }
    // Every vertex belongs to the node where its ring set starts.
    g.owner.assign(a_.number_of_real_vertices, none);
    for(index v = 0; v < a_.number_of_real_vertices; ++v) {
      const index r = owner_ref_[v];
      CGAL_assertion(r != none);
      g.owner[v] = r >= 0 ? final_of[sets_[alias(r)].start] : final_of[-2 - r];
    }

    g.nodes.assign(std::size_t(count), Region_node());
    g.node_points.assign(std::size_t(count), Vec3{{0., 0., 0.}});
    for(std::size_t i = 0; i < nodes_.size(); ++i) {
      const Node_rec& n = nodes_[i];
      if(n.removed || n.contracted) continue;
      Region_node& d = g.nodes[final_of[i]];
      d.kind = n.kind;
      if(n.kind == Node_kind::saddle || n.kind == Node_kind::branch) {
        // Kinds by the arcs that remain: a union whose outgoing ring sets all
        // terminated is a plain branching node, no saddle.
        std::size_t in = 0, out = 0;
        for(index s : n.in) in += !sets_[alias(s)].terminated;
        for(index s : n.out) out += !sets_[s].terminated;
        d.kind = in >= 2 && out >= 2 ? Node_kind::saddle : Node_kind::branch;
      }
      d.component = n.component;
      d.born_at_seed = n.seed && n.kind == Node_kind::root; // no feature point: not a part's cross-sections
      d.entry = n.point;
      g.node_points[final_of[i]] = n.point;
      if(n.value_vertex != none) d.f_min = d.f_max = function[n.value_vertex];
    }
    g.order = e.order();
    for(index v : g.order) {
      Region_node& d = g.nodes[g.owner[v]];
      if(d.vertices.empty()) d.f_min = std::numeric_limits<double>::infinity(), d.f_max = -d.f_min;
      d.vertices.push_back(v);
      d.f_min = std::min(d.f_min, function[v]), d.f_max = std::max(d.f_max, function[v]);
      for(int k = 0; k < 3; ++k) d.sum[k] += a_.point[v][k];
    }

    // One arc per ring set that does not terminate, drawn through the
    // centroids of its contours; loops for the handles swept within a step.
    for(std::size_t s = 0; s < sets_.size(); ++s) {
      const Set_rec& r = sets_[s];
      if(r.alias != none || r.terminated || r.end == none) continue;
      const index from = final_of[r.start], to = final_of[r.end];
      g.arcs.emplace_back(from, to);
      std::vector<Vec3> line(1, g.node_points[from]);
      decimate(r.samples, line);
      line.push_back(g.node_points[to]);
      g.arc_polylines.push_back(std::move(line));
    }
    for(std::size_t i = 0; i < nodes_.size(); ++i)
      for(index k = 0; !nodes_[i].removed && !nodes_[i].contracted && k < nodes_[i].loops; ++k) {
        g.arcs.emplace_back(final_of[i], final_of[i]);
        g.arc_polylines.push_back({g.node_points[final_of[i]], g.node_points[final_of[i]]});
      }

    // A node that owns no vertex and has no value vertex (a ring set that
    // reached a hole before sweeping any) takes the values of a neighbour:
    // every node has a finite range.
    for(bool changed = true; changed;) {
      changed = false;
      for(const auto& arc : g.arcs) {
        Region_node& x = g.nodes[arc.first];
        Region_node& y = g.nodes[arc.second];
        const bool fx = x.f_min <= x.f_max, fy = y.f_min <= y.f_max;
        if(fx != fy) {
          Region_node& to = fx ? y : x;
          const Region_node& from = fx ? x : y;
          to.f_min = to.f_max = from.f_max;
          changed = true;
        }
      }
    }

    if(record_) {
      for(Contour_record& r : records_) r.node = g.owner[r.vertex];
      g.contours = std::move(records_);
    }
  }

  /// At most `max_samples` evenly spaced samples (always the last): with a
  /// continuous distance every vertex is a step.
  static void decimate(const std::vector<Vec3>& samples, std::vector<Vec3>& out)
  {
    const std::size_t max_samples = 62, n = samples.size();
    if(n <= max_samples) {
      out.insert(out.end(), samples.begin(), samples.end());
      return;
    }
    for(std::size_t i = 1; i <= max_samples; ++i) out.push_back(samples[(i * n) / max_samples - 1]);
  }

  const Mesh_arrays& a_;
  const std::vector<double>& f_;
  const std::vector<char>& representative_;
  bool whole_steps_, record_;

  std::vector<Node_rec> nodes_;
  std::vector<Set_rec> sets_;
  std::vector<index> owner_ref_; // per real vertex: its ring set (>= 0) or -2 - its node
  std::vector<Contour_record> records_;
  Ring_expansion_statistics stats_;

  // per contour label
  std::vector<char> alive_;
  std::vector<index> set_of_, group_of_, stamp_;

  // the open step
  bool open_ = false;
  index component_ = none, step_ = 0;
  double value_ = 0.;
  std::vector<Group> groups_;
  std::vector<index> touched_;
  std::vector<std::pair<index, index> > step_parents_;  // (group, ring set)
  std::vector<std::pair<index, index> > step_vertices_; // (vertex, group)
  std::vector<index> scratch_local_;
};

/// Runs the sweep of `order` from `seeds` and builds the ring expansion
/// graph on indices.  `representative[v]` marks the feature points among the
/// seeds; `function` (per real vertex) gives the nodes' function ranges;
/// `scalar` (optional) is averaged over the contours recorded when
/// `record_contours` is set.
inline Region_graph build_ring_expansion_graph(const Mesh_arrays& a, const std::vector<double>& order,
                                              const std::vector<Mesh_arrays::index>& seeds,
                                              const std::vector<char>& representative,
                                              const std::vector<double>& function, bool whole_steps = true,
                                              const std::vector<double>* scalar = nullptr,
                                              bool record_contours = false,
                                              const std::function<void(double)>& progress = {},
                                              Ring_expansion_statistics* statistics = nullptr)
{
  Region_graph g;
  Contour_centroid_moment moment;
  moment.scalar = scalar;
  Contour_sweep_engine<Contour_centroid_moment> engine(a, order, moment);
  Ring_expansion_visitor visitor(a, order, representative, whole_steps, record_contours);
  engine.run(visitor, seeds, progress);
  visitor.finish(engine, function, g);
  if(statistics) *statistics = visitor.statistics();
  return g;
}

/// The sweep order and seeds of the ring expansion: the distance to the
/// closest feature point, from all of them at once.  A component without a
/// feature point starts at its vertex of lowest distance (the composed
/// methods measure it from a fallback source, see `mapping_sources()`), or,
/// when the distance is infinite there, is swept in ring order from its
/// vertex of lowest index; either way from a `root` node.  A vertex the
/// distance did not reach goes last.
inline void ring_expansion_order(const Mesh_arrays& a, const std::vector<Mesh_arrays::index>& feature_points,
                                 const std::vector<double>& distance, std::vector<double>& order,
                                 std::vector<Mesh_arrays::index>& seeds, std::vector<char>& representative)
{
  typedef Mesh_arrays::index index;
  const index n = a.number_of_real_vertices;
  order.assign(distance.begin(), distance.begin() + n);
  seeds = feature_points;
  representative.assign(n, 0);
  for(index s : feature_points) representative[s] = 1;
  std::vector<index> comp;
  const index nc = connected_components(a, comp);
  std::vector<char> has(nc, 0);
  for(index s : feature_points) has[comp[s]] = 1;
  // Components without a feature point and without a finite distance.
  for(index v = 0; v < n; ++v)
    if(std::isfinite(distance[v])) has[comp[v]] = 1;
  std::vector<index> fallback;
  for(index v = 0; v < n; ++v)
    if(!has[comp[v]]) has[comp[v]] = 1, fallback.push_back(v);
  if(!fallback.empty()) {
    std::vector<double> d;
    edge_count_distance(a, fallback, d);
    for(index v = 0; v < n; ++v)
      if(!std::isfinite(order[v])) order[v] = d[v];
    seeds.insert(seeds.end(), fallback.begin(), fallback.end());
  }
  double top = 0.;
  for(double x : order)
    if(std::isfinite(x)) top = std::max(top, x);
  for(double& x : order)
    if(!std::isfinite(x)) x = top + 1.;
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SWEEP_INTERNAL_RING_EXPANSION_BUILDER_H
