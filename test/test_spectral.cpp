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
#include <Reeb_skeleton/Distance/vertex_distances.h>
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

// Its own namespace: the test files share translation units (test/CMakeLists.txt).
namespace test_spectral {

namespace {

namespace RS = Reeb_skeleton;
namespace RT = Reeb_skeleton::testing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Surface_mesh;
typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron;
typedef RS::Index Index;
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
  RS::Mesh_arrays arrays;
  std::vector<Index> component;
  Index nc = 0;
  template <class Mesh>
  explicit Spectrum_of(const Mesh& m) : arrays(RS::make_mesh_arrays(m))
  {
    nc = RS::connected_components(arrays, component);
  }
};

} // namespace

TEST_CASE("Sphere: the first 100 area-normalised eigenvalues are l(l+1)", "[spectral]")
{
  // (The input triangulation is tested against the Delaunay one below.)
  for(RS::Laplacian_triangulation mode : {RS::Laplacian_triangulation::intrinsic_delaunay}) {
    // Radius 3, not a power of two: the eigenpairs are computed on the
    // normalised arrays (Mesh_arrays::scale) and checked in the input's unit.
    const double R = 3.;
    RT::Soup sphere = jittered_sphere(40, 0.25, 7);
    for(Point& p : sphere.points) p = Point(R * p.x(), R * p.y(), R * p.z());
    const Surface_mesh m = RT::soup_to_mesh<Surface_mesh>(sphere);
    Spectrum_of s(m);
    REQUIRE(s.arrays.scale != 1.);
    RS::Spectrum_options o;
    o.triangulation = mode;
    const RS::Laplace_beltrami_spectrum spectrum(s.arrays, s.component, s.nc, o);
    REQUIRE(spectrum.components().size() == 1);
    const RS::Component_spectrum& c = spectrum.components()[0];
    const RS::Eigenpairs& e = c.eigenpairs;
    REQUIRE(e.values.size() == 100);
    // In the input's unit: lambda * scale^2, area / scale^2.
    const double s2 = spectrum.scale() * spectrum.scale();
    const double area = c.area / s2;
    CHECK(area == Approx(4. * pi * R * R).epsilon(0.01));
    double worst = 0., worst_unnormalised = 0.;
    std::size_t i = 0;
    for(int l = 0; l <= 9; ++l)
      for(int m2 = -l; m2 <= l; ++m2, ++i) {
        const double lambda = e.values[Eigen::Index(i)] * s2;
        const double normalised = lambda * area / (4. * pi);
        if(l == 0) CHECK(std::abs(normalised) < 1e-8);
        else {
          worst = (std::max)(worst, std::abs(normalised / (l * (l + 1.)) - 1.));
          worst_unnormalised = (std::max)(worst_unnormalised, std::abs(lambda * R * R / (l * (l + 1.)) - 1.));
        }
      }
    INFO("mode " << int(mode) << " worst relative error " << worst << " (against l(l+1)/R^2 without the area "
                 << worst_unnormalised << ") flips " << spectrum.number_of_flips());
    CHECK(worst < 0.01);
    CHECK(worst_unnormalised < 0.015);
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

namespace {

// Latitude-longitude sphere with few meridians and many parallels: long
// thin triangles whose angle opposite the diagonal is about 165 degrees.
RT::Soup obtuse_sphere(std::size_t meridians, std::size_t parallels)
{
  RT::Soup s;
  s.points.emplace_back(0, 0, -1);
  for(std::size_t j = 1; j < parallels; ++j) {
    const double theta = pi * double(j) / double(parallels);
    for(std::size_t i = 0; i < meridians; ++i) {
      const double phi = 2. * pi * (double(i) + 0.5 * double(j % 2)) / double(meridians);
      s.points.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), -std::cos(theta));
    }
  }
  s.points.emplace_back(0, 0, 1);
  const std::size_t top = s.points.size() - 1;
  auto id = [&](std::size_t j, std::size_t i) { return 1 + (j - 1) * meridians + i % meridians; };
  for(std::size_t i = 0; i < meridians; ++i) s.triangles.push_back({{0, id(1, i + 1), id(1, i)}});
  for(std::size_t j = 1; j + 1 < parallels; ++j)
    for(std::size_t i = 0; i < meridians; ++i) {
      if(j % 2 == 1) {
        s.triangles.push_back({{id(j, i), id(j, i + 1), id(j + 1, i)}});
        s.triangles.push_back({{id(j, i + 1), id(j + 1, i + 1), id(j + 1, i)}});
      } else {
        s.triangles.push_back({{id(j, i), id(j + 1, i + 1), id(j + 1, i)}});
        s.triangles.push_back({{id(j, i), id(j, i + 1), id(j + 1, i + 1)}});
      }
    }
  for(std::size_t i = 0; i < meridians; ++i) s.triangles.push_back({{top, id(parallels - 1, i), id(parallels - 1, i + 1)}});
  return s;
}

double worst_sphere_error(const RS::Laplace_beltrami_spectrum& spectrum, int max_l)
{
  const RS::Component_spectrum& c = spectrum.components()[0];
  double worst = 0.;
  std::size_t i = 1;
  for(int l = 1; l <= max_l; ++l)
    for(int m = -l; m <= l; ++m, ++i)
      worst = (std::max)(worst, std::abs(c.eigenpairs.values[Eigen::Index(i)] * c.area / (4. * pi) / (l * (l + 1.)) - 1.));
  return worst;
}

} // namespace

TEST_CASE("Intrinsic Delaunay: non-negative weights, same area, better spectrum on obtuse triangles", "[spectral]")
{
  const RT::Soup soup = obtuse_sphere(32, 160);
  REQUIRE(RT::is_closed_manifold(soup));
  const Surface_mesh m = RT::soup_to_mesh<Surface_mesh>(soup);
  Spectrum_of s(m);
  const RS::Cotangent_laplacian input =
    RS::cotangent_laplacians(s.arrays, s.component, s.nc, RS::Laplacian_triangulation::input)[0];
  const RS::Cotangent_laplacian idt =
    RS::cotangent_laplacians(s.arrays, s.component, s.nc, RS::Laplacian_triangulation::intrinsic_delaunay)[0];
  CHECK(idt.flips > 100);
  CHECK(idt.delaunay);
  auto min_offdiagonal = [](const Eigen::SparseMatrix<double>& S) {
    double w = std::numeric_limits<double>::infinity();
    for(Eigen::Index j = 0; j < S.outerSize(); ++j)
      for(Eigen::SparseMatrix<double>::InnerIterator it(S, j); it; ++it)
        if(it.row() != it.col()) w = (std::min)(w, -it.value());
    return w;
  };
  CHECK(min_offdiagonal(input.stiffness) < -1.);        // the input has strongly negative weights
  CHECK(min_offdiagonal(idt.stiffness) >= -1e-12);      // none after the flips
  // The flips keep the surface: the same total area (up to rounding), and
  // S 1 = 0, S symmetric, on both.
  // (The Laplacian is built on the normalised arrays: areas times scale^2.)
  const double s2 = s.arrays.scale * s.arrays.scale;
  CHECK(idt.area / s2 == Approx(RT::soup_area(soup)).epsilon(1e-12));
  for(const RS::Cotangent_laplacian* L : {&input, &idt}) {
    const Eigen::VectorXd one = Eigen::VectorXd::Ones(L->stiffness.rows());
    CHECK((L->stiffness * one).cwiseAbs().maxCoeff() < 1e-9);
    CHECK((Eigen::SparseMatrix<double>(L->stiffness.transpose()) - L->stiffness).norm() < 1e-12);
    CHECK(L->mass.minCoeff() > 0.);
  }
  // The spectrum: the Delaunay one is much closer to l(l+1) (l <= 5).
  RS::Spectrum_options o;
  o.number_of_eigenpairs = 36;
  o.triangulation = RS::Laplacian_triangulation::input;
  const double e_input = worst_sphere_error(RS::Laplace_beltrami_spectrum(s.arrays, s.component, s.nc, o), 5);
  o.triangulation = RS::Laplacian_triangulation::intrinsic_delaunay;
  const double e_idt = worst_sphere_error(RS::Laplace_beltrami_spectrum(s.arrays, s.component, s.nc, o), 5);
  INFO("worst relative eigenvalue error, l <= 5: input " << e_input << ", intrinsic Delaunay " << e_idt);
  CHECK(e_idt < 0.5 * e_input);
}

TEST_CASE("Log-time heat integral: closed form through E1 against quadrature", "[spectral]")
{
  for(double lambda : {0.01, 0.7, 3., 250.})
    for(auto range : {std::make_pair(0.001, 0.5), std::make_pair(0.2, 40.)}) {
      const double t1 = range.first, t2 = range.second;
      // Composite Simpson on u = log t.
      const int n = 20000;
      const double a = std::log(t1), b = std::log(t2), h = (b - a) / n;
      double q = 0.;
      for(int i = 0; i <= n; ++i) {
        const double w = (i == 0 || i == n) ? 1. : (i % 2 ? 4. : 2.);
        q += w * std::exp(-lambda * std::exp(a + i * h));
      }
      q *= h / 3.;
      CHECK(RS::log_time_heat_weight(lambda, t1, t2) == Approx(q).epsilon(1e-9).margin(1e-300));
    }
  CHECK(RS::log_time_heat_weight(1e4, 1., 2.) == 0.); // underflow is 0, not an error
}

TEST_CASE("Shift-invert eigensolver: agrees with the dense solver, reuses its analysis", "[spectral]")
{
  const Surface_mesh m = RT::soup_to_mesh<Surface_mesh>(jittered_sphere(8, 0.3, 3)); // 642 vertices
  Spectrum_of s(m);
  const RS::Cotangent_laplacian L = RS::cotangent_laplacians(s.arrays, s.component, s.nc)[0];
  const double sigma = -0.01 / L.area;
  RS::Eigensolver_options lanczos, dense;
  lanczos.dense_limit = 0;
  dense.dense_limit = 100000;
  RS::Shift_invert_eigensolver a(lanczos), b(dense);
  const RS::Eigenpairs ea = a.solve(L.stiffness, L.mass, sigma, 40);
  const RS::Eigenpairs eb = b.solve(L.stiffness, L.mass, sigma, 40);
  CHECK_FALSE(ea.dense);
  CHECK(eb.dense);
  REQUIRE(ea.values.size() == 40);
  REQUIRE(eb.values.size() == 40);
  for(Eigen::Index i = 1; i < 40; ++i) CHECK(ea.values[i] == Approx(eb.values[i]).epsilon(1e-9));

  // The same matrix again: no new analysis, bit-identical eigenpairs.
  const RS::Eigenpairs again = a.solve(L.stiffness, L.mass, sigma, 40);
  CHECK(a.number_of_analyses() == 1);
  CHECK(a.number_of_factorizations() == 2);
  CHECK(again.values == ea.values);
  CHECK(again.vectors == ea.vectors);

  // Another frame of the same connectivity (input triangulation: a pattern
  // inside the first one) is only factored numerically, and gives what a
  // fresh solver gives (to rounding: the orderings differ).
  Surface_mesh moved = m;
  RT::apply_affine(moved, RT::shear_matrix(0.3, 0.1), K::Vector_3(0, 0, 0));
  Spectrum_of s2(moved);
  const RS::Cotangent_laplacian L2 =
    RS::cotangent_laplacians(s2.arrays, s2.component, s2.nc, RS::Laplacian_triangulation::input)[0];
  const RS::Eigenpairs e2 = a.solve(L2.stiffness, L2.mass, -0.01 / L2.area, 40);
  CHECK(a.number_of_analyses() == 1);
  RS::Shift_invert_eigensolver fresh(lanczos);
  const RS::Eigenpairs e2_fresh = fresh.solve(L2.stiffness, L2.mass, -0.01 / L2.area, 40);
  for(Eigen::Index i = 1; i < 40; ++i) CHECK(e2_fresh.values[i] == Approx(e2.values[i]).epsilon(1e-10));
  // A pattern with new entries is analysed once more, on the union; the
  // first pattern is then contained in it.
  const RS::Cotangent_laplacian L3 = RS::cotangent_laplacians(s2.arrays, s2.component, s2.nc)[0];
  REQUIRE(L3.flips > 0);
  a.solve(L3.stiffness, L3.mass, -0.01 / L3.area, 40);
  CHECK(a.number_of_analyses() == 2);
  a.solve(L.stiffness, L.mass, sigma, 40);
  CHECK(a.number_of_analyses() == 2);
}

TEST_CASE("Shift-invert eigensolver: an interior shift gives the k smallest pairs, or is refused", "[spectral]")
{
  // 2562 vertices; k = 49 takes the l <= 6 eigenspaces whole (l(l+1) / R^2).
  const Surface_mesh m = RT::soup_to_mesh<Surface_mesh>(jittered_sphere(16, 0.3, 7));
  Spectrum_of s(m);
  const RS::Cotangent_laplacian L = RS::cotangent_laplacians(s.arrays, s.component, s.nc)[0];
  const std::size_t k = 49;
  const double sigma = -0.01 / L.area;
  RS::Eigensolver_options options;
  options.dense_limit = 0;
  RS::Shift_invert_eigensolver reference_solver(options), solver(options);
  const RS::Eigenpairs reference = reference_solver.solve(L.stiffness, L.mass, sigma, k);
  const double weyl = RS::internal::weyl_estimate(k, L.area, 0.);
  REQUIRE(reference.values[Eigen::Index(k) - 1] == Approx(weyl).epsilon(0.25)); // what the spectrum passes

  const RS::Eigenpairs e = solver.solve(L.stiffness, L.mass, sigma, k, weyl);
  CHECK(solver.number_of_interior_failures() == 0);
  REQUIRE(e.values.size() == Eigen::Index(k));
  CHECK(e.solves < reference.solves); // the point of it
  const double top = reference.values[Eigen::Index(k) - 1];
  for(Eigen::Index i = 0; i < Eigen::Index(k); ++i) {
    CHECK(std::abs(e.values[i] - reference.values[i]) <= 1e-9 * top);
    const Eigen::VectorXd Mphi = L.mass.cwiseProduct(e.vectors.col(i));
    CHECK((L.stiffness * e.vectors.col(i) - e.values[i] * Mphi).norm() <= 1e-6 * top * Mphi.norm());
  }
  const Eigen::MatrixXd gram = e.vectors.transpose() * L.mass.asDiagonal() * e.vectors;
  CHECK((gram - Eigen::MatrixXd::Identity(gram.rows(), gram.cols())).cwiseAbs().maxCoeff() <= 1e-8);
  // The same eigenspaces: the projection of every vector on the reference's
  // span keeps its M-norm.
  const Eigen::MatrixXd coefficients = reference.vectors.transpose() * L.mass.asDiagonal() * e.vectors;
  for(Eigen::Index i = 0; i < Eigen::Index(k); ++i) CHECK(coefficients.col(i).norm() == Approx(1.).epsilon(1e-8));

  // An estimate three times too large puts the shift above lambda_{k+1} / 2:
  // the k nearest pairs are not the k smallest, the inertia count refuses
  // them and the solve about sigma answers.
  RS::Shift_invert_eigensolver misled(options);
  const RS::Eigenpairs f = misled.solve(L.stiffness, L.mass, sigma, k, 3. * weyl);
  CHECK(misled.number_of_interior_failures() == 1);
  REQUIRE(f.values.size() == Eigen::Index(k));
  CHECK(f.values == reference.values);

  // A fraction outside [0, 0.5) is refused by name; 0 turns the shift off.
  for(double bad : {-0.1, 0.5, std::numeric_limits<double>::quiet_NaN()}) {
    RS::Spectrum_options o;
    o.solver.interior_shift = bad;
    CHECK_THROWS_WITH(RS::Laplace_beltrami_spectrum(s.arrays, s.component, s.nc, o),
                      Catch::Contains("interior_shift must be in [0, 0.5)"));
  }
  RS::Spectrum_options off;
  off.solver.interior_shift = 0.;
  off.number_of_eigenpairs = k;
  const RS::Laplace_beltrami_spectrum plain(s.arrays, s.component, s.nc, off);
  CHECK(plain.components()[0].eigenpairs.solves == reference.solves);
}

TEST_CASE("Shift-invert eigensolver: a converged warm start gives the cold answer; another is refused", "[spectral]")
{
  const Surface_mesh m = RT::soup_to_mesh<Surface_mesh>(jittered_sphere(8, 0.3, 5)); // 642 vertices
  RS::Eigensolver_options lanczos;
  lanczos.dense_limit = 0;
  const std::size_t k = 36; // l <= 5: a wide gap to lambda_37 (l = 6)
  auto laplacian = [](const Surface_mesh& mesh) {
    Spectrum_of s(mesh);
    return RS::cotangent_laplacians(s.arrays, s.component, s.nc)[0];
  };
  auto residual_and_orthonormality = [](const RS::Cotangent_laplacian& L, const RS::Eigenpairs& e) {
    double residual = 0.;
    for(Eigen::Index j = 0; j < e.values.size(); ++j) {
      const Eigen::VectorXd Mphi = L.mass.cwiseProduct(e.vectors.col(j));
      residual = (std::max)(residual, (L.stiffness * e.vectors.col(j) - e.values[j] * Mphi).norm() / Mphi.norm());
    }
    const Eigen::MatrixXd gram = e.vectors.transpose() * L.mass.asDiagonal() * e.vectors;
    const double ortho = (gram - Eigen::MatrixXd::Identity(gram.rows(), gram.cols())).cwiseAbs().maxCoeff();
    return std::make_pair(residual, ortho);
  };
  const RS::Cotangent_laplacian L0 = laplacian(m);
  RS::Shift_invert_eigensolver solver(lanczos);
  const RS::Eigenpairs e0 = solver.solve(L0.stiffness, L0.mass, -0.01 / L0.area, k);

  // A held pose: every coordinate moved by up to 1e-11 of the radius (an
  // exporter's rounding).  The previous eigenpairs, Rayleigh-Ritz projected,
  // pass the cold solve's tests and agree with a cold solve.
  Surface_mesh held = m;
  RT::Seeded_random rnd(8);
  for(auto v : vertices(held)) {
    const Point p = held.point(v);
    const double dz = 2. * rnd.uniform() - 1., dy = 2. * rnd.uniform() - 1., dx = 2. * rnd.uniform() - 1.;
    held.point(v) = Point(p.x() + 1e-11 * dx, p.y() + 1e-11 * dy, p.z() + 1e-11 * dz); // z first: GCC's former order
  }
  const RS::Cotangent_laplacian L1 = laplacian(held);
  REQUIRE(L1.stiffness.nonZeros() == L0.stiffness.nonZeros());
  RS::Eigenpairs warm;
  REQUIRE(solver.solve_warm(L1.stiffness, L1.mass, e0, warm));
  CHECK(warm.warm);
  CHECK(warm.solves == 0);
  RS::Shift_invert_eigensolver fresh(lanczos);
  const RS::Eigenpairs cold = fresh.solve(L1.stiffness, L1.mass, -0.01 / L1.area, k);
  REQUIRE(warm.values.size() == Eigen::Index(k));
  for(Eigen::Index i = 1; i < Eigen::Index(k); ++i) CHECK(warm.values[i] == Approx(cold.values[i]).epsilon(1e-6));
  CHECK(std::abs(warm.values[0]) <= 1e-8 * warm.values[k - 1]);
  const auto rw = residual_and_orthonormality(L1, warm);
  CHECK(rw.first <= 1e-6);
  CHECK(rw.second <= 1e-8);
  // The same spectral subspace as the cold solve's: each warm vector lies in
  // the span of the cold vectors of (nearly) the same eigenvalue.
  const Eigen::MatrixXd overlap = cold.vectors.transpose() * L1.mass.asDiagonal() * warm.vectors;
  for(Eigen::Index i = 0; i < Eigen::Index(k); ++i) CHECK(overlap.col(i).norm() == Approx(1.).epsilon(1e-6));
  // Deterministic, and each vector keeps its start vector's sign.
  RS::Eigenpairs again;
  REQUIRE(solver.solve_warm(L1.stiffness, L1.mass, e0, again));
  CHECK(again.values == warm.values);
  CHECK(again.vectors == warm.vectors);
  for(Eigen::Index i = 0; i < Eigen::Index(k); ++i)
    CHECK(warm.vectors.col(i).dot(L1.mass.asDiagonal() * e0.vectors.col(i)) > 0.);

  // Another pose (a shear of 5 %): the start is not converged and is
  // refused, leaving the output alone; the cold solve is then needed.
  Surface_mesh sheared = m;
  RT::apply_affine(sheared, RT::shear_matrix(0.05, 0.), K::Vector_3(0, 0, 0));
  const RS::Cotangent_laplacian L2 = laplacian(sheared);
  RS::Eigenpairs refused;
  CHECK_FALSE(solver.solve_warm(L2.stiffness, L2.mass, e0, refused));
  CHECK(refused.values.size() == 0);
  // A converged start that misses an eigenpair (lambda_21 replaced by
  // lambda_37) has small residuals but is refused by the inertia count.
  const RS::Eigenpairs more = fresh.solve(L1.stiffness, L1.mass, -0.01 / L1.area, k + 1);
  RS::Eigenpairs missing = cold;
  missing.vectors.col(20) = more.vectors.col(Eigen::Index(k));
  CHECK_FALSE(solver.solve_warm(L1.stiffness, L1.mass, missing, refused));
  CHECK(solver.negative_pivots(L1.stiffness, L1.mass, 0.5 * (more.values[k - 1] + more.values[k])) == k);
  CHECK(solver.negative_pivots(L1.stiffness, L1.mass, 0.5 * more.values[1]) == 1);
}

namespace {

template <class Mesh>
std::vector<double> diffusion_from(const RS::Diffusion_distance<Mesh>& d, const std::vector<Index>& sources,
                                   double radius = std::numeric_limits<double>::infinity())
{
  std::vector<double> out;
  d(sources, out, radius);
  return out;
}

// Two shapes without symmetry: a jittered ellipsoid and, apart, a jittered sphere.
RT::Soup two_blobs()
{
  RT::Soup s = jittered_sphere(10, 0.3, 11);
  for(Point& p : s.points) p = Point(2. * p.x(), 1.2 * p.y(), 0.8 * p.z());
  RT::Soup t = jittered_sphere(6, 0.3, 12);
  const std::size_t off = s.points.size();
  for(const Point& p : t.points) s.points.emplace_back(p.x() + 5., p.y(), p.z());
  for(auto f : t.triangles) s.triangles.push_back({{f[0] + off, f[1] + off, f[2] + off}});
  return s;
}

} // namespace

TEST_CASE("Diffusion_distance: the VertexDistancePolicy contract", "[spectral][distance]")
{
  const RT::Soup soup = two_blobs();
  const Surface_mesh m = RT::soup_to_mesh<Surface_mesh>(soup);
  const std::size_t n1 = RT::geodesic_sphere(10).points.size();
  const RS::Diffusion_distance<Surface_mesh> d(m, RS::parameters::number_of_eigenpairs(60));
  REQUIRE(d.spectrum().components().size() == 2);

  const std::vector<double> a = diffusion_from(d, {5});
  REQUIRE(a.size() == num_vertices(m));
  CHECK(a[5] == 0.);
  for(std::size_t v = 0; v < n1; ++v)
    if(v != 5) CHECK(a[v] > 0.);
  for(std::size_t v = n1; v < a.size(); ++v) CHECK(a[v] == std::numeric_limits<double>::infinity());

  // Multi-source = minimum of single sources, bit for bit; one source per
  // component gives finite values everywhere.
  const std::vector<double> b = diffusion_from(d, {77});
  const std::vector<double> c = diffusion_from(d, {Index(n1 + 3)});
  const std::vector<double> abc = diffusion_from(d, {77, Index(n1 + 3), 5, 77});
  for(std::size_t v = 0; v < a.size(); ++v) CHECK(abc[v] == (std::min)({a[v], b[v], c[v]}));

  // Symmetric, triangle inequality (a metric).
  const std::vector<double> e = diffusion_from(d, {200});
  CHECK(a[200] == Approx(e[5]).epsilon(1e-12));
  for(std::size_t v = 0; v < n1; v += 7) CHECK(a[v] <= a[200] + e[v] + 1e-12);

  // A bounded query: exact below the radius, +infinity beyond.
  const double r = 0.5 * *std::max_element(a.begin(), a.begin() + n1);
  const std::vector<double> ar = diffusion_from(d, {5}, r);
  for(std::size_t v = 0; v < n1; ++v) CHECK(ar[v] == (a[v] < r ? a[v] : std::numeric_limits<double>::infinity()));

  // The descriptor interface gives the same values.
  std::vector<double> by_map(num_vertices(m));
  std::vector<Surface_mesh::Vertex_index> src(1, Surface_mesh::Vertex_index(5));
  RS::vertex_distances(m, d, src, boost::make_iterator_property_map(by_map.begin(), get(CGAL::vertex_index, m)));
  CHECK(by_map == a);

  // Polyhedron_3 gives identical values.
  const Polyhedron p = RT::soup_to_mesh<Polyhedron>(soup);
  const RS::Diffusion_distance<Polyhedron> dp(p, RS::parameters::number_of_eigenpairs(60));
  CHECK(diffusion_from(dp, {5}) == a);

  CHECK_THROWS_AS(RS::Diffusion_distance<Surface_mesh>(m, RS::parameters::number_of_eigenpairs(1)), RS::Bad_input);
  CHECK_THROWS_AS(RS::Diffusion_distance<Surface_mesh>(m, RS::parameters::diffusion_time_index(1)), RS::Bad_input);
}

TEST_CASE("Diffusion_distance: similarity invariance, and little change from k = 100 to 200", "[spectral][distance]")
{
  const RT::Soup soup = jittered_sphere(14, 0.3, 5); // 1962 vertices
  RT::Soup stretched = soup;
  for(Point& p : stretched.points) p = Point(2.5 * p.x(), p.y() * (1. + 0.3 * p.x()), 0.7 * p.z());
  const Surface_mesh m = RT::soup_to_mesh<Surface_mesh>(stretched);
  const RS::Diffusion_distance<Surface_mesh> d(m);
  const std::vector<double> x = diffusion_from(d, {17});
  const double top = *std::max_element(x.begin(), x.end());
  // Rigid motions with uniform scales far from 1 (the eigenpairs are
  // computed on the normalised arrays, distances and times come back in
  // the input's unit); 0.25 is a power of two: bit for bit.
  for(const double scale : {1e-3, 3.7, 1e5, 0.25}) {
    Surface_mesh moved = m;
    if(scale == 0.25) {
      for(auto v : vertices(moved)) {
        const Point p = moved.point(v);
        moved.point(v) = Point(scale * p.x(), scale * p.y(), scale * p.z());
      }
    } else {
      RT::apply_similarity(moved, 99u, K::Vector_3(10., -4., 2.), scale);
    }
    const RS::Diffusion_distance<Surface_mesh> dm(moved);
    const std::vector<double> y = diffusion_from(dm, {17});
    double worst = 0.;
    for(std::size_t v = 0; v < x.size(); ++v) worst = (std::max)(worst, std::abs(y[v] / scale - x[v]) / top);
    INFO("scale " << scale << ": largest relative change under a similarity " << worst);
    CHECK(worst < 1e-8);
    CHECK(d.t1(0) * scale * scale == Approx(dm.t1(0)).epsilon(1e-8));
    CHECK(d.t2(0) * scale * scale == Approx(dm.t2(0)).epsilon(1e-8));
    if(scale == 0.25) {
      for(std::size_t v = 0; v < x.size(); ++v) CHECK(y[v] == scale * x[v]);
    }
    // A radius in the input's unit.
    const double r = 0.5 * top * scale;
    const std::vector<double> yr = diffusion_from(dm, {17}, r);
    for(std::size_t v = 0; v < x.size(); v += 13) CHECK(yr[v] == (y[v] < r ? y[v] : std::numeric_limits<double>::infinity()));
  }

  // t1 is tied to lambda_100, so 100 more eigenpairs add only small terms.
  const RS::Diffusion_distance<Surface_mesh> d200(m, RS::parameters::number_of_eigenpairs(200));
  const std::vector<double> z = diffusion_from(d200, {17});
  double change = 0.;
  for(std::size_t v = 0; v < x.size(); ++v) change = (std::max)(change, std::abs(z[v] - x[v]) / top);
  INFO("largest relative change from k = 100 to k = 200: " << change);
  CHECK(change < 1e-3);
  CHECK(d200.t1(0) == Approx(d.t1(0)).epsilon(1e-9));
}

TEST_CASE("Principal curvatures: sphere, torus inside and outside, either orientation; on demand the same",
          "[spectral][curvature]")
{
  {
    RT::Soup s = jittered_sphere(16, 0.2, 1);
    for(Point& p : s.points) p = Point(2. * p.x(), 2. * p.y(), 2. * p.z());
    const Surface_mesh m = RT::soup_to_mesh<Surface_mesh>(s);
    const RS::Principal_curvatures<Surface_mesh> k(m);
    for(std::size_t v = 0; v < s.points.size(); ++v) {
      CHECK(k.minimum_values()[v] == Approx(0.5).epsilon(0.03));
      CHECK(k.maximum_values()[v] == Approx(0.5).epsilon(0.03));
    }
  }
  const std::size_t n_major = 96, n_minor = 32;
  RT::Soup t = RT::torus(3., 1., n_major, n_minor);
  for(bool reversed : {false, true}) {
    if(reversed)
      for(auto& f : t.triangles) std::swap(f[1], f[2]);
    const Surface_mesh m = RT::soup_to_mesh<Surface_mesh>(t);
    const RS::Principal_curvatures<Surface_mesh> k(m);
    std::vector<double> kmin(num_vertices(m));
    k(boost::make_iterator_property_map(kmin.begin(), get(CGAL::vertex_index, m)));
    CHECK(kmin == k.minimum_values());
    // Fitted on demand, in any order and asked twice: the same bits.
    const RS::internal::Minimum_curvature_on_demand on_demand(k.arrays());
    std::size_t same = 0;
    for(std::size_t pass = 0; pass < 2; ++pass)
      for(std::size_t v = kmin.size(); v-- > 0;) same += on_demand(RS::Index(v)) == k.normalised_minimum_values()[v];
    CHECK(same == 2 * kmin.size());
    for(std::size_t i = 0; i < n_major; i += 5) {
      const std::size_t outer = i * n_minor, inner = i * n_minor + n_minor / 2; // v = 0 and v = pi
      INFO("reversed " << reversed);
      CHECK(k.minimum_values()[outer] == Approx(0.25).epsilon(0.05));
      CHECK(k.maximum_values()[outer] == Approx(1.).epsilon(0.05));
      CHECK(k.minimum_values()[inner] == Approx(-0.5).epsilon(0.05));
      CHECK(k.maximum_values()[inner] == Approx(1.).epsilon(0.05));
    }
  }
}

} // namespace test_spectral
