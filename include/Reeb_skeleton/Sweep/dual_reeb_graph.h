// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The dual Reeb graph of a vertex function (Tierny et al. 2006, sections 5-6;
// SPEC section 1 steps 4-5) as a public stage.

#ifndef REEB_SKELETON_SWEEP_DUAL_REEB_GRAPH_H
#define REEB_SKELETON_SWEEP_DUAL_REEB_GRAPH_H

#include <Reeb_skeleton/Skeleton.h>
#include <Reeb_skeleton/Sweep/internal/Dual_reeb_graph_builder.h>
#include <Reeb_skeleton/Indexed_mesh.h>
#include <Reeb_skeleton/check_input.h>
#include <Reeb_skeleton/Sweep/Region_graph.h>
#include <Reeb_skeleton/parameters.h>

#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonSweep
/// Region graph -> `Skeleton`, the last step of every composed method: node
/// points are barycentres of the owned
/// vertices; an arc is drawn from its source's point through the centroid of
/// the first contour of its target to the target's point.  A graph that
/// brings its own drawing (`node_points`, `arc_polylines`) is drawn with it.
template <class TriangleMesh, class Point>
void region_graph_to_skeleton(const Indexed_mesh<TriangleMesh>& mesh, const Region_graph& g,
                              Skeleton<TriangleMesh, Point>& sk)
{
  sk.clear();
  // The region graph is in the arrays' normalised unit (Mesh_arrays::scale).
  const double unit = 1. / mesh.arrays().scale;
  auto to_point = [unit](const Vec3& p) { return Point(p[0] * unit, p[1] * unit, p[2] * unit); };
  const bool own_points = g.node_points.size() == g.nodes.size();
  const bool own_polylines = g.arc_polylines.size() == g.arcs.size();
  for(std::size_t i = 0; i < g.nodes.size(); ++i) {
    const Region_node& d = g.nodes[i];
    Skeleton_node<TriangleMesh, Point> n;
    n.point = to_point(own_points ? g.node_points[i] : d.barycentre());
    n.vertices.reserve(d.vertices.size());
    for(auto v : d.vertices) n.vertices.push_back(mesh.vertex(v));
    n.kind = d.kind;
    n.f_min = d.f_min, n.f_max = d.f_max;
    n.component = std::size_t(d.component);
    add_vertex(n, sk);
  }
  for(std::size_t i = 0; i < g.arcs.size(); ++i) {
    const auto& e = g.arcs[i];
    Skeleton_arc<Point> arc;
    if(own_polylines)
      for(const Vec3& p : g.arc_polylines[i]) arc.polyline.push_back(to_point(p));
    else
      arc.polyline = {sk[e.first].point, to_point(g.nodes[e.second].entry), sk[e.second].point};
    add_edge(e.first, e.second, arc, sk);
  }
}

/// \ingroup PkgReebSkeletonSweep
/// Builds in `skeleton` the dual Reeb graph of the vertex function `f` (a
/// readable vertex property map of `double`), by the contour sweep from the
/// vertex of lowest value of every connected component, and writes to
/// `vertex_node` (a writable vertex property map of `std::size_t`) the node
/// that owns each vertex.  On a closed orientable surface the graph has
/// exactly `genus` independent cycles; boundary loops are capped virtually
/// (each ends a `Node_kind::boundary` node).
///
/// Named parameters: `vertex_point_map`, `sweep_seeds` (a range of vertices
/// to start the fronts from instead of the minima).
template <class TriangleMesh, class VertexFunctionMap, class Point, class VertexNodeMap,
          class NamedParameters = parameters::Default_named_parameters>
void dual_reeb_graph(const TriangleMesh& tm, VertexFunctionMap f, Skeleton<TriangleMesh, Point>& skeleton,
                     VertexNodeMap vertex_node, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename Indexed_mesh<TriangleMesh>::vertex_descriptor vertex_descriptor;
  check_input(tm, np);
  const Indexed_mesh<TriangleMesh> mesh(tm, np);
  const std::vector<double> values = internal::checked_vertex_function(mesh, f);
  // Copied: a reference to the pack's value would dangle.
  const std::vector<vertex_descriptor> seed_vertices =
    choose_parameter(get_parameter(np, internal_np::sweep_seeds), std::vector<vertex_descriptor>());
  std::vector<Index> seeds;
  for(auto v : seed_vertices) seeds.push_back(mesh.index(v));
  const Region_graph g = internal::build_dual_reeb_graph(mesh.arrays(), values, seeds);
  region_graph_to_skeleton(mesh, g, skeleton);
  for(std::size_t i = 0; i < g.owner.size(); ++i) put(vertex_node, mesh.vertex(Index(i)), std::size_t(g.owner[i]));
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SWEEP_DUAL_REEB_GRAPH_H
