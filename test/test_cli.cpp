// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The command-line program, run as a user would: identical output for both
// mesh types, its files, and a one-line error with a non-zero exit code on
// bad input.  (No CGAL header here: this TU compiles in seconds.)

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli_run.h"

#include <string>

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
