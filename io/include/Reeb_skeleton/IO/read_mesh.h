// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading a triangle mesh from an OFF, OBJ, PLY or STL file, with one clear
// error per kind of bad input and vertices kept in file order.
//
// The file is read as a polygon soup, checked (see `Input_problem`), its
// faces are oriented consistently if they are not, and it is converted with
// `internal::build_triangle_mesh` (CGAL's `polygon_soup_to_polygon_mesh` is
// quadratic in the valence, see build_mesh.h), which adds the vertices in
// soup order and the faces in soup order: vertex i of the file is the i-th
// vertex of `vertices(tm)` and face j the j-th of `faces(tm)`, for
// `Surface_mesh` and for `Polyhedron_3` alike.
//
// Valid input: triangles only, finite coordinates, no degenerate face, no
// isolated vertex, edges with one or two faces, vertices with one fan of
// faces, an orientable surface.  Boundaries and several connected
// components are fine.

#ifndef REEB_SKELETON_IO_READ_MESH_H
#define REEB_SKELETON_IO_READ_MESH_H

#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/parameters.h>
#include <Reeb_skeleton/IO/internal/build_mesh.h>
#include <Reeb_skeleton/IO/internal/read_soup.h>
#include <Reeb_skeleton/IO/internal/validate_soup.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polyhedron_items_with_id_3.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace Reeb_skeleton {
namespace IO {

/// What `read_mesh()` read and what it changed.
struct Read_mesh_info
{
  std::string format;                   ///< "off", "obj", "ply" or "stl" (the lower-case extension)
  std::size_t number_of_vertices = 0;
  std::size_t number_of_faces = 0;
  std::size_t reoriented_faces = 0;     ///< faces reversed to agree with their neighbours
  std::vector<std::string> warnings;    ///< what was read although the file is not quite right, one line each
};

namespace internal {

// `Polyhedron_3` with `Polyhedron_items_with_id_3` (or any halfedge data
// structure whose items have `id()`): number the items in list order.
template <class TriangleMesh>
auto initialize_item_ids(TriangleMesh& tm, int)
  -> decltype(tm.vertices_begin()->id() = 0, tm.halfedges_begin()->id() = 0, tm.facets_begin()->id() = 0, void())
{
  CGAL::set_halfedgeds_items_id(tm);
}

template <class TriangleMesh>
void initialize_item_ids(TriangleMesh&, long)
{}

} // namespace internal

/// Reads the polygon soup of `path` as it is: `points` and `polygons` in
/// file order, only checked to be parsable, finite where the format says so,
/// and with indices in range (for `repair_triangle_soup()`).  Throws `Bad_input`.
template <class Point>
Read_mesh_info read_polygon_soup(const std::string& path, std::vector<Point>& points,
                                 std::vector<std::vector<std::size_t> >& polygons)
{
  Read_mesh_info info;
  internal::Flat_polygons flat;
  internal::read_soup(path, points, flat, info.format, info.warnings);
  polygons.clear();
  polygons.reserve(flat.size());
  for(std::size_t f = 0; f < flat.size(); ++f) {
    polygons.emplace_back(flat[f].begin(), flat[f].end());
    for(std::size_t v : polygons.back())
      if(v >= points.size())
        throw Bad_input(Input_problem::unreadable_file,
                        path + ": face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                        ", but the file has " + std::to_string(points.size()) + " vertices (numbered from 0)");
  }
  info.number_of_vertices = points.size();
  info.number_of_faces = polygons.size();
  return info;
}

/// Reads and checks the triangle soup of `path`: `points` in file order,
/// `triangles` in file order, each oriented consistently with its
/// neighbours.  Throws `Bad_input` on any problem, naming it and the first
/// vertex or face (index in file order, from 0) where it occurs.
template <class Point>
Read_mesh_info read_triangle_soup(const std::string& path, std::vector<Point>& points,
                                  std::vector<std::array<std::size_t, 3> >& triangles)
{
  Read_mesh_info info;
  internal::Flat_polygons polygons;
  internal::read_soup(path, points, polygons, info.format, info.warnings);
  triangles = internal::validate_soup(points, polygons, path, info.reoriented_faces);
  info.number_of_vertices = points.size();
  info.number_of_faces = triangles.size();
  return info;
}

namespace internal {

template <class TriangleMesh, class Point, class VertexPointMap>
void checked_triangles_to_mesh(const std::vector<Point>& points, const std::vector<Soup_triangle>& triangles,
                               TriangleMesh& tm, VertexPointMap vpm)
{
  CGAL::clear(tm);
  build_triangle_mesh(points, triangles, tm, vpm);
  initialize_item_ids(tm, 0);
  CGAL_postcondition(CGAL::is_valid_polygon_mesh(tm));
}

} // namespace internal

/// Checks the polygon soup (`points`, `polygons`) as `read_mesh()` checks a
/// file (`name` labels the messages), orients it and builds `tm` (cleared
/// first) with its vertices and faces in soup order.  Throws `Bad_input`.
template <class Point, class PolygonRange, class TriangleMesh,
          class NamedParameters = parameters::Default_named_parameters>
std::size_t triangle_soup_to_mesh(const std::vector<Point>& points, const PolygonRange& polygons, TriangleMesh& tm,
                                  const std::string& name = "soup",
                                  const NamedParameters& np = parameters::default_values())
{
  std::size_t reoriented = 0;
  const std::vector<internal::Soup_triangle> triangles = internal::validate_soup(points, polygons, name, reoriented);
  internal::checked_triangles_to_mesh(
    points, triangles, tm,
    CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                       get_property_map(CGAL::vertex_point, tm)));
  return reoriented;
}

/// Reads the triangle mesh of `path` (OFF, OBJ, PLY ascii or binary, STL
/// ascii or binary; chosen by the case-insensitive extension) into `tm`,
/// which is cleared first.  Throws `Bad_input` (see `Input_problem`) with a
/// one-line message "<problem>: <path>: <where and what>".
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{where the points of `tm` are written}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Read_mesh_info read_mesh(const std::string& path, TriangleMesh& tm,
                         const NamedParameters& np = parameters::default_values())
{
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::type Vpm;
  typedef typename boost::property_traits<Vpm>::value_type Point;
  Vpm vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                               get_property_map(CGAL::vertex_point, tm));

  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3> > triangles;
  Read_mesh_info info = read_triangle_soup(path, points, triangles);
  internal::checked_triangles_to_mesh(points, triangles, tm, vpm);
  return info;
}

/// The vertices of `tm` in iteration order, which after `read_mesh()` is
/// the order of the file: `vertices_in_file_order(tm)[i]` is vertex i.
template <class TriangleMesh>
std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
vertices_in_file_order(const TriangleMesh& tm)
{
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> result;
  result.reserve(std::size_t(num_vertices(tm)));
  for(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v : vertices(tm))
    result.push_back(v);
  return result;
}

/// The faces of `tm` in iteration order (the order of the file after `read_mesh()`).
template <class TriangleMesh>
std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>
faces_in_file_order(const TriangleMesh& tm)
{
  std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor> result;
  result.reserve(std::size_t(num_faces(tm)));
  for(typename boost::graph_traits<TriangleMesh>::face_descriptor f : faces(tm))
    result.push_back(f);
  return result;
}

} // namespace IO
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_IO_READ_MESH_H
