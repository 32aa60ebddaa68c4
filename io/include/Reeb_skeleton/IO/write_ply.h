// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// ASCII PLY of a mesh coloured by part, for viewing a segmentation (MeshLab,
// Blender, ...), with optional highlighted vertices (feature points).

#ifndef REEB_SKELETON_IO_WRITE_PLY_H
#define REEB_SKELETON_IO_WRITE_PLY_H

#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/parameters.h>
#include <Reeb_skeleton/IO/internal/file_utilities.h>
#include <Reeb_skeleton/IO/internal/format_number.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace Reeb_skeleton {
namespace IO {

struct Rgb
{
  unsigned char r = 0, g = 0, b = 0;
  Rgb() {}
  Rgb(unsigned char r_, unsigned char g_, unsigned char b_) : r(r_), g(g_), b(b_) {}
  friend bool operator==(const Rgb& x, const Rgb& y) { return x.r == y.r && x.g == y.g && x.b == y.b; }
  friend bool operator!=(const Rgb& x, const Rgb& y) { return !(x == y); }
};

/// Colour of part `id`: hues stepped by the golden ratio (neighbouring ids
/// get far-apart hues for any number of parts), saturation and value
/// alternating so that ids whose hues nearly repeat still differ.  Pastel
/// enough that pure red highlights stand out.  `id` = `std::size_t(-1)`
/// (no part) is grey.
inline Rgb part_color(std::size_t id)
{
  if(id == (std::numeric_limits<std::size_t>::max)())
    return Rgb(128, 128, 128);
  const double golden = 0.61803398874989484820;
  const double h = std::fmod(0.55 + double(id % 1000003) * golden, 1.0) * 6.0;
  const double s = (id % 2 == 0) ? 0.55 : 0.75;
  const double v = (id % 3 == 2) ? 0.78 : 0.95;
  const int sector = int(h) % 6;
  const double f = h - std::floor(h);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch(sector) {
    case 0: r = v; g = t; b = p; break;
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    default: r = v; g = p; b = q; break;
  }
  auto byte = [](double x) { return static_cast<unsigned char>(std::lround(x * 255.0)); };
  return Rgb(byte(r), byte(g), byte(b));
}

namespace internal {

// The shared body, on indices: `point(i)` and `vertex_color(i)` for the
// vertices 0 .. nv-1, `face(f, ids)` and (when `face_colors`) `face_color(f)`
// for the faces 0 .. nf-1.
template <class PointOf, class VertexColor, class FaceOf, class FaceColor>
void write_colored_ply_rows(std::ostream& os, std::size_t nv, std::size_t nf, PointOf point, VertexColor vertex_color,
                            FaceOf face, bool face_colors, FaceColor face_color, const std::string& comment)
{
  os << "ply\nformat ascii 1.0\n";
  if(!comment.empty())
    os << "comment " << comment << "\n";
  os << "element vertex " << nv << "\n"
     << "property double x\nproperty double y\nproperty double z\n"
     << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
     << "element face " << nf << "\n"
     << "property list uchar int vertex_indices\n";
  if(face_colors)
    os << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  os << "end_header\n";
  for(std::size_t i = 0; i < nv; ++i) {
    const auto& p = point(i);
    const Rgb c = vertex_color(i);
    os << format_double(CGAL::to_double(p.x())) << ' ' << format_double(CGAL::to_double(p.y())) << ' '
       << format_double(CGAL::to_double(p.z())) << ' ' << int(c.r) << ' ' << int(c.g) << ' ' << int(c.b) << '\n';
  }
  std::vector<std::size_t> ids;
  for(std::size_t f = 0; f < nf; ++f) {
    face(f, ids);
    os << ids.size();
    for(std::size_t i : ids)
      os << ' ' << i;
    if(face_colors) {
      const Rgb c = face_color(f);
      os << ' ' << int(c.r) << ' ' << int(c.g) << ' ' << int(c.b);
    }
    os << '\n';
  }
}

// On a mesh: `vertex_color(v)` and, when `face_colors`, `face_color(f)`.
template <class TriangleMesh, class VertexColor, class FaceColor, class NamedParameters>
void write_colored_ply(std::ostream& os, const TriangleMesh& tm, VertexColor vertex_color, bool face_colors,
                       FaceColor face_color, const std::string& comment, const NamedParameters& np)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Vpm;
  const Vpm vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                     get_const_property_map(CGAL::vertex_point, tm));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);

  // Vertices in index order, so that face indices are the index map's.
  std::vector<vertex_descriptor> by_index(std::size_t(num_vertices(tm)));
  for(vertex_descriptor v : vertices(tm)) {
    const std::size_t i = std::size_t(get(vim, v));
    if(i >= by_index.size())
      throw Bad_input(Input_problem::invalid_parameter,
                      "vertex index " + std::to_string(i) + " is not below the number of vertices " +
                      std::to_string(by_index.size()) + " (a Surface_mesh with removed elements needs collect_garbage())");
    by_index[i] = v;
  }
  std::vector<face_descriptor> face_list(faces(tm).begin(), faces(tm).end());
  write_colored_ply_rows(
    os, by_index.size(), face_list.size(), [&](std::size_t i) { return get(vpm, by_index[i]); },
    [&](std::size_t i) { return vertex_color(by_index[i]); },
    [&](std::size_t f, std::vector<std::size_t>& ids) {
      ids.clear();
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(face_list[f], tm), tm))
        ids.push_back(std::size_t(get(vim, target(h, tm))));
    },
    face_colors, [&](std::size_t f) { return face_color(face_list[f]); }, comment);
}

template <class TriangleMesh, class VertexRange, class NamedParameters>
std::vector<char> highlight_flags(const TriangleMesh& tm, const VertexRange& highlighted, const NamedParameters& np)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  std::vector<char> flag(std::size_t(num_vertices(tm)), 0);
  for(const auto& v : highlighted)
    if(std::size_t(get(vim, v)) < flag.size())
      flag[std::size_t(get(vim, v))] = 1;
  return flag;
}

} // namespace internal

/// Writes `tm` as ASCII PLY with every vertex coloured by its part
/// (`part_color(get(vertex_parts, v))`) and the vertices of `highlighted`
/// (e.g. feature points) coloured `highlight`.  Vertices are written in the
/// order of the vertex index map, faces in the order of `faces(tm)`.
///
/// \tparam VertexPartMap a readable map, vertex descriptor -> integer part id
/// \tparam VertexRange a range of vertex descriptors
/// Named parameters: `vertex_point_map`, `vertex_index_map`.
template <class TriangleMesh, class VertexPartMap,
          class VertexRange = std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>,
          class NamedParameters = parameters::Default_named_parameters>
void write_ply_with_vertex_parts(std::ostream& os, const TriangleMesh& tm, VertexPartMap vertex_parts,
                                 const VertexRange& highlighted = VertexRange(), Rgb highlight = Rgb(255, 0, 0),
                                 const NamedParameters& np = parameters::default_values())
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const std::vector<char> flag = internal::highlight_flags(tm, highlighted, np);
  internal::write_colored_ply(
    os, tm,
    [&](vertex_descriptor v) {
      return flag[std::size_t(get(vim, v))] ? highlight : part_color(std::size_t(get(vertex_parts, v)));
    },
    false, [](face_descriptor) { return Rgb(); }, "vertices coloured by part (Reeb_skeleton)", np);
}

/// Writes `tm` as ASCII PLY with every face coloured by its part
/// (`part_color(get(face_parts, f))`); vertices are white except those of
/// `highlighted`, coloured `highlight` (viewers show either the face or
/// the vertex colours).
template <class TriangleMesh, class FacePartMap,
          class VertexRange = std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>,
          class NamedParameters = parameters::Default_named_parameters>
void write_ply_with_face_parts(std::ostream& os, const TriangleMesh& tm, FacePartMap face_parts,
                               const VertexRange& highlighted = VertexRange(), Rgb highlight = Rgb(255, 0, 0),
                               const NamedParameters& np = parameters::default_values())
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const std::vector<char> flag = internal::highlight_flags(tm, highlighted, np);
  internal::write_colored_ply(
    os, tm,
    [&](vertex_descriptor v) { return flag[std::size_t(get(vim, v))] ? highlight : Rgb(255, 255, 255); },
    true, [&](face_descriptor f) { return part_color(std::size_t(get(face_parts, f))); },
    "faces coloured by part (Reeb_skeleton)", np);
}

/// Writes the polygon soup (`points`, `polygons`) as ASCII PLY with vertex i
/// coloured by `part_color(vertex_parts[i])` (`std::size_t(-1)`: no part,
/// grey) and the vertices of `highlighted` (indices) coloured `highlight`:
/// for results in the numbering of an input file that is not a valid mesh
/// (see `repair_triangle_soup`).
template <class Point, class PolygonRange>
void write_ply_soup_with_vertex_parts(std::ostream& os, const std::vector<Point>& points, const PolygonRange& polygons,
                                      const std::vector<std::size_t>& vertex_parts,
                                      const std::vector<std::size_t>& highlighted = {}, Rgb highlight = Rgb(255, 0, 0))
{
  std::vector<char> flag(points.size(), 0);
  for(std::size_t v : highlighted)
    if(v < flag.size()) flag[v] = 1;
  internal::write_colored_ply_rows(
    os, points.size(), std::size_t(polygons.size()), [&](std::size_t i) -> const Point& { return points[i]; },
    [&](std::size_t i) { return flag[i] ? highlight : part_color(i < vertex_parts.size() ? vertex_parts[i] : std::size_t(-1)); },
    [&](std::size_t f, std::vector<std::size_t>& ids) { ids.assign(polygons[f].begin(), polygons[f].end()); }, false,
    [](std::size_t) { return Rgb(); }, "vertices coloured by part (Reeb_skeleton)");
}

template <class Point, class PolygonRange>
void write_ply_soup_with_vertex_parts(const std::string& path, const std::vector<Point>& points,
                                      const PolygonRange& polygons, const std::vector<std::size_t>& vertex_parts,
                                      const std::vector<std::size_t>& highlighted = {}, Rgb highlight = Rgb(255, 0, 0))
{
  internal::write_file(path, [&](std::ostream& os) {
    write_ply_soup_with_vertex_parts(os, points, polygons, vertex_parts, highlighted, highlight);
  });
}

/// The same, to the file `path`; throws `Write_error` if it cannot be written (no partial file is left).
template <class TriangleMesh, class VertexPartMap,
          class VertexRange = std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>,
          class NamedParameters = parameters::Default_named_parameters>
void write_ply_with_vertex_parts(const std::string& path, const TriangleMesh& tm, VertexPartMap vertex_parts,
                                 const VertexRange& highlighted = VertexRange(), Rgb highlight = Rgb(255, 0, 0),
                                 const NamedParameters& np = parameters::default_values())
{
  internal::write_file(path, [&](std::ostream& os) {
    write_ply_with_vertex_parts(os, tm, vertex_parts, highlighted, highlight, np);
  });
}

template <class TriangleMesh, class FacePartMap,
          class VertexRange = std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>,
          class NamedParameters = parameters::Default_named_parameters>
void write_ply_with_face_parts(const std::string& path, const TriangleMesh& tm, FacePartMap face_parts,
                               const VertexRange& highlighted = VertexRange(), Rgb highlight = Rgb(255, 0, 0),
                               const NamedParameters& np = parameters::default_values())
{
  internal::write_file(path, [&](std::ostream& os) {
    write_ply_with_face_parts(os, tm, face_parts, highlighted, highlight, np);
  });
}

} // namespace IO
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_IO_WRITE_PLY_H
