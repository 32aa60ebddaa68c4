// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The command-line program, run as a user would: identical output for both
// mesh types, its files, and a one-line error with a non-zero exit code on
// bad input.  (No CGAL header here: this TU compiles in seconds.)

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli_run.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

// Its own namespace: the test files share translation units (test/CMakeLists.txt).
namespace test_cli {

namespace {

using namespace Reeb_skeleton::testing;
typedef Cli_run Run;
inline Run run(const std::string& args) { return run_cli(args); }
inline std::string temp_dir() { return cli_temp_dir(); }
inline std::string write_file(const std::string& name, const std::string& content) { return write_temp_file(name, content); }

// The JSON without its "timings" object (the last member).
std::string without_timings(const std::string& json)
{
  const std::size_t t = json.find("\"timings\"");
  REQUIRE(t != std::string::npos);
  return json.substr(0, t);
}

const std::string cat = std::string(REEB_SKELETON_DATA_DIR) + "/cat.off";
const std::string torus = std::string(REEB_SKELETON_DATA_DIR) + "/torus.off";

// Parts (labels of a .seg file, one per face of the text OFF file `off`)
// made of more than one edge-connected set of faces.  Counted here, on the
// files, not by the code under test.
std::size_t split_parts(const std::string& off, const std::string& seg)
{
  std::istringstream in(slurp(off));
  std::string magic;
  std::size_t nv = 0, nf = 0, ne = 0;
  in >> magic >> nv >> nf >> ne;
  double x;
  for(std::size_t i = 0; i < 3 * nv; ++i) in >> x;
  std::vector<std::vector<std::size_t> > faces(nf);
  for(auto& f : faces) {
    std::size_t k = 0;
    in >> k;
    f.resize(k);
    for(auto& v : f) in >> v;
  }
  std::istringstream ls(slurp(seg));
  std::vector<long> label(nf);
  for(long& l : label) ls >> l;
  std::vector<std::size_t> parent(nf);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t a) {
    while(parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> edge_face;
  for(std::size_t f = 0; f < nf; ++f)
    for(std::size_t i = 0; i < faces[f].size(); ++i) {
      const std::size_t a = faces[f][i], b = faces[f][(i + 1) % faces[f].size()];
      const auto e = std::make_pair(std::min(a, b), std::max(a, b));
      const auto it = edge_face.find(e);
      if(it == edge_face.end()) edge_face.emplace(e, f);
      else if(label[it->second] == label[f]) parent[find(it->second)] = find(f);
    }
  std::map<long, std::set<std::size_t> > pieces;
  for(std::size_t f = 0; f < nf; ++f) pieces[label[f]].insert(find(f));
  std::size_t split = 0;
  for(const auto& p : pieces) split += p.second.size() > 1;
  return split;
}

} // namespace

TEST_CASE("cli: both mesh types give the same JSON apart from timings", "[cli]")
{
  for(const std::string& mesh : {torus, cat}) {
    const std::string a = temp_dir() + "/a.json", b = temp_dir() + "/b.json";
    const Run sm = run("'" + mesh + "' --quiet --json '" + a + "' --mesh-type surface_mesh");
    const Run ph = run("'" + mesh + "' --quiet --json '" + b + "' --mesh-type polyhedron");
    INFO(sm.err << ph.err);
    REQUIRE(sm.code == 0);
    REQUIRE(ph.code == 0);
    const std::string ja = slurp(a), jb = slurp(b);
    CHECK(ja.find("\"feature_points\"") != std::string::npos);
    CHECK(ja.find("\"constrictions\"") != std::string::npos);
    CHECK(without_timings(ja) == without_timings(jb));
  }
}

TEST_CASE("cli: output files", "[cli]")
{
  const std::string d = temp_dir();
  const Run r = run("'" + torus + "' --json " + d + "/t.json --segmentation " + d + "/t.seg --ply " + d +
                    "/t.ply --polylines " + d + "/t.txt --concavity " + d + "/t.svg");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("1 cycle(s)") != std::string::npos); // the torus has genus 1
  CHECK(count_lines(slurp(d + "/t.seg")) == 4608);       // one part per face
  CHECK(slurp(d + "/t.ply").rfind("ply\n", 0) == 0);
  CHECK(slurp(d + "/t.svg").find("<svg") != std::string::npos);
  CHECK(!slurp(d + "/t.txt").empty());
  const nlohmann::json j = nlohmann::json::parse(slurp(d + "/t.json"));
  CHECK(j["cycles"]["count"] == 1);
  CHECK(j["vertex_parts"].size() == 2304);
}

TEST_CASE("cli: bad input gives a one-line reason and exit code 1", "[cli]")
{
  const std::string tetra = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  struct Case { std::string name, content, reason; };
  const Case cases[] = {
    {"empty.off", "OFF\n0 0 0\n", "empty mesh"},
    {"quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n", "non-triangle face"},
    {"nan.off", "OFF\n4 4 0\n0 0 0\n1 0 0\nnan 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n", "non-finite coordinate"},
    {"degenerate.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n2 0 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n", "degenerate face"},
    {"isolated.off", "OFF\n5 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 5 5\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n", "isolated vertex"},
    {"garbage.off", "this is not a mesh\n", "unreadable file"},
  };
  for(const Case& c : cases) {
    const Run r = run("'" + write_file(c.name, c.content) + "'");
    INFO(c.name << ": " << r.err);
    CHECK(r.code == 1);
    CHECK(r.err.find(c.reason) != std::string::npos);
    CHECK(count_lines(r.err) == 1);
  }
  const Run missing = run("'" + temp_dir() + "/does_not_exist.off'");
  CHECK(missing.code == 1);
  CHECK(count_lines(missing.err) == 1);
  // A valid mesh still runs.
  CHECK(run("'" + write_file("tetra.off", tetra) + "' --quiet").code == 0);
}

TEST_CASE("cli: bad command lines exit with code 2", "[cli]")
{
  CHECK(run("").code == 2);
  CHECK(run("'" + torus + "' --distance nowhere").code == 2);
  CHECK(run("'" + torus + "' --epsilon").code == 2);
  CHECK(run("'" + torus + "' --cutoff -3").code == 2);
  CHECK(run("'" + torus + "' --frobnicate").code == 2);
  const Run help = run("--help");
  CHECK(help.code == 0);
  CHECK(help.out.find("Usage: reeb_skeleton") != std::string::npos);
  // An out-of-range parameter is a bad command line, named with its range.
  const Run eps = run("'" + torus + "' --epsilon 1.5");
  CHECK(eps.code == 2);
  CHECK(eps.err.find("--epsilon: expects a number in (0, 1), got '1.5'") != std::string::npos);
}

TEST_CASE("cli: methods and policies by name", "[cli]")
{
  const std::string d = temp_dir();
  // Mortara's method with its defaults, then with Tierny's contours.
  const Run m = run("'" + cat + "' --method mortara --json " + d + "/m.json");
  INFO(m.err);
  REQUIRE(m.code == 0);
  CHECK(m.out.find("method mortara: features tailor, distance ring, graph rings") != std::string::npos);
  const nlohmann::json jm = nlohmann::json::parse(slurp(d + "/m.json"));
  CHECK(jm["parameters"]["graph"] == "rings");
  bool terminal = false;
  for(const auto& n : jm["nodes"]) terminal = terminal || n["kind"] == "terminal";
  CHECK(terminal);
  const Run mc = run("'" + torus + "' --method mortara --graph contours --radii 0.02,0.04 --threshold 2.2");
  CHECK(mc.code == 0);
  CHECK(mc.out.find("graph contours") != std::string::npos);
  CHECK(mc.out.find("1 cycle(s)") != std::string::npos);
  // Tierny's method from Tailor feature points, expanded as rings.
  const Run t = run("'" + torus + "' --features tailor --graph rings --no-refine");
  CHECK(t.code == 0);
  CHECK(t.out.find("method tierny: features tailor, distance dijkstra, graph rings") != std::string::npos);
  CHECK(t.out.find("1 cycle(s)") != std::string::npos);
  CHECK(run("'" + torus + "' --graph trees").code == 2);
  CHECK(run("'" + torus + "' --method mortara --radii 0.1,x").code == 2);
  CHECK(run("'" + torus + "' --method mortara --radii 0,0.1").code == 2);
  CHECK(run("'" + torus + "' --method mortara --threshold inf").code == 2);
}

TEST_CASE("cli: the paper's literal rules and the new defaults by name", "[cli][quality]")
{
  const std::string d = temp_dir();
  // The defaults are the rules of issue 10, and the JSON says so.
  const Run def = run("'" + cat + "' --quiet --json " + d + "/q.json --segmentation " + d + "/q.seg");
  INFO(def.err);
  REQUIRE(def.code == 0);
  const nlohmann::json j = nlohmann::json::parse(slurp(d + "/q.json"));
  CHECK(j["parameters"]["extrema"] == "persistent");
  CHECK(j["parameters"]["constriction_rule"] == "narrowing");
  CHECK(j["parameters"]["region_rule"] == "discs");
  CHECK(j["parameters"]["connected_parts"] == true);
  // Every part the program writes is one edge-connected set of faces.
  CHECK(split_parts(cat, d + "/q.seg") == 0);

  // The paper's rules, each by its option.
  const Run lit = run("'" + cat + "' --quiet --json " + d + "/l.json --extrema literal --constriction-rule concavity "
                      "--no-connected-parts");
  INFO(lit.err);
  REQUIRE(lit.code == 0);
  CHECK(lit.err.empty());
  const nlohmann::json jl = nlohmann::json::parse(slurp(d + "/l.json"));
  CHECK(jl["parameters"]["extrema"] == "literal");
  CHECK(jl["parameters"]["constriction_rule"] == "concavity");
  CHECK(jl["parameters"]["connected_parts"] == false);
  // Persistent extrema are a subset of the 1-ring extrema the literal rule starts from.
  CHECK(jl["feature_points"].size() >= j["feature_points"].size());

  // Tailor regions: the rule decides the default radii.
  const Run comp = run("'" + cat + "' --quiet --method mortara --region-rule components --json " + d + "/c.json");
  INFO(comp.err);
  REQUIRE(comp.code == 0);
  const nlohmann::json jc = nlohmann::json::parse(slurp(d + "/c.json"));
  CHECK(jc["parameters"]["region_rule"] == "components");
  CHECK(jc["parameters"]["radii"] == nlohmann::json({0.01, 0.02, 0.04}));
  const Run discs = run("'" + cat + "' --quiet --method mortara --json " + d + "/r.json");
  REQUIRE(discs.code == 0);
  CHECK(nlohmann::json::parse(slurp(d + "/r.json"))["parameters"]["radii"] == nlohmann::json({0.06, 0.12, 0.18}));

  // Options the composition does not use are noted, contradictions and unknown rules are usage errors.
  const Run ignored = run("'" + torus + "' --quiet --method mortara --extrema literal --constriction-rule concavity");
  CHECK(ignored.code == 0);
  CHECK(ignored.err.find("--extrema is ignored") != std::string::npos);
  CHECK(ignored.err.find("--constriction-rule is ignored") != std::string::npos);
  CHECK(run("'" + torus + "' --quiet --region-rule components").err.find("--region-rule is ignored") !=
        std::string::npos);
  CHECK(run("'" + torus + "' --connected-parts --no-connected-parts").code == 2);
  CHECK(run("'" + torus + "' --extrema some").code == 2);
  CHECK(run("'" + torus + "' --constriction-rule deepest").code == 2);
  CHECK(run("'" + torus + "' --region-rule caps").code == 2);
}

namespace {

// An OFF file's faces; empty when it does not parse as a triangle mesh.
std::vector<std::array<std::size_t, 3> > read_off_triangles(const std::string& text, std::size_t& vertices)
{
  std::istringstream is(text);
  std::string magic;
  std::size_t nf = 0, ne = 0;
  std::vector<std::array<std::size_t, 3> > faces;
  if(!(is >> magic >> vertices >> nf >> ne) || magic != "OFF") return faces;
  for(std::size_t i = 0; i < vertices; ++i) {
    double x, y, z;
    if(!(is >> x >> y >> z)) return {};
  }
  for(std::size_t i = 0; i < nf; ++i) {
    std::size_t k = 0;
    std::array<std::size_t, 3> f{};
    if(!(is >> k >> f[0] >> f[1] >> f[2]) || k != 3) return {};
    faces.push_back(f);
  }
  return faces;
}

// Closed and manifold: every directed edge once with its opposite once, and
// every vertex's link one cycle; returns V - E + F, or a huge value if not.
long closed_manifold_euler(const std::vector<std::array<std::size_t, 3> >& faces, std::size_t vertices)
{
  const long bad = 1L << 40;
  std::map<std::pair<std::size_t, std::size_t>, int> directed;
  std::vector<std::map<std::size_t, std::size_t> > link(vertices); // around v: next of u
  for(const auto& f : faces)
    for(int i = 0; i < 3; ++i) {
      const std::size_t a = f[i], b = f[(i + 1) % 3], c = f[(i + 2) % 3];
      if(a >= vertices || ++directed[{a, b}] > 1) return bad;
      if(!link[a].emplace(b, c).second) return bad;
    }
  for(const auto& e : directed)
    if(!directed.count({e.first.second, e.first.first})) return bad;
  for(const auto& l : link) {
    if(l.empty()) return bad;
    std::size_t steps = 0, u = l.begin()->first;
    do {
      auto it = l.find(u);
      if(it == l.end()) return bad;
      u = it->second, ++steps;
    } while(u != l.begin()->first && steps <= l.size());
    if(steps != l.size()) return bad;
  }
  return long(vertices) - long(directed.size() / 2) + long(faces.size());
}

} // namespace

TEST_CASE("cli: --method lai writes regions, face regions, a segmentation and a closed remeshing", "[cli][lai]")
{
  const std::string d = temp_dir();
  const Run r = run("'" + cat + "' --method lai --json " + d + "/lai.json --segmentation " + d + "/lai.seg --remesh " +
                    d + "/lai_remesh.off");
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("method lai: fs weight 0.05") != std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(slurp(d + "/lai.json"));
  CHECK(j["parameters"]["method"] == "lai");
  const auto& face_regions = j["face_regions"];
  const auto& regions = j["feature_regions"];
  REQUIRE(face_regions.size() == std::size_t(j["faces"]));
  REQUIRE(!regions.empty());
  // Each region's faces carry its id, and every face with an id is in that region.
  std::size_t listed = 0, labelled = 0, prongs = 0;
  for(std::size_t i = 0; i < regions.size(); ++i) {
    const auto& region = regions[i];
    CHECK(region["id"] == i);
    const std::string kind = region["kind"];
    CHECK((kind == "ridge" || kind == "valley" || kind == "prong" || kind == "bridge" || kind == "tunnel" ||
           kind == "unknown"));
    prongs += kind == "prong";
    CHECK(region["area"].get<double>() > 0.);
    CHECK(!region["boundary_loops"].empty());
    for(const auto& f : region["faces"]) listed += face_regions[f.get<std::size_t>()] == int(i);
    CHECK(region.contains("top") == (kind == "prong"));
  }
  for(const auto& x : face_regions) labelled += x.get<int>() >= 0;
  CHECK(listed == labelled);
  CHECK(prongs >= 2u); // the cat's legs and tail stand out
  // --segmentation: face_regions + 1 per face (0: no region).
  std::istringstream seg(slurp(d + "/lai.seg"));
  std::size_t f = 0, mismatch = 0;
  for(long part; seg >> part; ++f) mismatch += f < face_regions.size() && part != face_regions[f].get<int>() + 1;
  CHECK(f == face_regions.size());
  CHECK(mismatch == 0u);
  // --remesh: a closed manifold of the cat's topology (a sphere).
  std::size_t nv = 0;
  const auto triangles = read_off_triangles(slurp(d + "/lai_remesh.off"), nv);
  REQUIRE(!triangles.empty());
  CHECK(closed_manifold_euler(triangles, nv) == 2);
}

TEST_CASE("cli: the kinematic method on a sequence, the diffusion distance, --function", "[cli][kinematic]")
{
  const std::string d = temp_dir();
  // Two identical frames: two identical frame objects, labels kept everywhere.
  const std::string args = "'" + torus + "' '" + torus + "' --method kinematic --eigenpairs 40 --progress --segmentation " +
                           d + "/k.seg --function " + d + "/k.txt --json ";
  const Run k = run(args + d + "/k.json");
  INFO(k.err);
  REQUIRE(k.code == 0);
  CHECK(k.out.find("method kinematic: features crossed, distance diffusion, graph intervals") != std::string::npos);
  CHECK(k.out.find("1 cycle(s)") != std::string::npos);
  CHECK(k.err.find("eigenpairs") != std::string::npos); // --progress reports the eigen solve
  CHECK(k.err.find("frames") != std::string::npos);     // and the frames
  const nlohmann::json j = nlohmann::json::parse(slurp(d + "/k.json"));
  CHECK(j["parameters"]["eigenpairs"] == 40);
  // The parameters are the sequence's own (kinematic_reeb_graph.h), not the other methods' defaults.
  CHECK(j["parameters"]["extrema"] == "literal");
  CHECK(j["parameters"]["extrema_crossing"] == "ball");
  CHECK(j["parameters"]["connected_parts"] == false);
  CHECK(j["parameters"]["merge_parts"] == false);
  CHECK(j["cycles"]["count"] == 1);
  REQUIRE(j["frames"].size() == 2);
  for(const auto& f : j["frames"]) {
    CHECK(f["file"] == torus);
    CHECK(f["cycles"]["count"] == 1);
    CHECK(f["vertex_parts"] == j["vertex_parts"]);
    CHECK(f["feature_points"] == j["feature_points"]);
  }
  CHECK(j["frames"][0]["nodes"] == j["frames"][1]["nodes"]);
  CHECK(count_lines(slurp(d + "/k.seg")) == 4608);  // sequence-wide label per face
  CHECK(count_lines(slurp(d + "/k.txt")) == 2304);  // mean mu per vertex
  // Two runs give the same JSON, apart from timings.
  const Run again = run(args + d + "/k2.json");
  REQUIRE(again.code == 0);
  CHECK(without_timings(slurp(d + "/k.json")) == without_timings(slurp(d + "/k2.json")));

  // A frame of another connectivity is bad input naming the frame.
  const Run mixed = run("'" + torus + "' '" + cat + "' --method kinematic --eigenpairs 20 --quiet");
  CHECK(mixed.code == 1);
  CHECK(mixed.err.find("frame 1") != std::string::npos);
  CHECK(count_lines(mixed.err) == 1);
  // Sequences are for the kinematic method; its chain is fixed.
  CHECK(run("'" + torus + "' '" + torus + "' --quiet").code == 2);
  CHECK(run("'" + torus + "' --method kinematic --distance dijkstra").code == 2);
  CHECK(run("'" + torus + "' --method kinematic --eigenpairs 1").code == 2);
  CHECK(run("'" + torus + "' --json '" + torus + "' --method kinematic").code == 2);
  // The crossed extrema's rules reach the sequence and its JSON; options it has no use for are named.
  const Run asked = run("'" + torus + "' --method kinematic --eigenpairs 20 --extrema persistent --extrema-crossing cap "
                        "--merge-parts --json " + d + "/asked.json");
  REQUIRE(asked.code == 0);
  const nlohmann::json a = nlohmann::json::parse(slurp(d + "/asked.json"));
  CHECK(a["parameters"]["extrema"] == "persistent");
  CHECK(a["parameters"]["extrema_crossing"] == "cap");
  CHECK(asked.err.find("--merge-parts is ignored") != std::string::npos);

  // The diffusion distance and the interval graph in Tierny's method; --function for it too.
  const Run t = run("'" + torus + "' --distance diffusion --eigenpairs 40 --graph intervals --no-refine --function " +
                    d + "/t.txt");
  INFO(t.err);
  CHECK(t.code == 0);
  CHECK(t.out.find("distance diffusion, graph intervals") != std::string::npos);
  CHECK(t.out.find("1 cycle(s)") != std::string::npos);
  CHECK(count_lines(slurp(d + "/t.txt")) == 2304);
  const Run e = run("'" + torus + "' --eigenpairs 40 --quiet");
  CHECK(e.err.find("--eigenpairs is ignored") != std::string::npos);
}

} // namespace test_cli
