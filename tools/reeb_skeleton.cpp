// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// reeb_skeleton MESH [options]: runs one method of the package on a mesh,
// prints a one-screen summary and writes the outputs asked for.

#include "cli_options.h"
#include "composition.h"
#include "mesh_summary.h"
#include "write_result_json.h"

#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/IO/write_concavity_curves.h>
#include <Reeb_skeleton/IO/write_ply.h>
#include <Reeb_skeleton/IO/write_polylines.h>
#include <Reeb_skeleton/IO/write_segmentation.h>
#include <Reeb_skeleton/skeleton_topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <cstdio>
#include <fstream>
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

/// Progress on stderr, one line per stage, overwritten in place on a terminal.
RS::Progress_callback progress_printer()
{
  const bool tty = isatty(2);
  return [tty](const std::string& stage, double fraction) {
    if(tty) std::fprintf(stderr, "\r%-20s %3.0f%%%s", stage.c_str(), 100. * fraction, fraction >= 1. ? "\n" : "");
    else if(fraction >= 1.) std::fprintf(stderr, "%s done\n", stage.c_str());
  };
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
  if(o.has_threshold) c.threshold = o.threshold;
  c.cutoff = o.cutoff;
  return c.resolved();
}

template <class Mesh>
int run(const Options& o)
{
  const auto start = std::chrono::steady_clock::now();
  Mesh mesh;
  RS::IO::read_mesh(o.mesh, mesh);
  std::vector<std::pair<std::string, double> > timings(1, {"read", seconds_since(start)});
  const Mesh_summary summary = summarize(mesh);

  const bool show_progress = !o.quiet && (o.progress == 1 || (o.progress == -1 && summary.vertices > 100000));
  const Composition c = composition_of(o);
  const auto distance_start = std::chrono::steady_clock::now();
  const Any_distance distance = make_distance(c.distance, mesh);
  timings.emplace_back("distance_setup", seconds_since(distance_start));
  const auto np = RS::parameters::progress(show_progress ? progress_printer() : RS::Progress_callback());
  const RS::Skeleton_result<Mesh> r = run_composition(mesh, c, distance, np);
  timings.insert(timings.end(), r.timings.begin(), r.timings.end());

  const auto write_start = std::chrono::steady_clock::now();
  if(!o.segmentation.empty()) RS::IO::write_segmentation(o.segmentation, r.face_node);
  if(!o.ply.empty()) RS::IO::write_ply_with_vertex_parts(o.ply, mesh, r.vertex_node_map(), r.feature_points);
  if(!o.polylines.empty()) RS::IO::write_skeleton_polylines(o.polylines, r.skeleton);
  if(!o.concavity.empty()) {
    std::map<std::size_t, std::size_t> curve_of_node;
    for(std::size_t i = 0; i < r.concavity_curves.size(); ++i) curve_of_node[r.concavity_curves[i].reeb_node] = i;
    std::vector<std::vector<typename RS::Skeleton_result<Mesh>::vertex_descriptor> > cuts(r.concavity_curves.size());
    for(const auto& c : r.constrictions) cuts[curve_of_node[c.reeb_node]].push_back(c.vertex);
    RS::IO::write_concavity_curves(o.concavity, r.concavity_curves, cuts);
  }
  timings.emplace_back("write", seconds_since(write_start));
  if(!o.json.empty()) {
    std::ofstream os(o.json);
    if(!os) throw RS::Bad_input(RS::Input_problem::unreadable_file, "cannot write " + o.json);
    write_result_json(os, mesh, summary, c, o, r, timings);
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
    if(c.refine) std::cout << ", cutoff " << o.cutoff;
    std::cout << "\n  feature points: " << r.feature_points.size() << "\n"
              << "  " << (c.graph == "rings" ? "ring expansion graph: " : "dual Reeb graph: ") << r.reeb_graph_nodes
              << " nodes\n"
              << "  " << (c.refine ? "refined skeleton: " : "skeleton: ") << num_vertices(sk) << " nodes, "
              << num_edges(sk) << " arcs, " << RS::number_of_independent_cycles(sk) << " cycle(s), "
              << RS::leaves(sk).size() << " leaves\n";
    if(c.refine) std::cout << "  constrictions: " << r.constrictions.size() << "\n";
    std::cout << "  time:";
    double total = 0.;
    for(const auto& t : timings) {
      std::printf(" %s %.3f s,", t.first.c_str(), t.second);
      total += t.second;
    }
    std::printf(" total %.3f s\n", total);
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  Options o;
  try {
    o = parse_options(argc, argv);
  } catch(const Usage_error& e) {
    std::cerr << "reeb_skeleton: " << e.what() << " (see --help)\n";
    return 2;
  }
  if(o.help) {
    std::cout << usage();
    return 0;
  }
  try {
    return o.mesh_type == "polyhedron" ? run<Polyhedron>(o) : run<Surface_mesh>(o);
  } catch(const RS::Bad_input& e) {
    std::cerr << "reeb_skeleton: " << o.mesh << ": " << e.what() << "\n";
    return 1;
  } catch(const std::exception& e) {
    std::cerr << "reeb_skeleton: " << o.mesh << ": error: " << e.what() << "\n";
    return 1;
  }
}
