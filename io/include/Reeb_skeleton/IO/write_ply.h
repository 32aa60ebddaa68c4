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

// The shared body: `vertex_color(v)` and, when `face_colors`, `face_color(f)`.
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

  os << "ply\nformat ascii 1.0\n";
  if(!comment.empty())
    os << "comment " << comment << "\n";
  os << "element vertex " << by_index.size() << "\n"
     << "property double x\nproperty double y\nproperty double z\n"
     << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
     << "element face " << num_faces(tm) << "\n"
     << "property list uchar int vertex_indices\n";
  if(face_colors)
    os << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  os << "end_header\n";
  for(vertex_descriptor v : by_index) {
    const auto& p = get(vpm, v);
    const Rgb c = vertex_color(v);
    os << format_double(CGAL::to_double(p.x())) << ' ' << format_double(CGAL::to_double(p.y())) << ' '
       << format_double(CGAL::to_double(p.z())) << ' ' << int(c.r) << ' ' << int(c.g) << ' ' << int(c.b) << '\n';
  }
  for(face_descriptor f : faces(tm)) {
    std::vector<std::size_t> ids;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      ids.push_back(std::size_t(get(vim, target(h, tm))));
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

/// The same, to the file `path`; throws `Write_error` if it cannot be written (no partial file is left).
template <class TriangleMesh, class VertexPartMap,
          class VertexRange = std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>,
          class NamedParameters = parameters::Default_named_parameters>
void write_ply_with_vertex_parts(const std::string& path, const TriangleMesh& tm, VertexPartMap vertex_parts,
                                 const VertexRange& highlighted = VertexRange(), Rgb highlight = Rgb(255, 0, 0),
                                 const NamedParameters& np = parameters::default_values())
{
  internal::Output_file out(path);
  write_ply_with_vertex_parts(out.stream(), tm, vertex_parts, highlighted, highlight, np);
  out.commit();
}

template <class TriangleMesh, class FacePartMap,
          class VertexRange = std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>,
          class NamedParameters = parameters::Default_named_parameters>
void write_ply_with_face_parts(const std::string& path, const TriangleMesh& tm, FacePartMap face_parts,
                               const VertexRange& highlighted = VertexRange(), Rgb highlight = Rgb(255, 0, 0),
                               const NamedParameters& np = parameters::default_values())
{
  internal::Output_file out(path);
  write_ply_with_face_parts(out.stream(), tm, face_parts, highlighted, highlight, np);
  out.commit();
}

} // namespace IO
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_IO_WRITE_PLY_H
