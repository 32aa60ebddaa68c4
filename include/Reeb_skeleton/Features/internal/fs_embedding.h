// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The image manifold of Lai et al. 2007 (section II-A): every point x of the
// surface maps to (x, W n(x)) in R^6, W = w * (unit length of the model), so
// that lengths measured there are feature sensitive (SPEC 4.1).  This file
// holds what every fs computation shares: the unit length, the normals at a
// scale epsilon, and the R^6 length of an edge.
//
// Unit length.  The paper scales the model into the unit cube.  An axis-aligned
// box changes under rotation, so the unit here is the diameter of the smallest
// ball about the area centroid holding the mesh (`centroid_ball_diameter`, the
// reference length of the Tailor curvature): a sphere of radius R gets R = 1/2
// in model units, as it does in a unit cube; every model fits in the unit cube
// in every orientation.

#ifndef REEB_SKELETON_FEATURES_INTERNAL_FS_EMBEDDING_H
#define REEB_SKELETON_FEATURES_INTERNAL_FS_EMBEDDING_H

#include <Reeb_skeleton/Curvature/Tailor_curvature.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/internal/Triangle_arrays.h>

#include <cmath>
#include <string>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// What the fs metric needs of a mesh, in the unit of its `Mesh_arrays`
/// (the input's times `Mesh_arrays::scale`): callers divide lengths by the
/// scale where they leave the package.
struct Fs_embedding
{
  double weight = 0.;       ///< w, relative to the unit length (paper: 0.03 - 0.2)
  double unit = 1.;         ///< the model's unit length (arrays' unit)
  double normal_scale = 0.; ///< epsilon, relative to the unit length
  std::vector<Vec3> normal; ///< per real vertex, unit, outward on closed components

  /// W: the weight of the normal part (arrays' unit).
  double normal_weight() const { return weight * unit; }

  /// Length in R^6 of the segment between the images of real vertices u, v.
  double length(const std::vector<Vec3>& point, Mesh_arrays::index u, Mesh_arrays::index v) const
  {
    const Vec3 dx = point[u] - point[v], dn = normal[u] - normal[v];
    const double W = normal_weight();
    return std::sqrt(dot(dx, dx) + W * W * dot(dn, dn));
  }
};

inline void check_fs_parameters(double weight, double normal_scale)
{
  if(!(weight >= 0.) || !std::isfinite(weight))
    throw Bad_input(Input_problem::invalid_parameter,
                    "fs_weight must be finite and >= 0, got " + std::to_string(weight));
  if(!(normal_scale >= 0.) || !std::isfinite(normal_scale))
    throw Bad_input(Input_problem::invalid_parameter,
                    "normal_scale must be finite and >= 0, got " + std::to_string(normal_scale));
}

/// Unit vertex normals.  At scale 0: the angle-weighted mean of the normals of
/// the faces around the vertex (it does not depend on how a flat region is
/// triangulated).  At scale `radius > 0` (input units): the area-weighted mean
/// of the normals of the faces whose centroid lies within `radius` of the
/// vertex, grown over face adjacency from the vertex's own faces (so a thin
/// wall's other side is not mixed in): a plane fit over a neighbourhood of
/// that size, which is what a noisy scan needs (paper, "Noise and scale").
/// Signs: outward on closed components (`outward_signs`).
inline std::vector<Vec3> vertex_normals_at_scale(const Mesh_arrays& a, const Triangle_arrays& t, double radius)
{
  typedef Mesh_arrays::index index;
  const index n = t.number_of_vertices, nf = t.number_of_faces();
  std::vector<Vec3> face_normal(nf), centroid(nf);
  std::vector<double> area(nf);
  for(index f = 0; f < nf; ++f) {
    const Vec3 &p = a.point[t.vertex[f][0]], &q = a.point[t.vertex[f][1]], &r = a.point[t.vertex[f][2]];
    const Vec3 c = cross(q - p, r - p);
    area[f] = norm(c) / 2.;
    face_normal[f] = normalized(c);
    centroid[f] = (1. / 3.) * (p + q + r);
  }
  std::vector<Vec3> normal(n, Vec3{{0., 0., 0.}});
  if(radius <= 0.) {
    for(index v = 0; v < n; ++v)
      for(index j = t.face_begin[v]; j < t.face_begin[v + 1]; ++j) {
        const index f = t.faces_around[j];
        const auto qr = t.after(f, v);
        const double angle = angle_between(a.point[qr[0]] - a.point[v], a.point[qr[1]] - a.point[v]);
        normal[v] = normal[v] + angle * face_normal[f];
      }
  } else {
    std::vector<unsigned> mark(nf, 0u);
    std::vector<index> stack;
    const double r2 = radius * radius;
    for(index v = 0; v < n; ++v) {
      const unsigned stamp = unsigned(v) + 1u;
      stack.clear();
      for(index j = t.face_begin[v]; j < t.face_begin[v + 1]; ++j) {
        mark[t.faces_around[j]] = stamp;
        stack.push_back(t.faces_around[j]);
      }
      while(!stack.empty()) {
        const index f = stack.back();
        stack.pop_back();
        normal[v] = normal[v] + area[f] * face_normal[f];
        for(int i = 0; i < 3; ++i) {
          const index g = t.neighbour[f][i];
          if(g < 0 || mark[g] == stamp) continue;
          mark[g] = stamp;
          const Vec3 d = centroid[g] - a.point[v];
          if(dot(d, d) <= r2) stack.push_back(g);
        }
      }
    }
  }
  const std::vector<signed char> sign = outward_signs(a);
  for(index v = 0; v < n; ++v) normal[v] = double(sign[v]) * normalized(normal[v]);
  return normal;
}

/// The embedding of `a` for weight `w` and normal scale `epsilon` (both
/// relative to the unit length); `unit <= 0` means the default unit length.
inline Fs_embedding make_fs_embedding(const Mesh_arrays& a, const Triangle_arrays& t, double weight,
                                      double normal_scale, double unit = -1.)
{
  check_fs_parameters(weight, normal_scale);
  Fs_embedding e;
  e.weight = weight;
  e.normal_scale = normal_scale;
  // A given unit is in the input's length unit; the arrays are scaled.
  e.unit = unit > 0. ? unit * a.scale : centroid_ball_diameter(a, t);
  if(!(e.unit > 0.)) e.unit = 1.; // a single degenerate face: rejected by the entry points anyway
  e.normal = vertex_normals_at_scale(a, t, normal_scale * e.unit);
  return e;
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_FEATURES_INTERNAL_FS_EMBEDDING_H
