// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Shared implementation of the distance policies that run on `Mesh_arrays`
// (edge Dijkstra, edge count): the arrays are built in the constructor, or
// shared with the `Indexed_mesh` of a stage.

#ifndef REEB_SKELETON_INTERNAL_ARRAY_DISTANCE_POLICY_H
#define REEB_SKELETON_INTERNAL_ARRAY_DISTANCE_POLICY_H

#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/internal/Graph_distances.h>
#include <Reeb_skeleton/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <memory>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

template <class TriangleMesh, class Kernel_function>
class Array_distance_policy
{
public:
  /// Copies the connectivity (and the points of `vertex_point_map(np)`) of `tm`.
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Array_distance_policy(const TriangleMesh& tm,
                                 const NamedParameters& np = parameters::default_values())
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    typedef typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type Traits;
    auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                get_const_property_map(CGAL::vertex_point, tm));
    arrays_ = std::make_shared<const Mesh_arrays>(
      make_mesh_arrays(tm, vpm, CGAL::get_initialized_vertex_index_map(tm),
                       choose_parameter<Traits>(get_parameter(np, CGAL::internal_np::geom_traits))));
  }

  /// Shares arrays built from `tm` with its default vertex index map
  /// (e.g. `Indexed_mesh::shared_arrays()`).
  Array_distance_policy(const TriangleMesh&, std::shared_ptr<const Mesh_arrays> arrays)
    : arrays_(std::move(arrays))
  {}

  /// `VertexDistancePolicy`.
  void operator()(const std::vector<Index>& sources, std::vector<double>& distances,
                  double radius = infinity()) const
  {
    Kernel_function()(*arrays_, sources, distances, radius);
  }

  const Mesh_arrays& arrays() const { return *arrays_; }
  const std::shared_ptr<const Mesh_arrays>& shared_arrays() const { return arrays_; }

private:
  std::shared_ptr<const Mesh_arrays> arrays_;
};

/// Dijkstra on the arrays' normalised lengths, answered in the input's unit
/// (exact: `scale` is a power of two).
struct Edge_dijkstra_kernel
{
  void operator()(const Mesh_arrays& a, const std::vector<Index>& s, std::vector<double>& d, double r) const
  {
    edge_dijkstra(a, s, d, r * a.scale);
    if(a.scale != 1.) {
      const double unit = 1. / a.scale;
      for(double& x : d) x *= unit;
    }
  }
};

struct Edge_count_kernel
{
  void operator()(const Mesh_arrays& a, const std::vector<Index>& s, std::vector<double>& d, double r) const
  {
    edge_count_distance(a, s, d, r);
  }
};

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_INTERNAL_ARRAY_DISTANCE_POLICY_H
