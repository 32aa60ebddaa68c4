// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Command-line options of the `reeb_skeleton` program, parsed by CLI11
// (`--opt value` and `--opt=value`, help generated from the declarations).
//
// Every value is checked here, before the mesh is read: a value out of its
// range is a usage error (exit code 2) that names the option and the range.
// Numbers are checked by our own validators rather than CLI11's `Range`,
// whose message prints bounds as "%f" and which lets "nan" through; integers
// are read from the text, so "-3" or "2^63" cannot wrap.
//
// To add an option: a field in `Options`, one `add_option` / `add_flag` line
// in `add_options`, and (if a policy ignores it) one line in `ignored_options`.

#ifndef REEB_SKELETON_TOOLS_CLI_OPTIONS_H
#define REEB_SKELETON_TOOLS_CLI_OPTIONS_H

#include "rule_names.h"

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace reeb_skeleton_cli {

/// A command line that cannot be understood (exit code 2).
struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

struct Options
{
  std::string mesh;                // the first of `meshes`
  std::vector<std::string> meshes; // --method kinematic: the frames of a sequence
  std::string method = "tierny";
  // Policies; empty: the method's default (tierny: crossed, dijkstra,
  // contours, refined; mortara: tailor, ring, rings, not refined).
  std::string features, distance, graph;
  std::string mesh_type = "surface_mesh";
  double epsilon = 0.05;
  std::size_t cutoff = 10;
  int refine = -1;           // -1: the method's default
  std::vector<double> radii; // Tailor radii (empty: default)
  double fs_weight = 0.05;   // --distance fs and --method lai: w
  std::string remesh;        // --method lai: write the fs-isotropic mesh here
  std::string feature_rule = "crease_reach"; // --method lai: Feature_response_rule (issue 12) | any_radius
  bool has_threshold = false;
  double threshold = 0.;
  bool repair = false;       // fix what is safely fixable in the input (repair_triangle_soup.h)
  std::size_t eigenpairs = 100; // --distance diffusion and --method kinematic: Laplace-Beltrami eigenpairs
  std::string function;         // --function: the mapping function, one value per vertex
  // The rules of issue 10 (doc/shape_quality.md); the paper's literal rules on request.
  std::string extrema = "persistent";          // crossed extrema: persistent | literal
  std::string extrema_crossing = "sum";        // crossed extrema: sum | cap | ball
  std::string constriction_rule = "narrowing"; // narrowing | concavity
  std::string region_rule = "discs";           // Tailor regions: discs | components
  std::string tailor_measure;                  // Tailor angles: centroid | length (empty: the region rule's)
  bool connected_parts = true;                 // --connected-parts / --no-connected-parts
  bool merge_parts = true;                     // --merge-parts / --no-merge-parts
  bool junction_boundaries = false;            // --junction-boundaries
  double minimum_part_area = 0.05;             // --minimum-part-area
  std::string merge_rule = "branches";         // --merge-rule branches | events
  std::string json, segmentation, ply, polylines, concavity;
  bool quiet = false;
  int progress = -1;         // -1: automatic (large meshes, stderr a terminal), 0: never, 1: always
  bool help = false;
  std::string help_text;
  std::set<std::string> given; // long names of the options on the command line

  bool was_given(const std::string& name) const { return given.count(name) > 0; }

  /// The output files asked for, with their option names.
  std::vector<std::pair<std::string, std::string> > outputs() const
  {
    std::vector<std::pair<std::string, std::string> > r;
    for(const auto& o : {std::make_pair("--json", &json), std::make_pair("--segmentation", &segmentation),
                         std::make_pair("--ply", &ply), std::make_pair("--polylines", &polylines),
                         std::make_pair("--concavity", &concavity), std::make_pair("--function", &function)})
      if(!o.second->empty()) r.emplace_back(o.first, *o.second);
    return r;
  }
};

// ---- validators -------------------------------------------------------------

/// `x` as "%g" (messages never print 0.000000 for 1e-7).
inline std::string format_g(double x)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", x);
  return buf;
}

/// Parses all of `s` as a finite real.
inline bool parse_finite(const std::string& s, double& x)
{
  const char* b = s.data() + (!s.empty() && s[0] == '+');
  const char* e = s.data() + s.size();
  const std::from_chars_result r = std::from_chars(b, e, x);
  return !s.empty() && r.ptr == e && r.ec == std::errc() && std::isfinite(x);
}

/// A real in the interval from `lo` to `hi`, each end open or closed.
inline CLI::Validator real_in(double lo, double hi, bool lo_open, bool hi_open)
{
  const std::string range = std::string(lo_open ? "(" : "[") + format_g(lo) + ", " + format_g(hi) + (hi_open ? ")" : "]");
  return CLI::Validator(
    [=](std::string& s) {
      double x;
      if(parse_finite(s, x) && (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi)) return std::string();
      return "expects a number in " + range + ", got '" + s + "'";
    },
    "in " + range);
}

/// A comma-separated list of reals, each in (lo, hi].
inline CLI::Validator real_list_in(double lo, double hi)
{
  const std::string range = "(" + format_g(lo) + ", " + format_g(hi) + "]";
  return CLI::Validator(
    [=](std::string& s) {
      std::size_t start = 0;
      for(;;) {
        const std::size_t comma = s.find(',', start);
        const std::string item = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        double x;
        if(!parse_finite(item, x) || !(x > lo && x <= hi))
          return "expects comma-separated numbers in " + range + ", got '" + s + "'";
        if(comma == std::string::npos) return std::string();
        start = comma + 1;
      }
    },
    "list in " + range);
}

/// A decimal integer in [lo, hi] (no sign wrapping, no fraction, no exponent).
inline CLI::Validator integer_in(unsigned long long lo, unsigned long long hi)
{
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
    [=](std::string& s) {
      unsigned long long x = 0;
      const std::from_chars_result r = std::from_chars(s.data(), s.data() + s.size(), x);
      if(!s.empty() && r.ptr == s.data() + s.size() && r.ec == std::errc() && x >= lo && x <= hi)
        return std::string();
      return "expects an integer in " + range + ", got '" + s + "'";
    },
    "in " + range);
}

/// One of `names`.
inline CLI::Validator one_of(std::vector<std::string> names)
{
  std::string list;
  for(const std::string& n : names) list += (list.empty() ? "" : "|") + n;
  return CLI::Validator(
    [=](std::string& s) {
      for(const std::string& n : names)
        if(s == n) return std::string();
      return "expects " + list + ", got '" + s + "'";
    },
    list);
}

/// A file name to write: not empty, and not an option (`--json --quiet`
/// would otherwise write a file named "--quiet").
inline CLI::Validator output_file()
{
  return CLI::Validator(
    [](std::string& s) {
      if(s.empty()) return std::string("expects a file name, got ''");
      if(s[0] == '-') return "expects a file name, got '" + s + "' (write ./" + s + " for a file of that name)";
      return std::string();
    },
    "FILE");
}

// ---- the options ------------------------------------------------------------

inline void add_options(CLI::App& app, Options& o)
{
  app.add_option("MESH", o.meshes,
                 "triangle mesh: OFF, OBJ, PLY or STL (--method kinematic: the frames of a sequence, one or more)")
    ->required();

  const std::string method = "Method";
  app.add_option("--method", o.method,
                 "tierny: enhanced topological skeleton (crossed, dijkstra, contours, refined) | "
                 "mortara: affine-invariant skeleton (tailor, ring, rings, not refined) | "
                 "lai: feature classification (ridges, valleys, prongs; --fs-weight, --radii, --remesh) | "
                 "kinematic: kinematic Reeb graph of one mesh or a sequence (crossed, diffusion, intervals, "
                 "boundaries at concavities)")
    ->check(one_of({"tierny", "mortara", "lai", "kinematic"}))->group(method);
  app.add_option("--features", o.features, "crossed (crossed extrema) | tailor (high-curvature regions)")
    ->check(one_of({"crossed", "tailor"}))->group(method);
  app.add_option("--distance", o.distance,
                 "dijkstra | heat | exact | ring | fs (feature-sensitive, see --fs-weight) | diffusion (see --eigenpairs)")
    ->check(one_of({"dijkstra", "heat", "exact", "ring", "fs", "diffusion"}))->group(method);
  app.add_option("--eigenpairs", o.eigenpairs, "diffusion distance and kinematic: Laplace-Beltrami eigenpairs (100)")
    ->check(integer_in(2, 100000))->group(method);
  app.add_option("--fs-weight", o.fs_weight, "fs distance and lai: w, the weight of the normals for the model's unit length (0.05)")
    ->check(real_in(0., 10., false, false))->group(method);
  app.add_option("--remesh", o.remesh, "lai: write the fs-isotropic remeshing (OFF) to FILE")->group(method);
  app.add_option("--feature-rule", o.feature_rule,
                 "lai: crease_reach (seeds respond at the smallest radius; blends of radius ~w are not features) | "
                 "any_radius (the paper's filter: every blend responding at some radius)")
    ->check(one_of({"crease_reach", "any_radius"}))->group(method);
  app.add_option("--graph", o.graph, "contours (dual Reeb graph) | rings (ring expansion) | intervals (interval Reeb graph)")
    ->check(one_of({"contours", "rings", "intervals"}))->group(method);
  app.add_option("--epsilon", o.epsilon, "crossed extrema: neighbourhood, fraction of the diameter (0.05)")
    ->check(real_in(0., 1., true, true))->group(method);
  app.add_option_function<std::string>(
       "--radii",
       [&o](const std::string& v) {
         o.radii.clear();
         std::size_t start = 0;
         for(;;) {
           const std::size_t comma = v.find(',', start);
           double x = 0.;
           parse_finite(v.substr(start, comma == std::string::npos ? std::string::npos : comma - start), x);
           o.radii.push_back(x);
           if(comma == std::string::npos) break;
           start = comma + 1;
         }
       },
       "tailor: radii, fractions of the mesh size (0.01,0.02,0.04)")
    ->check(real_list_in(0., 1.))->type_name("R1,R2,...")->group(method);
  app.add_option_function<double>(
       "--threshold", [&o](double t) { o.threshold = t, o.has_threshold = true; },
       "tailor: angle threshold in radians (0.75 pi = 2.356)")
    ->check(real_in(0., 3.14159265358979323846, false, false))->group(method);
  // The rules of issue 10 (doc/shape_quality.md); the paper's literal rules on request.
  app.add_option("--extrema", o.extrema,
                 "crossed extrema from: persistent (topological persistence >= 0.2 epsilon, default) | literal "
                 "(every 1-ring extremum, the paper's)")
    ->check(one_of(rule_names<RS::Extrema_rule>()))->group(method);
  app.add_option("--extrema-crossing", o.extrema_crossing,
                 "crossed extrema pair when: sum (as cap, and an unpaired extremum gives the maximum of "
                 "fg1 + fg2 within 2 epsilon of it whose hill lies within 2 epsilon, default) | cap (within "
                 "epsilon, or each in the other's cap up to its saddle) | ball (within epsilon, SPEC 1.2)")
    ->check(one_of(rule_names<RS::Extrema_crossing>()))->group(method);
  app.add_option("--constriction-rule", o.constriction_rule,
                 "narrowing (narrower than both sides, deepest first, default) | concavity (every strong "
                 "concavity minimum, the paper's)")
    ->check(one_of(rule_names<RS::Constriction_rule>()))->group(method);
  app.add_option("--region-rule", o.region_rule,
                 "tailor: discs (high-curvature caps per radius, united, default) | components (of the largest "
                 "angle above the threshold, the paper's)")
    ->check(one_of(rule_names<RS::Feature_region_rule>()))->group(method);
  app.add_option("--tailor-measure", o.tailor_measure,
                 "tailor: the angle from the sphere's curves by their centroid (robust to noise; default with "
                 "discs) | length (the paper's; default with components)")
    ->check(one_of(rule_names<RS::Tailor_measure>()))->group(method);
  app.add_flag_callback("--connected-parts", [&o] { o.connected_parts = true; },
                        "every part one edge-connected set of faces (default)")->group(method);
  app.add_flag_callback("--no-connected-parts", [&o] { o.connected_parts = false; },
                        "the graph builder's regions as they are (the papers')")->group(method);
  app.add_flag_callback("--merge-parts", [&o] { o.merge_parts = true; },
                        "merge parts whose boundary is neither a constriction nor an event, or tiny (default)")
    ->group(method);
  app.add_flag_callback("--no-merge-parts", [&o] { o.merge_parts = false; },
                        "the parts as the graph builder and the refinement made them")->group(method);
  app.add_flag_callback("--junction-boundaries", [&o] { o.junction_boundaries = true; },
                        "move each limb's boundary with the body, where it is no constriction, to the deepest "
                        "concavity near it (the crease; curvature jet-fitted where the candidate curves cross; off by default)")
    ->group(method);
  app.add_option("--minimum-part-area", o.minimum_part_area,
                 "with the merge: a part below this fraction of its neighbour's area is merged into it, [0, 1) (0.05)")
    ->check(CLI::Range(0., 1.))->group(method);
  app.add_option("--merge-rule", o.merge_rule,
                 "with the merge: branches (at a split the clearly widest branch continues the node, default) | "
                 "events (every split or merge of contours bounds parts)")
    ->check(one_of(rule_names<RS::Merge_rule>()))->group(method);
  app.add_option("--cutoff", o.cutoff, "low-pass cutoff of the concavity curves (10)")
    ->check(integer_in(0, 1000000000))->group(method);
  app.add_flag_callback("--refine", [&o] { o.refine = 1; }, "subdivide nodes at constrictions")->group(method);
  app.add_flag_callback("--no-refine", [&o] { o.refine = 0; }, "do not subdivide nodes at constrictions")
    ->group(method);
  app.add_option("--mesh-type", o.mesh_type,
                 "surface_mesh (default) | polyhedron: the mesh type the templates are instantiated on (same output)")
    ->check(one_of({"surface_mesh", "polyhedron"}))->group(method);
  app.add_flag("--repair", o.repair,
               "merge duplicate points, remove degenerate faces and isolated vertices, split non-manifold "
               "vertices, orient; each change on stderr; outputs keep the file's numbering")
    ->group(method);

  const std::string outputs = "Outputs";
  app.add_option("--json", o.json, "nodes, arcs, cycles, feature points, constrictions, per-vertex parts, timings")
    ->check(output_file())->group(outputs);
  app.add_option("--segmentation", o.segmentation, "one part id per face (Princeton benchmark .seg)")
    ->check(output_file())->group(outputs);
  app.add_option("--ply", o.ply, "the mesh coloured by part, feature points in red")
    ->check(output_file())->group(outputs);
  app.add_option("--polylines", o.polylines, "the skeleton arcs in CGAL's polylines format")
    ->check(output_file())->group(outputs);
  app.add_option("--concavity", o.concavity, "concavity curves of every node: CSV, or SVG if FILE ends in .svg")
    ->check(output_file())->group(outputs);
  app.add_option("--function", o.function, "the mapping function: one value per vertex per line")
    ->check(output_file())->group(outputs);
  app.add_flag_callback("--progress", [&o] { o.progress = 1; }, "progress on stderr")->group(outputs);
  app.add_flag_callback("--no-progress", [&o] { o.progress = 0; },
                        "no progress (default: progress on meshes above 100k vertices when stderr is a terminal)")
    ->group(outputs);
  app.add_flag("--quiet", o.quiet, "no summary")->group(outputs);
}

inline std::string usage_footer()
{
  return "Exit code: 0 on success, 1 on bad input or a failed write (one line on stderr), "
         "2 on a bad command line.";
}

inline Options parse_options(int argc, const char* const* argv)
{
  Options o;
  CLI::App app("Computes a topological skeleton of a triangle mesh, prints a summary and writes the files asked for.",
               "reeb_skeleton");
  app.footer(usage_footer());
  app.get_formatter()->column_width(28);
  add_options(app, o);
  try {
    app.parse(argc, argv);
  } catch(const CLI::CallForHelp&) {
    o.help = true;
    o.help_text = app.help();
    return o;
  } catch(const CLI::ParseError& e) {
    std::string what = e.what();
    for(char& c : what)
      if(c == '\n') c = ' ';
    throw Usage_error(what);
  }
  for(const CLI::Option* opt : app.get_options())
    if(opt->count() > 0 && !opt->get_lnames().empty()) o.given.insert("--" + opt->get_lnames().front());
  if(o.was_given("--refine") && o.was_given("--no-refine")) throw Usage_error("--refine and --no-refine exclude each other");
  if(o.was_given("--connected-parts") && o.was_given("--no-connected-parts"))
    throw Usage_error("--connected-parts and --no-connected-parts exclude each other");
  if(o.was_given("--merge-parts") && o.was_given("--no-merge-parts"))
    throw Usage_error("--merge-parts and --no-merge-parts exclude each other");
  if(o.was_given("--no-merge-parts") && (o.was_given("--minimum-part-area") || o.was_given("--merge-rule")))
    throw Usage_error("--minimum-part-area and --merge-rule set the merge of parts, which --no-merge-parts turns off");
  if(o.minimum_part_area >= 1.) throw Usage_error("--minimum-part-area must lie in [0, 1)");
  if(o.was_given("--progress") && o.was_given("--no-progress"))
    throw Usage_error("--progress and --no-progress exclude each other");
  // Several meshes are the frames of a sequence (kinematic_run.h).
  o.mesh = o.meshes.front();
  if(o.meshes.size() > 1 && o.method != "kinematic")
    throw Usage_error(std::to_string(o.meshes.size()) + " meshes given: only --method kinematic takes a sequence");
  if(o.meshes.size() > 1 && o.repair) throw Usage_error("--repair works on a single mesh, not on a sequence");
  if(o.method == "kinematic" && ((!o.features.empty() && o.features != "crossed") ||
                                 (!o.distance.empty() && o.distance != "diffusion") ||
                                 (!o.graph.empty() && o.graph != "intervals")))
    throw Usage_error("--method kinematic runs crossed extrema, the diffusion distance and the interval graph on "
                      "every frame; compose other policies with --method tierny or mortara");
  return o;
}

} // namespace reeb_skeleton_cli

#endif // REEB_SKELETON_TOOLS_CLI_OPTIONS_H
