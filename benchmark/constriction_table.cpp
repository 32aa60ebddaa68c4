// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tables 1 and 2 of Tierny et al. 2006 on the articulated meshes of the
// shared collection: feature points, nodes of the dual Reeb graph,
// constrictions and parts for the cutoffs f = 3, 5, 10, 15 (Table 1), and the
// time per stage at f = 10 (Table 2), next to the paper's figures.
//
//   constriction_table [SHARED_DATA_DIR]
//
// One JSON line per mesh ({"bench":"constriction_table",...}; meshes that
// fail the input checks get a "skipped" line with the reason), then a summary
// table.  Single-threaded.

#include "benchmark_support.h"

#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/enhanced_topological_skeleton.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace {

namespace RS = Reeb_skeleton;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

const std::array<std::size_t, 4> cutoffs = {{3, 5, 10, 15}};

/// A row of the paper (Tables 1 and 2; 3 GHz Pentium 4, 2006).
struct Paper_row
{
  const char* model;
  const char* ours; // the mesh of the collection compared with it
  std::size_t faces, feature_points;
  std::array<std::size_t, 4> constrictions; // f = 3, 5, 10, 15
  double seconds;
};
const std::array<Paper_row, 3> paper = {{{"Humanoid", "human_smpl_man.off", 1900, 19, {{4, 8, 9, 12}}, 0.5},
                                         {"Horse", "horse_cyberware.off", 20000, 10, {{11, 11, 11, 12}}, 12.},
                                         {"Hand", "hand_closed.off", 50000, 6, {{5, 8, 11, 12}}, 75.}}};

struct Row
{
  std::string mesh;
  std::size_t vertices = 0, faces = 0, feature_points = 0, reeb_nodes = 0;
  std::array<std::size_t, 4> constrictions{}, parts{};
  double closed_fraction = 0., seconds = 0.;
  std::vector<std::pair<std::string, double> > timings; // at f = 10
};

double total(const std::vector<std::pair<std::string, double> >& t)
{
  double s = 0.;
  for(const auto& x : t) s += x.second;
  return s;
}

bool run(const std::string& dir, const std::string& file, Row& row)
{
  Mesh m;
  try {
    RS::IO::read_mesh(dir + "/" + file, m);
  } catch(const RS::Bad_input& e) {
    std::printf("{\"bench\":\"constriction_table\",\"mesh\":\"%s\",\"skipped\":\"%s\"}\n", file.c_str(),
                RS::benchmark::json_escape(e.what()).c_str());
    std::fflush(stdout);
    return false;
  }
  row.mesh = file;
  row.vertices = num_vertices(m), row.faces = num_faces(m);
  for(std::size_t i = 0; i < cutoffs.size(); ++i) {
    const auto r = RS::enhanced_topological_skeleton(m, RS::parameters::cutoff_frequency(cutoffs[i]));
    row.constrictions[i] = r.constrictions.size();
    row.parts[i] = num_vertices(r.skeleton);
    if(cutoffs[i] != 10) continue;
    row.feature_points = r.feature_points.size();
    row.reeb_nodes = r.reeb_graph_nodes;
    row.timings = r.timings;
    row.seconds = total(r.timings);
    // Closed contours (paper 7.1, with the relaxation of doc/contour_sweep.md)
    // per swept vertex: the samples of the concavity curves.
    std::size_t closed = 0;
    for(const auto& c : r.concavity_curves) closed += c.raw.size();
    row.closed_fraction = double(closed) / double(row.vertices);
  }
  std::printf("{\"bench\":\"constriction_table\",\"mesh\":\"%s\",\"V\":%zu,\"F\":%zu,\"feature_points\":%zu,"
              "\"reeb_nodes\":%zu,\"closed_contour_fraction\":%.4f",
              file.c_str(), row.vertices, row.faces, row.feature_points, row.reeb_nodes, row.closed_fraction);
  for(const char* what : {"constrictions", "parts"}) {
    std::printf(",\"%s\":{", what);
    for(std::size_t i = 0; i < cutoffs.size(); ++i)
      std::printf("%s\"f%zu\":%zu", i ? "," : "", cutoffs[i],
                  std::string(what) == "parts" ? row.parts[i] : row.constrictions[i]);
    std::printf("}");
  }
  std::printf(",\"timings_f10\":{");
  for(std::size_t i = 0; i < row.timings.size(); ++i)
    std::printf("%s\"%s\":%.6f", i ? "," : "", row.timings[i].first.c_str(), row.timings[i].second);
  std::printf("},\"seconds_f10\":%.6f}\n", row.seconds);
  std::fflush(stdout);
  return true;
}

} // namespace

int main(int argc, char** argv)
{
  const std::string shared = argc > 1 ? argv[1] : REEB_SKELETON_SHARED_DIR;
  RS::benchmark::print_build_line();
  const std::string dir = shared + "/articulated";
  const std::vector<std::string> files = RS::benchmark::mesh_files_in(dir, false);
  if(files.empty()) {
    std::printf("# no meshes in '%s': skipped (pass the shared data directory as argv[1])\n", dir.c_str());
    return 0;
  }
  std::vector<Row> rows;
  for(const std::string& f : files) {
    Row row;
    if(run(dir, f, row)) rows.push_back(row);
  }

  std::printf("\nTable 1 / Table 2 (constrictions for cutoff f = 3 / 5 / 10 / 15; time: whole pipeline at f = 10, "
              "one core)\n\n");
  std::printf("| mesh                     |     F | feat. pts | Reeb nodes | constrictions f=3/5/10/15 |"
              " parts f=10 | closed contours | time s |\n");
  std::printf("|--------------------------|-------|-----------|------------|---------------------------|"
              "------------|-----------------|--------|\n");
  for(const Row& r : rows)
    std::printf("| %-24s | %5zu | %9zu | %10zu | %5zu / %3zu / %3zu / %3zu   | %10zu | %14.1f%% | %6.3f |\n",
                r.mesh.c_str(), r.faces, r.feature_points, r.reeb_nodes, r.constrictions[0], r.constrictions[1],
                r.constrictions[2], r.constrictions[3], r.parts[2], 100. * r.closed_fraction, r.seconds);

  std::printf("\nNext to the paper (its meshes are not these: same kind of model, other mesh):\n\n");
  std::printf("| paper model | paper F | ours                 | our F | feat. pts paper/ours | constrictions paper f=3/5/10/15 "
              "| ours f=3/5/10/15   | time paper / ours |\n");
  std::printf("|-------------|---------|----------------------|-------|----------------------|"
              "---------------------------------|--------------------|-------------------|\n");
  for(const Paper_row& p : paper) {
    const auto it = std::find_if(rows.begin(), rows.end(), [&](const Row& r) { return r.mesh == p.ours; });
    if(it == rows.end()) continue;
    std::printf("| %-11s | %7zu | %-20s | %5zu | %9zu / %-8zu | %6zu / %2zu / %2zu / %2zu           "
                "| %3zu / %2zu / %2zu / %2zu  | %5.1f s / %.3f s |\n",
                p.model, p.faces, p.ours, it->faces, p.feature_points, it->feature_points, p.constrictions[0],
                p.constrictions[1], p.constrictions[2], p.constrictions[3], it->constrictions[0],
                it->constrictions[1], it->constrictions[2], it->constrictions[3], p.seconds, it->seconds);
  }

  std::printf("\nTime per stage at f = 10 (seconds):\n\n| mesh                     |");
  std::vector<std::string> stages;
  for(const Row& r : rows)
    for(const auto& t : r.timings)
      if(std::find(stages.begin(), stages.end(), t.first) == stages.end()) stages.push_back(t.first);
  for(const std::string& s : stages) std::printf(" %-16s |", s.c_str());
  std::printf("\n|--------------------------|");
  for(std::size_t i = 0; i < stages.size(); ++i) std::printf("------------------|");
  std::printf("\n");
  for(const Row& r : rows) {
    std::printf("| %-24s |", r.mesh.c_str());
    for(const std::string& s : stages) {
      double v = 0.;
      for(const auto& t : r.timings)
        if(t.first == s) v = t.second;
      std::printf(" %16.4f |", v);
    }
    std::printf("\n");
  }
  return 0;
}
