// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Discrete Gaussian curvature: angle defect over mixed Voronoi area
// (Meyer, Desbrun, Schroeder, Barr, "Discrete differential-geometry operators
// for triangulated 2-manifolds", 2002).  CGAL 5.5 has no discrete Gaussian
// curvature (its `Monge_via_jet_fitting` fits a local polynomial instead, which
// is costlier and loses the Gauss-Bonnet identity), hence this policy.

#ifndef REEB_SKELETON_CURVATURE_GAUSSIAN_CURVATURE_H
#define REEB_SKELETON_CURVATURE_GAUSSIAN_CURVATURE_H

#include <Reeb_skeleton/internal/Curvature_policy_base.h>
#include <Reeb_skeleton/parameters.h>

#include <cmath>
#include <memory>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonCurvature
/// Model of `VertexCurvaturePolicy`: the discrete Gaussian curvature
/// `K(v) = defect(v) / A_mixed(v)` of Meyer et al. 2002, where
/// `defect(v) = 2 pi - sum of the corner angles at v` at an interior vertex and
/// `pi - sum` at a boundary vertex, and `A_mixed` is the mixed Voronoi area.
///
/// The angle defects are the integrated curvature: by the discrete
/// Gauss-Bonnet theorem their sum over a component is exactly `2 pi chi`
/// (Euler characteristic), with or without boundary; at a boundary vertex the
/// defect is the turning angle of the boundary (its geodesic curvature), so
/// `K` there mixes surface and boundary curvature: 0 along a straight boundary
/// of a plane, positive at a convex corner of it.
///
/// A vertex without face gets `K = 0`.
/// Everything is computed in the constructor (O(n)); the queries copy.
/// Named parameters: `vertex_point_map`; `integrated_curvature(true)` makes
/// `operator()` write the angle defects instead of `K`.
template <class TriangleMesh>
class Gaussian_curvature : public internal::Curvature_policy_base<TriangleMesh>
{
  typedef internal::Curvature_policy_base<TriangleMesh> Base;

public:
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Gaussian_curvature(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
    : Base(tm, np, typename Base::Without_triangles()), integrated_(parameters::choose_parameter(
                        parameters::get_parameter(np, internal_np::integrated_curvature), false))
  {
    compute();
  }

  /// Reuses arrays already built from `tm` with its default vertex index map.
  Gaussian_curvature(const TriangleMesh& tm, std::shared_ptr<const Mesh_arrays> arrays,
                     bool integrated = false)
    : Base(tm, std::move(arrays), typename Base::Without_triangles()), integrated_(integrated)
  {
    compute();
  }

  /// `VertexCurvaturePolicy`: `K(v)` (or the angle defect with `integrated_curvature(true)`).
  template <class CurvatureMap>
  void operator()(CurvatureMap k) const { this->write(k, integrated_ ? defect_ : k_); }

  /// The angle defects (integrated Gaussian curvature), whatever the option.
  template <class DefectMap>
  void angle_defects(DefectMap d) const { this->write(d, defect_); }

  /// The mixed Voronoi areas; they sum to the area of the mesh.
  template <class AreaMap>
  void mixed_areas(AreaMap a) const { this->write(a, area_); }

  /// Index interface (by the default vertex index map).
  const std::vector<double>& values() const { return integrated_ ? defect_ : k_; }
  /// `K` in the unit of the arrays (`K / Mesh_arrays::scale^2`): finite at
  /// any input scale, where `K` itself may leave the range of a double (a
  /// mesh 1e-160 across has curvatures near 1e320).
  const std::vector<double>& normalised_values() const { return k_normalised_; }
  const std::vector<double>& angle_defect_values() const { return defect_; }
  const std::vector<double>& mixed_area_values() const { return area_; }

private:
  void compute()
  {
    // From the halfedges: the same corners, in the same order, as through
    // Triangle_arrays, which this policy does not build (see
    // internal::vertex_angles_and_areas).
    internal::Defects_and_areas g = internal::angle_defects_and_areas(this->arrays());
    const std::size_t n = g.defect.size();
    // The arrays are normalised (Mesh_arrays::scale): areas back to the input's unit.
    const double s2 = this->arrays().scale * this->arrays().scale;
    defect_ = std::move(g.defect);
    k_.resize(n);
    area_.resize(n);
    for(std::size_t v = 0; v < n; ++v) area_[v] = g.mixed_area[v] / s2;
    k_normalised_.resize(n);
    for(std::size_t v = 0; v < n; ++v) {
      // A vertex without face (rejected by the package's input checks) keeps
      // its defect 2 pi (a point has chi = 1) but gets K = 0, not infinity.
      k_[v] = area_[v] > 0. ? defect_[v] / area_[v] : 0.;
      k_normalised_[v] = g.mixed_area[v] > 0. ? defect_[v] / g.mixed_area[v] : 0.;
    }
  }

  bool integrated_;
  std::vector<double> defect_, k_, area_, k_normalised_;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_CURVATURE_GAUSSIAN_CURVATURE_H
