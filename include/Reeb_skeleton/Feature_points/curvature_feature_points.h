// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature points as representatives of high-curvature regions
// (Mortara & Patane 2002, sections 4 and 5.2; SPEC section 2 step 2).

#ifndef REEB_SKELETON_FEATURE_POINTS_CURVATURE_FEATURE_POINTS_H
#define REEB_SKELETON_FEATURE_POINTS_CURVATURE_FEATURE_POINTS_H

#include <Reeb_skeleton/Curvature/Tailor_curvature.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/Indexed_mesh.h>
#include <Reeb_skeleton/check_input.h>
#include <Reeb_skeleton/Refinement/internal/smooth_over_rings.h>
#include <Reeb_skeleton/parameters.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <type_traits>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// High-curvature regions and their representatives, regions numbered by
/// decreasing size (ties: representative index).
struct Curvature_regions
{
  typedef Mesh_arrays::index index;
  std::vector<index> region;         ///< per real vertex, -1 outside every region
  std::vector<index> representative; ///< per region
  std::vector<index> size;           ///< per region, in vertices
};

/// Regions = connected components (by real mesh edges) of the vertices with
/// `k[v] > threshold`.  The representative of a region is the vertex farthest
/// in edge count from the region's boundary (its vertices with a real
/// neighbour outside the region), by a multi-source BFS inside the region;
/// ties by lowest index.  A region without boundary (it covers a whole
/// component) is represented by its lowest vertex index.
inline Curvature_regions curvature_regions(const Mesh_arrays& a, const std::vector<double>& k, double threshold)
{
  typedef Mesh_arrays::index index;
  const index n = a.number_of_real_vertices;
  Curvature_regions r;
  r.region.assign(n, -1);
  std::vector<char> high(n, 0);
  for(index v = 0; v < n; ++v) high[v] = k[v] > threshold;

  // Components, in order of their smallest vertex.
  std::vector<std::vector<index> > members;
  std::vector<index> stack;
  for(index s = 0; s < n; ++s) {
    if(!high[s] || r.region[s] != -1) continue;
    const index id = index(members.size());
    members.emplace_back();
    r.region[s] = id;
    stack.assign(1, s);
    while(!stack.empty()) {
      const index v = stack.back();
      stack.pop_back();
      members.back().push_back(v);
      for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
        const index u = a.target[*h];
        if(a.is_virtual(u) || !high[u] || r.region[u] != -1) continue;
        r.region[u] = id;
        stack.push_back(u);
      }
    }
  }

  // Representatives: multi-source BFS from each region's boundary.
  const index nr = index(members.size());
  std::vector<index> rep(nr, -1), depth(n, -1), queue;
  for(index id = 0; id < nr; ++id) {
    std::vector<index>& m = members[id];
    std::sort(m.begin(), m.end());
    queue.clear();
    for(index v : m) {
      bool boundary = false;
      for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v) && !boundary; ++h) {
        const index u = a.target[*h];
        boundary = !a.is_virtual(u) && r.region[u] != id;
      }
      if(boundary) depth[v] = 0, queue.push_back(v);
    }
    if(queue.empty()) {
      rep[id] = m.front();
      continue;
    }
    for(std::size_t head = 0; head < queue.size(); ++head) {
      const index v = queue[head];
      for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
        const index u = a.target[*h];
        if(a.is_virtual(u) || r.region[u] != id || depth[u] != -1) continue;
        depth[u] = depth[v] + 1;
        queue.push_back(u);
      }
    }
    index best = m.front();
    for(index v : m) // m is sorted: the first of the deepest wins
      if(depth[v] > depth[best]) best = v;
    rep[id] = best;
  }

  // Number the regions by decreasing size, ties by representative index.
  std::vector<index> order(nr);
  std::iota(order.begin(), order.end(), index(0));
  std::sort(order.begin(), order.end(), [&](index x, index y) {
    return members[x].size() != members[y].size() ? members[x].size() > members[y].size() : rep[x] < rep[y];
  });
  std::vector<index> new_id(nr);
  for(index i = 0; i < nr; ++i) {
    new_id[order[i]] = i;
    r.representative.push_back(rep[order[i]]);
    r.size.push_back(index(members[order[i]].size()));
  }
  for(index v = 0; v < n; ++v)
    if(r.region[v] != -1) r.region[v] = new_id[r.region[v]];
  return r;
}

/// The vertices of `high` joined by real edges into components; `id[v]` is
/// the component of a high vertex (-1 elsewhere), returns their members.
inline std::vector<std::vector<Index> > high_components(const Mesh_arrays& a, const std::vector<char>& high,
                                                        bool value, std::vector<Index>& id)
{
  const Index n = a.number_of_real_vertices;
  id.assign(std::size_t(n), -1);
  std::vector<std::vector<Index> > members;
  std::vector<Index> stack;
  for(Index s = 0; s < n; ++s) {
    if(bool(high[std::size_t(s)]) != value || id[std::size_t(s)] != -1) continue;
    const Index c = Index(members.size());
    members.emplace_back();
    id[std::size_t(s)] = c;
    stack.assign(1, s);
    while(!stack.empty()) {
      const Index v = stack.back();
      stack.pop_back();
      members.back().push_back(v);
      for(const Index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
        const Index u = a.target[*h];
        if(a.is_virtual(u) || bool(high[std::size_t(u)]) != value || id[std::size_t(u)] != -1) continue;
        id[std::size_t(u)] = c;
        stack.push_back(u);
      }
    }
  }
  return members;
}

/// Mortara and Patane's feature regions at the shape's scale (the
/// `Feature_region_rule::scale_discs` rule, doc/shape_quality.md): per radius
/// R of `theta` (Tailor angles `theta[r][v]`), the vertices whose angle,
/// averaged twice over their 1-ring, exceeds `threshold`; holes in them
/// smaller than a disc of radius R / 3 are filled; the components that are
/// topological discs (Euler characteristic 1 of the faces they span) and
/// larger than a disc of radius R / 6 are kept.  A protrusion seen at a
/// radius larger than its thickness is such a cap; the body seen at a
/// radius near its own size is a sphere with a hole per limb, a ridge or a
/// ring (a torus' rim) is not a cap either.  The result: the vertices kept
/// at one radius or more (1), the others (0).
inline std::vector<char> scale_disc_regions(const Mesh_arrays& a, const Triangle_arrays& t,
                                            const std::vector<std::vector<double> >& theta,
                                            const std::vector<double>& radii, double threshold)
{
  const Index n = a.number_of_real_vertices;
  double area = 0.;
  for(Index f = 0; f < t.number_of_faces(); ++f) {
    const Vec3& p = a.point[std::size_t(t.vertex[std::size_t(f)][0])];
    area += 0.5 * norm(cross(a.point[std::size_t(t.vertex[std::size_t(f)][1])] - p,
                             a.point[std::size_t(t.vertex[std::size_t(f)][2])] - p));
  }
  const double vertex_area = n > 0 ? area / double(n) : 1.;
  const std::size_t size = std::size_t(n);
  std::vector<char> out(size, 0), high(size, 0);
  std::vector<double> x;
  std::vector<Index> id, hole_id;
  for(std::size_t r = 0; r < theta.size(); ++r) {
    x = theta[r];
    smooth_over_rings(a, x, 2);
    for(Index v = 0; v < n; ++v) high[std::size_t(v)] = x[std::size_t(v)] > threshold;
    const double R = radii[r];
    const double hole_vertices = pi * (R / 3.) * (R / 3.) / vertex_area;
    const double min_vertices = pi * (R / 6.) * (R / 6.) / vertex_area;
    for(const std::vector<Index>& hole : high_components(a, high, false, hole_id))
      if(double(hole.size()) < hole_vertices)
        for(Index v : hole) high[std::size_t(v)] = 1;
    const std::vector<std::vector<Index> > regions = high_components(a, high, true, id);
    // Euler characteristic of the complex each region spans: V - E + F.
    std::vector<long> chi(regions.size(), 0);
    for(std::size_t c = 0; c < regions.size(); ++c) chi[c] = long(regions[c].size());
    for(Index h = 0; h < a.number_of_halfedges(); h += 2) {
      const Index u = a.target[std::size_t(h)], w = a.target[std::size_t(h ^ 1)];
      if(a.is_virtual(u) || a.is_virtual(w)) continue;
      if(id[std::size_t(u)] != -1 && id[std::size_t(u)] == id[std::size_t(w)]) --chi[std::size_t(id[std::size_t(u)])];
    }
    for(Index f = 0; f < t.number_of_faces(); ++f) {
      const auto& fv = t.vertex[std::size_t(f)];
      const Index c = id[std::size_t(fv[0])];
      if(c != -1 && id[std::size_t(fv[1])] == c && id[std::size_t(fv[2])] == c) ++chi[std::size_t(c)];
    }
    for(std::size_t c = 0; c < regions.size(); ++c)
      if(chi[c] == 1 && double(regions[c].size()) >= min_vertices)
        for(Index v : regions[c]) out[std::size_t(v)] = 1;
  }
  return out;
}

template <class P, class = void>
struct Has_default_threshold : std::false_type {};
template <class P>
struct Has_default_threshold<P, std::void_t<decltype(P::default_threshold())> > : std::true_type {};

/// The threshold named by `np`, else the policy's `default_threshold()`.
template <class Policy, class NamedParameters>
double curvature_threshold_of(const NamedParameters& np)
{
  auto t = parameters::get_parameter(np, internal_np::curvature_threshold);
  double threshold;
  if constexpr(std::is_same<decltype(t), CGAL::internal_np::Param_not_found>::value) {
    if constexpr(Has_default_threshold<Policy>::value) threshold = Policy::default_threshold();
    else
      throw Bad_input(Input_problem::invalid_parameter,
                      "curvature_threshold is required with a curvature policy that has no default_threshold()");
  } else {
    threshold = double(t);
  }
  if(!std::isfinite(threshold))
    throw Bad_input(Input_problem::invalid_parameter, "curvature_threshold must be finite");
  return threshold;
}

/// Calls `f(policy)` with the policy named by `curvature_policy(np)`, or with
/// a `Tailor_curvature` sharing the context's arrays (its radii, reference
/// length and number of threads from `np`).
template <class TriangleMesh, class NamedParameters, class F>
decltype(auto) with_curvature(const Indexed_mesh<TriangleMesh>& mesh, const NamedParameters& np, F&& f)
{
  auto&& p = parameters::get_parameter_reference(np, internal_np::curvature_policy);
  typedef std::remove_cv_t<std::remove_reference_t<decltype(p)> > P;
  if constexpr(std::is_same<P, CGAL::internal_np::Param_not_found>::value) {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    const Tailor_curvature<TriangleMesh> tailor(
      mesh.mesh(), mesh.shared_arrays(),
      to_radii(choose_parameter(get_parameter(np, internal_np::tailor_radii),
                                Tailor_curvature<TriangleMesh>::default_radii())),
      choose_parameter(get_parameter(np, internal_np::reference_length), -1.),
      choose_parameter(get_parameter(np, internal_np::number_of_threads), 1));
    return f(tailor);
  } else {
    return f(p);
  }
}

} // namespace internal

/// \ingroup PkgReebSkeletonFeaturePoints
/// Writes to `out` one feature point per high-curvature region of `tm`
/// (Mortara & Patane 2002): the vertices whose curvature exceeds a threshold
/// form regions (connected by mesh edges); each region is represented by its
/// vertex farthest, in edge count, from the region's boundary (ties: lowest
/// vertex index).  The points are written by decreasing region size, ties by
/// vertex index.  Works on every connected component; boundaries allowed.
///
/// Named parameters:
/// - `curvature_policy`: a `VertexCurvaturePolicy` bound to `tm` (default:
///   `Tailor_curvature<TriangleMesh>` with `tailor_radii`, `reference_length`
///   and `number_of_threads`);
/// - `curvature_threshold`: a vertex is in a region when its curvature is
///   `> threshold` (default: the policy's `default_threshold()` if it has one,
///   `0.75 pi` for Tailor; required otherwise, else `Bad_input`);
/// - `feature_region_map`: a writable vertex property map that receives the
///   region of every vertex (0 for the largest region, the order of the
///   output), -1 for vertices outside every region;
/// - `vertex_point_map`.
template <class TriangleMesh, class OutputIterator,
          class NamedParameters = parameters::Default_named_parameters>
OutputIterator curvature_feature_points(const TriangleMesh& tm, OutputIterator out,
                                        const NamedParameters& np = parameters::default_values())
{
  check_input(tm, np);
  const Indexed_mesh<TriangleMesh> mesh(tm, np);
  const internal::Curvature_regions r = internal::with_curvature(mesh, np, [&](const auto& policy) {
    typedef std::remove_cv_t<std::remove_reference_t<decltype(policy)> > Policy;
    const double threshold = internal::curvature_threshold_of<Policy>(np);
    return internal::curvature_regions(mesh.arrays(), internal::checked_curvature(mesh, policy), threshold);
  });
  auto region_map = parameters::get_parameter(np, internal_np::feature_region_map);
  if constexpr(!std::is_same<decltype(region_map), CGAL::internal_np::Param_not_found>::value) {
    for(std::size_t v = 0; v < r.region.size(); ++v) put(region_map, mesh.vertex(Index(v)), int(r.region[v]));
  }
  for(auto v : r.representative) *out++ = mesh.vertex(v);
  return out;
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_FEATURE_POINTS_CURVATURE_FEATURE_POINTS_H
