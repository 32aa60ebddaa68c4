// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature classification (paper 003) per mesh: region counts by kind, the
// sharp-edge scores on CAD models, time per stage, and two CGAL peers in the
// same run: `Monge_via_jet_fitting` (2-ring, degree 2, every vertex) against
// the integral invariants at three radii (goal: within 1x; the best of three
// interleaved runs of each), and
// `isotropic_remeshing` at the same vertex count and iteration count against
// the fs isotropic remeshing (goal: within 3x).  One JSON object per line.
//
//   feature_benchmark [mesh.off ...]
// Each line also gives the share of the vertices the invariants were
// measured at per radius (`invariant_centres`; 1 = every vertex).
// Without meshes: the CAD and articulated shapes of the shared collection.

#ifndef REEB_SKELETON_SHARED_DIR
#define REEB_SKELETON_SHARED_DIR "../shared/data"
#endif

#include "benchmark_support.h"

#include <Reeb_skeleton/Curvature/Integral_invariants.h>
#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/Remeshing/fs_isotropic_remeshing.h>
#include <Reeb_skeleton/classify_features.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <feature_scores.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace RS = Reeb_skeleton;
namespace PMP = CGAL::Polygon_mesh_processing;
using RS::benchmark::seconds_since;

namespace {

// The 2-ring of every vertex fitted by a degree-2 jet (CGAL's Monge form).
double jet_fitting_seconds(const Mesh& m)
{
  typedef CGAL::Monge_via_jet_fitting<K> Monge;
  const auto start = std::chrono::steady_clock::now();
  std::vector<char> seen(num_vertices(m), 0);
  std::vector<Mesh::Vertex_index> all, ring, next;
  std::vector<K::Point_3> points;
  double sink = 0.;
  for(auto v : vertices(m)) {
    all.assign(1, v), ring.assign(1, v);
    seen[v] = 1;
    for(int k = 0; k < 2; ++k) {
      next.clear();
      for(auto u : ring)
        for(auto w : CGAL::vertices_around_target(halfedge(u, m), m))
          if(!seen[w]) seen[w] = 1, next.push_back(w), all.push_back(w);
      ring.swap(next);
    }
    points.clear();
    for(auto u : all) points.push_back(m.point(u)), seen[u] = 0;
    if(points.size() < 6) continue;
    Monge monge;
    sink += monge(points.begin(), points.end(), 2, 2).principal_curvatures(0);
  }
  const double t = seconds_since(start);
  return std::isfinite(sink) ? t : t; // the sum keeps the fits from being optimised away
}

} // namespace

int main(int argc, char** argv)
{
  RS::benchmark::print_build_line();
  std::vector<std::string> files;
  for(int i = 1; i < argc; ++i) files.push_back(argv[i]);
  if(files.empty()) {
    for(const std::string& dir : {"cad", "articulated"}) {
      const std::string path = std::string(REEB_SKELETON_SHARED_DIR) + "/" + dir;
      for(const std::string& f : RS::benchmark::mesh_files_in(path, false)) files.push_back(path + "/" + f);
    }
    files.push_back(std::string(REEB_SKELETON_SHARED_DIR) + "/segmentation/off/121.off");
  }
  for(const std::string& file : files) {
    Mesh m;
    try {
      RS::IO::read_mesh(file, m);
    } catch(const RS::Bad_input& e) {
      std::cout << "{\"mesh\": \"" << RS::benchmark::json_escape(file) << "\", \"skipped\": \""
                << RS::benchmark::json_escape(e.what()) << "\"}" << std::endl;
      continue;
    }
    const bool cad = file.find("/cad/") != std::string::npos;
    // Stage 1: the invariants alone (three radii), against jet fitting: the
    // best of three runs of each, interleaved.  One run of either swings by
    // 20 - 40 % with the load of a shared machine, and a swing of one peer
    // alone moved the ratio by as much; the minimum of each is the stable figure.
    std::unique_ptr<const RS::Integral_invariants<Mesh> > kept;
    double t_invariants = std::numeric_limits<double>::infinity(), t_jet = t_invariants;
    auto start = std::chrono::steady_clock::now();
    for(int run = 0; run < 3; ++run) {
      start = std::chrono::steady_clock::now();
      kept = std::make_unique<const RS::Integral_invariants<Mesh> >(m);
      t_invariants = (std::min)(t_invariants, seconds_since(start));
      t_jet = (std::min)(t_jet, jet_fitting_seconds(m));
    }
    const RS::Integral_invariants<Mesh>& invariants = *kept;
    // Stage 2: the whole classification (its own invariants included).
    start = std::chrono::steady_clock::now();
    const auto c = RS::classify_features(m);
    const double t_classify = seconds_since(start);
    // Stage 3: fs remeshing at the input's mean edge length, against CGAL's at the same vertex count.
    double mean_edge = 0.;
    for(auto e : edges(m)) mean_edge += std::sqrt(CGAL::squared_distance(m.point(source(halfedge(e, m), m)), m.point(target(halfedge(e, m), m))));
    mean_edge /= double(num_edges(m));
    Mesh fs;
    start = std::chrono::steady_clock::now();
    RS::fs_isotropic_remeshing(m, mean_edge / c.unit_length, fs, RS::parameters::number_of_iterations(5u));
    const double t_fs = seconds_since(start);
    // CGAL's uniform length for the same vertex count: area ~ sqrt(3)/2 l^2 per vertex.
    const double l_cgal = std::sqrt(2. * PMP::area(m) / (std::sqrt(3.) * double(num_vertices(fs))));
    Mesh uniform = m;
    start = std::chrono::steady_clock::now();
    PMP::isotropic_remeshing(faces(uniform), l_cgal, uniform, PMP::parameters::number_of_iterations(5));
    const double t_cgal = seconds_since(start);

    std::cout << "{\"mesh\": \"" << RS::benchmark::json_escape(file) << "\", \"vertices\": " << num_vertices(m)
              << ", \"regions\": {\"ridge\": " << c.count(RS::Feature_kind::ridge)
              << ", \"valley\": " << c.count(RS::Feature_kind::valley) << ", \"prong\": " << c.count(RS::Feature_kind::prong)
              << ", \"bridge\": " << c.count(RS::Feature_kind::bridge) << ", \"tunnel\": " << c.count(RS::Feature_kind::tunnel)
              << ", \"unknown\": " << c.count(RS::Feature_kind::unknown) << "}";
    if(cad) {
      const auto s = RS::testing::sharp_edge_scores(m, c, 30., 2. * c.radii.back());
      std::cout << ", \"cad\": {\"sharp_length_covered\": " << s.covered << ", \"smooth_area_featured\": " << s.smooth_featured
                << ", \"convex_in_ridges\": " << s.convex_in_ridges << ", \"concave_in_valleys\": " << s.concave_in_valleys << "}";
    }
    std::cout << ", \"seconds\": {";
    for(const auto& t : c.timings) std::cout << "\"" << t.first << "\": " << t.second << ", ";
    std::cout << "\"classify_features\": " << t_classify << ", \"integral_invariants_3_radii\": " << t_invariants
              << ", \"cgal_jet_fitting_2ring_deg2\": " << t_jet << ", \"fs_remeshing\": " << t_fs
              << ", \"cgal_isotropic_remeshing\": " << t_cgal << "}"
              << ", \"ratios\": {\"invariants_over_jet\": " << t_invariants / t_jet << ", \"fs_over_cgal_remeshing\": "
              << t_fs / t_cgal << "}, \"remeshed_vertices\": {\"fs\": " << num_vertices(fs) << ", \"cgal\": "
              << num_vertices(uniform) << "}";
    // The share of the vertices the invariants were measured at, per radius
    // (1 = exact; `invariant_sampling`).
    std::cout << ", \"invariant_centres\": [";
    for(std::size_t k = 0; k < invariants.radii().size(); ++k)
      std::cout << (k ? ", " : "") << double(invariants.number_of_centres(k)) / double(num_vertices(m));
    std::cout << "]}" << std::endl;
  }
  return 0;
}
