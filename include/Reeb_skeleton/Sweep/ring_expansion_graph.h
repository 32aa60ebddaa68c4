// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The topological ring expansion graph of Mortara and Patane 2002 (section 5;
// SPEC section 2 steps 3-4) as a public stage.

#ifndef REEB_SKELETON_SWEEP_RING_EXPANSION_GRAPH_H
#define REEB_SKELETON_SWEEP_RING_EXPANSION_GRAPH_H

#include <Reeb_skeleton/Distance/Ring_distance.h>
#include <Reeb_skeleton/Skeleton.h>
#include <Reeb_skeleton/Sweep/dual_reeb_graph.h>
#include <Reeb_skeleton/Sweep/internal/Ring_expansion_builder.h>
#include <Reeb_skeleton/Distance/vertex_distances.h>
#include <Reeb_skeleton/Indexed_mesh.h>
#include <Reeb_skeleton/check_input.h>
#include <Reeb_skeleton/internal/with_policies.h>
#include <Reeb_skeleton/parameters.h>

#include <algorithm>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonSweep
/// Builds in `skeleton` the ring expansion graph of `tm` from the feature
/// points `representatives` (a range of vertices) and writes to `vertex_node`
/// (a writable vertex property map of `std::size_t`) the node of every vertex.
///
/// Rings grow from all representatives at once, one edge at a time (by
/// default; `distance_policy(p)` orders the sweep by another distance to the
/// closest representative).  Terminal nodes are the representatives;
/// branching nodes sit at the centre of mass of the ring where rings of
/// different sources meet (union) or a ring falls apart (split); every ring
/// set that does not terminate is an arc drawn through the centroids of its
/// rings.  A ring set that terminates produces no branch.  A vertex belongs to
/// the node where its ring set starts.  On a closed orientable surface the
/// graph has exactly `genus` independent cycles.  With the topological
/// distance the graph depends on the connectivity and the representatives
/// only: it is the same after any affine map of the points.
///
/// Named parameters: `vertex_point_map`, `distance_policy` (a
/// `VertexDistancePolicy` bound to `tm`, default `Ring_distance<TriangleMesh>`).
template <class TriangleMesh, class VertexRange, class Point, class VertexNodeMap,
          class NamedParameters = parameters::Default_named_parameters>
void ring_expansion_graph(const TriangleMesh& tm, const VertexRange& representatives,
                          Skeleton<TriangleMesh, Point>& skeleton, VertexNodeMap vertex_node,
                          const NamedParameters& np = parameters::default_values())
{
  typedef Index index;
  check_input(tm, np);
  const Indexed_mesh<TriangleMesh> mesh(tm, np);
  std::vector<index> features;
  for(auto v : representatives) features.push_back(mesh.index(v));
  std::sort(features.begin(), features.end());
  features.erase(std::unique(features.begin(), features.end()), features.end());
  std::vector<double> d;
  internal::with_distance<Ring_distance>(mesh, np, [&](const auto& dist) {
    internal::checked_distances(dist, features, d, std::size_t(mesh.number_of_vertices()));
    return 0;
  });
  std::vector<double> order;
  std::vector<index> seeds;
  std::vector<char> representative;
  internal::ring_expansion_order(mesh.arrays(), features, d, order, seeds, representative);
  const Region_graph g =
    internal::build_ring_expansion_graph(mesh.arrays(), order, seeds, representative, order);
  region_graph_to_skeleton(mesh, g, skeleton);
  for(std::size_t i = 0; i < g.owner.size(); ++i) put(vertex_node, mesh.vertex(Index(i)), std::size_t(g.owner[i]));
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SWEEP_RING_EXPANSION_GRAPH_H
