// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The numerical core of the spectral methods (SPEC 3.1-3.2): the cotangent
// Laplacian and its intrinsic Delaunay fallback, Spectra's shift-and-invert
// eigenpairs against the sphere's known spectrum, the closed form of the
// log-time heat integral, the contract of `Diffusion_distance` as a
// `VertexDistancePolicy`, and the principal curvatures from jet fitting.

#include <catch2/catch.hpp>

#include "mesh_transforms.h"
#include "procedural_shapes.h"

#include <Reeb_skeleton/Curvature/Principal_curvatures.h>
#include <Reeb_skeleton/Distance/Diffusion_distance.h>
#include <Reeb_skeleton/Spectral/Cotangent_laplacian.h>
#include <Reeb_skeleton/Spectral/Diffusion_embedding.h>
#include <Reeb_skeleton/Spectral/Laplace_beltrami_spectrum.h>
#include <Reeb_skeleton/Spectral/Shift_invert_eigensolver.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace {

namespace RS = Reeb_skeleton;
namespace RT = Reeb_skeleton::testing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Surface_mesh;
typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron;
typedef RS::internal::Mesh_arrays::index index;
const double pi = 3.14159265358979323846;

// A unit sphere without exact symmetry: a geodesic sphere whose vertices are
// moved at random in their tangent plane by up to `jitter` edge lengths and
// projected back.  (On the exact geodesic sphere, icosahedral symmetry makes
// some eigenvalues exactly multiple, which a single-vector Lanczos method
// cannot resolve; real meshes have no such symmetry.)
RT::Soup jittered_sphere(std::size_t frequency, double jitter, std::uint32_t seed)
{
  RT::Soup s = RT::geodesic_sphere(frequency);
  RT::Seeded_random rnd(seed);
  const double h = 1.1 / double(frequency); // about the edge length
  for(Point& p : s.points) {
    const K::Vector_3 n = p - CGAL::ORIGIN;
    // A tangent frame: any vector not parallel to n, made orthogonal.
    const K::Vector_3 any = std::abs(n.x()) < 0.9 ? K::Vector_3(1, 0, 0) : K::Vector_3(0, 1, 0);
    K::Vector_3 e1 = CGAL::cross_product(n, any);
    e1 = e1 / std::sqrt(e1.squared_length());
    const K::Vector_3 e2 = CGAL::cross_product(n, e1);
    const double a = jitter * h * (2. * rnd.uniform() - 1.), b = jitter * h * (2. * rnd.uniform() - 1.);
    const K::Vector_3 q = n + a * e1 + b * e2;
    p = CGAL::ORIGIN + q / std::sqrt(q.squared_length());
  }
  return s;
}

struct Spectrum_of
{
  RS::internal::Mesh_arrays arrays;
  std::vector<index> component;
  index nc = 0;
  template <class Mesh>
  explicit Spectrum_of(const Mesh& m) : arrays(RS::internal::make_mesh_arrays(m))
  {
    nc = RS::internal::connected_components(arrays, component);
  }
};

} // namespace

TEST_CASE("Sphere: the first 100 area-normalised eigenvalues are l(l+1)", "[spectral]")
{
  for(RS::Laplacian_triangulation mode : {RS::Laplacian_triangulation::intrinsic_delaunay, RS::Laplacian_triangulation::input}) {
    const Surface_mesh m = RT::soup_to_mesh<Surface_mesh>(jittered_sphere(40, 0.25, 7));
    Spectrum_of s(m);
    RS::Spectrum_options o;
    o.triangulation = mode;
    const RS::Laplace_beltrami_spectrum spectrum(s.arrays, s.component, s.nc, o);
    REQUIRE(spectrum.components().size() == 1);
    const RS::Component_spectrum& c = spectrum.components()[0];
    const RS::Eigenpairs& e = c.eigenpairs;
    REQUIRE(e.values.size() == 100);
    double worst = 0.;
    std::size_t i = 0;
    for(int l = 0; l <= 9; ++l)
      for(int m2 = -l; m2 <= l; ++m2, ++i) {
        const double normalised = e.values[Eigen::Index(i)] * c.area / (4. * pi);
        if(l == 0) CHECK(std::abs(normalised) < 1e-8);
        else worst = (std::max)(worst, std::abs(normalised / (l * (l + 1.)) - 1.));
      }
    INFO("mode " << int(mode) << " worst relative error " << worst << " flips " << spectrum.number_of_flips());
    CHECK(worst < 0.01);
    // Residuals and M-orthonormality.
    RS::Cotangent_laplacian L = RS::cotangent_laplacians(s.arrays, s.component, s.nc, mode)[0];
    double residual = 0.;
    for(Eigen::Index j = 0; j < e.values.size(); ++j) {
      const Eigen::VectorXd Mphi = L.mass.cwiseProduct(e.vectors.col(j));
      residual = (std::max)(residual, (L.stiffness * e.vectors.col(j) - e.values[j] * Mphi).norm() / Mphi.norm());
    }
    CHECK(residual <= 1e-6);
    const Eigen::MatrixXd G = e.vectors.transpose() * L.mass.asDiagonal() * e.vectors;
    CHECK((G - Eigen::MatrixXd::Identity(G.rows(), G.cols())).cwiseAbs().maxCoeff() <= 1e-8);
  }
}
