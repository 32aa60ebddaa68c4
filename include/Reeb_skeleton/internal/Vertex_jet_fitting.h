// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The principal curvatures at one vertex by a degree-2 jet fitted to its
// k-ring (CGAL's `Monge_via_jet_fitting`): what `Principal_curvatures`
// computes at every vertex, and `Minimum_curvature_on_demand` at the
// vertices a stage asks for.

#ifndef REEB_SKELETON_INTERNAL_VERTEX_JET_FITTING_H
#define REEB_SKELETON_INTERNAL_VERTEX_JET_FITTING_H

#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/internal/Triangle_arrays.h>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>

#include <string>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

class Vertex_jet_fitting
{
  typedef CGAL::Simple_cartesian<double> K;
  typedef CGAL::Monge_via_jet_fitting<K> Fitting;

public:
  typedef Mesh_arrays::index index;

  /// Keeps `a` by reference.  The outward signs of the components are found
  /// here (one pass over the faces); everything else per vertex.
  Vertex_jet_fitting(const Mesh_arrays& a, int rings)
    : a_(a), rings_(checked_rings(rings)), sign_(outward_signs(a)), seen_(std::size_t(a.number_of_real_vertices), -1)
  {}

  /// K_max >= K_min at `v` in the unit of the arrays; both 0 when the
  /// neighbourhood holds fewer than 6 points, too few for a quadric.
  /// The neighbourhood: breadth-first rings from v in rotation order,
  /// `rings` of them, more (up to 8) while they hold fewer than 10 points.
  void operator()(index v, double& kmax, double& kmin) const
  {
    kmax = kmin = 0.;
    ring_.assign(1, v);
    seen_[std::size_t(v)] = v;
    std::size_t begin = 0;
    for(int r = 0; r < 8 && (r < rings_ || ring_.size() < 10); ++r) {
      const std::size_t end = ring_.size();
      for(std::size_t i = begin; i < end; ++i)
        for(const index* h = a_.out_halfedges_begin(ring_[i]); h != a_.out_halfedges_end(ring_[i]); ++h) {
          const index u = a_.target[*h];
          if(a_.is_virtual(u) || seen_[std::size_t(u)] == v) continue;
          seen_[std::size_t(u)] = v;
          ring_.push_back(u);
        }
      if(ring_.size() == end) break; // the whole component
      begin = end;
    }
    if(ring_.size() < 6) return;
    points_.clear();
    for(index u : ring_) points_.emplace_back(a_.point[u][0], a_.point[u][1], a_.point[u][2]);
    typename Fitting::Monge_form m = fitting_(points_.begin(), points_.end(), 2, 2);
    // Inward normal (the area-weighted one, summed over the same corners as
    // `vertex_geometry`): CGAL's z = (k1 x^2 + k2 y^2) / 2 along it is
    // positive on a sphere.
    Vec3 normal{{0., 0., 0.}};
    for_each_corner(a_, v, [&](const Vec3& p, const Vec3& q, const Vec3& r) { normal = normal + cross(q - p, r - p); });
    const double o = -double(sign_[std::size_t(v)]);
    m.comply_wrt_given_normal(K::Vector_3(o * normal[0], o * normal[1], o * normal[2]));
    kmax = m.principal_curvatures(0);
    kmin = m.principal_curvatures(1);
  }

private:
  static int checked_rings(int rings)
  {
    if(rings < 1)
      throw Bad_input(Input_problem::invalid_parameter, "jet_fitting_rings must be >= 1, got " + std::to_string(rings));
    return rings;
  }

  const Mesh_arrays& a_;
  int rings_;
  std::vector<signed char> sign_;
  // Scratch of one fit.
  mutable std::vector<index> seen_;
  mutable std::vector<index> ring_;
  mutable std::vector<K::Point_3> points_;
  mutable Fitting fitting_;
};

/// K_min (in the unit of the arrays) fitted the first time a vertex is
/// asked for, then kept.  Why: the boundary refinements read K_min only at
/// the ends of the edges their candidate curves cross, a small share of the
/// vertices, and a fit costs about 16 microseconds; fitting every vertex of a
/// 1M-face mesh would take longer than the rest of the pipeline.  The values
/// are those of `Principal_curvatures` to the bit.  Not thread-safe.
class Minimum_curvature_on_demand
{
public:
  typedef Mesh_arrays::index index;

  explicit Minimum_curvature_on_demand(const Mesh_arrays& a, int rings = 2)
    : fit_(a, rings), value_(std::size_t(a.number_of_real_vertices), 0.), known_(value_.size(), 0)
  {}

  double operator()(index v) const
  {
    const std::size_t i = std::size_t(v);
    if(!known_[i]) {
      double kmax;
      fit_(v, kmax, value_[i]);
      known_[i] = 1;
    }
    return value_[i];
  }

private:
  Vertex_jet_fitting fit_;
  mutable std::vector<double> value_;
  mutable std::vector<char> known_;
};

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_INTERNAL_VERTEX_JET_FITTING_H
