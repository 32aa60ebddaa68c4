// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How right the answers are on shapes nobody tuned for: procedural
// articulated shapes with known limb tips, necks, junctions, genus and parts
// (test/support/articulated_shapes.h), in seven variants each (clean, a
// similarity, normal noise of 0.1 / 0.2 / 0.5 % of the diagonal, re-meshed at
// 1.6x and 0.6x the edge length).
//
//   shape_quality_benchmark [--split tune|test] [--seeds N] [--families a,b,...]
//                           [--variants clean,noise0.2,...] [--faces F]
//                           [--rules defaults|literal|both] [--compositions]
//                           [--exact-max-vertices N] [--dump DIR] [--from DIR] [--generate-only]
//                           [--extrema-crossing cap|sum]
//
// `--split`: the seeds (tune: 1000.., test: 5000..); thresholds are chosen on
// `tune` and the scores reported on `test` (default).  `--seeds`: shapes per
// family (default 4).  `--faces`: target faces of the clean meshes (16000).
// `--dump DIR` writes every instance (`write_instance`); `--from DIR` reads
// them back instead of generating them (same seeds and variants);
// `--generate-only` stops after generating (and dumping).  `--rules`: the
// rules the two methods run with (default both, one row each): `defaults`
// are the package's (persistent extrema crossed within epsilon, by caps or through the sum, narrowing constrictions, scale-disc
// Tailor regions, connected parts), `literal` the papers' (1-ring extrema crossed within epsilon,
// every strong concavity minimum, components of the largest Tailor angle
// above the threshold, the sweep's regions as they are).  `--extrema-crossing
// cap`: the defaults with `Extrema_crossing::epsilon_ball_or_cap` in place of
// the crossing through the sum (doc/shape_quality.md, "Stubby protrusions").
//
// Default run, per shape and variant, one JSON line
//   {"bench":"shape_quality","rules":...,"family":...,"seed":...,"variant":...,"V":...,"F":...,
//    "tips":...,"expected_points":...,"points":...,"points_on_tips":...,
//    "reeb_nodes":...,"parts":...,"necks":...,"constrictions":...,"constriction_tp":...,
//    "constriction_fp":...,"constriction_neutral":...,"split_parts":...,"stray_faces":...,
//    "ring_regions":...,"ring_leaves":...,"ring_split_parts":...,"seconds":{...}}
// for the main method (enhanced_topological_skeleton, refined, its defaults)
// and the affine-invariant method (affine_invariant_skeleton, its defaults),
// then markdown tables by variant group and by family, per rule set.
//
// `--compositions`: instead, every composition of feature points (crossed |
// tailor) x distance (dijkstra | heat | exact | ring) x graph (contours |
// rings), unrefined, on the clean, noise0.2 and coarse variants; one JSON
// line each ({"bench":"shape_quality_composition",...}) and a table of
// composition x family: feature points = tips, leaves = tips, parts connected.
// Single-threaded.
//
// `--merge-sweep off,events/0.1,branches/0.1/2,...`: instead, the main method
// with its defaults but `merge_parts(false)` (off), `merge_rule(events)` with
// `minimum_part_area(AREA)`, or `merge_rule(branches)` with AREA and
// `merge_continuation_ratio(RATIO)`, or `junction_boundaries(true)`
// (junctions), on every instance;
// one JSON line each ({"bench":"shape_quality_merge",...}: parts against the
// model's part labels, area-weighted Rand-index error and Hamming distance,
// cycles = genus, parts connected, constrictions) and a table per setting.
// What the defaults of the merge were chosen on (the tuning split).

#include "benchmark_support.h"

#include "../tools/composition.h"
#include "../tools/rule_names.h"
#include "articulated_shapes.h"
#include "segmentation_metrics.h"
#include "shape_scores.h"

#include <Reeb_skeleton/affine_invariant_skeleton.h>
#include <Reeb_skeleton/enhanced_topological_skeleton.h>
#include <Reeb_skeleton/skeleton_topology.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <optional>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace RS = Reeb_skeleton;
namespace T = Reeb_skeleton::testing;
namespace CLI = reeb_skeleton_cli;
typedef T::Kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
using RS::benchmark::seconds_since;
typedef std::chrono::steady_clock Clock;

std::string group_of(const std::string& variant)
{
  if(variant.rfind("noise", 0) == 0) return "noisy";
  if(variant == "coarse" || variant == "fine") return "re-meshed";
  return variant;
}

/// Everything measured on one instance.
struct Row
{
  std::string rules, family, variant;
  std::uint32_t seed = 0;
  std::size_t vertices = 0, faces = 0;
  T::Tip_score tips;
  T::Neck_score necks;
  T::Part_connectivity parts, ring_parts;
  std::size_t reeb_nodes = 0, nodes = 0, ring_regions = 0, ring_leaves = 0;
  double seconds_tierny = 0., seconds_mortara = 0.;
};

template <class Result>
std::vector<K::Point_3> feature_positions(const Mesh& m, const Result& r)
{
  std::vector<K::Point_3> p;
  for(auto v : r.feature_points) p.push_back(m.point(v));
  return p;
}

/// The crossing of the extrema under the defaults (`--extrema-crossing`;
/// none: the library's default, not a copy of it).
std::optional<RS::Extrema_crossing> defaults_crossing;

Row measure(const T::Shape_instance& s, bool literal)
{
  namespace P = RS::parameters;
  Row row;
  row.rules = literal ? "literal" : "defaults";
  row.family = s.truth.family, row.variant = s.variant, row.seed = s.truth.seed;
  const Mesh m = T::soup_to_mesh<Mesh>(s.soup);
  row.vertices = num_vertices(m), row.faces = num_faces(m);

  Clock::time_point t = Clock::now();
  const auto r = literal ? RS::enhanced_topological_skeleton(m, P::extrema_rule(RS::Extrema_rule::literal)
                                                                  .extrema_crossing(RS::Extrema_crossing::epsilon_ball)
                                                                  .constriction_rule(RS::Constriction_rule::concavity)
                                                                  .connected_parts(false)
                                                                  .merge_parts(false))
                         : defaults_crossing ? RS::enhanced_topological_skeleton(m, P::extrema_crossing(*defaults_crossing))
                                             : RS::enhanced_topological_skeleton(m);
  row.seconds_tierny = seconds_since(t);
  row.tips = T::score_tips(s, feature_positions(m, r));
  std::vector<K::Point_3> detections;
  for(const auto& c : r.constrictions) detections.push_back(c.centroid);
  row.necks = T::score_necks(s, detections);
  row.parts = T::part_connectivity(s.soup, r.face_node);
  row.reeb_nodes = r.reeb_graph_nodes;
  row.nodes = num_vertices(r.skeleton);

  t = Clock::now();
  const auto a = literal ? RS::affine_invariant_skeleton(
                             m, P::feature_region_rule(RS::Feature_region_rule::components).connected_parts(false).merge_parts(false))
                         : RS::affine_invariant_skeleton(m);
  row.seconds_mortara = seconds_since(t);
  row.ring_regions = a.feature_points.size();
  row.ring_leaves = RS::leaves(a.skeleton).size();
  row.ring_parts = T::part_connectivity(s.soup, a.face_node);
  return row;
}

void print_row(const Row& r)
{
  std::printf("{\"bench\":\"shape_quality\",\"rules\":\"%s\",\"family\":\"%s\",\"seed\":%u,\"variant\":\"%s\",\"V\":%zu,\"F\":%zu,"
              "\"tips\":%zu,\"expected_points\":%zu,\"points\":%zu,\"points_on_tips\":%zu,\"reeb_nodes\":%zu,"
              "\"parts\":%zu,\"necks\":%zu,\"constrictions\":%zu,\"constriction_tp\":%zu,\"constriction_fp\":%zu,"
              "\"constriction_neutral\":%zu,\"split_parts\":%zu,\"stray_faces\":%zu,\"ring_regions\":%zu,"
              "\"ring_leaves\":%zu,\"ring_split_parts\":%zu,\"ring_stray_faces\":%zu,"
              "\"seconds\":{\"tierny\":%.4f,\"mortara\":%.4f}}\n",
              r.rules.c_str(), r.family.c_str(), r.seed, r.variant.c_str(), r.vertices, r.faces, r.tips.tips, r.tips.expected,
              r.tips.points, r.tips.matched, r.reeb_nodes, r.nodes, r.necks.necks, r.necks.detections,
              r.necks.true_positives, r.necks.false_positives, r.necks.neutral, r.parts.split_labels,
              r.parts.stray_faces, r.ring_regions, r.ring_leaves, r.ring_parts.split_labels,
              r.ring_parts.stray_faces, r.seconds_tierny, r.seconds_mortara);
  std::fflush(stdout);
}

/// Sums over a set of rows.
struct Tally
{
  std::size_t n = 0, exact = 0, within_one = 0, tips = 0, matched = 0, points_with_tips = 0;
  std::size_t necks = 0, tp = 0, fp = 0, neutral = 0, detections = 0;
  std::size_t connected = 0, stray = 0, faces = 0, ring_connected = 0, ring_stray = 0;
  std::size_t with_tips = 0, ring_exact = 0, regions_exact = 0;
  std::vector<double> node_ratio; // nodes of the unrefined graph / the clean shape's
  std::size_t rigid_same = 0, rigid_n = 0;

  void add(const Row& r, const Row* clean)
  {
    ++n;
    exact += r.tips.exact(), within_one += r.tips.within_one();
    if(r.tips.tips > 0) tips += r.tips.tips, matched += r.tips.matched, points_with_tips += r.tips.points;
    necks += r.necks.necks, tp += r.necks.true_positives, fp += r.necks.false_positives;
    neutral += r.necks.neutral, detections += r.necks.detections;
    connected += r.parts.all_connected(), stray += r.parts.stray_faces, faces += r.parts.faces;
    ring_connected += r.ring_parts.all_connected(), ring_stray += r.ring_parts.stray_faces;
    if(r.tips.tips >= 2) {
      ++with_tips;
      ring_exact += r.ring_leaves == r.tips.tips;
      regions_exact += r.ring_regions == r.tips.tips;
    }
    if(clean && clean->reeb_nodes > 0) node_ratio.push_back(double(r.reeb_nodes) / double(clean->reeb_nodes));
    if(clean && r.variant == "rigid") {
      ++rigid_n;
      rigid_same += r.tips.points == clean->tips.points && r.reeb_nodes == clean->reeb_nodes &&
                    r.nodes == clean->nodes && r.necks.detections == clean->necks.detections &&
                    r.ring_leaves == clean->ring_leaves;
    }
  }
};

std::string pct(std::size_t a, std::size_t b)
{
  if(b == 0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f %%", 100. * double(a) / double(b));
  return buf;
}

std::string ratio(std::size_t a, std::size_t b)
{
  if(b == 0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", double(a) / double(b));
  return buf;
}

std::string range_of(std::vector<double> v)
{
  if(v.empty()) return "-";
  std::sort(v.begin(), v.end());
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f (%.2f-%.2f)", v[v.size() / 2], v.front(), v.back());
  return buf;
}

void print_tables(const std::vector<Row>& all_rows, const std::string& rules)
{
  std::vector<Row> rows;
  for(const Row& r : all_rows)
    if(r.rules == rules) rows.push_back(r);
  if(rows.empty()) return;
  std::map<std::string, const Row*> clean; // family/seed -> clean row
  for(const Row& r : rows)
    if(r.variant == "clean") clean[r.family + "/" + std::to_string(r.seed)] = &r;
  auto clean_of = [&](const Row& r) -> const Row* {
    const auto it = clean.find(r.family + "/" + std::to_string(r.seed));
    return it == clean.end() ? nullptr : it->second;
  };
  std::map<std::string, Tally> by_group, by_variant, by_family;
  // Issue 10 states its goals on clean, noisy at sigma = 0.2 % and re-meshed
  // copies; the 0.1 % and 0.5 % noise variants are the benchmark's own, one
  // step gentler and harsher.
  Tally all, issue_set;
  for(const Row& r : rows) {
    const Row* c = r.variant == "clean" ? nullptr : clean_of(r);
    by_group[group_of(r.variant)].add(r, c);
    by_variant[r.variant].add(r, c);
    by_family[r.family].add(r, c);
    all.add(r, c);
    if(r.variant != "noise0.1" && r.variant != "noise0.5") issue_set.add(r, c);
  }
  const char* header =
    "| %s | meshes | points = max(tips, 2) | within one | tips found | points on tips | unrefined nodes / clean "
    "(median, range) | constriction precision | recall | detections (tp/fp/neutral) | all parts connected | "
    "stray faces | ring leaves = tips | Tailor regions = tips | ring parts connected |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto line = [](const std::string& name, const Tally& t) {
    std::printf("| %s | %zu | %s | %s | %s | %s | %s | %s | %s | %zu/%zu/%zu | %s | %s | %s | %s | %s |\n",
                name.c_str(), t.n, pct(t.exact, t.n).c_str(), pct(t.within_one, t.n).c_str(),
                pct(t.matched, t.tips).c_str(), pct(t.matched, t.points_with_tips).c_str(),
                range_of(t.node_ratio).c_str(), ratio(t.tp, t.tp + t.fp).c_str(), ratio(t.tp, t.necks).c_str(), t.tp,
                t.fp, t.neutral, pct(t.connected, t.n).c_str(), pct(t.stray, t.faces).c_str(),
                pct(t.ring_exact, t.with_tips).c_str(), pct(t.regions_exact, t.with_tips).c_str(),
                pct(t.ring_connected, t.n).c_str());
  };
  std::printf("\n## Rules: %s\n\nBy variant (main method, refined; ring = affine-invariant method; %s)\n\n",
              rules.c_str(),
              rules == "literal" ? "the papers' literal rules" : "the package's defaults");
  std::printf(header, "variant");
  for(const char* g : {"clean", "rigid", "noisy", "re-meshed"}) {
    if(!by_group.count(g)) continue;
    line(g, by_group[g]);
    if(std::string(g) == "noisy")
      for(const char* v : {"noise0.1", "noise0.2", "noise0.5"})
        if(by_variant.count(v)) line(std::string("noisy, sigma = ") + (v + 5) + " %", by_variant[v]);
  }
  line("clean, rigid, noise 0.2 %, re-meshed (issue 10's set)", issue_set);
  line("all", all);
  if(by_group.count("rigid"))
    std::printf("\nrigid motion + scale: %zu of %zu shapes give the same counts as the clean mesh\n",
                by_group["rigid"].rigid_same, by_group["rigid"].rigid_n);
  std::printf("\nBy family (all variants; %s)\n\n", rules.c_str());
  std::printf(header, "family");
  for(const auto& f : by_family) line(f.first, f.second);
  std::fflush(stdout);
}

// ---------------------------------------------------------------------------
// Compositions
// ---------------------------------------------------------------------------

const char* const feature_names[] = {"crossed", "tailor"};
const char* const distance_names[] = {"dijkstra", "heat", "exact", "ring"};
const char* const graph_names[] = {"contours", "rings"};

struct Composition_row
{
  std::string family, variant, key;
  bool points_exact = false, leaves_exact = false, connected = false, has_tips = false;
  std::size_t points = 0, leaves = 0, nodes = 0;
};

void run_compositions(const T::Shape_instance& s, std::size_t exact_max, std::vector<Composition_row>& out)
{
  const Mesh m = T::soup_to_mesh<Mesh>(s.soup);
  const std::size_t tips = s.truth.tips.size();
  for(const char* d : distance_names) {
    if(std::string(d) == "exact" && num_vertices(m) > exact_max) continue;
    Clock::time_point t = Clock::now();
    const CLI::Any_distance dist = CLI::make_distance(d, m);
    const double setup = seconds_since(t);
    for(const char* f : feature_names)
      for(const char* g : graph_names) {
        CLI::Composition c;
        c.features = f, c.distance = d, c.graph = g;
        c.method = std::string(g) == "rings" ? "mortara" : "tierny";
        c.refine = 0;
        t = Clock::now();
        std::string error;
        Composition_row row;
        row.family = s.truth.family, row.variant = s.variant, row.key = std::string(f) + "/" + d + "/" + g;
        try {
          const auto r = CLI::run_composition(m, c, dist, RS::parameters::default_values());
          row.points = r.feature_points.size();
          row.leaves = RS::leaves(r.skeleton).size();
          row.nodes = num_vertices(r.skeleton);
          row.has_tips = tips >= 2;
          row.points_exact = row.points == s.truth.expected_feature_points();
          row.leaves_exact = row.leaves == s.truth.expected_feature_points();
          row.connected = T::part_connectivity(s.soup, r.face_node).all_connected();
        } catch(const std::exception& e) {
          error = e.what();
        }
        std::printf("{\"bench\":\"shape_quality_composition\",\"family\":\"%s\",\"seed\":%u,\"variant\":\"%s\","
                    "\"features\":\"%s\",\"distance\":\"%s\",\"graph\":\"%s\",\"expected_points\":%zu,"
                    "\"points\":%zu,\"leaves\":%zu,\"nodes\":%zu,\"parts_connected\":%s,\"seconds\":%.4f,"
                    "\"distance_setup\":%.4f%s%s%s}\n",
                    s.truth.family.c_str(), s.truth.seed, s.variant.c_str(), f, d, g,
                    s.truth.expected_feature_points(), row.points, row.leaves, row.nodes,
                    row.connected ? "true" : "false", seconds_since(t), setup, error.empty() ? "" : ",\"error\":\"",
                    RS::benchmark::json_escape(error).c_str(), error.empty() ? "" : "\"");
        std::fflush(stdout);
        if(error.empty()) out.push_back(row);
      }
  }
}

void print_composition_table(const std::vector<Composition_row>& rows, const std::vector<std::string>& families)
{
  std::printf("\nCompositions (unrefined; clean, noise0.2 and coarse variants): per family, "
              "feature points = max(tips, 2) / leaves = max(tips, 2) / all parts connected, in %% of the meshes\n\n"
              "| composition |");
  for(const std::string& f : families) std::printf(" %s |", f.c_str());
  std::printf(" all |\n|---|");
  for(std::size_t i = 0; i <= families.size(); ++i) std::printf("---|");
  std::printf("\n");
  for(const char* fe : feature_names)
    for(const char* d : distance_names)
      for(const char* g : graph_names) {
        const std::string key = std::string(fe) + "/" + d + "/" + g;
        std::printf("| %s |", key.c_str());
        std::size_t an = 0, ap = 0, al = 0, ac = 0;
        for(const std::string& fam : families) {
          std::size_t n = 0, p = 0, l = 0, c = 0;
          for(const Composition_row& r : rows)
            if(r.key == key && r.family == fam) ++n, p += r.points_exact, l += r.leaves_exact, c += r.connected;
          an += n, ap += p, al += l, ac += c;
          if(n == 0) std::printf(" - |");
          else
            std::printf(" %.0f/%.0f/%.0f |", 100. * double(p) / double(n), 100. * double(l) / double(n),
                        100. * double(c) / double(n));
        }
        if(an == 0) std::printf(" - |\n");
        else
          std::printf(" %.0f/%.0f/%.0f |\n", 100. * double(ap) / double(an), 100. * double(al) / double(an),
                      100. * double(ac) / double(an));
      }
  std::fflush(stdout);
}

// ---------------------------------------------------------------------------
// The merge of parts (--merge-sweep)
// ---------------------------------------------------------------------------

struct Merge_row
{
  std::string setting, family, variant;
  std::size_t parts = 0, truth_parts = 0, tp = 0, fp = 0, necks = 0;
  double rand_error = 0., hamming = 0.;
  bool genus_ok = false, connected = false;
};

Merge_row measure_merge(const T::Shape_instance& s, const std::string& setting)
{
  namespace P = RS::parameters;
  const Mesh m = T::soup_to_mesh<Mesh>(s.soup);
  // "off", "junctions" (the defaults with junction_boundaries(true)), or
  // "events/AREA" or "branches/AREA/RATIO".
  const std::vector<std::string> f = [&] {
    std::vector<std::string> out;
    std::stringstream in(setting);
    for(std::string x; std::getline(in, x, '/');) out.push_back(x);
    return out;
  }();
  const auto r = setting == "off"         ? RS::enhanced_topological_skeleton(m, P::merge_parts(false))
                 : setting == "junctions" ? RS::enhanced_topological_skeleton(m, P::junction_boundaries(true))
                 : f[0] == "events"
                   ? RS::enhanced_topological_skeleton(
                       m, P::merge_rule(RS::Merge_rule::events).minimum_part_area(std::stod(f.at(1))))
                   : RS::enhanced_topological_skeleton(m, P::merge_rule(RS::Merge_rule::branches)
                                                            .minimum_part_area(std::stod(f.at(1)))
                                                            .merge_continuation_ratio(std::stod(f.at(2))));
  Merge_row row;
  row.setting = setting, row.family = s.truth.family, row.variant = s.variant;
  row.parts = num_vertices(r.skeleton), row.truth_parts = s.truth.number_of_parts;
  row.rand_error = RS::rand_index_error(m, r.face_node, s.face_part);
  row.hamming = RS::hamming_distance(m, r.face_node, s.face_part).distance;
  row.genus_ok = long(RS::number_of_independent_cycles(r.skeleton)) == s.truth.genus;
  row.connected = T::part_connectivity(s.soup, r.face_node).all_connected();
  std::vector<K::Point_3> detections;
  for(const auto& c : r.constrictions) detections.push_back(c.centroid);
  const T::Neck_score necks = T::score_necks(s, detections);
  row.tp = necks.true_positives, row.fp = necks.false_positives, row.necks = necks.necks;
  std::printf("{\"bench\":\"shape_quality_merge\",\"setting\":\"%s\",\"family\":\"%s\",\"seed\":%u,"
              "\"variant\":\"%s\",\"parts\":%zu,\"truth_parts\":%zu,\"rand_index_error\":%.4f,"
              "\"hamming\":%.4f,\"cycles_equal_genus\":%s,\"parts_connected\":%s,\"constriction_tp\":%zu,"
              "\"constriction_fp\":%zu,\"necks\":%zu}\n",
              setting.c_str(), row.family.c_str(), s.truth.seed, row.variant.c_str(), row.parts, row.truth_parts,
              row.rand_error, row.hamming, row.genus_ok ? "true" : "false", row.connected ? "true" : "false", row.tp,
              row.fp, row.necks);
  std::fflush(stdout);
  return row;
}

void print_merge_table(const std::vector<Merge_row>& rows, const std::vector<std::string>& settings)
{
  std::printf("\nMerge of parts (main method, defaults but the merge setting): means over the meshes; parts / truth "
              "as median (range)\n\n| setting | meshes | RI error | Hamming | parts / truth | parts = truth | "
              "cycles = genus | parts connected | constriction tp/fp (necks) |\n|---|---|---|---|---|---|---|---|---|\n");
  for(const std::string& set : settings) {
    std::size_t n = 0, exact = 0, genus = 0, connected = 0, tp = 0, fp = 0, necks = 0;
    double ri = 0., hd = 0.;
    std::vector<double> ratios;
    for(const Merge_row& r : rows) {
      if(r.setting != set) continue;
      ++n, ri += r.rand_error, hd += r.hamming, exact += r.parts == r.truth_parts;
      genus += r.genus_ok, connected += r.connected, tp += r.tp, fp += r.fp, necks += r.necks;
      if(r.truth_parts > 0) ratios.push_back(double(r.parts) / double(r.truth_parts));
    }
    if(n == 0) continue;
    std::printf("| %s | %zu | %.4f | %.4f | %s | %s | %s | %s | %zu/%zu (%zu) |\n", set.c_str(), n, ri / double(n),
                hd / double(n), range_of(ratios).c_str(), pct(exact, n).c_str(), pct(genus, n).c_str(),
                pct(connected, n).c_str(), tp, fp, necks);
  }
  std::fflush(stdout);
}

void dump(const T::Shape_instance& s, const std::string& dir)
{
  T::write_instance(s, dir + "/" + s.truth.family + "_" + std::to_string(s.truth.seed) + "_" + s.variant);
}

} // namespace

int main(int argc, char** argv)
{
  std::string split = "test", dump_dir, from_dir, rules = "both";
  std::size_t seeds = 4, exact_max = 12000;
  double faces = 16000.;
  bool compositions = false, generate_only = false;
  std::vector<std::string> merge_settings; // --merge-sweep
  std::vector<Merge_row> merge_rows;
  std::vector<std::string> families = T::articulated::family_names(), variants;
  for(const T::Shape_variant v : T::all_shape_variants()) variants.push_back(T::to_string(v));
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&] { return RS::benchmark::option_value(argc, argv, i, "shape_quality_benchmark"); };
    if(a == "--split") split = value();
    else if(a == "--seeds") seeds = std::stoul(value());
    else if(a == "--families") families = RS::benchmark::split_list(value());
    else if(a == "--variants") variants = RS::benchmark::split_list(value());
    else if(a == "--faces") faces = std::stod(value());
    else if(a == "--compositions") compositions = true;
    else if(a == "--merge-sweep") merge_settings = RS::benchmark::split_list(value());
    else if(a == "--rules") rules = value();
    else if(a == "--exact-max-vertices") exact_max = std::stoul(value());
    else if(a == "--dump") dump_dir = value();
    else if(a == "--from") from_dir = value();
    else if(a == "--generate-only") generate_only = true;
    else if(a == "--extrema-crossing") {
      const std::string c = value();
      if(c != "cap" && c != "sum") {
        std::fprintf(stderr, "shape_quality_benchmark: --extrema-crossing takes cap or sum, not '%s'\n", c.c_str());
        return 2;
      }
      defaults_crossing = reeb_skeleton_cli::rule_from_name<RS::Extrema_crossing>(c);
    } else {
      std::fprintf(stderr, "shape_quality_benchmark: unknown argument '%s'\n", a.c_str());
      return 2;
    }
  }
  if(rules != "defaults" && rules != "literal" && rules != "both") {
    std::fprintf(stderr, "shape_quality_benchmark: --rules is defaults, literal or both\n");
    return 2;
  }
  if(split != "tune" && split != "test") {
    std::fprintf(stderr, "shape_quality_benchmark: --split is tune or test\n");
    return 2;
  }
  if(compositions && !std::count(argv + 1, argv + argc, std::string("--variants")))
    variants = {"clean", "noise0.2", "coarse"};
  RS::benchmark::print_build_line();
  std::printf("{\"bench\":\"shape_quality_setup\",\"split\":\"%s\",\"rules\":\"%s\",\"seeds_per_family\":%zu,"
              "\"target_faces\":%.0f}\n",
              split.c_str(), rules.c_str(), seeds, faces);

  std::vector<Row> rows;
  std::vector<Composition_row> composition_rows;
  for(const std::string& family : families)
    for(std::uint32_t seed : T::shape_seeds(split, seeds)) {
      Clock::time_point t = Clock::now();
      T::Meshed_model mm;
      T::Shape_instance clean;
      const std::string stored = from_dir + "/" + family + "_" + std::to_string(seed) + "_";
      try {
        if(from_dir.empty()) {
          mm = T::mesh_model(T::articulated::make_model(family, seed), faces);
          clean = T::make_clean_instance(mm);
        }
      } catch(const std::exception& e) {
        std::printf("{\"bench\":\"shape_quality\",\"family\":\"%s\",\"seed\":%u,\"skipped\":\"%s\"}\n",
                    family.c_str(), seed, RS::benchmark::json_escape(e.what()).c_str());
        continue;
      }
      const double generation = seconds_since(t);
      for(const std::string& vname : variants) {
        T::Shape_variant v = T::Shape_variant::clean;
        bool known = false;
        for(const T::Shape_variant x : T::all_shape_variants())
          if(vname == T::to_string(x)) v = x, known = true;
        if(!known) {
          std::fprintf(stderr, "shape_quality_benchmark: unknown variant '%s'\n", vname.c_str());
          return 2;
        }
        t = Clock::now();
        T::Shape_instance s;
        try {
          if(!from_dir.empty()) s = T::read_instance(stored + vname);
          else s = v == T::Shape_variant::clean ? clean : T::make_variant(mm, clean, v);
        } catch(const std::exception& e) {
          std::printf("{\"bench\":\"shape_quality\",\"family\":\"%s\",\"seed\":%u,\"variant\":\"%s\",\"skipped\":\"%s\"}\n",
                      family.c_str(), seed, vname.c_str(), RS::benchmark::json_escape(e.what()).c_str());
          continue;
        }
        if(!dump_dir.empty()) dump(s, dump_dir);
        const double variant_seconds = seconds_since(t) + (v == T::Shape_variant::clean ? generation : 0.);
        if(generate_only) continue;
        if(compositions) {
          run_compositions(s, exact_max, composition_rows);
          continue;
        }
        if(!merge_settings.empty()) {
          for(const std::string& set : merge_settings) merge_rows.push_back(measure_merge(s, set));
          continue;
        }
        for(const char* set : {"defaults", "literal"}) {
          if(rules != "both" && rules != set) continue;
          rows.push_back(measure(s, std::string(set) == "literal"));
          print_row(rows.back());
        }
        std::printf("{\"bench\":\"shape_quality_generation\",\"family\":\"%s\",\"seed\":%u,\"variant\":\"%s\","
                    "\"seconds\":%.3f}\n",
                    family.c_str(), seed, vname.c_str(), variant_seconds);
      }
    }
  if(compositions) print_composition_table(composition_rows, families);
  else if(!merge_settings.empty()) print_merge_table(merge_rows, merge_settings);
  else
    for(const char* set : {"defaults", "literal"}) print_tables(rows, set);
}
