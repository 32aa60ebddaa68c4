// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The mapping function mu of the kinematic Reeb graph (SPEC 3.4): the mean
// squared diffusion distance to the feature points, weighted by their areas.

#ifndef REEB_SKELETON_MAPPING_MEAN_DIFFUSION_ECCENTRICITY_H
#define REEB_SKELETON_MAPPING_MEAN_DIFFUSION_ECCENTRICITY_H

#include <Reeb_skeleton/Indexed_mesh.h>
#include <Reeb_skeleton/Mapping/Mapping.h>
#include <Reeb_skeleton/Mapping/feature_point_mapping_function.h>
#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/internal/Graph_distances.h>
#include <Reeb_skeleton/internal/Triangle_arrays.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// mu on indices:
///
///   mu(v) = (1 / area(M_c)) sum_{p in F_c} dhat^2(v, p) area(p),   dhat^2 = D^2 / area(M_c),
///
/// where `M_c` is the connected component of `v`, `F_c` the sources in it,
/// `area(p)` the mixed Voronoi area of `p` and `D = dist` (for the diffusion
/// distance, `dhat^2` is the scale-free squared diffusion distance: mu is
/// then invariant under similarities, and is the paper's mu times a constant
/// per component).  One distance query per source.  `closest`, if not null,
/// gets the distance to the closest source.
template <class Distance>
std::vector<double> mean_eccentricity_on_indices(const Mesh_arrays& a, const std::vector<Index>& component,
                                                 Index number_of_components, const Distance& dist,
                                                 const std::vector<Index>& sources,
                                                 std::vector<double>* closest = nullptr)
{
  typedef Index index;
  const index n = a.number_of_real_vertices;
  const Vertex_geometry g = vertex_geometry(a, make_triangle_arrays(a));
  std::vector<double> area(number_of_components, 0.);
  for(index v = 0; v < n; ++v) area[component[v]] += g.mixed_area[v];

  std::vector<index> s(sources);
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  std::vector<double> mu(n, 0.), d;
  if(closest) closest->assign(n, infinity());
  // The areas are in the arrays' normalised unit (Mesh_arrays::scale), the
  // distances in the input's: they meet in the normalised one, where their
  // squares neither overflow nor underflow.
  const double scale = a.scale;
  for(index p : s) {
    dist(std::vector<index>(1, p), d);
    const index c = component[p];
    const double w = g.mixed_area[p] / (area[c] * area[c]);
    for(index v = 0; v < n; ++v) {
      if(component[v] != c) continue;
      const double x = d[v] * scale;
      mu[v] += w * x * x;
      if(closest) (*closest)[v] = (std::min)((*closest)[v], d[v]);
    }
  }
  return mu;
}

} // namespace internal

/// \ingroup PkgReebSkeletonMapping
/// Model of `MappingFunctionPolicy`: the mean eccentricity mu of the
/// kinematic Reeb graph (SPEC 3.4, paper 002 eq. 4),
///
///   mu(v) = (1 / area(M)) sum_{p in F} d^2(v, p) area(p),
///
/// `F` the feature points of `v`'s connected component, `area(p)` the mixed
/// Voronoi area of `p`, `d^2` the squared distance of the method's distance
/// policy made scale-free (divided by the component's area): with the
/// diffusion distance (`Diffusion_distance`) it is the paper's
/// `int d_t^2 d(log t)` times the area, so mu differs from the paper's by a
/// constant factor per component and is invariant under similarities.  Small
/// near the centre of the shape, large at its extremities.  Any distance
/// policy works (with a geodesic one mu is a geodesic eccentricity).  A
/// component without a feature point is measured from its vertex farthest
/// from its centroid.  One distance query per feature point;
/// `Mapping::distance` is the distance to the closest one.
struct Mean_diffusion_eccentricity
{
  template <class TriangleMesh, class Distance>
  Mapping operator()(const Indexed_mesh<TriangleMesh>& mesh, const Distance& distance,
                     const std::vector<Index>& feature_points) const
  {
    Mapping m;
    m.feature_points = feature_points;
    m.function = internal::mean_eccentricity_on_indices(
      mesh.arrays(), mesh.components(), mesh.number_of_components(), distance,
      internal::mapping_sources(mesh.arrays(), mesh.components(), mesh.number_of_components(), feature_points),
      &m.distance);
    return m;
  }
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_MAPPING_MEAN_DIFFUSION_ECCENTRICITY_H
