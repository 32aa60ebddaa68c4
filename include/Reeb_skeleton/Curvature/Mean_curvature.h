// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Discrete mean curvature from the cotangent Laplacian over the mixed area
// (Meyer, Desbrun, Schroeder, Barr 2002, section 3.5 and 4).

#ifndef REEB_SKELETON_CURVATURE_MEAN_CURVATURE_H
#define REEB_SKELETON_CURVATURE_MEAN_CURVATURE_H

#include <Reeb_skeleton/internal/Curvature_policy_base.h>
#include <Reeb_skeleton/parameters.h>

#include <cmath>
#include <memory>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonCurvature
/// Model of `VertexCurvaturePolicy`: the discrete mean curvature of Meyer et
/// al. 2002.  The mean-curvature normal is
/// `K(v) = 1 / (2 A_mixed(v)) * sum_u (cot alpha_vu + cot beta_vu) (x_v - x_u)`
/// (`= -Delta x`, the cotangent Laplacian of the position) and
/// `H(v) = |K(v)| / 2`, signed by `K(v) . n(v)` with `n` the area-weighted
/// vertex normal: positive where the surface is convex (`1/r` on a sphere of
/// radius `r`), negative where it is concave.  On a closed component `n`
/// points out of the solid (by the sign of the enclosed volume) whatever the
/// faces' orientation; on a component with boundary it follows the faces.
///
/// At a boundary vertex the Laplacian misses the fan beyond the boundary and
/// has a large tangential part; there `H = K(v) . n(v) / 2` (the normal
/// component only), which is exact for a plane and a fair estimate elsewhere.
///
/// A vertex without face gets `H = 0`.
/// Everything is computed in the constructor (O(n)).  Named parameters:
/// `vertex_point_map`.
template <class TriangleMesh>
class Mean_curvature : public internal::Curvature_policy_base<TriangleMesh>
{
  typedef internal::Curvature_policy_base<TriangleMesh> Base;
  typedef Index index;

public:
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Mean_curvature(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
    : Base(tm, np)
  {
    compute();
  }

  /// Reuses arrays already built from `tm` with its default vertex index map.
  Mean_curvature(const TriangleMesh& tm, std::shared_ptr<const Mesh_arrays> arrays)
    : Base(tm, std::move(arrays))
  {
    compute();
  }

  /// `VertexCurvaturePolicy`: the signed mean curvature `H(v)`.
  template <class CurvatureMap>
  void operator()(CurvatureMap k) const { this->write(k, h_); }

  /// Index interface (by the default vertex index map).
  const std::vector<double>& values() const { return h_; }

private:
  void compute()
  {
    using namespace internal;
    const Mesh_arrays& a = this->arrays();
    const Triangle_arrays& t = this->triangles();
    const Vertex_geometry g = vertex_geometry(a, t);
    const std::vector<signed char> sign = outward_signs(a);
    const index n = t.number_of_vertices;
    h_.assign(n, 0.);
    for(index v = 0; v < n; ++v) {
      // Face (v, q, r) holds the angle at r opposite edge vq and the one at q opposite vr.
      Vec3 k = {{0., 0., 0.}};
      for_each_corner(a, t, v, [&](const Vec3& p, const Vec3& q, const Vec3& r) {
        const Vec3 pq = q - p, pr = r - p, qr = r - q;
        const double twice_area = norm(cross(pq, pr));
        const double cot_q = -dot(pq, qr) / twice_area, cot_r = dot(pr, qr) / twice_area;
        k = k + ((-cot_r) * pq + (-cot_q) * pr);
      });
      if(!(g.mixed_area[v] > 0.)) continue; // a vertex without face: H = 0
      k = (1. / (2. * g.mixed_area[v])) * k;
      const Vec3 nv = double(sign[v]) * normalized(g.normal[v]);
      const double kn = dot(k, nv);
      h_[v] = t.on_boundary[v] ? kn / 2. : (kn < 0. ? -norm(k) / 2. : norm(k) / 2.);
      h_[v] *= a.scale; // 1 / length: back to the input's unit (Mesh_arrays::scale)
    }
  }

  std::vector<double> h_;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_CURVATURE_MEAN_CURVATURE_H
