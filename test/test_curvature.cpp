// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Curvature policies (discrete Gaussian, mean, Tailor) against shapes whose
// curvature is known, and the curvature feature regions of a star.

#include <Reeb_skeleton/Curvature/Gaussian_curvature.h>
#include <Reeb_skeleton/Curvature/Mean_curvature.h>
#include <Reeb_skeleton/Curvature/Tailor_curvature.h>
#include <Reeb_skeleton/Feature_points/curvature_feature_points.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <catch2/catch.hpp>

#include <curvature_test_shapes.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

// Its own namespace: the test files share translation units (test/CMakeLists.txt).
namespace test_curvature {

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
namespace RS = Reeb_skeleton;
namespace S = curvature_test_shapes;
using S::pi;

Mesh mesh(const S::Soup& s)
{
  Mesh m = S::to_mesh<Mesh>(s);
  REQUIRE(num_faces(m) == s.faces.size()); // every face was accepted: a manifold soup
  return m;
}

double sum(const std::vector<double>& v)
{
  double s = 0.;
  for(double x : v) s += x;
  return s;
}

S::Soup flipped(S::Soup s)
{
  for(auto& f : s.faces) std::swap(f[1], f[2]);
  return s;
}

S::Soup disjoint_union(const S::Soup& a, S::Soup b, double shift)
{
  S::Soup u = a;
  for(auto& f : b.faces) {
    for(auto& v : f) v += a.points.size();
    u.faces.push_back(f);
  }
  for(auto p : b.points) u.points.push_back({{p[0] + shift, p[1], p[2]}});
  return u;
}

// 2 pi, or pi at a boundary vertex, minus the corner angles at each vertex
// (atan2 of |u x w| and u . w: accurate for small and large angles).
std::vector<double> angle_defects_by_hand(const Mesh& m)
{
  std::vector<double> defect(num_vertices(m), 0.);
  for(auto v : vertices(m)) defect[std::size_t(v)] = CGAL::is_border(v, m) ? pi : 2. * pi;
  for(auto f : faces(m)) {
    auto h = halfedge(f, m);
    for(int c = 0; c < 3; ++c, h = next(h, m)) {
      const auto& p = m.point(target(h, m));
      const K::Vector_3 u = m.point(source(h, m)) - p, w = m.point(target(next(h, m), m)) - p;
      defect[std::size_t(target(h, m))] -= std::atan2(std::sqrt(CGAL::cross_product(u, w).squared_length()), u * w);
    }
  }
  return defect;
}

} // namespace

TEST_CASE("Gaussian curvature of a unit icosphere is 1", "[curvature]")
{
  Mesh m = mesh(S::icosphere(4));
  RS::Gaussian_curvature<Mesh> g(m);
  for(double k : g.values()) CHECK(std::abs(k - 1.) < 0.01); // measured: 1.0011 .. 1.0014
  // The mixed areas tile the surface.
  double area = 0.;
  for(auto f : faces(m)) {
    auto h = halfedge(f, m);
    area += std::sqrt(CGAL::squared_area(m.point(source(h, m)), m.point(target(h, m)),
                                         m.point(target(next(h, m), m))));
  }
  CHECK(sum(g.mixed_area_values()) == Approx(area).epsilon(1e-12));
}

TEST_CASE("angle defects sum to 2 pi chi", "[curvature]")
{
  struct Case { S::Soup soup; int chi; };
  const std::vector<Case> cases = {
    {S::icosphere(3), 2},
    {S::torus(40, 20), 0},
    {S::flat_grid(12), 1},                       // a disk: pi - angles at its boundary
    {S::cone(0.4, 1., 10, 24), 2},
    {disjoint_union(S::icosphere(2), S::torus(30, 12), 10.), 2}};
  for(const Case& c : cases) {
    Mesh m = mesh(c.soup);
    RS::Gaussian_curvature<Mesh> g(m);
    CHECK(std::abs(sum(g.angle_defect_values()) - 2. * pi * c.chi) < 1e-9);

    // The option and the accessor give the defects through property maps,
    // each equal to 2 pi (pi on the boundary) minus the corner angles summed here.
    auto k = m.add_property_map<vertex_descriptor, double>("v:k", 0.).first;
    auto d = m.add_property_map<vertex_descriptor, double>("v:d", 0.).first;
    RS::Gaussian_curvature<Mesh>(m, RS::parameters::integrated_curvature(true))(k);
    g.angle_defects(d);
    const std::vector<double> defect = angle_defects_by_hand(m);
    double worst = 0.;
    for(auto v : vertices(m))
      worst = std::max({worst, std::abs(k[v] - defect[std::size_t(v)]), std::abs(d[v] - defect[std::size_t(v)])});
    CHECK(worst < 1e-9);

    // The policy reads the corners from the halfedges, without Triangle_arrays:
    // the same corners in the same order, so the same sums to the bit.
    const RS::Mesh_arrays a = RS::make_mesh_arrays(m);
    const RS::internal::Triangle_arrays t = RS::internal::make_triangle_arrays(a);
    const RS::internal::Vertex_geometry by_faces = RS::internal::vertex_geometry(a, t);
    const RS::internal::Vertex_geometry by_halfedges = RS::internal::vertex_angles_and_areas(a);
    CHECK(by_halfedges.angle_sum == by_faces.angle_sum);
    CHECK(by_halfedges.mixed_area == by_faces.mixed_area);
    CHECK(by_halfedges.normal.empty());
    const RS::internal::Defects_and_areas da = RS::internal::angle_defects_and_areas(a);
    bool same_boundary = true, same_defects = true;
    for(RS::Index v = 0; v < a.number_of_real_vertices; ++v) {
      same_boundary = same_boundary && RS::internal::on_boundary(a, v) == bool(t.on_boundary[std::size_t(v)]);
      same_defects = same_defects && da.defect[std::size_t(v)] == g.angle_defect_values()[std::size_t(v)];
    }
    CHECK(same_boundary);
    CHECK(same_defects);
    CHECK(da.mixed_area == by_faces.mixed_area);
  }
}

TEST_CASE("Gaussian curvature of a torus: positive outside, negative inside", "[curvature]")
{
  // Radii 3 and 1: K = cos v / (3 + cos v), with cos v = distance to the axis - 3.
  Mesh m = mesh(S::torus(80, 40, 3., 1.));
  RS::Gaussian_curvature<Mesh> g(m);
  for(auto v : vertices(m)) {
    const auto& p = m.point(v);
    const double c = std::sqrt(p.x() * p.x() + p.y() * p.y()) - 3.;
    const double k = g.values()[std::size_t(v)];
    if(c > 0.05) CHECK(k > 0.);
    if(c < -0.05) CHECK(k < 0.);
    CHECK(std::abs(k - c / (3. + c)) < 0.005); // measured: 0.0012
  }
}

TEST_CASE("mean curvature of a sphere of radius r is 1/r", "[curvature]")
{
  const double r = 2.5;
  Mesh m = mesh(S::icosphere(4, r));
  RS::Mean_curvature<Mesh> h(m);
  for(double x : h.values()) CHECK(std::abs(x * r - 1.) < 1e-3); // measured: 9e-6

  // Faces turned inside: a closed surface is still convex.
  Mesh inside_out = mesh(flipped(S::icosphere(4, r)));
  RS::Mean_curvature<Mesh> h2(inside_out);
  for(double x : h2.values()) CHECK(std::abs(x * r - 1.) < 1e-3);

  // Torus: H = (3 + 2 cos v) / (2 (3 + cos v)), negative nowhere for these radii.
  Mesh t = mesh(S::torus(80, 40, 3., 1.));
  auto hm = t.add_property_map<vertex_descriptor, double>("v:h", 0.).first;
  const RS::Mean_curvature<Mesh> ht(t);
  ht(hm);
  for(auto v : vertices(t)) {
    const auto& p = t.point(v);
    const double c = std::sqrt(p.x() * p.x() + p.y() * p.y()) - 3.;
    CHECK(std::abs(hm[v] - (3. + 2. * c) / (2. * (3. + c))) < 0.002); // measured: 4e-4
  }
}

TEST_CASE("Tailor angle is pi/2 on a plane, boundary included", "[curvature][tailor]")
{
  Mesh m = mesh(S::flat_grid(30));
  RS::Tailor_curvature<Mesh> t(m);
  REQUIRE(t.relative_radii() == RS::Tailor_curvature<Mesh>::default_radii());
  std::vector<std::vector<RS::Tailor_sample> > s;
  t.samples(s);
  REQUIRE(s.size() == 3);
  int open = 0;
  for(const auto& per_radius : s)
    for(const RS::Tailor_sample& x : per_radius) {
      CHECK(std::abs(x.angle - pi / 2.) < 1e-6);
      open += (x.flags & RS::tailor_open_curve) != 0;
    }
  CHECK(open > 0); // the boundary was met, and extrapolated exactly
}

TEST_CASE("Tailor angle at a cone tip is pi - alpha and grows as the tip sharpens", "[curvature][tailor]")
{
  double previous = 0.;
  for(double alpha : {pi / 4., pi / 6., pi / 12.}) {
    Mesh m = mesh(S::cone(alpha, 1., 40, 64));
    RS::Tailor_curvature<Mesh> t(m);
    const std::vector<RS::Tailor_sample> s = t.samples_at(0); // the apex
    REQUIRE(s.size() == 3);
    for(const RS::Tailor_sample& x : s) {
      CHECK(std::abs(x.angle - (pi - alpha)) < 0.005 * pi); // 64 flat sectors: ~1e-4 pi
      CHECK(x.angle > previous);
      CHECK(x.curves == 1);
    }
    previous = s.back().angle;

    // Stored inside out, a closed cone is still convex at its apex.
    Mesh inside_out = mesh(flipped(S::cone(alpha, 1., 40, 64)));
    const std::vector<RS::Tailor_sample> s2 = RS::Tailor_curvature<Mesh>(inside_out).samples_at(0);
    for(std::size_t r = 0; r < s.size(); ++r) CHECK(s2[r].angle == Approx(s[r].angle).margin(1e-12));
  }
  CHECK(previous > 0.8 * pi);
}

TEST_CASE("Tailor angle at the bottom of a pit is below pi/2", "[curvature][tailor]")
{
  const int n = 80;
  Mesh m = mesh(S::dimple(n, 1., 0.2, 0.3));
  RS::Tailor_curvature<Mesh> t(m);
  const int centre = (n / 2) * (n + 1) + n / 2;
  REQUIRE(m.point(vertex_descriptor(centre)).x() == Approx(0.).margin(1e-12));
  for(const RS::Tailor_sample& x : t.samples_at(centre)) {
    CHECK(x.angle < pi / 2. - 0.05);
    CHECK(x.curves == 1);
  }
}

TEST_CASE("Tailor angle on a unit sphere is pi/2 + asin(R/2)", "[curvature][tailor]")
{
  // S(p, R) cuts the unit sphere in a circle of radius R sqrt(1 - R^2/4):
  // sin(theta) = sqrt(1 - R^2/4), theta > pi/2.  The inscribed polyhedron
  // converges as (edge / R)^2: 0.7% of theta - pi/2 at R = 0.2 on 10242 vertices.
  Mesh m = mesh(S::icosphere(5));
  const std::array<double, 3> radii = {{0.2, 0.3, 0.5}}; // any range of numbers
  RS::Tailor_curvature<Mesh> t(m, RS::parameters::reference_length(1.).tailor_radii(radii));
  for(int v = 0; v < int(num_vertices(m)); v += 997) {
    const std::vector<RS::Tailor_sample> s = t.samples_at(v);
    for(std::size_t r = 0; r < radii.size(); ++r) {
      const double excess = std::asin(radii[r] / 2.);
      CHECK(std::abs(s[r].angle - pi / 2. - excess) < 0.01 * excess);
      CHECK(s[r].ratio == Approx(std::sqrt(1. - radii[r] * radii[r] / 4.)).epsilon(1e-3));
    }
  }
}

TEST_CASE("Tailor measures: the centroid agrees with the length on spheres and cones and resists noise",
          "[curvature][tailor]")
{
  // Both read sin(alpha) from a circle on S(p, R): its length is 2 pi R
  // sin(alpha), its centre lies R cos(alpha) from p.  Noise along the
  // normals makes the curve wiggle: longer, its centroid about as before.
  const std::array<double, 3> radii = {{0.2, 0.3, 0.5}};
  const auto centroid = RS::parameters::reference_length(1.).tailor_radii(radii).tailor_measure(
    RS::Tailor_measure::centroid);
  const auto length = RS::parameters::reference_length(1.).tailor_radii(radii);
  Mesh sphere = mesh(S::icosphere(5));
  const RS::Tailor_curvature<Mesh> ts(sphere, centroid), tl(sphere, length);
  for(int v = 0; v < int(num_vertices(sphere)); v += 997) {
    const std::vector<RS::Tailor_sample> c = ts.samples_at(v), l = tl.samples_at(v);
    for(std::size_t r = 0; r < radii.size(); ++r) {
      const double excess = std::asin(radii[r] / 2.);
      CHECK(std::abs(c[r].angle - pi / 2. - excess) < 0.01 * excess);
      CHECK(c[r].angle == Approx(l[r].angle).margin(0.002));
    }
  }
  for(double alpha : {pi / 4., pi / 6.}) {
    Mesh cone = mesh(S::cone(alpha, 1., 40, 64));
    for(const RS::Tailor_sample& x :
        RS::Tailor_curvature<Mesh>(cone, RS::parameters::tailor_measure(RS::Tailor_measure::centroid)).samples_at(0))
      CHECK(std::abs(x.angle - (pi - alpha)) < 0.005 * pi);
  }
  // The sphere with normal noise of 2 % of its radius (its edges are 3 %):
  // the length's angles fall towards pi / 2, the centroid's stay.
  Mesh noisy = sphere;
  std::uint32_t state = 12345u;
  for(auto v : vertices(noisy)) {
    state = state * 1664525u + 1013904223u;
    const double u = double(state >> 8) / double(1u << 24) - 0.5; // uniform in [-0.5, 0.5)
    const K::Point_3 p = noisy.point(v);
    const double f = 1. + 0.04 * u;
    noisy.point(v) = K::Point_3(f * p.x(), f * p.y(), f * p.z());
  }
  const RS::Tailor_curvature<Mesh> nc(noisy, centroid), nl(noisy, length);
  double error_c = 0., error_l = 0.;
  for(int v = 0; v < int(num_vertices(noisy)); v += 97) {
    const std::vector<RS::Tailor_sample> c = nc.samples_at(v), l = nl.samples_at(v);
    for(std::size_t r = 0; r < radii.size(); ++r) {
      const double exact = pi / 2. + std::asin(radii[r] / 2.);
      error_c += std::abs(c[r].angle - exact), error_l += std::abs(l[r].angle - exact);
    }
  }
  CHECK(error_c < 0.5 * error_l);
}

TEST_CASE("Tailor special cases: ball larger than the shape, several curves", "[curvature][tailor]")
{
  // A unit sphere inside a ball of radius 4: no intersection, theta = pi.
  Mesh sphere = mesh(S::icosphere(2));
  RS::Tailor_curvature<Mesh> big(sphere, RS::parameters::reference_length(1.).tailor_radii(std::vector<double>{4.}));
  for(const RS::Tailor_sample& x : big.samples_at(0)) {
    CHECK(x.angle == pi);
    CHECK(x.flags == RS::tailor_no_intersection);
  }

  // A thin tube (torus of radii 3 and 0.2) in a ball of radius 1 centred on it:
  // the ball holds a piece of tube bounded by two loops of about 2 pi 0.2 each.
  Mesh tube = mesh(S::torus(120, 24, 3., 0.2));
  // Every vertex measured on its own ball (no geodesic sample: the radius is
  // 6 mean edge lengths, above the default tailor_sampling of 4), so that
  // the torus's symmetry holds exactly.
  RS::Tailor_curvature<Mesh> t(
    tube, RS::parameters::reference_length(1.).tailor_radii(std::vector<double>{1.}).tailor_sampling(1e9));
  const RS::Tailor_sample x = t.samples_at(0)[0];
  CHECK(x.curves == 2);
  CHECK((x.flags & RS::tailor_several_curves) != 0);
  CHECK(x.ratio == Approx(0.4).epsilon(0.05)); // two loops of length ~ 2 pi 0.2, R = 1
  CHECK(x.angle > pi / 2.);                     // the loops lie below the tangent plane

  // The free function, at every vertex: the torus is invariant under the
  // rotation by one of its 120 steps, so the angle depends only on the
  // vertex's place around the tube (j of vertex i * 24 + j); the value at
  // vertex 0 is the class's (the ball's radius followed reference_length).
  std::vector<std::vector<double> > a;
  RS::tailor_angles(tube, std::vector<double>{1.}, a, RS::parameters::reference_length(1.).tailor_sampling(1e9));
  REQUIRE(a.size() == 1);
  REQUIRE(a[0].size() == num_vertices(tube));
  double asymmetry = 0.;
  for(std::size_t v = 0; v < a[0].size(); ++v) asymmetry = std::max(asymmetry, std::abs(a[0][v] - a[0][v % 24]));
  CHECK(asymmetry < 1e-6);
  CHECK(a[0][0] == Approx(x.angle).margin(1e-12));
}

TEST_CASE("curvatures under rigid motions and scaling", "[curvature]")
{
  const S::Soup base = S::star(5, 3, 1.5, 0.5);
  S::Soup moved = base;
  moved.transform(S::rigid_motion);
  const double s = 3.7;
  S::Soup scaled = base;
  scaled.transform([s](const S::P3& p) { return S::rigid_motion({{s * p[0], s * p[1], s * p[2]}}); });
  Mesh m0 = mesh(base), m1 = mesh(moved), m2 = mesh(scaled);

  const RS::Gaussian_curvature<Mesh> g0(m0), g1(m1), g2(m2);
  const RS::Mean_curvature<Mesh> h0(m0), h1(m1), h2(m2);
  const RS::Tailor_curvature<Mesh> t0(m0), t1(m1), t2(m2);
  CHECK(t2.reference_length() == Approx(s * t0.reference_length()).epsilon(1e-12));
  std::vector<std::vector<double> > a0, a1, a2;
  t0.angles(a0), t1.angles(a1), t2.angles(a2);
  const std::size_t n = num_vertices(m0);
  double worst_tailor = 0.;
  for(std::size_t v = 0; v < n; ++v) {
    const double k = g0.values()[v], h = h0.values()[v];
    CHECK(g1.values()[v] == Approx(k).epsilon(1e-9).margin(1e-9));
    CHECK(g2.values()[v] * s * s == Approx(k).epsilon(1e-9).margin(1e-9));
    CHECK(g2.angle_defect_values()[v] == Approx(g0.angle_defect_values()[v]).margin(1e-12));
    CHECK(h1.values()[v] == Approx(h).epsilon(1e-9).margin(1e-9));
    CHECK(h2.values()[v] * s == Approx(h).epsilon(1e-9).margin(1e-9));
    for(std::size_t r = 0; r < a0.size(); ++r)
      worst_tailor = std::max({worst_tailor, std::abs(a1[r][v] - a0[r][v]), std::abs(a2[r][v] - a0[r][v])});
  }
  // asin is steep near pi/2, where a rounding of 1e-16 in L/2piR moves theta by ~1e-8.
  CHECK(worst_tailor < 1e-6);
}

TEST_CASE("curvature feature points of a star with k arms: one per tip", "[curvature][feature_points]")
{
  const int k = 6;
  const double length = 2.5;
  Mesh m = mesh(S::star(k, 5, length, 0.25));
  const std::vector<S::P3> arms = S::spread_directions(k);

  auto region = m.add_property_map<vertex_descriptor, int>("v:region", -2).first;
  std::vector<vertex_descriptor> reps;
  RS::curvature_feature_points(m, std::back_inserter(reps), RS::parameters::feature_region_map(region));
  REQUIRE(reps.size() == std::size_t(k));

  std::set<int> arms_hit;
  for(std::size_t i = 0; i < reps.size(); ++i) {
    const auto& p = m.point(reps[i]);
    const double r = std::sqrt(p.x() * p.x() + p.y() * p.y() + p.z() * p.z());
    CHECK(r > 1. + 0.95 * length); // at the very tip
    int best = 0;
    double best_cos = -2.;
    for(int j = 0; j < k; ++j) {
      const double c = (p.x() * arms[j][0] + p.y() * arms[j][1] + p.z() * arms[j][2]) / r;
      if(c > best_cos) best_cos = c, best = j;
    }
    CHECK(std::acos(std::min(1., best_cos)) < 0.1);
    arms_hit.insert(best);
    CHECK(region[reps[i]] == int(i)); // regions are numbered in output order
  }
  CHECK(arms_hit.size() == std::size_t(k));

  // Regions by decreasing size; every vertex written.
  std::vector<int> size(k, 0);
  for(auto v : vertices(m)) {
    REQUIRE(region[v] >= -1);
    REQUIRE(region[v] < k);
    if(region[v] >= 0) ++size[region[v]];
  }
  for(int i = 1; i < k; ++i) CHECK(size[i - 1] >= size[i]);

  // Deterministic, whatever the number of threads.
  std::vector<vertex_descriptor> again;
  RS::curvature_feature_points(m, std::back_inserter(again), RS::parameters::number_of_threads(2));
  CHECK(again == reps);
}

TEST_CASE("curvature feature points with another policy; bad parameters", "[curvature][feature_points]")
{
  Mesh m = mesh(S::cone(pi / 8., 1., 10, 24));
  const RS::Gaussian_curvature<Mesh> g(m);
  std::vector<vertex_descriptor> out;
  // Gaussian curvature has no default threshold.
  CHECK_THROWS_AS(RS::curvature_feature_points(m, std::back_inserter(out), RS::parameters::curvature_policy(g)),
                  RS::Bad_input);
  // The apex and the base rim carry all the curvature of a cone.
  RS::curvature_feature_points(m, std::back_inserter(out),
                               RS::parameters::curvature_policy(g).curvature_threshold(1.));
  REQUIRE(!out.empty());
  CHECK(std::find(out.begin(), out.end(), vertex_descriptor(0)) != out.end());

  CHECK_THROWS_AS(RS::Tailor_curvature<Mesh>(m, RS::parameters::tailor_radii(std::vector<double>{0.01, -1.})),
                  RS::Bad_input);
  CHECK_THROWS_AS(RS::Tailor_curvature<Mesh>(m, RS::parameters::tailor_radii(std::vector<double>())),
                  RS::Bad_input);
  CHECK_THROWS_AS(RS::Tailor_curvature<Mesh>(m, RS::parameters::number_of_threads(-1)), RS::Bad_input);
}

} // namespace test_curvature
