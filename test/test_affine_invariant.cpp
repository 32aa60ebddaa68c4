// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The affine-invariant skeleton (Mortara & Patane 2002) and the composition
// of policies: the ring expansion graph on known shapes (stars, genus),
// its invariance under affine maps and vertex renumbering, every combination
// of feature points x distance x graph builder, the parameters, the part map.

#include "shared_data.h"
#include "../tools/composition.h"
#include "mesh_transforms.h"
#include "procedural_shapes.h"

#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/Sweep/ring_expansion_graph.h>
#include <Reeb_skeleton/Distance/vertex_distances.h>
#include <Reeb_skeleton/affine_invariant_skeleton.h>
#include <Reeb_skeleton/enhanced_topological_skeleton.h>
#include <Reeb_skeleton/skeleton_topology.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

// Its own namespace: the test files share translation units (test/CMakeLists.txt).
namespace test_affine_invariant {

namespace {

namespace RS = Reeb_skeleton;
namespace T = Reeb_skeleton::testing;
namespace CLI = reeb_skeleton_cli;
typedef T::Kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron;
typedef Mesh::Vertex_index Vertex;
using T::operator*; // matrix products (std::array: no ADL)

Mesh mesh_of(const T::Soup& s) { return T::soup_to_mesh<Mesh>(s); }

/// The shape of a graph, compared exactly: node kinds by node id, arcs in
/// order, feature points by vertex index.
struct Shape
{
  std::vector<RS::Node_kind> kinds;
  std::vector<std::pair<std::size_t, std::size_t> > arcs;
  std::vector<std::size_t> feature_points;
  std::size_t cycles = 0, leaves = 0;
  bool operator==(const Shape& o) const
  {
    return kinds == o.kinds && arcs == o.arcs && feature_points == o.feature_points && cycles == o.cycles &&
           leaves == o.leaves;
  }
  std::size_t count(RS::Node_kind k) const { return std::size_t(std::count(kinds.begin(), kinds.end(), k)); }
};

std::ostream& operator<<(std::ostream& os, const Shape& s)
{
  os << "{nodes " << s.kinds.size() << " (";
  for(auto k : s.kinds) os << RS::to_string(k)[0];
  return os << "), arcs " << s.arcs.size() << ", cycles " << s.cycles << ", leaves " << s.leaves << ", fp "
            << s.feature_points.size() << "}";
}

template <class M, class Result>
Shape shape_of(const M& m, const Result& r)
{
  Shape s;
  const auto& sk = r.skeleton;
  for(auto n : boost::make_iterator_range(vertices(sk))) s.kinds.push_back(sk[n].kind);
  for(auto e : boost::make_iterator_range(edges(sk))) s.arcs.emplace_back(source(e, sk), target(e, sk));
  auto vim = CGAL::get_initialized_vertex_index_map(m);
  for(auto v : r.feature_points) s.feature_points.push_back(std::size_t(get(vim, v)));
  s.cycles = RS::number_of_independent_cycles(sk);
  s.leaves = RS::leaves(sk).size();
  return s;
}

/// Counts only, for graphs of differently numbered meshes.
struct Counts
{
  std::size_t nodes, arcs, cycles, leaves;
  std::map<RS::Node_kind, std::size_t> kinds;
  bool operator==(const Counts& o) const
  {
    return nodes == o.nodes && arcs == o.arcs && cycles == o.cycles && leaves == o.leaves && kinds == o.kinds;
  }
};
std::ostream& operator<<(std::ostream& os, const Counts& c)
{
  os << "{nodes " << c.nodes << ", arcs " << c.arcs << ", cycles " << c.cycles << ", leaves " << c.leaves;
  for(const auto& k : c.kinds) os << ", " << RS::to_string(k.first) << " " << k.second;
  return os << "}";
}
template <class Result>
Counts counts_of(const Result& r)
{
  const auto& sk = r.skeleton;
  Counts c{num_vertices(sk), num_edges(sk), RS::number_of_independent_cycles(sk), RS::leaves(sk).size(), {}};
  for(auto n : boost::make_iterator_range(vertices(sk))) ++c.kinds[sk[n].kind];
  return c;
}

double size_of(const Mesh& m)
{
  const auto b = CGAL::Polygon_mesh_processing::bbox(m);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

/// Named parameters: these feature points.
template <class Range>
auto fixed_points(const Range& points)
{
  return RS::parameters::feature_point_policy(RS::make_fixed_feature_points(points));
}
/// Named parameters: Tierny's feature points.
auto crossed() { return RS::parameters::feature_point_policy(RS::Crossed_extrema_features()); }

/// A representative of a feature-less mesh, fixed by vertex index.
std::vector<Vertex> vertex_zero(const Mesh& m) { return {*vertices(m).begin()}; }

} // namespace

TEST_CASE("the ring expansion of a star with k arms has k terminal nodes", "[affine][known]")
{
  for(std::size_t k = 3; k <= 8; ++k) {
    const Mesh m = mesh_of(T::star(k, 48));
    const auto r = RS::affine_invariant_skeleton(m);
    const Shape s = shape_of(m, r);
    INFO("k = " << k << ": " << s);
    CHECK(s.feature_points.size() == k); // one high-curvature region per tip
    CHECK(s.count(RS::Node_kind::terminal) == k);
    CHECK(s.leaves == k);
    CHECK(s.cycles == 0);
    CHECK(s.count(RS::Node_kind::root) == 0);
    // Every terminal node sits on its representative, which it owns.
    std::size_t matched = 0;
    for(auto n : boost::make_iterator_range(vertices(r.skeleton))) {
      if(r.skeleton[n].kind != RS::Node_kind::terminal) continue;
      for(auto v : r.feature_points)
        if(m.point(v) == r.skeleton[n].point) {
          ++matched;
          CHECK(r.vertex_node[std::size_t(v)] == std::size_t(n));
        }
    }
    CHECK(matched == k);
  }
}

TEST_CASE("cycles of the ring expansion graph equal the genus", "[affine][topology]")
{
  const std::vector<std::pair<T::Soup, std::size_t> > shapes = {
    {T::torus(3., 1., 64, 24), 1}, {T::torus(2., 0.3, 96, 16), 1}, {T::double_torus(6), 2},
    {T::genus_surface(3, 5), 3}};
  for(const auto& sh : shapes) {
    const Mesh m = mesh_of(sh.first);
    INFO("genus " << sh.second);
    const auto r = RS::affine_invariant_skeleton(m);
    CHECK(RS::number_of_independent_cycles(r.skeleton) == sh.second);
    // Tori of revolution, the double torus and the chain of three tori have
    // no end that is a cap at the Tailor radii, the angles read from the
    // centroid of the sphere's curves: one root starts the rings.
    CHECK(shape_of(m, r).count(RS::Node_kind::root) == 1);
    CHECK(r.feature_points.empty());
    if(sh.second == 3) {
      // Read from their length (the paper's measure), the chain of three
      // tori, long (x) against its width, has a cap at each end at the
      // largest radius (0.18 of the reference length): there the sphere
      // cuts the end's tube in two short circles.  The rings start there.
      const auto l = RS::affine_invariant_skeleton(m, RS::parameters::tailor_measure(RS::Tailor_measure::length));
      CHECK(RS::number_of_independent_cycles(l.skeleton) == sh.second);
      REQUIRE(l.feature_points.size() == 2);
      const auto box = CGAL::Polygon_mesh_processing::bbox(m);
      int low = 0, high = 0;
      for(Vertex v : l.feature_points) {
        const double x = (m.point(v).x() - box.xmin()) / (box.xmax() - box.xmin());
        low += x < 0.1, high += x > 0.9;
      }
      CHECK(low == 1);
      CHECK(high == 1);
    }
    // From Tierny's feature points, and with the engine's raw events.
    const auto c = RS::affine_invariant_skeleton(m, crossed());
    CHECK(RS::number_of_independent_cycles(c.skeleton) == sh.second);
    const auto v = RS::affine_invariant_skeleton(m, RS::parameters::graph_builder(RS::Ring_expansion_graph(false)));
    CHECK(RS::number_of_independent_cycles(v.skeleton) == sh.second);
  }
}

TEST_CASE("cycles of the ring expansion graph equal the genus on real meshes", "[affine][topology][shared]")
{
  REQUIRE_SHARED_DATA();
  const std::string d = REEB_SKELETON_SHARED_DIR;
  const std::vector<std::pair<std::string, std::size_t> > meshes = {
    {"/articulated/cup_handle.off", 2}, {"/articulated/kitten.off", 1}, {"/topology/torus.off", 1},
    {"/topology/double_torus.off", 2},  {"/topology/eight.off", 2},     {"/topology/3holes.off", 3},
    {"/topology/genus3.off", 3}};
  for(const auto& mg : meshes) {
    Mesh m;
    RS::IO::read_mesh(d + mg.first, m);
    INFO(mg.first);
    CHECK(RS::number_of_independent_cycles(RS::affine_invariant_skeleton(m).skeleton) == mg.second);
    const auto c = RS::affine_invariant_skeleton(m, crossed());
    CHECK(RS::number_of_independent_cycles(c.skeleton) == mg.second);
  }
}

TEST_CASE("with fixed feature points the ring graph is invariant under affine maps", "[affine][invariance]")
{
  std::vector<Mesh> meshes = {mesh_of(T::star(5, 48)), mesh_of(T::torus(3., 1., 64, 24)), mesh_of(T::double_torus(6))};
  Mesh cat;
  RS::IO::read_mesh(std::string(REEB_SKELETON_DATA_DIR) + "/cat.off", cat);
  meshes.push_back(cat);
  // A p + t: a similarity, a pure shear, and everything at once.
  const std::vector<std::pair<T::Matrix_3, K::Vector_3> > maps = {
    {0.01 * T::random_rotation(1), K::Vector_3(3.5, -20., 7.25)},
    {T::shear_matrix(0.9, -0.4, 1.3), K::Vector_3(0., 0., 0.)},
    {250. * (T::random_rotation(2) * T::shear_matrix(-1.1, 0.6, 0.7)), K::Vector_3(-1e3, 2e2, 5.)}};
  for(std::size_t i = 0; i < meshes.size(); ++i) {
    const Mesh& m = meshes[i];
    // The paper's representatives when the shape has tips, else one vertex.
    std::vector<Vertex> points = RS::affine_invariant_skeleton(m).feature_points;
    if(points.empty()) points = vertex_zero(m);
    const auto before = RS::affine_invariant_skeleton(m, fixed_points(points));
    const Shape s0 = shape_of(m, before);
    for(std::size_t j = 0; j < maps.size(); ++j) {
      Mesh moved = m;
      T::apply_affine(moved, maps[j].first, maps[j].second);
      const auto after = RS::affine_invariant_skeleton(moved, fixed_points(points));
      const Shape s1 = shape_of(moved, after);
      INFO("mesh " << i << " map " << j << " before " << s0 << " after " << s1);
      CHECK(s1 == s0);
      CHECK(after.vertex_node == before.vertex_node);
      CHECK(after.face_node == before.face_node);
      // Node points are centroids of vertex sets and contour midpoints: they
      // move with the map.
      REQUIRE(num_vertices(after.skeleton) == num_vertices(before.skeleton));
      double worst = 0.;
      for(std::size_t n = 0; n < num_vertices(before.skeleton); ++n) {
        const K::Point_3 p = T::transform_point(maps[j].first, maps[j].second, before.skeleton[n].point);
        worst = std::max(worst, std::sqrt(CGAL::squared_distance(p, after.skeleton[n].point)) /
                                  size_of(moved));
      }
      CHECK(worst < 1e-9);
    }
  }
}

TEST_CASE("the merge of parts counts vertices and edges: an affine map changes no merge", "[affine][invariance]")
{
  // Areas and boundary lengths change under a shear; with them a merge of
  // parts could flip (it did on the cat, from the feature points of larger
  // Tailor radii: 11 nodes, 10 after the third map).  The method measures
  // parts by counts (Part_measure::combinatorial), as its rings are.
  Mesh cat;
  RS::IO::read_mesh(std::string(REEB_SKELETON_DATA_DIR) + "/cat.off", cat);
  const std::vector<Mesh> meshes = {cat, mesh_of(T::star(5, 48))};
  const std::vector<std::pair<T::Matrix_3, K::Vector_3> > maps = {
    {T::shear_matrix(0.9, -0.4, 1.3), K::Vector_3(0., 0., 0.)},
    {250. * (T::random_rotation(2) * T::shear_matrix(-1.1, 0.6, 0.7)), K::Vector_3(-1e3, 2e2, 5.)}};
  for(const std::vector<double>& radii : {std::vector<double>{0.06, 0.12, 0.18}, std::vector<double>{0.06, 0.09, 0.12}})
    for(std::size_t i = 0; i < meshes.size(); ++i) {
      const Mesh& m = meshes[i];
      const std::vector<Vertex> points = RS::affine_invariant_skeleton(m, RS::parameters::tailor_radii(radii)).feature_points;
      REQUIRE(!points.empty());
      const auto before = RS::affine_invariant_skeleton(m, fixed_points(points));
      // The merge ran: it joined parts (the cat has more nodes without it).
      if(i == 0)
        CHECK(num_vertices(before.skeleton) <
              num_vertices(RS::affine_invariant_skeleton(m, fixed_points(points).merge_parts(false)).skeleton));
      for(const auto& map : maps) {
        Mesh moved = m;
        T::apply_affine(moved, map.first, map.second);
        const auto after = RS::affine_invariant_skeleton(moved, fixed_points(points));
        INFO("mesh " << i << ", radii up to " << radii.back() << ": before " << shape_of(m, before) << ", after "
                     << shape_of(moved, after));
        CHECK(shape_of(moved, after) == shape_of(m, before));
        CHECK(after.vertex_node == before.vertex_node);
        CHECK(after.face_node == before.face_node);
      }
    }
}

TEST_CASE("the ring graph does not depend on the numbering of the vertices", "[affine][invariance]")
{
  // Within a ring level the engine takes the vertices by index; sweeping a
  // level as one step makes the graph independent of that order.
  const std::vector<T::Soup> soups = {T::star(5, 48), T::star(7, 40), T::torus(3., 1., 64, 24), T::double_torus(6),
                                      T::genus_surface(3, 5)};
  for(std::size_t i = 0; i < soups.size(); ++i) {
    const Mesh m = mesh_of(soups[i]);
    std::vector<Vertex> points = RS::affine_invariant_skeleton(m).feature_points;
    if(points.empty()) points = vertex_zero(m);
    const auto before = RS::affine_invariant_skeleton(m, fixed_points(points));
    const Counts c0 = counts_of(before);
    std::vector<K::Point_3> p0;
    for(auto n : boost::make_iterator_range(vertices(before.skeleton))) p0.push_back(before.skeleton[n].point);
    for(std::uint32_t seed : {21u, 22u, 23u}) {
      const T::Permuted_soup p = T::permute_soup(soups[i], seed);
      const Mesh pm = mesh_of(p.soup);
      std::vector<Vertex> mapped;
      for(Vertex v : points) mapped.push_back(Vertex(Mesh::size_type(p.vertex_map[std::size_t(v)])));
      const auto after = RS::affine_invariant_skeleton(pm, fixed_points(mapped));
      const Counts c1 = counts_of(after);
      INFO("shape " << i << " seed " << seed << " before " << c0 << " after " << c1);
      CHECK(c1 == c0);
      // The same node points, up to rounding (sums in another order).
      std::vector<K::Point_3> p1;
      for(auto n : boost::make_iterator_range(vertices(after.skeleton))) p1.push_back(after.skeleton[n].point);
      REQUIRE(p1.size() == p0.size());
      double worst = 0.;
      for(const K::Point_3& q : p0) {
        double nearest = std::numeric_limits<double>::infinity();
        for(const K::Point_3& x : p1) nearest = std::min(nearest, std::sqrt(CGAL::squared_distance(q, x)));
        worst = std::max(worst, nearest);
      }
      CHECK(worst < 1e-9);
      // Each vertex keeps its part: the parts are the same vertex sets.  On
      // the sweep's regions: these shapes are exactly symmetric, and where
      // the connected-parts clean-up must choose between two pieces of equal
      // size that a symmetry of the mesh swaps, it takes the one the sweep
      // meets first, and within a ring level the sweep goes by index
      // (doc/shape_quality.md).
      const auto raw_before = RS::affine_invariant_skeleton(m, fixed_points(points).connected_parts(false));
      const auto raw_after = RS::affine_invariant_skeleton(pm, fixed_points(mapped).connected_parts(false));
      std::map<std::size_t, std::size_t> part_map;
      bool consistent = true;
      for(std::size_t v = 0; v < num_vertices(m); ++v) {
        const auto ins = part_map.emplace(raw_before.vertex_node[v], raw_after.vertex_node[p.vertex_map[v]]);
        consistent = consistent && ins.first->second == raw_after.vertex_node[p.vertex_map[v]];
      }
      CHECK(consistent);
      std::size_t owning = 0; // nodes that own vertices (boundary nodes own none)
      for(auto n : boost::make_iterator_range(vertices(raw_before.skeleton)))
        owning += !raw_before.skeleton[n].vertices.empty();
      CHECK(part_map.size() == owning);
    }
  }
}

TEST_CASE("every feature-point policy feeds every distance and every graph builder", "[affine][composition]")
{
  // Small meshes: exact geodesics cost about n^1.8 per query.
  const std::vector<std::pair<T::Soup, std::size_t> > shapes = {{T::star(3, 24), 0}, {T::torus(3., 1., 32, 12), 1}};
  for(const auto& sh : shapes) {
    const Mesh m = mesh_of(sh.first);
    for(const char* distance : {"dijkstra", "heat", "exact", "ring"}) {
      const CLI::Any_distance dist = CLI::make_distance(distance, m);
      for(const char* features : {"crossed", "tailor"})
        for(const char* graph : {"contours", "rings"})
          for(const char* method : {"tierny", "mortara"}) {
            CLI::Composition c;
            c.method = method, c.features = features, c.distance = distance, c.graph = graph;
            const auto r = CLI::run_composition(m, c, dist, RS::parameters::default_values());
            const Shape s = shape_of(m, r);
            INFO("genus " << sh.second << ": " << method << " " << features << " " << distance << " " << graph << " "
                          << s);
            CHECK(s.cycles == sh.second);
            CHECK(!s.kinds.empty());
            if(std::string(features) == "crossed") CHECK(s.feature_points.size() >= 2);
            if(std::string(features) == "tailor" && sh.second == 0) CHECK(s.feature_points.size() == 3);
            if(std::string(graph) == "rings") {
              CHECK(s.count(RS::Node_kind::terminal) == s.feature_points.size());
              CHECK(s.count(RS::Node_kind::root) == (s.feature_points.empty() ? 1u : 0u));
            }
            for(std::size_t v = 0; v < r.vertex_node.size(); ++v) REQUIRE(r.vertex_node[v] < s.kinds.size());
          }
    }
  }
}

TEST_CASE("the method's defaults and named parameters", "[affine][parameters]")
{
  const Mesh m = mesh_of(T::star(4, 40));
  const auto r = RS::affine_invariant_skeleton(m);
  CHECK(r.constrictions.empty()); // no refinement by default
  CHECK(r.reeb_graph_nodes == num_vertices(r.skeleton));
  // The defaults are Mortara's: Tailor regions, ring distance, ring expansion.
  const RS::Ring_distance<Mesh> ring(m);
  const auto explicit_defaults = RS::affine_invariant_skeleton(
    m, RS::parameters::feature_point_policy(RS::Curvature_region_features<>(
                                              RS::Curvature_region_features<>::default_disc_radii(), 0.75 * CGAL_PI,
                                              RS::Feature_region_rule::scale_discs))
         .distance_policy(std::cref(ring))
         .graph_builder(RS::Ring_expansion_graph()));
  CHECK(shape_of(m, explicit_defaults) == shape_of(m, r));
  CHECK(explicit_defaults.vertex_node == r.vertex_node);
  // The mapping function is the normalised ring distance: f_m = 1 - rings / max rings,
  // with the rings counted here by a breadth-first search from the representatives.
  REQUIRE(!r.feature_points.empty());
  std::vector<double> rings(num_vertices(m), -1.);
  std::deque<Vertex> queue(r.feature_points.begin(), r.feature_points.end());
  for(Vertex v : queue) rings[std::size_t(v)] = 0.;
  while(!queue.empty()) {
    const Vertex v = queue.front();
    queue.pop_front();
    for(Vertex w : CGAL::vertices_around_target(v, m))
      if(rings[std::size_t(w)] < 0.) {
        rings[std::size_t(w)] = rings[std::size_t(v)] + 1.;
        queue.push_back(w);
      }
  }
  const double max_rings = *std::max_element(rings.begin(), rings.end());
  double worst = 0.;
  for(std::size_t v = 0; v < rings.size(); ++v)
    worst = std::max(worst, std::abs(r.function[v] - (1. - rings[v] / max_rings)));
  CHECK(worst < 1e-15);

  // Tailor parameters.
  CHECK(RS::affine_invariant_skeleton(m, RS::parameters::curvature_threshold(CGAL_PI)).feature_points.empty());
  // (Mortara and Patane's rule: components of the angle above the threshold.)
  const auto one_radius = RS::parameters::tailor_radii(std::vector<double>{0.02})
                            .curvature_threshold(2.)
                            .feature_region_rule(RS::Feature_region_rule::components);
  CHECK(RS::affine_invariant_skeleton(m, one_radius).feature_points.size() == 4);
  CHECK_THROWS_AS(RS::affine_invariant_skeleton(m, RS::parameters::tailor_radii(std::vector<double>{})), RS::Bad_input);
  CHECK_THROWS_AS(RS::affine_invariant_skeleton(m, RS::parameters::curvature_threshold(std::nan(""))), RS::Bad_input);
  CHECK_THROWS_AS(RS::affine_invariant_skeleton(m, RS::parameters::tailor_radii(std::vector<double>{-1.})),
                  RS::Bad_input);

  // Other builders and refinement go through the same chain.
  const auto contours = RS::affine_invariant_skeleton(m, RS::parameters::graph_builder(RS::Contour_graph()));
  CHECK(shape_of(m, contours).count(RS::Node_kind::terminal) == 4); // Tierny's leaves at the tips
  const auto refined = RS::affine_invariant_skeleton(m, RS::parameters::refine_constrictions(true));
  CHECK(RS::number_of_independent_cycles(refined.skeleton) == 0);
  CHECK(num_vertices(refined.skeleton) >= num_vertices(r.skeleton));
  // A user function: rings are its level sets, from its minimum.
  std::vector<double> height;
  for(auto v : vertices(m)) height.push_back(m.point(v).z());
  const auto height_map = boost::make_iterator_property_map(height.begin(), get(boost::vertex_index, m));
  const auto user = RS::affine_invariant_skeleton(m, RS::parameters::vertex_function_map(height_map));
  CHECK(user.feature_points.empty());
  CHECK(RS::number_of_independent_cycles(user.skeleton) == 0);
  CHECK(shape_of(m, user).count(RS::Node_kind::root) == 1);

  // Surface_mesh and Polyhedron_3 agree.
  const Polyhedron p = T::soup_to_mesh<Polyhedron>(T::star(4, 40));
  const auto rp = RS::affine_invariant_skeleton(p);
  CHECK(shape_of(p, rp) == shape_of(m, r));
  CHECK(rp.vertex_node == r.vertex_node);
  CHECK(rp.face_node == r.face_node);
  for(std::size_t n = 0; n < num_vertices(r.skeleton); ++n) CHECK(rp.skeleton[n].point == r.skeleton[n].point);
}

TEST_CASE("the part map, the drawing and the public stage", "[affine][output]")
{
  const Mesh m = mesh_of(T::star(5, 48));
  const auto r = RS::affine_invariant_skeleton(m);
  const auto& sk = r.skeleton;
  // vertex_node and the nodes' vertex lists agree; every vertex has a node.
  std::vector<std::size_t> seen(num_vertices(m), std::size_t(-1));
  for(auto n : boost::make_iterator_range(vertices(sk)))
    for(auto v : sk[n].vertices) seen[std::size_t(v)] = n;
  CHECK(seen == r.vertex_node);
  // Terminal nodes own their arm: a representative's part holds no other one.
  std::map<std::size_t, int> reps_in_part;
  for(auto v : r.feature_points) ++reps_in_part[r.vertex_node[std::size_t(v)]];
  for(const auto& p : reps_in_part) CHECK(p.second == 1);
  // Arcs are drawn from node to node through the ring centroids.
  for(auto e : boost::make_iterator_range(edges(sk))) {
    const auto& line = sk[e].polyline;
    REQUIRE(line.size() >= 3);
    CHECK(line.front() == sk[source(e, sk)].point);
    CHECK(line.back() == sk[target(e, sk)].point);
  }
  for(std::size_t f : r.face_node) CHECK(f < num_vertices(sk));

  // The stage alone gives the same graph from the same representatives.
  RS::Skeleton<Mesh> alone;
  std::vector<std::size_t> parts(num_vertices(m));
  RS::ring_expansion_graph(m, r.feature_points, alone,
                           boost::make_iterator_property_map(parts.begin(), get(boost::vertex_index, m)));
  CHECK(num_vertices(alone) == num_vertices(sk));
  CHECK(num_edges(alone) == num_edges(sk));
  CHECK(parts == r.vertex_node);
  // ... and that graph is the star's: a tree with one terminal node per arm.
  std::size_t terminals = 0;
  for(auto n : boost::make_iterator_range(vertices(alone))) terminals += alone[n].kind == RS::Node_kind::terminal;
  CHECK(terminals == 5);
  CHECK(RS::number_of_independent_cycles(alone) == 0);
}

TEST_CASE("ring graphs with parallel arcs, holes and several components", "[affine][topology]")
{
  // One source on a torus: the ring wraps the tube (split), its two halves
  // meet again (union): two parallel arcs.
  const Mesh torus = mesh_of(T::torus(3., 1., 64, 24));
  const auto r = RS::affine_invariant_skeleton(torus);
  const auto cycles = RS::fundamental_cycles(r.skeleton);
  REQUIRE(cycles.size() == 1);
  CHECK(cycles[0].size() == 2);

  // A handle swept within one ring level (coarse tori, one source): its
  // genus, counted from the Euler characteristic of the level, is a loop.
  for(std::size_t n : {3u, 4u, 5u}) {
    const Mesh coarse = mesh_of(T::torus(3., 1., n, n));
    const auto rc = RS::affine_invariant_skeleton(coarse, fixed_points(vertex_zero(coarse)));
    INFO("torus " << n << " x " << n);
    CHECK(RS::number_of_independent_cycles(rc.skeleton) == 1);
    const auto basis = RS::fundamental_cycles(rc.skeleton);
    REQUIRE(basis.size() == 1);
    CHECK(basis[0].size() == 1); // a loop
  }

  // An open tube: the ring sets end at its two holes.
  T::Soup s = T::torus(3., 1., 48, 16);
  s.triangles.erase(s.triangles.begin(), s.triangles.begin() + 2 * 16);
  const Mesh tube = mesh_of(s);
  const auto open = RS::affine_invariant_skeleton(tube, fixed_points(vertex_zero(tube)));
  CHECK(shape_of(tube, open).count(RS::Node_kind::boundary) == 2);
  CHECK(RS::number_of_independent_cycles(open.skeleton) == 0);

  // A star and a torus in one mesh, the star's tips as representatives (the
  // Tailor radii are relative to the whole mesh): the torus has none.
  const std::vector<Vertex> tips = RS::affine_invariant_skeleton(mesh_of(T::star(3, 48))).feature_points;
  REQUIRE(tips.size() == 3);
  T::Soup both = T::star(3, 48);
  T::Soup t = T::torus(3., 1., 64, 24);
  T::apply_affine(t, T::identity_matrix(), K::Vector_3(40., 0., 0.));
  const std::size_t offset = both.points.size();
  both.points.insert(both.points.end(), t.points.begin(), t.points.end());
  for(auto f : t.triangles) both.triangles.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  const Mesh two = mesh_of(both);
  const auto rt = RS::affine_invariant_skeleton(two, fixed_points(tips));
  const Shape st = shape_of(two, rt);
  CHECK(st.cycles == 1);
  CHECK(st.count(RS::Node_kind::terminal) == 3);
  CHECK(st.count(RS::Node_kind::root) == 1);
  for(auto n : boost::make_iterator_range(vertices(rt.skeleton)))
    for(auto v : rt.skeleton[n].vertices) CHECK((std::size_t(v) >= offset) == (rt.skeleton[n].component == 1));
}

} // namespace test_affine_invariant
