// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Ridge sharpening (Lai et al. 2007, section IV-C): classify, then run a
// wire deformation around the skeleton of every ridge and valley with the
// paper's scale factor 0.95 (`wire_edit_feature`); writes the edited mesh.
// A scale above 1 with a negative lift smooths instead.
//   edit_ridge [MESH [OUT.off [SCALE [LIFT]]]]

#include <Reeb_skeleton/Editing/edit_features.h>
#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/classify_features.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace RS = Reeb_skeleton;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : REEB_SKELETON_DATA_DIR "/cat.off";
  const std::string out = argc > 2 ? argv[2] : "sharpened_ridges.off";
  const double scale = argc > 3 ? std::atof(argv[3]) : 0.95;
  const double lift = argc > 4 ? std::atof(argv[4]) : 0.1;
  Mesh mesh;
  try {
    RS::IO::read_mesh(path, mesh);
    const auto c = RS::classify_features(mesh);
    std::size_t edited = 0;
    for(const auto& r : c.regions) {
      if(r.kind != RS::Feature_kind::ridge && r.kind != RS::Feature_kind::valley) continue;
      if(r.skeleton_length <= 0.) continue; // a point skeleton has no wire
      const double reach = RS::wire_edit_feature(mesh, r, scale, lift, get(CGAL::vertex_point, mesh));
      std::cout << "  " << RS::to_string(r.kind) << " " << r.id << ": reach " << reach << "\n";
      ++edited;
    }
    std::cout << "edited " << edited << " ridge(s) and valley(s)\n";
    if(!CGAL::IO::write_OFF(out, mesh, CGAL::parameters::stream_precision(17))) {
      std::cerr << "cannot write " << out << "\n";
      return 1;
    }
    std::cout << "wrote " << out << "\n";
  } catch(const RS::Bad_input& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
