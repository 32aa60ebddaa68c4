// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Models of `GraphBuilderPolicy`: the graph-construction stage of a composed
// method (named parameter `graph_builder`).  Both run the one contour sweep
// engine; they differ in where the fronts start, in which order they advance
// and in how the swept regions become nodes (`Contour_graph`: Tierny's dual
// Reeb graph; `Ring_expansion_graph`: Mortara's ring expansion).  The
// concept (doc/concepts.md):
//
//   template <class TriangleMesh>
//   Region_graph operator()(const Indexed_mesh<TriangleMesh>&, const Mapping&,
//                           const Sweep_request&) const;

#ifndef REEB_SKELETON_SWEEP_GRAPH_BUILDERS_H
#define REEB_SKELETON_SWEEP_GRAPH_BUILDERS_H

#include <Reeb_skeleton/Indexed_mesh.h>
#include <Reeb_skeleton/Mapping/Mapping.h>
#include <Reeb_skeleton/Sweep/Region_graph.h>
#include <Reeb_skeleton/Sweep/internal/Dual_reeb_graph_builder.h>
#include <Reeb_skeleton/Sweep/internal/Ring_expansion_builder.h>

#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonSweep
/// Model of `GraphBuilderPolicy`: Tierny et al.'s dual Reeb graph.  One front
/// per connected component, from the vertex of lowest mapping function,
/// advancing in increasing function order; nodes are the swept regions.
struct Contour_graph
{
  template <class TriangleMesh>
  Region_graph operator()(const Indexed_mesh<TriangleMesh>& mesh, const Mapping& m,
                          const Sweep_request& request) const
  {
    return internal::build_dual_reeb_graph(mesh.arrays(), m.function, {}, request.scalar(),
                                           request.record_contours, request.progress);
  }
};

/// \ingroup PkgReebSkeletonSweep
/// Model of `GraphBuilderPolicy`: Mortara and Patane's topological ring
/// expansion (`ring_expansion_graph()`).  Fronts start from all feature
/// points at once and advance in increasing distance to the closest one
/// (`Mapping::distance`; with `Ring_distance`, the ring index).  Terminal
/// nodes at the feature points, branching nodes where rings unite or split,
/// one arc per ring set that does not terminate, drawn through the centroids
/// of its contours.  A vertex belongs to the node where its ring set starts.
///
/// `whole_steps` (default) sweeps the vertices of one distance value, one
/// ring level, as one step: the events are those between consecutive rings,
/// whatever the order in which the engine takes the vertices of a level.
/// `false` keeps the engine's vertex-by-vertex events (ties by vertex index),
/// for comparison.
///
/// Without a distance in the mapping (a user's `vertex_function_map`) there
/// are no feature points: each component is swept from its vertex of lowest
/// value, in increasing value.
struct Ring_expansion_graph
{
  explicit Ring_expansion_graph(bool whole_steps = true) : whole_steps_(whole_steps) {}

  bool whole_steps() const { return whole_steps_; }

  template <class TriangleMesh>
  Region_graph operator()(const Indexed_mesh<TriangleMesh>& mesh, const Mapping& m,
                          const Sweep_request& request) const
  {
    return build(mesh.arrays(), m, request, nullptr);
  }

  /// The same, with the counts of what the expansion saw.
  Region_graph build(const Mesh_arrays& a, const Mapping& m, const Sweep_request& request,
                     internal::Ring_expansion_statistics* statistics) const
  {
    std::vector<double> order;
    std::vector<Index> seeds;
    std::vector<char> representative;
    if(m.distance.empty()) {
      order = m.function;
      representative.assign(std::size_t(a.number_of_real_vertices), 0);
    } else {
      internal::ring_expansion_order(a, m.feature_points, m.distance, order, seeds, representative);
    }
    return internal::build_ring_expansion_graph(a, order, seeds, representative, m.function, whole_steps_,
                                                request.scalar(), request.record_contours,
                                                request.progress, statistics);
  }

private:
  bool whole_steps_;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SWEEP_GRAPH_BUILDERS_H
