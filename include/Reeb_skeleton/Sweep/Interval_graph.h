// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The interval Reeb graph of paper 002 (SPEC 3.5) as a graph-construction
// stage: a model of `GraphBuilderPolicy` and a free function.

#ifndef REEB_SKELETON_SWEEP_INTERVAL_GRAPH_H
#define REEB_SKELETON_SWEEP_INTERVAL_GRAPH_H

#include <Reeb_skeleton/Skeleton.h>
#include <Reeb_skeleton/Sweep/dual_reeb_graph.h>
#include <Reeb_skeleton/Sweep/graph_builders.h>
#include <Reeb_skeleton/Sweep/internal/Interval_regions.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/internal/Mesh_context.h>
#include <Reeb_skeleton/parameters.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonSweep
/// The interval Reeb graph of the kinematic Reeb graph paper (SPEC 3.5): the
/// range of the mapping function of each connected component is cut into
/// `number_of_intervals` equal intervals; neighbouring intervals whose
/// pre-images have the same number of connected components are merged,
/// pass after pass, until every two neighbours differ; each connected
/// component of a final interval's pre-image is a node (a region of the
/// segmentation), and two regions are joined by one arc per level curve they
/// share.  Pre-images are those of the piecewise-linear function on the
/// triangles, so a region may be a thin band that owns no vertex.
///
/// On a closed surface the graph has exactly `genus` independent cycles: a
/// region that the merging turned into a handle (two saddles in one
/// interval) is detected from its Euler characteristic and its interval cut
/// again (`doc/kinematic_reeb_graph.md`).  On a surface with boundary the
/// level curves may end at the boundary and no such count is promised.
///
/// A vertex belongs to the region of its own value; a face to the node of its
/// vertex of largest value.
class Interval_graph
{
public:
  explicit Interval_graph(std::size_t number_of_intervals = 16) : n_(number_of_intervals)
  {
    if(n_ < 1)
      throw Bad_input(Input_problem::invalid_parameter, "number_of_intervals must be at least 1");
  }

  static const char* name() { return "intervals"; }
  std::size_t number_of_intervals() const { return n_; }

  /// `scalar` and `record` are not used: the interval graph has no sweep
  /// contours, so the constriction refinement finds nothing on it.
  internal::Index_graph sweep(const internal::Mesh_arrays& a, const internal::Mapping_result& m,
                              const std::vector<double>* /*scalar*/, bool /*record*/,
                              const std::function<void(double)>& /*progress*/,
                              internal::Interval_graph_statistics* statistics = nullptr) const
  {
    internal::Interval_graph_options o;
    o.number_of_intervals = n_;
    return internal::build_interval_graph(a, m.function, o, statistics);
  }

  template <class TriangleMesh, class Point>
  void output(const internal::Mesh_context<TriangleMesh>& ctx, const internal::Index_graph& g,
              Skeleton<TriangleMesh, Point>& skeleton, std::vector<std::size_t>& vertex_node) const
  {
    internal::index_graph_to_skeleton(ctx, g, skeleton);
    vertex_node.assign(g.owner.begin(), g.owner.end());
  }

private:
  std::size_t n_;
};

/// \ingroup PkgReebSkeletonSweep
/// Builds in `skeleton` the interval Reeb graph (`Interval_graph`) of the
/// vertex function `f` (a readable vertex property map of `double`), and
/// writes to `vertex_node` the node of every vertex.
/// Named parameters: `vertex_point_map`, `number_of_intervals` (default 16).
template <class TriangleMesh, class VertexFunctionMap, class Point, class VertexNodeMap,
          class NamedParameters = parameters::Default_named_parameters>
void interval_reeb_graph(const TriangleMesh& tm, VertexFunctionMap f, Skeleton<TriangleMesh, Point>& skeleton,
                         VertexNodeMap vertex_node, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const Interval_graph builder(choose_parameter(get_parameter(np, internal_np::number_of_intervals), std::size_t(16)));
  internal::Mesh_context<TriangleMesh> ctx(tm, np);
  internal::Mapping_result m;
  m.function.resize(ctx.vertex.size());
  for(std::size_t i = 0; i < m.function.size(); ++i) m.function[i] = get(f, ctx.vertex[i]);
  const internal::Index_graph g = builder.sweep(ctx.a(), m, nullptr, false, {});
  internal::index_graph_to_skeleton(ctx, g, skeleton);
  for(std::size_t i = 0; i < g.owner.size(); ++i) put(vertex_node, ctx.vertex[i], std::size_t(g.owner[i]));
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SWEEP_INTERVAL_GRAPH_H
