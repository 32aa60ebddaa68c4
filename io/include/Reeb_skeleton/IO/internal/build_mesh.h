// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Builds a halfedge mesh from a checked, oriented triangle soup in
// O(n log d) through the low-level `MutableFaceGraph` functions.
//
// Why not `CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh`: it
// adds one face at a time and looks for each edge around its vertex, O(d)
// per face, so a vertex of valence d costs O(d^2) (measured: a double cone
// with two tips of valence 20k, 40k faces, 2.2 s for `Surface_mesh` and 6 s
// for `Polyhedron_3`, against 0.01 s for a star of the same size; see
// `benchmark/read_benchmark.cpp`).  Here edges are paired by one bucket sort
// of the soup's corners (`sorted_half_edges`), which `validate_soup` uses too.

#ifndef REEB_SKELETON_IO_INTERNAL_BUILD_MESH_H
#define REEB_SKELETON_IO_INTERNAL_BUILD_MESH_H

#include <Reeb_skeleton/IO/internal/validate_soup.h>

#include <CGAL/boost/graph/helpers.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <utility>
#include <vector>

namespace Reeb_skeleton {
namespace IO {
namespace internal {

/// Reserves room for `nv` vertices, `ne` edges and `nf` faces where the
/// mesh type has CGAL's `reserve()` overload (`Surface_mesh`, `Polyhedron_3`,
/// `HalfedgeDS_default`): a `Surface_mesh` grown one element at a time
/// reallocates each of its property arrays about twenty times on 1M faces.
template <class TriangleMesh>
auto reserve_elements(TriangleMesh& tm, std::size_t nv, std::size_t ne, std::size_t nf, int)
  -> decltype(reserve(tm, typename boost::graph_traits<TriangleMesh>::vertices_size_type(nv),
                      typename boost::graph_traits<TriangleMesh>::edges_size_type(ne),
                      typename boost::graph_traits<TriangleMesh>::faces_size_type(nf)),
              void())
{
  reserve(tm, typename boost::graph_traits<TriangleMesh>::vertices_size_type(nv),
          typename boost::graph_traits<TriangleMesh>::edges_size_type(ne),
          typename boost::graph_traits<TriangleMesh>::faces_size_type(nf));
}

template <class TriangleMesh>
void reserve_elements(TriangleMesh&, std::size_t, std::size_t, std::size_t, long)
{}

/// Adds to the empty mesh `tm` the vertices of `points` in order and the
/// faces of `tris` in order.  Preconditions (what `validate_soup` checks):
/// indices in range, no degenerate face, every edge in one or two faces,
/// two faces on an edge run through it in opposite directions, every vertex
/// in one fan of faces and in at least one face.
template <class TriangleMesh, class Point, class VertexPointMap>
void build_triangle_mesh(const std::vector<Point>& points, const std::vector<Soup_triangle>& tris, TriangleMesh& tm,
                         VertexPointMap vpm)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;

  const std::size_t nv = points.size(), nf = tris.size();
  const std::vector<Soup_half_edge> halves = sorted_half_edges(tris, nv);
  // Whether halves[i] and the next one are the two corners of one edge.
  auto paired = [&](std::size_t i) {
    return i + 1 < halves.size() && halves[i + 1].lo == halves[i].lo && halves[i + 1].hi == halves[i].hi;
  };
  std::size_t ne = 0; // the groups of corners on one unordered edge
  for(std::size_t i = 0; i < halves.size(); ++ne) i += paired(i) ? 2 : 1;
  reserve_elements(tm, nv, ne, nf, 0);
  std::vector<vertex_descriptor> vertex(nv);
  for(std::size_t i = 0; i < nv; ++i) {
    vertex[i] = add_vertex(tm);
    put(vpm, vertex[i], points[i]);
  }
  auto tail = [&](std::size_t c) { return tris[c / 3][c % 3]; };
  auto head = [&](std::size_t c) { return tris[c / 3][(c % 3 + 1) % 3]; };

  // One edge per group of corners with the same unordered edge; a corner
  // alone leaves its opposite halfedge on the border.
  std::vector<halfedge_descriptor> of_corner(3 * nf);
  std::vector<halfedge_descriptor> border_out(nv, GT::null_halfedge()); // the border halfedge leaving a vertex
  std::vector<std::pair<halfedge_descriptor, std::size_t> > border; // with the soup index of its target
  for(std::size_t i = 0; i < halves.size();) {
    const bool pair = paired(i);
    const std::size_t c = halves[i].corner;
    const halfedge_descriptor h = halfedge(add_edge(tm), tm), o = opposite(h, tm);
    of_corner[c] = h;
    set_target(h, vertex[head(c)], tm);
    set_target(o, vertex[tail(c)], tm);
    if(pair) {
      of_corner[halves[i + 1].corner] = o;
    } else {
      set_face(o, GT::null_face(), tm);
      border_out[head(c)] = o;
      border.emplace_back(o, tail(c));
    }
    i += pair ? 2 : 1;
  }
  for(std::size_t f = 0; f < nf; ++f) {
    const face_descriptor fd = add_face(tm);
    const halfedge_descriptor h[3] = {of_corner[3 * f], of_corner[3 * f + 1], of_corner[3 * f + 2]};
    for(int k = 0; k < 3; ++k) {
      set_next(h[k], h[(k + 1) % 3], tm);
      set_face(h[k], fd, tm);
      set_halfedge(target(h[k], tm), h[k], tm);
    }
    set_halfedge(fd, h[0], tm);
  }
  // Border cycles: at a vertex with one fan, the border halfedge that ends
  // there is followed by the only one that leaves it.  A border vertex keeps
  // a border halfedge as its halfedge, as CGAL's own builders do.
  for(const auto& b : border) {
    set_next(b.first, border_out[b.second], tm);
    set_halfedge(vertex[b.second], b.first, tm);
  }
}

} // namespace internal
} // namespace IO
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_IO_INTERNAL_BUILD_MESH_H
