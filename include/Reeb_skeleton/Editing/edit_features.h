// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature-specific editing (Lai et al. 2007, section IV-C; SPEC 4.7):
// prong dilation / erosion with the boundary and the top as handles, and
// ridge / valley sharpening / smoothing as a wire deformation (Singh and
// Fiume 1998) around the region's skeleton.

#ifndef REEB_SKELETON_EDITING_EDIT_FEATURES_H
#define REEB_SKELETON_EDITING_EDIT_FEATURES_H

#include <Reeb_skeleton/classify_features.h>
#include <Reeb_skeleton/exceptions.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

template <class Point>
double squared_distance_to_segment(const Point& x, const Point& p, const Point& q, double& t)
{
  const auto pq = q - p, px = x - p;
  const double l2 = pq * pq;
  t = l2 > 0. ? (std::min)(1., (std::max)(0., (px * pq) / l2)) : 0.;
  const auto e = px - t * pq;
  return e * e;
}

} // namespace internal

/// \ingroup PkgReebSkeletonEditing
/// Dilates (`factor > 1`) or erodes (`factor < 1`) a prong: every vertex `x`
/// of the region moves to `c + factor^phi(x) (x - c)`, where `c` is the
/// centroid of the region's boundary loop and `phi` is harmonic on the
/// region (uniform graph Laplacian) with `phi = 0` on the boundary loop (the
/// fixed handle, so the surface stays C0 there) and `phi = 1` at the top (the
/// moving handle).  The prong grows longer and wider about its base by
/// `factor` at the top; the rest of the mesh does not move.  `region` is a
/// `prong` of `classify_features(tm)`; `vpm` a read-write vertex point map.
/// Throws `Bad_input` if the region is not a prong with a top and one loop.
template <class TriangleMesh, class Region, class VertexPointMap>
void scale_prong(TriangleMesh& tm, const Region& region, double factor, VertexPointMap vpm)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::property_traits<VertexPointMap>::value_type Point;
  if(!(factor > 0.) || !std::isfinite(factor))
    throw Bad_input(Input_problem::invalid_parameter, "prong scale factor must be positive");
  if(region.kind != Feature_kind::prong || !region.top || region.boundary_loops.size() != 1)
    throw Bad_input(Input_problem::invalid_parameter, "scale_prong needs a prong region with a top and one boundary loop");
  std::set<vertex_descriptor> fixed(region.boundary_loops[0].begin(), region.boundary_loops[0].end());
  std::map<vertex_descriptor, int> unknown;
  for(auto f : region.faces)
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm), tm))
      if(!fixed.count(v) && v != *region.top && !unknown.count(v)) unknown.emplace(v, int(unknown.size()));
  // Laplace: sum over neighbours (phi_v - phi_u) = 0; neighbours outside the
  // region count as boundary (phi = 0): only the loop touches the outside.
  const int n = int(unknown.size());
  std::vector<Eigen::Triplet<double> > entries;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  for(const auto& kv : unknown) {
    double diagonal = 0.;
    for(vertex_descriptor u : CGAL::vertices_around_target(kv.first, tm)) {
      diagonal += 1.;
      if(u == *region.top) rhs[kv.second] += 1.;
      else {
        auto it = unknown.find(u);
        if(it != unknown.end()) entries.emplace_back(kv.second, it->second, -1.);
      }
    }
    entries.emplace_back(kv.second, kv.second, diagonal);
  }
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(n);
  if(n > 0) {
    Eigen::SparseMatrix<double> L(n, n);
    L.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > solver(L);
    if(solver.info() != Eigen::Success)
      throw Bad_input(Input_problem::invalid_parameter, "scale_prong: the region's Laplace system is singular");
    phi = solver.solve(rhs);
  }
  double cx = 0., cy = 0., cz = 0.;
  for(vertex_descriptor v : region.boundary_loops[0]) {
    const Point& p = get(vpm, v);
    cx += p.x(), cy += p.y(), cz += p.z();
  }
  const double m = double(region.boundary_loops[0].size());
  const Point c(cx / m, cy / m, cz / m);
  auto move = [&](vertex_descriptor v, double weight) {
    const Point p = get(vpm, v);
    put(vpm, v, c + std::pow(factor, weight) * (p - c));
  };
  for(const auto& kv : unknown) move(kv.first, phi[kv.second]);
  move(*region.top, 1.);
}

/// \ingroup PkgReebSkeletonEditing
/// Wire deformation of a ridge or valley region (sharpening with
/// `scale < 1`, smoothing with `scale > 1`; the paper uses 0.95).  The
/// reference curve is the region's skeleton, smoothed by a few Laplacian
/// steps with fixed ends; the wire is that curve moved by `lift * reach`
/// along the surface normal (outwards for a ridge, inwards for a valley;
/// `lift` changes sign with the direction of the edit).  `reach` is the mean
/// distance of the region's boundary from the reference curve: only vertices
/// within `reach` of the curve move, by
/// `f(d) [(W(u) - R(u)) + (scale - 1)(x - R(u))]`, `f = (1 - (d / reach)^2)^2`
/// (Singh and Fiume's falloff), `R(u)` the closest point of the curve.
/// Returns `reach`.  `vpm`: a read-write vertex point map.
template <class TriangleMesh, class Region, class VertexPointMap>
double wire_edit_feature(TriangleMesh& tm, const Region& region, double scale, double lift, VertexPointMap vpm)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::property_traits<VertexPointMap>::value_type Point;
  typedef decltype(Point() - Point()) Vector;
  if(region.kind != Feature_kind::ridge && region.kind != Feature_kind::valley)
    throw Bad_input(Input_problem::invalid_parameter, "wire_edit_feature needs a ridge or a valley region");
  if(!(scale > 0.) || !std::isfinite(scale) || !std::isfinite(lift))
    throw Bad_input(Input_problem::invalid_parameter, "wire edit: scale must be positive, lift finite");
  // Reference curves (smoothed skeleton chains) with the outward normal at each point.
  std::vector<std::vector<Point> > curves;
  std::vector<std::vector<Vector> > normals;
  for(const auto& chain : region.skeleton_vertices) {
    if(chain.size() < 2) continue;
    std::vector<Point> c;
    std::vector<Vector> n;
    for(vertex_descriptor v : chain) {
      c.push_back(get(vpm, v));
      Vector s(0, 0, 0);
      for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm)) {
        if(is_border(h, tm)) continue;
        const Point &p = get(vpm, source(h, tm)), &q = get(vpm, target(h, tm)), &r = get(vpm, target(next(h, tm), tm));
        s = s + CGAL::cross_product(q - p, r - p);
      }
      const double l = std::sqrt(s * s);
      n.push_back(l > 0. ? s / l : s);
    }
    for(int step = 0; step < 3; ++step) {
      std::vector<Point> d = c;
      for(std::size_t i = 1; i + 1 < c.size(); ++i) d[i] = CGAL::midpoint(CGAL::midpoint(c[i - 1], c[i + 1]), c[i]);
      c.swap(d);
    }
    curves.push_back(std::move(c));
    normals.push_back(std::move(n));
  }
  if(curves.empty()) throw Bad_input(Input_problem::invalid_parameter, "wire edit: the region's skeleton is a point");
  auto closest = [&](const Point& x, Point& on, Vector& normal) {
    double best = std::numeric_limits<double>::infinity();
    for(std::size_t k = 0; k < curves.size(); ++k)
      for(std::size_t i = 0; i + 1 < curves[k].size(); ++i) {
        double t;
        const double d2 = internal::squared_distance_to_segment(x, curves[k][i], curves[k][i + 1], t);
        if(d2 < best) {
          best = d2;
          on = curves[k][i] + t * (curves[k][i + 1] - curves[k][i]);
          normal = (1. - t) * normals[k][i] + t * normals[k][i + 1];
        }
      }
    return std::sqrt(best);
  };
  double reach = 0.;
  std::size_t count = 0;
  for(const auto& loop : region.boundary_loops)
    for(vertex_descriptor v : loop) {
      Point on;
      Vector n;
      reach += closest(get(vpm, v), on, n);
      ++count;
    }
  reach = count ? reach / double(count) : 0.;
  if(!(reach > 0.)) return 0.;
  // The surface's outward side: the mesh normals of the package are outward
  // on closed meshes, so a valley's wire goes the other way.
  const double direction = region.kind == Feature_kind::ridge ? 1. : -1.;
  std::vector<std::pair<vertex_descriptor, Point> > moved;
  for(vertex_descriptor v : vertices(tm)) {
    const Point x = get(vpm, v);
    Point on;
    Vector n;
    const double d = closest(x, on, n);
    if(!(d < reach)) continue;
    const double q = 1. - (d / reach) * (d / reach), f = q * q;
    const Vector wire = (direction * lift * reach) * n;
    moved.emplace_back(v, x + f * (wire + (scale - 1.) * (x - on)));
  }
  for(const auto& m : moved) put(vpm, m.first, m.second);
  return reach;
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_EDITING_EDIT_FEATURES_H
