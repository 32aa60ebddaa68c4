// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Every composition of the three policies, feature points (crossed extrema |
// Tailor regions) x distance (edge Dijkstra | heat | exact | ring) x graph
// builder (contours | rings), on the meshes of the shared collection's
// articulated/ and topology/ folders.  Everything runs through the methods'
// `compose_skeleton` chain (tools/composition.h), without refinement, so that
// the graphs themselves are compared.
//
//   variant_benchmark [SHARED_DATA_DIR] [--exact-max-vertices N] [--only SUBSTRING]
//
// One JSON line per mesh and composition:
//   {"bench":"variant","mesh":...,"V":...,"genus":...,"features":...,"distance":...,"graph":...,
//    "feature_points":...,"nodes":...,"arcs":...,"leaves":...,"cycles":...,"cycles_ok":...,
//    "moved":{...the same counts after a random rotation, translation and scaling...},
//    "rigid_identical":...,"rigid_stability":...,
//    "sheared":{...the same after a shear...},"shear_identical":...,"shear_stability":...,
//    "seconds":{stage:...}}
// ("skipped" lines for unreadable meshes and for exact geodesics above
// N vertices, default 15000: they are super-linear), then two tables in
// markdown: per composition, and per mesh.
// stability = 1 - max over feature points, nodes, leaves, cycles of |a - b| / max(a, b, 1).
// The shear tests Mortara and Patane's claim: with the ring distance the graph
// depends on the connectivity and the feature points only.
// Single-threaded: every figure is one core.

#include "benchmark_support.h"

#include "../tools/composition.h"
#include "../tools/mesh_summary.h"
#include "mesh_transforms.h"
#include "procedural_shapes.h"

#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/skeleton_topology.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace {

namespace RS = Reeb_skeleton;
namespace T = Reeb_skeleton::testing;
namespace CLI = reeb_skeleton_cli;
using T::operator*;
typedef T::Kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

const char* const feature_names[] = {"crossed", "tailor"};
const char* const distance_names[] = {"dijkstra", "heat", "exact", "ring"};
const char* const graph_names[] = {"contours", "rings"};

double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Counts
{
  std::size_t feature_points = 0, nodes = 0, arcs = 0, leaves = 0, cycles = 0;
  bool operator==(const Counts& o) const
  {
    return feature_points == o.feature_points && nodes == o.nodes && leaves == o.leaves && cycles == o.cycles;
  }
};

template <class Result>
Counts counts_of(const Result& r)
{
  Counts c;
  c.feature_points = r.feature_points.size();
  c.nodes = num_vertices(r.skeleton);
  c.arcs = num_edges(r.skeleton);
  c.leaves = RS::leaves(r.skeleton).size();
  c.cycles = RS::number_of_independent_cycles(r.skeleton);
  return c;
}

double stability(const Counts& a, const Counts& b)
{
  double worst = 0.;
  auto d = [&](std::size_t x, std::size_t y) {
    const double m = std::max<double>({double(x), double(y), 1.});
    worst = std::max(worst, std::abs(double(x) - double(y)) / m);
  };
  d(a.feature_points, b.feature_points), d(a.nodes, b.nodes), d(a.leaves, b.leaves), d(a.cycles, b.cycles);
  return 1. - worst;
}

std::string counts_json(const Counts& c)
{
  char buf[256];
  std::snprintf(buf, sizeof buf, "\"feature_points\":%zu,\"nodes\":%zu,\"arcs\":%zu,\"leaves\":%zu,\"cycles\":%zu",
                c.feature_points, c.nodes, c.arcs, c.leaves, c.cycles);
  return buf;
}

/// What the tables gather.
struct Outcome
{
  bool run = false;
  Counts counts;
  bool cycles_ok = false, identical = false, shear_identical = false;
  double stability = 0., shear_stability = 0., seconds = 0.;
};

struct Mesh_row
{
  std::string name;
  std::size_t vertices = 0;
  long genus = 0;
  std::map<std::string, Outcome> outcome; // by composition key
};

std::string key_of(const std::string& f, const std::string& d, const std::string& g) { return f + "/" + d + "/" + g; }

std::string short_key(const std::string& f, const std::string& d, const std::string& g)
{
  return std::string(1, char(std::toupper(f[0]))) + char(std::toupper(d[0])) + char(std::toupper(g[0]));
}

void benchmark(const std::string& name, const std::string& path, std::size_t exact_max, std::vector<Mesh_row>& rows)
{
  Mesh m;
  try {
    RS::IO::read_mesh(path, m);
  } catch(const RS::Bad_input& e) {
    std::printf("{\"bench\":\"variant\",\"mesh\":\"%s\",\"skipped\":\"%s\"}\n", name.c_str(), e.what());
    std::fflush(stdout);
    return;
  }
  const CLI::Mesh_summary summary = CLI::summarize(m);
  Mesh_row row;
  row.name = name, row.vertices = summary.vertices, row.genus = summary.genus;

  // The rigid motion: a random rotation, a translation by the mesh's size, a scaling.
  const auto box = CGAL::Polygon_mesh_processing::bbox(m);
  const double size = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                CGAL::square(box.zmax() - box.zmin()));
  Mesh moved = m;
  T::apply_affine(moved, 2.5 * T::random_rotation(std::uint32_t(7 + summary.vertices % 97)),
                  K::Vector_3(1.5 * size, -2. * size, 0.7 * size));
  Mesh sheared = m;
  T::apply_affine(sheared, T::shear_matrix(0.6, 0.3, 0.5), K::Vector_3(0., 0., 0.));

  for(const char* d : distance_names) {
    const std::string distance = d;
    if(distance == "exact" && summary.vertices > exact_max) {
      for(const char* f : feature_names)
        for(const char* g : graph_names)
          std::printf("{\"bench\":\"variant\",\"mesh\":\"%s\",\"V\":%zu,\"features\":\"%s\",\"distance\":\"exact\","
                      "\"graph\":\"%s\",\"skipped\":\"more than %zu vertices (--exact-max-vertices)\"}\n",
                      name.c_str(), summary.vertices, f, g, exact_max);
      std::fflush(stdout);
      continue;
    }
    double t = now();
    const CLI::Any_distance dist = CLI::make_distance(distance, m);
    const double setup = now() - t;
    const CLI::Any_distance dist_moved = CLI::make_distance(distance, moved);
    const CLI::Any_distance dist_sheared = CLI::make_distance(distance, sheared);
    for(const char* f : feature_names)
      for(const char* g : graph_names) {
        CLI::Composition c;
        c.features = f, c.distance = distance, c.graph = g;
        c.method = std::string(g) == "rings" ? "mortara" : "tierny"; // its defaults are overridden anyway
        c.refine = 0;
        t = now();
        const auto r = CLI::run_composition(m, c, dist, RS::parameters::default_values());
        const double total = now() - t + setup;
        const auto rm = CLI::run_composition(moved, c, dist_moved, RS::parameters::default_values());
        const auto rs = CLI::run_composition(sheared, c, dist_sheared, RS::parameters::default_values());
        Outcome o;
        o.run = true;
        o.counts = counts_of(r);
        const Counts cm = counts_of(rm), cs = counts_of(rs);
        o.cycles_ok = long(o.counts.cycles) == summary.genus;
        o.identical = cm == o.counts;
        o.stability = stability(o.counts, cm);
        o.shear_identical = cs == o.counts;
        o.shear_stability = stability(o.counts, cs);
        o.seconds = total;
        row.outcome[key_of(f, distance, g)] = o;

        std::string stages = "\"distance_setup\":" + std::to_string(setup);
        for(const auto& s : r.timings) stages += ",\"" + s.first + "\":" + std::to_string(s.second);
        stages += ",\"total\":" + std::to_string(total);
        std::printf("{\"bench\":\"variant\",\"mesh\":\"%s\",\"V\":%zu,\"genus\":%ld,\"features\":\"%s\","
                    "\"distance\":\"%s\",\"graph\":\"%s\",%s,\"cycles_ok\":%s,\"moved\":{%s},\"rigid_identical\":%s,"
                    "\"rigid_stability\":%.4f,\"sheared\":{%s},\"shear_identical\":%s,\"shear_stability\":%.4f,"
                    "\"seconds\":{%s}}\n",
                    name.c_str(), summary.vertices, summary.genus, f, distance.c_str(), g,
                    counts_json(o.counts).c_str(), o.cycles_ok ? "true" : "false", counts_json(cm).c_str(),
                    o.identical ? "true" : "false", o.stability, counts_json(cs).c_str(),
                    o.shear_identical ? "true" : "false", o.shear_stability, stages.c_str());
        std::fflush(stdout);
      }
  }
  rows.push_back(std::move(row));
}

void print_tables(const std::vector<Mesh_row>& rows)
{
  std::printf("\n| composition (features/distance/graph) | meshes | cycles = genus | rigid: identical | "
              "rigid: mean stability | shear: identical | shear: mean stability | mean feature points | mean nodes | "
              "mean leaves | mean leaves - feature points | median seconds |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for(const char* f : feature_names)
    for(const char* d : distance_names)
      for(const char* g : graph_names) {
        const std::string k = key_of(f, d, g);
        std::size_t n = 0, ok = 0, same = 0, shear_same = 0;
        double stab = 0., shear_stab = 0., leaves = 0., fp = 0., extra = 0., nodes = 0.;
        std::vector<double> secs;
        for(const Mesh_row& r : rows) {
          const auto it = r.outcome.find(k);
          if(it == r.outcome.end()) continue;
          const Outcome& o = it->second;
          ++n, ok += o.cycles_ok, same += o.identical, shear_same += o.shear_identical;
          shear_stab += o.shear_stability;
          stab += o.stability, leaves += double(o.counts.leaves), fp += double(o.counts.feature_points);
          nodes += double(o.counts.nodes);
          extra += double(o.counts.leaves) - double(o.counts.feature_points);
          secs.push_back(o.seconds);
        }
        if(n == 0) continue;
        std::sort(secs.begin(), secs.end());
        std::printf("| %s (%s) | %zu | %zu/%zu | %zu/%zu | %.3f | %zu/%zu | %.3f | %.1f | %.1f | %.1f | %+.2f "
                    "| %.3f |\n",
                    k.c_str(), short_key(f, d, g).c_str(), n, ok, n, same, n, stab / double(n), shear_same, n,
                    shear_stab / double(n), fp / double(n), nodes / double(n), leaves / double(n),
                    extra / double(n), secs[secs.size() / 2]);
      }

  // Per mesh: feature points / leaves / cycles, '!' when cycles != genus,
  // '~' when a rigid motion changes the counts, '^' when a shear does.
  std::printf("\nper mesh: feature points/leaves/cycles; ! cycles != genus, ~ changed by the rigid motion, "
              "^ changed by the shear, - skipped\n\n"
              "| mesh | V | genus |");
  for(const char* f : feature_names)
    for(const char* d : distance_names)
      for(const char* g : graph_names) std::printf(" %s |", short_key(f, d, g).c_str());
  std::printf("\n|---|---|---|");
  for(int i = 0; i < 16; ++i) std::printf("---|");
  std::printf("\n");
  for(const Mesh_row& r : rows) {
    std::printf("| %s | %zu | %ld |", r.name.c_str(), r.vertices, r.genus);
    for(const char* f : feature_names)
      for(const char* d : distance_names)
        for(const char* g : graph_names) {
          const auto it = r.outcome.find(key_of(f, d, g));
          if(it == r.outcome.end()) {
            std::printf(" - |");
            continue;
          }
          const Outcome& o = it->second;
          std::printf(" %zu/%zu/%zu%s%s%s |", o.counts.feature_points, o.counts.leaves, o.counts.cycles,
                      o.cycles_ok ? "" : "!", o.identical ? "" : "~", o.shear_identical ? "" : "^");
        }
    std::printf("\n");
  }
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  std::string shared = REEB_SKELETON_SHARED_DIR, only;
  std::size_t exact_max = 15000;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--exact-max-vertices" && i + 1 < argc) exact_max = std::size_t(std::stoul(argv[++i]));
    else if(a == "--only" && i + 1 < argc) only = argv[++i];
    else shared = a;
  }
  RS::benchmark::print_build_line();
  std::vector<Mesh_row> rows;
  for(const char* category : {"articulated", "topology"}) {
    const std::string dir = shared + "/" + category;
    for(const std::string& f : RS::benchmark::mesh_files_in(dir)) {
      const std::string name = std::string(category) + "/" + f;
      if(!only.empty() && name.find(only) == std::string::npos) continue;
      benchmark(name, dir + "/" + f, exact_max, rows);
    }
  }
  print_tables(rows);
}
