// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The feature-sensitive metric (SPEC 4.1): fast-marching distances, integral
// invariants against analytic shapes, invariance, and fs isotropic remeshing.

#include <Reeb_skeleton/Curvature/Integral_invariants.h>
#include <Reeb_skeleton/Distance/Edge_dijkstra_distance.h>
#include <Reeb_skeleton/Distance/Feature_sensitive_distance.h>
#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/Remeshing/fs_isotropic_remeshing.h>
#include <Reeb_skeleton/affine_invariant_skeleton.h>
#include <Reeb_skeleton/classify_features.h>
#include <Reeb_skeleton/enhanced_topological_skeleton.h>
#include <Reeb_skeleton/skeleton_topology.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polyhedron_3.h>

#include <catch2/catch.hpp>

#include <feature_scores.h>
#include <mesh_transforms.h>
#include <procedural_shapes.h>
#include <shared_data.h>

#include <cmath>
#include <fstream>
#include <queue>
#include <vector>

// Its own namespace: the test files share translation units (test/CMakeLists.txt).
namespace test_fs_metric {

namespace {

namespace RS = Reeb_skeleton;
namespace T = Reeb_skeleton::testing;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Surface_mesh<T::Point_3> Mesh;
typedef CGAL::Polyhedron_3<T::Kernel, CGAL::Polyhedron_items_with_id_3> Polyhedron;
const double pi = 3.14159265358979323846;


double mean(const std::vector<double>& v)
{
  double s = 0.;
  for(double x : v) s += x;
  return v.empty() ? 0. : s / double(v.size());
}

// Ramanujan's second approximation of an ellipse's perimeter (error ~ h^5).
double ellipse_perimeter(double a, double b)
{
  const double h = (a - b) * (a - b) / ((a + b) * (a + b));
  return pi * (a + b) * (1. + 3. * h / (10. + std::sqrt(4. - 3. * h)));
}

} // namespace

// The marcher's queue is a sorted array while small and a binary heap past
// `small_front` entries: either way it must pop least (value, vertex) first,
// as a reference priority queue does, across the switch.
TEST_CASE("the front queue pops in the order of a priority queue, small and large", "[fs_metric]")
{
  typedef RS::internal::Front_queue::Entry Entry;
  T::Seeded_random rnd(7u);
  for(std::size_t peak : {std::size_t(10), RS::internal::Front_queue::small_front + 40, std::size_t(1000)}) {
    RS::internal::Front_queue q;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > reference;
    std::size_t pops = 0, mismatches = 0;
    double floor = 0.;
    for(int step = 0; step < 4000; ++step) {
      // A front: new values above the last popped one, many pushes while it grows to `peak`.
      const bool grow = reference.size() < peak && (reference.empty() || rnd.uniform() < 0.6);
      if(grow) {
        const double vertex = rnd.uniform() * 50., value = floor + rnd.uniform(); // GCC's former order
        const Entry e(value, RS::Mesh_arrays::index(vertex));                   // repeated vertices
        q.push(e), reference.push(e);
      } else {
        const Entry a = q.pop(), b = reference.top();
        reference.pop();
        mismatches += a != b;
        floor = b.first, ++pops;
      }
      CHECK(q.empty() == reference.empty());
    }
    INFO("peak " << peak << ": " << pops << " pops");
    CHECK(pops > 1000u);
    CHECK(mismatches == 0u);
    q.clear();
    CHECK(q.empty());
  }
}

TEST_CASE("fs fast marching: w = 0 is a geodesic distance, closer than edge Dijkstra", "[fs_metric]")
{
  const Mesh m = T::make_icosphere<Mesh>(4); // unit sphere, 2562 vertices
  RS::Feature_sensitive_distance<Mesh> fs(m, RS::parameters::fs_weight(0.));
  RS::Edge_dijkstra_distance<Mesh> dijkstra(m);
  std::vector<double> a, b;
  fs({0}, a);
  dijkstra({0}, b);
  double fmm = 0., edges = 0.;
  for(std::size_t v = 0; v < a.size(); ++v) {
    const double c = RS::internal::dot(fs.arrays().point[0], fs.arrays().point[v]);
    const double exact = std::acos((std::max)(-1., (std::min)(1., c)));
    fmm = (std::max)(fmm, std::abs(a[v] - exact));
    edges = (std::max)(edges, std::abs(b[v] - exact));
  }
  CHECK(fmm < 0.015 * pi);   // measured 0.5 % of the largest distance
  CHECK(fmm < edges / 4.);   // edge paths: 6 %
  CHECK(a[0] == 0.);
}

TEST_CASE("fs distance on a sphere of radius R scales by sqrt(1 + W^2 / R^2)", "[fs_metric]")
{
  const Mesh m = T::make_icosphere<Mesh>(4);
  for(double w : {0.1, 0.3}) {
    RS::Feature_sensitive_distance<Mesh> fs(m, RS::parameters::fs_weight(w));
    REQUIRE(fs.unit_length() == Approx(2.).epsilon(1e-9)); // the ball about the centroid
    std::vector<double> d;
    fs({0}, d);
    double far = 0.;
    for(double x : d) far = (std::max)(far, x);
    const double W = w * 2.;
    CHECK(far == Approx(pi * std::sqrt(1. + W * W)).epsilon(0.015));
  }
}

TEST_CASE("fs distance: multi-source is the minimum of single sources, components apart", "[fs_metric]")
{
  T::Soup two = T::icosphere(3);
  T::Soup other = T::icosphere(3);
  const std::size_t n = two.points.size();
  for(auto p : other.points) two.points.push_back(T::Point_3(p.x() + 5., p.y(), p.z()));
  for(auto t : other.triangles) two.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});
  const Mesh m = T::soup_to_mesh<Mesh>(two);
  RS::Feature_sensitive_distance<Mesh> fs(m, RS::parameters::fs_weight(0.2));
  std::vector<double> a, b, both;
  fs({3}, a);
  fs({40}, b);
  fs({3, 40}, both);
  for(std::size_t v = 0; v < n; ++v) CHECK(both[v] == Approx((std::min)(a[v], b[v])).margin(1e-12));
  for(std::size_t v = n; v < both.size(); ++v) CHECK(std::isinf(both[v])); // no source in that component
  std::vector<double> bounded;
  fs({3}, bounded, 0.5);
  for(std::size_t v = 0; v < n; ++v) CHECK((a[v] <= 0.5 ? bounded[v] == a[v] : std::isinf(bounded[v])));
  // The same at scales far from 1: distances, the bound and the unit follow the input's unit.
  for(double scale : {1e-3, 1e5}) {
    T::Soup scaled = two;
    for(auto& p : scaled.points) p = T::Point_3(p.x() * scale, p.y() * scale, p.z() * scale);
    const Mesh ms = T::soup_to_mesh<Mesh>(scaled);
    RS::Feature_sensitive_distance<Mesh> fss(ms, RS::parameters::fs_weight(0.2));
    CHECK(fss.unit_length() == Approx(fs.unit_length() * scale).epsilon(1e-12));
    CHECK(fss.normal_weight() == Approx(fs.normal_weight() * scale).epsilon(1e-12));
    std::vector<double> d;
    fss({3}, d, 0.5 * scale);
    for(std::size_t v = 0; v < n; ++v) {
      INFO("scale " << scale << " vertex " << v << ": " << a[v]);
      if(std::abs(a[v] - 0.5) < 1e-9) continue; // on the bound: either side is right
      if(a[v] < 0.5) CHECK(d[v] == Approx(a[v] * scale).epsilon(1e-9));
      else CHECK(std::isinf(d[v]));
    }
  }
  CHECK_THROWS_AS(RS::Feature_sensitive_distance<Mesh>(m, RS::parameters::fs_weight(-1.)), RS::Bad_input);
}

TEST_CASE("integral invariants on a sphere: d_min / r and f_com", "[fs_metric][invariants]")
{
  // Radius 1, unit length 2: in model units R = 1/2; radii of 3 to 5 mean edges.
  const Mesh m = T::make_icosphere<Mesh>(5);
  for(double w : {0.05, 0.2, 0.4}) {
    RS::Integral_invariants<Mesh> ii(m, RS::parameters::fs_weight(w).invariant_radii(std::vector<double>{0.06, 0.1}));
    const double R = 0.5;
    for(std::size_t k = 0; k < 2; ++k) {
      std::vector<double> ratio, fcom;
      for(const auto& s : ii.samples()[k]) ratio.push_back(s.distance_ratio), fcom.push_back(s.compactness);
      INFO("w " << w << " radius " << ii.radii()[k]);
      for(double x : ratio) CHECK(x == Approx(1. / std::sqrt(1. + w * w / (R * R))).epsilon(0.03));
      for(double x : fcom) CHECK(x == Approx(1. / (4. * pi)).epsilon(0.03));
    }
    // kappa inverts d_min: the sphere's curvature, 2 per unit length (radius
    // 1/2), within 25 % where w kappa is not small (for w = 0.05, d_min / r
    // is 0.995 and 1 % of error in it doubles kappa).
    if(w >= 0.2)
      for(const auto& s : ii.samples()[1]) CHECK(s.kappa == Approx(2.).epsilon(0.25));
    // The mean curvature, from the fs disks and from the Euclidean balls of
    // the classification: convex, 2 per unit length.
    const auto& e = ii.embedding();
    const RS::internal::Ball_mean_curvature ball(ii.arrays(), ii.triangles(), e.normal,
                                                 ii.relative_radii()[1] * e.unit, e.unit);
    for(std::size_t v = 0; v < num_vertices(m); ++v) {
      CHECK(ii.samples()[1][v].mean_curvature == Approx(2.).epsilon(0.1));
      CHECK(ball[RS::Mesh_arrays::index(v)] == Approx(2.).epsilon(0.1));
    }
  }
}

// Why the classification measures a crease's convexity in Euclidean balls:
// one ring beside a sharp edge, the fs disk stays on its side of the edge
// (the normals jump across it, which is far in the fs metric) and sees a
// plane, while the ball reaches across and sees the edge bend.
TEST_CASE("beside a crease, Euclidean balls see it bend and fs disks do not", "[fs_metric][invariants]")
{
  for(bool graded : {true, false}) {
    const T::Lathe l = T::filleted_lathe(1., 0.5, 0.6, 1.3, {{0., 0., 0., 0.}}, 0.04, graded);
    const Mesh m = T::soup_to_mesh<Mesh>(l.soup);
    const RS::Integral_invariants<Mesh> ii(m);
    const auto& e = ii.embedding();
    const RS::internal::Ball_mean_curvature ball(ii.arrays(), ii.triangles(), e.normal,
                                                 ii.relative_radii()[1] * e.unit, e.unit);
    // -1 far, else 1 convex / 0 concave: on a crease, or (`beside`) one ring from it.
    std::vector<int> on(num_vertices(m), -1), beside(num_vertices(m), -1);
    for(const auto& c : l.crease_edges)
      for(std::size_t v : c.first) on[v] = c.second;
    for(auto f : faces(m)) {
      int kind = -1;
      for(auto v : vertices_around_face(halfedge(f, m), m)) kind = on[v] >= 0 ? on[v] : kind;
      if(kind >= 0)
        for(auto v : vertices_around_face(halfedge(f, m), m))
          if(on[v] < 0) beside[v] = kind;
    }
    // Decided as the classification decides (|H| of at least 2 per unit length) and right.
    std::size_t n = 0, by_ball = 0, by_disk = 0;
    for(std::size_t v = 0; v < num_vertices(m); ++v) {
      if(beside[v] < 0) continue;
      auto right = [&](double h) { return std::abs(h) >= 2. && (h > 0.) == (beside[v] == 1); };
      ++n;
      by_ball += right(ball[RS::Mesh_arrays::index(v)]);
      by_disk += right(ii.samples()[1][v].mean_curvature);
    }
    INFO((graded ? "CAD tessellation" : "isotropic mesh") << ": " << n << " vertices beside a crease, " << by_ball
                                                          << " right by the ball, " << by_disk << " by the fs disk");
    REQUIRE(n > 100);
    CHECK(by_ball >= 0.95 * double(n));
    CHECK(by_disk < 0.5 * double(n));
  }
}

TEST_CASE("integral invariants on a cylinder: f_com of the fs ellipse", "[fs_metric][invariants]")
{
  // Capsule of radius 1 and straight length 8: unit length 10.  The fs disk
  // of radius r is an ellipse of semi-axes r (along the axis) and
  // r / sqrt(1 + W^2) around (W = 10 w).
  const Mesh m = T::soup_to_mesh<Mesh>(T::capsule(8., 1., 64));
  for(double w : {0.05, 0.1}) {
    RS::Integral_invariants<Mesh> ii(m, RS::parameters::fs_weight(w).invariant_radii(std::vector<double>{0.03, 0.04}));
    const double W = 10. * w;
    for(std::size_t k = 0; k < 2; ++k) {
      const double r = ii.radii()[k], a = r, b = r / std::sqrt(1. + W * W);
      const double expected = pi * a * b / (ellipse_perimeter(a, b) * ellipse_perimeter(a, b));
      std::size_t i = 0, checked = 0;
      for(auto v : vertices(m)) {
        if(std::abs(m.point(v).z()) < 2.) {
          INFO("w " << w << " r " << r << " vertex " << i);
          CHECK(ii.samples()[k][i].compactness == Approx(expected).epsilon(0.05));
          ++checked;
        }
        ++i;
      }
      CHECK(checked > 500);
    }
  }
}

TEST_CASE("integral invariants: invariant under rigid motion, scale, re-ordering; mesh types agree", "[fs_metric][invariants]")
{
  const T::Soup soup = T::star(4, 40);
  const Mesh m = T::soup_to_mesh<Mesh>(soup);
  const auto p = RS::parameters::fs_weight(0.1);
  const RS::Integral_invariants<Mesh> ref(m, p);

  Mesh moved = m;
  T::apply_similarity(moved, 7u, T::Vector_3(3., -2., 1.), 4.);
  const RS::Integral_invariants<Mesh> a(moved, p);
  const T::Permuted_soup perm = T::permute_soup(soup, 11u);
  const Mesh shuffled = T::soup_to_mesh<Mesh>(perm.soup);
  const RS::Integral_invariants<Mesh> b(shuffled, p);
  const Polyhedron poly = T::soup_to_mesh<Polyhedron>(soup);
  const RS::Integral_invariants<Polyhedron> c(poly, p);
  for(std::size_t k = 0; k < ref.samples().size(); ++k)
    for(std::size_t v = 0; v < soup.points.size(); ++v) {
      const auto& s = ref.samples()[k][v];
      CHECK(a.samples()[k][v].distance_ratio == Approx(s.distance_ratio).margin(1e-6));
      CHECK(a.samples()[k][v].compactness == Approx(s.compactness).margin(1e-6));
      CHECK(b.samples()[k][perm.vertex_map[v]].distance_ratio == Approx(s.distance_ratio).margin(1e-6));
      CHECK(b.samples()[k][perm.vertex_map[v]].compactness == Approx(s.compactness).margin(1e-6));
      CHECK(c.samples()[k][v].distance_ratio == s.distance_ratio); // identical arrays: bit-identical
      CHECK(c.samples()[k][v].compactness == s.compactness);
    }
}

// The sampled path (default `invariant_sampling`, dense mesh) follows a
// rigid motion with scale and a re-ordering too: its centres are taken
// outermost first from the area centroid, not in the coordinates' order.
TEST_CASE("sampled integral invariants: invariant under rigid motion, scale and re-ordering", "[fs_metric][invariants]")
{
  T::Soup soup = T::star(5, 96);
  for(auto& q : soup.points) // no symmetry: no two arms at the same distance from the centroid
    q = T::Point_3(q.x() * (1. + 0.05 * q.y()), q.y() + 0.03 * q.z() * q.z(), q.z() * (1. + 0.04 * q.x()));
  const Mesh m = T::soup_to_mesh<Mesh>(soup);
  const auto p = RS::parameters::fs_weight(0.1).invariant_radii(std::vector<double>{0.03, 0.06, 0.1});
  const RS::Integral_invariants<Mesh> ref(m, p);
  bool sampled = false;
  for(std::size_t k = 0; k < ref.samples().size(); ++k) sampled = sampled || ref.number_of_centres(k) < num_vertices(m) / 2;
  REQUIRE(sampled);
  Mesh moved = m;
  T::apply_similarity(moved, 5u, T::Vector_3(-1., 4., 2.), 0.3);
  const RS::Integral_invariants<Mesh> a(moved, p);
  const T::Permuted_soup perm = T::permute_soup(soup, 12u);
  const RS::Integral_invariants<Mesh> b(T::soup_to_mesh<Mesh>(perm.soup), p);
  for(std::size_t k = 0; k < ref.samples().size(); ++k) {
    INFO("radius " << k << ": " << ref.number_of_centres(k) << " centres of " << num_vertices(m));
    CHECK(a.number_of_centres(k) == ref.number_of_centres(k));
    CHECK(b.number_of_centres(k) == ref.number_of_centres(k));
    double worst = 0.;
    for(std::size_t v = 0; v < soup.points.size(); ++v) {
      const auto& s = ref.samples()[k][v];
      worst = (std::max)(worst, std::abs(a.samples()[k][v].distance_ratio - s.distance_ratio));
      worst = (std::max)(worst, std::abs(b.samples()[k][perm.vertex_map[v]].distance_ratio - s.distance_ratio));
      worst = (std::max)(worst, 4. * pi * std::abs(a.samples()[k][v].compactness - s.compactness));
      worst = (std::max)(worst, 4. * pi * std::abs(b.samples()[k][perm.vertex_map[v]].compactness - s.compactness));
    }
    CHECK(worst < 1e-6);
  }
}

// One thread samples the centres and measures their disks with one march
// each; more threads sample first and measure in parallel.  Both must give
// the same centres and the same invariants, bit for bit.  A march to r can
// bring a vertex below the spacing after its front has passed it (an
// update across an obtuse triangle), so on this isosurface mesh a cover
// taken from the whole march to r picks other centres.
TEST_CASE("sampled integral invariants: one thread and two give the same output", "[fs_metric][invariants]")
{
  const T::Soup soup = T::detail::marching_tetrahedra(
    [](const T::detail::Vec& q) { return q.x * q.x / 1.44 + q.y * q.y + q.z * q.z / 0.49 - 1.; }, T::detail::Vec{-1.5, -1.3, -1.},
    T::detail::Vec{1.5, 1.3, 1.}, 0.035);
  const Mesh m = T::soup_to_mesh<Mesh>(soup);
  const auto p = RS::parameters::fs_weight(0.1).invariant_radii(std::vector<double>{0.03, 0.06, 0.1});
  const RS::Integral_invariants<Mesh> one(m, p.number_of_threads(1)), two(m, p.number_of_threads(2));
  for(std::size_t k = 0; k < one.samples().size(); ++k) {
    INFO("radius " << k << ": " << one.number_of_centres(k) << " and " << two.number_of_centres(k) << " centres of "
                   << num_vertices(m));
    if(k > 0) CHECK(one.number_of_centres(k) < num_vertices(m) / 2); // sampled
    CHECK(one.number_of_centres(k) == two.number_of_centres(k));
    std::size_t differ = 0;
    for(std::size_t v = 0; v < num_vertices(m); ++v) {
      const auto &a = one.samples()[k][v], &b = two.samples()[k][v];
      differ += a.area != b.area || a.length != b.length || a.compactness != b.compactness ||
                a.distance_ratio != b.distance_ratio || a.kappa != b.kappa || a.mean_curvature != b.mean_curvature ||
                a.open != b.open;
    }
    CHECK(differ == 0u);
  }
}

// Sampled centres (the default `invariant_sampling`) against every vertex
// (`invariant_sampling(0)`): the spread invariants must stay within the
// stated tolerances of the exact ones, and the classification's CAD scores
// within a margin of the exact path's.
TEST_CASE("sampled integral invariants agree with the exact ones", "[fs_metric][invariants]")
{
  // Sphere: disks of 3.5 and 5.9 mean edges, both sampled; the invariants
  // are constant, so the means of the centres' must equal every vertex's.
  const Mesh m = T::make_icosphere<Mesh>(5);
  const auto p = RS::parameters::fs_weight(0.2).invariant_radii(std::vector<double>{0.06, 0.1});
  const RS::Integral_invariants<Mesh> fast(m, p), exact(m, p.invariant_sampling(0.));
  for(std::size_t k = 0; k < 2; ++k) {
    INFO("radius " << k);
    CHECK(fast.number_of_centres(k) < num_vertices(m) / 4); // the sampled path ran
    CHECK(exact.number_of_centres(k) == num_vertices(m));
    double ratio = 0., fcom = 0., h = 0.;
    for(std::size_t v = 0; v < num_vertices(m); ++v) {
      const auto &a = fast.samples()[k][v], &b = exact.samples()[k][v];
      ratio = (std::max)(ratio, std::abs(a.distance_ratio - b.distance_ratio));
      fcom = (std::max)(fcom, std::abs(a.compactness - b.compactness) / b.compactness);
      h = (std::max)(h, std::abs(a.mean_curvature - b.mean_curvature) / b.mean_curvature);
      CHECK(a.open == b.open);
    }
    CHECK(ratio < 0.005);
    CHECK(fcom < 0.01);
    CHECK(h < 0.02);
  }
  // The spacing is a fraction of the radius, at most 2/3 (the weights' reach stays inside the disk).
  CHECK_THROWS_AS(RS::Integral_invariants<Mesh>(m, RS::parameters::invariant_sampling(0.7)), RS::Bad_input);
  CHECK_THROWS_AS(RS::Integral_invariants<Mesh>(m, RS::parameters::invariant_sampling(-0.1)), RS::Bad_input);
}

TEST_CASE("sampled integral invariants keep the CAD scores of the exact ones", "[fs_metric][invariants][shared]")
{
  REQUIRE_SHARED_DATA();
  for(const char* name : {"cad/fandisk.off", "cad/joint.off"}) {
    Mesh m;
    RS::IO::read_mesh(T::shared_file(name), m);
    const RS::Integral_invariants<Mesh> fast(m), exact(m, RS::parameters::invariant_sampling(0.));
    const std::size_t n = num_vertices(m);
    INFO(name);
    for(std::size_t k = 0; k < 3; ++k) {
      double ratio = 0., fcom = 0.;
      for(std::size_t v = 0; v < n; ++v) {
        ratio += std::abs(fast.samples()[k][v].distance_ratio - exact.samples()[k][v].distance_ratio);
        fcom += 4. * pi * std::abs(fast.samples()[k][v].compactness - exact.samples()[k][v].compactness);
      }
      INFO("radius " << k << ": " << fast.number_of_centres(k) << " centres of " << n);
      CHECK(ratio / double(n) < 0.04); // measured 0.029 on joint's largest radius, 0 where not sampled
      CHECK(fcom / double(n) < 0.01);  // measured 0.006
    }
    const auto a = RS::classify_features(m), b = RS::classify_features(m, RS::parameters::invariant_sampling(0.));
    const auto sa = RS::testing::sharp_edge_scores(m, a, 30., 2. * a.radii.back());
    const auto sb = RS::testing::sharp_edge_scores(m, b, 30., 2. * b.radii.back());
    CHECK(sa.covered == Approx(sb.covered).margin(0.01));
    CHECK(sa.smooth_featured == Approx(sb.smooth_featured).margin(0.01));
    CHECK(sa.convex_in_ridges == Approx(sb.convex_in_ridges).margin(0.02));
    CHECK(sa.concave_in_valleys == Approx(sb.concave_in_valleys).margin(0.02));
  }
}

namespace {

struct Remesh_report
{
  std::size_t vertices = 0;
  bool closed = false, valid = false, self_intersects = true;
  double hausdorff = 1.;         // relative to the bounding-box diagonal of the input
  double good_angles = 0.;       // share of triangles whose smallest R^6 angle is >= 25 degrees
  double density_ratio = 0.;     // vertices per area near sharp edges / on flat parts
};

// Vertices closer than `band` to a sharp input edge (dihedral > 30 degrees)
// versus those farther than `4 band`, per unit of output area.
Remesh_report remesh_report(const Mesh& in, double w, double target_length, double band)
{
  Mesh out;
  auto normal = out.add_property_map<Mesh::Vertex_index, T::Vector_3>("v:n").first;
  RS::fs_isotropic_remeshing(in, target_length, out, RS::parameters::fs_weight(w).vertex_normal_map(normal));
  normal = out.property_map<Mesh::Vertex_index, T::Vector_3>("v:n").first;
  Remesh_report r;
  r.vertices = num_vertices(out);
  r.closed = CGAL::is_closed(out);
  r.valid = out.is_valid() && CGAL::is_triangle_mesh(out);
  r.self_intersects = PMP::does_self_intersect(out);
  const CGAL::Bbox_3 box = PMP::bbox(in);
  const double diag = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                CGAL::square(box.zmax() - box.zmin()));
  const double h1 = PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(
    out, in, PMP::parameters::number_of_points_per_area_unit(4000. / PMP::area(out)));
  const double h2 = PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(
    in, out, PMP::parameters::number_of_points_per_area_unit(4000. / PMP::area(in)));
  r.hausdorff = (std::max)(h1, h2) / diag;

  const double unit = RS::internal::centroid_ball_diameter(RS::make_mesh_arrays(in),
                                                           RS::internal::make_triangle_arrays(RS::make_mesh_arrays(in)));
  const double W = w * unit;
  std::size_t good = 0;
  for(auto f : faces(out)) {
    std::array<std::array<double, 6>, 3> x;
    int i = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, out), out)) {
      const auto& p = out.point(v);
      const auto& n = normal[v];
      x[i++] = {{p.x(), p.y(), p.z(), W * n.x(), W * n.y(), W * n.z()}};
    }
    double smallest = pi;
    for(int k = 0; k < 3; ++k) {
      double d1 = 0., d2 = 0., d12 = 0.;
      for(int c = 0; c < 6; ++c) {
        const double a = x[(k + 1) % 3][c] - x[k][c], b = x[(k + 2) % 3][c] - x[k][c];
        d1 += a * a, d2 += b * b, d12 += a * b;
      }
      smallest = (std::min)(smallest, std::acos((std::max)(-1., (std::min)(1., d12 / std::sqrt(d1 * d2)))));
    }
    good += smallest >= 25. * pi / 180.;
  }
  r.good_angles = double(good) / double(num_faces(out));

  // Sharp-edge segments of the input, then each output vertex's distance to them.
  std::vector<T::Kernel::Segment_3> sharp;
  for(auto e : edges(in)) {
    const auto h = halfedge(e, in);
    const auto n1 = PMP::compute_face_normal(face(h, in), in), n2 = PMP::compute_face_normal(face(opposite(h, in), in), in);
    if(n1 * n2 < std::cos(30. * pi / 180.)) sharp.emplace_back(in.point(source(h, in)), in.point(target(h, in)));
  }
  double near_area = 0., far_area = 0., near_count = 0., far_count = 0.;
  std::vector<double> vertex_area(num_vertices(out), 0.);
  for(auto f : faces(out)) {
    const auto h = halfedge(f, out);
    const double a = PMP::face_area(f, out) / 3.;
    for(auto v : CGAL::vertices_around_face(h, out)) vertex_area[v] += a;
  }
  for(auto v : vertices(out)) {
    double d = std::numeric_limits<double>::infinity();
    for(const auto& s : sharp) d = (std::min)(d, std::sqrt(CGAL::squared_distance(out.point(v), s)));
    if(d < band) near_area += vertex_area[v], near_count += 1.;
    else if(d > 4. * band) far_area += vertex_area[v], far_count += 1.;
  }
  r.density_ratio = (near_count / near_area) / (far_count / far_area);
  return r;
}

} // namespace

TEST_CASE("fs isotropic remeshing of fandisk", "[fs_metric][remeshing][shared]")
{
  REQUIRE_SHARED_DATA();
  Mesh in;
  RS::IO::read_mesh(T::shared_file("cad/fandisk.off"), in);
  const double band = 0.1; // a mean input edge of fandisk (unit length 7.66)
  const Remesh_report fs = remesh_report(in, 0.05, 0.015, band);
  CHECK(fs.closed);
  CHECK(fs.valid);
  CHECK_FALSE(fs.self_intersects);
  CHECK(fs.hausdorff < 0.005);
  CHECK(fs.good_angles >= 0.95);
  CHECK(fs.density_ratio >= 2.);
  const Remesh_report flat = remesh_report(in, 0., 0.015, band);
  CHECK(flat.closed);
  CHECK_FALSE(flat.self_intersects);
  // Without feature sensitivity, sharp edges are cut by flips and relaxation:
  // 0.59 % of the diagonal measured (the fs run keeps within 0.5 %).
  CHECK(flat.hausdorff < 0.01);
  CHECK(flat.density_ratio == Approx(1.).margin(0.2));
  CHECK(flat.good_angles >= 0.95);
}

TEST_CASE("fs isotropic remeshing: a sphere stays a closed sphere; bad lengths are rejected", "[fs_metric][remeshing]")
{
  const Mesh m = T::make_icosphere<Mesh>(3);
  Polyhedron out;
  RS::fs_isotropic_remeshing(m, 0.04, out, RS::parameters::fs_weight(0.1));
  CHECK(CGAL::is_closed(out));
  CHECK(CGAL::is_triangle_mesh(out));
  CHECK(std::size_t(num_vertices(out) - num_edges(out) + num_faces(out)) == 2u); // still genus 0
  for(auto v : vertices(out)) CHECK(std::sqrt(CGAL::squared_distance(v->point(), T::Point_3(0, 0, 0))) == Approx(1.).epsilon(0.01));
  Mesh bad;
  CHECK_THROWS_AS(RS::fs_isotropic_remeshing(m, 0., bad), RS::Bad_input);
}

TEST_CASE("the fs distance and the integral invariants compose with every method", "[fs_metric][composition]")
{
  // A star with 5 arms: every composition must find the 5 tips as leaves, no cycle.
  const Mesh m = T::soup_to_mesh<Mesh>(T::star(5, 40));
  const RS::Feature_sensitive_distance<Mesh> fs(m);
  const RS::Integral_invariants<Mesh> ii(m);
  const auto features = RS::Curvature_region_features<RS::Integral_invariants<Mesh> >(ii, 10.);
  const auto a = RS::enhanced_topological_skeleton(m, RS::parameters::distance_policy(std::cref(fs)));
  const auto b = RS::enhanced_topological_skeleton(
    m, RS::parameters::distance_policy(std::cref(fs)).feature_point_policy(features).graph_builder(RS::Ring_expansion_graph()));
  const auto c = RS::affine_invariant_skeleton(m, RS::parameters::distance_policy(std::cref(fs)));
  const auto d = RS::affine_invariant_skeleton(m, RS::parameters::feature_point_policy(features));
  const auto e = RS::enhanced_topological_skeleton(
    m, RS::parameters::distance_policy(std::cref(fs)).refine_constrictions(true).curvature_policy(std::cref(ii)));
  // Crossed extrema on fs distances: the 5 tips.  Integral-invariant regions
  // (kappa > 10 per unit) are composed too; they merge over the body at this
  // threshold (1 region), so only the topology is checked for them.
  for(const auto* r : {&a, &c, &e}) CHECK(r->feature_points.size() == 5u);
  for(const auto* r : {&b, &d}) CHECK(r->feature_points.size() >= 1u);
  for(const auto* r : {&a, &b, &c, &d, &e}) CHECK(RS::number_of_independent_cycles(r->skeleton) == 0u);
}

} // namespace test_fs_metric
