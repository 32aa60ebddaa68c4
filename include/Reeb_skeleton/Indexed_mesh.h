// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A triangle mesh seen through vertex indices: what every stage of the
// package derives from its mesh and named parameters once, and what the
// feature-point, mapping and graph-builder policies receive.

#ifndef REEB_SKELETON_INDEXED_MESH_H
#define REEB_SKELETON_INDEXED_MESH_H

#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonConcepts
/// A triangle mesh with its vertex index map, the table index -> vertex, its
/// `Mesh_arrays` (built once, shared with the policies that can use them) and
/// its connected components.  Built by every public stage from its mesh and
/// named parameters, and passed to the `FeaturePointPolicy`,
/// `MappingFunctionPolicy`, `GraphBuilderPolicy` and `RefinementPolicy`
/// models.  Vertex `i` of the arrays is `vertex(i)`; the vertex index map is
/// `CGAL::get_initialized_vertex_index_map(tm)`.
///
/// The object keeps a reference to the mesh, which must outlive it and stay
/// unchanged.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}  \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}       \cgalParamDefault{the kernel of the point type} \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh>
class Indexed_mesh
{
public:
  typedef TriangleMesh Triangle_mesh;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename CGAL::GetInitializedVertexIndexMap<TriangleMesh>::const_type Vertex_index_map;

  /// \throws Bad_input when the mesh exceeds the range of `Index`.
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Indexed_mesh(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
    : tm_(tm), vim_(CGAL::get_initialized_vertex_index_map(tm))
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    typedef typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type Traits;
    auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                get_const_property_map(CGAL::vertex_point, tm));
    const Traits gt = choose_parameter<Traits>(get_parameter(np, CGAL::internal_np::geom_traits));
    arrays_ = std::make_shared<const Mesh_arrays>(make_mesh_arrays(tm, vpm, vim_, gt));
    vertex_.resize(std::size_t(arrays_->number_of_real_vertices));
    for(vertex_descriptor v : vertices(tm)) vertex_[std::size_t(get(vim_, v))] = v;
    number_of_components_ = connected_components(*arrays_, component_);
  }

  const TriangleMesh& mesh() const { return tm_; }
  Vertex_index_map vertex_index_map() const { return vim_; }

  /// Number of vertices of the mesh (the arrays' virtual vertices excluded).
  Index number_of_vertices() const { return arrays_->number_of_real_vertices; }
  vertex_descriptor vertex(Index i) const { return vertex_[std::size_t(i)]; }
  /// The vertices by index.
  const std::vector<vertex_descriptor>& vertices_by_index() const { return vertex_; }
  Index index(vertex_descriptor v) const { return Index(get(vim_, v)); }

  const Mesh_arrays& arrays() const { return *arrays_; }
  const std::shared_ptr<const Mesh_arrays>& shared_arrays() const { return arrays_; }

  /// The connected component of vertex `i` (virtual vertices included:
  /// `components().size() == arrays().number_of_vertices`), numbered in
  /// order of their smallest vertex.
  Index component(Index i) const { return component_[std::size_t(i)]; }
  const std::vector<Index>& components() const { return component_; }
  Index number_of_components() const { return number_of_components_; }

private:
  const TriangleMesh& tm_;
  Vertex_index_map vim_;
  std::vector<vertex_descriptor> vertex_;
  std::shared_ptr<const Mesh_arrays> arrays_;
  std::vector<Index> component_;
  Index number_of_components_ = 0;
};

namespace internal {

/// The values of a user's vertex function (a readable vertex property map
/// whose values convert to `double`) by vertex index.
/// \throws Bad_input naming the first vertex whose value is NaN or infinite:
/// a sweep would order such vertices arbitrarily.
template <class TriangleMesh, class VertexFunctionMap>
std::vector<double> checked_vertex_function(const Indexed_mesh<TriangleMesh>& mesh, const VertexFunctionMap& f)
{
  std::vector<double> values(std::size_t(mesh.number_of_vertices()));
  for(std::size_t i = 0; i < values.size(); ++i) {
    values[i] = double(get(f, mesh.vertex(Index(i))));
    if(!std::isfinite(values[i])) {
      std::ostringstream os;
      os << "the vertex function is " << values[i] << " at vertex " << i;
      throw Bad_input(Input_problem::non_finite_value, os.str());
    }
  }
  return values;
}

/// The values of the `VertexCurvaturePolicy` `policy` (bound to the mesh of
/// `mesh`) by vertex index.
/// \throws Bad_input naming the first vertex whose value is NaN or infinite.
template <class TriangleMesh, class CurvaturePolicy>
std::vector<double> checked_curvature(const Indexed_mesh<TriangleMesh>& mesh, const CurvaturePolicy& policy)
{
  std::vector<double> k(std::size_t(mesh.number_of_vertices()), 0.);
  policy(boost::make_iterator_property_map(k.begin(), mesh.vertex_index_map()));
  for(std::size_t i = 0; i < k.size(); ++i)
    if(!std::isfinite(k[i])) {
      std::ostringstream os;
      os << "the curvature policy returned " << k[i] << " at vertex " << i;
      throw Bad_input(Input_problem::non_finite_value, os.str());
    }
  return k;
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_INDEXED_MESH_H
