// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Time per stage of the main method, against one multi-source edge Dijkstra
// on the same mesh in the same run (the baseline), on the meshes of the
// shared collection and on a procedural star at ~10k, ~100k and ~1M faces.
//
//   pipeline_benchmark [SHARED_DATA_DIR] [--quick] [--stars-only] [--runs N]
//
// Prints one JSON line per mesh and stage, then one summary line per mesh:
//   {"bench":"pipeline","mesh":...,"V":...,"F":...,"stage":...,"seconds":...}
//   {"bench":"pipeline_summary","mesh":...,"sweep_over_dijkstra":...,
//    "refinement_over_sweep":...,"curvature_over_sweep":...,"pipeline_seconds":...,
//    "pipeline_per_nlogn_ns":...,"compute_per_nlogn_ns":...,"bgl_over_array_dijkstra":...}
// "pipeline" is read + feature points + mapping function + sweep + graph;
// "compute" the same without the read.  The goal of issue 10 is
//   "refined_over_cgal_read_dijkstra": (read + the whole refined method with
//   its defaults: persistent extrema, narrowing constrictions, connected
//   parts, wall clock of the call) / (CGAL's OFF reader into a Surface_mesh +
//   one single-source edge Dijkstra over the package's arrays), all measured
//   in the same run; "literal_refined_over_cgal_read_dijkstra" the same with
//   the paper's rules (1-ring extrema, concavity minima, the sweep's regions),
//   "junctions_refined_over_cgal_read_dijkstra" the defaults with
//   junction_boundaries(true).
// `--stars-only` skips the shared collection.
// Single-threaded: every figure is one core.  Below 200k vertices every time
// (the read too) is the best of three runs, above it of one; `--runs N`
// makes it N everywhere (on a shared machine a single run of the 1M-face
// star moved the goal's ratio by 0.4 between two runs).

#include "benchmark_support.h"

#include "mesh_transforms.h"
#include "procedural_shapes.h"

#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/enhanced_topological_skeleton.h>
#include <Reeb_skeleton/internal/Graph_distances.h>
#include <Reeb_skeleton/skeleton_topology.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace {

namespace RS = Reeb_skeleton;
namespace T = Reeb_skeleton::testing;
typedef T::Kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void line(const std::string& mesh, const Mesh& m, const std::string& stage, double seconds, const std::string& extra = "")
{
  std::printf("{\"bench\":\"pipeline\",\"mesh\":\"%s\",\"V\":%zu,\"F\":%zu,\"stage\":\"%s\",\"seconds\":%.6f%s}\n",
              mesh.c_str(), std::size_t(num_vertices(m)), std::size_t(num_faces(m)), stage.c_str(), seconds,
              extra.c_str());
  std::fflush(stdout);
}

/// a / b as JSON (null when b is not a number: no OFF file to read with CGAL).
std::string json_ratio(double a, double b)
{
  if(!std::isfinite(a / b)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", a / b);
  return buf;
}

double stage(const std::vector<std::pair<std::string, double> >& timings, const std::string& name)
{
  for(const auto& t : timings)
    if(t.first == name) return t.second;
  return 0.;
}

/// Every stage's best time over `runs` runs of `run()` (the result of the
/// first run, with those times): a stage of a few milliseconds is at the mercy
/// of the scheduler, and the ratios below compare such stages.
template <class Run>
auto best_of(int runs, Run run) -> decltype(run())
{
  auto best = run();
  for(int i = 1; i < runs; ++i) {
    const auto r = run();
    for(auto& t : best.timings) t.second = std::min(t.second, stage(r.timings, t.first));
  }
  return best;
}

/// BGL's Dijkstra on the Surface_mesh itself, from the same sources: the
/// reference that the package's array Dijkstra replaces.
double bgl_dijkstra(const Mesh& m, const std::vector<Mesh::Vertex_index>& sources)
{
  std::vector<double> d(num_vertices(m));
  std::vector<Mesh::Vertex_index> pred(num_vertices(m));
  auto vim = get(boost::vertex_index, m);
  auto weight = boost::make_function_property_map<Mesh::Edge_index>([&](Mesh::Edge_index e) {
    return std::sqrt(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m))));
  });
  const double t = now();
  boost::dijkstra_shortest_paths(m, sources.begin(), sources.end(),
                                 boost::make_iterator_property_map(pred.begin(), vim),
                                 boost::make_iterator_property_map(d.begin(), vim), weight, vim, std::less<double>(),
                                 boost::closed_plus<double>(), std::numeric_limits<double>::infinity(), 0.,
                                 boost::default_dijkstra_visitor());
  return now() - t;
}

/// `--runs N`: every time is the best of N runs (default: 3 below 200k vertices, else 1).
int forced_runs = 0;

void benchmark(const std::string& name, const std::string& path)
{
  Mesh m;
  const double t0 = now();
  try {
    RS::IO::read_mesh(path, m);
  } catch(const RS::Bad_input& e) {
    std::printf("{\"bench\":\"pipeline\",\"mesh\":\"%s\",\"skipped\":\"%s\"}\n", name.c_str(), e.what());
    return;
  }
  double read = now() - t0;
  const int runs = forced_runs > 0 ? forced_runs : (num_vertices(m) > 200000 ? 1 : 3);
  for(int i = 1; i < runs; ++i) { // the read is timed like the rest: best of `runs`
    Mesh again;
    const double t = now();
    RS::IO::read_mesh(path, again);
    read = std::min(read, now() - t);
  }
  line(name, m, "read", read);

  // The pipeline: feature points, mapping function, sweep, graph.
  const auto plain =
    best_of(runs, [&] { return RS::enhanced_topological_skeleton(m, RS::parameters::refine_constrictions(false)); });
  for(const auto& t : plain.timings) line(name, m, t.first, t.second);
  const double sweep_graph = stage(plain.timings, "sweep") + stage(plain.timings, "output");
  double pipeline = read;
  for(const auto& t : plain.timings) pipeline += t.second;
  line(name, m, "pipeline", pipeline,
       ",\"feature_points\":" + std::to_string(plain.feature_points.size()) +
         ",\"nodes\":" + std::to_string(num_vertices(plain.skeleton)) +
         ",\"arcs\":" + std::to_string(num_edges(plain.skeleton)) +
         ",\"cycles\":" + std::to_string(RS::number_of_independent_cycles(plain.skeleton)));

  // The enhanced skeleton: curvature, sweep with contour records, refinement.
  // "refinement" is what the constriction analysis adds to the sweep: the
  // recording of every contour during the sweep, and the constriction stage.
  const auto refined = best_of(runs, [&] { return RS::enhanced_topological_skeleton(m); });
  const double curvature = stage(refined.timings, "curvature");
  const double recording = std::max(0., stage(refined.timings, "sweep") - stage(plain.timings, "sweep"));
  const double refinement = stage(refined.timings, "refinement") + recording;
  line(name, m, "curvature", curvature);
  line(name, m, "refinement", refinement,
       ",\"contour_recording\":" + std::to_string(recording) +
         ",\"constriction_stage\":" + std::to_string(stage(refined.timings, "refinement")) +
         ",\"constrictions\":" + std::to_string(refined.constrictions.size()) +
         ",\"parts\":" + std::to_string(num_vertices(refined.skeleton)));

  // Baselines: one multi-source Dijkstra from the feature points.
  const RS::Mesh_arrays a = RS::make_mesh_arrays(m);
  std::vector<RS::Index> sources;
  for(auto v : plain.feature_points) sources.push_back(RS::Index(std::size_t(v)));
  std::vector<double> d;
  double dijkstra = std::numeric_limits<double>::infinity();
  for(int i = 0; i < runs; ++i) {
    const double t = now();
    RS::internal::edge_dijkstra(a, sources, d);
    dijkstra = std::min(dijkstra, now() - t);
  }
  line(name, m, "baseline_dijkstra", dijkstra);
  double bgl = std::numeric_limits<double>::infinity();
  for(int i = 0; i < runs; ++i) bgl = std::min(bgl, bgl_dijkstra(m, plain.feature_points));
  line(name, m, "baseline_bgl_dijkstra", bgl);

  // Issue 10's goal: the whole refined method against CGAL's OFF reader plus
  // one single-source edge Dijkstra, in the same run.
  double cgal_read = std::numeric_limits<double>::quiet_NaN();
  if(path.size() > 4 && path.compare(path.size() - 4, 4, ".off") == 0) {
    cgal_read = std::numeric_limits<double>::infinity();
    for(int i = 0; i < runs; ++i) {
      Mesh c;
      const double t = now();
      CGAL::IO::read_OFF(path, c);
      cgal_read = std::min(cgal_read, now() - t);
    }
    line(name, m, "baseline_cgal_read_off", cgal_read);
  }
  double one_dijkstra = std::numeric_limits<double>::infinity();
  for(int i = 0; i < runs; ++i) {
    const double t = now();
    RS::internal::edge_dijkstra(a, std::vector<RS::Index>{0}, d);
    one_dijkstra = std::min(one_dijkstra, now() - t);
  }
  line(name, m, "baseline_one_dijkstra", one_dijkstra);
  // Wall clock of the whole call (best of `runs`); its stages as the
  // fastest run gave them, prefixed by the rule set.
  auto wall = [&](const std::string& prefix, auto&& run) {
    double best = std::numeric_limits<double>::infinity();
    std::vector<std::pair<std::string, double> > timings;
    for(int i = 0; i < runs; ++i) {
      const double t = now();
      const auto r = run();
      const double w = now() - t;
      if(w < best) best = w, timings = r.timings;
    }
    for(const auto& t : timings) line(name, m, prefix + t.first, t.second);
    return best;
  };
  const double refined_wall = read + wall("refined_", [&] { return RS::enhanced_topological_skeleton(m); });
  namespace P = RS::parameters;
  const double literal_wall = read + wall("literal_", [&] {
    return RS::enhanced_topological_skeleton(m, P::extrema_rule(RS::Extrema_rule::literal)
                                                  .constriction_rule(RS::Constriction_rule::concavity)
                                                  .connected_parts(false));
  });
  const double junctions_wall =
    read + wall("junctions_", [&] { return RS::enhanced_topological_skeleton(m, P::junction_boundaries(true)); });
  line(name, m, "refined_pipeline", refined_wall);
  line(name, m, "literal_refined_pipeline", literal_wall);
  line(name, m, "junctions_refined_pipeline", junctions_wall);
  const double goal_baseline = cgal_read + one_dijkstra;

  const double n = double(num_vertices(m));
  std::printf("{\"bench\":\"pipeline_summary\",\"mesh\":\"%s\",\"V\":%zu,\"F\":%zu,\"sweep_over_dijkstra\":%.3f,"
              "\"refinement_over_sweep\":%.3f,\"curvature_over_sweep\":%.3f,\"pipeline_seconds\":%.4f,"
              "\"pipeline_per_nlogn_ns\":%.3f,\"compute_per_nlogn_ns\":%.3f,\"bgl_over_array_dijkstra\":%.3f,"
              "\"refined_over_cgal_read_dijkstra\":%s,\"literal_refined_over_cgal_read_dijkstra\":%s,"
              "\"junctions_refined_over_cgal_read_dijkstra\":%s}\n",
              name.c_str(), std::size_t(num_vertices(m)), std::size_t(num_faces(m)), sweep_graph / dijkstra,
              refinement / stage(plain.timings, "sweep"), curvature / stage(plain.timings, "sweep"), pipeline,
              1e9 * pipeline / (n * std::log2(n)), 1e9 * (pipeline - read) / (n * std::log2(n)), bgl / dijkstra,
              json_ratio(refined_wall, goal_baseline).c_str(), json_ratio(literal_wall, goal_baseline).c_str(),
              json_ratio(junctions_wall, goal_baseline).c_str());
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  std::string shared = REEB_SKELETON_SHARED_DIR;
  bool quick = false, stars_only = false;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--quick") quick = true;
    else if(a == "--stars-only") stars_only = true;
    else if(a == "--runs" && i + 1 < argc) forced_runs = std::max(1, std::atoi(argv[++i]));
    else shared = a;
  }
  RS::benchmark::print_build_line();

  // The procedural series: one shape at three sizes, read back from OFF.
  const std::vector<std::size_t> resolutions = quick ? std::vector<std::size_t>{72, 229}
                                                     : std::vector<std::size_t>{72, 229, 723};
  for(std::size_t res : resolutions) {
    const T::Soup s = T::star(5, res);
    const std::string path = "/tmp/reeb_skeleton_star5_" + std::to_string(res) + ".off";
    T::write_off(s, path);
    benchmark("star5_" + std::to_string(s.triangles.size() / 1000) + "k", path);
  }
  if(stars_only) return 0;
  for(const char* category : {"articulated", "topology", "segmentation/off", "cad", "large"}) {
    const std::string dir = shared + "/" + category;
    for(const std::string& f : RS::benchmark::mesh_files_in(dir)) benchmark(std::string(category) + "/" + f, dir + "/" + f);
  }
}
