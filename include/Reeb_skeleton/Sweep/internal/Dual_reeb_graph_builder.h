// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The dual Reeb graph of Tierny et al. 2006 (section 6) as a visitor of the
// contour sweep, on vertex indices.  Nodes are the regions swept by one
// contour between two topological events; arcs join regions that meet at an
// event.  The public wrapper is `Reeb_skeleton::dual_reeb_graph()`.

#ifndef REEB_SKELETON_SWEEP_INTERNAL_DUAL_REEB_GRAPH_BUILDER_H
#define REEB_SKELETON_SWEEP_INTERNAL_DUAL_REEB_GRAPH_BUILDER_H

#include <Reeb_skeleton/Skeleton.h>
#include <Reeb_skeleton/Sweep/Contour_sweep_engine.h>
#include <Reeb_skeleton/Sweep/Region_graph.h>

#include <array>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// Moment of a contour: crossing-edge midpoints (for its centroid) and an
/// optional per-vertex scalar of the unvisited ends (e.g. Gaussian curvature,
/// for its mean).  Edges into a hole's virtual vertex count for nothing.
struct Contour_centroid_moment
{
  struct value_type
  {
    double x = 0., y = 0., z = 0., scalar = 0.;
    Mesh_arrays::index count = 0;
    value_type& operator+=(const value_type& o) { x += o.x, y += o.y, z += o.z, scalar += o.scalar, count += o.count; return *this; }
    value_type& operator-=(const value_type& o) { x -= o.x, y -= o.y, z -= o.z, scalar -= o.scalar, count -= o.count; return *this; }
  };
  const std::vector<double>* scalar = nullptr; // per real vertex, optional

  value_type operator()(const Mesh_arrays& a, Mesh_arrays::index h) const
  {
    value_type m;
    const Mesh_arrays::index u = a.target[h], s = a.target[h ^ 1];
    if(a.is_virtual(u)) return m;
    const Vec3& p = a.point[u];
    const Vec3& q = a.point[s];
    m.x = 0.5 * (p[0] + q[0]), m.y = 0.5 * (p[1] + q[1]), m.z = 0.5 * (p[2] + q[2]);
    m.scalar = scalar ? (*scalar)[u] : 0.;
    m.count = 1;
    return m;
  }
};

class Dual_reeb_graph_builder : public Default_contour_sweep_visitor
{
public:
  typedef Mesh_arrays::index index;
  typedef Contour_centroid_moment::value_type Moment;

  Dual_reeb_graph_builder(Region_graph& g, bool record_contours)
    : g_(g), record_(record_contours)
  {}

  template <class Engine> void start_contour(index v, index c, const Engine& e)
  {
    const index n = new_node(e.component(v), e.contour_moment(c));
    g_.nodes[n].born_at_seed = true;
    g_.nodes[n].kind = Node_kind::root;
    bind(c, n);
    own(v, n, e);
    record(v, n, c, e, /*with contour*/ false);
  }

  template <class Engine> void examine_vertex(index v, const std::vector<index>& cs, const Engine& e)
  {
    arcs_before_step_ = g_.arcs.size();
    // At a merge, v becomes the first vertex of the merged region (see merge()).
    if(cs.size() != 1) { pending_ = v; return; }
    own(v, node_[cs[0]], e);
    record(v, node_[cs[0]], cs[0], e, true);
  }

  template <class Engine> void merge(index v, const std::vector<index>& old, index c, const Engine& e)
  {
    const index n = new_node(e.component(v), e.contour_moment(c));
    for(index o : old) end(node_[o], Node_kind::branch), arc(node_[o], n);
    bind(c, n);
    take_pending(v, n, e);
  }

  template <class Engine> void split(index v, index c, const std::vector<index>& parts, const Engine& e)
  {
    const index o = node_[c];
    end(o, Node_kind::branch);
    for(index p : parts) {
      const index n = new_node(g_.nodes[o].component, e.contour_moment(p));
      arc(o, n);
      bind(p, n);
      if(e.contour_moment(p).count == 0) hole_ring(v, n, e);
    }
  }

  template <class Engine>
  void merge_split(index v, const std::vector<index>& old, const std::vector<index>& parts, const Engine& e)
  {
    // A degenerate saddle: a one-vertex node between the old and new regions.
    const auto& p = e.arrays().point[v];
    Moment m;
    m.x = p[0], m.y = p[1], m.z = p[2], m.count = 1;
    const index s = new_node(e.component(v), m);
    g_.nodes[s].kind = Node_kind::saddle;
    for(index o : old) end(node_[o], Node_kind::branch), arc(node_[o], s);
    take_pending(v, s, e);
    for(index q : parts) {
      const index n = new_node(e.component(v), e.contour_moment(q));
      arc(s, n);
      bind(q, n);
    }
  }

  template <class Engine> void vanish(index, index c, const Engine&) { end(node_[c], Node_kind::terminal); }

  /// `n` handles closed at v without a merge: as in the Reeb graph, where the
  /// contour splits and its pieces merge again at the same level, the
  /// regions before and after v are joined by n + 1 arcs (n cycles).  After
  /// a merge or split at v, its last arc is doubled n times instead.
  template <class Engine> void loops(index, index c, index n, const Engine& e)
  {
    if(g_.arcs.size() == arcs_before_step_) {
      const index o = node_[c];
      end(o, Node_kind::branch);
      const index next = new_node(g_.nodes[o].component, e.contour_moment(c));
      for(index i = 0; i <= n; ++i) arc(o, next);
      bind(c, next);
    } else {
      const auto last = g_.arcs.back();
      for(index i = 0; i < n; ++i) g_.arcs.push_back(last);
    }
  }
  template <class Engine> void finish_contour(index c, const Engine&) { end(node_[c], Node_kind::boundary); }

private:
  index new_node(index component, const Moment& entry)
  {
    g_.nodes.emplace_back();
    Region_node& d = g_.nodes.back();
    d.component = component;
    if(entry.count > 0) d.entry = {{entry.x / entry.count, entry.y / entry.count, entry.z / entry.count}};
    return index(g_.nodes.size()) - 1;
  }
  // A part whose every edge runs into a virtual vertex is the ring left
  // around a hole once `v`, the last vertex of its loop, is swept: it will
  // own no vertex and ends a `boundary` node.  Place that node at the hole
  // (the virtual vertex: the centroid of the loop) at the value where the
  // ring closed, so that it has a point on the surface's cap and finite values.
  template <class Engine> void hole_ring(index v, index n, const Engine& e)
  {
    const Mesh_arrays& a = e.arrays();
    for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h)
      if(a.is_virtual(a.target[*h])) {
        Region_node& d = g_.nodes[n];
        d.entry = a.point[a.target[*h]];
        d.f_min = d.f_max = e.function()[v];
        return;
      }
  }
  void bind(index contour, index node)
  {
    if(node_.size() <= std::size_t(contour)) node_.resize(contour + 1, -1);
    node_[contour] = node;
  }
  void end(index n, Node_kind k)
  {
    if(!g_.nodes[n].born_at_seed && g_.nodes[n].kind != Node_kind::saddle) g_.nodes[n].kind = k;
  }
  void arc(index from, index to) { g_.arcs.emplace_back(from, to); }

  template <class Engine> void own(index v, index n, const Engine& e)
  {
    Region_node& d = g_.nodes[n];
    d.vertices.push_back(v);
    const double fv = e.function()[v];
    if(fv < d.f_min) d.f_min = fv;
    if(fv > d.f_max) d.f_max = fv;
    const auto& p = e.arrays().point[v];
    for(int k = 0; k < 3; ++k) d.sum[k] += p[k];
    g_.owner[v] = n;
  }
  template <class Engine> void take_pending(index v, index n, const Engine& e)
  {
    if(pending_ != v) return;
    own(v, n, e);
    record(v, n, -1, e, false);
    pending_ = -1;
  }
  template <class Engine> void record(index v, index n, index c, const Engine& e, bool with_contour)
  {
    if(!record_) return;
    Contour_record r;
    r.vertex = v, r.node = n;
    if(with_contour) {
      const Moment& m = e.contour_moment(c);
      r.size = m.count;
      r.simple = e.is_simple(c);
      if(m.count > 0) {
        r.centroid = {{m.x / m.count, m.y / m.count, m.z / m.count}};
        r.mean_scalar = m.scalar / m.count;
      }
    }
    g_.contours.push_back(r);
  }

  Region_graph& g_;
  bool record_;
  std::vector<index> node_; // contour -> node
  index pending_ = -1;
  std::size_t arcs_before_step_ = 0;
};

/// Runs the sweep of `f` and builds the dual Reeb graph on indices.
/// `scalar` (optional, per real vertex) is averaged over every contour.
inline Region_graph build_dual_reeb_graph(const Mesh_arrays& a, const std::vector<double>& f,
                                         const std::vector<Mesh_arrays::index>& seeds = {},
                                         const std::vector<double>* scalar = nullptr,
                                         bool record_contours = false,
                                         const std::function<void(double)>& progress = {})
{
  Region_graph g;
  g.owner.assign(a.number_of_real_vertices, -1);
  if(record_contours) g.contours.reserve(a.number_of_real_vertices);
  Contour_centroid_moment moment;
  moment.scalar = scalar;
  Contour_sweep_engine<Contour_centroid_moment> engine(a, f, moment, /*track_simplicity*/ record_contours);
  Dual_reeb_graph_builder builder(g, record_contours);
  engine.run(builder, seeds, progress);
  g.order = engine.order();
  return g;
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SWEEP_INTERNAL_DUAL_REEB_GRAPH_BUILDER_H
