// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Principal curvatures by local polynomial (jet) fitting: CGAL's
// `Monge_via_jet_fitting` (Cazals and Pouget 2005) on the k-ring of every
// vertex.  The kinematic Reeb graph snaps its region boundaries to minima
// of K_min (SPEC 3.6).

#ifndef REEB_SKELETON_CURVATURE_PRINCIPAL_CURVATURES_H
#define REEB_SKELETON_CURVATURE_PRINCIPAL_CURVATURES_H

#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/internal/Curvature_policy_base.h>
#include <Reeb_skeleton/parameters.h>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <memory>
#include <string>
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
    : Base(tm, np)
  {
    compute(parameters::choose_parameter(parameters::get_parameter(np, internal_np::jet_fitting_rings), 2));
  }

  /// Reuses arrays already built from `tm` with its default vertex index map.
  Principal_curvatures(const TriangleMesh& tm, std::shared_ptr<const Mesh_arrays> arrays, int rings = 2)
    : Base(tm, std::move(arrays))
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
    if(rings < 1)
      throw Bad_input(Input_problem::invalid_parameter, "jet_fitting_rings must be >= 1, got " + std::to_string(rings));
    typedef CGAL::Simple_cartesian<double> K;
    typedef CGAL::Monge_via_jet_fitting<K> Fitting;
    const Mesh_arrays& a = this->arrays();
    const internal::Triangle_arrays& t = this->triangles();
    const internal::Vertex_geometry g = internal::vertex_geometry(a, t);
    const std::vector<signed char> sign = internal::outward_signs(a, t);
    const index n = a.number_of_real_vertices;
    min_.assign(n, 0.);
    max_.assign(n, 0.);
    min_normalised_.assign(n, 0.);

    std::vector<int> seen(n, -1);
    std::vector<index> ring;
    std::vector<K::Point_3> points;
    Fitting fitting;
    for(index v = 0; v < n; ++v) {
      // Breadth-first rings from v, in rotation order.
      ring.assign(1, v);
      seen[v] = v;
      std::size_t begin = 0;
      for(int r = 0; r < 8 && (r < rings || ring.size() < 10); ++r) {
        const std::size_t end = ring.size();
        for(std::size_t i = begin; i < end; ++i)
          for(const index* h = a.out_halfedges_begin(ring[i]); h != a.out_halfedges_end(ring[i]); ++h) {
            const index u = a.target[*h];
            if(a.is_virtual(u) || seen[u] == v) continue;
            seen[u] = v;
            ring.push_back(u);
          }
        if(ring.size() == end) break; // the whole component
        begin = end;
      }
      if(ring.size() < 6) continue; // too few points for a quadric: 0
      points.clear();
      for(index u : ring) points.emplace_back(a.point[u][0], a.point[u][1], a.point[u][2]);
      typename Fitting::Monge_form m = fitting(points.begin(), points.end(), 2, 2);
      // Inward normal: CGAL's z = (k1 x^2 + k2 y^2) / 2 along it is positive
      // on a sphere.
      const double o = -double(sign[v]);
      m.comply_wrt_given_normal(K::Vector_3(o * g.normal[v][0], o * g.normal[v][1], o * g.normal[v][2]));
      // The points are normalised (Mesh_arrays::scale): curvatures, 1/length,
      // go back to the input's unit times the scale.
      max_[v] = m.principal_curvatures(0) * a.scale;
      min_normalised_[v] = m.principal_curvatures(1);
      min_[v] = min_normalised_[v] * a.scale;
    }
  }

  std::vector<double> min_, max_, min_normalised_;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_CURVATURE_PRINCIPAL_CURVATURES_H
