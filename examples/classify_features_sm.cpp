// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Lai et al.'s feature classification of a mesh read into a
// CGAL::Surface_mesh: ridges, valleys, prongs (and bridges, tunnels), each
// with its faces, boundary loops and skeleton; writes the mesh coloured by
// kind as a PLY.
//   classify_features_sm [MESH [OUT.ply]]

#include <Reeb_skeleton/Features/write_classification_ply.h>
#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/classify_features.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace RS = Reeb_skeleton;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : REEB_SKELETON_DATA_DIR "/cat.off";
  const std::string out = argc > 2 ? argv[2] : "classified_features.ply";
  Mesh mesh;
  try {
    RS::IO::read_mesh(path, mesh);
    // w = 0.05 for the model scaled to its unit length; the default radii
    // and thresholds (doc/feature_classification.md).
    const auto c = RS::classify_features(mesh, RS::parameters::fs_weight(0.05));
    std::cout << c.regions.size() << " regions: " << c.count(RS::Feature_kind::ridge) << " ridges, "
              << c.count(RS::Feature_kind::valley) << " valleys, " << c.count(RS::Feature_kind::prong)
              << " prongs, " << c.count(RS::Feature_kind::bridge) << " bridges, "
              << c.count(RS::Feature_kind::tunnel) << " tunnels\n";
    for(const auto& r : c.regions)
      std::cout << "  region " << r.id << ": " << RS::to_string(r.kind) << ", " << r.faces.size() << " faces, area "
                << r.area << ", " << r.boundary_loops.size() << " boundary loop(s), skeleton " << r.skeleton_length
                << (r.top ? ", top at " : "") << (r.top ? mesh.point(*r.top) : K::Point_3()) << "\n";
    RS::write_classification_ply(out, mesh, c);
    std::cout << "wrote " << out << "\n";
  } catch(const RS::Bad_input& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
