// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Principal curvatures by local polynomial (jet) fitting: CGAL's
// `Monge_via_jet_fitting` (Cazals and Pouget 2005) on the k-ring of every
// vertex.  The kinematic Reeb graph snaps its region boundaries to minima
// of K_min (SPEC 3.6).

#ifndef REEB_SKELETON_CURVATURE_PRINCIPAL_CURVATURES_H
#define REEB_SKELETON_CURVATURE_PRINCIPAL_CURVATURES_H

#include <Reeb_skeleton/internal/Curvature_policy_base.h>
#include <Reeb_skeleton/internal/Vertex_jet_fitting.h>
#include <Reeb_skeleton/parameters.h>

#include <memory>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonCurvature
/// Model of `VertexCurvaturePolicy`: the principal curvatures `K_max >= K_min`
/// of a degree-2 jet fitted by least squares to the vertex and its
/// `jet_fitting_rings`-ring neighbourhood (default 2; more rings when it
/// holds fewer than 10 points), through CGAL's `Monge_via_jet_fitting`.
///
/// Sign: positive where the surface bends away from its outside (a sphere of
/// radius R has `K_min = K_max = 1/R`), negative in concave regions (the
/// crease around a limb where it meets the body has `K_min < 0`).  The
/// outside is the side the face normals point to, turned over on a closed
/// component whose faces turn inward (negative volume).
///
/// `operator()` writes `K_min`; `maximum_curvatures()` writes `K_max`.
/// Invariant under rigid motions and vertex renumbering (the neighbourhood
/// is listed in the mesh's rotation order, from the vertex), scales as
/// 1/length.  Everything is computed in the constructor.
template <class TriangleMesh>
class Principal_curvatures : public internal::Curvature_policy_base<TriangleMesh>
{
  typedef internal::Curvature_policy_base<TriangleMesh> Base;
  typedef Mesh_arrays::index index;

public:
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Principal_curvatures(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
    : Base(tm, np, typename Base::Without_triangles())
  {
    compute(parameters::choose_parameter(parameters::get_parameter(np, internal_np::jet_fitting_rings), 2));
  }

  /// Reuses arrays already built from `tm` with its default vertex index map.
  Principal_curvatures(const TriangleMesh& tm, std::shared_ptr<const Mesh_arrays> arrays, int rings = 2)
    : Base(tm, std::move(arrays), typename Base::Without_triangles())
  {
    compute(rings);
  }

  /// `VertexCurvaturePolicy`: `K_min`.
  template <class CurvatureMap>
  void operator()(CurvatureMap k) const { this->write(k, min_); }

  template <class CurvatureMap>
  void maximum_curvatures(CurvatureMap k) const { this->write(k, max_); }

  /// Index interface (by the default vertex index map), in the input's unit.
  const std::vector<double>& minimum_values() const { return min_; }
  const std::vector<double>& maximum_values() const { return max_; }
  /// `K_min` in the arrays' unit (`K_min / Mesh_arrays::scale`), finite and
  /// normal at any input scale: what the package's own stages use.
  const std::vector<double>& normalised_minimum_values() const { return min_normalised_; }

private:
  void compute(int rings)
  {
    const Mesh_arrays& a = this->arrays();
    const internal::Vertex_jet_fitting fit(a, rings);
    const index n = a.number_of_real_vertices;
    min_.assign(n, 0.);
    max_.assign(n, 0.);
    min_normalised_.assign(n, 0.);
    for(index v = 0; v < n; ++v) {
      double kmax, kmin;
      fit(v, kmax, kmin);
      // The points are normalised (Mesh_arrays::scale): curvatures, 1/length,
      // go back to the input's unit times the scale.
      max_[v] = kmax * a.scale;
      min_normalised_[v] = kmin;
      min_[v] = kmin * a.scale;
    }
  }

  std::vector<double> min_, max_, min_normalised_;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_CURVATURE_PRINCIPAL_CURVATURES_H
