// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The four models of `VertexDistancePolicy` against the great-circle distance
// on a unit geodesic sphere, and the contract: +infinity on components
// without a source, multi-source = min of single sources, Surface_mesh and
// Polyhedron_3 agree, invariance under a rigid motion, bounded queries.
// The heat method's fallback on underflow runs on a long thin tube.

#include <catch2/catch.hpp>

#include "procedural_shapes.h"

#include <Reeb_skeleton/Distance/Edge_dijkstra_distance.h>
#include <Reeb_skeleton/Distance/Exact_geodesic_distance.h>
#include <Reeb_skeleton/Distance/Heat_method_distance.h>
#include <Reeb_skeleton/Distance/Ring_distance.h>
#include <Reeb_skeleton/Distance/vertex_distances.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <string>
#include <vector>

// Its own namespace: the test files share translation units (test/CMakeLists.txt).
namespace test_distances {

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Surface_mesh;
typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron;

const double inf = std::numeric_limits<double>::infinity();
const double pi = 3.14159265358979323846;

typedef Reeb_skeleton::testing::Soup Soup;

void append(Soup& s, const Soup& o)
{
  const std::size_t off = s.points.size();
  s.points.insert(s.points.end(), o.points.begin(), o.points.end());
  for(auto t : o.triangles) s.triangles.push_back({{t[0] + off, t[1] + off, t[2] + off}});
}

// Unit geodesic sphere: icosahedron faces split k x k, projected.
Soup icosphere(int k) { return Reeb_skeleton::testing::geodesic_sphere(std::size_t(k)); }

// Open tube of radius 1: m vertices around, rings+1 rings, near-equilateral.
Soup tube(int m, int rings)
{
  Soup s;
  const double h = 2. * pi / m, dz = h * std::sqrt(3.) / 2.;
  for(int j = 0; j <= rings; ++j)
    for(int i = 0; i < m; ++i) {
      const double a = h * (i + 0.5 * (j % 2));
      s.points.emplace_back(std::cos(a), std::sin(a), dz * j);
    }
  for(int j = 0; j < rings; ++j)
    for(int i = 0; i < m; ++i) {
      const std::size_t a = j * m + i, b = j * m + (i + 1) % m, c = a + m, d = b + m;
      if(j % 2 == 0) {
        s.triangles.push_back({{a, b, c}});
        s.triangles.push_back({{b, d, c}});
      } else {
        s.triangles.push_back({{a, d, c}});
        s.triangles.push_back({{a, b, d}});
      }
    }
  return s;
}

Soup moved(Soup s, const CGAL::Aff_transformation_3<K>& t)
{
  for(Point& p : s.points) p = t.transform(p);
  return s;
}

// A rotation by `angle` about the unit axis `u`, then a translation.
CGAL::Aff_transformation_3<K> rigid_motion(double angle, K::Vector_3 u, K::Vector_3 tr)
{
  u = u / std::sqrt(u.squared_length());
  const double c = std::cos(angle), s = std::sin(angle), C = 1. - c;
  const double x = u.x(), y = u.y(), z = u.z();
  return CGAL::Aff_transformation_3<K>(c + x * x * C, x * y * C - z * s, x * z * C + y * s, tr.x(),
                                       y * x * C + z * s, c + y * y * C, y * z * C - x * s, tr.y(),
                                       z * x * C - y * s, z * y * C + x * s, c + z * z * C, tr.z());
}

void initialize_ids(Surface_mesh&) {}
void initialize_ids(Polyhedron& m) { CGAL::set_halfedgeds_items_id(m); }

template <class Mesh>
Mesh make_mesh(const Soup& s)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  Mesh m;
  auto vpm = get(CGAL::vertex_point, m);
  std::vector<vertex_descriptor> v;
  for(const Point& p : s.points) {
    v.push_back(add_vertex(m));
    put(vpm, v.back(), p);
  }
  for(const auto& t : s.triangles) {
    const std::array<vertex_descriptor, 3> f = {{v[t[0]], v[t[1]], v[t[2]]}};
    REQUIRE(CGAL::Euler::add_face(f, m) != boost::graph_traits<Mesh>::null_face());
  }
  initialize_ids(m);
  return m;
}

// Query through the descriptor view of the concept (`vertex_distances()`).
template <class Policy, class Mesh>
std::vector<double> query(const Policy& policy, const Mesh& m, const std::vector<std::size_t>& sources,
                          double radius = inf)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  auto vim = CGAL::get_initialized_vertex_index_map(m);
  std::vector<vertex_descriptor> by_index(num_vertices(m));
  for(vertex_descriptor v : vertices(m)) by_index[get(vim, v)] = v;
  std::vector<vertex_descriptor> s;
  for(std::size_t i : sources) s.push_back(by_index[i]);
  std::vector<double> d(num_vertices(m), -1.);
  Reeb_skeleton::vertex_distances(m, policy, s, boost::make_iterator_property_map(d.begin(), vim), radius);
  return d;
}

std::vector<double> great_circle(const Soup& s, const std::vector<std::size_t>& sources)
{
  std::vector<double> d(s.points.size(), inf);
  for(std::size_t i = 0; i < d.size(); ++i)
    for(std::size_t j : sources) {
      // atan2 keeps small angles accurate (acos(1 - eps) is about 1e-8).
      const K::Vector_3 a = s.points[i] - CGAL::ORIGIN, b = s.points[j] - CGAL::ORIGIN;
      d[i] = (std::min)(d[i], std::atan2(std::sqrt(CGAL::cross_product(a, b).squared_length()), a * b));
    }
  return d;
}

// Breadth-first edge counts, written independently of the package.
std::vector<double> bfs(const Surface_mesh& m, const std::vector<std::size_t>& sources)
{
  std::vector<double> d(num_vertices(m), inf);
  std::deque<Surface_mesh::Vertex_index> q;
  for(std::size_t s : sources) {
    d[s] = 0.;
    q.push_back(Surface_mesh::Vertex_index(Surface_mesh::size_type(s)));
  }
  while(!q.empty()) {
    const auto v = q.front();
    q.pop_front();
    for(auto u : CGAL::vertices_around_target(v, m))
      if(d[u] == inf) {
        d[u] = d[v] + 1.;
        q.push_back(u);
      }
  }
  return d;
}

// Shortest paths along the edges by BGL's Dijkstra on a graph built here from
// the edges and their lengths: the reference of the package's own edge Dijkstra.
std::vector<double> bgl_dijkstra(const Surface_mesh& m, const std::vector<std::size_t>& sources)
{
  typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                boost::property<boost::edge_weight_t, double> > Graph;
  Graph g(num_vertices(m));
  for(auto e : m.edges()) {
    const auto a = m.vertex(e, 0), b = m.vertex(e, 1);
    add_edge(std::size_t(a), std::size_t(b), std::sqrt(CGAL::squared_distance(m.point(a), m.point(b))), g);
  }
  std::vector<double> best(num_vertices(m), inf), d(num_vertices(m));
  for(std::size_t s : sources) {
    // Not a raw pointer as the map: where CGAL has included Boost's CSR graph,
    // its boost::detail::get hides the pointer overloads from dijkstra's lookup.
    boost::dijkstra_shortest_paths(
      g, s, boost::distance_map(boost::make_iterator_property_map(d.begin(), get(boost::vertex_index, g))));
    for(std::size_t i = 0; i < d.size(); ++i) best[i] = (std::min)(best[i], d[i]);
  }
  return best;
}

std::vector<double> pointwise_min(const std::vector<double>& a, const std::vector<double>& b)
{
  std::vector<double> m(a.size());
  for(std::size_t i = 0; i < a.size(); ++i) m[i] = (std::min)(a[i], b[i]);
  return m;
}

double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b)
{
  REQUIRE(a.size() == b.size());
  double e = 0.;
  for(std::size_t i = 0; i < a.size(); ++i) e = (std::max)(e, std::abs(a[i] - b[i]));
  return e;
}

double mean_abs_difference(const std::vector<double>& a, const std::vector<double>& b)
{
  double e = 0.;
  for(std::size_t i = 0; i < a.size(); ++i) e += std::abs(a[i] - b[i]);
  return e / double(a.size());
}

typedef Reeb_skeleton::Edge_dijkstra_distance<Surface_mesh> Dijkstra_sm;
typedef Reeb_skeleton::Ring_distance<Surface_mesh> Ring_sm;
typedef Reeb_skeleton::Heat_method_distance<Surface_mesh> Heat_sm;
typedef Reeb_skeleton::Exact_geodesic_distance<Surface_mesh> Exact_sm;

// k = 12: 1442 vertices, edges about 0.09 rad; an exact query takes ~0.1 s.
const int sphere_k = 12;
// Errors relative to the diameter (pi) measured at k = 12: heat max 1.1%
// (one source) and 0.7% (two), mean 0.5%; edge Dijkstra max 6.4%, and up to
// 22% relative in the worst lattice directions (2/sqrt(3) - 1 = 15.5% on a
// flat triangular lattice, more where the icosphere's lattice is sheared);
// exact 0.1%.  The tolerances leave a margin of about 2.
const double heat_max_tol = 0.02 * pi, heat_mean_tol = 0.01 * pi;

} // namespace

TEST_CASE("distance policies on the unit icosphere, one and two sources", "[distances]")
{
  const Soup soup = icosphere(sphere_k);
  const Surface_mesh m = make_mesh<Surface_mesh>(soup);
  REQUIRE(num_vertices(m) == std::size_t(10 * sphere_k * sphere_k + 2));
  const Dijkstra_sm dijkstra(m);
  const Ring_sm ring(m);
  const Heat_sm heat(m);
  const Exact_sm exact(m);

  // The vertex farthest from 0 is its antipode; take a source 90 degrees away.
  std::size_t second = 0;
  {
    const std::vector<double> g = great_circle(soup, {0});
    for(std::size_t i = 0; i < g.size(); ++i)
      if(std::abs(g[i] - pi / 2) < std::abs(g[second] - pi / 2)) second = i;
  }
  for(const std::vector<std::size_t>& sources :
      {std::vector<std::size_t>{0}, std::vector<std::size_t>{0, second}}) {
    CAPTURE(sources.size());
    const std::vector<double> gc = great_circle(soup, sources);
    const std::vector<double> de = query(exact, m, sources);
    const std::vector<double> dh = query(heat, m, sources);
    const std::vector<double> dd = query(dijkstra, m, sources);
    const std::vector<double> dr = query(ring, m, sources);
    for(std::size_t s : sources) {
      CHECK(de[s] == 0.);
      CHECK(dh[s] == 0.);
      CHECK(dd[s] == 0.);
      CHECK(dr[s] == 0.);
    }
    double dijkstra_rel = 0., dijkstra_rel_max = 0.;
    std::size_t far = 0;
    for(std::size_t i = 0; i < gc.size(); ++i) {
      // Chords are shorter than arcs: the polyhedral geodesic is slightly below.
      CHECK(std::abs(de[i] - gc[i]) <= 0.01 * gc[i] + 1e-12);
      CHECK(dh[i] >= 0.);
      CHECK(dd[i] >= de[i] - 1e-9);
      if(gc[i] > 0.1) {
        ++far;
        dijkstra_rel += dd[i] / gc[i] - 1.;
        dijkstra_rel_max = (std::max)(dijkstra_rel_max, dd[i] / gc[i] - 1.);
      }
    }
    CHECK(max_abs_difference(dh, gc) <= heat_max_tol);
    CHECK(mean_abs_difference(dh, gc) <= heat_mean_tol);
    CHECK(dijkstra_rel / double(far) <= 0.10);
    CHECK(dijkstra_rel_max <= 0.25);
    CHECK(max_abs_difference(dd, gc) <= 0.07 * pi);
    // Paths of equal length may round differently: compare up to rounding.
    CHECK(max_abs_difference(dd, bgl_dijkstra(m, sources)) <= 1e-12);
    CHECK(dr == bfs(m, sources));
  }

  SECTION("multi-source is the minimum of the single-source results")
  {
    const std::vector<std::size_t> a = {0}, b = {second}, ab = {0, second};
    // Paths of equal length may round differently: compare up to rounding.
    CHECK(max_abs_difference(query(dijkstra, m, ab),
                             pointwise_min(query(dijkstra, m, a), query(dijkstra, m, b))) <= 1e-12);
    CHECK(query(ring, m, ab) == pointwise_min(query(ring, m, a), query(ring, m, b)));
    CHECK(max_abs_difference(query(exact, m, ab),
                             pointwise_min(query(exact, m, a), query(exact, m, b))) <= 1e-9);
    // By default one heat solve per source: exactly the minimum.
    CHECK(query(heat, m, ab) == pointwise_min(query(heat, m, a), query(heat, m, b)));
    // CGAL's joint solve (max_separate_sources(0)) is less accurate: 2.9% of
    // the diameter at the far side of both sources.
    const Heat_sm joint(m, Reeb_skeleton::parameters::max_separate_sources(std::size_t(0)));
    const std::vector<double> dj = query(joint, m, ab);
    CHECK(dj[0] == 0.);
    CHECK(dj[second] == 0.);
    CHECK(max_abs_difference(dj, great_circle(soup, ab)) <= 0.04 * pi);
    CHECK(max_abs_difference(dj, great_circle(soup, ab)) >
          max_abs_difference(query(heat, m, ab), great_circle(soup, ab)));
  }

  SECTION("radius-bounded queries agree with full ones below the radius")
  {
    const std::vector<std::size_t> s = {0, second};
    const double r = 0.8, ring_r = 6.;
    auto agree = [](const std::vector<double>& full, const std::vector<double>& bounded, double radius) {
      for(std::size_t i = 0; i < full.size(); ++i)
        if(full[i] <= radius) {
          CHECK(bounded[i] == full[i]);
        } else {
          CHECK((bounded[i] == inf || bounded[i] == full[i]));
        }
    };
    agree(query(dijkstra, m, s), query(dijkstra, m, s, r), r);
    agree(query(ring, m, s), query(ring, m, s, ring_r), ring_r);
    agree(query(heat, m, s), query(heat, m, s, r), r);
    agree(query(exact, m, s), query(exact, m, s, r), r);
  }

  SECTION("the direct (non-Delaunay) heat mode is accurate too")
  {
    const Reeb_skeleton::Heat_method_distance<Surface_mesh, CGAL::Heat_method_3::Direct> direct(m);
    const std::vector<double> d = query(direct, m, {0});
    CHECK(max_abs_difference(d, great_circle(soup, {0})) <= heat_max_tol);
    CHECK(d[0] == 0.);
  }
}

TEST_CASE("distance policies on two disjoint spheres", "[distances]")
{
  const Soup one = icosphere(sphere_k);
  const Soup other = moved(one, rigid_motion(0.3, K::Vector_3(1, 2, 3), K::Vector_3(3, 0, 0)));
  Soup two = one;
  append(two, other);
  const std::size_t n = one.points.size();
  const Surface_mesh m1 = make_mesh<Surface_mesh>(one), m2 = make_mesh<Surface_mesh>(two);
  const Surface_mesh mo = make_mesh<Surface_mesh>(other);

  auto check = [&](const auto& p1, const auto& p2, const auto& po, double tol) {
    // Sources in the first sphere only: +infinity on the second.
    const std::vector<double> alone = query(p1, m1, {0, 77});
    const std::vector<double> both = query(p2, m2, {0, 77});
    for(std::size_t i = 0; i < n; ++i) CHECK(both[i] == alone[i]);
    for(std::size_t i = n; i < 2 * n; ++i) CHECK(both[i] == inf);
    // Sources in both spheres in one call: each as if alone.
    const std::vector<double> each = query(p2, m2, {5, n + 9});
    const std::vector<double> a5 = query(p1, m1, {5}), o9 = query(po, mo, {9});
    for(std::size_t i = 0; i < n; ++i) {
      CHECK(each[i] == a5[i]);
      CHECK(std::abs(each[n + i] - o9[i]) <= tol);
    }
  };
  check(Dijkstra_sm(m1), Dijkstra_sm(m2), Dijkstra_sm(mo), 0.);
  check(Ring_sm(m1), Ring_sm(m2), Ring_sm(mo), 0.);
  check(Heat_sm(m1), Heat_sm(m2), Heat_sm(mo), 0.);
  check(Exact_sm(m1), Exact_sm(m2), Exact_sm(mo), 0.);
  CHECK(Heat_sm(m2).number_of_connected_components() == 2);
  CHECK(Exact_sm(m2).number_of_connected_components() == 2);
}

TEST_CASE("Surface_mesh and Polyhedron_3 give identical distances", "[distances]")
{
  const Soup soup = icosphere(sphere_k);
  const Surface_mesh sm = make_mesh<Surface_mesh>(soup);
  const Polyhedron ph = make_mesh<Polyhedron>(soup);
  const std::vector<std::size_t> s = {3, 500};
  CHECK(query(Dijkstra_sm(sm), sm, s) == query(Reeb_skeleton::Edge_dijkstra_distance<Polyhedron>(ph), ph, s));
  CHECK(query(Ring_sm(sm), sm, s) == query(Reeb_skeleton::Ring_distance<Polyhedron>(ph), ph, s));
  CHECK(query(Heat_sm(sm), sm, s) == query(Reeb_skeleton::Heat_method_distance<Polyhedron>(ph), ph, s));
  CHECK(query(Exact_sm(sm), sm, s) == query(Reeb_skeleton::Exact_geodesic_distance<Polyhedron>(ph), ph, s));
}

TEST_CASE("distances are invariant under a rigid motion", "[distances]")
{
  const Soup soup = icosphere(sphere_k);
  const Soup soup_moved = moved(soup, rigid_motion(1.1, K::Vector_3(-1, 0.5, 2), K::Vector_3(10, -4, 7)));
  const Surface_mesh m = make_mesh<Surface_mesh>(soup), mm = make_mesh<Surface_mesh>(soup_moved);
  const std::vector<std::size_t> s = {11, 900};
  CHECK(max_abs_difference(query(Dijkstra_sm(m), m, s), query(Dijkstra_sm(mm), mm, s)) <= 1e-12);
  CHECK(query(Ring_sm(m), m, s) == query(Ring_sm(mm), mm, s));
  CHECK(max_abs_difference(query(Heat_sm(m), m, s), query(Heat_sm(mm), mm, s)) <= 1e-9);
  CHECK(max_abs_difference(query(Exact_sm(m), m, s), query(Exact_sm(mm), mm, s)) <= 1e-9);
}

TEST_CASE("heat method: underflow on a long tube falls back to edge Dijkstra", "[distances]")
{
  // 8 x 1000 rings: the far end is 874 mean edge lengths from the source;
  // CGAL 5.5.1 returns DBL_MAX everywhere beyond 700 to 750 (heat underflow).
  const Surface_mesh m = make_mesh<Surface_mesh>(tube(8, 1000));
  int calls = 0;
  std::string message;
  const Heat_sm heat(m, Reeb_skeleton::parameters::warning_callback(
                          std::function<void(const std::string&)>([&](const std::string& w) {
                            ++calls;
                            message = w;
                          })));
  CHECK(!heat.has_fallen_back());
  const std::vector<double> d = query(heat, m, {0});
  CHECK(heat.has_fallen_back());
  CHECK(heat.number_of_fallbacks() == 1);
  CHECK(calls == 1);
  CHECK(message.find("edge Dijkstra") != std::string::npos);
  CHECK(d == query(Dijkstra_sm(m), m, {0}));
  // From the middle every vertex is within reach: a heat result, no fallback.
  const std::vector<double> mid = query(heat, m, {500 * 8});
  CHECK(heat.number_of_fallbacks() == 1);
  const double ring_spacing = (2. * pi / 8) * std::sqrt(3.) / 2.;
  CHECK(mid[0] == Approx(500 * ring_spacing).epsilon(0.03));
  // From the other end it fails again, and is not reported twice.
  query(heat, m, {1000 * 8});
  CHECK(heat.number_of_fallbacks() == 2);
  CHECK(calls == 1);

  // A shorter tube (400 rings) stays within reach: no fallback, good values.
  const Surface_mesh shorter = make_mesh<Surface_mesh>(tube(8, 400));
  const Heat_sm ok(shorter);
  const std::vector<double> e = query(ok, shorter, {0});
  CHECK(!ok.has_fallen_back());
  CHECK(e[400 * 8] == Approx(400 * ring_spacing).epsilon(0.03));
}

} // namespace test_distances
