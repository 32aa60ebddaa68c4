// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The chain every composed method runs:
//   feature points -> mapping function -> sweep and region graph
//   -> refinement -> skeleton, part maps
// with one policy per stage (doc/concepts.md).  The methods
// (`enhanced_topological_skeleton()`, `affine_invariant_skeleton()`, ...)
// are this chain with their defaults; a user composes their own by calling
// it with other policies.

#ifndef REEB_SKELETON_COMPOSE_SKELETON_H
#define REEB_SKELETON_COMPOSE_SKELETON_H

#include <Reeb_skeleton/Indexed_mesh.h>
#include <Reeb_skeleton/Mapping/Mapping.h>
#include <Reeb_skeleton/Segmentation/connected_parts.h>
#include <Reeb_skeleton/Segmentation/junction_boundaries.h>
#include <Reeb_skeleton/Segmentation/merge_parts.h>
#include <Reeb_skeleton/Skeleton_result.h>
#include <Reeb_skeleton/Sweep/Region_graph.h>
#include <Reeb_skeleton/Sweep/dual_reeb_graph.h>
#include <Reeb_skeleton/check_input.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/internal/Stage_timer.h>
#include <Reeb_skeleton/internal/with_policies.h>
#include <Reeb_skeleton/parameters.h>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <string>
#include <type_traits>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonFeaturePoints
/// Model of `FeaturePointPolicy` that finds none (what a composed method
/// uses when the user gives the function to sweep).
struct No_feature_points
{
  template <class TriangleMesh, class Distance>
  std::vector<Index> operator()(const Indexed_mesh<TriangleMesh>&, const Distance&) const { return {}; }
};

namespace internal {

/// Per face (by `face_index`), its vertex swept last in `g`: the face lies
/// inside the swept region from that step on, so it takes that vertex's node
/// (`assign_face_nodes`) or label (the kinematic sequence's frames).
template <class TriangleMesh, class FaceIndexMap>
std::vector<Index> last_swept_vertices(const Indexed_mesh<TriangleMesh>& mesh, const Region_graph& g,
                                       FaceIndexMap face_index)
{
  const std::vector<Index> rank = sweep_ranks(g);
  const TriangleMesh& tm = mesh.mesh();
  std::vector<Index> last(num_faces(tm), -1);
  for(auto f : faces(tm)) {
    Index& l = last[std::size_t(get(face_index, f))];
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm)) {
      const Index i = mesh.index(v);
      if(l == -1 || rank[i] > rank[l]) l = i;
    }
  }
  return last;
}

/// Face -> node: the node of the face's vertex swept last.
template <class TriangleMesh, class Result>
void assign_face_nodes(const Indexed_mesh<TriangleMesh>& mesh, const Region_graph& g, Result& r)
{
  const std::vector<Index> last = last_swept_vertices(mesh, g, r.face_index_map);
  r.face_node.resize(last.size());
  for(std::size_t f = 0; f < last.size(); ++f) r.face_node[f] = r.vertex_node[std::size_t(last[f])];
}

/// The builder's sweep order, which every later stage reads, is a permutation
/// of the vertices; a builder that records none gets the order by increasing
/// function value, ties by index (what a sweep of `f` takes).
inline void check_sweep_order(Region_graph& g, const std::vector<double>& f)
{
  const std::size_t n = g.owner.size();
  if(g.order.empty()) {
    g.order.resize(n);
    std::iota(g.order.begin(), g.order.end(), Index(0));
    std::sort(g.order.begin(), g.order.end(), [&f](Index x, Index y) { return f[x] != f[y] ? f[x] < f[y] : x < y; });
    return;
  }
  std::vector<char> seen(n, 0);
  bool permutation = g.order.size() == n;
  for(std::size_t i = 0; permutation && i < n; ++i) {
    const Index v = g.order[i];
    permutation = v >= 0 && std::size_t(v) < n && !seen[std::size_t(v)];
    if(permutation) seen[std::size_t(v)] = 1;
  }
  if(!permutation)
    throw Bad_input(Input_problem::invalid_parameter, "the graph builder's sweep order (Region_graph::order, " +
                                                        std::to_string(g.order.size()) + " entries) is not an order "
                                                        "of the " + std::to_string(n) + " vertices");
}

/// Feature points are vertex indices of the mesh; duplicates are dropped
/// (first occurrence kept), anything else is a broken policy.
inline std::vector<Index> checked_feature_points(const std::vector<Index>& points, Index n)
{
  std::vector<Index> out;
  std::vector<char> seen(std::size_t(n), 0);
  for(Index v : points) {
    if(v < 0 || v >= n)
      throw Bad_input(Input_problem::invalid_parameter, "the feature-point policy returned vertex " +
                                                          std::to_string(v) + " of a mesh of " + std::to_string(n) +
                                                          " vertices");
    if(!seen[std::size_t(v)]) seen[std::size_t(v)] = 1, out.push_back(v);
  }
  return out;
}

/// Writes the results into the output maps and iterators the user named.
template <class TriangleMesh, class Result, class NamedParameters>
void write_outputs(const Indexed_mesh<TriangleMesh>& mesh, const Result& r, const NamedParameters& np)
{
  using parameters::get_parameter;
  auto vnm = get_parameter(np, internal_np::vertex_node_map);
  if constexpr(!std::is_same<decltype(vnm), CGAL::internal_np::Param_not_found>::value)
    for(std::size_t i = 0; i < r.vertex_node.size(); ++i) put(vnm, mesh.vertex(Index(i)), r.vertex_node[i]);
  auto fnm = get_parameter(np, internal_np::face_node_map);
  if constexpr(!std::is_same<decltype(fnm), CGAL::internal_np::Param_not_found>::value)
    for(auto f : faces(mesh.mesh())) put(fnm, f, r.face_node[get(r.face_index_map, f)]);
  auto fom = get_parameter(np, internal_np::vertex_function_output_map);
  if constexpr(!std::is_same<decltype(fom), CGAL::internal_np::Param_not_found>::value)
    for(std::size_t i = 0; i < r.function.size(); ++i) put(fom, mesh.vertex(Index(i)), r.function[i]);
  auto out = get_parameter(np, internal_np::feature_points_output_iterator);
  if constexpr(!std::is_same<decltype(out), CGAL::internal_np::Param_not_found>::value)
    for(auto v : r.feature_points) *out++ = v;
}

/// `merge_parts()` on the region graph of `r`, with `minimum_part_area`,
/// `merge_rule`, `merge_continuation_ratio` and `merge_measure` from `np`
/// (`measure` when it names none: the method's own); the constrictions follow (one whose two sides were merged no longer
/// separates parts and is dropped).
template <class Result, class NamedParameters>
void merge_result_parts(const Mesh_arrays& a, Region_graph& g, Result& r, const NamedParameters& np,
                        Part_measure measure)
{
  Merge_parts_options options;
  options.measure = parameters::choose_parameter(parameters::get_parameter(np, internal_np::merge_measure), measure);
  options.minimum_part_area = parameters::choose_parameter(parameters::get_parameter(np, internal_np::minimum_part_area),
                                                          options.minimum_part_area);
  options.rule = parameters::choose_parameter(parameters::get_parameter(np, internal_np::merge_rule), options.rule);
  options.continuation_ratio = parameters::choose_parameter(
    parameters::get_parameter(np, internal_np::merge_continuation_ratio), options.continuation_ratio);
  std::vector<std::pair<Index, Index> > cuts;
  for(const auto& c : r.constrictions) cuts.emplace_back(Index(c.node_before), Index(c.node_after));
  const std::vector<Index> to = Reeb_skeleton::merge_parts(a, g, cuts, options);
  std::size_t kept = 0;
  for(std::size_t i = 0; i < r.constrictions.size(); ++i) {
    auto& c = r.constrictions[i];
    c.node_before = std::size_t(to[c.node_before]), c.node_after = std::size_t(to[c.node_after]);
    if(c.node_before == c.node_after) continue;
    if(kept != i) r.constrictions[kept] = std::move(c);
    ++kept;
  }
  r.constrictions.resize(kept);
}

/// The chain on an indexed mesh whose input was checked.
template <class TriangleMesh, class FeaturePolicy, class MappingPolicy, class GraphBuilder, class Refinement,
          class Distance, class NamedParameters>
Skeleton_result<TriangleMesh> compose_on(const Indexed_mesh<TriangleMesh>& mesh, const FeaturePolicy& features,
                                         const MappingPolicy& mapping, const GraphBuilder& builder,
                                         const Refinement& refinement, const Distance& distance,
                                         const NamedParameters& np, Stage_timer& timer,
                                         Skeleton_result<TriangleMesh>& r, bool merge_by_default = true,
                                         Part_measure measure_by_default = Part_measure::geometric)
{
  r.vertex_index_map = CGAL::get_initialized_vertex_index_map(mesh.mesh());
  r.face_index_map = CGAL::get_initialized_face_index_map(mesh.mesh());
  const Index n = mesh.number_of_vertices();

  const std::vector<Index> points = checked_feature_points(features(mesh, distance), n);
  timer.done("feature_points");
  const Mapping m = mapping(mesh, distance, points);
  if(m.function.size() != std::size_t(n) || (!m.distance.empty() && m.distance.size() != std::size_t(n)))
    throw Bad_input(Input_problem::invalid_parameter, "the mapping policy returned " +
                                                        std::to_string(m.function.size()) + " values for " +
                                                        std::to_string(n) + " vertices");
  for(std::size_t i = 0; i < m.function.size(); ++i)
    if(!std::isfinite(m.function[i]))
      throw Bad_input(Input_problem::non_finite_value,
                      "the mapping function is not finite at vertex " + std::to_string(i));
  for(Index v : m.feature_points) r.feature_points.push_back(mesh.vertex(v));
  r.function = m.function;
  timer.done("mapping_function");

  Sweep_request request = refinement.request(mesh);
  if(!request.contour_scalar.empty()) timer.done("curvature");
  request.progress = timer.reporter("sweep");
  Region_graph g = builder(mesh, m, request);
  if(g.owner.size() != std::size_t(n))
    throw Bad_input(Input_problem::invalid_parameter, "the graph builder assigned " + std::to_string(g.owner.size()) +
                                                        " vertices of " + std::to_string(n));
  for(std::size_t v = 0; v < g.owner.size(); ++v)
    if(g.owner[v] < 0 || std::size_t(g.owner[v]) >= g.nodes.size())
      throw Bad_input(Input_problem::invalid_parameter,
                      "the graph builder left vertex " + std::to_string(v) + " without a node");
  check_sweep_order(g, m.function);
  r.reeb_graph_nodes = g.nodes.size();
  timer.done("sweep");

  refinement(mesh, m, g, r);
  timer.done("refinement");

  // Every part one edge-connected set of vertices and of faces (doc/shape_quality.md).
  const bool connected = parameters::choose_parameter(parameters::get_parameter(np, internal_np::connected_parts), true);
  std::vector<Index> vertex_rank;
  if(connected) {
    vertex_rank = sweep_ranks(g);
    connect_region_vertices(mesh.arrays(), vertex_rank, m.function, g);
  }
  // Parts whose boundary is neither a constriction nor an event, or tiny, are merged (merge_parts.h).
  const bool merge =
    parameters::choose_parameter(parameters::get_parameter(np, internal_np::merge_parts), merge_by_default);
  if(merge) merge_result_parts(mesh.arrays(), g, r, np, measure_by_default);
  else if(has_parameter<NamedParameters, internal_np::minimum_part_area_t>() ||
          has_parameter<NamedParameters, internal_np::merge_measure_t>() ||
          has_parameter<NamedParameters, internal_np::merge_rule_t>() ||
          has_parameter<NamedParameters, internal_np::merge_continuation_ratio_t>())
    throw Bad_input(Input_problem::invalid_parameter, "minimum_part_area, merge_rule, merge_continuation_ratio and "
                                                      "merge_measure are used by the merge of parts only, which is off "
                                                      "(merge_parts(false))");
  // Limbs cut at their crease rather than where the sweep joined them (junction_boundaries.h).
  if(parameters::choose_parameter(parameters::get_parameter(np, internal_np::junction_boundaries), false)) {
    std::vector<std::pair<Index, Index> > cuts;
    for(const auto& c : r.constrictions) cuts.emplace_back(Index(c.node_before), Index(c.node_after));
    timer.done("parts");
    move_junction_boundaries(mesh.arrays(), m.function, g, cuts, concave_boundary_options(np));
    timer.done("junction_boundaries");
  }
  region_graph_to_skeleton(mesh, g, r.skeleton);
  r.vertex_node.assign(g.owner.begin(), g.owner.end());
  assign_face_nodes(mesh, g, r);
  if(connected)
    make_labels_connected(face_adjacency(mesh.mesh(), r.face_index_map),
                          face_ranks(mesh.mesh(), r.vertex_index_map, r.face_index_map, vertex_rank), r.face_node);
  write_outputs(mesh, r, np);
  timer.done("output");
  return r;
}

/// `compose_on` with the set-up the public entry points share: input check,
/// indexed mesh, timer; `f(mesh, timer, result)` runs the chain.
template <class TriangleMesh, class NamedParameters, class F>
Skeleton_result<TriangleMesh> with_checked_mesh(const TriangleMesh& tm, const NamedParameters& np, F&& f)
{
  const Progress_callback progress =
    parameters::choose_parameter(parameters::get_parameter(np, internal_np::progress), Progress_callback());
  Skeleton_result<TriangleMesh> r;
  Stage_timer timer(r.timings, progress);
  check_input(tm, np);
  const Indexed_mesh<TriangleMesh> mesh(tm, np);
  timer.done("setup");
  f(mesh, timer, r);
  return r;
}

} // namespace internal

/// \ingroup PkgReebSkeletonMethods
/// Runs the chain of the package with the given policies: feature points
/// (`FeaturePointPolicy`, measured with `distance`, a `VertexDistancePolicy`
/// bound to `tm`), the mapping function (`MappingFunctionPolicy`), the sweep
/// and its region graph (`GraphBuilderPolicy`), the refinement
/// (`RefinementPolicy`), and returns the skeleton with its part maps.  The
/// composed methods are this function with their defaults.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the point type} \cgalParamNEnd
///   \cgalParamNBegin{progress} \cgalParamDescription{a `Progress_callback`, called per stage} \cgalParamNEnd
///   \cgalParamNBegin{connected_parts} \cgalParamDescription{`true`: every node owns one edge-connected set of
///     vertices and one of faces (stray pieces go to the neighbouring part they share most edges with);
///     `false`: the sweep's regions as they are} \cgalParamDefault{`true`} \cgalParamNEnd
///   \cgalParamNBegin{merge_parts} \cgalParamDescription{`true`: a part whose boundary with the neighbour it
///     shares the longest boundary with is neither a constriction nor a topological event, or whose area is below
///     `minimum_part_area` times that neighbour's, is merged into it (`merge_parts()`); `false`: the parts as the
///     builder and the refinement made them} \cgalParamDefault{`true`} \cgalParamNEnd
///   \cgalParamNBegin{minimum_part_area} \cgalParamDescription{with `merge_parts`: the area fraction, in [0, 1),
///     below which a part is tiny against its neighbour} \cgalParamDefault{0.05} \cgalParamNEnd
///   \cgalParamNBegin{merge_rule} \cgalParamDescription{with `merge_parts`: a `Merge_rule`, which events of the
///     sweep bound parts} \cgalParamDefault{`Merge_rule::branches`} \cgalParamNEnd
///   \cgalParamNBegin{merge_continuation_ratio} \cgalParamDescription{with `Merge_rule::branches`: how much
///     longer (>= 1) the continuing branch's boundary is than every other branch's} \cgalParamDefault{1.5}
///     \cgalParamNEnd
///   \cgalParamNBegin{merge_measure} \cgalParamDescription{with `merge_parts`: a `Part_measure`, areas and edge
///     lengths (`geometric`) or vertex and edge counts (`combinatorial`, unchanged by affine maps)}
///     \cgalParamDefault{`Part_measure::geometric`; `combinatorial` in `affine_invariant_skeleton()`} \cgalParamNEnd
///   \cgalParamNBegin{junction_boundaries} \cgalParamDescription{`true`: after the merge, each leaf's boundary
///     with its neighbour, unless a constriction, moves to the level curve near it through the deepest concavity
///     (`move_junction_boundaries()`, with `boundary_window`, `boundary_levels`, `boundary_smoothing`; curvature
///     jet-fitted at the vertices the candidate curves cross; timings `parts` and `junction_boundaries`)}
///     \cgalParamDefault{`false`} \cgalParamNEnd
///   \cgalParamNBegin{vertex_node_map} \cgalParamDescription{a writable vertex property map of `std::size_t`
///     that receives the node of every vertex} \cgalParamNEnd
///   \cgalParamNBegin{face_node_map} \cgalParamDescription{a writable face property map of `std::size_t`
///     that receives the node of every face} \cgalParamNEnd
///   \cgalParamNBegin{vertex_function_output_map} \cgalParamDescription{a writable vertex property map of
///     `double` that receives the swept function} \cgalParamNEnd
///   \cgalParamNBegin{feature_points_output_iterator} \cgalParamDescription{an output iterator of vertex
///     descriptors that receives the feature points} \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Bad_input when `tm` is not a valid input (`check_input()`) or a
/// policy's answer breaks its concept (naming the vertex).
template <class TriangleMesh, class FeaturePolicy, class MappingPolicy, class GraphBuilder, class Refinement,
          class Distance, class NamedParameters = parameters::Default_named_parameters>
Skeleton_result<TriangleMesh> compose_skeleton(const TriangleMesh& tm, const FeaturePolicy& features,
                                               const MappingPolicy& mapping, const GraphBuilder& builder,
                                               const Refinement& refinement, const Distance& distance,
                                               const NamedParameters& np = parameters::default_values())
{
  return internal::with_checked_mesh(tm, np, [&](const auto& mesh, auto& timer, auto& r) {
    const internal::Checked_distance<Distance> checked{distance, std::size_t(mesh.number_of_vertices())};
    internal::compose_on(mesh, features, mapping, builder, refinement, checked, np, timer, r);
  });
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_COMPOSE_SKELETON_H
