// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature points by crossed extrema of two distance functions
// (Tierny, Vandeborre, Daoudi 2006, section 4.1; SPEC section 1 steps 1-2).

#ifndef REEB_SKELETON_FEATURE_POINTS_CROSSED_EXTREMA_FEATURE_POINTS_H
#define REEB_SKELETON_FEATURE_POINTS_CROSSED_EXTREMA_FEATURE_POINTS_H

#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/Indexed_mesh.h>
#include <Reeb_skeleton/check_input.h>
#include <Reeb_skeleton/internal/with_policies.h>
#include <Reeb_skeleton/parameters.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// What the feature-point stage computes, per connected component `c`:
/// the diameter end points `vs1[c]`, `vs2[c]`, its length `diameter[c]`;
/// per vertex the normalised distances `fg1`, `fg2`.
struct Crossed_extrema
{
  typedef Mesh_arrays::index index;
  std::vector<index> points; // accepted feature points, in acceptance order
  std::vector<index> vs1, vs2;
  std::vector<double> diameter;
  std::vector<double> fg1, fg2;
};

/// Per component, the vertex of largest `d` (ties: lowest index).
inline std::vector<Mesh_arrays::index> farthest_per_component(const std::vector<double>& d,
                                                              const std::vector<Mesh_arrays::index>& comp,
                                                              Mesh_arrays::index nc)
{
  std::vector<Mesh_arrays::index> far(nc, -1);
  for(Mesh_arrays::index v = 0; v < Mesh_arrays::index(d.size()); ++v) {
    Mesh_arrays::index& f = far[comp[v]];
    if(f == -1 || d[v] > d[f]) f = v;
  }
  return far;
}

/// Local extrema of `f`: vertices whose real neighbours are all strictly
/// higher (minimum) or all strictly lower (maximum), extended to plateaus
/// (connected sets of vertices of equal value): every vertex of a plateau
/// whose outside neighbours are all strictly higher or all strictly lower.
/// Without ties this is the strict definition; with an integer distance (the
/// ring distance) most extrema are plateaus, and the strict definition finds
/// almost none.  The acceptance in `crossed_extrema_on_indices` keeps one
/// point per epsilon-neighbourhood.  By increasing index.
inline std::vector<Mesh_arrays::index> local_extrema(const Mesh_arrays& a, const std::vector<double>& f)
{
  typedef Mesh_arrays::index index;
  const index n = a.number_of_real_vertices;
  std::vector<index> e, plateau(n, -1), members;
  for(index s = 0; s < n; ++s) {
    if(plateau[s] != -1) continue;
    plateau[s] = s;
    members.assign(1, s);
    bool lower = true, higher = true, any = false;
    for(std::size_t i = 0; i < members.size(); ++i) {
      const index v = members[i];
      for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
        const index u = a.target[*h];
        if(a.is_virtual(u)) continue;
        if(f[u] == f[v]) {
          if(plateau[u] == -1) plateau[u] = s, members.push_back(u);
          continue;
        }
        any = true;
        lower = lower && f[u] > f[v];
        higher = higher && f[u] < f[v];
      }
    }
    if(any && (lower || higher)) e.insert(e.end(), members.begin(), members.end());
  }
  std::sort(e.begin(), e.end());
  return e;
}

/// SPEC section 1 steps 1-2 on indices.  `dist` is a `VertexDistancePolicy`.
template <class Distance>
Crossed_extrema crossed_extrema_on_indices(const Mesh_arrays& a, const std::vector<Mesh_arrays::index>& comp,
                                           Mesh_arrays::index nc, const Distance& dist,
                                           double epsilon, int diameter_iterations)
{
  typedef Mesh_arrays::index index;
  const index n = a.number_of_real_vertices;
  Crossed_extrema r;

  // 1. Diameter by repeated double sweep, in every component at once (the
  //    distance of a vertex is the one to the source of its own component).
  //    The sweep starts from the vertex farthest from its component's
  //    centroid, already a peripheral vertex, taken as the first end point
  //    a: the result of a double sweep depends on its start, and this one is
  //    the same under any numbering of the vertices and any rotation,
  //    translation or scaling (ties: lowest index).
  //    The double sweep is exact on trees only: on a prolate spheroid started
  //    on its equator it stalls on two antipodal equator points.  When it is
  //    stable we probe from the vertex farthest from both end points (there:
  //    a tip; its distance is min(d_a, d_b), no query needed) and continue
  //    from there if that gives a longer path.  Usually three queries.
  std::vector<index> va(nc, -1);
  {
    std::vector<Vec3> centroid(nc, Vec3{{0., 0., 0.}});
    std::vector<double> count(nc, 0.);
    for(index v = 0; v < n; ++v) {
      for(int k = 0; k < 3; ++k) centroid[comp[v]][k] += a.point[v][k];
      count[comp[v]] += 1.;
    }
    std::vector<double> far(nc, -1.);
    for(index v = 0; v < n; ++v) {
      const Vec3& c = centroid[comp[v]];
      double d = 0.;
      for(int k = 0; k < 3; ++k) {
        const double x = a.point[v][k] - c[k] / count[comp[v]];
        d += x * x;
      }
      if(d > far[comp[v]]) far[comp[v]] = d, va[comp[v]] = v;
    }
  }
  std::vector<double> da, db, dp;
  dist(va, da);
  std::vector<index> vb = farthest_per_component(da, comp, nc);
  dist(vb, db);
  auto longer_than = [&](const std::vector<double>& d, const std::vector<index>& far) {
    std::vector<char> l(nc, 0);
    for(index c = 0; c < nc; ++c) l[c] = d[far[c]] > da[vb[c]] * (1. + 1e-12);
    return l;
  };
  auto any = [](const std::vector<char>& l) { return std::find(l.begin(), l.end(), 1) != l.end(); };
  for(int it = 0; it < diameter_iterations; ++it) {
    // Where the eccentricity of b exceeds d(a, b), continue with (b, c).
    std::vector<index> vc = farthest_per_component(db, comp, nc);
    std::vector<char> longer = longer_than(db, vc);
    if(!any(longer)) {
      // Stable: probe from p, the vertex farthest from both a and b.
      dp.resize(n);
      for(index v = 0; v < n; ++v) dp[v] = std::min(da[v], db[v]);
      const std::vector<index> vp = farthest_per_component(dp, comp, nc);
      dist(vp, dp);
      vc = farthest_per_component(dp, comp, nc);
      longer = longer_than(dp, vc);
      if(!any(longer)) break;
      // Where longer, (b, c) becomes (p, c): b and its distances are p's.
      for(index c = 0; c < nc; ++c)
        if(longer[c]) vb[c] = vp[c];
      for(index v = 0; v < n; ++v)
        if(longer[comp[v]]) db[v] = dp[v];
    }
    for(index v = 0; v < n; ++v)
      if(longer[comp[v]]) da[v] = db[v];
    for(index c = 0; c < nc; ++c)
      if(longer[c]) va[c] = vb[c], vb[c] = vc[c];
    dist(vb, db);
  }
  r.vs1 = va, r.vs2 = vb;
  r.diameter.resize(nc);
  for(index c = 0; c < nc; ++c) r.diameter[c] = da[vb[c]];

  // 2. Normalised distance functions and their local extrema.
  std::vector<double> max1(nc, 0.), max2(nc, 0.);
  for(index v = 0; v < n; ++v) max1[comp[v]] = std::max(max1[comp[v]], da[v]), max2[comp[v]] = std::max(max2[comp[v]], db[v]);
  r.fg1.resize(n), r.fg2.resize(n);
  for(index v = 0; v < n; ++v) {
    r.fg1[v] = max1[comp[v]] > 0. ? da[v] / max1[comp[v]] : 0.;
    r.fg2[v] = max2[comp[v]] > 0. ? db[v] / max2[comp[v]] : 0.;
  }
  const std::vector<index> e1 = local_extrema(a, r.fg1);
  const std::vector<index> e2 = local_extrema(a, r.fg2);

  // Normalised geodesic distance: divided by the component's diameter.  One
  // bounded query finds which e1 have an e2 within epsilon.
  double radius = 0.;
  for(double D : r.diameter) radius = std::max(radius, epsilon * D);
  std::vector<double> to_e2;
  dist(e2, to_e2, radius);
  std::vector<index> candidates;
  for(index v : e1)
    if(to_e2[v] < epsilon * r.diameter[comp[v]]) candidates.push_back(v);

  // 3. Greedy acceptance by decreasing fg2, ties by index (SPEC resolution):
  //    a candidate is rejected when an accepted point lies within epsilon.
  std::sort(candidates.begin(), candidates.end(), [&](index x, index y) {
    return r.fg2[x] != r.fg2[y] ? r.fg2[x] > r.fg2[y] : x < y;
  });
  std::vector<char> blocked(n, 0);
  std::vector<double> around;
  for(index v : candidates) {
    if(blocked[v]) continue;
    r.points.push_back(v);
    const double rv = epsilon * r.diameter[comp[v]];
    dist(std::vector<index>(1, v), around, rv);
    for(index u : candidates)
      if(around[u] < rv) blocked[u] = 1;
  }

  // A component always gets its diameter end points if nothing else.
  std::vector<char> has(nc, 0);
  for(index v : r.points) has[comp[v]] = 1;
  for(index c = 0; c < nc; ++c)
    if(!has[c]) {
      r.points.push_back(r.vs1[c]);
      if(r.vs2[c] != r.vs1[c]) r.points.push_back(r.vs2[c]);
    }
  return r;
}

inline void check_epsilon(double epsilon)
{
  if(!(epsilon > 0. && epsilon < 1.)) {
    std::ostringstream os;
    os << "epsilon must lie in (0, 1), got " << epsilon;
    throw Bad_input(Input_problem::invalid_parameter, os.str());
  }
}

inline void check_diameter_iterations(int iterations)
{
  if(iterations < 0)
    throw Bad_input(Input_problem::invalid_parameter,
                    "diameter_iterations must be >= 0, got " + std::to_string(iterations));
}

} // namespace internal

/// \ingroup PkgReebSkeletonFeaturePoints
/// Writes to `out` the feature points of `tm`: vertices near which a local
/// extremum of the distance from each end of the mesh's geodesic diameter
/// falls within the normalised distance `epsilon` (Tierny et al. 2006, 4.1).
/// Works per connected component.  The points are written in acceptance
/// order (decreasing distance from the second diameter end point).
///
/// Named parameters: `distance_policy` (a `VertexDistancePolicy` bound to
/// `tm`; default `Edge_dijkstra_distance`), `epsilon` (default 0.05),
/// `diameter_iterations` (rounds of double sweeps and probes, default 8), `vertex_point_map`.
template <class TriangleMesh, class OutputIterator,
          class NamedParameters = parameters::Default_named_parameters>
OutputIterator crossed_extrema_feature_points(const TriangleMesh& tm, OutputIterator out,
                                              const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const double epsilon = choose_parameter(get_parameter(np, internal_np::epsilon), 0.05);
  const int iterations = choose_parameter(get_parameter(np, internal_np::diameter_iterations), 8);
  internal::check_epsilon(epsilon);
  internal::check_diameter_iterations(iterations);
  check_input(tm, np);
  const Indexed_mesh<TriangleMesh> mesh(tm, np);
  const internal::Crossed_extrema r = internal::with_distance(mesh, np, [&](const auto& dist) {
    return internal::crossed_extrema_on_indices(mesh.arrays(), mesh.components(), mesh.number_of_components(),
                                                dist, epsilon, iterations);
  });
  for(auto v : r.points) *out++ = mesh.vertex(v);
  return out;
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_FEATURE_POINTS_CROSSED_EXTREMA_FEATURE_POINTS_H
