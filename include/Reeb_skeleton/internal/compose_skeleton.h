// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The chain every composed method runs:
//   feature points -> mapping function -> sweep and graph -> refinement -> output
// with the policies of each stage given by the method or by the user
// (named parameters `feature_point_policy`, `distance_policy`,
// `graph_builder`, `curvature_policy`).  Methods differ by their defaults.

#ifndef REEB_SKELETON_INTERNAL_COMPOSE_SKELETON_H
#define REEB_SKELETON_INTERNAL_COMPOSE_SKELETON_H

#include <Reeb_skeleton/Curvature/Gaussian_curvature.h>
#include <Reeb_skeleton/Mapping/feature_point_mapping_function.h>
#include <Reeb_skeleton/Refinement/internal/Constriction_refinement.h>
#include <Reeb_skeleton/Skeleton_result.h>
#include <Reeb_skeleton/Sweep/graph_builders.h>
#include <Reeb_skeleton/check_input.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/internal/Mesh_context.h>
#include <Reeb_skeleton/internal/Stage_timer.h>
#include <Reeb_skeleton/parameters.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <type_traits>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// Per-vertex values of the `VertexCurvaturePolicy` named by
/// `curvature_policy(np)`, or of `Gaussian_curvature` by default.
template <class TriangleMesh, class NamedParameters>
std::vector<double> vertex_curvature(const Mesh_context<TriangleMesh>& ctx, const NamedParameters& np)
{
  std::vector<double> k(ctx.vertex.size(), 0.);
  auto map = boost::make_iterator_property_map(k.begin(), ctx.vim);
  auto&& p = parameters::get_parameter_reference(np, internal_np::curvature_policy);
  typedef std::remove_cv_t<std::remove_reference_t<decltype(p)> > P;
  if constexpr(std::is_same<P, CGAL::internal_np::Param_not_found>::value) {
    // The context's arrays were built from the same vertex point map: reuse
    // them rather than copying the mesh a second time.
    Gaussian_curvature<TriangleMesh> gaussian(ctx.tm, ctx.arrays);
    gaussian(map);
  } else {
    p(map);
  }
  return k;
}

/// Sources of the mapping function: the feature points and, in every
/// connected component that has none (e.g. no high-curvature region), its
/// vertex farthest from the component's centroid (ties: lowest index), which
/// does not depend on the numbering nor on a rigid motion.  Without a source
/// the function would be constant there and a sweep would follow the vertex
/// numbering.
inline std::vector<Mesh_arrays::index> mapping_sources(const Mesh_arrays& a,
                                                       const std::vector<Mesh_arrays::index>& comp,
                                                       Mesh_arrays::index nc,
                                                       const std::vector<Mesh_arrays::index>& features)
{
  typedef Mesh_arrays::index index;
  std::vector<char> has(nc, 0);
  for(index v : features) has[comp[v]] = 1;
  if(std::find(has.begin(), has.end(), 0) == has.end()) return features;
  std::vector<Vec3> centroid(nc, Vec3{{0., 0., 0.}});
  std::vector<double> count(nc, 0.), far(nc, -1.);
  std::vector<index> pick(nc, -1);
  for(index v = 0; v < a.number_of_real_vertices; ++v) {
    for(int k = 0; k < 3; ++k) centroid[comp[v]][k] += a.point[v][k];
    count[comp[v]] += 1.;
  }
  for(index v = 0; v < a.number_of_real_vertices; ++v) {
    const index c = comp[v];
    if(has[c]) continue;
    double d = 0.;
    for(int k = 0; k < 3; ++k) {
      const double x = a.point[v][k] - centroid[c][k] / count[c];
      d += x * x;
    }
    if(d > far[c]) far[c] = d, pick[c] = v;
  }
  std::vector<index> sources = features;
  for(index c = 0; c < nc; ++c)
    if(pick[c] != -1) sources.push_back(pick[c]);
  return sources;
}

/// Index results -> the public result: constrictions and concavity curves.
template <class TriangleMesh, class Result>
void export_constrictions(const Mesh_context<TriangleMesh>& ctx, const Index_graph& g,
                          const std::vector<double>& f, const std::vector<Index_constriction>& cs,
                          const std::vector<Index_concavity_curve>& curves, Result& r)
{
  typedef typename Result::Graph::vertex_property_type Node;
  typedef decltype(Node().point) Point;
  for(const Index_constriction& k : cs) {
    const Contour_record& rec = g.contours[k.record];
    typename decltype(r.constrictions)::value_type c;
    c.reeb_node = std::size_t(k.node);
    c.node_before = std::size_t(k.before), c.node_after = std::size_t(k.after);
    c.vertex = ctx.vertex[rec.vertex];
    c.centroid = Point(rec.centroid[0], rec.centroid[1], rec.centroid[2]);
    c.value = f[rec.vertex];
    c.concavity = k.filtered;
    for(auto v : k.loop) c.loop.push_back(ctx.vertex[v]);
    r.constrictions.push_back(std::move(c));
  }
  for(const Index_concavity_curve& c : curves) {
    if(c.records.empty()) continue;
    typename decltype(r.concavity_curves)::value_type out;
    out.reeb_node = std::size_t(c.node);
    for(std::size_t i : c.records) {
      out.vertices.push_back(ctx.vertex[g.contours[i].vertex]);
      out.value.push_back(f[g.contours[i].vertex]);
    }
    out.raw = c.raw, out.filtered = c.filtered;
    r.concavity_curves.push_back(std::move(out));
  }
}

/// Face -> node: the node of the face's vertex swept last (the face lies
/// inside the swept region from that step on).
template <class TriangleMesh, class Result>
void assign_face_nodes(const Mesh_context<TriangleMesh>& ctx, const Index_graph& g, Result& r)
{
  std::vector<Mesh_arrays::index> rank(g.order.size());
  for(std::size_t i = 0; i < g.order.size(); ++i) rank[g.order[i]] = Mesh_arrays::index(i);
  r.face_node.assign(num_faces(ctx.tm), 0);
  for(auto f : faces(ctx.tm)) {
    Mesh_arrays::index last = -1;
    for(auto v : CGAL::vertices_around_face(halfedge(f, ctx.tm), ctx.tm)) {
      const Mesh_arrays::index i = ctx.index_of(v);
      if(last == -1 || rank[i] > rank[last]) last = i;
    }
    r.face_node[get(r.face_index_map, f)] = r.vertex_node[last];
  }
}


/// The chain.  `features` is a `FeaturePointPolicy`, `builder` a
/// `GraphBuilderPolicy`; `DefaultDistance` is the method's distance policy
/// when `distance_policy(np)` is not given; `refine_by_default` whether the
/// method refines its graph at constrictions unless `refine_constrictions(np)`
/// says otherwise.
template <template <class> class DefaultDistance, class TriangleMesh, class FeaturePolicy, class GraphBuilder,
          class NamedParameters>
Skeleton_result<TriangleMesh> compose_skeleton(const TriangleMesh& tm, const FeaturePolicy& features,
                                               const GraphBuilder& builder, bool refine_by_default,
                                               const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;

  const bool refine = choose_parameter(get_parameter(np, internal_np::refine_constrictions), refine_by_default);
  Constriction_options options;
  options.cutoff = choose_parameter(get_parameter(np, internal_np::cutoff_frequency), options.cutoff);
  const Progress_callback progress = choose_parameter(get_parameter(np, internal_np::progress), Progress_callback());

  Skeleton_result<TriangleMesh> r;
  Stage_timer timer(r.timings, progress);
  check_input(tm, np);
  r.vertex_index_map = CGAL::get_initialized_vertex_index_map(tm);
  r.face_index_map = CGAL::get_initialized_face_index_map(tm);
  Mesh_context<TriangleMesh> ctx(tm, np);
  timer.done("setup");

  Mapping_result m;
  auto user_f = get_parameter(np, internal_np::vertex_function_map);
  if constexpr(!std::is_same<decltype(user_f), CGAL::internal_np::Param_not_found>::value) {
    m.function.resize(ctx.vertex.size());
    for(std::size_t i = 0; i < m.function.size(); ++i) m.function[i] = double(get(user_f, ctx.vertex[i]));
    timer.done("mapping_function");
  } else {
    with_distance<DefaultDistance>(ctx, np, [&](const auto& dist) {
      m.feature_points = features(ctx, dist);
      timer.done("feature_points");
      m.function = feature_point_mapping_on_indices(
        ctx.a(), ctx.component, ctx.number_of_components, dist,
        mapping_sources(ctx.a(), ctx.component, ctx.number_of_components, m.feature_points), m.distance);
      timer.done("mapping_function");
      return 0;
    });
  }
  for(auto v : m.feature_points) r.feature_points.push_back(ctx.vertex[v]);
  r.function = m.function;

  std::vector<double> curvature;
  if(refine) {
    curvature = vertex_curvature(ctx, np);
    timer.done("curvature");
  }
  Index_graph g = builder.sweep(ctx.a(), m, refine ? &curvature : nullptr, refine, timer.reporter("sweep"));
  r.reeb_graph_nodes = g.nodes.size();
  timer.done("sweep");

  if(refine) {
    std::vector<Index_concavity_curve> curves;
    const std::vector<Index_constriction> cs = refine_at_constrictions(ctx.a(), r.function, g, options, curves);
    export_constrictions(ctx, g, r.function, cs, curves, r);
    timer.done("constrictions");
  }

  builder.output(ctx, g, r.skeleton, r.vertex_node);
  assign_face_nodes(ctx, g, r);
  timer.done("output");
  return r;
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_INTERNAL_COMPOSE_SKELETON_H
