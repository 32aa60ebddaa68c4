// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Averaging a vertex scalar over 1-rings: what makes a noisy per-vertex
// measure (discrete Gaussian curvature, Tailor angles) usable at the scale
// of a few edges.

#ifndef REEB_SKELETON_REFINEMENT_INTERNAL_SMOOTH_OVER_RINGS_H
#define REEB_SKELETON_REFINEMENT_INTERNAL_SMOOTH_OVER_RINGS_H

#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/internal/Triangle_arrays.h> // Vec3 arithmetic

#include <cstddef>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// A third of the area of the real faces around each real vertex (its
/// barycentric area).
inline std::vector<double> barycentric_areas(const Mesh_arrays& a)
{
  std::vector<double> area(std::size_t(a.number_of_real_vertices), 0.);
  for(Index h = 0; h < a.number_of_halfedges(); ++h) {
    const Index h1 = a.next[std::size_t(h)];
    if(h1 < 0) continue;
    const Index h2 = a.next[std::size_t(h1)];
    if(h > h1 || h > h2) continue; // each face once, from its smallest halfedge
    const Index u = a.target[std::size_t(h)], v = a.target[std::size_t(h1)], w = a.target[std::size_t(h2)];
    if(a.is_virtual(u) || a.is_virtual(v) || a.is_virtual(w)) continue;
    const Vec3& p = a.point[std::size_t(u)];
    const Vec3 e1 = a.point[std::size_t(v)] - p, e2 = a.point[std::size_t(w)] - p;
    const double third = 0.5 * norm(cross(e1, e2)) / 3.;
    area[std::size_t(u)] += third, area[std::size_t(v)] += third, area[std::size_t(w)] += third;
  }
  return area;
}

/// `passes` rounds of replacing every real vertex's value by the mean over
/// itself and its real neighbours, weighted by `weight` (e.g. the vertex
/// areas, so that the mean of a density is its integral over the ring
/// divided by the ring's area: the noise of a discrete curvature density
/// is skewed, and an unweighted mean of it is biased); empty: equal weights.
inline void smooth_over_rings(const Mesh_arrays& a, std::vector<double>& x, std::size_t passes,
                              const std::vector<double>& weight = {})
{
  if(passes == 0) return;
  std::vector<double> y(x.size());
  const bool weighted = weight.size() == x.size();
  for(std::size_t p = 0; p < passes; ++p) {
    for(Index v = 0; v < a.number_of_real_vertices; ++v) {
      const double wv = weighted ? weight[std::size_t(v)] : 1.;
      double sum = wv * x[std::size_t(v)], total = wv;
      for(const Index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
        const Index u = a.target[*h];
        if(a.is_virtual(u)) continue;
        const double wu = weighted ? weight[std::size_t(u)] : 1.;
        sum += wu * x[std::size_t(u)], total += wu;
      }
      y[std::size_t(v)] = total > 0. ? sum / total : x[std::size_t(v)];
    }
    x.swap(y);
  }
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_REFINEMENT_INTERNAL_SMOOTH_OVER_RINGS_H
