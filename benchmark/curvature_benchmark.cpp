// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Costs of the curvature policies, and the evidence behind the default
// threshold of the Tailor feature regions: for each mesh, how many regions
// lie at a limb tip, taking the crossed-extrema feature points (Tierny et al.)
// as the tips.  One JSON object per mesh and line.
//
//   curvature_benchmark [--threads N] [mesh.off ...]
// Without meshes: the articulated shapes of the shared collection.

// Before the support header, whose default would be empty.
#ifndef REEB_SKELETON_SHARED_DIR
#define REEB_SKELETON_SHARED_DIR "../shared/data"
#endif

#include "benchmark_support.h"

#include <Reeb_skeleton/Curvature/Gaussian_curvature.h>
#include <Reeb_skeleton/Curvature/Mean_curvature.h>
#include <Reeb_skeleton/Curvature/Tailor_curvature.h>
#include <Reeb_skeleton/Feature_points/crossed_extrema_feature_points.h>
#include <Reeb_skeleton/Feature_points/curvature_feature_points.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace RS = Reeb_skeleton;
typedef RS::Index Index;

namespace {

using RS::benchmark::best_of;

} // namespace

int main(int argc, char** argv)
{
  int threads = 2;
  std::vector<std::string> files;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--threads" && i + 1 < argc) threads = std::atoi(argv[++i]);
    else files.push_back(a);
  }
  if(files.empty())
    for(const char* f : {"octopus_small", "hand_closed", "human_smpl_man", "cat_lowres", "camel", "armadillo",
                         "horse_cyberware"})
      files.push_back(std::string(REEB_SKELETON_SHARED_DIR) + "/articulated/" + f + ".off");
#ifdef NDEBUG
  const char* build = "NDEBUG";
#else
  const char* build = "assertions";
#endif

  for(const std::string& file : files) {
    Mesh m;
    if(!CGAL::IO::read_polygon_mesh(file, m) || num_faces(m) == 0) {
      std::cerr << "cannot read " << file << "\n";
      continue;
    }
    const double t_gauss = best_of(3, [&] { RS::Gaussian_curvature<Mesh> g(m); });
    const double t_mean = best_of(3, [&] { RS::Mean_curvature<Mesh> h(m); });
    const RS::Tailor_curvature<Mesh> t1(m), tn(m, RS::parameters::number_of_threads(threads));
    std::vector<double> k;
    const double t_tailor = best_of(2, [&] { k = t1.values(); });
    const double t_tailor_n = best_of(2, [&] { tn.values(); });
    const double t_samples = best_of(1, [&] { std::vector<std::vector<RS::Tailor_sample> > s; t1.samples(s); });

    CGAL::Bbox_3 box;
    for(auto v : vertices(m)) box += m.point(v).bbox();
    const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                      CGAL::square(box.zmax() - box.zmin()));

    // Tips: the crossed-extrema feature points; "at a tip" = within 5% of the
    // geodesic extent (largest distance from the first tip) of one.
    const RS::Mesh_arrays& a = t1.arrays();
    std::vector<Mesh::Vertex_index> fp;
    RS::crossed_extrema_feature_points(m, std::back_inserter(fp));
    std::vector<Index> tips;
    for(auto v : fp) tips.push_back(Index(v));
    std::vector<double> d0, to_tip;
    RS::internal::edge_dijkstra(a, std::vector<Index>(1, tips.front()), d0, RS::internal::infinity());
    double extent = 0.;
    for(double d : d0)
      if(std::isfinite(d)) extent = std::max(extent, d);
    RS::internal::edge_dijkstra(a, tips, to_tip, RS::internal::infinity());

    std::string name = file.substr(file.find_last_of('/') + 1);
    std::cout << "{\"mesh\": \"" << name << "\", \"vertices\": " << num_vertices(m) << ", \"build\": \"" << build
              << "\", \"reference_length\": " << t1.reference_length() << ", \"bbox_diagonal\": " << diagonal
              << ", \"seconds\": {\"gaussian\": " << t_gauss << ", \"mean\": " << t_mean
              << ", \"tailor\": " << t_tailor << ", \"tailor_threads_" << threads << "\": " << t_tailor_n
              << ", \"tailor_samples\": " << t_samples << "}, \"tips\": " << tips.size() << ", \"thresholds\": [";
    bool first = true;
    for(double thr : {0.7, 0.75, 0.8}) {
      const RS::internal::Curvature_regions r = RS::internal::curvature_regions(a, k, thr * CGAL_PI);
      int at_tip = 0, elsewhere = 0, small = 0;
      for(std::size_t i = 0; i < r.representative.size(); ++i) {
        if(r.size[i] < 3) { ++small; continue; } // one or two vertices: noise
        (to_tip[r.representative[i]] < 0.05 * extent ? at_tip : elsewhere)++;
      }
      int covered = 0;
      if(!r.representative.empty()) {
        std::vector<double> to_rep;
        RS::internal::edge_dijkstra(a, r.representative, to_rep, RS::internal::infinity());
        for(Index v : tips) covered += to_rep[v] < 0.05 * extent;
      }
      std::cout << (first ? "" : ", ") << "{\"threshold_pi\": " << thr << ", \"regions\": " << r.representative.size()
                << ", \"at_tip\": " << at_tip << ", \"elsewhere\": " << elsewhere << ", \"tiny\": " << small
                << ", \"tips_covered\": " << covered << "}";
      first = false;
    }
    std::cout << "]}" << std::endl;
  }
}
