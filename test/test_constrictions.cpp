// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Constrictions and parts of the enhanced topological skeleton (paper 000,
// section 7) on shapes whose narrowings are known, and the deformation of
// parts (section 8.3).

#include "mesh_transforms.h"
#include "procedural_shapes.h"

#include <Reeb_skeleton/Deformation/rotate_part.h>
#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/enhanced_topological_skeleton.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

// Its own namespace: the test files share translation units (test/CMakeLists.txt).
namespace test_constrictions {

namespace {

namespace RS = Reeb_skeleton;
namespace T = Reeb_skeleton::testing;
typedef T::Kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef RS::Skeleton_result<Mesh> Result;

Mesh mesh_of(const T::Soup& s) { return T::soup_to_mesh<Mesh>(s); }

using T::jittered; // breaks the exact mirror ties of procedural shapes (mesh_transforms.h)

Result skeleton(const Mesh& m, std::size_t cutoff = 10)
{
  return RS::enhanced_topological_skeleton(m, RS::parameters::cutoff_frequency(cutoff));
}

/// A shape along z with known narrowings at the heights `necks`.
struct Known_shape
{
  std::string name;
  T::Soup soup;
  std::vector<double> necks; // z of the narrowings that lie outside the root node
  double tolerance;          // on z and on the distance to the axis
};

std::vector<Known_shape> known_shapes()
{
  // Necks at the global minimum of f_m (the middle of the shape) lie in the
  // root node, whose contours are not analysed: the bead and joint counts
  // are chosen to keep necks off the middle (4 beads, 1 or 3 joints would
  // put one there).
  const double bead = 1., finger_radius = 1.;
  return {{"necked_chain(3)", jittered(T::necked_chain(3, bead, 0.4, 48)), T::necked_chain_neck_z(3, bead), 0.15 * bead},
          {"necked_chain(5)", jittered(T::necked_chain(5, bead, 0.4, 48)), T::necked_chain_neck_z(5, bead), 0.15 * bead},
          {"finger(2)", jittered(T::finger(2, 32)), T::finger_joint_z(2), 0.15 * finger_radius},
          {"finger(4)", jittered(T::finger(4, 32)), T::finger_joint_z(4), 0.15 * finger_radius}};
}

/// Checks that `r` has exactly one constriction near each neck.
void check_necks(const Mesh& m, const Result& r, const Known_shape& s)
{
  INFO(s.name << ": " << r.constrictions.size() << " constrictions");
  REQUIRE(r.constrictions.size() == s.necks.size());
  std::vector<double> z;
  for(const auto& c : r.constrictions) {
    z.push_back(c.centroid.z());
    INFO("constriction at z = " << c.centroid.z());
    CHECK(std::hypot(c.centroid.x(), c.centroid.y()) < s.tolerance);
    // Its loop is a cross-section: every vertex within about one ring of
    // the centroid's height (rings are 0.13 to 0.2 apart here; measured 0.22).
    for(vertex_descriptor v : c.loop) CHECK(std::abs(m.point(v).z() - c.centroid.z()) < 0.3);
  }
  std::sort(z.begin(), z.end());
  for(std::size_t i = 0; i < z.size(); ++i) {
    INFO("neck " << s.necks[i] << ", constriction at z = " << z[i]);
    CHECK(std::abs(z[i] - s.necks[i]) < s.tolerance);
  }
}

/// Parts as a partition of the vertices, labelled by first occurrence in
/// the order `order` (old vertex index -> new index), to compare across
/// re-orderings.
std::vector<std::size_t> canonical_parts(const Result& r, const std::vector<std::size_t>& to_new)
{
  std::vector<std::size_t> node_of_new(r.vertex_node.size());
  for(std::size_t old = 0; old < to_new.size(); ++old) node_of_new[old] = r.vertex_node[to_new[old]];
  std::map<std::size_t, std::size_t> label;
  std::vector<std::size_t> out;
  for(std::size_t n : node_of_new) out.push_back(label.emplace(n, label.size()).first->second);
  return out;
}

std::vector<std::size_t> identity(std::size_t n)
{
  std::vector<std::size_t> v(n);
  for(std::size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

std::set<std::size_t> constriction_vertices(const Result& r, const std::vector<std::size_t>& new_to_old)
{
  std::set<std::size_t> s;
  for(const auto& c : r.constrictions) s.insert(new_to_old[std::size_t(c.vertex)]);
  return s;
}

Point rotated(const Point& p, const Point& pivot, const K::Vector_3& axis, double angle)
{
  const T::Matrix_3 R = T::rotation_matrix(axis, angle);
  return T::transform_point(R, K::Vector_3(0, 0, 0), p - (pivot - CGAL::ORIGIN)) + (pivot - CGAL::ORIGIN);
}

K::Vector_3 face_normal(const Mesh& m, Mesh::Face_index f)
{
  const auto h = m.halfedge(f);
  const Point& a = m.point(m.source(h));
  const Point& b = m.point(m.target(h));
  const Point& c = m.point(m.target(m.next(h)));
  const K::Vector_3 n = CGAL::cross_product(b - a, c - a);
  return n / std::sqrt(n.squared_length());
}

} // namespace

TEST_CASE("constrictions are found at the necks of chains and the joints of fingers", "[constrictions][known]")
{
  for(const Known_shape& s : known_shapes()) {
    const Mesh m = mesh_of(s.soup);
    // The count is exact and the positions within tolerance for every
    // cutoff from 5 to 15 (worst measured error: 0.124 on finger(4) at f = 5,
    // where the ideal filter spreads a joint over half the node).
    for(std::size_t f : {5, 7, 10, 12, 15}) {
      INFO("cutoff " << f);
      check_necks(m, skeleton(m, f), s);
    }
  }
}

TEST_CASE("a neck at the minimum of the mapping function lies in the root node and is not reported",
          "[constrictions][known]")
{
  // finger(3): joints at z = 2, 4, 6; z = 4 is the middle of the finger.
  const Mesh m = mesh_of(jittered(T::finger(3, 32)));
  const Result r = skeleton(m);
  REQUIRE(r.constrictions.size() == 2);
  std::vector<double> z = {r.constrictions[0].centroid.z(), r.constrictions[1].centroid.z()};
  std::sort(z.begin(), z.end());
  CHECK(std::abs(z[0] - 2.) < 0.15);
  CHECK(std::abs(z[1] - 6.) < 0.15);
}

TEST_CASE("no constriction on a cylinder nor on ellipsoids", "[constrictions][known]")
{
  // The capsule's Gaussian curvature is 0 on its cylinder up to rounding
  // noise (|K r^2| ~ 0.01): the scale-free depth test rejects its minima.
  const std::vector<std::pair<std::string, T::Soup> > shapes = {
    {"capsule(4, 1, 48)", jittered(T::capsule(4., 1., 48))},
    {"capsule(6, 1, 32)", jittered(T::capsule(6., 1., 32))},
    {"ellipsoid(2, 1, 1)", jittered(T::geodesic_ellipsoid(2., 1., 1., 16))},
    {"ellipsoid(2, 1, 0.7)", jittered(T::geodesic_ellipsoid(2., 1., 0.7, 16))}};
  for(const auto& s : shapes) {
    const Mesh m = mesh_of(s.second);
    for(std::size_t f : {5, 10, 15}) {
      const Result r = skeleton(m, f);
      INFO(s.first << " cutoff " << f);
      CHECK(r.constrictions.empty());
      // Without the merge of parts (which may merge the thin root band), the dual Reeb graph as it is.
      const Result u = RS::enhanced_topological_skeleton(m, RS::parameters::cutoff_frequency(f).merge_parts(false));
      CHECK(num_vertices(u.skeleton) == u.reeb_graph_nodes);
    }
  }
}

TEST_CASE("constrictions and parts are invariant under similarities and re-ordering", "[constrictions][invariance]")
{
  const std::vector<T::Soup> soups = {jittered(T::necked_chain(5, 1., 0.4, 48)), jittered(T::finger(4, 32)),
                                      jittered(T::star(5, 48))};
  for(std::size_t i = 0; i < soups.size(); ++i) {
    const Mesh m = mesh_of(soups[i]);
    const Result before = skeleton(m);
    const std::vector<std::size_t> id = identity(num_vertices(m));
    // The star's arms are narrowest where they leave the body: junctions,
    // not narrowings (the narrowing rule, doc/constrictions.md); its parts
    // must be invariant all the same.
    if(i < 2) REQUIRE(!before.constrictions.empty());
    for(std::uint32_t seed : {1u, 2u}) {
      Mesh moved = m;
      T::apply_similarity(moved, seed, K::Vector_3(3.5, -20., 7.25), seed == 1 ? 0.01 : 250.);
      const Result after = skeleton(moved);
      INFO("shape " << i << " similarity " << seed);
      CHECK(after.constrictions.size() == before.constrictions.size());
      CHECK(num_vertices(after.skeleton) == num_vertices(before.skeleton));
      CHECK(constriction_vertices(after, id) == constriction_vertices(before, id));
      CHECK(canonical_parts(after, id) == canonical_parts(before, id));
    }
    for(std::uint32_t seed : {11u, 12u}) {
      const T::Permuted_soup p = T::permute_soup(soups[i], seed);
      const Result after = skeleton(mesh_of(p.soup));
      std::vector<std::size_t> new_to_old(p.vertex_map.size());
      for(std::size_t old = 0; old < p.vertex_map.size(); ++old) new_to_old[p.vertex_map[old]] = old;
      INFO("shape " << i << " permutation " << seed);
      CHECK(after.constrictions.size() == before.constrictions.size());
      CHECK(num_vertices(after.skeleton) == num_vertices(before.skeleton));
      CHECK(constriction_vertices(after, new_to_old) == constriction_vertices(before, id));
      CHECK(canonical_parts(after, p.vertex_map) == canonical_parts(before, id));
    }
  }
}

TEST_CASE("constriction records are consistent", "[constrictions][records]")
{
  std::vector<std::pair<std::string, Mesh> > meshes;
  meshes.emplace_back("necked_chain(5)", mesh_of(jittered(T::necked_chain(5, 1., 0.4, 48))));
  meshes.emplace_back("finger(3)", mesh_of(jittered(T::finger(3, 40))));
  Mesh cat;
  RS::IO::read_mesh(std::string(REEB_SKELETON_DATA_DIR) + "/cat.off", cat);
  meshes.emplace_back("cat.off", cat);
  for(const auto& nm : meshes) {
    const Mesh& m = nm.second;
    const Result r = skeleton(m);
    INFO(nm.first);
    REQUIRE(!r.constrictions.empty());
    // Each constriction cuts one node in two: one more part per constriction
    // (before the merge of parts, which may merge parts that are no cut).
    const Result u = RS::enhanced_topological_skeleton(m, RS::parameters::merge_parts(false));
    CHECK(num_vertices(u.skeleton) == u.reeb_graph_nodes + u.constrictions.size());
    CHECK(num_vertices(r.skeleton) <= num_vertices(u.skeleton));
    for(const auto& c : r.constrictions) {
      INFO("constriction at vertex " << std::size_t(c.vertex));
      CHECK(c.reeb_node < r.reeb_graph_nodes);
      CHECK(boost::edge(c.node_before, c.node_after, r.skeleton).second);
      CHECK(r.vertex_node[std::size_t(c.vertex)] == c.node_after);
      CHECK(r.skeleton[c.node_after].kind != RS::Node_kind::root);
      CHECK(c.value == r.function[std::size_t(c.vertex)]);
      CHECK(c.concavity < 0.);
      // The loop is a closed simple cycle of mesh vertices.
      REQUIRE(c.loop.size() >= 3);
      CHECK(std::set<vertex_descriptor>(c.loop.begin(), c.loop.end()).size() == c.loop.size());
      for(std::size_t i = 0; i < c.loop.size(); ++i) {
        const vertex_descriptor a = c.loop[i], b = c.loop[(i + 1) % c.loop.size()];
        CHECK(CGAL::halfedge(a, b, m).second);
      }
      // The contour is swept after its vertex: the loop's vertices lie in the
      // part after it (or beyond), none in the part before.
      for(vertex_descriptor v : c.loop) CHECK(r.vertex_node[std::size_t(v)] != c.node_before);
    }
  }
}

TEST_CASE("closed contours are most contours on a real mesh", "[constrictions][contours]")
{
  // The concavity curves hold the closed contours (doc/contour_sweep.md,
  // is_simple); on the articulated meshes of the shared collection 60-98% of
  // the sweep steps give one (doc/constrictions.md).  cat.off: 98%.
  Mesh cat;
  RS::IO::read_mesh(std::string(REEB_SKELETON_DATA_DIR) + "/cat.off", cat);
  const Result r = skeleton(cat);
  std::size_t closed = 0;
  for(const auto& c : r.concavity_curves) closed += c.raw.size();
  CHECK(double(closed) > 0.8 * double(num_vertices(cat)));
}

TEST_CASE("refine_constrictions(false) returns the dual Reeb graph", "[constrictions][refinement]")
{
  for(const T::Soup& s : {jittered(T::necked_chain(5, 1., 0.4, 48)), jittered(T::finger(4, 32))}) {
    const Mesh m = mesh_of(s);
    const Result refined = skeleton(m);
    const Result plain =
      RS::enhanced_topological_skeleton(m, RS::parameters::refine_constrictions(false).merge_parts(false));
    CHECK(!refined.constrictions.empty());
    CHECK(plain.constrictions.empty());
    CHECK(num_vertices(plain.skeleton) == refined.reeb_graph_nodes);
    CHECK(plain.reeb_graph_nodes == refined.reeb_graph_nodes);
    for(auto n : boost::make_iterator_range(vertices(plain.skeleton)))
      CHECK(plain.skeleton[n].kind != RS::Node_kind::part);
  }
}

TEST_CASE("rotate_part bends a finger at a joint and carries the tip", "[deformation]")
{
  // finger(4) along z, tip at z = 9; joints at 1.6, 3.2, 4.8, 6.4.  Rotate the
  // part after the joint at 4.8: it and the tip part beyond it move.
  const Mesh original = mesh_of(jittered(T::finger(4, 32)));
  const Result r = skeleton(original);
  REQUIRE(r.constrictions.size() == 4);
  std::size_t joint = r.constrictions.size();
  for(std::size_t i = 0; i < r.constrictions.size(); ++i)
    if(std::abs(r.constrictions[i].centroid.z() - 4.8) < 0.15) joint = i;
  REQUIRE(joint < r.constrictions.size());
  const auto& c = r.constrictions[joint];
  const std::size_t part = c.node_after;
  const std::vector<std::size_t> nodes = RS::nodes_beyond(r, part);
  CHECK(nodes.size() == 2); // the middle phalanx and the tip
  CHECK(RS::bounding_constriction(r, part) == joint);

  const double angle = 30. * 3.14159265358979323846 / 180.;
  const K::Vector_3 axis(1., 0., 0.);
  Mesh m = original;
  const auto info = RS::rotate_part(m, r, part, axis, angle);
  CHECK(info.constriction == joint);
  CHECK(info.nodes == nodes);
  CHECK(info.blending_rings >= 1);
  CHECK(info.depth > info.blending_rings);
  CHECK(info.reached == 1.);
  CHECK(CGAL::squared_distance(info.pivot, c.centroid) < 1e-20);

  std::set<std::size_t> moving(nodes.begin(), nodes.end());
  std::size_t fixed = 0, rigid = 0;
  vertex_descriptor tip = *vertices(original).begin();
  for(vertex_descriptor v : vertices(original)) {
    if(original.point(v).z() > original.point(tip).z()) tip = v;
    if(!moving.count(r.vertex_node[std::size_t(v)])) {
      ++fixed;
      CHECK(m.point(v) == original.point(v)); // bit-identical
    }
  }
  CHECK(fixed + info.moved_vertices == num_vertices(m));
  // The tip is far beyond the blend zone: rigid rotation about the pivot.
  CHECK(std::sqrt(CGAL::squared_distance(m.point(tip), rotated(original.point(tip), info.pivot, axis, angle))) < 1e-9);
  // Every vertex of the tip part turns rigidly.
  const std::size_t tip_part = r.vertex_node[std::size_t(tip)];
  for(vertex_descriptor v : r.skeleton[tip_part].vertices) {
    ++rigid;
    CHECK(std::sqrt(CGAL::squared_distance(m.point(v), rotated(original.point(v), info.pivot, axis, angle))) < 1e-9);
  }
  CHECK(rigid > 100);

  // No face folds: faces touching the seam barely turn; any face lies
  // between no turn and the full turn.
  double seam_min = 1., all_min = 1.;
  std::size_t seam_faces = 0;
  const T::Matrix_3 R = T::rotation_matrix(axis, angle);
  for(auto f : faces(m)) {
    const K::Vector_3 n0 = face_normal(original, f), n1 = face_normal(m, f);
    const K::Vector_3 n0r = T::transform_point(R, K::Vector_3(0, 0, 0), CGAL::ORIGIN + n0) - CGAL::ORIGIN;
    bool touches_fixed = false, touches_moved = false;
    for(vertex_descriptor v : CGAL::vertices_around_face(m.halfedge(f), m))
      (moving.count(r.vertex_node[std::size_t(v)]) ? touches_moved : touches_fixed) = true;
    if(touches_fixed && touches_moved) {
      ++seam_faces;
      seam_min = std::min(seam_min, n0 * n1);
    }
    all_min = std::min(all_min, std::max(n0 * n1, n0r * n1));
  }
  INFO("seam faces " << seam_faces << ", min normal dot at the seam " << seam_min << ", elsewhere " << all_min);
  CHECK(seam_faces > 0);
  CHECK(seam_min > 0.95); // measured 0.9994
  CHECK(all_min > 0.5); // measured 0.86: the blend shears faces, none folds

  // Connectivity is untouched: still a closed, oriented 2-manifold.
  CHECK(CGAL::is_closed(m));
  CHECK(CGAL::is_valid_polygon_mesh(m));
  const T::Soup after = T::mesh_to_soup(m);
  CHECK(T::is_closed_manifold(after));
  CHECK(T::is_consistently_oriented(after));
  CHECK(T::soup_signed_volume(after) > 0.);

  // A rigid rotation (0 blending rings, the paper's) folds the seam.
  Mesh rigid_mesh = original;
  RS::rotate_part(rigid_mesh, r, part, axis, angle, RS::parameters::number_of_blending_rings(0));
  double rigid_seam_min = 1.;
  for(auto f : faces(rigid_mesh)) rigid_seam_min = std::min(rigid_seam_min, face_normal(original, f) * face_normal(rigid_mesh, f));
  INFO("rigid rotation: min normal dot " << rigid_seam_min);
  CHECK(rigid_seam_min < 0.);
}

TEST_CASE("rotate_part bends the tail of the cat without folding a face", "[deformation]")
{
  // The first constriction of a limb (the example's choice): the tail.
  Mesh original;
  RS::IO::read_mesh(std::string(REEB_SKELETON_DATA_DIR) + "/cat.off", original);
  const Result r = skeleton(original);
  std::size_t part = num_vertices(r.skeleton);
  double lowest = 2.;
  for(const auto& c : r.constrictions) {
    bool limb = true;
    for(std::size_t n : RS::nodes_beyond(r, c.node_after))
      limb = limb && (r.skeleton[n].kind == RS::Node_kind::part || r.skeleton[n].kind == RS::Node_kind::terminal);
    if(limb && c.value < lowest) lowest = c.value, part = c.node_after;
  }
  REQUIRE(part < num_vertices(r.skeleton));
  const auto& c = r.constrictions[RS::bounding_constriction(r, part)];
  const K::Vector_3 along = r.skeleton[part].point - c.centroid;
  for(const K::Vector_3& axis : {CGAL::cross_product(along, K::Vector_3(1, 0, 0)),
                                 CGAL::cross_product(along, K::Vector_3(0, 0, 1))}) {
    Mesh m = original;
    const auto info = RS::rotate_part(m, r, part, axis, 30. * 3.14159265358979323846 / 180.);
    INFO("axis " << axis << ": " << info.blending_rings << " rings of " << info.depth);
    CHECK(info.reached == 1.);
    const std::set<std::size_t> moving(info.nodes.begin(), info.nodes.end());
    std::size_t folded = 0, changed_fixed = 0;
    for(auto f : faces(m)) folded += face_normal(original, f) * face_normal(m, f) < 0.;
    for(vertex_descriptor v : vertices(m))
      changed_fixed += !moving.count(r.vertex_node[std::size_t(v)]) && m.point(v) != original.point(v);
    CHECK(folded == 0);
    CHECK(changed_fixed == 0);
    CHECK(T::is_closed_manifold(T::mesh_to_soup(m)));
  }
}

TEST_CASE("rotate_part writes through a vertex point map and can be applied twice", "[deformation]")
{
  const Mesh m = mesh_of(jittered(T::finger(4, 32)));
  const Result r = skeleton(m);
  REQUIRE(r.constrictions.size() == 4);
  // A copy of the points, through a property map: the mesh is not touched.
  std::vector<Point> points(num_vertices(m));
  for(vertex_descriptor v : vertices(m)) points[std::size_t(v)] = m.point(v);
  auto vpm = boost::make_iterator_property_map(points.begin(), get(boost::vertex_index, m));
  Mesh copy = m;
  std::size_t first = 0, second = 0; // the joints at 4.8 and 6.4
  for(std::size_t i = 0; i < r.constrictions.size(); ++i) {
    if(std::abs(r.constrictions[i].centroid.z() - 4.8) < 0.15) first = r.constrictions[i].node_after;
    if(std::abs(r.constrictions[i].centroid.z() - 6.4) < 0.15) second = r.constrictions[i].node_after;
  }
  const K::Vector_3 axis(0., 1., 0.);
  const auto a = RS::rotate_part(copy, r, first, axis, 0.4, RS::parameters::vertex_point_map(vpm));
  for(vertex_descriptor v : vertices(m)) CHECK(copy.point(v) == m.point(v));
  // The second joint's pivot follows the first rotation.
  const auto b = RS::rotate_part(copy, r, second, axis, 0.4,
                                 RS::parameters::number_of_blending_rings(3).vertex_point_map(vpm));
  CHECK(b.blending_rings == 3);
  const std::size_t k = RS::bounding_constriction(r, second);
  const Point expected = rotated(r.constrictions[k].centroid, a.pivot, axis, 0.4);
  CHECK(a.reached == 1.); // the second joint lies beyond the first blend zone: it moved rigidly
  CHECK(std::sqrt(CGAL::squared_distance(b.pivot, expected)) < 1e-9);
}

TEST_CASE("rotate_part rejects parts it cannot rotate", "[deformation][bad-input]")
{
  Mesh m = mesh_of(jittered(T::finger(4, 32)));
  const Result r = skeleton(m);
  auto problem_of = [&](std::size_t part, const K::Vector_3& axis) {
    try {
      RS::rotate_part(m, r, part, axis, 0.5);
    } catch(const RS::Bad_input& e) {
      return e.problem();
    }
    return RS::Input_problem::unreadable_file; // "no exception", never expected below
  };
  std::size_t root = num_vertices(r.skeleton);
  for(auto n : boost::make_iterator_range(vertices(r.skeleton)))
    if(r.skeleton[n].kind == RS::Node_kind::root) root = n;
  REQUIRE(root < num_vertices(r.skeleton));
  // The first part of a subdivided node is not bounded by a constriction either.
  std::set<std::size_t> bounded, unbounded;
  for(const auto& c : r.constrictions) bounded.insert(c.node_after);
  for(const auto& c : r.constrictions)
    if(!bounded.count(c.node_before)) unbounded.insert(c.node_before);
  REQUIRE(!unbounded.empty());
  const K::Vector_3 x(1., 0., 0.);
  CHECK(problem_of(num_vertices(r.skeleton), x) == RS::Input_problem::invalid_parameter);
  CHECK(problem_of(root, x) == RS::Input_problem::invalid_parameter);
  CHECK(problem_of(*unbounded.begin(), x) == RS::Input_problem::invalid_parameter);
  CHECK(problem_of(r.constrictions[0].node_after, K::Vector_3(0., 0., 0.)) == RS::Input_problem::invalid_parameter);
  // A dual Reeb graph has no constriction at all.
  const Result plain = RS::enhanced_topological_skeleton(m, RS::parameters::refine_constrictions(false));
  try {
    RS::rotate_part(m, plain, 1, x, 0.5);
    FAIL("no exception");
  } catch(const RS::Bad_input& e) {
    CHECK(e.problem() == RS::Input_problem::invalid_parameter);
    CHECK(std::string(e.what()).find("not bounded by a constriction") != std::string::npos);
  }
}

} // namespace test_constrictions
