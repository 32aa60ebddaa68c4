// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The interval Reeb graph of paper 002 (SPEC 3.5) as a graph-construction
// stage: a model of `GraphBuilderPolicy` and a free function.

#ifndef REEB_SKELETON_SWEEP_INTERVAL_GRAPH_H
#define REEB_SKELETON_SWEEP_INTERVAL_GRAPH_H

#include <Reeb_skeleton/Indexed_mesh.h>
#include <Reeb_skeleton/Mapping/Mapping.h>
#include <Reeb_skeleton/Skeleton.h>
#include <Reeb_skeleton/Sweep/Region_graph.h>
#include <Reeb_skeleton/Sweep/dual_reeb_graph.h>
#include <Reeb_skeleton/Sweep/internal/Interval_regions.h>
#include <Reeb_skeleton/check_input.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/parameters.h>

#include <cstddef>
#include <string>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonSweep
/// Model of `GraphBuilderPolicy`: the interval Reeb graph of the kinematic
/// Reeb graph paper (SPEC 3.5).  The range of the mapping function of each
/// connected component is cut into `number_of_intervals` equal intervals;
/// neighbouring intervals whose pre-images have the same number of connected
/// components are merged, pass after pass, until every two neighbours
/// differ; each connected component of a final interval's pre-image is a
/// node (a region of the segmentation), and two regions are joined by one
/// arc per level curve they share.  Pre-images are those of the
/// piecewise-linear function on the triangles, so a region may be a thin
/// band that owns no vertex.
///
/// On a closed surface the graph has exactly `genus` independent cycles: a
/// region that the merging turned into a handle (two saddles in one
/// interval) is detected from its Euler characteristic and its interval cut
/// again (`doc/kinematic_reeb_graph.md`).  On a surface with boundary the
/// level curves may end at the boundary and no such count is promised.
///
/// A vertex belongs to the region of its own value; the sweep order is by
/// increasing value (ties by index), so a face belongs to the node of its
/// vertex of largest value.  The interval graph records no contours: with it
/// the constriction refinement finds nothing.
class Interval_graph
{
public:
  explicit Interval_graph(std::size_t number_of_intervals = 16) : n_(number_of_intervals)
  {
    if(n_ < 1) throw Bad_input(Input_problem::invalid_parameter, "number_of_intervals must be at least 1, got 0");
  }

  std::size_t number_of_intervals() const { return n_; }

  /// `GraphBuilderPolicy`.
  template <class TriangleMesh>
  Region_graph operator()(const Indexed_mesh<TriangleMesh>& mesh, const Mapping& m, const Sweep_request&) const
  {
    return build(mesh.arrays(), m.function, nullptr);
  }

  /// The same on arrays, with the counts of what the merging did; with
  /// `levels` (per connected component, interval boundaries), the intervals
  /// are those boundaries, not merged (what a mesh sequence uses to cut every
  /// frame where the sequence-wide segmentation is cut).
  Region_graph build(const Mesh_arrays& a, const std::vector<double>& f,
                     internal::Interval_graph_statistics* statistics,
                     const std::vector<std::vector<double> >* levels = nullptr) const
  {
    internal::Interval_graph_options o;
    o.number_of_intervals = n_;
    o.levels = levels;
    return internal::build_interval_graph(a, f, o, statistics);
  }

private:
  std::size_t n_;
};

/// \ingroup PkgReebSkeletonSweep
/// Builds in `skeleton` the interval Reeb graph (`Interval_graph`) of the
/// vertex function `f` (a readable vertex property map of `double`), and
/// writes to `vertex_node` (a writable vertex property map of `std::size_t`)
/// the node of every vertex.
/// Named parameters: `vertex_point_map`, `geom_traits`, `number_of_intervals` (default 16).
template <class TriangleMesh, class VertexFunctionMap, class Point, class VertexNodeMap,
          class NamedParameters = parameters::Default_named_parameters>
void interval_reeb_graph(const TriangleMesh& tm, VertexFunctionMap f, Skeleton<TriangleMesh, Point>& skeleton,
                         VertexNodeMap vertex_node, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  check_input(tm, np);
  const Indexed_mesh<TriangleMesh> mesh(tm, np);
  const Interval_graph builder(choose_parameter(get_parameter(np, internal_np::number_of_intervals), std::size_t(16)));
  const Region_graph g = builder.build(mesh.arrays(), internal::checked_vertex_function(mesh, f), nullptr);
  region_graph_to_skeleton(mesh, g, skeleton);
  for(std::size_t i = 0; i < g.owner.size(); ++i) put(vertex_node, mesh.vertex(Index(i)), std::size_t(g.owner[i]));
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SWEEP_INTERVAL_GRAPH_H
