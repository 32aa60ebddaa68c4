// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A `VertexDistancePolicy` queried with vertex descriptors and a property
// map, and the check every stage applies to a policy's answer.

#ifndef REEB_SKELETON_DISTANCE_VERTEX_DISTANCES_H
#define REEB_SKELETON_DISTANCE_VERTEX_DISTANCES_H

#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/exceptions.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// Runs `distance` and checks its answer against the concept: one value per
/// vertex, none NaN or negative.  Bounded queries (finite `radius`) are
/// checked for their size only, so that they stay as cheap as the policy
/// makes them.
template <class Distance>
void checked_distances(const Distance& distance, const std::vector<Index>& sources, std::vector<double>& d,
                       std::size_t number_of_vertices, double radius = std::numeric_limits<double>::infinity())
{
  distance(sources, d, radius);
  if(d.size() != number_of_vertices)
    throw Bad_input(Input_problem::invalid_parameter,
                    "the distance policy returned " + std::to_string(d.size()) + " values for " +
                      std::to_string(number_of_vertices) + " vertices");
  if(radius < std::numeric_limits<double>::infinity()) return;
  for(std::size_t v = 0; v < d.size(); ++v)
    if(!(d[v] >= 0.))
      throw Bad_input(Input_problem::non_finite_value,
                      "the distance policy returned " + std::to_string(d[v]) + " at vertex " + std::to_string(v) +
                        " (distances must be >= 0 or +infinity)");
}

} // namespace internal

/// \ingroup PkgReebSkeletonDistance
/// Queries the `VertexDistancePolicy` `distance` (bound to `tm`) from the
/// vertices `sources` and writes to `distances` (a writable vertex property
/// map of `double`) the distance of every vertex of `tm` to its closest
/// source in its connected component, +infinity where that component holds
/// no source (and possibly beyond `radius`).  The descriptor-side view of the
/// concept's index interface.
template <class TriangleMesh, class DistancePolicy, class VertexRange, class DistanceMap>
void vertex_distances(const TriangleMesh& tm, const DistancePolicy& distance, const VertexRange& sources,
                      DistanceMap distances, double radius = std::numeric_limits<double>::infinity())
{
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  std::vector<Index> s;
  for(auto v : sources) s.push_back(Index(get(vim, v)));
  std::vector<double> d;
  distance(s, d, radius);
  for(auto v : vertices(tm)) put(distances, v, d[std::size_t(get(vim, v))]);
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_DISTANCE_VERTEX_DISTANCES_H
