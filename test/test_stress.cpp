// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stress: random closed surfaces of random genus (test/support's generators,
// moved by a random similarity), random option values, through every
// composition the program offers (2 feature-point x 4 distance x 2 graph
// policies, refined or not, both methods, both mesh types), and random vertex
// functions through the public graph builders.  Every run must give
// cycles = genus and complete output files; run in the sanitizer build, it
// must also give no sanitizer report (the program aborts on one).

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli_run.h"
#include "mesh_transforms.h"
#include "procedural_shapes.h"
#include "shape_scores.h"

#include <Reeb_skeleton/Sweep/dual_reeb_graph.h>
#include <Reeb_skeleton/Sweep/ring_expansion_graph.h>
#include <Reeb_skeleton/skeleton_topology.h>

#include <CGAL/Surface_mesh.h>

#include <boost/property_map/function_property_map.hpp>

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

// Its own namespace: the test files share translation units (test/CMakeLists.txt).
namespace test_stress {

namespace {

namespace RS = Reeb_skeleton;
namespace T = Reeb_skeleton::testing;
using T::operator*; // matrix products (std::array: no ADL)
using nlohmann::json;
typedef CGAL::Surface_mesh<T::Point_3> Mesh;

struct Shape
{
  std::string name;
  T::Soup soup;
  long genus;
};

/// A random closed surface of known genus, of a few thousand faces, moved by
/// a random rotation, translation and uniform scale.
Shape random_shape(T::Seeded_random& rnd)
{
  Shape s;
  switch(rnd.below(4)) {
    case 0: {
      // Each draw its own statement: a call's arguments are unsequenced
      // (drawn last to first, GCC's former order).
      const std::size_t level = 6 + rnd.below(6);
      const double c = 0.5 + rnd.uniform(), b = 0.5 + rnd.uniform();
      s = {"sphere", T::geodesic_ellipsoid(1., b, c, level), 0};
      break;
    }
    case 1: {
      const std::size_t k = 2 + rnd.below(4);
      s = {"star" + std::to_string(k), T::star(k, 32 + rnd.below(8)), 0};
      break;
    }
    case 2: {
      const std::size_t minor = 8 + rnd.below(8), major = 16 + rnd.below(16);
      const double r = 0.2 + 0.5 * rnd.uniform();
      s = {"torus", T::torus(1., r, major, minor), 1};
      break;
    }
    default: {
      const std::size_t g = 2 + rnd.below(2);
      s = {"genus" + std::to_string(g), T::genus_surface(g, 5), long(g)};
      break;
    }
  }
  using T::operator*; // Matrix_3 is a std::array: no ADL into T
  const double scale = std::pow(10., 4. * rnd.uniform() - 2.);
  const double uz = rnd.uniform(), uy = rnd.uniform(), ux = rnd.uniform();
  const std::uint32_t turn = std::uint32_t(rnd.below(1u << 30));
  T::apply_affine(s.soup, scale * T::random_rotation(turn), T::Vector_3(10. * ux, -5. * uy, uz));
  return s;
}

std::size_t lines_of(const std::string& text) { return RS::testing::count_lines(text); }

/// The element counts of an ASCII PLY header, and the number of body lines.
void check_ply(const std::string& ply, std::size_t vertices, std::size_t faces)
{
  CHECK(ply.find("element vertex " + std::to_string(vertices) + "\n") != std::string::npos);
  CHECK(ply.find("element face " + std::to_string(faces) + "\n") != std::string::npos);
  const std::size_t body = ply.find("end_header\n");
  REQUIRE(body != std::string::npos);
  CHECK(lines_of(ply.substr(body + 11)) == vertices + faces);
}

} // namespace

TEST_CASE("stress: every composition of the program on random surfaces of random genus", "[stress][cli]")
{
  T::Seeded_random rnd(20260417);
  const std::string d = RS::testing::cli_temp_dir();
  const char* features[] = {"crossed", "tailor"};
  const char* distances[] = {"dijkstra", "heat", "exact", "ring"};
  const char* graphs[] = {"contours", "rings"};
  for(int round = 0; round < 2; ++round)
    for(const char* feature : features)
      for(const char* distance : distances)
        for(const char* graph : graphs) {
          Shape s = random_shape(rnd);
          // Exact geodesics cost O(n^2) per query: keep their meshes small.
          while(std::string(distance) == "exact" && s.soup.triangles.size() > 3000) s = random_shape(rnd);
          const std::string mesh = d + "/stress.off";
          T::write_off(s.soup, mesh);
          const bool refine = rnd.below(2) == 1, connected = rnd.below(2) == 1;
          std::ostringstream opt;
          opt << (round == 0 ? "--method tierny" : "--method mortara") << " --features " << feature << " --distance "
              << distance << " --graph " << graph << (refine ? " --refine" : " --no-refine")
              << " --mesh-type " << (rnd.below(2) ? "polyhedron" : "surface_mesh")
              << (connected ? " --connected-parts" : " --no-connected-parts");
          if(std::string(feature) == "crossed") opt << " --epsilon " << 0.02 + 0.2 * rnd.uniform();
          else opt << " --radii " << 0.01 + 0.03 * rnd.uniform() << "," << 0.05 + 0.05 * rnd.uniform()
                   << " --threshold " << 1.8 + rnd.uniform();
          if(refine) opt << " --cutoff " << 1 + rnd.below(20) << " --concavity " << RS::testing::quoted(d + "/s.csv");
          const std::string run = RS::testing::quoted(mesh) + " --quiet " + opt.str() + " --json " +
                                  RS::testing::quoted(d + "/s.json") + " --segmentation " +
                                  RS::testing::quoted(d + "/s.seg") + " --ply " + RS::testing::quoted(d + "/s.ply") +
                                  " --polylines " + RS::testing::quoted(d + "/s.txt");
          const RS::testing::Cli_run r = RS::testing::run_cli(run);
          INFO(s.name << " (" << s.soup.triangles.size() << " faces, genus " << s.genus << "): " << opt.str() << "\n"
                      << r.err);
          REQUIRE(r.code == 0);
          CHECK(r.err.empty());
          const json j = json::parse(RS::testing::slurp(d + "/s.json"));
          CHECK(j["input"]["genus"] == s.genus);
          CHECK(j["cycles"]["count"] == s.genus);
          const std::size_t nodes = j["nodes"].size(), nv = s.soup.points.size(), nf = s.soup.triangles.size();
          REQUIRE(j["vertex_parts"].size() == nv);
          // The parts and the nodes are one partition: each node holds the
          // vertices whose part it is (boundary nodes hold none).
          std::vector<std::size_t> held(nodes, 0);
          for(const json& p : j["vertex_parts"]) {
            REQUIRE(p.get<std::size_t>() < nodes);
            ++held[p.get<std::size_t>()];
          }
          for(std::size_t n = 0; n < nodes; ++n) CHECK(held[n] == j["nodes"][n]["vertex_count"].get<std::size_t>());
          // Without the clean-up a face belongs to the part of one of its
          // vertices (its last swept one); with it (the default) every part is
          // one edge-connected set of faces and of vertices, counted here.
          std::istringstream seg(RS::testing::slurp(d + "/s.seg"));
          std::size_t faces_read = 0, foreign = 0;
          std::vector<std::size_t> face_parts, vertex_parts;
          for(const json& p : j["vertex_parts"]) vertex_parts.push_back(p.get<std::size_t>());
          for(std::size_t part; seg >> part; ++faces_read) {
            REQUIRE(faces_read < nf);
            face_parts.push_back(part);
            const auto& t = s.soup.triangles[faces_read];
            foreign += part != vertex_parts[t[0]] && part != vertex_parts[t[1]] && part != vertex_parts[t[2]];
          }
          CHECK(faces_read == nf);
          if(connected) {
            CHECK(RS::testing::part_connectivity(s.soup, face_parts).all_connected());
            CHECK(RS::testing::vertex_part_connectivity(s.soup, vertex_parts).all_connected());
          } else {
            CHECK(foreign == 0);
          }
          check_ply(RS::testing::slurp(d + "/s.ply"), nv, nf);
          CHECK(lines_of(RS::testing::slurp(d + "/s.txt")) == j["arcs"].size());
          if(refine) CHECK(RS::testing::slurp(d + "/s.csv").rfind("reeb_node,sample,value,raw,filtered,constriction\n", 0) == 0);
        }
}

TEST_CASE("stress: random vertex functions and random sources through the graph builders", "[stress][sweep]")
{
  T::Seeded_random rnd(7);
  for(int i = 0; i < 12; ++i) {
    const Shape s = random_shape(rnd);
    Mesh m;
    T::soup_to_mesh(s.soup, m);
    INFO(s.name << " " << i);
    // A random function: noise, or a random height with noise (ties included).
    std::vector<double> f(num_vertices(m));
    const double dz = rnd.uniform() - 0.5, dy = rnd.uniform() - 0.5, dx = rnd.uniform() - 0.5; // GCC's former order
    const T::Vector_3 dir(dx, dy, dz);
    for(auto v : vertices(m)) {
      const T::Point_3& p = m.point(v);
      const double height = (p - CGAL::ORIGIN) * dir;
      f[v] = i % 3 == 0 ? rnd.uniform() : i % 3 == 1 ? height + 1e-3 * rnd.uniform() : std::round(8. * rnd.uniform());
    }
    auto fmap = boost::make_function_property_map<Mesh::Vertex_index>([&f](Mesh::Vertex_index v) { return f[v]; });
    RS::Skeleton<Mesh> sk;
    std::vector<std::size_t> part(num_vertices(m));
    auto pmap = boost::make_iterator_property_map(part.begin(), get(boost::vertex_index, m));
    RS::dual_reeb_graph(m, fmap, sk, pmap);
    CHECK(long(RS::number_of_independent_cycles(sk)) == s.genus);
    for(std::size_t p : part) CHECK(p < num_vertices(sk));
    // Ring expansion from random sources.
    std::vector<Mesh::Vertex_index> sources;
    for(std::size_t k = 0, n = 1 + rnd.below(6); k < n; ++k)
      sources.push_back(Mesh::Vertex_index(std::uint32_t(rnd.below(num_vertices(m)))));
    RS::Skeleton<Mesh> rings;
    RS::ring_expansion_graph(m, sources, rings, pmap);
    CHECK(long(RS::number_of_independent_cycles(rings)) == s.genus);
  }
}

} // namespace test_stress
