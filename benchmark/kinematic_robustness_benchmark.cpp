// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Robustness of the kinematic Reeb graph's function mu (paper 002; issue 11:
// "uniform noise of +-0.25 mean edge length, a punched hole, and a cut-off
// limb each leave mu correlated >= 0.9 with the original on the remaining
// vertices"), by extrema rule of the crossed extrema, on more than one draw
// of the noise and on shapes nobody tuned for:
// - the cat's reference pose of the shared collection, three noise draws;
// - procedural articulated shapes with known tips (test/support/articulated_shapes.h:
//   star, hand, quadruped, humanoid, octopus; the tuning seeds 1000 on by
//   default), one noise draw each.
// The perturbations are those of test_kinematic.cpp: uniform noise on every
// coordinate; a hole of 3 rings at the minimum of mu; 15 rings around the
// feature point of largest mu removed (vertices left with two fans of faces
// dropped too).  The Spearman correlation of mu is taken on the remaining
// vertices.
//
//   kinematic_robustness_benchmark [SHARED_DATA_DIR] [--split tune|test] [--seeds N]
//                                  [--faces F] [--persistence 0.2,0.5,1] [--no-shapes]
//                                  [--crossing ball,cap,sum]
//
// Rules: `literal` (the method's default, the paper's 1-ring extrema) and
// `persistent` at each factor of epsilon given (extrema_persistence =
// factor * 0.05), each with every `Extrema_crossing` given (`ball`, the
// method's default `epsilon_ball`; `cap`, `epsilon_ball_or_cap`; `sum`,
// `epsilon_ball_cap_or_sum`, the skeletons' default); by default `ball` only.  Prints one JSON line per mesh and rule:
//   {"bench":"kinematic_robustness","mesh":...,"rule":...,"vertices":...,"tips":...,"points":...,
//    "noise":[...],"noise_points":[...],"hole":...,"limb":...}
// then a summary line per rule over the procedural shapes:
//   {"bench":"kinematic_robustness_summary","rule":...,"shapes":...,"points_equal_tips":...,
//    "all_three_at_least_0.9":...,"min_noise":...,"min_hole":...,"min_limb":...}

#include "articulated_shapes.h"
#include "benchmark_support.h"
#include "mesh_transforms.h"
#include "procedural_shapes.h"
#include "robustness_measures.h"

#include "../tools/rule_names.h"

#include <Reeb_skeleton/kinematic_reeb_graph.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace RS = Reeb_skeleton;
namespace RT = Reeb_skeleton::testing;
namespace B = Reeb_skeleton::benchmark;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
using RT::rings_from;
using RT::spearman;
using RT::without_vertices;

struct Rule
{
  std::string name;
  double factor = 0.; // 0: literal
  RS::Extrema_crossing crossing = RS::Extrema_crossing::epsilon_ball;
};

RS::Skeleton_result<Mesh> run(const RT::Soup& s, const Rule& rule)
{
  const Mesh m = RT::soup_to_mesh<Mesh>(s);
  if(rule.factor == 0.)
    return RS::kinematic_reeb_graph(
      m, RS::parameters::extrema_rule(RS::Extrema_rule::literal).extrema_crossing(rule.crossing));
  return RS::kinematic_reeb_graph(m, RS::parameters::extrema_rule(RS::Extrema_rule::persistent)
                                       .extrema_persistence(rule.factor * 0.05)
                                       .extrema_crossing(rule.crossing));
}

struct Outcome
{
  std::size_t points = 0;
  std::vector<double> noise;
  std::vector<std::size_t> noise_points;
  double hole = 0., limb = 0.;
};

Outcome measure(const RT::Soup& s, const Rule& rule, const std::vector<std::uint32_t>& noise_seeds)
{
  Outcome o;
  const RS::Skeleton_result<Mesh> r = run(s, rule);
  o.points = r.feature_points.size();
  for(std::uint32_t seed : noise_seeds) {
    const RS::Skeleton_result<Mesh> rn = run(RT::with_uniform_noise(s, 0.25, seed), rule);
    o.noise.push_back(spearman(r.function, rn.function));
    o.noise_points.push_back(rn.feature_points.size());
  }
  const std::size_t n = s.points.size();
  auto after_removal = [&](std::size_t centre, int rings) {
    const std::vector<int> d = rings_from(s, centre);
    std::vector<char> drop(n, 0);
    for(std::size_t v = 0; v < n; ++v) drop[v] = d[v] >= 0 && d[v] <= rings;
    std::vector<std::size_t> kept;
    const RS::Skeleton_result<Mesh> rc = run(without_vertices(s, drop, kept), rule);
    std::vector<double> a, b;
    for(std::size_t i = 0; i < kept.size(); ++i) a.push_back(r.function[kept[i]]), b.push_back(rc.function[i]);
    return spearman(a, b);
  };
  o.hole = after_removal(std::size_t(std::min_element(r.function.begin(), r.function.end()) - r.function.begin()), 3);
  std::size_t tip = std::size_t(r.feature_points.front());
  for(auto v : r.feature_points)
    if(r.function[std::size_t(v)] > r.function[tip]) tip = std::size_t(v);
  o.limb = after_removal(tip, 15);
  return o;
}

void print(const std::string& mesh, const Rule& rule, std::size_t vertices, long tips, const Outcome& o)
{
  std::printf("{\"bench\":\"kinematic_robustness\",\"mesh\":\"%s\",\"rule\":\"%s\",\"vertices\":%zu,\"tips\":%ld,"
              "\"points\":%zu,\"noise\":[",
              mesh.c_str(), rule.name.c_str(), vertices, tips, o.points);
  for(std::size_t i = 0; i < o.noise.size(); ++i) std::printf("%s%.4f", i ? "," : "", o.noise[i]);
  std::printf("],\"noise_points\":[");
  for(std::size_t i = 0; i < o.noise_points.size(); ++i) std::printf("%s%zu", i ? "," : "", o.noise_points[i]);
  std::printf("],\"hole\":%.4f,\"limb\":%.4f}\n", o.hole, o.limb);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  std::string dir = REEB_SKELETON_SHARED_DIR, split = "tune";
  std::size_t seeds = 4;
  double faces = 12000.;
  bool shapes = true;
  std::vector<std::string> factors = {"0.2", "0.5", "1"}, crossings = {"ball"};
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&] { return B::option_value(argc, argv, i, "kinematic_robustness_benchmark"); };
    if(a == "--split") split = value();
    else if(a == "--seeds") seeds = std::stoul(value());
    else if(a == "--faces") faces = std::stod(value());
    else if(a == "--persistence") factors = B::split_list(value());
    else if(a == "--crossing") crossings = B::split_list(value());
    else if(a == "--no-shapes") shapes = false;
    else dir = a;
  }
  std::vector<Rule> rules;
  for(const std::string& c : crossings) {
    RS::Extrema_crossing crossing;
    try {
      crossing = reeb_skeleton_cli::rule_from_name<RS::Extrema_crossing>(c);
    } catch(const std::invalid_argument& e) {
      std::fprintf(stderr, "kinematic_robustness_benchmark: --crossing %s\n", e.what());
      return 2;
    }
    const std::string suffix = crossings.size() > 1 ? ", " + c : "";
    rules.push_back({"literal" + suffix, 0., crossing});
    for(const std::string& f : factors) rules.push_back({"persistent " + f + " epsilon" + suffix, std::stod(f), crossing});
  }
  B::print_build_line();

  // The cat of the shared collection: three draws of the noise (5 is the test's).
  const std::string cat = dir + "/sequences/cat_poses/cat_ref.off";
  if(std::ifstream(cat)) {
    const RT::Soup s = RT::read_off(cat);
    for(const Rule& rule : rules) print("cat_ref", rule, s.points.size(), -1, measure(s, rule, {5u, 6u, 7u}));
  } else {
    std::fprintf(stderr, "kinematic_robustness_benchmark: %s is absent, the cat is skipped\n", cat.c_str());
  }
  if(!shapes) return 0;

  struct Tally
  {
    std::size_t shapes = 0, exact = 0, robust = 0;
    double noise = 1., hole = 1., limb = 1.;
  };
  std::vector<Tally> tally(rules.size());
  for(const std::string family : {"star", "hand", "quadruped", "humanoid", "octopus"})
    for(std::uint32_t seed : RT::shape_seeds(split, seeds)) {
      const RT::Meshed_model mm = RT::mesh_model(RT::articulated::make_model(family, seed), faces);
      const RT::Shape_instance in = RT::make_clean_instance(mm);
      const std::string name = family + " " + std::to_string(seed);
      for(std::size_t k = 0; k < rules.size(); ++k) {
        const Outcome o = measure(in.soup, rules[k], {5u});
        print(name, rules[k], in.soup.points.size(), long(in.truth.tips.size()), o);
        Tally& t = tally[k];
        ++t.shapes;
        t.exact += o.points == (std::max)(in.truth.tips.size(), std::size_t(2));
        t.robust += o.noise[0] >= 0.9 && o.hole >= 0.9 && o.limb >= 0.9;
        t.noise = (std::min)(t.noise, o.noise[0]), t.hole = (std::min)(t.hole, o.hole), t.limb = (std::min)(t.limb, o.limb);
      }
    }
  for(std::size_t k = 0; k < rules.size(); ++k) {
    const Tally& t = tally[k];
    std::printf("{\"bench\":\"kinematic_robustness_summary\",\"rule\":\"%s\",\"shapes\":%zu,\"points_equal_tips\":%zu,"
                "\"all_three_at_least_0.9\":%zu,\"min_noise\":%.4f,\"min_hole\":%.4f,\"min_limb\":%.4f}\n",
                rules[k].name.c_str(), t.shapes, t.exact, t.robust, t.noise, t.hole, t.limb);
  }
  std::printf("\n| rule | shapes | points = max(tips, 2) | noise, hole and limb all >= 0.9 | min noise | min hole | min limb |\n"
              "| --- | --- | --- | --- | --- | --- | --- |\n");
  for(std::size_t k = 0; k < rules.size(); ++k) {
    const Tally& t = tally[k];
    std::printf("| %s | %zu | %zu | %zu | %.3f | %.3f | %.3f |\n", rules[k].name.c_str(), t.shapes, t.exact, t.robust,
                t.noise, t.hole, t.limb);
  }
  return 0;
}
