// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the curvature policies share: the mesh they are bound to, its vertex
// index map, the compact arrays and triangles built once in the constructor
// (the triangles only for the policies that need them), and the copy of
// per-index values to a user's vertex property map.

#ifndef REEB_SKELETON_INTERNAL_CURVATURE_POLICY_BASE_H
#define REEB_SKELETON_INTERNAL_CURVATURE_POLICY_BASE_H

#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/internal/Triangle_arrays.h>
#include <Reeb_skeleton/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <memory>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

template <class TriangleMesh>
class Curvature_policy_base
{
public:
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename CGAL::GetInitializedVertexIndexMap<TriangleMesh>::const_type Vertex_index_map;
  typedef Mesh_arrays::index index;

  const Mesh_arrays& arrays() const { return *arrays_; }
  const std::shared_ptr<const Mesh_arrays>& shared_arrays() const { return arrays_; }
  const Triangle_arrays& triangles() const { return triangles_; }

protected:
  /// For a policy that reads the halfedges of the arrays only
  /// (`Gaussian_curvature`): its `triangles()` stay empty.
  struct Without_triangles {};

  template <class NamedParameters>
  Curvature_policy_base(const TriangleMesh& tm, const NamedParameters& np)
    : Curvature_policy_base(tm, np, Without_triangles())
  {
    triangles_ = make_triangle_arrays(*arrays_);
  }

  Curvature_policy_base(const TriangleMesh& tm, std::shared_ptr<const Mesh_arrays> arrays)
    : Curvature_policy_base(tm, std::move(arrays), Without_triangles())
  {
    triangles_ = make_triangle_arrays(*arrays_);
  }

  template <class NamedParameters>
  Curvature_policy_base(const TriangleMesh& tm, const NamedParameters& np, Without_triangles)
    : tm_(&tm), vim_(CGAL::get_initialized_vertex_index_map(tm))
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    typedef typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type Traits;
    auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                get_const_property_map(CGAL::vertex_point, tm));
    arrays_ = std::make_shared<const Mesh_arrays>(
      make_mesh_arrays(tm, vpm, vim_, choose_parameter<Traits>(get_parameter(np, CGAL::internal_np::geom_traits))));
  }
  Curvature_policy_base(const TriangleMesh& tm, std::shared_ptr<const Mesh_arrays> arrays, Without_triangles)
    : tm_(&tm), vim_(CGAL::get_initialized_vertex_index_map(tm)), arrays_(std::move(arrays))
  {}

  template <class VertexMap, class T>
  void write(VertexMap k, const std::vector<T>& values) const
  {
    for(vertex_descriptor v : vertices(*tm_)) put(k, v, values[get(vim_, v)]);
  }

  const TriangleMesh* tm_;
  Vertex_index_map vim_;
  std::shared_ptr<const Mesh_arrays> arrays_;
  Triangle_arrays triangles_;
};

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_INTERNAL_CURVATURE_POLICY_BASE_H
