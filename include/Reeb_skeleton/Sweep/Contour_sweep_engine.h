// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The contour sweep: Algorithm 1 of Tierny et al. 2006 as a reusable engine.
//
// A front advances over the mesh in the order of a vertex function, from one
// or several seeds; the visited vertices V_t grow one at a time, always taking
// the unvisited front vertex of lowest value (ties by vertex index).  The
// *contours* are the connected components of the interface between visited
// and unvisited vertices: the closed curves that cross every mesh edge with
// exactly one visited end.  Their splits, merges and vanishings are reported
// to a visitor, in the Boost Graph Library's visitor idiom.
//
// Resolution of the paper's definition (documented in doc/contour_sweep.md):
// the paper's contour is a connected component of the candidate set C_d
// (unvisited vertices adjacent to V_t) under mesh edges.  Where two level
// curves come within one edge of each other that definition fuses them, and
// the number of cycles of the graph may then differ from the genus.  The
// interface curves used here are always disjoint simple closed curves (holes
// are capped by virtual vertices); every topological change happens in the
// star of the swept vertex; and on a closed orientable surface the merges add
// up to exactly the genus.  Their vertex sets are the paper's contours
// wherever curves do not touch.
//
// Cost.  The paper recomputes the component of every contour at every step
// (O(n^2)).  Here each crossing edge carries the label of its curve in a
// union-find structure.  Sweeping v looks only at its star: its link splits
// into k visited and k unvisited arcs.  k = 1 is a regular step (the curve
// keeps its label, O(deg v)).  k >= 2 is the only place the topology can
// change: if the k visited arcs lie on k different curves they merge
// (a union); if two arcs lie on the same curve it splits, and two walks
// along the curve, started on both sides and advanced in turn, stop after
// the smaller side, which gets a new label.  Only k >= 3 with repeated curves
// (a degenerate "monkey" saddle) walks the curves in full.

#ifndef REEB_SKELETON_SWEEP_CONTOUR_SWEEP_ENGINE_H
#define REEB_SKELETON_SWEEP_CONTOUR_SWEEP_ENGINE_H

#include <Reeb_skeleton/Mesh_arrays.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <queue>
#include <stdexcept>
#include <utility>
#include <vector>

namespace Reeb_skeleton {

/// Moment that accumulates nothing (the default).
struct No_contour_moment
{
  struct value_type
  {
    value_type& operator+=(const value_type&) { return *this; }
    value_type& operator-=(const value_type&) { return *this; }
  };
  value_type operator()(const Mesh_arrays&, Index) const { return {}; }
};

/// Visitor with every event of the sweep as a no-op; derive from it and
/// override what you need (static polymorphism: no virtual functions).
/// `Engine` is the `Contour_sweep_engine` that calls it, for queries.
struct Default_contour_sweep_visitor
{
  typedef Index index;
  /// Seed `v` is swept with no visited neighbour: contour `c` is born around it.
  template <class Engine> void start_contour(index /*v*/, index /*c*/, const Engine&) {}
  /// Before sweeping `v`: `contours` are the contours through `v`
  /// (the paper's discrete contour delta(v); several at a merge).
  template <class Engine> void examine_vertex(index /*v*/, const std::vector<index>& /*contours*/, const Engine&) {}
  /// After sweeping `v`, when the contours through it merged into `c`.
  template <class Engine> void merge(index /*v*/, const std::vector<index>& /*old*/, index /*c*/, const Engine&) {}
  /// After sweeping `v`, when contour `c` split into `parts`.
  template <class Engine> void split(index /*v*/, index /*c*/, const std::vector<index>& /*parts*/, const Engine&) {}
  /// After sweeping `v` at a degenerate saddle: several contours became several others.
  template <class Engine> void merge_split(index /*v*/, const std::vector<index>& /*old*/, const std::vector<index>& /*parts*/, const Engine&) {}
  /// After sweeping `v`, a local maximum of the sweep: contour `c` vanished.
  template <class Engine> void vanish(index /*v*/, index /*c*/, const Engine&) {}
  /// After the last vertex of a component: contour `c` remains around a
  /// boundary of the mesh (it ends at the hole).
  template <class Engine> void finish_contour(index /*c*/, const Engine&) {}
  /// After sweeping `v` (and its other event, if any): the step closed `n`
  /// handles of the swept region that the merges of its contours do not
  /// count (a degenerate saddle, where the link of `v` meets one contour
  /// along three or more arcs; see doc/contour_sweep.md).  `c` is a contour
  /// through `v` after the step.  A faithful Reeb graph gets `n` independent
  /// cycles there.
  template <class Engine> void loops(index /*v*/, index /*c*/, index /*n*/, const Engine&) {}
  /// Every vertex, after the events of its step.
  template <class Engine> void finish_vertex(index /*v*/, const Engine&) {}
};

/// The sweep on the index arrays of a mesh.  `Moment` is a function object
/// `value_type operator()(const Mesh_arrays&, index h)` giving the
/// contribution of crossing halfedge `h` (from a visited to an unvisited
/// vertex) to an additive per-contour quantity, e.g. a sum of points for
/// centroids; the engine keeps the sum over every contour.
template <class Moment = No_contour_moment>
class Contour_sweep_engine
{
public:
  typedef Mesh_arrays::index index;
  typedef typename Moment::value_type Moment_value;

  /// `track_simplicity = false` skips the bookkeeping behind `is_simple()`
  /// (a few per cent of the sweep's time) when no visitor asks for it.
  Contour_sweep_engine(const Mesh_arrays& a, const std::vector<double>& f, Moment moment = Moment(),
                       bool track_simplicity = true)
    : a_(a), f_(f), moment_(std::move(moment)), track_simplicity_(track_simplicity),
      visited_(a.number_of_vertices, 0), in_front_(a.number_of_vertices, 0),
      label_(a.number_of_halfedges(), -1), irregular_edge_(a.number_of_halfedges(), 0)
  {
    if(track_simplicity_) {
      runs_.assign(a.number_of_vertices, 0);
      link_visited_.assign(a.number_of_vertices, 0);
    }
    CGAL_precondition(f.size() >= std::size_t(a.number_of_real_vertices));
  }

  /// Sweeps every connected component, one after the other in order of their
  /// smallest vertex.  `seeds` (any order) start the fronts; a component with
  /// no seed starts at its vertex of lowest value (ties: lowest index).
  /// `progress(fraction)` is called every 65536 vertices when set.
  template <class Visitor>
  void run(Visitor& vis, const std::vector<index>& seeds = {},
           const std::function<void(double)>& progress = {})
  {
    const index n = a_.number_of_real_vertices;
    const index nc = connected_components(a_, component_);

    std::vector<std::vector<index> > seeds_of(nc);
    for(index s : seeds) seeds_of[component_[s]].push_back(s);
    std::vector<index> lowest(nc, -1);
    for(index v = 0; v < n; ++v) {
      index& l = lowest[component_[v]];
      if(l == -1 || f_[v] < f_[l]) l = v; // strict: ties keep the lower index
    }

    order_.clear();
    order_.reserve(n);
    for(index c = 0; c < nc; ++c) {
      std::vector<index>& s = seeds_of[c];
      if(s.empty()) s.push_back(lowest[c]);
      std::sort(s.begin(), s.end());
      s.erase(std::unique(s.begin(), s.end()), s.end());
      for(index v : s) push(v);
      while(!heap_.empty()) {
        const index v = heap_.top().second;
        heap_.pop();
        sweep(v, vis);
        order_.push_back(v);
        if(progress && (order_.size() & 0xFFFF) == 0) progress(double(order_.size()) / double(n));
      }
      // What is left are contours around the holes of this component.
      std::vector<index> alive;
      for(index z = n; z < a_.number_of_vertices; ++z)
        if(component_[z] == c)
          for(const index* h = a_.out_halfedges_begin(z); h != a_.out_halfedges_end(z); ++h)
            if(label_[*h ^ 1] != -1) alive.push_back(find(label_[*h ^ 1]));
      std::sort(alive.begin(), alive.end());
      alive.erase(std::unique(alive.begin(), alive.end()), alive.end());
      for(index k : alive) vis.finish_contour(k, *this);
    }
    if(progress) progress(1.);
  }

  // ---- queries, valid during the visitor's calls ----------------------------
  /// Number of mesh edges the contour crosses.
  index contour_size(index c) const { return size_[c]; }
  /// The additive moment of the contour.
  const Moment_value& contour_moment(index c) const { return sum_[c]; }
  /// A contour is *simple* when no unvisited vertex on it is touched by the
  /// visited region along two separate arcs of its link and it does not run
  /// through a hole: its vertex loop is then a cycle in which every vertex
  /// has degree two, the paper's "closed contour".  Only holes are seen when
  /// the engine was built with `track_simplicity = false`.
  bool is_simple(index c) const { return irregular_[c] == 0; }
  bool is_visited(index v) const { return visited_[v] != 0; }
  /// The vertices in the order they were swept.
  const std::vector<index>& order() const { return order_; }
  /// Connected component of a vertex (numbered by their smallest vertex).
  index component(index v) const { return component_[v]; }
  const std::vector<index>& components() const { return component_; }
  const Mesh_arrays& arrays() const { return a_; }
  const std::vector<double>& function() const { return f_; }

  /// The crossing halfedge that follows `h` along its contour.
  index next_crossing(index h) const
  {
    const index hn = a_.next[h];
    return visited_[a_.target[hn]] ? (hn ^ 1) : (a_.next[hn] ^ 1);
  }

private:
  typedef std::pair<double, index> Entry;

  void push(index v)
  {
    if(in_front_[v] || a_.is_virtual(v)) return;
    in_front_[v] = 1;
    heap_.emplace(f_[v], v);
  }

  // ---- union-find over contour labels, with per-root statistics -------------
  index make_contour()
  {
    parent_.push_back(index(parent_.size()));
    size_.push_back(0);
    irregular_.push_back(0);
    sum_.emplace_back();
    return index(parent_.size()) - 1;
  }
  index find(index c) const
  {
    while(parent_[c] != c) c = parent_[c] = parent_[parent_[c]];
    return c;
  }
  index unite(index x, index y)
  {
    x = find(x), y = find(y);
    if(x == y) return x;
    if(size_[x] < size_[y]) std::swap(x, y);
    parent_[y] = x;
    size_[x] += size_[y];
    irregular_[x] += irregular_[y];
    sum_[x] += sum_[y];
    return x;
  }
  void add_edge(index h, index c)
  {
    label_[h] = c;
    size_[c] += 1;
    sum_[c] += moment_(a_, h);
    // An edge into a hole's virtual vertex keeps its contour from being simple.
    irregular_edge_[h] = a_.is_virtual(a_.target[h]) ? 1 : 0;
    irregular_[c] += irregular_edge_[h];
  }
  void remove_edge(index h)
  {
    const index c = find(label_[h]);
    size_[c] -= 1;
    sum_[c] -= moment_(a_, h);
    irregular_[c] -= irregular_edge_[h];
    label_[h] = -1;
  }
  void move_edge(index h, index from, index to)
  {
    const Moment_value m = moment_(a_, h);
    size_[from] -= 1, size_[to] += 1;
    sum_[from] -= m, sum_[to] += m;
    irregular_[from] -= irregular_edge_[h], irregular_[to] += irregular_edge_[h];
    label_[h] = to;
  }

  /// Keeps `runs_[u]`, the number of maximal runs of visited vertices in the
  /// cyclic link of the unvisited real vertex u, when its neighbour v (edge
  /// `h` = v -> u) has just been visited, and re-marks the crossing edges into
  /// u when u is or was irregular (touched along two or more runs).  The two
  /// neighbours of v in u's link decide: neither visited, a run is born; both,
  /// two runs merge, unless the link is now full and the run closes on itself;
  /// one, a run grows.  O(1) per edge, where walking u's link would cost
  /// O(deg u) per edge and O(deg^2) per swept vertex.
  void update_regularity(index u, index h)
  {
    const index x = a_.target[a_.next[h]];     // face (v, u, x)
    const index w = a_.target[a_.next[h ^ 1]]; // face (u, v, w)
    const bool was_irregular = runs_[u] >= 2;
    ++link_visited_[u];
    if(!visited_[w] && !visited_[x]) ++runs_[u];
    else if(visited_[w] && visited_[x] && link_visited_[u] < a_.degree(u)) --runs_[u];
#ifdef REEB_SKELETON_CHECK_SWEEP_INVARIANTS
    if(runs_[u] != visited_runs_by_walk(u))
      throw std::logic_error("Contour_sweep_engine: incremental link runs disagree with a walk over the link");
#endif
    const char irr = runs_[u] >= 2 ? 1 : 0;
    if(!irr && !was_irregular) return; // the usual case: the new edges into u are regular
    for(const index* g = a_.out_halfedges_begin(u); g != a_.out_halfedges_end(u); ++g) {
      const index in = *g ^ 1; // y -> u
      if(label_[in] == -1 || irregular_edge_[in] == irr) continue;
      irregular_[find(label_[in])] += irr ? 1 : -1;
      irregular_edge_[in] = irr;
    }
  }

#ifdef REEB_SKELETON_CHECK_SWEEP_INVARIANTS
  /// The reference for `runs_`: the runs of visited vertices in u's link, by a walk.
  index visited_runs_by_walk(index u) const
  {
    const index* b = a_.out_halfedges_begin(u);
    const index* e = a_.out_halfedges_end(u);
    index runs = 0;
    bool prev = visited_[a_.target[*(e - 1)]] != 0;
    for(const index* h = b; h != e; ++h) {
      const bool cur = visited_[a_.target[*h]] != 0;
      if(cur && !prev) ++runs;
      prev = cur;
    }
    return runs == 0 && prev ? 1 : runs; // a fully visited link is one run
  }
#endif

  /// Moves `edges` (one whole curve, labelled `from`) to a new contour.
  index relabel_curve(index from, const std::vector<index>& edges)
  {
    const index c = make_contour();
    for(index h : edges) move_edge(h, from, c);
    return c;
  }

  template <class Visitor>
  void sweep(index v, Visitor& vis)
  {
    const index* b = a_.out_halfedges_begin(v);
    const index deg = a_.degree(v);
    std::vector<index>& nb_vis = scratch_flags_;
    nb_vis.resize(deg);
    index n_visited = 0;
    for(index i = 0; i < deg; ++i) n_visited += (nb_vis[i] = visited_[a_.target[b[i]]] ? 1 : 0);

    if(n_visited == 0) { // birth of a contour at a seed
      visited_[v] = 1;
      const index c = make_contour();
      for(index i = 0; i < deg; ++i) add_edge(b[i], c);
      after_change(v, b, deg);
      vis.start_contour(v, c, *this);
      vis.finish_vertex(v, *this);
      return;
    }

    if(n_visited == deg) { // local maximum of the sweep: the contour vanishes
      const index c = find(label_[b[0] ^ 1]);
      contours_.assign(1, c);
      vis.examine_vertex(v, contours_, *this);
      for(index i = 0; i < deg; ++i) remove_edge(b[i] ^ 1);
      visited_[v] = 1;
      CGAL_assertion(size_[c] == 0);
      vis.vanish(v, c, *this);
      vis.finish_vertex(v, *this);
      return;
    }

    // Split the cyclic link into runs.  i0 = start of a visited run.
    index i0 = 0;
    while(!(nb_vis[i0] && !nb_vis[(i0 + deg - 1) % deg])) ++i0;
    // pieces_: for each visited run, the contour of its crossing edges;
    // new_first_: for each unvisited run, its first halfedge (v -> u).
    contours_.clear();
    pieces_.clear();
    new_first_.clear();
    for(index j = 0; j < deg; ++j) {
      const index i = (i0 + j) % deg;
      const bool starts_run = nb_vis[i] != nb_vis[(i + deg - 1) % deg];
      if(!starts_run) continue;
      if(nb_vis[i]) pieces_.push_back(find(label_[b[i] ^ 1]));
      else new_first_.push_back(b[i]);
    }
    const index k = index(pieces_.size());
    for(index c : pieces_)
      if(std::find(contours_.begin(), contours_.end(), c) == contours_.end()) contours_.push_back(c);
    vis.examine_vertex(v, contours_, *this);

    // Flip v: its incoming crossing edges leave, its outgoing ones to
    // unvisited neighbours enter, first all under one label.
    for(index i = 0; i < deg; ++i)
      if(nb_vis[i]) remove_edge(b[i] ^ 1);
    visited_[v] = 1;
    index c = contours_[0];
    for(std::size_t j = 1; j < contours_.size(); ++j) c = unite(c, contours_[j]);
    for(index i = 0; i < deg; ++i)
      if(!nb_vis[i]) add_edge(b[i], c);

    if(k == 1) { // regular vertex
      after_change(v, b, deg);
      vis.finish_vertex(v, *this);
      return;
    }
    if(index(contours_.size()) == k) { // k different curves: a pure merge
      after_change(v, b, deg);
      vis.merge(v, contours_, c, *this);
      vis.finish_vertex(v, *this);
      return;
    }

    // The new pieces may now form several curves.
    std::vector<index> parts;
    if(k == 2) {
      // One curve touched twice: on an oriented surface it splits in two.
      // Walk both new curves in turn; the first to close is the smaller.
      const index s[2] = {new_first_[0], new_first_[1]};
      index h[2] = {s[0], s[1]};
      walk_[0].assign(1, s[0]);
      walk_[1].assign(1, s[1]);
      int closed = -1;
      while(closed == -1) {
        for(int w = 0; w < 2 && closed == -1; ++w) {
          h[w] = next_crossing(h[w]);
          if(h[w] == s[w]) closed = w;
          else if(h[w] == s[1 - w]) closed = 2; // same curve (cannot happen on an oriented surface)
          else walk_[w].push_back(h[w]);
        }
      }
      if(closed == 2) {
        after_change(v, b, deg);
        vis.finish_vertex(v, *this);
        return;
      }
      const index moved = relabel_curve(c, walk_[closed]);
      parts = closed == 0 ? std::vector<index>{moved, c} : std::vector<index>{c, moved};
    } else {
      parts = separate_curves(c);
    }
    after_change(v, b, deg);
    const index m = index(contours_.size()), p = index(parts.size());
    if(m == 1 && p == 1) {} // no change of the contours, but see below
    else if(m == 1) vis.split(v, contours_[0], parts, *this);
    else if(p == 1) vis.merge(v, contours_, c, *this);
    else vis.merge_split(v, contours_, parts, *this);
    // Gluing v's cell to the swept region along its k arcs changes the Euler
    // characteristic of the region by 1 - k; with m contours before and p
    // after, its genus grows by (k + 1 - m - p) / 2 more than the events
    // above account for (doc/contour_sweep.md, "Degenerate saddles").
    const index lost = (k + 1 - m - p) / 2;
    if(lost > 0) vis.loops(v, parts.front(), lost, *this);
    vis.finish_vertex(v, *this);
  }

  /// General case (k >= 3 arcs, some on the same curve): walk every curve
  /// through the new pieces in full; the first keeps label c.
  std::vector<index> separate_curves(index c)
  {
    std::vector<index> parts;
    std::vector<char> done(new_first_.size(), 0);
    for(std::size_t j = 0; j < new_first_.size(); ++j) {
      if(done[j]) continue;
      std::vector<index> edges;
      index h = new_first_[j];
      do {
        edges.push_back(h);
        for(std::size_t i = 0; i < new_first_.size(); ++i)
          if(new_first_[i] == h) done[i] = 1;
        h = next_crossing(h);
      } while(h != new_first_[j]);
      parts.push_back(parts.empty() ? c : relabel_curve(c, edges));
    }
    return parts;
  }

  /// After v is visited: its unvisited neighbours join the front and their
  /// regularity (arcs of visited vertices in their link) is updated.
  void after_change(index /*v*/, const index* b, index deg)
  {
    for(index i = 0; i < deg; ++i) {
      const index u = a_.target[b[i]];
      if(visited_[u] || a_.is_virtual(u)) continue;
      if(track_simplicity_) update_regularity(u, b[i]);
      push(u);
    }
  }

  const Mesh_arrays& a_;
  const std::vector<double>& f_;
  Moment moment_;
  bool track_simplicity_;
  std::vector<char> visited_, in_front_;
  std::vector<index> label_;        // per crossing halfedge: a union-find element
  std::vector<char> irregular_edge_;
  mutable std::vector<index> parent_;
  std::vector<index> size_, irregular_;
  std::vector<index> runs_, link_visited_; // per vertex, with track_simplicity
  std::vector<Moment_value> sum_;
  std::vector<index> component_, order_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > heap_;
  // scratch
  std::vector<index> scratch_flags_, contours_, pieces_, new_first_, walk_[2];
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SWEEP_CONTOUR_SWEEP_ENGINE_H
