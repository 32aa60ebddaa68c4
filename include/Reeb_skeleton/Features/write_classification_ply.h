// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An ASCII PLY of a mesh with its faces coloured by feature kind, for
// viewers and for the pictures of doc/feature_classification.md.

#ifndef REEB_SKELETON_FEATURES_WRITE_CLASSIFICATION_PLY_H
#define REEB_SKELETON_FEATURES_WRITE_CLASSIFICATION_PLY_H

#include <Reeb_skeleton/Features/internal/classify_regions.h>
#include <Reeb_skeleton/exceptions.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <fstream>
#include <iomanip>
#include <string>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonFeatures
/// The colour of a kind in the pictures (the paper's: ridges orange, valleys
/// blue, prongs pink; bridges green, tunnels purple, unknown olive).
inline std::array<int, 3> feature_colour(Feature_kind k)
{
  switch(k) {
    case Feature_kind::ridge: return {{240, 140, 30}};
    case Feature_kind::valley: return {{40, 110, 220}};
    case Feature_kind::prong: return {{230, 80, 170}};
    case Feature_kind::bridge: return {{60, 180, 80}};
    case Feature_kind::tunnel: return {{140, 70, 200}};
    case Feature_kind::unknown: return {{200, 200, 90}};
  }
  return {{200, 200, 90}};
}

/// \ingroup PkgReebSkeletonFeatures
/// Writes `tm` to `path` as an ASCII PLY whose faces carry the colour of
/// their region's kind (`feature_colour`), light grey outside every region.
/// `c` is the result of `classify_features(tm)`.  Throws `Bad_input`
/// (`unreadable_file`) when the file cannot be written.
template <class TriangleMesh, class Classification>
void write_classification_ply(const std::string& path, const TriangleMesh& tm, const Classification& c)
{
  std::ofstream out(path);
  if(!out) throw Bad_input(Input_problem::unreadable_file, "cannot write " + path);
  auto vim = CGAL::get_initialized_vertex_index_map(tm);
  auto fim = CGAL::get_initialized_face_index_map(tm);
  auto vpm = get(CGAL::vertex_point, tm);
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> vertex(num_vertices(tm));
  for(auto v : vertices(tm)) vertex[get(vim, v)] = v;
  out << "ply\nformat ascii 1.0\nelement vertex " << num_vertices(tm)
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << num_faces(tm)
      << "\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  out << std::setprecision(17);
  for(auto v : vertex) {
    const auto& p = get(vpm, v);
    out << p.x() << " " << p.y() << " " << p.z() << "\n";
  }
  for(auto f : faces(tm)) {
    out << "3";
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm)) out << " " << get(vim, v);
    const int r = c.face_region[get(fim, f)];
    const std::array<int, 3> rgb = r < 0 ? std::array<int, 3>{{215, 215, 215}} : feature_colour(c.regions[r].kind);
    out << " " << rgb[0] << " " << rgb[1] << " " << rgb[2] << "\n";
  }
  if(!out) throw Bad_input(Input_problem::unreadable_file, "cannot write " + path);
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_FEATURES_WRITE_CLASSIFICATION_PLY_H
