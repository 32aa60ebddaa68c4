// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The contour sweep engine on small hand-made meshes whose event sequence is
// known, and its topological guarantee on random functions.

// The engine checks its incremental bookkeeping against brute force here.
#define REEB_SKELETON_CHECK_SWEEP_INVARIANTS

#include <Reeb_skeleton/Sweep/contour_sweep.h>
#include <Reeb_skeleton/Sweep/dual_reeb_graph.h>
#include <Reeb_skeleton/affine_invariant_skeleton.h>
#include <Reeb_skeleton/skeleton_topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

// Its own namespace: the test files share translation units (test/CMakeLists.txt).
namespace test_sweep {

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
namespace RS = Reeb_skeleton;

Mesh from_soup(const std::vector<Point>& p, const std::vector<std::vector<std::size_t> >& f)
{
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(p, f, m);
  return m;
}

// Vertices: 0 = bottom (-z), 1..4 = equator e1..e4 in counter-clockwise order, 5 = top.
Mesh octahedron()
{
  std::vector<Point> p = {{0, 0, -1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, 1}};
  std::vector<std::vector<std::size_t> > f;
  for(std::size_t i = 0; i < 4; ++i) {
    const std::size_t a = 1 + i, b = 1 + (i + 1) % 4;
    f.push_back({0, b, a});
    f.push_back({5, a, b});
  }
  return from_soup(p, f);
}

// A torus as an n x m grid (n around the axis, m around the tube).
Mesh grid_torus(int n, int m, bool open = false)
{
  std::vector<Point> p;
  std::vector<std::vector<std::size_t> > f;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      p.emplace_back((3 + std::cos(v)) * std::cos(u), (3 + std::cos(v)) * std::sin(u), std::sin(v));
    }
  auto id = [&](int i, int j) { return std::size_t(((i + n) % n) * m + (j + m) % m); };
  for(int i = 0; i < (open ? n - 1 : n); ++i)
    for(int j = 0; j < m; ++j) {
      f.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      f.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return from_soup(p, f);
}

// Records the events as short strings.
struct Recorder : RS::Default_contour_sweep_visitor
{
  std::vector<std::string> events;
  std::vector<std::size_t> order;
  std::map<std::size_t, int> size_at_birth;

  template <class E> void start_contour(vertex_descriptor v, index c, const E& e)
  {
    events.push_back("start " + std::to_string(std::size_t(v)));
    size_at_birth[std::size_t(v)] = e.contour_size(c);
  }
  template <class E> void merge(vertex_descriptor v, const std::vector<index>& old, index, const E&)
  {
    events.push_back("merge " + std::to_string(old.size()) + " at " + std::to_string(std::size_t(v)));
  }
  template <class E> void split(vertex_descriptor v, index, const std::vector<index>& parts, const E&)
  {
    events.push_back("split " + std::to_string(parts.size()) + " at " + std::to_string(std::size_t(v)));
  }
  template <class E> void merge_split(vertex_descriptor v, const std::vector<index>&, const std::vector<index>&, const E&)
  {
    events.push_back("merge_split at " + std::to_string(std::size_t(v)));
  }
  template <class E> void vanish(vertex_descriptor v, index, const E&) { events.push_back("vanish " + std::to_string(std::size_t(v))); }
  template <class E> void finish_contour(index, const E&) { events.push_back("finish"); }
  template <class E> void finish_vertex(vertex_descriptor v, const E&) { order.push_back(std::size_t(v)); }
};

template <class F>
Recorder sweep(const Mesh& m, F values, const std::vector<vertex_descriptor>& seeds = {})
{
  std::vector<double> fv(num_vertices(m));
  for(auto v : m.vertices()) fv[std::size_t(v)] = values(std::size_t(v));
  auto f = boost::make_iterator_property_map(fv.begin(), get(boost::vertex_index, m));
  Recorder r;
  if(seeds.empty()) RS::contour_sweep(m, f, r);
  else RS::contour_sweep(m, f, r, RS::parameters::sweep_seeds(seeds));
  return r;
}

} // namespace

TEST_CASE("sweep of an octahedron by height: one contour born and vanishing", "[sweep]")
{
  const Mesh m = octahedron();
  const Recorder r = sweep(m, [&](std::size_t i) {
    const Point& p = m.point(vertex_descriptor(i));
    return p.z() + 1e-3 * p.x() + 1e-6 * p.y();
  });
  CHECK(r.events == std::vector<std::string>{"start 0", "vanish 5"});
  CHECK(r.size_at_birth.at(0) == 4); // the first contour crosses the 4 edges of the bottom vertex
  CHECK(r.order.front() == 0);
  CHECK(r.order.back() == 5);
}

TEST_CASE("sweep with two maxima: a split then two vanishings", "[sweep]")
{
  // bottom 0, e1 1, e3 1.1, top 1.2: the top vertex sees e1 and e3 visited on
  // two separate arcs of its link, so the contour splits around e2 and e4.
  const std::vector<double> f = {0., 1., 3., 1.1, 4., 1.2};
  const Recorder r = sweep(octahedron(), [&](std::size_t i) { return f[i]; });
  CHECK(r.events == std::vector<std::string>{"start 0", "split 2 at 5", "vanish 2", "vanish 4"});
  CHECK(r.order == std::vector<std::size_t>{0, 1, 3, 5, 2, 4});
}

TEST_CASE("sweep from two seeds: two births then a merge", "[sweep]")
{
  const std::vector<double> f = {4., 2., 0., 3., 0.1, 1.};
  const Recorder r = sweep(octahedron(), [&](std::size_t i) { return f[i]; },
                           {vertex_descriptor(2), vertex_descriptor(4)});
  CHECK(r.events == std::vector<std::string>{"start 2", "start 4", "merge 2 at 5", "vanish 0"});
}

TEST_CASE("sweep of a torus by height: split, merge, vanish", "[sweep]")
{
  // Torus standing on its side: height along x.  Generic function: a small
  // tilt removes the symmetric ties of the grid.
  const Mesh m = grid_torus(8, 6);
  const Recorder r = sweep(m, [&](std::size_t i) {
    const Point& p = m.point(vertex_descriptor(i));
    return p.x() + 1e-3 * p.y() + 1e-5 * p.z();
  });
  REQUIRE(r.events.size() == 4);
  CHECK(r.events[0].rfind("start", 0) == 0);
  CHECK(r.events[1].rfind("split 2", 0) == 0);
  CHECK(r.events[2].rfind("merge 2", 0) == 0);
  CHECK(r.events[3].rfind("vanish", 0) == 0);
}

TEST_CASE("sweep of an open surface: the contour ends at the hole", "[sweep]")
{
  // A hexagonal fan: centre 0 and a boundary loop 1..6.
  std::vector<Point> p = {{0, 0, 0}};
  std::vector<std::vector<std::size_t> > faces;
  for(int i = 0; i < 6; ++i) p.emplace_back(std::cos(i * M_PI / 3), std::sin(i * M_PI / 3), 0.);
  for(std::size_t i = 0; i < 6; ++i) faces.push_back({0, 1 + i, 1 + (i + 1) % 6});
  const Mesh m = from_soup(p, faces);
  const Recorder r = sweep(m, [](std::size_t i) { return double(i); });
  CHECK(r.events == std::vector<std::string>{"start 0", "finish"});
  CHECK(r.order.size() == 7);

  // An open tube (annulus) swept from the middle: a split into two contours,
  // each ending at one of the two holes.
  const Mesh tube = grid_torus(12, 6, /*open*/ true);
  const Recorder t = sweep(tube, [&](std::size_t i) {
    const int ring = int(i) / 6; // 0 .. 11 along the tube
    return std::abs(ring - 5.3) + 1e-3 * double(i % 6);
  });
  // The minimum is on ring 5: once that ring is swept the contour splits in
  // two, one on each side, and each ends at its hole: exactly four events.
  REQUIRE(t.events.size() == 4);
  CHECK(t.events[0].rfind("start", 0) == 0);
  CHECK(t.events[1].rfind("split 2", 0) == 0);
  CHECK(std::count(t.events.begin(), t.events.end(), "finish") == 2);
}

TEST_CASE("dual Reeb graph of random functions has genus cycles", "[sweep]")
{
  // The guarantee does not depend on the function: noise adds nodes, never
  // cycles.  Closed torus: 1 cycle; capped open tube: 0.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(0., 1.);
  for(const bool open : {false, true}) {
    Mesh m = grid_torus(24, 12, open);
    for(int trial = 0; trial < 40; ++trial) {
      auto f = m.add_property_map<vertex_descriptor, double>("v:f", 0.).first;
      const double w = 0.25 * (trial % 4);
      for(auto v : m.vertices()) f[v] = m.point(v)[trial % 3] + w * noise(rng);
      RS::Skeleton<Mesh> sk;
      auto node = m.add_property_map<vertex_descriptor, std::size_t>("v:node", 0).first;
      if(trial % 5 == 4) {
        std::vector<vertex_descriptor> seeds;
        for(int s = 0; s < 4; ++s) seeds.push_back(vertex_descriptor(rng() % num_vertices(m)));
        RS::dual_reeb_graph(m, f, sk, node, RS::parameters::sweep_seeds(seeds));
      } else {
        RS::dual_reeb_graph(m, f, sk, node);
      }
      INFO("open " << open << " trial " << trial);
      CHECK(RS::number_of_independent_cycles(sk) == (open ? 0u : 1u));
      std::size_t owned = 0;
      for(auto n : boost::make_iterator_range(vertices(sk))) owned += sk[n].vertices.size();
      CHECK(owned == num_vertices(m));
      for(auto v : m.vertices()) {
        const auto& vs = sk[node[v]].vertices;
        CHECK(std::find(vs.begin(), vs.end(), v) != vs.end());
      }
      m.remove_property_map(f);
      m.remove_property_map(node);
    }
  }
}

/// Counts the contours met at every swept vertex and the simple ones.
struct Simplicity_counter : RS::Default_contour_sweep_visitor
{
  std::size_t simple = 0, examined = 0;
  template <class E>
  void examine_vertex(vertex_descriptor, const std::vector<RS::Index>& cs, const E& e)
  {
    for(auto c : cs) simple += e.is_simple(c) ? 1 : 0, ++examined;
  }
};

TEST_CASE("the incremental link runs behind is_simple agree with a walk over each link", "[sweep]")
{
  // With REEB_SKELETON_CHECK_SWEEP_INVARIANTS the engine throws on the first
  // vertex whose count of visited runs differs from a walk over its link.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> noise(0., 1.);
  for(const bool open : {false, true}) {
    Mesh m = grid_torus(24, 12, open);
    for(int trial = 0; trial < 12; ++trial) {
      auto f = m.add_property_map<vertex_descriptor, double>("v:f", 0.).first;
      const double w = 0.5 * (trial % 3); // smooth to very noisy: many irregular vertices
      for(auto v : m.vertices()) f[v] = m.point(v)[trial % 3] + w * noise(rng);
      Simplicity_counter vis;
      INFO("open " << open << " trial " << trial);
      REQUIRE_NOTHROW(RS::contour_sweep(m, f, vis));
      CHECK(vis.examined > num_vertices(m) / 2); // every vertex but the births
      if(w > 0.) CHECK(vis.simple < vis.examined); // noise makes some contours non-simple
      m.remove_property_map(f);
    }
  }
}

namespace {
// Counts the handles the engine reports as loops.
struct Lossy_counter : RS::Default_contour_sweep_visitor
{
  std::size_t count = 0;
  template <class E> void loops(vertex_descriptor, index, index n, const E&) { count += std::size_t(n); }
};
} // namespace

// The one step where the engine sees no topological event although the
// contours change: three or more visited arcs of v's link lie on one contour
// and one contour leaves.  Counting Euler characteristics (doc/contour_sweep.md,
// "Degenerate saddles") shows that such a step closes (k + 1 - m - p) / 2
// handles of the swept region (k arcs on m contours, p contours after);
// random functions on coarse tori, where degree-6 vertices often alternate
// visited / unvisited three times, make it happen.  Both graph builders must
// still give exactly `genus` cycles.
TEST_CASE("degenerate saddles on coarse tori and random functions keep cycles = genus", "[sweep][saddle]")
{
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> uniform(0., 1.);
  std::uniform_int_distribution<int> few(0, 3);
  std::size_t lossy_steps = 0;
  for(int n = 3; n <= 7; ++n)
    for(int m = 3; m <= 7; ++m) {
      Mesh mesh = grid_torus(n, m);
      for(int trial = 0; trial < 12; ++trial) {
        auto f = mesh.add_property_map<vertex_descriptor, double>("v:f", 0.).first;
        // Distinct random values, or few values (plateaus: ties broken by index).
        for(auto v : mesh.vertices()) f[v] = trial % 3 == 2 ? double(few(rng)) : uniform(rng);
        Lossy_counter lossy;
        RS::contour_sweep(mesh, f, lossy);
        lossy_steps += lossy.count;
        RS::Skeleton<Mesh> sk;
        auto node = mesh.add_property_map<vertex_descriptor, std::size_t>("v:node", 0).first;
        RS::dual_reeb_graph(mesh, f, sk, node);
        INFO("torus " << n << " x " << m << " trial " << trial);
        CHECK(RS::number_of_independent_cycles(sk) == 1u);
        const auto rings = RS::affine_invariant_skeleton(mesh, RS::parameters::vertex_function_map(f));
        CHECK(RS::number_of_independent_cycles(rings.skeleton) == 1u);
        const auto by_vertex = RS::affine_invariant_skeleton(
          mesh, RS::parameters::vertex_function_map(f).graph_builder(RS::Ring_expansion_graph(false)));
        CHECK(RS::number_of_independent_cycles(by_vertex.skeleton) == 1u);
        mesh.remove_property_map(f);
        mesh.remove_property_map(node);
      }
    }
  // The case exists: otherwise this test would prove nothing.
  CHECK(lossy_steps > 0);
}

} // namespace test_sweep
