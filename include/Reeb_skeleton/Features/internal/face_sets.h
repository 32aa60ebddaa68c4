// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Sets of faces of `Triangle_arrays` (one char per face) and the graph
// morphology of Lai et al. 2007, section III-B (SPEC 4.4): the structuring
// element is the topological disk, i.e. a dilation adds every face that
// shares a vertex with the set.  CGAL's `expand_face_selection` /
// `reduce_face_selection` do the same on a FaceGraph (tested equal), but they
// walk halfedges and keep `std::set`s of descriptors; on index arrays one
// step is a pass over the faces, and the classification runs hundreds.

#ifndef REEB_SKELETON_FEATURES_INTERNAL_FACE_SETS_H
#define REEB_SKELETON_FEATURES_INTERNAL_FACE_SETS_H

#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/internal/Triangle_arrays.h>

#include <algorithm>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

typedef std::vector<char> Face_set;

/// Adds, `k` times, every face sharing a vertex with the set.
inline void dilate(const Triangle_arrays& t, Face_set& s, unsigned k = 1)
{
  std::vector<char> touched(t.number_of_vertices);
  for(unsigned i = 0; i < k; ++i) {
    std::fill(touched.begin(), touched.end(), 0);
    for(Mesh_arrays::index f = 0; f < t.number_of_faces(); ++f)
      if(s[f])
        for(auto v : t.vertex[f]) touched[v] = 1;
    for(Mesh_arrays::index f = 0; f < t.number_of_faces(); ++f)
      if(!s[f]) s[f] = touched[t.vertex[f][0]] | touched[t.vertex[f][1]] | touched[t.vertex[f][2]];
  }
}

/// Removes, `k` times, every face sharing a vertex with a face outside the
/// set (the mesh boundary is not "outside", as in CGAL).
inline void erode(const Triangle_arrays& t, Face_set& s, unsigned k = 1)
{
  for(auto& x : s) x = !x;
  dilate(t, s, k);
  for(auto& x : s) x = !x;
}

/// Dilation then erosion: fills gaps and holes up to ~2k rings wide; extensive, idempotent.
inline void close(const Triangle_arrays& t, Face_set& s, unsigned k = 1)
{
  dilate(t, s, k);
  erode(t, s, k);
}

/// Erosion then dilation: removes parts up to ~2k rings wide; anti-extensive, idempotent.
inline void open(const Triangle_arrays& t, Face_set& s, unsigned k = 1)
{
  erode(t, s, k);
  dilate(t, s, k);
}

/// Edge-connected components of the faces with `s[f] == value`: `component`
/// gets their ids (by smallest face), -1 elsewhere; returns their number.
inline Mesh_arrays::index face_components(const Triangle_arrays& t, const Face_set& s, char value,
                                          std::vector<Mesh_arrays::index>& component)
{
  typedef Mesh_arrays::index index;
  component.assign(t.number_of_faces(), -1);
  std::vector<index> stack;
  index nc = 0;
  for(index f0 = 0; f0 < t.number_of_faces(); ++f0) {
    if(bool(s[f0]) != bool(value) || component[f0] != -1) continue;
    component[f0] = nc;
    stack.assign(1, f0);
    while(!stack.empty()) {
      const index f = stack.back();
      stack.pop_back();
      for(index g : t.neighbour[f])
        if(g >= 0 && bool(s[g]) == bool(value) && component[g] == -1) component[g] = nc, stack.push_back(g);
    }
    ++nc;
  }
  return nc;
}

/// Area of every face.
inline std::vector<double> face_areas(const Mesh_arrays& a, const Triangle_arrays& t)
{
  std::vector<double> area(t.number_of_faces());
  for(Mesh_arrays::index f = 0; f < t.number_of_faces(); ++f) {
    const auto& v = t.vertex[f];
    area[f] = norm(cross(a.point[v[1]] - a.point[v[0]], a.point[v[2]] - a.point[v[0]])) / 2.;
  }
  return area;
}

/// Flips every component of the faces with `s[f] == value` whose area is
/// below `min_area`: with `value = 1` it removes small regions (cleaning),
/// with `value = 0` it fills small holes.
inline void flip_small_components(const Triangle_arrays& t, const std::vector<double>& area, Face_set& s,
                                  char value, double min_area)
{
  std::vector<Mesh_arrays::index> c;
  const Mesh_arrays::index nc = face_components(t, s, value, c);
  std::vector<double> total(nc, 0.);
  for(Mesh_arrays::index f = 0; f < t.number_of_faces(); ++f)
    if(c[f] >= 0) total[c[f]] += area[f];
  for(Mesh_arrays::index f = 0; f < t.number_of_faces(); ++f)
    if(c[f] >= 0 && total[c[f]] < min_area) s[f] = !value;
}

/// Hysteresis thresholding (Canny): the edge-connected components of `weak`
/// that hold a face of `strong` (`strong` should be a subset of `weak`; its
/// faces outside `weak` are kept too).
inline Face_set hysteresis(const Triangle_arrays& t, const Face_set& strong, const Face_set& weak)
{
  Face_set u(weak);
  for(std::size_t f = 0; f < u.size(); ++f) u[f] = u[f] | strong[f];
  std::vector<Mesh_arrays::index> c;
  const Mesh_arrays::index nc = face_components(t, u, 1, c);
  std::vector<char> keep(nc, 0);
  for(std::size_t f = 0; f < u.size(); ++f)
    if(strong[f]) keep[c[f]] = 1;
  for(std::size_t f = 0; f < u.size(); ++f) u[f] = c[f] >= 0 && keep[c[f]];
  return u;
}

/// Faces with at least `min_positive` vertices `v` where `positive[v]`
/// (the paper's "black" faces: two of three).
inline Face_set faces_from_vertices(const Triangle_arrays& t, const std::vector<char>& positive, int min_positive = 2)
{
  Face_set s(t.number_of_faces(), 0);
  for(Mesh_arrays::index f = 0; f < t.number_of_faces(); ++f)
    s[f] = positive[t.vertex[f][0]] + positive[t.vertex[f][1]] + positive[t.vertex[f][2]] >= min_positive;
  return s;
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_FEATURES_INTERNAL_FACE_SETS_H
