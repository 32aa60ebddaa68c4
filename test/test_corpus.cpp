// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The corpus of unusual inputs and option values that were once answered
// wrongly (issue 9), each run through the program as a user would, each with
// its exact outcome: accepted with the right counts, or rejected with exit
// code 1 (bad input, failed write) or 2 (bad command line) and one line on
// stderr naming the problem.  Meshes are written here as text, so this TU
// needs no CGAL header.

#include "shared_data.h"
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli_run.h"

#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

// Its own namespace: the test files share translation units (test/CMakeLists.txt).
namespace test_corpus {

namespace {

using namespace Reeb_skeleton::testing;
using nlohmann::json;

const std::string tet_vertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
const std::string tet_faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
const std::string tet = "OFF\n4 4 0\n" + tet_vertices + tet_faces;
const std::string triangle = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

std::string icosahedron()
{
  const double t = (1. + std::sqrt(5.)) / 2.;
  const double v[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  const int f[20][3] = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                        {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                        {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  std::string s = "OFF\n12 20 0\n";
  char buf[96];
  for(const auto& p : v) {
    std::snprintf(buf, sizeof(buf), "%.17g %.17g %.17g\n", p[0], p[1], p[2]);
    s += buf;
  }
  for(const auto& t3 : f) s += "3 " + std::to_string(t3[0]) + " " + std::to_string(t3[1]) + " " + std::to_string(t3[2]) + "\n";
  return s;
}

/// An n x n grid of unit squares, two triangles each, without the squares
/// (i, j) with i % 2 == 1 and j % 2 == 1: ((n - 1) / 2)^2 small holes.
std::string grid_with_holes(int n)
{
  std::string s;
  std::size_t faces = 0;
  std::string f;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      if(i % 2 == 1 && j % 2 == 1) continue;
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      f += "3 " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(d) + "\n";
      f += "3 " + std::to_string(a) + " " + std::to_string(d) + " " + std::to_string(c) + "\n";
      faces += 2;
    }
  s = "OFF\n" + std::to_string((n + 1) * (n + 1)) + " " + std::to_string(faces) + " 0\n";
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) s += std::to_string(i) + " " + std::to_string(j) + " 0\n";
  return s + f;
}

template <class T>
void put_big_endian(std::string& s, T x)
{
  char b[sizeof(T)];
  std::memcpy(b, &x, sizeof(T));
  for(std::size_t i = sizeof(T); i-- > 0;) s += b[i];
}

/// The tetrahedron as binary OFF, laid out as CGAL's writer does.
std::string binary_off_tet()
{
  std::string s = "OFF BINARY\n";
  for(std::int32_t n : {4, 4, 0}) put_big_endian(s, n);
  const float p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for(const auto& q : p)
    for(float x : q) put_big_endian(s, x);
  const std::int32_t f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for(const auto& t : f) {
    put_big_endian(s, std::int32_t(3));
    for(std::int32_t i : t) put_big_endian(s, i);
    put_big_endian(s, std::int32_t(0)); // colour count
  }
  return s;
}

std::string binary_stl_tet(std::uint32_t header_count)
{
  std::string s(80, ' ');
  s.append(reinterpret_cast<const char*>(&header_count), 4);
  const float p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for(const auto& t : f) {
    const float zero[3] = {0, 0, 0};
    s.append(reinterpret_cast<const char*>(zero), 12);
    for(int k : t) s.append(reinterpret_cast<const char*>(p[k]), 12);
    s.append(2, '\0');
  }
  return s;
}

json read_json(const std::string& path) { return json::parse(slurp(path)); }

/// Runs the program on `mesh_content` written as `name` and returns its JSON "input".
json accepted(const std::string& name, const std::string& mesh_content, const std::string& options = "")
{
  const std::string mesh = write_temp_file(name, mesh_content), out = cli_temp_dir() + "/accepted.json";
  std::remove(out.c_str());
  const Cli_run r = run_cli(quoted(mesh) + " --quiet --json " + quoted(out) + " " + options);
  INFO(name << ": " << r.err);
  REQUIRE(r.code == 0);
  return read_json(out);
}

/// Runs the program on `mesh_content` and checks a rejection with `code` and one line holding `reason`.
void rejected(const std::string& name, const std::string& mesh_content, int code, const std::string& reason,
              const std::string& options = "")
{
  const std::string mesh = write_temp_file(name, mesh_content);
  const Cli_run r = run_cli(quoted(mesh) + " --quiet " + options);
  INFO(name << " " << options << ": " << r.err);
  CHECK(r.code == code);
  CHECK(count_lines(r.err) == 1);
  CHECK(r.err.find(reason) != std::string::npos);
}

/// The command line must be refused before the mesh is read: the mesh does not exist.
void refused(const std::string& options, const std::string& reason)
{
  const Cli_run r = run_cli(quoted(cli_temp_dir() + "/no_such_mesh.off") + " " + options);
  INFO(options << ": " << r.err);
  CHECK(r.code == 2);
  CHECK(count_lines(r.err) == 1);
  CHECK(r.err.find(reason) != std::string::npos);
}

} // namespace

TEST_CASE("corpus: what follows the faces of an OFF file", "[corpus][off]")
{
  // Once: the fast parser failed at its end-of-file check, and CGAL's reader
  // appended a second copy of the faces (3 vertices, 2 faces, 0 boundary loops).
  for(const std::string& tail : {std::string("end\n"), std::string("% comment\n"), std::string("\x1a"),
                                 std::string("\n\n# the end\n")}) {
    const json j = accepted("triangle.off", triangle + tail)["input"];
    CHECK(j["vertices"] == 3);
    CHECK(j["faces"] == 1);
    CHECK(j["boundary_loops"] == 1);
  }
  const json sphere = accepted("icosahedron.off", icosahedron() + "end\n");
  CHECK(sphere["input"]["faces"] == 20);
  CHECK(sphere["input"]["genus"] == 0);
  CHECK(sphere["cycles"]["count"] == 0);
  // One face line more than the header says: rejected with its line (was: an edge "shared by 4 faces").
  rejected("extra_face.off", triangle + "3 0 2 1\n", 1, "content after the 1 faces the header announces: '3 0 2 1'");
  rejected("extra_face_sphere.off", icosahedron() + "3 0 1 2\n", 1, "(line 35)");
}

TEST_CASE("corpus: binary OFF, byte order marks, binary STL counts", "[corpus][formats]")
{
  const json b = accepted("binary.off", binary_off_tet());
  CHECK(b["input"]["vertices"] == 4);
  CHECK(b["input"]["faces"] == 4);
  CHECK(b["input"]["genus"] == 0);
  const std::string bom = "\xEF\xBB\xBF";
  CHECK(accepted("bom.off", bom + tet)["input"]["faces"] == 4);
  CHECK(accepted("bom.obj", bom + "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n")["input"]["faces"] == 4);
  CHECK(accepted("bom.ply", bom + "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                                  "property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
                                  "end_header\n" + tet_vertices + tet_faces)["input"]["faces"] == 4);
  CHECK(accepted("bom.stl", bom + "solid t\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\n"
                                  "endloop\nendfacet\nendsolid t\n")["input"]["faces"] == 1);
  // A binary STL whose header count is below the facets present: all read, one warning line.
  const std::string stl = write_temp_file("short_count.stl", binary_stl_tet(3));
  const Cli_run r = run_cli(quoted(stl) + " --quiet --json " + quoted(cli_temp_dir() + "/stl.json"));
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(count_lines(r.err) == 1);
  CHECK(r.err.find("warning: ") != std::string::npos);
  CHECK(r.err.find("announces 3 facets but the file holds 4") != std::string::npos);
  CHECK(read_json(cli_temp_dir() + "/stl.json")["input"]["faces"] == 4);
  rejected("long_count.stl", binary_stl_tet(5), 1, "announces 5 facets but the file has room for 4");
}

TEST_CASE("corpus: the classic bad inputs, one line each", "[corpus][errors]")
{
  rejected("empty.off", "", 1, "unreadable file");
  rejected("no_faces.off", "OFF\n0 0 0\n", 1, "empty mesh");
  rejected("garbage.off", "this is not a mesh\n", 1, "expected an OFF header");
  rejected("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n", 1, "non-triangle face");
  rejected("nan.off", "OFF\n4 4 0\n0 0 0\n1 0 0\nnan 1 0\n0 0 1\n" + tet_faces, 1, "non-finite coordinate");
  rejected("overflow.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n1e999 1 0\n0 0 1\n" + tet_faces, 1, "vertex 2 has a non-finite");
  rejected("degenerate.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n2 0 0\n0 0 1\n" + tet_faces, 1, "degenerate face");
  rejected("isolated.off", "OFF\n5 4 0\n" + tet_vertices + "5 5 5\n" + tet_faces, 1, "isolated vertex");
  rejected("truncated.off", tet.substr(0, tet.size() - 9), 1, "ends after 3 of 4 faces");
  rejected("out_of_range.off", "OFF\n4 2 0\n" + tet_vertices + "3 0 2 1\n3 0 1 4\n", 1, "face 1 refers to vertex 4");
  rejected("negative_count.off", "OFF\n4 1 0\n" + tet_vertices + "-1 0 1 2\n", 1, "is not a vertex count");
  rejected("huge_count.off", "OFF\n100000000 4 0\n0 0 0\n", 1, "announces 100000000 vertices");
  rejected("fin.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n", 1,
           "non-manifold edge");
  rejected("bowtie.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n", 1,
           "non-manifold vertex");
  rejected("moebius.off", "OFF\n5 5 0\n1 0 0\n0.3 0.95 0.2\n-0.8 0.6 -0.2\n-0.8 -0.6 0.2\n0.3 -0.95 -0.2\n"
                          "3 0 1 2\n3 1 2 3\n3 2 3 4\n3 3 4 0\n3 4 0 1\n", 1, "non-orientable");
  rejected("tet.xyz", tet, 1, "unsupported file extension");
  const Cli_run missing = run_cli(quoted(cli_temp_dir() + "/missing.off"));
  CHECK(missing.code == 1);
  CHECK(count_lines(missing.err) == 1);
  CHECK(missing.err.find("no such file") != std::string::npos);
}

TEST_CASE("corpus: boundary nodes of small holes have a point and finite values", "[corpus][holes]")
{
  // A 60 x 60 grid with 841 holes: every hole once gave a node at (0, 0, 0)
  // with "value": [null, null].
  const std::string grid = grid_with_holes(59); // 29^2 = 841 holes
  for(const std::string& options : {std::string(""), std::string("--no-refine"), std::string("--graph rings")}) {
    INFO(options);
    const json j = accepted("grid_holes.off", grid, options);
    CHECK(j["input"]["boundary_loops"] == 842);
    CHECK(j.dump().find("null") == std::string::npos);
    if(options == "--graph rings") continue; // ring sets are drawn through their rings
    std::size_t empty_boundary = 0;
    for(const json& n : j["nodes"]) {
      if(n["vertex_count"] != 0) continue;
      CHECK(n["kind"] == "boundary");
      ++empty_boundary;
      // At a hole's centre: the hole (i, j) spans [i, i+1] x [j, j+1] with i, j odd.
      const double x = n["point"][0], y = n["point"][1], z = n["point"][2];
      CHECK(std::fabs(x - std::floor(x) - 0.5) < 1e-9);
      CHECK(std::fabs(y - std::floor(y) - 0.5) < 1e-9);
      CHECK(int(std::floor(x)) % 2 == 1);
      CHECK(int(std::floor(y)) % 2 == 1);
      CHECK(z == 0.);
      CHECK(n["value"][0] <= n["value"][1]);
    }
    CHECK(empty_boundary > 0);
  }
}

TEST_CASE("corpus: options are checked before the mesh is read", "[corpus][options]")
{
  refused("--cutoff 9223372036854775808", "--cutoff: expects an integer in [0, 1000000000], got '9223372036854775808'");
  refused("--cutoff -3", "--cutoff: expects an integer in [0, 1000000000]");
  refused("--cutoff 2.5", "--cutoff: expects an integer");
  for(const char* e : {"0", "1", "nan", "-1", "inf", "1e-400x"})
    refused(std::string("--epsilon ") + e, std::string("--epsilon: expects a number in (0, 1), got '") + e + "'");
  refused("--epsilon=2", "--epsilon: expects a number in (0, 1), got '2'");
  refused("--radii 0.1,0", "--radii: expects comma-separated numbers in (0, 1]");
  refused("--threshold 4", "--threshold: expects a number in [0, 3.14159]");
  refused("--method nope", "--method: expects "); // the list grows with the methods
  refused("--json ''", "--json: expects a file name, got ''");
  refused("--json= --quiet", "--json");
  refused("--frobnicate", "--frobnicate");
  refused("--refine --no-refine", "exclude each other");
  // --json --quiet once created a file named "--quiet".
  const Cli_run q = run_cli("'" + write_temp_file("q.off", tet) + "' --json --quiet");
  CHECK(q.code == 2);
  CHECK(q.err.find("--json: expects a file name, got '--quiet'") != std::string::npos);
  CHECK(slurp("--quiet").empty());
}

TEST_CASE("corpus: output paths are checked before any work", "[corpus][outputs]")
{
  const std::string mesh = write_temp_file("tet_out.off", tet);
  const std::string d = cli_temp_dir();
  auto check = [&](const std::string& options, const std::string& reason) {
    const Cli_run r = run_cli(quoted(mesh) + " --quiet " + options);
    INFO(options << ": " << r.err);
    CHECK(r.code == 2);
    CHECK(count_lines(r.err) == 1);
    CHECK(r.err.find(reason) != std::string::npos);
  };
  check("--json " + quoted(mesh), "--json '" + mesh + "' names the input mesh");
  check("--ply " + quoted(d + "/../" + d.substr(d.rfind('/') + 1) + "/tet_out.off"), "names the input mesh");
  check("--json " + quoted(d + "/a.json") + " --segmentation " + quoted(d + "/a.json"),
        "--segmentation and --json name the same file");
  check("--json " + quoted(d + "/no/such/folder/a.json"), "does not exist");
  check("--ply " + quoted(d), "is a folder");
  // The input is untouched.
  CHECK(slurp(mesh) == tet);
}

TEST_CASE("corpus: a failed write exits 1 with one line and leaves nothing", "[corpus][outputs]")
{
  const std::string mesh = write_temp_file("torus_like.off", icosahedron());
  for(const char* option : {"--json", "--concavity", "--segmentation", "--ply", "--polylines"}) {
    const Cli_run r = run_cli(quoted(mesh) + " --quiet " + option + " /dev/full");
    INFO(option << ": " << r.err);
    CHECK(r.code == 1);
    CHECK(count_lines(r.err) == 1);
    CHECK(r.err.find("cannot write '/dev/full'") != std::string::npos);
  }
  // /dev/null is written in place, not replaced.
  CHECK(run_cli(quoted(mesh) + " --quiet --json /dev/null").code == 0);
}

TEST_CASE("corpus: options the policies ignore are reported, once", "[corpus][options]")
{
  const std::string mesh = write_temp_file("ico.off", icosahedron());
  const Cli_run m = run_cli(quoted(mesh) + " --quiet --method mortara --epsilon 0.1");
  CHECK(m.code == 0);
  CHECK(count_lines(m.err) == 1);
  CHECK(m.err.find("note: --epsilon is ignored") != std::string::npos);
  const Cli_run t = run_cli(quoted(mesh) + " --quiet --radii 0.05 --no-refine --cutoff 5");
  CHECK(t.code == 0);
  CHECK(count_lines(t.err) == 2);
  CHECK(t.err.find("note: --radii is ignored") != std::string::npos);
  CHECK(t.err.find("note: --cutoff is ignored") != std::string::npos);
  const Cli_run quiet = run_cli(quoted(mesh) + " --quiet --epsilon 0.1");
  CHECK(quiet.code == 0);
  CHECK(quiet.err.empty());
}

TEST_CASE("corpus: above 100k vertices a late failure is still one line", "[corpus][outputs]")
{
  // Progress once turned on by itself above 100k vertices and preceded the
  // error; now it needs --progress or a terminal (stderr is a file here).
  std::string grid = "OFF\n";
  const int n = 320; // 321^2 = 103,041 vertices
  std::string v, f;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) v += std::to_string(i) + " " + std::to_string(j) + " " + std::to_string((i * j) % 7) + "\n";
  std::size_t faces = 0;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      f += "3 " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(d) + "\n3 " + std::to_string(a) +
           " " + std::to_string(d) + " " + std::to_string(c) + "\n";
      faces += 2;
    }
  grid += std::to_string((n + 1) * (n + 1)) + " " + std::to_string(faces) + " 0\n" + v + f;
  const Cli_run r = run_cli(quoted(write_temp_file("big_grid.off", grid)) + " --no-refine --json /dev/full");
  INFO(r.err);
  CHECK(r.code == 1);
  CHECK(count_lines(r.err) == 1);
  CHECK(r.err.find("cannot write '/dev/full'") != std::string::npos);
}

TEST_CASE("corpus: a file name that is not UTF-8 still gives valid JSON", "[corpus][json]")
{
  const json j = accepted("bad\xff" "name.off", tet);
  CHECK(j["input"]["file"].get<std::string>().find("\xef\xbf\xbd") != std::string::npos); // U+FFFD
}

// ---------------------------------------------------------------------------
// --repair: outputs in the input's numbering

namespace {

struct Off_soup
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::vector<std::size_t> > faces;
};

Off_soup parse_off(const std::string& text)
{
  std::istringstream is(text);
  std::string header;
  std::size_t nv = 0, nf = 0, ne = 0;
  is >> header >> nv >> nf >> ne;
  Off_soup s;
  s.points.resize(nv);
  for(auto& p : s.points) is >> p[0] >> p[1] >> p[2];
  s.faces.resize(nf);
  for(auto& f : s.faces) {
    std::size_t k = 0;
    is >> k;
    f.resize(k);
    for(auto& v : f) is >> v;
  }
  return s;
}

std::vector<std::size_t> read_seg(const std::string& path)
{
  std::vector<std::size_t> ids;
  std::istringstream is(slurp(path));
  for(std::size_t x; is >> x;) ids.push_back(x);
  return ids;
}

/// Runs --repair on `mesh` and checks that every output indexes the input:
/// one part per input vertex (-1 exactly for the vertices in no face), one
/// per input face (a part of one of its vertices), a PLY with the input's
/// vertices and faces, feature points that are vertices of faces, and equal
/// parts for points the repair merged.
void check_repair_outputs(const std::string& mesh, std::size_t expected_changes)
{
  const std::string d = cli_temp_dir();
  // Without the connected-parts clean-up a face is in the part of one of its
  // vertices (its last swept one), which checks the face numbering below;
  // the clean-up is tested on its own (test_stress, test_quality).
  const Cli_run r = run_cli(quoted(mesh) + " --quiet --repair --no-connected-parts --json " + quoted(d + "/r.json") + " --segmentation " +
                            quoted(d + "/r.seg") + " --ply " + quoted(d + "/r.ply"));
  INFO(mesh << ": " << r.err);
  REQUIRE(r.code == 0);
  CHECK(count_lines(r.err) == expected_changes);
  CHECK(r.err.find("repair: ") != std::string::npos);
  const Off_soup in = parse_off(slurp(mesh));
  const json j = read_json(d + "/r.json");
  REQUIRE(j["vertex_parts"].size() == in.points.size());
  CHECK(j["input"]["vertices"] == in.points.size());
  CHECK(j["input"]["faces"] == in.faces.size());
  CHECK(j["repair"]["changes"].size() == expected_changes);
  std::vector<char> used(in.points.size(), 0);
  for(const auto& f : in.faces)
    for(std::size_t v : f) used[v] = 1;
  for(std::size_t v = 0; v < in.points.size(); ++v) CHECK((j["vertex_parts"][v] == -1) == !used[v]);
  for(const json& fp : j["feature_points"]) CHECK(used[fp.get<std::size_t>()]);
  const std::vector<std::size_t> seg = read_seg(d + "/r.seg");
  REQUIRE(seg.size() == in.faces.size());
  for(std::size_t f = 0; f < in.faces.size(); ++f) {
    bool of_a_vertex = false;
    for(std::size_t v : in.faces[f]) of_a_vertex = of_a_vertex || j["vertex_parts"][v] == seg[f];
    CHECK(of_a_vertex);
  }
  // Points at the same place (merged by the repair) are in the same part.
  std::map<std::array<double, 3>, long long> part_at;
  for(std::size_t v = 0; v < in.points.size(); ++v) {
    if(!used[v]) continue;
    const long long p = j["vertex_parts"][v];
    const auto it = part_at.emplace(in.points[v], p).first;
    CHECK(it->second == p);
  }
  // The changes reported, counted here from the input: copies of a point,
  // and points none of whose copies is in a face.
  std::map<std::array<double, 3>, bool> position_used;
  for(std::size_t v = 0; v < in.points.size(); ++v) position_used[in.points[v]] |= bool(used[v]);
  const std::size_t merged = in.points.size() - position_used.size();
  std::size_t isolated = 0;
  for(const auto& p : position_used) isolated += !p.second;
  if(merged > 0) CHECK(r.err.find("merged " + std::to_string(merged) + " duplicate points") != std::string::npos);
  if(isolated > 0) CHECK(r.err.find("removed " + std::to_string(isolated) + " isolated vertices") != std::string::npos);
  CHECK((merged > 0) + (isolated > 0) <= expected_changes);
  const std::string ply = slurp(d + "/r.ply");
  CHECK(ply.find("element vertex " + std::to_string(in.points.size()) + "\n") != std::string::npos);
  CHECK(ply.find("element face " + std::to_string(in.faces.size()) + "\n") != std::string::npos);
}

} // namespace

TEST_CASE("corpus: --repair, and the rejection that says it would fix the file", "[corpus][repair]")
{
  // A tetrahedron with an isolated vertex (0), a copy of a point (5 = 1) and
  // a second tetrahedron touching the first at a vertex (a bow-tie).
  const std::string soup = "OFF\n9 8 0\n9 9 9\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 0\n-1 0 0\n0 -1 0\n0 0 -1\n"
                           "3 1 3 2\n3 5 2 4\n3 1 4 3\n3 2 3 4\n3 1 6 7\n3 1 7 8\n3 1 8 6\n3 6 8 7\n";
  const std::string mesh = write_temp_file("soup.off", soup);
  const Cli_run plain = run_cli(quoted(mesh) + " --quiet");
  CHECK(plain.code == 1);
  CHECK(count_lines(plain.err) == 1);
  CHECK(plain.err.find("(--repair would fix it)") != std::string::npos);
  check_repair_outputs(mesh, 3); // merged, isolated, duplicated
  // A problem the repair cannot fix is not promised a fix.
  const Cli_run nan = run_cli(quoted(write_temp_file("nan_soup.off", "OFF\n4 4 0\n0 0 0\n1 0 0\nnan 1 0\n0 0 1\n" + tet_faces)));
  CHECK(nan.code == 1);
  CHECK(nan.err.find("--repair") == std::string::npos);
  // A valid mesh: --repair changes nothing and says nothing.
  const Cli_run valid = run_cli(quoted(write_temp_file("valid.off", tet)) + " --quiet --repair");
  CHECK(valid.code == 0);
  CHECK(valid.err.empty());
}

TEST_CASE("corpus: --repair on the original Stanford bunny and the Newell teapot", "[corpus][repair][shared]")
{
  const std::string dir = std::string(REEB_SKELETON_SHARED_DIR) + "/articulated/";
  REQUIRE_SHARED_DATA();
  for(const char* name : {"stanford_bunny_original.off", "teapot_newell.off"}) {
    const Cli_run plain = run_cli(quoted(dir + name) + " --quiet");
    INFO(name << ": " << plain.err);
    CHECK(plain.code == 1);
    CHECK(plain.err.find("(--repair would fix it)") != std::string::npos);
  }
  check_repair_outputs(dir + "stanford_bunny_original.off", 1); // 1113 isolated vertices
  check_repair_outputs(dir + "teapot_newell.off", 2);            // 403 duplicate points, 1 non-manifold vertex
}

} // namespace test_corpus
