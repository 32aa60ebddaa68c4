// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading meshes (good and bad files, both mesh types), the in-memory input
// check, connected components, and the writers (.seg, PLY, polylines).

#include "shared_data.h"
#include <catch2/catch.hpp>

#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/IO/write_ply.h>
#include <Reeb_skeleton/IO/write_polylines.h>
#include <Reeb_skeleton/IO/write_segmentation.h>
#include <Reeb_skeleton/check_input.h>
#include <Reeb_skeleton/connected_components.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/parameters.h>
#include <Reeb_skeleton/repair_triangle_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/IO/Polyhedron_iostream.h>

#include <boost/property_map/function_property_map.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <unistd.h>

// Its own namespace: the test files share translation units (test/CMakeLists.txt).
namespace test_io {

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Surface_mesh;
typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron;
namespace fs = std::filesystem;
using Reeb_skeleton::Bad_input;
using Reeb_skeleton::Input_problem;

// A fresh directory per test case, removed afterwards.
struct Temp_dir
{
  fs::path dir;
  Temp_dir()
  {
    static int counter = 0;
    dir = fs::temp_directory_path() /
          ("reeb_skeleton_test_io_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(dir);
  }
  ~Temp_dir()
  {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string write(const std::string& name, const std::string& content) const
  {
    const std::string path = (dir / name).string();
    std::ofstream os(path, std::ios::binary);
    os << content;
    return path;
  }
};

const char* tet_vertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
const char* tet_faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
const std::vector<Point> tet_points = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)};
const std::vector<std::array<std::size_t, 3> > tet_triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

std::string off(const std::string& vertices, const std::string& faces, std::size_t nv, std::size_t nf)
{
  return "OFF\n" + std::to_string(nv) + " " + std::to_string(nf) + " 0\n" + vertices + faces;
}

std::string tet_off() { return off(tet_vertices, tet_faces, 4, 4); }

// The problem `read_mesh` reports for `path`; fails the test if it reads.
template <class Mesh>
Input_problem problem_of(const std::string& path, std::string* message = nullptr)
{
  Mesh tm;
  try {
    Reeb_skeleton::IO::read_mesh(path, tm);
  } catch(const Bad_input& e) {
    if(message)
      *message = e.what();
    INFO(e.what());
    return e.problem();
  }
  FAIL("read_mesh accepted " << path);
  return Input_problem::invalid_parameter;
}

template <class Mesh>
std::vector<Point> points_in_order(const Mesh& tm)
{
  std::vector<Point> result;
  for(auto v : Reeb_skeleton::IO::vertices_in_file_order(tm))
    result.push_back(get(CGAL::vertex_point, tm, v));
  return result;
}

// Face j as vertex indices, through the mesh's own vertex index map.
template <class Mesh>
std::vector<std::array<std::size_t, 3> > triangles_in_order(const Mesh& tm)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  std::vector<std::array<std::size_t, 3> > result;
  for(auto f : Reeb_skeleton::IO::faces_in_file_order(tm)) {
    std::array<std::size_t, 3> t;
    auto h = halfedge(f, tm); // may start at any corner: compare with same_cycle()
    for(std::size_t k = 0; k < 3; ++k, h = next(h, tm))
      t[k] = std::size_t(get(vim, source(h, tm)));
    result.push_back(t);
  }
  return result;
}

// Same cyclic order (a face may start at any of its vertices).
bool same_cycle(const std::array<std::size_t, 3>& a, const std::array<std::size_t, 3>& b)
{
  for(std::size_t r = 0; r < 3; ++r)
    if(a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3])
      return true;
  return false;
}

template <class Mesh>
void require_tetrahedron_in_file_order(const Mesh& tm)
{
  REQUIRE(num_vertices(tm) == 4);
  REQUIRE(num_faces(tm) == 4);
  CHECK(points_in_order(tm) == tet_points);
  const auto tris = triangles_in_order(tm);
  for(std::size_t f = 0; f < 4; ++f)
    CHECK(same_cycle(tris[f], tet_triangles[f]));
  CHECK(CGAL::is_closed(tm));
  CHECK(CGAL::is_valid_polygon_mesh(tm));
  if constexpr(std::is_same<Mesh, Polyhedron>::value) {
    // Ids initialised in list order, which is file order.
    std::size_t i = 0;
    for(auto v : Reeb_skeleton::IO::vertices_in_file_order(tm))
      CHECK(v->id() == i++);
    i = 0;
    for(auto f : Reeb_skeleton::IO::faces_in_file_order(tm))
      CHECK(f->id() == i++);
    std::set<std::size_t> hids;
    for(auto h : halfedges(tm))
      hids.insert(h->id());
    CHECK(hids.size() == 12);
    CHECK(*hids.rbegin() == 11);
  }
}

// Binary helpers (the host is little endian on every machine we build on;
// the big-endian writer swaps explicitly).
template <class T>
void put_bytes(std::string& s, T x, bool big_endian = false)
{
  char b[sizeof(T)];
  std::memcpy(b, &x, sizeof(T));
  if(big_endian)
    for(std::size_t i = 0; i < sizeof(T) / 2; ++i)
      std::swap(b[i], b[sizeof(T) - 1 - i]);
  s.append(b, sizeof(T));
}

std::string binary_ply_tet(bool big_endian)
{
  std::string s = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\ncomment a tetrahedron\nelement vertex 4\nproperty float x\nproperty float y\n"
                  "property float z\nproperty uchar quality\nelement face 4\n"
                  "property list uchar int vertex_indices\nend_header\n";
  for(const Point& p : tet_points) {
    put_bytes(s, float(p.x()), big_endian);
    put_bytes(s, float(p.y()), big_endian);
    put_bytes(s, float(p.z()), big_endian);
    put_bytes(s, std::uint8_t(7), big_endian);
  }
  for(const auto& t : tet_triangles) {
    put_bytes(s, std::uint8_t(3), big_endian);
    for(std::size_t v : t)
      put_bytes(s, std::int32_t(v), big_endian);
  }
  return s;
}

std::string binary_stl(const std::vector<std::array<Point, 3> >& facets)
{
  std::string s(80, ' ');
  s.replace(0, 10, "binary stl");
  put_bytes(s, std::uint32_t(facets.size()));
  for(const auto& f : facets) {
    for(int k = 0; k < 3; ++k)
      put_bytes(s, 0.f);
    for(const Point& p : f) {
      put_bytes(s, float(p.x()));
      put_bytes(s, float(p.y()));
      put_bytes(s, float(p.z()));
    }
    put_bytes(s, std::uint16_t(0));
  }
  return s;
}

std::vector<std::array<Point, 3> > tet_facets()
{
  std::vector<std::array<Point, 3> > f;
  for(const auto& t : tet_triangles)
    f.push_back({tet_points[t[0]], tet_points[t[1]], tet_points[t[2]]});
  return f;
}

std::string slurp_prefix(const std::string& path, std::size_t n)
{
  std::ifstream is(path, std::ios::binary);
  std::string s(n, '\0');
  is.read(&s[0], std::streamsize(n));
  return s.substr(0, std::size_t(is.gcount()));
}

std::string shared(const std::string& relative) { return std::string(REEB_SKELETON_SHARED_DIR) + "/" + relative; }

// The vertices of an OFF file of triangles around which the faces form more
// than one fan (faces joined across the edges at the vertex), counted by brute
// force over the file's indices, without the package's reader.
std::size_t vertices_with_several_fans(const std::string& path)
{
  std::ifstream in(path);
  std::string header;
  std::size_t nv = 0, nf = 0, ne = 0;
  in >> header >> nv >> nf >> ne;
  for(std::size_t i = 0; i < nv; ++i) {
    double x, y, z;
    in >> x >> y >> z;
  }
  std::vector<std::array<std::size_t, 3> > faces(nf);
  std::vector<std::vector<std::size_t> > around(nv);
  for(std::size_t f = 0; f < nf; ++f) {
    std::size_t k = 0;
    in >> k >> faces[f][0] >> faces[f][1] >> faces[f][2];
    REQUIRE(k == 3);
    for(std::size_t v : faces[f]) around[v].push_back(f);
  }
  std::size_t several = 0;
  for(std::size_t v = 0; v < nv; ++v) {
    const std::vector<std::size_t>& fs = around[v];
    // Union-find over the faces at v: two faces are joined when they share
    // an edge (v, w).
    std::vector<std::size_t> root(fs.size());
    for(std::size_t i = 0; i < fs.size(); ++i) root[i] = i;
    auto find = [&](std::size_t i) {
      while(root[i] != i) i = root[i] = root[root[i]];
      return i;
    };
    for(std::size_t i = 0; i < fs.size(); ++i)
      for(std::size_t j = i + 1; j < fs.size(); ++j) {
        std::size_t common = 0;
        for(std::size_t a : faces[fs[i]])
          for(std::size_t b : faces[fs[j]]) common += (a == b && a != v);
        if(common > 0) root[find(i)] = find(j);
      }
    std::size_t fans = 0;
    for(std::size_t i = 0; i < fs.size(); ++i) fans += find(i) == i;
    several += fans > 1;
  }
  return several;
}

} // namespace

// ---------------------------------------------------------------------------
// Reading valid files

TEMPLATE_TEST_CASE("read_mesh keeps the file order of vertices and faces", "[io][read]", Surface_mesh, Polyhedron)
{
  Temp_dir tmp;
  std::vector<std::string> paths;
  paths.push_back(tmp.write("tet.off", tet_off()));
  paths.push_back(tmp.write("tet_upper.OFF", tet_off()));
  paths.push_back(tmp.write("tet_comments.off", "OFF\n# a comment\n4 4 0\n\n" + std::string(tet_vertices) +
                                                    "# faces\n" + tet_faces));
  paths.push_back(tmp.write("tet.obj", "# tet\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                       "f 1 3 2\nf 1/1 2/2 4/4\nf 1//1 4//4 3//3\nf -3 -2 -1\n"));
  paths.push_back(tmp.write("tet_tabs.obj", "v\t0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nl 1 2\n"
                                            "f\t1\t3\t2\r\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"));
  paths.push_back(tmp.write("tet.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\n"
                                       "property double y\nproperty double z\nelement face 4\n"
                                       "property list uchar uint vertex_indices\nend_header\n" +
                                       std::string(tet_vertices) + tet_faces));
  // An element without properties holds no bytes: its count of 2^62 was once
  // a loop of 2^62 empty reads (a hang the fuzzer found).  Float lists too.
  paths.push_back(tmp.write("tet_empty_element.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\n"
                                                     "property double y\nproperty double z\n"
                                                     "element nothing 4611686018427387904\nelement face 4\n"
                                                     "property list float float vertex_indices\nend_header\n" +
                                                     std::string(tet_vertices) + tet_faces));
  paths.push_back(tmp.write("tet_le.ply", binary_ply_tet(false)));
  paths.push_back(tmp.write("tet_be.ply", binary_ply_tet(true)));
  paths.push_back(tmp.write("tet_binary.stl", binary_stl(tet_facets())));
  {
    std::ostringstream os;
    os << "solid tet\n";
    for(const auto& f : tet_facets()) {
      os << " facet normal 0 0 0\n  outer loop\n";
      for(const Point& p : f)
        os << "   vertex " << p << "\n";
      os << "  endloop\n endfacet\n";
    }
    os << "endsolid tet\n";
    paths.push_back(tmp.write("tet_ascii.stl", os.str()));
  }
  for(const std::string& path : paths) {
    INFO(path);
    TestType tm;
    const Reeb_skeleton::IO::Read_mesh_info info = Reeb_skeleton::IO::read_mesh(path, tm);
    CHECK(info.reoriented_faces == 0);
    CHECK(info.number_of_vertices == 4);
    CHECK(info.number_of_faces == 4);
    if(path.find(".stl") == std::string::npos) {
      require_tetrahedron_in_file_order(tm);
    } else {
      // STL has no vertex list: vertices come in order of first appearance.
      const std::vector<Point> expected = {tet_points[0], tet_points[2], tet_points[1], tet_points[3]};
      CHECK(points_in_order(tm) == expected);
      CHECK(CGAL::is_closed(tm));
    }
  }
}

TEMPLATE_TEST_CASE("read_mesh accepts boundaries and several components", "[io][read]", Surface_mesh, Polyhedron)
{
  Temp_dir tmp;
  {
    TestType tm;
    Reeb_skeleton::IO::read_mesh(tmp.write("hole.off", off(tet_vertices, "3 0 2 1\n3 0 1 3\n3 0 3 2\n", 4, 3)), tm);
    CHECK(num_faces(tm) == 3);
    CHECK(!CGAL::is_closed(tm));
    CHECK(CGAL::is_valid_polygon_mesh(tm));
    for(auto v : vertices(tm)) CHECK(bool(CGAL::is_border(v, tm)) == bool(get(CGAL::get_initialized_vertex_index_map(tm), v) != 0));
    CHECK(points_in_order(tm) == tet_points);
    Reeb_skeleton::check_input(tm);
  }
  {
    // Two tetrahedra; the second one's vertices are interleaved with the
    // first one's, and vertex 0 belongs to the second.
    const std::string v = "5 5 5\n0 0 0\n6 5 5\n1 0 0\n5 6 5\n0 1 0\n5 5 6\n0 0 1\n";
    // First tet: 1 3 5 7; second: 0 2 4 6.  Faces of the first come first.
    const std::string f = "3 1 5 3\n3 1 3 7\n3 1 7 5\n3 3 5 7\n3 0 4 2\n3 0 2 6\n3 0 6 4\n3 2 4 6\n";
    TestType tm;
    Reeb_skeleton::IO::read_mesh(tmp.write("two.off", off(v, f, 8, 8)), tm);
    CHECK(num_faces(tm) == 8);
    CHECK(Reeb_skeleton::number_of_components(tm) == 2);
    const std::vector<std::size_t> comp = Reeb_skeleton::vertex_component_vector(tm);
    CHECK(comp == std::vector<std::size_t>({0, 1, 0, 1, 0, 1, 0, 1}));
    Reeb_skeleton::check_input(tm);
  }
}

TEMPLATE_TEST_CASE("read_mesh orients faces consistently when it can", "[io][read]", Surface_mesh, Polyhedron)
{
  Temp_dir tmp;
  TestType tm;
  // The last face is reversed.
  const Reeb_skeleton::IO::Read_mesh_info info = Reeb_skeleton::IO::read_mesh(
    tmp.write("flipped.off", off(tet_vertices, "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 3 2\n", 4, 4)), tm);
  CHECK(info.reoriented_faces == 1);
  CHECK(CGAL::is_closed(tm));
  CHECK(points_in_order(tm) == tet_points);
  const auto tris = triangles_in_order(tm);
  CHECK(same_cycle(tris[3], {1, 2, 3}));
  CHECK(same_cycle(tris[0], {0, 2, 1}));
}

TEMPLATE_TEST_CASE("read_mesh reads PLY triangle strips", "[io][read]", Surface_mesh, Polyhedron)
{
  Temp_dir tmp;
  // A 2x3 grid as one strip: 0 3 1 4 2 5 -> (0 3 1) (1 3 4) (1 4 2) (2 4 5);
  // -1 restarts; the second strip begins with repeated indices, which only
  // shift the alternation: (2 2 2) (2 2 5) skipped, (2 5 6), (6 5 7).
  const std::string ply =
    "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
    "element tristrips 1\nproperty list int int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n3 0 0\n3 1 0\n"
    "13 0 3 1 4 2 5 -1 2 2 2 5 6 7\n";
  TestType tm;
  const Reeb_skeleton::IO::Read_mesh_info info = Reeb_skeleton::IO::read_mesh(tmp.write("strip.ply", ply), tm);
  CHECK(info.reoriented_faces == 0);
  CHECK(num_faces(tm) == 6);
  CHECK(num_vertices(tm) == 8);
  const auto tris = triangles_in_order(tm);
  CHECK(same_cycle(tris[0], {0, 3, 1}));
  CHECK(same_cycle(tris[1], {1, 3, 4}));
  CHECK(same_cycle(tris[3], {2, 4, 5}));
  CHECK(same_cycle(tris[4], {2, 5, 6}));
  CHECK(same_cycle(tris[5], {6, 5, 7}));
  Reeb_skeleton::check_input(tm);
}

TEST_CASE("read_mesh reads a binary PLY written by CGAL", "[io][read]")
{
  Temp_dir tmp;
  Surface_mesh sm;
  Reeb_skeleton::IO::read_mesh(tmp.write("tet.off", tet_off()), sm);
  const std::string path = (tmp.dir / "cgal.ply").string();
  REQUIRE(CGAL::IO::write_polygon_mesh(path, sm, CGAL::parameters::use_binary_mode(true)));
  Polyhedron p;
  Reeb_skeleton::IO::read_mesh(path, p);
  require_tetrahedron_in_file_order(p);
}

// ---------------------------------------------------------------------------
// Reading bad files

TEMPLATE_TEST_CASE("read_mesh names what is wrong with a file", "[io][read][errors]", Surface_mesh, Polyhedron)
{
  Temp_dir tmp;
  std::string msg;
  const std::string nan_v = "0 0 0\n1 nan 0\n0 1 0\n0 0 1\n";

  SECTION("unreadable files")
  {
    CHECK(problem_of<TestType>((tmp.dir / "missing.off").string(), &msg) == Input_problem::unreadable_file);
    CHECK_THAT(msg, Catch::Matchers::Contains("no such file"));
    CHECK(problem_of<TestType>(tmp.dir.string() + "/", &msg) == Input_problem::unreadable_file);
    fs::create_directories(tmp.dir / "dir.off");
    CHECK(problem_of<TestType>((tmp.dir / "dir.off").string(), &msg) == Input_problem::unreadable_file);
    CHECK_THAT(msg, Catch::Matchers::Contains("directory"));
    CHECK(problem_of<TestType>(tmp.write("tet.xyz", tet_off()), &msg) == Input_problem::unreadable_file);
    CHECK_THAT(msg, Catch::Matchers::Contains("extension"));
    CHECK(problem_of<TestType>(tmp.write("noext", tet_off())) == Input_problem::unreadable_file);
    for(const char* ext : {"off", "obj", "ply", "stl"}) {
      INFO(ext);
      CHECK(problem_of<TestType>(tmp.write(std::string("garbage.") + ext, "hello world\nthis is not a mesh\n")) ==
            Input_problem::unreadable_file);
      CHECK(problem_of<TestType>(tmp.write(std::string("zero.") + ext, ""), &msg) == Input_problem::unreadable_file);
      CHECK_THAT(msg, Catch::Matchers::Contains("empty"));
      std::string noise;
      for(int i = 0; i < 3000; ++i)
        noise += char((i * 7919 + 13) % 256);
      CHECK(problem_of<TestType>(tmp.write(std::string("noise.") + ext, noise)) == Input_problem::unreadable_file);
    }
    // Truncated files.
    const std::string t = tet_off();
    CHECK(problem_of<TestType>(tmp.write("trunc.off", t.substr(0, t.size() - 9)), &msg) ==
          Input_problem::unreadable_file);
    CHECK_THAT(msg, Catch::Matchers::Contains("ends after"));
    CHECK(problem_of<TestType>(tmp.write("trunc_v.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n")) == Input_problem::unreadable_file);
    const std::string b = binary_ply_tet(false);
    CHECK(problem_of<TestType>(tmp.write("trunc.ply", b.substr(0, b.size() - 6)), &msg) ==
          Input_problem::unreadable_file);
    CHECK_THAT(msg, Catch::Matchers::Contains("truncated"));
    const std::string s = binary_stl(tet_facets());
    CHECK(problem_of<TestType>(tmp.write("trunc.stl", s.substr(0, s.size() - 20))) == Input_problem::unreadable_file);
    // Counts the file cannot hold: refused before any allocation.
    CHECK(problem_of<TestType>(tmp.write("huge_nv.off", "OFF\n100000000 4 0\n0 0 0\n"), &msg) ==
          Input_problem::unreadable_file);
    CHECK_THAT(msg, Catch::Matchers::Contains("announces 100000000 vertices, more than the"));
    CHECK(problem_of<TestType>(tmp.write("huge_face.off", off(tet_vertices, "100000000 0 1 2\n", 4, 1)), &msg) ==
          Input_problem::unreadable_file);
    CHECK(problem_of<TestType>(tmp.write("neg_face.off", off(tet_vertices, "-1 0 1 2\n", 4, 1))) ==
          Input_problem::unreadable_file);
    std::string huge_list = b.substr(0, b.find("end_header\n") + 11 + 4 * 13);
    put_bytes(huge_list, std::uint8_t(255));
    CHECK(problem_of<TestType>(tmp.write("huge_list.ply", huge_list), &msg) == Input_problem::unreadable_file);
    CHECK(problem_of<TestType>(tmp.write("huge.ply", "ply\nformat ascii 1.0\nelement vertex 4000000000\n"
                                                     "property float x\nproperty float y\nproperty float z\n"
                                                     "end_header\n0 0 0\n"), &msg) == Input_problem::unreadable_file);
    // Indices out of range, including the two CGAL's OBJ reader lets through.
    CHECK(problem_of<TestType>(tmp.write("oor.off", off(tet_vertices, "3 0 2 1\n3 0 1 4\n", 4, 2)), &msg) ==
          Input_problem::unreadable_file);
    CHECK_THAT(msg, Catch::Matchers::Contains("face 1"));
    const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
    CHECK(problem_of<TestType>(tmp.write("oor.obj", v + "f 1 3 2\nf 2 3 5\n"), &msg) == Input_problem::unreadable_file);
    CHECK_THAT(msg, Catch::Matchers::Contains("face 1 refers to vertex 4"));
    CHECK(problem_of<TestType>(tmp.write("zero_index.obj", v + "f 1 3 2\nf 2 3 0\n")) == Input_problem::unreadable_file);
    CHECK(problem_of<TestType>(tmp.write("far.obj", v + "f 1 3 2\nf 2 3 9\n")) == Input_problem::unreadable_file);
    CHECK(problem_of<TestType>(tmp.write("oor.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                                    "property float y\nproperty float z\nelement face 1\n"
                                                    "property list uchar int vertex_indices\nend_header\n"
                                                    "0 0 0\n1 0 0\n0 1 0\n3 0 1 -2\n")) ==
          Input_problem::unreadable_file);
    // Float counts and indices beyond every integer type (found by the fuzzer:
    // their conversion was undefined).
    const std::string ply_triangle = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                     "property float z\n";
    const std::string float_face = "element face 1\nproperty list float float vertex_indices\nend_header\n"
                                   "0 0 0\n1 0 0\n0 1 0\n";
    CHECK(problem_of<TestType>(tmp.write("float_count.ply", ply_triangle + float_face + "7e22 0 1 2\n"), &msg) ==
          Input_problem::unreadable_file);
    CHECK_THAT(msg, Catch::Matchers::Contains("announces 7e+22 values"));
    CHECK(problem_of<TestType>(tmp.write("float_index.ply", ply_triangle + float_face + "3 0 1 1e30\n"), &msg) ==
          Input_problem::unreadable_file);
    CHECK_THAT(msg, Catch::Matchers::Contains("face 0 has an invalid vertex index 1e+30"));
  }

  SECTION("no face")
  {
    CHECK(problem_of<TestType>(tmp.write("empty.off", "OFF\n0 0 0\n")) == Input_problem::empty_mesh);
    CHECK(problem_of<TestType>(tmp.write("points.off", off(tet_vertices, "", 4, 0))) == Input_problem::empty_mesh);
    CHECK(problem_of<TestType>(tmp.write("points.obj", "v 0 0 0\nv 1 0 0\n")) == Input_problem::empty_mesh);
    CHECK(problem_of<TestType>(tmp.write("empty.stl", "solid x\nendsolid x\n")) == Input_problem::empty_mesh);
    CHECK(problem_of<TestType>(tmp.write("points.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                                       "property float y\nproperty float z\nend_header\n0 0 0\n")) ==
          Input_problem::empty_mesh);
  }

  SECTION("a face that is not a triangle")
  {
    CHECK(problem_of<TestType>(tmp.write("quad.off", off(tet_vertices, "3 0 2 1\n4 0 1 2 3\n", 4, 2)), &msg) ==
          Input_problem::non_triangle_face);
    CHECK_THAT(msg, Catch::Matchers::Contains("face 1 has 4 vertices"));
    CHECK(problem_of<TestType>(tmp.write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n")) ==
          Input_problem::non_triangle_face);
  }

  SECTION("non-finite coordinates")
  {
    CHECK(problem_of<TestType>(tmp.write("nan.off", off(nan_v, tet_faces, 4, 4)), &msg) ==
          Input_problem::non_finite_coordinate);
    CHECK_THAT(msg, Catch::Matchers::Contains("vertex 1"));
    CHECK(problem_of<TestType>(tmp.write("inf.off", off("0 0 0\n1 0 0\n0 1 0\n0 0 -inf\n", tet_faces, 4, 4)), &msg) ==
          Input_problem::non_finite_coordinate);
    CHECK_THAT(msg, Catch::Matchers::Contains("vertex 3"));
    CHECK(problem_of<TestType>(tmp.write("overflow.off", off("0 0 0\n1e999 0 0\n0 1 0\n0 0 1\n", tet_faces, 4, 4))) ==
          Input_problem::non_finite_coordinate);
    CHECK(problem_of<TestType>(tmp.write("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 nan 0\nv 0 0 1\nf 1 3 2\n"), &msg) ==
          Input_problem::non_finite_coordinate);
    CHECK_THAT(msg, Catch::Matchers::Contains("vertex 2"));
    CHECK(problem_of<TestType>(tmp.write("nan.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                                                    "property float y\nproperty float z\nelement face 4\n"
                                                    "property list uchar int vertex_indices\nend_header\n" +
                                                    nan_v + tet_faces), &msg) == Input_problem::non_finite_coordinate);
    CHECK_THAT(msg, Catch::Matchers::Contains("vertex 1"));
    auto facets = tet_facets();
    facets[2][1] = Point(std::numeric_limits<double>::quiet_NaN(), 0, 0);
    CHECK(problem_of<TestType>(tmp.write("nan.stl", binary_stl(facets)), &msg) == Input_problem::non_finite_coordinate);
    CHECK_THAT(msg, Catch::Matchers::Contains("facet 2"));
    CHECK(problem_of<TestType>(tmp.write("nan_ascii.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex nan 0 0\n"
                                                          "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n")) ==
          Input_problem::non_finite_coordinate);
  }

  SECTION("degenerate faces")
  {
    CHECK(problem_of<TestType>(tmp.write("repeat.off", off(tet_vertices, "3 0 2 1\n3 0 0 3\n", 4, 2)), &msg) ==
          Input_problem::degenerate_face);
    CHECK_THAT(msg, Catch::Matchers::Contains("face 1"));
    CHECK(problem_of<TestType>(tmp.write("collinear.off", off("0 0 0\n1 0 0\n2 0 0\n", "3 0 1 2\n", 3, 1)), &msg) ==
          Input_problem::degenerate_face);
    CHECK_THAT(msg, Catch::Matchers::Contains("collinear"));
    // Two vertices at the same place.
    CHECK(problem_of<TestType>(tmp.write("coincident.off", off("0 0 0\n1 0 0\n1 0 0\n", "3 0 1 2\n", 3, 1))) ==
          Input_problem::degenerate_face);
  }

  SECTION("an isolated vertex")
  {
    CHECK(problem_of<TestType>(tmp.write("isolated.off", off(std::string(tet_vertices) + "5 5 5\n", tet_faces, 5, 4)),
                               &msg) == Input_problem::isolated_vertex);
    CHECK_THAT(msg, Catch::Matchers::Contains("vertex 4"));
  }

  SECTION("an edge with three faces")
  {
    const std::string v = "0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n";
    CHECK(problem_of<TestType>(tmp.write("fin.off", off(v, "3 0 1 2\n3 1 0 3\n3 0 1 4\n", 5, 3)), &msg) ==
          Input_problem::non_manifold_edge);
    CHECK_THAT(msg, Catch::Matchers::Contains("edge (0 1)"));
  }

  SECTION("a bow-tie vertex")
  {
    const std::string v = "0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n";
    CHECK(problem_of<TestType>(tmp.write("bowtie.off", off(v, "3 0 1 2\n3 0 3 4\n", 5, 2)), &msg) ==
          Input_problem::non_manifold_vertex);
    CHECK_THAT(msg, Catch::Matchers::Contains("vertex 0 has 2 fans"));
    // Two cones touching at their tips (closed fans).
    const std::string w = "0 0 0\n1 0 1\n-1 1 1\n-1 -1 1\n1 0 -1\n-1 1 -1\n-1 -1 -1\n";
    CHECK(problem_of<TestType>(tmp.write("cones.off", off(w, "3 0 1 2\n3 0 2 3\n3 0 3 1\n3 0 5 4\n3 0 6 5\n3 0 4 6\n",
                                                          7, 6))) == Input_problem::non_manifold_vertex);
  }

  SECTION("a Moebius strip")
  {
    // The 5-vertex Moebius band: triangles (i, i+1, i+2) mod 5.
    const std::string v = "1 0 0\n0.3 0.95 0.2\n-0.8 0.6 -0.2\n-0.8 -0.6 0.2\n0.3 -0.95 -0.2\n";
    CHECK(problem_of<TestType>(tmp.write("moebius.off", off(v, "3 0 1 2\n3 1 2 3\n3 2 3 4\n3 3 4 0\n3 4 0 1\n", 5, 5)),
                               &msg) == Input_problem::non_orientable);
  }
}

// ---------------------------------------------------------------------------
// check_input on meshes built in memory

namespace {
template <class Mesh>
Input_problem check_problem(const Mesh& tm)
{
  try {
    Reeb_skeleton::check_input(tm);
  } catch(const Bad_input& e) {
    INFO(e.what());
    return e.problem();
  }
  FAIL("check_input accepted the mesh");
  return Input_problem::invalid_parameter;
}

Surface_mesh tetrahedron()
{
  Surface_mesh sm;
  std::vector<Surface_mesh::Vertex_index> v;
  for(const Point& p : tet_points)
    v.push_back(sm.add_vertex(p));
  for(const auto& t : tet_triangles)
    sm.add_face(v[t[0]], v[t[1]], v[t[2]]);
  return sm;
}
} // namespace

TEST_CASE("check_input rejects bad meshes built in memory", "[io][check_input]")
{
  SECTION("valid meshes pass")
  {
    Reeb_skeleton::check_input(tetrahedron());
    Polyhedron p;
    CGAL::copy_face_graph(tetrahedron(), p);
    Reeb_skeleton::check_input(p);
    CHECK(Reeb_skeleton::number_of_components(p) == 1);
  }
  SECTION("empty")
  {
    CHECK(check_problem(Surface_mesh()) == Input_problem::empty_mesh);
    Surface_mesh sm;
    sm.add_vertex(Point(0, 0, 0));
    CHECK(check_problem(sm) == Input_problem::empty_mesh);
  }
  SECTION("isolated vertex")
  {
    Surface_mesh sm = tetrahedron();
    sm.add_vertex(Point(3, 3, 3));
    std::string msg;
    try {
      Reeb_skeleton::check_input(sm);
    } catch(const Bad_input& e) {
      msg = e.what();
      CHECK(e.problem() == Input_problem::isolated_vertex);
    }
    CHECK_THAT(msg, Catch::Matchers::Contains("vertex 4"));
  }
  SECTION("degenerate face")
  {
    Surface_mesh sm;
    auto a = sm.add_vertex(Point(0, 0, 0)), b = sm.add_vertex(Point(1, 1, 1)), c = sm.add_vertex(Point(2, 2, 2));
    sm.add_face(a, b, c);
    CHECK(check_problem(sm) == Input_problem::degenerate_face);
  }
  SECTION("non-finite point, through the default and a user vertex point map")
  {
    Surface_mesh sm = tetrahedron();
    put(get(CGAL::vertex_point, sm), *std::next(vertices(sm).begin(), 2),
        Point(0, std::numeric_limits<double>::quiet_NaN(), 0));
    CHECK(check_problem(sm) == Input_problem::non_finite_coordinate);

    Surface_mesh good = tetrahedron();
    auto other = good.add_property_map<Surface_mesh::Vertex_index, Point>("v:other", Point(0, 0, 0)).first;
    for(auto v : vertices(good))
      put(other, v, get(CGAL::vertex_point, good, v));
    put(other, *vertices(good).begin(), Point(std::numeric_limits<double>::infinity(), 0, 0));
    Reeb_skeleton::check_input(good);
    CHECK_THROWS_AS(Reeb_skeleton::check_input(good, Reeb_skeleton::parameters::vertex_point_map(other)), Bad_input);
    CHECK_THROWS_AS(Reeb_skeleton::check_input(good, CGAL::parameters::vertex_point_map(other)), Bad_input);
  }
  SECTION("non-triangle face")
  {
    Surface_mesh sm;
    std::vector<Surface_mesh::Vertex_index> v;
    for(const Point& p : {Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0)})
      v.push_back(sm.add_vertex(p));
    sm.add_face(v);
    CHECK(check_problem(sm) == Input_problem::non_triangle_face);
  }
  SECTION("non-manifold vertex")
  {
    Surface_mesh sm;
    std::vector<Surface_mesh::Vertex_index> v;
    for(const Point& p : {Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(-1, 0, 0), Point(-1, -1, 0)})
      v.push_back(sm.add_vertex(p));
    REQUIRE(sm.add_face(v[0], v[1], v[2]) != Surface_mesh::null_face());
    REQUIRE(sm.add_face(v[0], v[3], v[4]) != Surface_mesh::null_face());
    std::string msg;
    try {
      Reeb_skeleton::check_input(sm);
    } catch(const Bad_input& e) {
      msg = e.what();
      CHECK(e.problem() == Input_problem::non_manifold_vertex);
    }
    CHECK_THAT(msg, Catch::Matchers::Contains("vertex 0 has 2 fans"));
  }
  SECTION("removed elements without collect_garbage")
  {
    Surface_mesh sm = tetrahedron();
    auto extra = sm.add_vertex(Point(4, 4, 4));
    sm.remove_vertex(*vertices(sm).begin());
    (void)extra;
    // The removed vertex leaves a hole in the index range.
    CHECK_THROWS_AS(Reeb_skeleton::check_input(sm), Bad_input);
  }
}

// ---------------------------------------------------------------------------
// Writers

// ---------------------------------------------------------------------------
// What follows the faces, binary OFF, byte order marks, header counts

TEMPLATE_TEST_CASE("read_mesh applies one documented rule to what follows an OFF file's faces", "[io][read][off]",
                   Surface_mesh, Polyhedron)
{
  Temp_dir tmp;
  // One open triangle: 3 vertices, 1 face, 1 boundary loop whatever follows it.
  const std::string triangle = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  for(const std::string& tail : {std::string(""), std::string("end\n"), std::string("% a comment\n"),
                                 std::string("\x1a"), std::string("\n\n# done\n"), std::string("END")}) {
    INFO("tail '" << tail << "'");
    TestType tm;
    Reeb_skeleton::IO::read_mesh(tmp.write("tri.off", triangle + tail), tm);
    CHECK(num_vertices(tm) == 3);
    CHECK(num_faces(tm) == 1);
    CHECK(!CGAL::is_closed(tm));
  }
  // Another face line, or text: rejected with the line.
  std::string msg;
  CHECK(problem_of<TestType>(tmp.write("extra.off", triangle + "3 0 2 1\n"), &msg) == Input_problem::unreadable_file);
  CHECK_THAT(msg, Catch::Matchers::Contains("content after the 1 faces the header announces: '3 0 2 1'"));
  CHECK_THAT(msg, Catch::Matchers::Contains("(line 7)"));
  CHECK(problem_of<TestType>(tmp.write("junk.off", tet_off() + "trailing words\n"), &msg) ==
        Input_problem::unreadable_file);
  CHECK_THAT(msg, Catch::Matchers::Contains("(line 11)"));
  // A face whose line lists fewer vertices than it announces does not eat the next line.
  CHECK(problem_of<TestType>(tmp.write("short.off", off(tet_vertices, "3 0 2\n3 0 1 3\n", 4, 2)), &msg) ==
        Input_problem::unreadable_file);
  CHECK_THAT(msg, Catch::Matchers::Contains("face 0 announces 3 vertices but lists 2 (line 7)"));
  CHECK(problem_of<TestType>(tmp.write("frac.off", off(tet_vertices, "3 0 2.5 1\n", 4, 1)), &msg) ==
        Input_problem::unreadable_file);
  CHECK_THAT(msg, Catch::Matchers::Contains("'2.5' is not a vertex index"));
}

TEMPLATE_TEST_CASE("read_mesh reads every OFF variant, binary OFF and byte order marks", "[io][read][off]",
                   Surface_mesh, Polyhedron)
{
  Temp_dir tmp;
  const std::string bom = "\xEF\xBB\xBF";
  std::vector<std::string> paths;
  paths.push_back(tmp.write("tet_coff.off", "COFF\n4 4 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 1 1 1 1\n"
                                            "0 0 1 0 0 0 0\n" + std::string(tet_faces)));
  paths.push_back(tmp.write("tet_noff.off", "NOFF 4 4 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n0 0 1 0 0 1\n" +
                                            std::string(tet_faces)));
  paths.push_back(tmp.write("tet_4off.off", "4OFF\n4 4 0\n0 0 0 2\n2 0 0 2\n0 3 0 3\n0 0 0.5 0.5\n" +
                                            std::string(tet_faces)));
  paths.push_back(tmp.write("tet_colours.off", off(tet_vertices, "3 0 2 1 1 0 0\n3 0 1 3 0.5 0.5 0.5 1\n"
                                                                 "3 0 3 2\n3 1 2 3 # last\n", 4, 4)));
  paths.push_back(tmp.write("bom.off", bom + tet_off()));
  paths.push_back(tmp.write("bom.obj", bom + "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"));
  paths.push_back(tmp.write("bom.ply", bom + "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\n"
                                             "property double y\nproperty double z\nelement face 4\n"
                                             "property list uchar uint vertex_indices\nend_header\n" +
                                             std::string(tet_vertices) + tet_faces));
  {
    // Binary OFF as CGAL writes it (big-endian, a colour count after every face).
    Polyhedron p;
    Reeb_skeleton::IO::read_mesh(tmp.write("tet.off", tet_off()), p);
    std::ofstream os((tmp.dir / "binary.off").string(), std::ios::binary);
    CGAL::IO::set_binary_mode(os);
    os << p;
    os.close();
    REQUIRE(slurp_prefix((tmp.dir / "binary.off").string(), 10) == "OFF BINARY");
    paths.push_back((tmp.dir / "binary.off").string());
  }
  for(const std::string& path : paths) {
    INFO(path);
    TestType tm;
    Reeb_skeleton::IO::read_mesh(path, tm);
    require_tetrahedron_in_file_order(tm);
  }
  {
    std::ostringstream os;
    os << bom << "solid tet\n";
    for(const auto& f : tet_facets()) {
      os << " facet normal 0 0 0\n  outer loop\n";
      for(const Point& p : f) os << "   vertex " << p << "\n";
      os << "  endloop\n endfacet\n";
    }
    os << "endsolid tet\n";
    TestType tm;
    Reeb_skeleton::IO::read_mesh(tmp.write("bom.stl", os.str()), tm);
    CHECK(num_faces(tm) == 4);
    CHECK(CGAL::is_closed(tm));
  }
}

TEMPLATE_TEST_CASE("read_mesh reads every facet of a binary STL whose header count is too small", "[io][read][stl]",
                   Surface_mesh, Polyhedron)
{
  Temp_dir tmp;
  std::string s = binary_stl(tet_facets());
  const std::uint32_t two = 2;
  std::memcpy(&s[80], &two, 4);
  TestType tm;
  const Reeb_skeleton::IO::Read_mesh_info info = Reeb_skeleton::IO::read_mesh(tmp.write("short_count.stl", s), tm);
  CHECK(num_faces(tm) == 4);
  CHECK(CGAL::is_closed(tm));
  REQUIRE(info.warnings.size() == 1);
  CHECK_THAT(info.warnings[0], Catch::Matchers::Contains("announces 2 facets but the file holds 4"));
  // Bytes that are not whole facets: corrupt.
  CHECK(problem_of<TestType>(tmp.write("ragged.stl", s + "0123456789")) == Input_problem::unreadable_file);
}

TEMPLATE_TEST_CASE("read_mesh builds a vertex of high valence in linear time and a valid mesh", "[io][read]",
                   Surface_mesh, Polyhedron)
{
  // A double cone with two tips of valence n, and a fan (disk) around a
  // border vertex: CGAL's soup-to-mesh conversion was quadratic in n.
  const std::size_t n = 20000;
  std::ostringstream os;
  os << "OFF\n" << n + 2 << " " << 2 * n << " 0\n0 0 1\n0 0 -1\n";
  for(std::size_t i = 0; i < n; ++i)
    os << std::cos(6.283185307179586 * double(i) / double(n)) << " " << std::sin(6.283185307179586 * double(i) / double(n))
       << " 0\n";
  for(std::size_t i = 0; i < n; ++i) os << "3 0 " << 2 + i << " " << 2 + (i + 1) % n << "\n";
  for(std::size_t i = 0; i < n; ++i) os << "3 1 " << 2 + (i + 1) % n << " " << 2 + i << "\n";
  Temp_dir tmp;
  TestType tm;
  Reeb_skeleton::IO::read_mesh(tmp.write("cone.off", os.str()), tm);
  CHECK(num_vertices(tm) == n + 2);
  CHECK(num_faces(tm) == 2 * n);
  CHECK(CGAL::is_closed(tm));
  CHECK(CGAL::is_valid_polygon_mesh(tm));
  Reeb_skeleton::check_input(tm);
  // An open fan: the tip is on the border.
  std::ostringstream fan;
  fan << "OFF\n" << n + 1 << " " << n - 1 << " 0\n0 0 0\n";
  for(std::size_t i = 0; i < n; ++i) fan << std::cos(3. * double(i) / double(n)) << " " << std::sin(3. * double(i) / double(n)) << " 0\n";
  for(std::size_t i = 0; i + 1 < n; ++i) fan << "3 0 " << 1 + i << " " << 2 + i << "\n";
  TestType disk;
  Reeb_skeleton::IO::read_mesh(tmp.write("fan.off", fan.str()), disk);
  CHECK(CGAL::is_valid_polygon_mesh(disk));
  std::size_t border_vertices = 0;
  for(auto v : vertices(disk)) border_vertices += bool(CGAL::is_border(v, disk));
  CHECK(border_vertices == n + 1);
  Reeb_skeleton::check_input(disk);
}

TEST_CASE("writers leave no partial file behind", "[io][write]")
{
  Temp_dir tmp;
  const std::string path = tmp.write("kept.seg", "7\n");
  // A write that fails half-way keeps the old file and leaves no temporary.
  CHECK_THROWS_AS(Reeb_skeleton::IO::internal::write_file(path, [](std::ostream& os) {
                    os << "1\n2\n";
                    throw std::runtime_error("interrupted");
                  }),
                  std::runtime_error);
  std::ifstream is(path);
  std::string content((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  CHECK(content == "7\n");
  std::size_t files = 0;
  for(auto it = fs::directory_iterator(tmp.dir); it != fs::directory_iterator(); ++it) ++files;
  CHECK(files == 1);
  // A complete write replaces it.
  Reeb_skeleton::IO::write_segmentation(path, std::vector<int>{1, 2});
  std::ifstream again(path);
  CHECK(std::string((std::istreambuf_iterator<char>(again)), std::istreambuf_iterator<char>()) == "1\n2\n");
  // A full device: the error is reported, once, with the reason.
  if(fs::exists("/dev/full")) {
    try {
      Reeb_skeleton::IO::write_segmentation("/dev/full", std::vector<int>(100000, 1));
      FAIL("no error writing to /dev/full");
    } catch(const Reeb_skeleton::IO::Write_error& e) {
      CHECK_THAT(e.what(), Catch::Matchers::Contains("cannot write '/dev/full'"));
    }
  }
  // A missing folder.
  CHECK_THROWS_AS(Reeb_skeleton::IO::write_segmentation((tmp.dir / "no" / "x.seg").string(), std::vector<int>{1}),
                  Reeb_skeleton::IO::Write_error);
}

// ---------------------------------------------------------------------------
// Repair of triangle soups

namespace {

typedef std::vector<std::vector<std::size_t> > Polygons;

// The maps of a repair agree with the geometry: every vertex sits where its
// input vertex sits, and every kept face has the corners of its input face
// (in the same or the reversed cyclic order).
void check_repair_maps(const std::vector<Point>& in_points, const Polygons& in_polygons,
                       const std::vector<Point>& points, const Polygons& polygons, const Reeb_skeleton::Soup_repair& r)
{
  const std::size_t none = Reeb_skeleton::Soup_repair::none;
  REQUIRE(r.vertex_of_input.size() == in_points.size());
  REQUIRE(r.face_of_input.size() == in_polygons.size());
  REQUIRE(r.input_vertex.size() == points.size());
  REQUIRE(r.input_face.size() == polygons.size());
  for(std::size_t v = 0; v < points.size(); ++v) {
    REQUIRE(r.input_vertex[v] != none);
    CHECK(points[v] == in_points[r.input_vertex[v]]);
  }
  for(std::size_t i = 0; i < in_points.size(); ++i)
    if(r.vertex_of_input[i] != none) CHECK(points[r.vertex_of_input[i]] == in_points[i]);
  for(std::size_t f = 0; f < in_polygons.size(); ++f) {
    if(r.face_of_input[f] == none) continue;
    const auto& p = polygons[r.face_of_input[f]];
    const auto& q = in_polygons[f];
    REQUIRE(p.size() == 3);
    std::array<Point, 3> a = {points[p[0]], points[p[1]], points[p[2]]}, b = {in_points[q[0]], in_points[q[1]], in_points[q[2]]};
    bool same = false;
    for(int rot = 0; rot < 3; ++rot)
      for(int dir : {1, 2})
        same = same || (a[0] == b[rot] && a[1] == b[(rot + dir) % 3] && a[2] == b[(rot + 2 * dir) % 3]);
    CHECK(same);
    CHECK(r.input_face[r.face_of_input[f]] == f);
  }
  for(std::size_t g = 0; g < polygons.size(); ++g) {
    if(r.input_face[g] == none) continue; // made by the repair
    CHECK(r.face_of_input[r.input_face[g]] == g);
  }
}

struct Repaired
{
  std::vector<Point> points;
  Polygons polygons;
  Reeb_skeleton::Soup_repair repair;
};

Repaired repaired(const std::vector<Point>& in_points, const Polygons& in_polygons)
{
  Repaired out{in_points, in_polygons, {}};
  out.repair = Reeb_skeleton::repair_triangle_soup(out.points, out.polygons);
  check_repair_maps(in_points, in_polygons, out.points, out.polygons, out.repair);
  Surface_mesh sm;
  Reeb_skeleton::IO::triangle_soup_to_mesh(out.points, out.polygons, sm);
  Reeb_skeleton::check_input(sm);
  return out;
}

} // namespace

TEST_CASE("repair_triangle_soup fixes what is safely fixable and keeps the maps", "[io][repair]")
{
  const std::vector<Point> tp = tet_points;
  const Polygons tf = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  SECTION("a valid soup is left alone")
  {
    const Repaired r = repaired(tp, tf);
    CHECK(!r.repair.changed());
    CHECK(r.points == tp);
    CHECK(r.polygons == tf);
  }
  SECTION("isolated vertices")
  {
    std::vector<Point> p = {Point(9, 9, 9)};
    p.insert(p.end(), tp.begin(), tp.end());
    p.push_back(Point(7, 7, 7));
    const Polygons f = {{1, 3, 2}, {1, 2, 4}, {1, 4, 3}, {2, 3, 4}};
    const Repaired r = repaired(p, f);
    CHECK(r.repair.isolated_vertices == 2);
    CHECK(r.repair.vertex_of_input[0] == Reeb_skeleton::Soup_repair::none);
    CHECK(r.repair.vertex_of_input[5] == Reeb_skeleton::Soup_repair::none);
    CHECK(r.points.size() == 4);
    CHECK(r.repair.changes == std::vector<std::string>{"removed 2 isolated vertices"});
  }
  SECTION("duplicate points, faces that repeat a vertex, duplicate faces")
  {
    // Vertex 4 is a copy of vertex 0; face 4 repeats a vertex once merged; face 5 repeats face 0.
    std::vector<Point> p = tp;
    p.push_back(tp[0]);
    const Polygons f = {{0, 2, 1}, {4, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 4, 1}, {2, 1, 0}};
    const Repaired r = repaired(p, f);
    CHECK(r.repair.merged_points == 1);
    CHECK(r.repair.removed_faces == 2);
    CHECK(r.repair.vertex_of_input[4] == r.repair.vertex_of_input[0]);
    CHECK(r.repair.face_of_input[4] == Reeb_skeleton::Soup_repair::none);
    CHECK(r.repair.face_of_input[5] == Reeb_skeleton::Soup_repair::none);
    CHECK(r.polygons.size() == 4);
  }
  SECTION("a bow-tie vertex, an edge with three faces, a Moebius strip, reversed faces")
  {
    const std::vector<Point> bow = {Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(-1, 0, 0), Point(-1, -1, 0)};
    const Repaired b = repaired(bow, {{0, 1, 2}, {0, 3, 4}});
    CHECK(b.repair.duplicated_vertices == 1);
    CHECK(b.points.size() == 6);
    const std::vector<Point> fin = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, -1, 0), Point(0, 0, 1)};
    const Repaired e = repaired(fin, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
    CHECK(e.repair.duplicated_vertices >= 2);
    const std::vector<Point> m = {Point(1, 0, 0), Point(0.3, 0.95, 0.2), Point(-0.8, 0.6, -0.2), Point(-0.8, -0.6, 0.2),
                                  Point(0.3, -0.95, -0.2)};
    const Repaired mo = repaired(m, {{0, 1, 2}, {1, 2, 3}, {2, 3, 4}, {3, 4, 0}, {4, 0, 1}});
    CHECK(mo.repair.duplicated_vertices > 0);
    const Repaired flipped = repaired(tp, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 3, 2}});
    CHECK(flipped.repair.reoriented_faces == 1);
    CHECK(flipped.repair.duplicated_vertices == 0);
  }
  SECTION("a face of zero area with distinct vertices")
  {
    // A tetrahedron whose edge (0, 1) is split at its middle 4 on one side
    // only; the flat face (1, 0, 4) closes the gap.
    const std::vector<Point> p = {Point(0, 0, 0), Point(2, 0, 0), Point(0, 2, 0), Point(0, 0, 2), Point(1, 0, 0)};
    const Polygons f = {{0, 2, 4}, {4, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {1, 0, 4}};
    const Repaired r = repaired(p, f);
    CHECK(r.repair.removed_faces >= 1);
    CHECK(r.repair.face_of_input[5] == Reeb_skeleton::Soup_repair::none);
    CHECK(r.repair.face_of_input[0] != Reeb_skeleton::Soup_repair::none); // far from the flat face
  }
}

TEST_CASE("segmentation files round-trip", "[io][seg]")
{
  Temp_dir tmp;
  const std::vector<std::size_t> ids = {0, 0, 3, 1, 2, 12, 0};
  const std::string path = (tmp.dir / "x.seg").string();
  Reeb_skeleton::IO::write_segmentation(path, ids);
  CHECK(Reeb_skeleton::IO::read_segmentation(path) == ids);
  CHECK(Reeb_skeleton::IO::read_segmentation(path, 7) == ids);
  CHECK_THROWS_AS(Reeb_skeleton::IO::read_segmentation(path, 8), Bad_input);
  {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    CHECK(ss.str() == "0\n0\n3\n1\n2\n12\n0\n");
  }
  CHECK(Reeb_skeleton::IO::read_segmentation(tmp.write("crlf.seg", "1\r\n2\r\n\r\n")) ==
        std::vector<std::size_t>({1, 2}));
  try {
    Reeb_skeleton::IO::read_segmentation(tmp.write("bad.seg", "1\n2\n-1\n"));
    FAIL("accepted a negative id");
  } catch(const Bad_input& e) {
    CHECK(std::string(e.what()).find("line 3") != std::string::npos);
  }
  CHECK_THROWS_AS(Reeb_skeleton::IO::read_segmentation(tmp.write("text.seg", "1\nabc\n")), Bad_input);
  CHECK_THROWS_AS(Reeb_skeleton::IO::read_segmentation((tmp.dir / "none.seg").string()), Bad_input);

  // From a face map of a mesh, in face order.
  Surface_mesh sm = tetrahedron();
  auto part = sm.add_property_map<Surface_mesh::Face_index, int>("f:part", 0).first;
  int k = 0;
  for(auto f : faces(sm))
    put(part, f, 10 - k++);
  std::ostringstream os;
  Reeb_skeleton::IO::write_segmentation(os, sm, part);
  CHECK(os.str() == "10\n9\n8\n7\n");
}

TEST_CASE("write_ply colours parts and highlights feature points", "[io][ply]")
{
  using Reeb_skeleton::IO::part_color;
  using Reeb_skeleton::IO::Rgb;
  std::set<std::array<int, 3> > seen;
  for(std::size_t i = 0; i < 64; ++i) {
    const Rgb c = part_color(i);
    CHECK(c != Rgb(255, 0, 0));
    seen.insert({int(c.r), int(c.g), int(c.b)});
  }
  CHECK(seen.size() == 64);
  CHECK(part_color(std::size_t(-1)) == Rgb(128, 128, 128));

  Temp_dir tmp;
  Polyhedron p;
  Reeb_skeleton::IO::read_mesh(tmp.write("tet.off", tet_off()), p);
  const auto vim = CGAL::get_initialized_vertex_index_map(p);
  auto vertex_part = boost::make_function_property_map<Polyhedron::Vertex_handle>(
    [&](Polyhedron::Vertex_handle v) { return std::size_t(get(vim, v)) % 2; });
  std::vector<Polyhedron::Vertex_handle> features = {Reeb_skeleton::IO::vertices_in_file_order(p)[3]};
  const std::string path = (tmp.dir / "parts.ply").string();
  Reeb_skeleton::IO::write_ply_with_vertex_parts(path, p, vertex_part, features);
  {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    CHECK_THAT(text, Catch::Matchers::Contains("property uchar red"));
    CHECK_THAT(text, Catch::Matchers::Contains("\n0 0 1 255 0 0\n")); // vertex 3, highlighted
    const Rgb c0 = part_color(0);
    CHECK(text.find("\n0 0 0 " + std::to_string(c0.r) + " " + std::to_string(c0.g) + " " + std::to_string(c0.b) +
                    "\n") != std::string::npos);
  }
  // It reads back as the same mesh.
  Surface_mesh back;
  Reeb_skeleton::IO::read_mesh(path, back);
  require_tetrahedron_in_file_order(back);

  auto face_part = boost::make_function_property_map<Polyhedron::Facet_handle>(
    [](Polyhedron::Facet_handle f) { return f->id(); });
  std::ostringstream os;
  Reeb_skeleton::IO::write_ply_with_face_parts(os, p, face_part);
  CHECK(os.str().find("element face 4\nproperty list uchar int vertex_indices\nproperty uchar red") !=
        std::string::npos);
}

TEST_CASE("write_polylines writes CGAL's polyline format", "[io][polylines]")
{
  const std::vector<std::vector<Point> > lines = {{Point(0, 0, 0), Point(1, 0.5, -2)}, {Point(0.1, 0.2, 0.3)}};
  std::ostringstream os;
  Reeb_skeleton::IO::write_polylines(os, lines);
  CHECK(os.str() == "2 0 0 0 1 0.5 -2\n1 0.1 0.2 0.3\n");

  Reeb_skeleton::Skeleton<Surface_mesh> skeleton;
  const auto a = add_vertex(skeleton), b = add_vertex(skeleton), c = add_vertex(skeleton);
  skeleton[a].point = Point(0, 0, 0);
  skeleton[b].point = Point(1, 0, 0);
  skeleton[c].point = Point(2, 0, 0);
  const auto e = add_edge(a, b, skeleton).first;
  skeleton[e].polyline = {Point(0, 0, 0), Point(0.5, 1, 0), Point(1, 0, 0)};
  add_edge(b, c, skeleton);
  std::ostringstream ss;
  Reeb_skeleton::IO::write_skeleton_polylines(ss, skeleton);
  CHECK(ss.str() == "3 0 0 0 0.5 1 0 1 0 0\n2 1 0 0 2 0 0\n");
}

// ---------------------------------------------------------------------------
// Real files of the shared collection (skipped when it is absent)

TEMPLATE_TEST_CASE("read_mesh on files of the shared collection", "[io][shared]", Surface_mesh, Polyhedron)
{
  REQUIRE_SHARED_DATA();
  {
    std::string msg;
    CHECK(problem_of<TestType>(shared("articulated/teapot_newell.off"), &msg) == Input_problem::non_manifold_vertex);
    // The message counts the vertices with several fans, as a brute force over the file's faces finds them.
    const std::size_t pinched = vertices_with_several_fans(shared("articulated/teapot_newell.off"));
    REQUIRE(pinched >= 2);
    CHECK_THAT(msg, Catch::Matchers::Contains("(and " + std::to_string(pinched - 1) + " more non-manifold vertices)"));
  }
  CHECK(problem_of<TestType>(shared("articulated/stanford_bunny_original.off")) == Input_problem::isolated_vertex);
  {
    TestType tm;
    Reeb_skeleton::IO::read_mesh(shared("articulated/cup_handle.off"), tm);
    // The counts and vertex 0 as the file's header and first line give them.
    std::ifstream in(shared("articulated/cup_handle.off"));
    std::string header;
    std::size_t nv, nf, ne;
    double x, y, z;
    in >> header >> nv >> nf >> ne >> x >> y >> z;
    CHECK(num_vertices(tm) == nv);
    CHECK(num_faces(tm) == nf);
    CHECK(CGAL::is_closed(tm));
    Reeb_skeleton::check_input(tm);
    CHECK(Reeb_skeleton::number_of_components(tm) == 1);
    CHECK(points_in_order(tm)[0] == Point(x, y, z));
    // Euler characteristic of a genus-2 surface.
    CHECK(long(num_vertices(tm)) - long(num_edges(tm)) + long(num_faces(tm)) == -2);
  }
  {
    TestType tm;
    Reeb_skeleton::IO::read_mesh(shared("segmentation/off/1.off"), tm);
    const std::vector<std::size_t> seg =
      Reeb_skeleton::IO::read_segmentation(shared("segmentation/seg/1/1_0.seg"), std::size_t(num_faces(tm)));
    // The ids as a plain stream read of the file gives them, one per face of the mesh.
    std::ifstream ids(shared("segmentation/seg/1/1_0.seg"));
    std::vector<std::size_t> plain;
    for(std::size_t id; ids >> id;) plain.push_back(id);
    CHECK(plain.size() == num_faces(tm));
    CHECK(seg == plain);
  }
}

TEST_CASE("read_mesh reads the binary PLY with triangle strips of the collection", "[io][shared]")
{
  REQUIRE_SHARED_DATA();
  Surface_mesh sm;
  Reeb_skeleton::IO::read_mesh(shared("large/igea.ply"), sm);
  // The header gives the vertex count; the strips give no face count, but a
  // closed triangulated sphere has exactly 2 V - 4 faces (V - E + F = 2, 2 E = 3 F).
  std::ifstream in(shared("large/igea.ply"), std::ios::binary);
  std::size_t header_vertices = 0;
  for(std::string line; std::getline(in, line) && line != "end_header";)
    if(line.rfind("element vertex ", 0) == 0) header_vertices = std::stoul(line.substr(15));
  CHECK(num_vertices(sm) == header_vertices);
  CHECK(CGAL::is_closed(sm));
  CHECK(Reeb_skeleton::number_of_components(sm) == 1);
  CHECK(num_faces(sm) == 2 * num_vertices(sm) - 4);
}

TEST_CASE("a binary OFF header with counts near 2^31 is rejected before CGAL's header reader overflows",
          "[io][read][off]")
{
  // The fuzzer's input (fuzz/seeds/off/binary_header_overflow.off): 3145732
  // vertices and 1330005514 faces announced in a 31-byte file.  CGAL 5.5
  // computes int(2.1 * (nv + nf)) from them (undefined behaviour).
  Temp_dir tmp;
  const std::string bytes("OFF BINARY\n\0" "0\0\4OFF\n4 4 0\n\0\0\0\4\0\0", 31);
  std::string msg;
  CHECK(problem_of<Surface_mesh>(tmp.write("overflow.off", bytes), &msg) == Input_problem::unreadable_file);
  CHECK_THAT(msg, Catch::Matchers::Contains("announces 3145732 vertices, more than the file can hold"));
}

TEST_CASE("a binary OFF header with an edge count near 2^31 is rejected before CGAL doubles it", "[io][read][off]")
{
  // The fuzzer's input (fuzz/seeds/off/binary_edge_count_overflow.off): 4
  // vertices, 4 faces and 1381566976 edges (CGAL 5.5 computes 2 * ne in int;
  // binary_edge_count_boundary.off: 2^30, the first count that overflows).
  Temp_dir tmp;
  std::string bytes("OFF BINARY\n\0\0\0\4\0\0\0\4RY\n\0", 23);
  bytes += std::string(31, '\0');
  std::string msg;
  CHECK(problem_of<Surface_mesh>(tmp.write("edges.off", bytes), &msg) == Input_problem::unreadable_file);
  CHECK_THAT(msg, Catch::Matchers::Contains("edge count 1381566976 is out of range"));
  std::string boundary("OFF BINARY\n\0\0\0\4\0\0\0\4\x40\0\0\0", 23);
  boundary += std::string(31, '\0');
  CHECK(problem_of<Surface_mesh>(tmp.write("edges_boundary.off", boundary), &msg) == Input_problem::unreadable_file);
  CHECK_THAT(msg, Catch::Matchers::Contains("edge count 1073741824 is out of range"));
}

TEST_CASE("a binary OFF header is read as CGAL reads it, whatever ends its keyword", "[io][read][off]")
{
  // The fuzzer's input (fuzz/seeds/off/binary_keyword_terminator.off): to
  // CGAL 5.5, "COFF;BINARY" is a binary header (one character of any kind
  // ends the keyword), so its counts must be checked as well.  The check
  // expected blanks after the keyword, and CGAL overflowed on these counts.
  Temp_dir tmp;
  std::string msg;
  const std::string bytes(
    "\x43\x4f\x46\x46\x3b\x42\x49\x4e\x41\x52\x59\xff\xff\xff\x33\x00"
    "\x00\x00\x04\x00\x00\x00\x05\x00\x4f\x46\x46\x20\x42\x49\x4e\x41"
    "\x52\x59\x0a\x00\x4f\xb4\x46\x46\x0a\x33\x30\x20\x00\x00\x04\x00"
    "\x00\x00\x04\x00\x00\x00\x04\x00\x00\x00\x05\x00\x4f\x46\x46\x20"
    "\x42\x49\x4e\x41\x52\x59\x0a\x00\x00\xb4\x04\x00\x00\x00\x30\x04"
    "\x00\x0a",
    82);
  CHECK(problem_of<Surface_mesh>(tmp.write("terminator.off", bytes), &msg) == Input_problem::unreadable_file);
  CHECK_THAT(msg, Catch::Matchers::Contains("the binary header announces 5223494 vertices"));
  // SKEL has no edge count; a header that ends before its counts.
  std::string skel("SKEL BINARY\n\x7f\0\0\0\x7f\0\0\0", 20);
  CHECK(problem_of<Surface_mesh>(tmp.write("skel.off", skel), &msg) == Input_problem::unreadable_file);
  CHECK_THAT(msg, Catch::Matchers::Contains("announces 2130706432 vertices"));
  CHECK(problem_of<Surface_mesh>(tmp.write("short.off", std::string("OFF BINARY\n\0\0\0\4\0", 16)), &msg) ==
        Input_problem::unreadable_file);
  CHECK_THAT(msg, Catch::Matchers::Contains("ends before its vertex and face counts"));
}

} // namespace test_io
