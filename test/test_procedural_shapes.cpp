// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Checks the procedural test shapes and the mesh transforms that other tests
// and the benchmarks rely on: closed, manifold, oriented, non-degenerate,
// right genus, known counts and landmarks, identical on both mesh types.

#include <catch2/catch.hpp>

#include "mesh_transforms.h"
#include "procedural_shapes.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/centroid.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

// Its own namespace: the test files share translation units (test/CMakeLists.txt).
namespace test_procedural_shapes {

namespace {

using namespace Reeb_skeleton::testing;
namespace PMP = CGAL::Polygon_mesh_processing;

typedef CGAL::Surface_mesh<Point_3> Surface_mesh;
typedef CGAL::Polyhedron_3<Kernel, CGAL::Polyhedron_items_with_id_3> Polyhedron;

const double pi = 3.14159265358979323846;

double length(const Point_3& p) { return std::sqrt(CGAL::to_double(p.x() * p.x() + p.y() * p.y() + p.z() * p.z())); }

// Triangle rotated so that its smallest index comes first (orientation kept).
Triangle canonical(const Triangle& t)
{
  const int i = t[0] < t[1] ? (t[0] < t[2] ? 0 : 2) : (t[1] < t[2] ? 1 : 2);
  return {t[i], t[(i + 1) % 3], t[(i + 2) % 3]};
}

std::vector<Triangle> canonical_faces(const Soup& s)
{
  std::vector<Triangle> f;
  for(const Triangle& t : s.triangles) f.push_back(canonical(t));
  std::sort(f.begin(), f.end());
  return f;
}

bool same_soup(const Soup& a, const Soup& b)
{
  return a.points == b.points && a.triangles == b.triangles;
}

// Everything every generator promises.
void check_surface(const Soup& s, long genus)
{
  INFO("V = " << s.points.size() << ", F = " << s.triangles.size());
  REQUIRE(is_closed_manifold(s));
  REQUIRE(is_consistently_oriented(s));
  CHECK(soup_number_of_components(s) == 1);
  CHECK(soup_genus(s) == genus);
  CHECK(soup_euler_characteristic(s) == 2 - 2 * genus);
  CHECK(soup_signed_volume(s) > 0); // outward
  const double mean_area = soup_area(s) / double(s.triangles.size());
  CHECK(soup_min_face_area(s) > 1e-3 * mean_area);
  CHECK(soup_min_angle(s) > 3.);
}

// Both mesh types: same V/F as the soup, same vertex order, closed, no
// self-intersection.
void check_meshes(const Soup& s)
{
  Surface_mesh sm;
  soup_to_mesh(s, sm);
  REQUIRE(num_vertices(sm) == s.points.size());
  REQUIRE(num_faces(sm) == s.triangles.size());
  CHECK(CGAL::is_closed(sm));
  CHECK(CGAL::is_triangle_mesh(sm));
  CHECK(sm.is_valid(false));
  CHECK_FALSE(PMP::does_self_intersect(sm));
  const Soup back = mesh_to_soup(sm);
  CHECK(back.points == s.points);
  CHECK(canonical_faces(back) == canonical_faces(s));

  Polyhedron P;
  soup_to_mesh(s, P);
  REQUIRE(P.size_of_vertices() == s.points.size());
  REQUIRE(P.size_of_facets() == s.triangles.size());
  CHECK(P.is_closed());
  CHECK(P.is_pure_triangle());
  bool ids_follow_soup = true;
  for(auto v = P.vertices_begin(); v != P.vertices_end(); ++v)
    ids_follow_soup = ids_follow_soup && v->id() < s.points.size() && v->point() == s.points[v->id()];
  CHECK(ids_follow_soup);
  const Soup back_p = mesh_to_soup(P);
  CHECK(back_p.points == s.points);
  CHECK(canonical_faces(back_p) == canonical_faces(s));
}

// Vertices whose distance to the z axis is a local minimum among vertices
// within `dz` of height `z`: the smallest radius there, and its height.
std::pair<double, double> narrowest_near(const Soup& s, double z, double dz)
{
  double best_r = 1e300, best_z = 0;
  for(const Point_3& p : s.points)
    if(std::abs(p.z() - z) < dz) {
      const double r = std::hypot(p.x(), p.y());
      if(r < best_r) { best_r = r; best_z = p.z(); }
    }
  return {best_r, best_z};
}

} // namespace

TEST_CASE("procedural shapes: geodesic sphere, icosphere, ellipsoid", "[procedural]")
{
  for(std::size_t f : {1, 2, 5, 8}) {
    const Soup s = geodesic_sphere(f);
    CHECK(s.triangles.size() == 20 * f * f);
    CHECK(s.points.size() == 10 * f * f + 2);
    check_surface(s, 0);
    for(const Point_3& p : s.points) REQUIRE(length(p) == Approx(1.).epsilon(1e-12));
  }
  const Soup ico = icosphere(3);
  CHECK(ico.triangles.size() == 1280);
  CHECK(ico.points.size() == 642);
  CHECK(same_soup(ico, geodesic_sphere(8)));
  check_meshes(ico);

  const Soup e = ellipsoid(2., 1., 0.5, 3);
  check_surface(e, 0);
  for(const Point_3& p : e.points)
    REQUIRE(p.x() * p.x() / 4. + p.y() * p.y() + p.z() * p.z() / 0.25 == Approx(1.).epsilon(1e-12));
  CHECK(soup_signed_volume(e) == Approx(4. / 3. * pi).epsilon(0.02));
  CHECK(geodesic_ellipsoid(2., 1., 0.5, 8).points == e.points);

  // 20 f^2 faces: 10000 faces at f = sqrt(500) = 22.4, rounded.
  CHECK(resolution_for_faces([](std::size_t r) { return geodesic_sphere(r); }, 10000, 8) == 22);
  CHECK_THROWS_AS(geodesic_sphere(0), std::invalid_argument);
}

TEST_CASE("procedural shapes: torus", "[procedural]")
{
  const Soup t = torus(2., 0.5, 48, 16);
  CHECK(t.triangles.size() == 2 * 48 * 16);
  CHECK(t.points.size() == 48 * 16);
  check_surface(t, 1);
  for(const Point_3& p : t.points) {
    const double q = std::hypot(p.x(), p.y()) - 2.;
    REQUIRE(q * q + p.z() * p.z() == Approx(0.25).epsilon(1e-12));
  }
  CHECK(soup_signed_volume(t) == Approx(2. * pi * pi * 2. * 0.25).epsilon(0.03));
  CHECK(soup_winding_number(t, Point_3(0, 0, 0)) == Approx(0.).margin(1e-9));
  CHECK(soup_winding_number(t, Point_3(2, 0, 0)) == Approx(1.).margin(1e-9));
  check_meshes(t);
  CHECK_THROWS_AS(torus(1., 1., 8, 8), std::invalid_argument);
}

TEST_CASE("procedural shapes: genus-g surfaces by marching tetrahedra", "[procedural]")
{
  for(std::size_t g : {1, 2, 3}) {
    INFO("genus " << g);
    const Soup s = genus_surface(g, 6);
    check_surface(s, long(g));
    // every hole centre is outside, a point inside a tube is inside
    for(std::size_t i = 0; i < g; ++i) {
      const Point_3 c = genus_surface_hole_center(g, i);
      CHECK(soup_winding_number(s, c) == Approx(0.).margin(1e-6));
      CHECK(soup_winding_number(s, Point_3(c.x(), 1., 0.)) == Approx(1.).margin(1e-6));
    }
    if(g == 2) check_meshes(s);
  }
  CHECK(same_soup(double_torus(6), genus_surface(2, 6)));
  CHECK(same_soup(genus_surface(3, 7), genus_surface(3, 7))); // deterministic
  const Soup fine = genus_surface(2, 12);
  check_surface(fine, 2);
  CHECK(fine.triangles.size() > 3 * genus_surface(2, 6).triangles.size());
  CHECK_THROWS_AS(genus_surface(0, 8), std::invalid_argument);
}

TEST_CASE("procedural shapes: star with k arms", "[procedural]")
{
  const double arm_length = 2.5, arm_width = 0.3;
  const double expected_min_angle[9] = {0, 180, 180, 120, 109.4712, 90, 90, 72, 74.8585};
  for(std::size_t k = 1; k <= 8; ++k) {
    INFO("k = " << k);
    const std::vector<Vector_3> dirs = star_arm_directions(k);
    REQUIRE(dirs.size() == k);
    double min_angle = 180;
    for(std::size_t i = 0; i < k; ++i) {
      CHECK(dirs[i].squared_length() == Approx(1.).epsilon(1e-14));
      for(std::size_t j = i + 1; j < k; ++j)
        min_angle = std::min(min_angle, std::acos(std::max(-1., std::min(1., dirs[i] * dirs[j]))) * 180. / pi);
    }
    CHECK(min_angle == Approx(expected_min_angle[k]).margin(1e-3));

    const Soup s = star(k, 48);
    check_surface(s, 0);
    CHECK(s.triangles.size() > 2000);
    CHECK(s.triangles.size() < 7000);
    CHECK(soup_min_angle(s) > 15.);
    // a radial graph: every face sees the origin positively
    bool radial = true;
    for(const Triangle& t : s.triangles)
      radial = radial && CGAL::orientation(Point_3(0, 0, 0), s.points[t[0]], s.points[t[1]], s.points[t[2]]) ==
                             CGAL::POSITIVE;
    CHECK(radial);
    // one tip vertex per arm at (1 + L) a_i ...
    for(const Vector_3& a : dirs) {
      bool found = false;
      for(const Point_3& p : s.points)
        found = found || CGAL::squared_distance(p, Point_3(CGAL::ORIGIN) + (1. + arm_length) * a) < 1e-20;
      CHECK(found);
    }
    // ... and these are the only strict local maxima of |p|
    std::vector<std::vector<std::size_t> > nbrs(s.points.size());
    for(const Triangle& t : s.triangles)
      for(int i = 0; i < 3; ++i) nbrs[t[i]].push_back(t[(i + 1) % 3]);
    std::size_t maxima = 0;
    for(std::size_t v = 0; v < s.points.size(); ++v) {
      bool is_max = true;
      for(std::size_t w : nbrs[v]) is_max = is_max && length(s.points[w]) < length(s.points[v]) - 1e-9;
      if(is_max) {
        ++maxima;
        CHECK(length(s.points[v]) == Approx(1. + arm_length).epsilon(1e-12));
      }
    }
    CHECK(maxima == k);
    // every vertex is on the body sphere or inside one arm's cone
    bool in_place = true;
    for(const Point_3& p : s.points) {
      const double r = length(p);
      if(r < 1. + 1e-9) continue;
      std::size_t arms = 0;
      for(const Vector_3& a : dirs)
        if(std::acos(std::max(-1., std::min(1., (p - CGAL::ORIGIN) * a / r))) < arm_width) ++arms;
      in_place = in_place && arms == 1;
    }
    CHECK(in_place);
    if(k == 3 || k == 8) check_meshes(s);
  }
  CHECK(same_soup(star(5, 48), star(5, 48))); // deterministic despite the hull
  CHECK(star(2, 96).triangles.size() > 3 * star(2, 48).triangles.size());
  CHECK_THROWS_AS(star(9, 64), std::invalid_argument);
  CHECK_THROWS_AS(star(8, 20), std::invalid_argument);
}

TEST_CASE("procedural shapes: surfaces of revolution", "[procedural]")
{
  SECTION("capsule")
  {
    const Soup s = capsule(4., 1., 48);
    check_surface(s, 0);
    CHECK(s.points.front() == Point_3(0, 0, -3));
    CHECK(s.points.back() == Point_3(0, 0, 3));
    CHECK(soup_signed_volume(s) == Approx(pi * 4. + 4. / 3. * pi).epsilon(0.01));
    for(const Point_3& p : s.points) {
      const double d = std::max(0., std::abs(p.z()) - 2.);
      REQUIRE(std::hypot(std::hypot(p.x(), p.y()), d) == Approx(1.).epsilon(1e-6));
    }
    check_meshes(s);
  }
  SECTION("necked chain")
  {
    const std::vector<double> necks = necked_chain_neck_z(3, 1.);
    REQUIRE(necks.size() == 2);
    CHECK(necks[0] == Approx(-1.));
    CHECK(necks[1] == Approx(1.));
    CHECK(necked_chain_neck_z(4, 0.5) == std::vector<double>{-1., 0., 1.});
    CHECK(necked_chain_bead_z(3, 1.) == std::vector<double>{-2., 0., 2.});
    // the profile itself: minimum exactly at the necks, equators untouched
    CHECK(necked_chain_radius(-1., 3, 1., 0.4) == Approx(0.4).epsilon(1e-12));
    CHECK(necked_chain_radius(-1.05, 3, 1., 0.4) > 0.4);
    CHECK(necked_chain_radius(-0.95, 3, 1., 0.4) > 0.4);
    CHECK(necked_chain_radius(0., 3, 1., 0.4) == Approx(1.).epsilon(1e-12));
    for(double z = -2.9; z < 2.9; z += 0.01) { // monotone between neck and equator
      const double d = necked_chain_radius(z + 0.005, 3, 1., 0.4) - necked_chain_radius(z, 3, 1., 0.4);
      const double u = std::fmod(z + 3., 2.); // 0 at the poles/necks, 1 at equators
      if(u > 0.02 && u < 0.98) REQUIRE(d > 0);
      if(u > 1.02 && u < 1.98) REQUIRE(d < 0);
    }
    const Soup s = necked_chain(3, 1., 0.4, 48);
    check_surface(s, 0);
    CHECK(s.points.front().z() == -3.);
    CHECK(s.points.back().z() == 3.);
    const double h = 2. * pi / 48.;
    for(double zn : necks) {
      const auto n = narrowest_near(s, zn, 0.5);
      CHECK(n.second == Approx(zn).margin(h));
      CHECK(n.first >= 0.4 - 1e-12);
      CHECK(n.first < 0.45);
      CHECK(n.first == Approx(necked_chain_radius(n.second, 3, 1., 0.4)).epsilon(1e-9));
    }
    check_meshes(s);
    const Soup five = necked_chain(5, 1., 0.25, 48);
    check_surface(five, 0);
    CHECK_THROWS_AS(necked_chain(3, 1., 0.9, 48), std::invalid_argument);
  }
  SECTION("finger")
  {
    const std::vector<double> joints = finger_joint_z(3);
    CHECK(joints == std::vector<double>{2., 4., 6.});
    const Soup s = finger(3, 48);
    check_surface(s, 0);
    CHECK(s.points.front() == Point_3(0, 0, -1));
    CHECK(s.points.back() == Point_3(0, 0, 9));
    const double h = 2. * pi / 48.;
    for(double zj : joints) {
      CHECK(finger_radius(zj, 3, 8., 1., 0.2, 0.5) == Approx(0.8).epsilon(1e-12));
      const auto n = narrowest_near(s, zj, 0.75);
      CHECK(n.second == Approx(zj).margin(h));
      CHECK(n.first >= 0.8 - 1e-12);
      CHECK(n.first == Approx(0.8).margin(0.015));
    }
    check_meshes(s);
    check_surface(finger(0, 32), 0);
    check_surface(finger(5, 32, 12., 1.5, 0.1, 0.8), 0);
    CHECK_THROWS_AS(finger(8, 32, 8., 1., 0.2, 0.5), std::invalid_argument);
  }
}

TEST_CASE("mesh transforms: rotations and similarities", "[procedural]")
{
  for(std::uint32_t seed : {1u, 2u, 12345u}) {
    const Matrix_3 R = random_rotation(seed);
    CHECK(determinant(R) == Approx(1.).epsilon(1e-12));
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j) {
        double d = 0;
        for(int k = 0; k < 3; ++k) d += R[i][k] * R[j][k];
        CHECK(d == Approx(i == j ? 1. : 0.).margin(1e-12));
      }
    CHECK(random_rotation(seed) == R);
  }
  CHECK(random_rotation(1) != random_rotation(2));
  // The seeded generator: the same sequence from the same seed, uniform on
  // [0, 1) (mean 1/2 and variance 1/12 of 20000 draws, within 4 standard
  // errors), and below(6) unbiased (chi-square of 60000 draws, 5 degrees of
  // freedom: 25 is exceeded with probability 1.4e-4).
  {
    Seeded_random a(5489u), b(5489u), c(5490u);
    const std::size_t n = 20000;
    double sum = 0., sum2 = 0., lowest = 1., highest = 0.;
    std::size_t same = 0, differ = 0;
    for(std::size_t i = 0; i < n; ++i) {
      const double u = a.uniform(), w = c.uniform();
      same += u == b.uniform();
      differ += u != w;
      sum += u, sum2 += u * u;
      lowest = std::min(lowest, u), highest = std::max(highest, u);
    }
    CHECK(same == n);
    CHECK(differ == n);
    CHECK(lowest >= 0.);
    CHECK(highest < 1.);
    CHECK(std::abs(sum / double(n) - 0.5) < 4. * std::sqrt(1. / 12. / double(n)));
    CHECK(std::abs(sum2 / double(n) - sum * sum / double(n) / double(n) - 1. / 12.) < 4. * std::sqrt(1. / 180. / double(n)));
    std::vector<double> count(6, 0.);
    for(std::size_t i = 0; i < 6 * 10000; ++i) {
      const std::uint64_t k = a.below(6);
      REQUIRE(k < 6);
      count[k] += 1.;
    }
    double chi2 = 0.;
    for(double x : count) chi2 += (x - 10000.) * (x - 10000.) / 10000.;
    CHECK(chi2 < 25.);
  }
  const Matrix_3 Rz = rotation_matrix(Vector_3(0, 0, 2), pi / 2);
  const Point_3 q = transform_point(Rz, Vector_3(0, 0, 0), Point_3(1, 0, 0));
  CHECK(q.x() == Approx(0.).margin(1e-15));
  CHECK(q.y() == Approx(1.));

  const Soup t = torus(2., 0.5, 32, 12);
  const double volume = soup_signed_volume(t);
  Surface_mesh sm = soup_to_mesh<Surface_mesh>(t);
  apply_similarity(sm, 7u, Vector_3(1, -2, 3), 2.5);
  Polyhedron P = soup_to_mesh<Polyhedron>(t);
  apply_similarity(P, Vector_3(1, 1, 0), 0.3, Vector_3(0, 0, 1), 0.5);
  const Soup a = mesh_to_soup(sm), b = mesh_to_soup(P);
  CHECK(soup_signed_volume(a) == Approx(volume * 2.5 * 2.5 * 2.5).epsilon(1e-10));
  CHECK(soup_signed_volume(b) == Approx(volume * 0.125).epsilon(1e-10));
  for(const Triangle& f : t.triangles) {
    const double d0 = std::sqrt(CGAL::squared_distance(t.points[f[0]], t.points[f[1]]));
    REQUIRE(std::sqrt(CGAL::squared_distance(a.points[f[0]], a.points[f[1]])) == Approx(2.5 * d0).epsilon(1e-10));
    REQUIRE(std::sqrt(CGAL::squared_distance(b.points[f[0]], b.points[f[1]])) == Approx(0.5 * d0).epsilon(1e-10));
  }
  // the rotation is about the origin, then the translation
  Soup c = t;
  apply_similarity(c, 7u, Vector_3(1, -2, 3), 2.5);
  CHECK(c.points == a.points);
  Point_3 centre = CGAL::centroid(c.points.begin(), c.points.end());
  CHECK(centre.x() == Approx(1.));
  CHECK(centre.y() == Approx(-2.));
  CHECK(centre.z() == Approx(3.));

  // shear: volume kept, points mapped by the matrix
  Soup s = t;
  const Matrix_3 S = shear_matrix(0.7, 0.2, -0.4);
  CHECK(determinant(S) == 1.);
  apply_affine(s, S, Vector_3(0, 0, 0));
  CHECK(soup_signed_volume(s) == Approx(volume).epsilon(1e-10));
  CHECK(s.points[5].x() == Approx(t.points[5].x() + 0.7 * t.points[5].y() + 0.2 * t.points[5].z()));
  CHECK(s.points[5].y() == Approx(t.points[5].y() - 0.4 * t.points[5].z()));
  Surface_mesh sheared = soup_to_mesh<Surface_mesh>(t);
  apply_affine(sheared, S, Vector_3(0, 0, 0));
  CHECK(mesh_to_soup(sheared).points == s.points);
}

TEST_CASE("mesh transforms: permutation and OFF output", "[procedural]")
{
  const Soup s = star(3, 32);
  const Permuted_soup p = permute_soup(s, 99u);
  REQUIRE(p.soup.points.size() == s.points.size());
  REQUIRE(p.soup.triangles.size() == s.triangles.size());
  bool points_ok = true, faces_ok = true;
  for(std::size_t i = 0; i < s.points.size(); ++i) points_ok = points_ok && p.soup.points[p.vertex_map[i]] == s.points[i];
  for(std::size_t f = 0; f < s.triangles.size(); ++f) {
    const Triangle& o = s.triangles[f];
    const Triangle& n = p.soup.triangles[p.face_map[f]];
    const int r = p.rotation[f];
    faces_ok = faces_ok && n[0] == p.vertex_map[o[r]] && n[1] == p.vertex_map[o[(r + 1) % 3]] &&
               n[2] == p.vertex_map[o[(r + 2) % 3]];
  }
  CHECK(points_ok);
  CHECK(faces_ok);
  // bijections, and something actually moved
  std::vector<std::size_t> vm = p.vertex_map, fm = p.face_map;
  std::sort(vm.begin(), vm.end());
  std::sort(fm.begin(), fm.end());
  bool bijective = true;
  for(std::size_t i = 0; i < vm.size(); ++i) bijective = bijective && vm[i] == i;
  for(std::size_t i = 0; i < fm.size(); ++i) bijective = bijective && fm[i] == i;
  CHECK(bijective);
  std::size_t fixed = 0;
  for(std::size_t i = 0; i < p.vertex_map.size(); ++i) fixed += p.vertex_map[i] == i;
  CHECK(fixed < p.vertex_map.size() / 10);
  std::size_t rotated = 0;
  for(int r : p.rotation) rotated += r != 0;
  CHECK(rotated > s.triangles.size() / 2);
  // same surface, same orientation
  check_surface(p.soup, 0);
  CHECK(soup_signed_volume(p.soup) == Approx(soup_signed_volume(s)).epsilon(1e-12));
  // round trip through the inverse map
  Soup back;
  back.points.resize(s.points.size());
  std::vector<std::size_t> inverse(s.points.size());
  for(std::size_t i = 0; i < s.points.size(); ++i) inverse[p.vertex_map[i]] = i;
  for(std::size_t i = 0; i < s.points.size(); ++i) back.points[inverse[i]] = p.soup.points[i];
  for(std::size_t f = 0; f < s.triangles.size(); ++f) {
    const Triangle& n = p.soup.triangles[p.face_map[f]];
    back.triangles.push_back({inverse[n[0]], inverse[n[1]], inverse[n[2]]});
  }
  CHECK(back.points == s.points);
  CHECK(canonical_faces(back) == canonical_faces(s));
  // deterministic
  const Permuted_soup again = permute_soup(s, 99u);
  CHECK(again.vertex_map == p.vertex_map);
  CHECK(same_soup(again.soup, p.soup));
  CHECK(permute_soup(s, 100u).vertex_map != p.vertex_map);
  // a permuted soup still converts
  check_meshes(p.soup);

  // OFF round trip, bit-exact
  const std::string path =
      (std::filesystem::temp_directory_path() / ("reeb_skeleton_procedural_" + std::to_string(::getpid()) + ".off"))
          .string();
  write_off(p.soup, path);
  const Soup read = read_off(path);
  std::remove(path.c_str());
  CHECK(same_soup(read, p.soup));
  CHECK_THROWS_AS(write_off(s, "/nonexistent-directory/x.off"), std::runtime_error);
}

TEST_CASE("procedural shapes: the soup checks reject defects", "[procedural]")
{
  const Soup s = icosphere(1);
  REQUIRE(is_closed_manifold(s));
  REQUIRE(is_consistently_oriented(s));

  Soup open = s; // a hole
  open.triangles.pop_back();
  CHECK_FALSE(is_closed_manifold(open));
  CHECK_FALSE(is_consistently_oriented(open));

  Soup flipped = s; // manifold but not oriented
  std::swap(flipped.triangles[3][1], flipped.triangles[3][2]);
  CHECK(is_closed_manifold(flipped));
  CHECK_FALSE(is_consistently_oriented(flipped));

  Soup degenerate = s;
  degenerate.triangles[0][1] = degenerate.triangles[0][0];
  CHECK_FALSE(is_closed_manifold(degenerate));

  Soup isolated = s;
  isolated.points.emplace_back(5, 5, 5);
  CHECK_FALSE(is_closed_manifold(isolated));

  // two spheres: two components; glued at one vertex: edges fine, fan not
  Soup two = s;
  const std::size_t n = s.points.size();
  for(const Point_3& p : s.points) two.points.emplace_back(p.x() + 3, p.y(), p.z());
  for(const Triangle& t : s.triangles) two.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});
  CHECK(is_closed_manifold(two));
  CHECK(soup_number_of_components(two) == 2);
  CHECK(soup_euler_characteristic(two) == 4);
  Soup pinched = two;
  for(Triangle& t : pinched.triangles)
    for(std::size_t& v : t)
      if(v == n) v = 0;
  pinched.points.erase(pinched.points.begin() + long(n));
  for(Triangle& t : pinched.triangles)
    for(std::size_t& v : t)
      if(v > n) --v;
  CHECK(is_consistently_oriented(pinched));
  CHECK_FALSE(is_closed_manifold(pinched));
  CHECK(soup_number_of_components(pinched) == 1);
}

} // namespace test_procedural_shapes
