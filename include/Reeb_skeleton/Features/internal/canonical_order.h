// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A numbering of vertices and faces that depends on the geometry only, for
// the tie-breaks of the classification (SPEC: invariance under vertex
// re-ordering).  Thinning, label propagation and region growing visit
// elements in order of a distance; exact ties are common on regular or
// symmetric meshes, and breaking them by index makes the result follow the
// input's numbering.  Breaking them by these ranks does not.  Sums over a
// face's three corners go in rank order too, so that they are bit-identical
// whatever rotation of the face the input lists.

#ifndef REEB_SKELETON_FEATURES_INTERNAL_CANONICAL_ORDER_H
#define REEB_SKELETON_FEATURES_INTERNAL_CANONICAL_ORDER_H

#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/internal/Triangle_arrays.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// `d` on a grid of step `q`: distances that differ by rounding only (a
/// model scaled by 1e-3 is not exactly 1e-3 times the model) compare equal,
/// and their tie goes to the ranks as an exact tie would.
inline std::int64_t quantised(double d, double q) { return std::int64_t(std::llround(d / q)); }

/// The grid step for distances up to `extent`: a billionth of it.
inline double quantum(double extent) { return extent > 0. ? 1e-9 * extent : 1.; }

struct Canonical_order
{
  typedef Mesh_arrays::index index;
  std::vector<index> vertex_rank;           ///< rank of a real vertex by its point (lexicographic)
  std::vector<index> face_rank;             ///< rank of a face by its corners' ranks, sorted
  std::vector<index> face_by_rank;          ///< inverse of `face_rank`
  std::vector<std::array<index, 3> > corners; ///< per face, its vertices by increasing rank

  Canonical_order(const Mesh_arrays& a, const Triangle_arrays& t)
  {
    const index n = t.number_of_vertices, nf = t.number_of_faces();
    std::vector<index> by_point(n);
    for(index v = 0; v < n; ++v) by_point[v] = v;
    // Coincident points (a degenerate but valid input) fall back to the
    // index: the only case where the numbering can still show.
    std::sort(by_point.begin(), by_point.end(),
              [&](index u, index v) { return a.point[u] != a.point[v] ? a.point[u] < a.point[v] : u < v; });
    vertex_rank.resize(n);
    for(index i = 0; i < n; ++i) vertex_rank[by_point[i]] = i;
    corners.resize(nf);
    std::vector<std::array<index, 3> > key(nf);
    for(index f = 0; f < nf; ++f) {
      corners[f] = t.vertex[f];
      std::sort(corners[f].begin(), corners[f].end(),
                [&](index u, index v) { return vertex_rank[u] < vertex_rank[v]; });
      for(int i = 0; i < 3; ++i) key[f][i] = vertex_rank[corners[f][i]];
    }
    std::vector<index> by_key(nf);
    for(index f = 0; f < nf; ++f) by_key[f] = f;
    std::sort(by_key.begin(), by_key.end(), [&](index f, index g) { return key[f] < key[g]; });
    face_rank.resize(nf);
    for(index i = 0; i < nf; ++i) face_rank[by_key[i]] = i;
    face_by_rank = std::move(by_key);
  }

  bool vertex_less(index u, index v) const { return vertex_rank[u] < vertex_rank[v]; }
  bool face_less(index f, index g) const { return face_rank[f] < face_rank[g]; }

  /// x[c0] + x[c1] + x[c2] over the corners of `f` in rank order.
  template <class Values>
  auto corner_sum(index f, const Values& x) const -> typename Values::value_type
  {
    const auto& c = corners[f];
    return x[c[0]] + x[c[1]] + x[c[2]];
  }

  /// The centroid of face `f`, summed in rank order.
  Vec3 centroid(const Mesh_arrays& a, index f) const { return (1. / 3.) * corner_sum(f, a.point); }

  /// The area of face `f`, from its lowest-ranked corner.
  double area(const Mesh_arrays& a, index f) const
  {
    const auto& c = corners[f];
    return norm(cross(a.point[c[1]] - a.point[c[0]], a.point[c[2]] - a.point[c[0]])) / 2.;
  }
};

/// The vertices by decreasing distance from the mesh's area centroid
/// (quantised: distances that differ by rounding only tie), ties by
/// `c.vertex_rank`.  A rigid motion or a uniform scale moves the centroid
/// with the mesh, so the order survives them, and a re-ordering too (sums
/// in rank order); only vertices at the same quantised distance fall back
/// to the coordinates' order.  The sampled integral invariants take their
/// centres in this order, outermost first.
inline std::vector<Mesh_arrays::index> rigid_order(const Mesh_arrays& a, const Triangle_arrays& t,
                                                   const Canonical_order& c)
{
  typedef Mesh_arrays::index index;
  const index n = t.number_of_vertices, nf = t.number_of_faces();
  Vec3 centroid = {{0., 0., 0.}};
  double area = 0.;
  for(index i = 0; i < nf; ++i) {
    const index f = c.face_by_rank[i];
    const double af = c.area(a, f);
    centroid = centroid + af * c.centroid(a, f);
    area += af;
  }
  if(area > 0.) centroid = (1. / area) * centroid;
  std::vector<double> d(n);
  double extent = 0.;
  for(index v = 0; v < n; ++v) extent = (std::max)(extent, d[v] = norm(a.point[v] - centroid));
  const double q = quantum(extent);
  std::vector<std::int64_t> key(n);
  for(index v = 0; v < n; ++v) key[v] = quantised(d[v], q);
  std::vector<index> order(n);
  for(index v = 0; v < n; ++v) order[v] = v;
  std::sort(order.begin(), order.end(),
            [&](index u, index v) { return key[u] != key[v] ? key[u] > key[v] : c.vertex_less(u, v); });
  return order;
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_FEATURES_INTERNAL_CANONICAL_ORDER_H
