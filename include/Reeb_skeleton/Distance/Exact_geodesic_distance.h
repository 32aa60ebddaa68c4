// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef REEB_SKELETON_DISTANCE_EXACT_GEODESIC_DISTANCE_H
#define REEB_SKELETON_DISTANCE_EXACT_GEODESIC_DISTANCE_H

#include <Reeb_skeleton/internal/Component_meshes.h>
#include <Reeb_skeleton/internal/Graph_distances.h>
#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/parameters.h>

#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cstddef>
#include <memory>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonDistance
/// Model of `VertexDistancePolicy`: exact polyhedral geodesic distances (the
/// shortest paths across faces, Chen and Han / Xin and Wang), through CGAL's
/// `Surface_mesh_shortest_path`, from all sources at once.
///
/// The constructor copies every connected component into a `Surface_mesh`
/// (which gives the solver the vertex, halfedge and face indices it needs,
/// whatever the input type).  A query builds one sequence tree per component
/// that holds a source; other components get +infinity.  The cost of a query
/// is super-linear in the number of vertices, about n^1.7 to n^1.9 (0.5 s at
/// 5k vertices, 6 to 18 s at 20k, 23 to 33 s at 50k, see
/// doc/distance_policies.md): the reference, not the default.
/// `radius` is accepted for the concept and ignored (the solver has no
/// bounded mode; values beyond it are exact).
///
/// Named parameters of the constructor: `vertex_point_map` (default: the
/// internal point map of `tm`).  The object keeps a pointer to `tm`, which
/// must outlive it and stay unchanged.  Queries are `const` and independent:
/// copies share the component meshes and may be queried concurrently.
template <class TriangleMesh>
class Exact_geodesic_distance
{
  typedef internal::Component_surface_mesh Component_surface_mesh;
  typedef CGAL::Surface_mesh_shortest_path_traits<internal::Component_kernel, Component_surface_mesh>
    Traits;
  typedef CGAL::Surface_mesh_shortest_path<Traits> Shortest_path;


public:

  /// Copies the connected components of `tm`.
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Exact_geodesic_distance(const TriangleMesh& tm,
                                   const NamedParameters& np = parameters::default_values())
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                get_const_property_map(CGAL::vertex_point, tm));
    parts_ = std::make_shared<const internal::Component_meshes>(
      internal::make_component_meshes(tm, vpm, CGAL::get_initialized_vertex_index_map(tm)));
  }

  /// `VertexDistancePolicy` (indices of the default vertex index map).
  void operator()(const std::vector<Index>& sources, std::vector<double>& d,
                 double radius = internal::infinity()) const
  {
    typedef Component_surface_mesh::Vertex_index SM_vertex;
    (void)radius;
    d.assign(parts_->number_of_vertices(), internal::infinity());
    for(const auto& cs : internal::group_by_component(*parts_, sources)) {
      const internal::Component_mesh& c = parts_->components[cs.first];
      if(num_faces(c.mesh) != 0) {
        std::vector<SM_vertex> s;
        for(std::size_t i : cs.second) s.push_back(SM_vertex(Component_surface_mesh::size_type(i)));
        Shortest_path sp(c.mesh);
        sp.add_source_points(s.begin(), s.end());
        sp.build_sequence_tree();
        for(SM_vertex v : vertices(c.mesh)) {
          // A negative value means "not reachable"; cannot happen within a
          // component, kept as +infinity for safety.
          const double x = CGAL::to_double(sp.shortest_distance_to_source_points(v).first);
          d[c.global[std::size_t(v)]] = x < 0. ? internal::infinity() : x / parts_->scale;
        }
      }
      for(std::size_t i : cs.second) d[c.global[i]] = 0.;
    }
  }

  /// Number of connected components (an isolated vertex is one).
  std::size_t number_of_connected_components() const { return parts_->components.size(); }

private:
  std::shared_ptr<const internal::Component_meshes> parts_;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_DISTANCE_EXACT_GEODESIC_DISTANCE_H
