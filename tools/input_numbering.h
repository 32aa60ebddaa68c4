// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The input file's numbering of vertices and faces, in which the program
// writes every output, also when `--repair` changed the mesh it ran on.

#ifndef REEB_SKELETON_TOOLS_INPUT_NUMBERING_H
#define REEB_SKELETON_TOOLS_INPUT_NUMBERING_H

#include <Reeb_skeleton/repair_triangle_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstddef>
#include <vector>

namespace reeb_skeleton_cli {

struct Input_numbering
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point;
  /// The file as read (filled only with --repair).
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  /// The repair's maps; null without --repair (the numberings are equal).
  const Reeb_skeleton::Soup_repair* repair = nullptr;

  /// The input vertex of vertex `v` of the mesh the method ran on.
  std::size_t input_vertex(std::size_t v) const { return repair ? repair->input_vertex[v] : v; }

  /// Per input vertex, the value of its vertex in `per_vertex` (`Soup_repair::none` when removed).
  std::vector<std::size_t> input_vertex_parts(const std::vector<std::size_t>& per_vertex) const
  {
    if(!repair) return per_vertex;
    std::vector<std::size_t> out(points.size(), Reeb_skeleton::Soup_repair::none);
    for(std::size_t i = 0; i < points.size(); ++i)
      if(repair->vertex_of_input[i] != Reeb_skeleton::Soup_repair::none) out[i] = per_vertex[repair->vertex_of_input[i]];
    return out;
  }

  /// Per input face, the part of its face; a face the repair removed takes
  /// the part of its first vertex that remains (0 if none does).
  std::vector<std::size_t> input_face_parts(const std::vector<std::size_t>& face_node,
                                            const std::vector<std::size_t>& vertex_node) const
  {
    if(!repair) return face_node;
    std::vector<std::size_t> out(polygons.size(), 0);
    for(std::size_t f = 0; f < polygons.size(); ++f) {
      if(repair->face_of_input[f] != Reeb_skeleton::Soup_repair::none) {
        out[f] = face_node[repair->face_of_input[f]];
        continue;
      }
      for(std::size_t v : polygons[f])
        if(repair->vertex_of_input[v] != Reeb_skeleton::Soup_repair::none) {
          out[f] = vertex_node[repair->vertex_of_input[v]];
          break;
        }
    }
    return out;
  }
};

} // namespace reeb_skeleton_cli

#endif // REEB_SKELETON_TOOLS_INPUT_NUMBERING_H
