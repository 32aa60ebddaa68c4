// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The mapping function f_m of Tierny et al. 2006 (section 4.2; SPEC section
// 1 step 3): one minus the normalised distance to the closest feature point.

#ifndef REEB_SKELETON_MAPPING_FEATURE_POINT_MAPPING_FUNCTION_H
#define REEB_SKELETON_MAPPING_FEATURE_POINT_MAPPING_FUNCTION_H

#include <Reeb_skeleton/Indexed_mesh.h>
#include <Reeb_skeleton/Mapping/Mapping.h>
#include <Reeb_skeleton/check_input.h>
#include <Reeb_skeleton/internal/with_policies.h>
#include <Reeb_skeleton/parameters.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// f_m = (f_c - min f_c) / (max f_c - min f_c) with f_c = 1 - d(v, F), per
/// component; as min d = 0 at the feature points this is 1 - d / max d.
/// A component without a feature point gets 0 everywhere.
/// `d` receives the distance to the closest feature point.
template <class Distance>
std::vector<double> feature_point_mapping_on_indices(const Mesh_arrays& a, const std::vector<Index>& comp,
                                                     Index nc, const Distance& dist,
                                                     const std::vector<Index>& features, std::vector<double>& d)
{
  const Index n = a.number_of_real_vertices;
  dist(features, d);
  std::vector<double> dmax(std::size_t(nc), 0.);
  for(Index v = 0; v < n; ++v)
    if(std::isfinite(d[v])) dmax[comp[v]] = std::max(dmax[comp[v]], d[v]);
  std::vector<double> f(std::size_t(n), 0.);
  for(Index v = 0; v < n; ++v)
    if(std::isfinite(d[v]) && dmax[comp[v]] > 0.) f[v] = 1. - d[v] / dmax[comp[v]];
  return f;
}

/// Sources of the mapping function: the feature points and, in every
/// connected component that has none (e.g. no high-curvature region), its
/// vertex farthest from the component's centroid (ties: lowest index), which
/// does not depend on the numbering nor on a rigid motion.  Without a source
/// the function would be constant there and a sweep would follow the vertex
/// numbering.
inline std::vector<Index> mapping_sources(const Mesh_arrays& a, const std::vector<Index>& comp, Index nc,
                                          const std::vector<Index>& features)
{
  std::vector<char> has(std::size_t(nc), 0);
  for(Index v : features) has[comp[v]] = 1;
  if(std::find(has.begin(), has.end(), 0) == has.end()) return features;
  std::vector<Vec3> centroid(std::size_t(nc), Vec3{{0., 0., 0.}});
  std::vector<double> count(std::size_t(nc), 0.), far(std::size_t(nc), -1.);
  std::vector<Index> pick(std::size_t(nc), -1);
  for(Index v = 0; v < a.number_of_real_vertices; ++v) {
    for(int k = 0; k < 3; ++k) centroid[comp[v]][k] += a.point[v][k];
    count[comp[v]] += 1.;
  }
  for(Index v = 0; v < a.number_of_real_vertices; ++v) {
    const Index c = comp[v];
    if(has[c]) continue;
    double d = 0.;
    for(int k = 0; k < 3; ++k) {
      const double x = a.point[v][k] - centroid[c][k] / count[c];
      d += x * x;
    }
    if(d > far[c]) far[c] = d, pick[c] = v;
  }
  std::vector<Index> sources = features;
  for(Index c = 0; c < nc; ++c)
    if(pick[c] != -1) sources.push_back(pick[c]);
  return sources;
}

} // namespace internal

/// \ingroup PkgReebSkeletonMapping
/// Model of `MappingFunctionPolicy`: Tierny et al.'s f_m, 1 at the feature
/// points, 0 at the vertices farthest from them, `1 - d(v, F) / max d(., F)`
/// in between, per connected component, measured with the method's distance
/// policy.  A component without a feature point is measured from its vertex
/// farthest from its centroid.  `Mapping::distance` is `d(v, F)`.
struct Feature_point_mapping
{
  template <class TriangleMesh, class Distance>
  Mapping operator()(const Indexed_mesh<TriangleMesh>& mesh, const Distance& distance,
                     const std::vector<Index>& feature_points) const
  {
    Mapping m;
    m.feature_points = feature_points;
    m.function = internal::feature_point_mapping_on_indices(
      mesh.arrays(), mesh.components(), mesh.number_of_components(), distance,
      internal::mapping_sources(mesh.arrays(), mesh.components(), mesh.number_of_components(), feature_points),
      m.distance);
    return m;
  }
};

/// \ingroup PkgReebSkeletonMapping
/// Model of `MappingFunctionPolicy`: a user's vertex function (a readable
/// vertex property map whose values convert to `double`), swept as it is;
/// no distance.  What the named parameter `vertex_function_map` selects.
template <class VertexFunctionMap>
struct Vertex_function_mapping
{
  VertexFunctionMap function;

  /// \throws Bad_input naming the first vertex whose value is NaN or infinite.
  template <class TriangleMesh, class Distance>
  Mapping operator()(const Indexed_mesh<TriangleMesh>& mesh, const Distance&,
                     const std::vector<Index>& feature_points) const
  {
    Mapping m;
    m.feature_points = feature_points;
    m.function = internal::checked_vertex_function(mesh, function);
    return m;
  }
};

/// \ingroup PkgReebSkeletonMapping
/// Writes to `f_m` (a writable vertex property map of `double`) the mapping
/// function of Tierny et al. (`Feature_point_mapping`) for the feature points
/// `feature_points` (a range of vertices of `tm`).  Invariant under rigid
/// motions and uniform scaling whenever the distance policy is.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{distance_policy} \cgalParamDescription{a `VertexDistancePolicy` bound to `tm`}
///     \cgalParamDefault{`Edge_dijkstra_distance<TriangleMesh>`} \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, tm)`} \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class VertexRange, class VertexFunctionMap,
          class NamedParameters = parameters::Default_named_parameters>
void feature_point_mapping_function(const TriangleMesh& tm, const VertexRange& feature_points,
                                    VertexFunctionMap f_m,
                                    const NamedParameters& np = parameters::default_values())
{
  check_input(tm, np);
  const Indexed_mesh<TriangleMesh> mesh(tm, np);
  std::vector<Index> features;
  for(auto v : feature_points) features.push_back(mesh.index(v));
  const Mapping m = internal::with_distance(mesh, np, [&](const auto& dist) {
    return Feature_point_mapping()(mesh, dist, features);
  });
  for(std::size_t i = 0; i < m.function.size(); ++i) put(f_m, mesh.vertex(Index(i)), m.function[i]);
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_MAPPING_FEATURE_POINT_MAPPING_FUNCTION_H
