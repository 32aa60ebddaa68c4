// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The main method end to end: topology (cycles = genus), known answers,
// invariance, agreement between mesh types and distance policies, bad input.

#include "shared_data.h"
#include "mesh_transforms.h"
#include "procedural_shapes.h"

#include <Reeb_skeleton/Distance/Edge_dijkstra_distance.h>
#include <Reeb_skeleton/Distance/Exact_geodesic_distance.h>
#include <Reeb_skeleton/Distance/Heat_method_distance.h>
#include <Reeb_skeleton/Distance/Ring_distance.h>
#include <Reeb_skeleton/Distance/vertex_distances.h>
#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/affine_invariant_skeleton.h>
#include <Reeb_skeleton/enhanced_topological_skeleton.h>
#include <Reeb_skeleton/internal/run_in_threads.h>
#include <Reeb_skeleton/skeleton_topology.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <vector>

// Its own namespace: the test files share translation units (test/CMakeLists.txt).
namespace test_skeleton {

namespace {

namespace RS = Reeb_skeleton;
namespace T = Reeb_skeleton::testing;
typedef T::Kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron;

/// What the tests compare: counts and feature points by vertex index.
struct Summary
{
  std::size_t feature_points = 0, nodes = 0, arcs = 0, cycles = 0, leaves = 0, branches = 0, constrictions = 0;
  std::vector<std::size_t> points; // feature points, vertex indices, sorted
  bool operator==(const Summary& o) const
  {
    return feature_points == o.feature_points && nodes == o.nodes && arcs == o.arcs && cycles == o.cycles &&
           leaves == o.leaves && constrictions == o.constrictions && points == o.points;
  }
};

std::ostream& operator<<(std::ostream& os, const Summary& s)
{
  return os << "{fp " << s.feature_points << ", nodes " << s.nodes << ", arcs " << s.arcs << ", cycles "
            << s.cycles << ", leaves " << s.leaves << ", branches " << s.branches << ", constrictions "
            << s.constrictions << "}";
}

template <class M, class Result>
Summary summarize(const M& m, const Result& r)
{
  Summary s;
  s.feature_points = r.feature_points.size();
  s.nodes = num_vertices(r.skeleton);
  s.arcs = num_edges(r.skeleton);
  s.cycles = RS::number_of_independent_cycles(r.skeleton);
  s.leaves = RS::leaves(r.skeleton).size();
  s.branches = RS::branches(r.skeleton).size();
  s.constrictions = r.constrictions.size();
  auto vim = CGAL::get_initialized_vertex_index_map(m);
  for(auto v : r.feature_points) s.points.push_back(std::size_t(get(vim, v)));
  std::sort(s.points.begin(), s.points.end());
  return s;
}

template <class M = Mesh, class NP = RS::parameters::Default_named_parameters>
Summary run(const M& m, const NP& np = RS::parameters::default_values())
{
  return summarize(m, RS::enhanced_topological_skeleton(m, np));
}

Mesh mesh_of(const T::Soup& s) { return T::soup_to_mesh<Mesh>(s); }

using T::jittered; // breaks the exact mirror ties of procedural shapes (mesh_transforms.h)

} // namespace

TEST_CASE("cycles of the skeleton equal the genus on procedural shapes", "[skeleton][topology]")
{
  CHECK(run(mesh_of(T::torus(3., 1., 64, 24))).cycles == 1);
  CHECK(run(mesh_of(T::torus(2., 0.3, 96, 16))).cycles == 1);
  CHECK(run(mesh_of(T::double_torus(6))).cycles == 2);
  CHECK(run(mesh_of(T::genus_surface(3, 5))).cycles == 3);
  // The dual Reeb graph alone has the same cycles.
  CHECK(run(mesh_of(T::double_torus(6)), RS::parameters::refine_constrictions(false)).cycles == 2);
}

TEST_CASE("cycles of the skeleton equal the genus on real meshes", "[skeleton][topology][shared]")
{
  REQUIRE_SHARED_DATA();
  const std::string d = REEB_SKELETON_SHARED_DIR;
  const std::vector<std::pair<std::string, std::size_t> > meshes = {
    {"/topology/torus.off", 1},        {"/topology/double_torus.off", 2}, {"/topology/eight.off", 2},
    {"/topology/3holes.off", 3},       {"/topology/genus3.off", 3},       {"/topology/botijo.off", 5},
    {"/articulated/cup_handle.off", 2}, {"/articulated/kitten.off", 1}};
  for(const auto& m : meshes) {
    Mesh mesh;
    RS::IO::read_mesh(d + m.first, mesh);
    INFO(m.first);
    CHECK(run(mesh).cycles == m.second);
  }
}

TEST_CASE("a sphere and ellipsoids give two feature points and a single branch", "[skeleton][known]")
{
  auto check = [](const Summary& r) {
    INFO(r);
    CHECK(r.feature_points == 2);
    CHECK(r.branches == 1);
    CHECK(r.leaves == 2);
    CHECK(r.cycles == 0);
  };
  for(const T::Soup& s : {T::geodesic_sphere(16), T::geodesic_ellipsoid(2., 1., 1., 16),
                          T::geodesic_ellipsoid(2., 1., 0.85, 16)})
    check(run(mesh_of(s)));
  // The same with geodesics, on a prolate spheroid.  (On a triaxial
  // ellipsoid the distance from one tip has two true maxima, at the ends of
  // the short cut locus around the other tip; at this resolution they fall
  // on the tip's neighbours, 5.6% of the diameter apart, more than epsilon:
  // exact geodesics then rightly give three feature points.)
  const Mesh spheroid = mesh_of(T::geodesic_ellipsoid(2., 1., 1., 16));
  const RS::Heat_method_distance<Mesh> heat(spheroid);
  check(run(spheroid, RS::parameters::distance_policy(std::cref(heat))));
  const RS::Exact_geodesic_distance<Mesh> exact(spheroid);
  check(run(spheroid, RS::parameters::distance_policy(std::cref(exact))));
}

TEST_CASE("feature points are more than epsilon apart where candidates crowd", "[skeleton][known]")
{
  // SPEC step 2: a candidate within epsilon (of the diameter D) of an
  // accepted point is rejected.  Smooth stars and spheres have one candidate
  // per extremal region and cannot tell; on this triaxial ellipsoid the
  // exact distance from one tip has two maxima next to the other tip (see
  // the case above), so two candidates crowd there.  D is the method's
  // estimate, never below the eccentricity of its first sweep vertex (the
  // vertex farthest from the centroid), computed here; 1% of slack covers
  // a tie between the two tips.
  const Mesh m = mesh_of(T::geodesic_ellipsoid(2., 1., 0.85, 16));
  const RS::Exact_geodesic_distance<Mesh> exact(m);
  std::vector<double> d(num_vertices(m));
  const auto dmap = boost::make_iterator_property_map(d.begin(), get(boost::vertex_index, m));
  K::Vector_3 c(0., 0., 0.);
  for(auto v : m.vertices()) c = c + (m.point(v) - CGAL::ORIGIN);
  const K::Point_3 centroid = CGAL::ORIGIN + c / double(num_vertices(m));
  Mesh::Vertex_index start = *m.vertices().begin();
  for(auto v : m.vertices())
    if(CGAL::squared_distance(m.point(v), centroid) > CGAL::squared_distance(m.point(start), centroid)) start = v;
  RS::vertex_distances(m, exact, std::vector<Mesh::Vertex_index>{start}, dmap);
  const double lower_d = 0.99 * *std::max_element(d.begin(), d.end());
  auto closest_pair = [&](const std::vector<Mesh::Vertex_index>& points) {
    double closest = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < points.size(); ++i) {
      RS::vertex_distances(m, exact, std::vector<Mesh::Vertex_index>{points[i]}, dmap);
      for(std::size_t j = 0; j < points.size(); ++j)
        if(j != i) closest = std::min(closest, d[std::size_t(points[j])]);
    }
    return closest;
  };
  double crowded = 0.;
  for(const double epsilon : {0.05, 0.1, 0.2}) {
    // The paper's 1-ring candidates (Extrema_rule::literal): the persistent
    // extrema of the default keep only one of the two crowded maxima.
    const auto r = RS::enhanced_topological_skeleton(
      m, RS::parameters::epsilon(epsilon).distance_policy(std::cref(exact)).extrema_rule(RS::Extrema_rule::literal));
    INFO("epsilon " << epsilon << ": " << r.feature_points.size() << " feature points");
    REQUIRE(r.feature_points.size() >= 2);
    const double closest = closest_pair(r.feature_points);
    CHECK(closest >= epsilon * lower_d);
    if(epsilon == 0.05) crowded = closest / lower_d;
  }
  // The crowd exists: the pair accepted at epsilon 0.05 is closer than 0.1 D,
  // so at 0.1 the rejection had work to do.
  CHECK(crowded < 0.1);
}

TEST_CASE("a star with k arms gives k feature points and k leaves, for every distance policy", "[skeleton][known]")
{
  for(std::size_t k = 3; k <= 8; ++k) {
    const Mesh m = mesh_of(T::star(k, 48));
    INFO("k = " << k);
    const Summary dijkstra = run(m);
    CHECK(dijkstra.feature_points == k);
    CHECK(dijkstra.leaves == k);
    const RS::Heat_method_distance<Mesh> heat(m);
    const Summary h = run(m, RS::parameters::distance_policy(std::cref(heat)));
    CHECK(h.feature_points == k);
    CHECK(h.leaves == k);
    const RS::Ring_distance<Mesh> ring(m);
    const Summary r = run(m, RS::parameters::distance_policy(std::cref(ring)));
    CHECK(r.feature_points == k);
    CHECK(r.leaves == k);
    const RS::Exact_geodesic_distance<Mesh> exact(m);
    const Summary e = run(m, RS::parameters::distance_policy(std::cref(exact)));
    CHECK(e.feature_points == k);
    CHECK(e.leaves == k);
  }
}

TEST_CASE("the skeleton is invariant under rotation, translation and uniform scaling", "[skeleton][invariance]")
{
  std::vector<Mesh> meshes = {mesh_of(jittered(T::star(5, 48))), mesh_of(jittered(T::torus(3., 1., 64, 24))),
                              mesh_of(jittered(T::double_torus(6)))};
  Mesh cat;
  RS::IO::read_mesh(std::string(REEB_SKELETON_DATA_DIR) + "/cat.off", cat);
  meshes.push_back(cat);
  for(std::size_t i = 0; i < meshes.size(); ++i) {
    const Summary before = run(meshes[i]);
    for(std::uint32_t seed : {1u, 2u}) {
      Mesh moved = meshes[i];
      T::apply_similarity(moved, seed, K::Vector_3(3.5, -20., 7.25), seed == 1 ? 0.01 : 250.);
      const Summary after = run(moved);
      INFO("mesh " << i << " seed " << seed << " before " << before << " after " << after);
      CHECK(after == before);
    }
  }
}

TEST_CASE("the skeleton does not depend on the order of vertices and faces", "[skeleton][invariance]")
{
  const std::vector<T::Soup> soups = {jittered(T::star(6, 48)), jittered(T::torus(3., 1., 64, 24)),
                                      jittered(T::double_torus(6))};
  for(std::size_t i = 0; i < soups.size(); ++i) {
    const Summary before = run(mesh_of(soups[i]));
    for(std::uint32_t seed : {11u, 12u}) {
      const T::Permuted_soup p = T::permute_soup(soups[i], seed);
      Summary after = run(mesh_of(p.soup));
      // Feature points are compared through the permutation.
      std::vector<std::size_t> mapped;
      for(std::size_t v : before.points) mapped.push_back(p.vertex_map[v]);
      std::sort(mapped.begin(), mapped.end());
      INFO("shape " << i << " seed " << seed << " before " << before << " after " << after);
      CHECK(after.points == mapped);
      after.points = before.points;
      CHECK(after == before);
    }
  }
}

TEST_CASE("Surface_mesh and Polyhedron_3 give identical results", "[skeleton][mesh-types]")
{
  for(const T::Soup& s : {T::star(4, 48), T::double_torus(6)}) {
    const Mesh m = mesh_of(s);
    const Polyhedron p = T::soup_to_mesh<Polyhedron>(s);
    const auto rm = RS::enhanced_topological_skeleton(m);
    const auto rp = RS::enhanced_topological_skeleton(p);
    CHECK(summarize(m, rm) == summarize(p, rp));
    CHECK(rm.vertex_node == rp.vertex_node);
    CHECK(rm.face_node == rp.face_node);
    CHECK(rm.function == rp.function);
    REQUIRE(num_vertices(rm.skeleton) == num_vertices(rp.skeleton));
    for(std::size_t n = 0; n < num_vertices(rm.skeleton); ++n) {
      CHECK(rm.skeleton[n].kind == rp.skeleton[n].kind);
      CHECK(rm.skeleton[n].point == rp.skeleton[n].point);
    }
  }
}

TEST_CASE("several components are processed one by one", "[skeleton][components]")
{
  // A star and a torus far apart, in one mesh.
  T::Soup s = T::star(3, 48);
  T::Soup t = T::torus(3., 1., 64, 24);
  T::apply_affine(t, T::identity_matrix(), K::Vector_3(40., 0., 0.));
  const std::size_t offset = s.points.size();
  s.points.insert(s.points.end(), t.points.begin(), t.points.end());
  for(auto f : t.triangles) s.triangles.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  const Mesh m = mesh_of(s);
  const auto r = RS::enhanced_topological_skeleton(m);
  std::set<std::size_t> components;
  for(auto n : boost::make_iterator_range(vertices(r.skeleton))) components.insert(r.skeleton[n].component);
  CHECK(components == std::set<std::size_t>{0, 1});
  CHECK(RS::number_of_independent_cycles(r.skeleton) == 1); // the torus' cycle
  // The star's three tips, as when it is alone; the torus has at least two
  // (distinct ends of its distance function).
  std::size_t star_points = 0;
  for(auto v : r.feature_points) star_points += std::size_t(v) < offset;
  CHECK(star_points == 3);
  CHECK(r.feature_points.size() - star_points >= 2);
  // Every node lies in one component: its vertices agree.
  for(auto n : boost::make_iterator_range(vertices(r.skeleton)))
    for(auto v : r.skeleton[n].vertices) CHECK((std::size_t(v) >= offset) == (r.skeleton[n].component == 1));
}

TEST_CASE("open meshes: holes end boundary nodes", "[skeleton][boundary]")
{
  // A torus with one ring of faces removed is an open tube: genus 0 once
  // capped, two holes.
  T::Soup s = T::torus(3., 1., 48, 16);
  s.triangles.erase(s.triangles.begin(), s.triangles.begin() + 2 * 16);
  const auto r = RS::enhanced_topological_skeleton(mesh_of(s));
  std::size_t boundary = 0;
  for(auto n : boost::make_iterator_range(vertices(r.skeleton))) boundary += r.skeleton[n].kind == RS::Node_kind::boundary;
  CHECK(boundary == 2);
  CHECK(RS::number_of_independent_cycles(r.skeleton) == 0);
}

TEST_CASE("the API rejects bad input with a named problem", "[skeleton][bad-input]")
{
  auto problem_of = [](const Mesh& m, double epsilon = 0.05) {
    try {
      RS::enhanced_topological_skeleton(m, RS::parameters::epsilon(epsilon));
    } catch(const RS::Bad_input& e) {
      return e.problem();
    }
    return RS::Input_problem::unreadable_file; // "no exception", never expected below
  };
  Mesh empty;
  CHECK(problem_of(empty) == RS::Input_problem::empty_mesh);
  Mesh nan = mesh_of(T::geodesic_sphere(4));
  nan.point(*nan.vertices().begin()) = K::Point_3(std::numeric_limits<double>::quiet_NaN(), 0., 0.);
  CHECK(problem_of(nan) == RS::Input_problem::non_finite_coordinate);
  Mesh isolated = mesh_of(T::geodesic_sphere(4));
  isolated.add_vertex(K::Point_3(5., 5., 5.));
  CHECK(problem_of(isolated) == RS::Input_problem::isolated_vertex);
  Mesh flat = mesh_of(T::geodesic_sphere(4));
  const auto h = halfedge(*flat.faces().begin(), flat);
  flat.point(target(h, flat)) = flat.point(source(h, flat));
  CHECK(problem_of(flat) == RS::Input_problem::degenerate_face);
  CHECK(problem_of(mesh_of(T::geodesic_sphere(4)), 0.) == RS::Input_problem::invalid_parameter);
  CHECK(problem_of(mesh_of(T::geodesic_sphere(4)), 1.) == RS::Input_problem::invalid_parameter);
}

// ---- the guards of the public stages and of the policy concepts ------------

namespace {

// A distance policy that breaks the concept in a chosen way.
struct Broken_distance
{
  const RS::Edge_dijkstra_distance<Mesh>* good;
  int fault; // 0: NaN at vertex 3, 1: one value short, 2: negative at vertex 5
  void operator()(const std::vector<RS::Index>& s, std::vector<double>& d,
                  double r = std::numeric_limits<double>::infinity()) const
  {
    (*good)(s, d, r);
    if(fault == 0) d[3] = std::numeric_limits<double>::quiet_NaN();
    if(fault == 1) d.pop_back();
    if(fault == 2) d[5] = -1.;
  }
};

struct Out_of_range_features
{
  template <class TM, class D>
  std::vector<RS::Index> operator()(const RS::Indexed_mesh<TM>& mesh, const D&) const
  {
    return {0, mesh.number_of_vertices()};
  }
};

// The package's dual Reeb graph builder, with its sweep order cleared (the
// chain completes it) or broken (the chain refuses it).
struct Order_breaking_builder
{
  int fault; // 0: no order recorded, 1: a vertex missing, 2: a vertex twice
  template <class TM>
  RS::Region_graph operator()(const RS::Indexed_mesh<TM>& mesh, const RS::Mapping& m,
                              const RS::Sweep_request& request) const
  {
    RS::Region_graph g = RS::Contour_graph()(mesh, m, request);
    if(fault == 0) g.order.clear();
    if(fault == 1) g.order.pop_back();
    if(fault == 2) g.order[1] = g.order[0];
    return g;
  }
};

template <class F>
RS::Input_problem problem_of(F&& f)
{
  try {
    f();
  } catch(const RS::Bad_input& e) {
    return e.problem();
  }
  return RS::Input_problem::unreadable_file; // "no error": never expected below
}

} // namespace

TEST_CASE("a NaN or infinite value in a user's vertex function is rejected, naming the vertex", "[skeleton][guards]")
{
  const Mesh m = mesh_of(T::star(3, 24));
  for(const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    std::vector<double> f(num_vertices(m), 0.5);
    f[17] = bad;
    const auto map = boost::make_iterator_property_map(f.begin(), get(boost::vertex_index, m));
    try {
      RS::enhanced_topological_skeleton(m, RS::parameters::vertex_function_map(map));
      FAIL("accepted a non-finite vertex function");
    } catch(const RS::Bad_input& e) {
      CHECK(e.problem() == RS::Input_problem::non_finite_value);
      CHECK(std::string(e.what()).find("vertex 17") != std::string::npos);
    }
    RS::Skeleton<Mesh> sk;
    std::vector<std::size_t> node(num_vertices(m));
    CHECK(problem_of([&] {
            RS::dual_reeb_graph(m, map, sk, boost::make_iterator_property_map(node.begin(), get(boost::vertex_index, m)));
          }) == RS::Input_problem::non_finite_value);
  }
}

TEST_CASE("a policy whose answer breaks its concept is reported, not followed", "[skeleton][guards]")
{
  const Mesh m = mesh_of(T::star(3, 24));
  const RS::Edge_dijkstra_distance<Mesh> good(m);
  for(int fault = 0; fault < 3; ++fault) {
    const Broken_distance bad{&good, fault};
    INFO("fault " << fault);
    const RS::Input_problem p =
      problem_of([&] { RS::enhanced_topological_skeleton(m, RS::parameters::distance_policy(bad)); });
    CHECK(p == (fault == 1 ? RS::Input_problem::invalid_parameter : RS::Input_problem::non_finite_value));
  }
  CHECK(problem_of([&] {
          RS::enhanced_topological_skeleton(m, RS::parameters::feature_point_policy(Out_of_range_features()));
        }) == RS::Input_problem::invalid_parameter);
  // Every stage after the sweep ranks the vertices by the builder's order: a
  // builder that records none gets the sweep's own (f, then index; the star's
  // function has no ties), and one that is not a permutation is refused.
  const auto reference = RS::enhanced_topological_skeleton(m);
  const auto completed = RS::enhanced_topological_skeleton(m, RS::parameters::graph_builder(Order_breaking_builder{0}));
  CHECK(completed.vertex_node == reference.vertex_node);
  CHECK(completed.face_node == reference.face_node);
  for(int fault = 1; fault < 3; ++fault)
    CHECK(problem_of([&] {
            RS::enhanced_topological_skeleton(m, RS::parameters::graph_builder(Order_breaking_builder{fault}));
          }) == RS::Input_problem::invalid_parameter);
}

TEST_CASE("a mesh beyond the range of 32-bit indices is rejected before any allocation", "[skeleton][guards]")
{
  // The limit is lowered to the size of a small mesh: the same code path as
  // at 2^31 halfedges, without allocating gigabytes.
  const Mesh m = mesh_of(T::star(3, 24));
  std::size_t& limit = RS::internal::mesh_index_limit();
  const std::size_t saved = limit;
  limit = num_halfedges(m) - 1; // the vertices fit, the halfedges do not
  const RS::Input_problem p = problem_of([&] { RS::enhanced_topological_skeleton(m); });
  limit = num_vertices(m) - 1;
  const RS::Input_problem q = problem_of([&] { RS::Edge_dijkstra_distance<Mesh> d(m); });
  limit = saved;
  CHECK(p == RS::Input_problem::too_large);
  CHECK(q == RS::Input_problem::too_large);
  CHECK_NOTHROW(RS::enhanced_topological_skeleton(m));
}

TEST_CASE("an exception in a worker thread reaches the caller", "[skeleton][guards]")
{
  std::vector<int> done(4, 0);
  try {
    RS::internal::run_in_threads(4, [&](int t, int) {
      if(t == 2) throw RS::Bad_input(RS::Input_problem::invalid_parameter, "worker 2");
      done[std::size_t(t)] = 1;
    });
    FAIL("the exception was lost");
  } catch(const RS::Bad_input& e) {
    CHECK(std::string(e.what()).find("worker 2") != std::string::npos);
  }
  CHECK(done[0] + done[1] + done[3] == 3); // the other workers ran to their end
}

TEST_CASE("results are also written to the user's property maps and output iterators", "[skeleton][outputs]")
{
  const Mesh m = mesh_of(T::star(4, 32));
  std::vector<std::size_t> vnode(num_vertices(m), 999), fnode(num_faces(m), 999);
  std::vector<double> fvalue(num_vertices(m), -1.);
  std::vector<Mesh::Vertex_index> points;
  const auto r = RS::enhanced_topological_skeleton(
    m, RS::parameters::vertex_node_map(boost::make_iterator_property_map(vnode.begin(), get(boost::vertex_index, m)))
         .face_node_map(boost::make_iterator_property_map(fnode.begin(), get(boost::face_index, m)))
         .vertex_function_output_map(boost::make_iterator_property_map(fvalue.begin(), get(boost::vertex_index, m)))
         .feature_points_output_iterator(std::back_inserter(points)));
  CHECK(vnode == r.vertex_node);
  CHECK(fnode == r.face_node);
  CHECK(fvalue == r.function);
  CHECK(points == r.feature_points);
  // What the maps hold is a partition that the skeleton's nodes agree with:
  // every vertex in the node its map names, the faces of every node one
  // edge-connected set (connected parts, the default: a stray face goes to
  // the neighbour sharing most of its edges, which need not own one of its
  // vertices), one feature point per arm, f_m as SPEC.md defines it.
  CHECK(points.size() == 4);
  for(auto v : m.vertices()) {
    REQUIRE(vnode[v] < num_vertices(r.skeleton));
    const auto& owned = r.skeleton[vnode[v]].vertices;
    CHECK(std::find(owned.begin(), owned.end(), v) != owned.end());
    CHECK((fvalue[v] >= 0. && fvalue[v] <= 1.)); // f_m is normalised to [0, 1] ...
  }
  for(auto v : points) CHECK(fvalue[v] == 1.); // ... with its maxima at the feature points
  std::vector<std::size_t> parent(num_faces(m));
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t x) {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for(auto e : m.edges()) {
    if(m.is_border(e)) continue;
    const auto f = m.face(m.halfedge(e)), g = m.face(m.opposite(m.halfedge(e)));
    if(fnode[f] == fnode[g]) parent[find(std::size_t(f))] = find(std::size_t(g));
  }
  std::map<std::size_t, std::set<std::size_t> > pieces; // node -> face components
  for(auto f : m.faces()) {
    REQUIRE(fnode[f] < num_vertices(r.skeleton));
    pieces[fnode[f]].insert(find(std::size_t(f)));
  }
  for(const auto& p : pieces) CHECK(p.second.size() == 1);
}

TEST_CASE("every method gives the same answer at any scale a double holds", "[skeleton][invariance][scale]")
{
  // The arrays are normalised by a power of two (Mesh_arrays::scale): scaling
  // the input by a power of two gives bit for bit the same skeleton, and by
  // any factor the same counts, far beyond where squared lengths overflow
  // (1e154) or underflow (1e-160) in double.
  const T::Soup base = jittered(T::star(5, 40));
  auto scaled = [&](double s) {
    T::Soup c = base;
    for(auto& p : c.points) p = K::Point_3(s * p.x(), s * p.y(), s * p.z());
    return mesh_of(c);
  };
  const Mesh reference = mesh_of(base);
  const auto tierny = RS::enhanced_topological_skeleton(reference);
  const auto mortara = RS::affine_invariant_skeleton(reference);
  const RS::Heat_method_distance<Mesh> heat_reference(reference);
  const auto heat = RS::enhanced_topological_skeleton(reference, RS::parameters::distance_policy(std::cref(heat_reference)));
  for(const double s : {std::ldexp(1., -530), std::ldexp(1., 510), 1e-160, 1e154, 3.7e-200, 1e300}) {
    INFO("scale " << s);
    const Mesh m = scaled(s);
    const bool exact = std::ldexp(1., std::ilogb(s)) == s;
    const auto t = RS::enhanced_topological_skeleton(m);
    const auto a = RS::affine_invariant_skeleton(m);
    const RS::Heat_method_distance<Mesh> heat_m(m);
    const auto h = RS::enhanced_topological_skeleton(m, RS::parameters::distance_policy(std::cref(heat_m)));
    CHECK(summarize(m, t) == summarize(reference, tierny));
    CHECK(summarize(m, a) == summarize(reference, mortara));
    CHECK(summarize(m, h) == summarize(reference, heat));
    if(exact) {
      CHECK(t.vertex_node == tierny.vertex_node);
      CHECK(t.function == tierny.function);
      CHECK(a.vertex_node == mortara.vertex_node);
      CHECK(h.function == heat.function);
      const auto& p = t.skeleton[0].point;
      const auto& q = tierny.skeleton[0].point;
      CHECK(p.x() == s * q.x());
    }
  }
}

} // namespace test_skeleton
