// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The real triangles of a `Mesh_arrays` (the caps of the boundary loops left
// out), numbered canonically, with their neighbours across each side and the
// faces around each vertex in rotation order; plus the few vector operations
// the curvature policies need.
//
// Why a canonical numbering: the curvature policies sum many small terms;
// visiting faces in an order that depends only on vertex numbering and face
// orientation makes their output bit-identical on every mesh type.

#ifndef REEB_SKELETON_INTERNAL_TRIANGLE_ARRAYS_H
#define REEB_SKELETON_INTERNAL_TRIANGLE_ARRAYS_H

#include <Reeb_skeleton/Mesh_arrays.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

constexpr double pi = 3.14159265358979323846;

typedef std::array<double, 3> Vec3;

inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}}; }
inline Vec3 operator*(double s, const Vec3& a) { return {{s * a[0], s * a[1], s * a[2]}}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalized(const Vec3& a)
{
  const double l = norm(a);
  return l > 0. ? (1. / l) * a : Vec3{{0., 0., 0.}};
}

/// Angle between `a` and `b` in [0, pi]; atan2 keeps it accurate near 0 and pi.
inline double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(norm(cross(a, b)), dot(a, b)); }

struct Triangle_arrays
{
  typedef Mesh_arrays::index index;

  index number_of_vertices = 0;                  ///< real vertices
  std::vector<std::array<index, 3> > vertex;     ///< per face, counter-clockwise, smallest first
  std::vector<std::array<index, 3> > edge;       ///< side i = (vertex[i], vertex[i+1]): an edge id
  std::vector<std::array<index, 3> > neighbour;  ///< face across side i, -1 across a boundary
  std::vector<index> face_begin;                 ///< CSR offsets of `faces_around`
  std::vector<index> faces_around;               ///< faces of each vertex in rotation order
  std::vector<char> on_boundary;                 ///< per vertex
  index number_of_edges = 0;                     ///< edge ids are < this

  index number_of_faces() const { return index(vertex.size()); }
  /// Position (0, 1 or 2) of `v` in face `f`.
  int corner(index f, index v) const { return vertex[f][0] == v ? 0 : (vertex[f][1] == v ? 1 : 2); }
  /// The other two vertices of `f` after `v`, counter-clockwise.
  std::array<index, 2> after(index f, index v) const
  {
    const int c = corner(f, v);
    return {{vertex[f][(c + 1) % 3], vertex[f][(c + 2) % 3]}};
  }
};

/// Whether the real vertex `v` of `a` lies on a boundary (a neighbour is
/// virtual) (`Triangle_arrays::on_boundary`).
inline bool on_boundary(const Mesh_arrays& a, Mesh_arrays::index v)
{
  for(const Mesh_arrays::index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h)
    if(a.is_virtual(a.target[*h])) return true;
  return false;
}

/// The real faces of `a` (those without virtual vertex).
inline Triangle_arrays make_triangle_arrays(const Mesh_arrays& a)
{
  typedef Mesh_arrays::index index;
  Triangle_arrays t;
  const index n = a.number_of_real_vertices;
  const index nh = a.number_of_halfedges();
  t.number_of_vertices = n;
  t.number_of_edges = nh / 2;

  // Each real face once, as (smallest vertex, next, next) counter-clockwise,
  // in lexicographic order: enumerated from its smallest vertex, by
  // increasing vertex, and sorted within a vertex's own few faces (a global
  // sort of the faces cost three quarters of the curvature stage).
  const index nf_estimate = index(nh / 3);
  t.vertex.reserve(nf_estimate);
  std::vector<std::array<index, 3> > hs;
  hs.reserve(nf_estimate);
  std::vector<std::pair<std::array<index, 3>, std::array<index, 3> > > own; // faces of v: (vertices, halfedges)
  for(index v = 0; v < n; ++v) {
    own.clear();
    for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
      const index h1 = a.next[*h], h2 = a.next[h1];
      const index u = a.target[*h], w = a.target[h1];
      if(a.is_virtual(u) || a.is_virtual(w) || !(v < u && v < w)) continue;
      own.push_back({{{v, u, w}}, {{*h, h1, h2}}});
    }
    std::sort(own.begin(), own.end());
    for(const auto& f : own) t.vertex.push_back(f.first), hs.push_back(f.second);
  }
  const index nf = index(t.vertex.size());

  std::vector<index> face_of(nh, -1);
  for(index f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) face_of[hs[f][i]] = f;
  t.edge.resize(nf);
  t.neighbour.resize(nf);
  for(index f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      t.edge[f][i] = hs[f][i] >> 1;
      t.neighbour[f][i] = face_of[Mesh_arrays::opposite(hs[f][i])];
    }

  // Faces around each vertex: the face of each outgoing halfedge, in rotation order.
  t.face_begin.assign(n + 1, 0);
  t.on_boundary.assign(n, 0);
  t.faces_around.reserve(3 * std::size_t(nf));
  for(index v = 0; v < n; ++v) {
    t.face_begin[v] = index(t.faces_around.size());
    t.on_boundary[v] = on_boundary(a, v);
    for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h)
      if(face_of[*h] != -1) t.faces_around.push_back(face_of[*h]);
  }
  t.face_begin[n] = index(t.faces_around.size());
  return t;
}

/// Calls `fn(p, q, r)` for every face around the real vertex `v`, in rotation
/// order: `p` is `v`'s point, `q` and `r` those of the next two corners of
/// the face, counter-clockwise.
template <class Function>
void for_each_corner(const Mesh_arrays& a, const Triangle_arrays& t, Mesh_arrays::index v, Function fn)
{
  for(Mesh_arrays::index j = t.face_begin[v]; j < t.face_begin[v + 1]; ++j) {
    const auto qr = t.after(t.faces_around[j], v);
    fn(a.point[v], a.point[qr[0]], a.point[qr[1]]);
  }
}

/// Per vertex: the sum of the corner angles of its faces, the mixed Voronoi
/// area of Meyer, Desbrun, Schroeder, Barr 2002 (Voronoi area of the corner
/// for a non-obtuse triangle; for an obtuse one, area/2 at the obtuse corner
/// and area/4 at the others), and the area-weighted normal (not normalised).
struct Vertex_geometry
{
  std::vector<double> angle_sum;
  std::vector<double> mixed_area;
  std::vector<Vec3> normal;
};

/// `vertex_geometry` over `corners(v, fn)`, which calls `fn(p, q, r)` for
/// every face around v as `for_each_corner` does; no normals when
/// `with_normals` is false.
template <class Corners>
Vertex_geometry vertex_geometry_over(Mesh_arrays::index n, const Corners& corners, bool with_normals = true)
{
  typedef Mesh_arrays::index index;
  Vertex_geometry g;
  g.angle_sum.assign(n, 0.);
  g.mixed_area.assign(n, 0.);
  if(with_normals) g.normal.assign(n, Vec3{{0., 0., 0.}});
  for(index v = 0; v < n; ++v) {
    corners(v, [&](const Vec3& p, const Vec3& q, const Vec3& r) {
      const Vec3 pq = q - p, pr = r - p, qr = r - q;
      const Vec3 n2 = cross(pq, pr); // twice the area, along the face normal
      const double twice_area = norm(n2);
      const double dp = dot(pq, pr), dq = -dot(pq, qr), dr = dot(pr, qr);
      g.angle_sum[v] += std::atan2(twice_area, dp);
      if(with_normals) g.normal[v] = g.normal[v] + n2;
      double area;
      if(dp < 0.) area = twice_area / 4.;                     // obtuse at v
      else if(dq < 0. || dr < 0.) area = twice_area / 8.;     // obtuse elsewhere
      else area = (dot(pq, pq) * dr + dot(pr, pr) * dq) / (8. * twice_area); // (|pq|^2 cot r + |pr|^2 cot q) / 8
      g.mixed_area[v] += area;
    });
  }
  return g;
}

inline Vertex_geometry vertex_geometry(const Mesh_arrays& a, const Triangle_arrays& t)
{
  return vertex_geometry_over(t.number_of_vertices, [&](Mesh_arrays::index v, const auto& fn) {
    for_each_corner(a, t, v, fn);
  });
}

/// `for_each_corner` read from the halfedges of `a`, without `Triangle_arrays`:
/// the faces of v's outgoing halfedges in their order (that of
/// `Triangle_arrays::faces_around`), the caps of the boundary loops left out,
/// with the same corners, so sums over them are the same to the bit.
template <class Function>
void for_each_corner(const Mesh_arrays& a, Mesh_arrays::index v, Function fn)
{
  for(const Mesh_arrays::index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
    const Mesh_arrays::index q = a.target[*h], r = a.target[a.next[*h]];
    if(a.is_virtual(q) || a.is_virtual(r)) continue;
    fn(a.point[v], a.point[q], a.point[r]);
  }
}

/// The corner angle sums and mixed areas (no normals) from the halfedges of
/// `a`: what the Gaussian curvature needs.  Why not through
/// `Triangle_arrays`: building them touches six arrays of the faces' size,
/// half of the constriction refinement's curvature stage on 1M faces.
inline Vertex_geometry vertex_angles_and_areas(const Mesh_arrays& a)
{
  return vertex_geometry_over(
    a.number_of_real_vertices, [&](Mesh_arrays::index v, const auto& fn) { for_each_corner(a, v, fn); }, false);
}

/// Per real vertex: the angle defect (2 pi, pi on a boundary, minus the
/// corner angles; unitless) and the mixed area in the unit of `a`.
struct Defects_and_areas
{
  std::vector<double> defect, mixed_area;
};

inline Defects_and_areas angle_defects_and_areas(const Mesh_arrays& a)
{
  Vertex_geometry g = vertex_angles_and_areas(a);
  for(Mesh_arrays::index v = 0; v < a.number_of_real_vertices; ++v)
    g.angle_sum[std::size_t(v)] = (on_boundary(a, v) ? pi : 2. * pi) - g.angle_sum[std::size_t(v)];
  return {std::move(g.angle_sum), std::move(g.mixed_area)};
}

/// Per vertex +1 or -1: -1 on a closed component whose faces turn inward
/// (negative enclosed volume), so that `sign * normal` points out of the
/// solid; +1 on open components, whose only orientation is the faces' one.
/// Why: "convex" is a property of the solid; a mesh stored inside out (the
/// Cyberware horse is) must not turn its tips into pits.
inline std::vector<signed char> outward_signs(const Mesh_arrays& a)
{
  typedef Mesh_arrays::index index;
  std::vector<index> component;
  const index nc = connected_components(a, component);
  std::vector<char> closed(nc, 1);
  std::vector<index> origin(nc, -1);
  const index n = a.number_of_real_vertices;
  for(index v = 0; v < n; ++v) {
    if(on_boundary(a, v)) closed[component[v]] = 0;
    if(origin[component[v]] == -1) origin[component[v]] = v;
  }
  // Every real face once, from its smallest vertex, counter-clockwise.
  std::vector<double> volume(nc, 0.);
  for(index v = 0; v < n; ++v)
    for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
      const index q = a.target[*h], r = a.target[a.next[*h]];
      if(a.is_virtual(q) || a.is_virtual(r) || q < v || r < v) continue;
      const Vec3& o = a.point[origin[component[v]]];
      volume[component[v]] += dot(a.point[v] - o, cross(a.point[q] - o, a.point[r] - o));
    }
  std::vector<signed char> sign(n, 1);
  for(index v = 0; v < n; ++v)
    if(closed[component[v]] && volume[component[v]] < 0.) sign[v] = -1;
  return sign;
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_INTERNAL_TRIANGLE_ARRAYS_H
