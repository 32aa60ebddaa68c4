// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The kinematic Reeb graph of a mesh sequence (paper 002) on
// CGAL::Surface_mesh: every frame of the horse gallop segmented, with region
// labels kept across frames, and one PLY per frame coloured by label.
//   kinematic_horse_gallop [--out DIR] [FRAME.off ...]
// Without frames: the eight frames of ../shared/data/sequences/horse_gallop
// (four distinct poses, each twice), or the project's cat as a sequence of
// one frame when that folder is absent.

#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/IO/write_ply.h>
#include <Reeb_skeleton/kinematic_reeb_graph.h>
#include <Reeb_skeleton/skeleton_topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <boost/property_map/property_map.hpp>

#include <fstream>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace RS = Reeb_skeleton;

int main(int argc, char** argv)
{
  std::string out_dir = ".";
  std::vector<std::string> paths;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--out" && i + 1 < argc) out_dir = argv[++i];
    else paths.push_back(a);
  }
  if(paths.empty()) {
    const std::string d = std::string(REEB_SKELETON_SHARED_DIR) + "/sequences/horse_gallop/horse_gallop_00";
    for(const char* f : {"01", "07", "13", "19", "25", "31", "37", "43"}) paths.push_back(d + f + ".off");
    if(!std::ifstream(paths.front()).good()) paths.assign(1, REEB_SKELETON_DATA_DIR "/cat.off");
  }

  std::vector<Mesh> frames(paths.size());
  try {
    for(std::size_t f = 0; f < paths.size(); ++f) RS::IO::read_mesh(paths[f], frames[f]);
    // Defaults: 100 eigenpairs, t in [4 ln 10 / lambda_100, 4 ln 10 / lambda_2],
    // 16 initial intervals, boundaries refined at K_min minima.
    const RS::Kinematic_sequence_result<Mesh> s = RS::kinematic_reeb_graph_sequence(frames);

    std::cout << frames.size() << " frames of " << num_vertices(frames[0]) << " vertices: "
              << s.sequence.feature_points.size() << " kinematic feature points, "
              << num_vertices(s.sequence.skeleton) << " sequence-wide regions, " << s.number_of_labels
              << " labels\n";
    for(std::size_t f = 0; f < frames.size(); ++f) {
      const RS::Skeleton_result<Mesh>& r = s.frames[f];
      double seconds = 0.;
      for(const auto& t : r.timings) seconds += t.second;
      std::cout << "  frame " << f << ": " << num_vertices(r.skeleton) << " regions, " << num_edges(r.skeleton)
                << " arcs, " << RS::number_of_independent_cycles(r.skeleton) << " cycle(s), "
                << 100. * s.label_agreement(f) << " % of the vertices keep their sequence-wide label, " << seconds
                << " s\n";
      // One PLY per frame, vertices coloured by label (the same colour for
      // the same region in every frame), feature points in red.
      const std::vector<std::size_t> labels = s.vertex_labels(f);
      const std::string ply = out_dir + "/kinematic_frame_" + std::to_string(f) + ".ply";
      RS::IO::write_ply_with_vertex_parts(ply, frames[f],
                                          boost::make_iterator_property_map(labels.begin(), get(CGAL::vertex_index, frames[f])),
                                          s.frame_feature_points[f]);
    }
    std::cout << "wrote " << out_dir << "/kinematic_frame_*.ply\n";
  } catch(const RS::Bad_input& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
