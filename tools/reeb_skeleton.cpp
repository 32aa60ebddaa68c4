// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// reeb_skeleton MESH [options]: runs one method of the package on a mesh,
// prints a one-screen summary and writes the outputs asked for.
//
// Failures are one line on stderr: the command line and the output paths are
// checked before the mesh is read (exit code 2), bad input and failed writes
// exit with code 1.  Every output appears complete or not at all.

#include "cli_options.h"
#include "composition.h"
#include "feature_classification_run.h"
#include "input_numbering.h"
#include "kinematic_run.h"
#include "mesh_summary.h"
#include "output_paths.h"
#include "write_result_json.h"
#include "write_function.h"

#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/IO/write_concavity_curves.h>
#include <Reeb_skeleton/IO/write_ply.h>
#include <Reeb_skeleton/IO/write_polylines.h>
#include <Reeb_skeleton/IO/write_segmentation.h>
#include <Reeb_skeleton/repair_triangle_soup.h>
#include <Reeb_skeleton/skeleton_topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/exceptions.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <unistd.h>

namespace RS = Reeb_skeleton;
using namespace reeb_skeleton_cli;

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Surface_mesh;
// Ids give the Polyhedron contiguous indices (a plain Polyhedron_3 would
// fall back to hash maps).
typedef CGAL::Polyhedron_3<Kernel, CGAL::Polyhedron_items_with_id_3> Polyhedron;

double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// True while a progress line on the terminal waits for its end: an error
// then starts on a line of its own.
bool progress_line_open = false;

/// Progress on stderr, one line per stage, overwritten in place on a terminal.
RS::Progress_callback progress_printer()
{
  const bool tty = isatty(2);
  return [tty](const std::string& stage, double fraction) {
    if(tty) {
      std::fprintf(stderr, "\r%-20s %3.0f%%%s", stage.c_str(), 100. * fraction, fraction >= 1. ? "\n" : "");
      progress_line_open = fraction < 1.;
    } else if(fraction >= 1.) {
      std::fprintf(stderr, "%s done\n", stage.c_str());
    }
  };
}

/// `message` on one line (CGAL's assertions span four).
std::string one_line(std::string message)
{
  for(char& c : message)
    if(c == '\n' || c == '\r') c = ' ';
  std::string out;
  for(char c : message)
    if(!(c == ' ' && (out.empty() || out.back() == ' '))) out += c;
  while(!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

void print_error(const std::string& message)
{
  if(progress_line_open) std::fputc('\n', stderr);
  std::cerr << "reeb_skeleton: " << one_line(message) << "\n";
}

/// True when `repair_triangle_soup` makes the file `path` a valid mesh.
bool repair_would_fix(const std::string& path)
{
  try {
    std::vector<Input_numbering::Point> points;
    std::vector<std::vector<std::size_t> > polygons;
    RS::IO::read_polygon_soup(path, points, polygons);
    RS::repair_triangle_soup(points, polygons);
    Surface_mesh m;
    RS::IO::triangle_soup_to_mesh(points, polygons, m);
    return true;
  } catch(const std::exception&) {
    return false;
  }
}

/// The composition the options ask for: the method's defaults, overridden
/// by --features, --distance, --graph, --refine / --no-refine.
Composition composition_of(const Options& o)
{
  Composition c;
  c.method = o.method;
  c.features = o.features, c.distance = o.distance, c.graph = o.graph;
  c.refine = o.refine;
  c.epsilon = o.epsilon;
  c.radii = o.radii;
  c.fs_weight = o.fs_weight;
  if(o.has_threshold) c.threshold = o.threshold;
  c.cutoff = o.cutoff;
  c.extrema = rule_from_name<RS::Extrema_rule>(o.extrema);
  c.crossing = rule_from_name<RS::Extrema_crossing>(o.extrema_crossing);
  c.constrictions = rule_from_name<RS::Constriction_rule>(o.constriction_rule);
  c.regions = rule_from_name<RS::Feature_region_rule>(o.region_rule);
  if(!o.tailor_measure.empty()) c.measure = rule_from_name<RS::Tailor_measure>(o.tailor_measure);
  c.connected_parts = o.connected_parts;
  c.merge_parts = o.merge_parts, c.minimum_part_area = o.minimum_part_area;
  c.junction_boundaries = o.junction_boundaries;
  c.merge_rule = rule_from_name<RS::Merge_rule>(o.merge_rule);
  if(c.method == "kinematic") {
    // What kinematic_reeb_graph_sequence runs (kinematic_reeb_graph.h): the
    // paper's extrema and crossing unless asked for, each frame's regions as
    // its interval graph gives them (no clean-up, no merge of parts), so that
    // the JSON's parameters are those of the run.
    if(!o.was_given("--extrema")) c.extrema = RS::Extrema_rule::literal;
    if(!o.was_given("--extrema-crossing")) c.crossing = RS::Extrema_crossing::epsilon_ball;
    c.connected_parts = false, c.merge_parts = false, c.junction_boundaries = false;
  }
  return c.resolved();
}

/// Options given on the command line that the resolved composition does not use.
std::vector<std::string> ignored_options(const Options& o, const Composition& c)
{
  std::vector<std::string> notes;
  auto note = [&](const char* option, const std::string& why) {
    if(o.was_given(option)) notes.push_back(std::string(option) + " is ignored: " + why);
  };
  if(c.features != "crossed") {
    note("--epsilon", "features " + c.features + " do not use it (crossed extrema do)");
    note("--extrema", "features " + c.features + " do not use it (crossed extrema do)");
    note("--extrema-crossing", "features " + c.features + " do not use it (crossed extrema do)");
  }
  if(c.features != "tailor") {
    note("--radii", "features " + c.features + " do not use them (tailor does)");
    note("--threshold", "features " + c.features + " do not use it (tailor does)");
    note("--region-rule", "features " + c.features + " do not use it (tailor does)");
    note("--tailor-measure", "features " + c.features + " do not use it (tailor does)");
  }
  if(c.distance != "fs") note("--fs-weight", "distance " + c.distance + " does not use it (fs does)");
  if(c.distance != "diffusion") note("--eigenpairs", "distance " + c.distance + " does not use them (diffusion does)");
  if(c.method == "kinematic") {
    note("--cutoff", "kinematic refines its boundaries at concavities, not at constrictions");
    note("--concavity", "kinematic refines its boundaries at concavities, not at constrictions");
    note("--constriction-rule", "kinematic refines its boundaries at concavities, not at constrictions");
    for(const char* option :
        {"--connected-parts", "--merge-parts", "--minimum-part-area", "--merge-rule", "--junction-boundaries"})
      note(option, "kinematic labels each frame's regions as its interval graph gives them");
  }
  if(!c.refine && c.method != "kinematic") {
    note("--cutoff", "the skeleton is not refined at constrictions (see --refine)");
    note("--constriction-rule", "the skeleton is not refined at constrictions (see --refine)");
    note("--concavity", "concavity curves come from the refinement, which is off (see --refine)");
  }
  return notes;
}

template <class Mesh>
int run(const Options& o)
{
  const auto start = std::chrono::steady_clock::now();
  Mesh mesh;
  Input_numbering input;
  RS::Soup_repair repair;
  if(o.repair) {
    const RS::IO::Read_mesh_info info = RS::IO::read_polygon_soup(o.mesh, input.points, input.polygons);
    for(const std::string& w : info.warnings) print_error("warning: " + w);
    std::vector<Input_numbering::Point> points = input.points;
    std::vector<std::vector<std::size_t> > polygons = input.polygons;
    repair = RS::repair_triangle_soup(points, polygons);
    for(const std::string& change : repair.changes) print_error("repair: " + change);
    RS::IO::triangle_soup_to_mesh(points, polygons, mesh, o.mesh + " (repaired)");
    input.repair = &repair;
  } else {
    const RS::IO::Read_mesh_info info = RS::IO::read_mesh(o.mesh, mesh);
    for(const std::string& w : info.warnings) print_error("warning: " + w);
  }
  std::vector<std::pair<std::string, double> > timings(1, {"read", seconds_since(start)});
  const Mesh_summary summary = summarize(mesh);

  const bool show_progress =
    !o.quiet && (o.progress == 1 || (o.progress == -1 && isatty(2) && summary.vertices > 100000));
  if(o.method == "lai") return run_feature_classification(o, mesh, summary, input, timings);
  const Composition c = composition_of(o);
  const RS::Progress_callback progress = show_progress ? progress_printer() : RS::Progress_callback();
  Json frames; // --method kinematic: one object per frame (kinematic_run.h)
  auto compute = [&]() {
    if(o.method == "kinematic")
      return run_kinematic(o, c, mesh, input, progress, timings, frames, [](const std::string& w) { print_error("warning: " + w); });
    const auto distance_start = std::chrono::steady_clock::now();
    const Any_distance distance = make_distance(c.distance, mesh, c.fs_weight, o.eigenpairs);
    timings.emplace_back("distance_setup", seconds_since(distance_start));
    RS::Skeleton_result<Mesh> r = run_composition(mesh, c, distance, RS::parameters::progress(progress));
    timings.insert(timings.end(), r.timings.begin(), r.timings.end());
    return r;
  };
  const RS::Skeleton_result<Mesh> r = compute();

  const auto write_start = std::chrono::steady_clock::now();
  // Outputs in the input's numbering (see input_numbering.h).
  if(!o.segmentation.empty()) RS::IO::write_segmentation(o.segmentation, input.input_face_parts(r.face_node, r.vertex_node));
  if(!o.function.empty()) write_function(o.function, input, r.function);
  if(!o.ply.empty()) {
    if(o.repair) {
      std::vector<std::size_t> highlighted;
      for(auto v : r.feature_points) highlighted.push_back(input.input_vertex(std::size_t(get(r.vertex_index_map, v))));
      RS::IO::write_ply_soup_with_vertex_parts(o.ply, input.points, input.polygons,
                                               input.input_vertex_parts(r.vertex_node), highlighted);
    } else {
      RS::IO::write_ply_with_vertex_parts(o.ply, mesh, r.vertex_node_map(), r.feature_points);
    }
  }
  if(!o.polylines.empty()) RS::IO::write_skeleton_polylines(o.polylines, r.skeleton);
  if(!o.concavity.empty()) {
    std::map<std::size_t, std::size_t> curve_of_node;
    for(std::size_t i = 0; i < r.concavity_curves.size(); ++i) curve_of_node[r.concavity_curves[i].reeb_node] = i;
    std::vector<std::vector<typename RS::Skeleton_result<Mesh>::vertex_descriptor> > cuts(r.concavity_curves.size());
    for(const auto& k : r.constrictions) cuts[curve_of_node[k.reeb_node]].push_back(k.vertex);
    RS::IO::write_concavity_curves(o.concavity, r.concavity_curves, cuts);
  }
  timings.emplace_back("write", seconds_since(write_start));
  if(!o.json.empty()) {
    Json doc = result_json<Mesh>(summary, c, o, r, input, timings);
    if(!frames.is_null()) doc["frames"] = frames;
    RS::IO::internal::write_file(o.json, [&](std::ostream& os) { write_json_document(os, doc); });
  }

  if(!o.quiet) {
    const auto& sk = r.skeleton;
    std::cout << "reeb_skeleton: " << o.mesh << "\n"
              << "  mesh: " << summary.vertices << " vertices, " << summary.faces << " faces, "
              << summary.components << " component(s), " << summary.boundary_loops << " boundary loop(s), genus "
              << summary.genus << "\n"
              << "  method " << c.method << ": features " << c.features << ", distance " << c.distance << ", graph "
              << c.graph;
    if(c.features == "crossed") std::cout << ", epsilon " << o.epsilon;
    if(c.refine && c.method != "kinematic") std::cout << ", cutoff " << o.cutoff;
    if(c.method == "kinematic") std::cout << ", " << o.meshes.size() << " frame(s), eigenpairs " << o.eigenpairs;
    std::cout << "\n  feature points: " << r.feature_points.size() << "\n"
              << "  " << (c.graph == "rings" ? "ring expansion graph: " : c.graph == "intervals" ? "interval graph: " : "dual Reeb graph: ") << r.reeb_graph_nodes
              << " nodes\n"
              << "  " << (c.refine ? "refined skeleton: " : "skeleton: ") << num_vertices(sk) << " nodes, "
              << num_edges(sk) << " arcs, " << RS::number_of_independent_cycles(sk) << " cycle(s), "
              << RS::leaves(sk).size() << " leaves\n";
    if(c.refine && c.method != "kinematic") std::cout << "  constrictions: " << r.constrictions.size() << "\n";
    std::cout << "  time:";
    double total = 0.;
    for(const auto& t : timings) {
      std::printf(" %s %.3f s,", t.first.c_str(), t.second);
      total += t.second;
    }
    std::printf(" total %.3f s\n", total);
    std::fflush(stdout);
    if(std::ferror(stdout)) {
      print_error("cannot write the summary to the standard output");
      return 1;
    }
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  Options o;
  try {
    o = parse_options(argc, argv);
    if(!o.help) check_output_paths(o);
  } catch(const Usage_error& e) {
    print_error(std::string(e.what()) + " (see --help)");
    return 2;
  }
  if(o.help) {
    std::cout << o.help_text;
    return 0;
  }
  if(o.method != "lai")
    for(const std::string& note : ignored_options(o, composition_of(o))) print_error("note: " + note);
  if(o.method == "lai" && o.was_given("--function")) print_error("note: --function is ignored: lai has no mapping function");
  try {
    return o.mesh_type == "polyhedron" ? run<Polyhedron>(o) : run<Surface_mesh>(o);
  } catch(const RS::Bad_input& e) {
    const RS::Input_problem p = e.problem();
    const bool repairable = p == RS::Input_problem::isolated_vertex || p == RS::Input_problem::degenerate_face ||
                            p == RS::Input_problem::non_manifold_vertex || p == RS::Input_problem::non_manifold_edge ||
                            p == RS::Input_problem::non_orientable;
    const bool fixable = !o.repair && repairable && repair_would_fix(o.mesh);
    print_error(o.mesh + ": " + e.what() + (fixable ? " (--repair would fix it)" : ""));
  } catch(const RS::IO::Write_error& e) {
    print_error(e.what());
  } catch(const CGAL::Failure_exception& e) {
    print_error(o.mesh + ": CGAL " + e.library() + " failure: " + e.message() + " (" + e.expression() + ")");
  } catch(const std::bad_alloc&) {
    print_error(o.mesh + ": out of memory");
  } catch(const std::exception& e) {
    print_error(o.mesh + ": error: " + e.what());
  }
  return 1;
}
