// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The feature classification on a CGAL::Polyhedron_3 (with ids, so that
// indices are contiguous and fast): the same regions as on a Surface_mesh.
//   classify_features_polyhedron [MESH]

#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/classify_features.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace RS = Reeb_skeleton;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : REEB_SKELETON_DATA_DIR "/cat.off";
  Polyhedron poly;
  Mesh mesh;
  try {
    RS::IO::read_mesh(path, poly);
    RS::IO::read_mesh(path, mesh);
    const auto a = RS::classify_features(poly);
    const auto b = RS::classify_features(mesh);
    std::cout << a.regions.size() << " regions (" << a.count(RS::Feature_kind::prong) << " prongs) on the polyhedron, "
              << b.regions.size() << " on the surface mesh; per-face regions "
              << (a.face_region == b.face_region ? "identical" : "DIFFERENT") << "\n";
    return a.face_region == b.face_region ? 0 : 1;
  } catch(const RS::Bad_input& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
