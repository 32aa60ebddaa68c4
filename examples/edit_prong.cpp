// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Prong dilation (Lai et al. 2007, section IV-C): classify, then scale every
// prong about its base by 1.2 at its top (`scale_prong`, harmonic blend
// between the fixed boundary and the moving top); writes the edited mesh.
//   edit_prong [MESH [OUT.off [FACTOR]]]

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
  const std::string out = argc > 2 ? argv[2] : "dilated_prongs.off";
  const double factor = argc > 3 ? std::atof(argv[3]) : 1.2; // < 1 erodes
  Mesh mesh;
  try {
    RS::IO::read_mesh(path, mesh);
    const auto c = RS::classify_features(mesh);
    std::size_t edited = 0;
    for(const auto& r : c.regions)
      if(r.kind == RS::Feature_kind::prong) {
        RS::scale_prong(mesh, r, factor, get(CGAL::vertex_point, mesh));
        ++edited;
      }
    std::cout << "scaled " << edited << " prong(s) by " << factor << "\n";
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
