// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An intrinsic triangulation: the triangles of a mesh described by their edge
// lengths only, and the intrinsic Delaunay edge flips of Bobenko and
// Springborn (2007), as used for Laplacians by Fisher, Springborn, Schroeder
// and Bobenko (2007) and Sharp and Crane (2020).
//
// Why flips: the cotangent weight of an edge is (cot a + cot b) / 2, with a
// and b the angles opposite it; an obtuse or needle triangle makes it
// negative or huge.  Flipping every edge where a + b > pi gives the intrinsic
// Delaunay triangulation of the same surface (same metric, same area), on
// which every weight is >= 0 and the operator converges like on a good mesh.
//
// Why not CGAL's `Heat_method_3::Intrinsic_Delaunay_triangulation_3`: it is
// an undocumented class of the heat method's internals that hides its edge
// lengths behind a face-graph adaptor of a full mesh copy, with hash maps per
// vertex; the assembly here needs only lengths per halfedge slot.
//
// Storage: face f owns the halfedge slots 3f, 3f+1, 3f+2, counter-clockwise;
// slot h runs from `tail[h]` to the tail of the next slot of its face.
// A flip rewrites the two faces' slots; an intrinsic triangulation may have
// two edges between the same vertices, or an edge from a vertex to itself
// (a Delta-complex); nothing here assumes otherwise.

#ifndef REEB_SKELETON_SPECTRAL_INTERNAL_INTRINSIC_TRIANGULATION_H
#define REEB_SKELETON_SPECTRAL_INTERNAL_INTRINSIC_TRIANGULATION_H

#include <Reeb_skeleton/internal/Triangle_arrays.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

struct Intrinsic_triangulation
{
  typedef Index index;

  std::vector<index> tail;   ///< per slot: its first vertex
  std::vector<index> twin;   ///< per slot: the slot of the same edge in the other face, -1 on a boundary
  std::vector<double> length; ///< per slot: the edge length (equal on twins)
  std::size_t flips = 0;     ///< edge flips done by `make_delaunay`
  double mollification = 0.; ///< length added to every edge by `mollify`

  index number_of_faces() const { return index(tail.size() / 3); }
  static index next(index h) { return h - h % 3 + (h % 3 + 1) % 3; }
  static index prev(index h) { return h - h % 3 + (h % 3 + 2) % 3; }
  index head(index h) const { return tail[next(h)]; }

  /// Twice the area of the face of slot `h`, by Kahan's stable Heron formula.
  double twice_area(index h) const { return twice_area(length[h], length[next(h)], length[prev(h)]); }

  static double twice_area(double a, double b, double c)
  {
    // Sorted a >= b >= c; the parentheses are Kahan's (the product of four
    // non-negative factors when the triangle inequality holds).
    if(a < b) std::swap(a, b);
    if(b < c) std::swap(b, c);
    if(a < b) std::swap(a, b);
    const double p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
    return p > 0. ? 0.5 * std::sqrt(p) : 0.;
  }

  /// Cotangent of the corner opposite slot `h` in its face.
  double cot_opposite(index h) const
  {
    const double a = length[h], b = length[next(h)], c = length[prev(h)];
    const double t = twice_area(a, b, c);
    return (b * b + c * c - a * a) / (2. * t);
  }
};

/// The real triangles of `t` (numbered as in `t`) with the lengths of `points`.
inline Intrinsic_triangulation make_intrinsic_triangulation(const Triangle_arrays& t, const std::vector<Vec3>& points)
{
  typedef Mesh_arrays::index index;
  Intrinsic_triangulation it;
  const index nf = t.number_of_faces();
  it.tail.resize(3 * std::size_t(nf));
  it.twin.assign(3 * std::size_t(nf), -1);
  it.length.resize(3 * std::size_t(nf));
  for(index f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const index h = 3 * f + i;
      it.tail[h] = t.vertex[f][i];
      it.length[h] = norm(points[t.vertex[f][(i + 1) % 3]] - points[t.vertex[f][i]]);
      const index g = t.neighbour[f][i];
      if(g == -1) continue;
      // The side of g with the same edge id (a side of g may not be unique
      // only in a Delta-complex, never in an input mesh).
      for(int j = 0; j < 3; ++j)
        if(t.edge[g][j] == t.edge[f][i]) it.twin[h] = 3 * g + j;
    }
  return it;
}

/// Makes every triangle satisfy the triangle inequality with slack `delta`
/// by adding the smallest sufficient length to every edge (Sharp and Crane
/// 2020, "mollification").  Needed only for (nearly) degenerate triangles,
/// which the package's input checks mostly reject; it keeps the cotangents
/// finite on the rest.
inline void mollify(Intrinsic_triangulation& it, double delta)
{
  double eps = 0.;
  for(Intrinsic_triangulation::index h = 0; h < Intrinsic_triangulation::index(it.tail.size()); ++h) {
    const double slack = it.length[it.next(h)] + it.length[it.prev(h)] - it.length[h];
    eps = (std::max)(eps, delta - slack);
  }
  if(eps <= 0.) return;
  for(double& l : it.length) l += eps;
  it.mollification = eps;
}

/// Flips edges until every interior edge is intrinsic Delaunay
/// (cot a + cot b >= -tolerance).  Deterministic: edges are examined from a
/// stack seeded in slot order.  Returns false if `max_flips` was reached
/// (the triangulation is then valid but not Delaunay everywhere).
inline bool make_delaunay(Intrinsic_triangulation& it, std::size_t max_flips, double tolerance = 1e-10)
{
  typedef Intrinsic_triangulation::index index;
  const index ns = index(it.tail.size());
  std::vector<char> queued(ns, 0);
  std::vector<index> stack;
  stack.reserve(ns / 2);
  for(index h = ns - 1; h >= 0; --h)
    if(it.twin[h] > h) stack.push_back(h), queued[h] = 1;
  auto push = [&](index h) {
    if(it.twin[h] == -1 || queued[h] || queued[it.twin[h]]) return;
    queued[h] = 1;
    stack.push_back(h);
  };

  while(!stack.empty()) {
    const index h = stack.back();
    stack.pop_back();
    queued[h] = 0;
    const index t = it.twin[h];
    if(t == -1 || it.cot_opposite(h) + it.cot_opposite(t) >= -tolerance) continue;
    if(it.flips == max_flips) return false;

    // Faces (i j k) through h = i->j and (j i l) through t = j->i become
    // (l k i) through h and (k l j) through t.
    const index hn = it.next(h), hp = it.prev(h), tn = it.next(t), tp = it.prev(t);
    const index i = it.tail[h], j = it.tail[t], k = it.tail[hp], l = it.tail[tp];
    // New length |k - l|: unfold both triangles in the plane, i at the
    // origin, j on the positive x axis, k above, l below.
    const double lij = it.length[h];
    const double lik = it.length[hp], ljk = it.length[hn], lil = it.length[tn], ljl = it.length[tp];
    const double xk = (lik * lik - ljk * ljk + lij * lij) / (2. * lij);
    const double yk = std::sqrt((std::max)(0., lik * lik - xk * xk));
    const double xl = (lil * lil - ljl * ljl + lij * lij) / (2. * lij);
    const double yl = -std::sqrt((std::max)(0., lil * lil - xl * xl));
    const double lkl = std::hypot(xk - xl, yk - yl);

    // Old slot -> new slot of the six halfedges of the two faces.
    struct Moved { index from, to, tail; double length; };
    const Moved moved[6] = {
      {h, h, l, lkl},         {hp, hn, k, lik}, {tn, hp, i, lil},
      {t, t, k, lkl},         {tp, tn, l, ljl}, {hn, tp, j, ljk}};
    index old_twin[6];
    for(int m = 0; m < 6; ++m) old_twin[m] = it.twin[moved[m].from];
    auto renamed = [&](index s) {
      for(int m = 0; m < 6; ++m)
        if(moved[m].from == s) return moved[m].to;
      return s;
    };
    for(int m = 0; m < 6; ++m) {
      const Moved& x = moved[m];
      it.tail[x.to] = x.tail;
      it.length[x.to] = x.length;
    }
    for(int m = 0; m < 6; ++m) {
      const index tw = m == 0 ? t : (m == 3 ? h : (old_twin[m] == -1 ? -1 : renamed(old_twin[m])));
      it.twin[moved[m].to] = tw;
      if(tw != -1) it.twin[tw] = moved[m].to;
    }
    (void)i, (void)j;
    ++it.flips;
    for(index s : {hn, hp, tn, tp}) push(s);
  }
  return true;
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SPECTRAL_INTERNAL_INTRINSIC_TRIANGULATION_H
