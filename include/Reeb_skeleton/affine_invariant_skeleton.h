// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Variant: the affine-invariant skeleton (Mortara, Patane, SMI 2002),
// composed from the package's stages:
//   high-curvature regions (Tailor) -> topological distance to their
//   representatives -> ring expansion graph.

#ifndef REEB_SKELETON_AFFINE_INVARIANT_SKELETON_H
#define REEB_SKELETON_AFFINE_INVARIANT_SKELETON_H

#include <Reeb_skeleton/Distance/Ring_distance.h>
#include <Reeb_skeleton/Feature_points/feature_point_policies.h>
#include <Reeb_skeleton/Skeleton_result.h>
#include <Reeb_skeleton/Sweep/graph_builders.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/internal/compose_method.h>
#include <Reeb_skeleton/parameters.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonFeaturePoints
/// Model of `FeaturePointPolicy`: the feature points given by the user (any
/// range of vertex descriptors of the mesh the method runs on), duplicates
/// removed, in the given order.  With `Ring_distance` and
/// `Ring_expansion_graph` the skeleton then depends on the connectivity only,
/// which makes the affine invariance of Mortara and Patane's graph testable
/// apart from the curvature (Tailor's measure is only rigid-invariant).
template <class VertexDescriptor>
class Fixed_feature_points
{
public:
  template <class VertexRange>
  explicit Fixed_feature_points(const VertexRange& points) : points_(std::begin(points), std::end(points))
  {}

  template <class TriangleMesh, class Distance>
  std::vector<Index> operator()(const Indexed_mesh<TriangleMesh>& mesh, const Distance&) const
  {
    std::vector<Index> out;
    for(const VertexDescriptor& v : points_) {
      const Index i = mesh.index(v);
      if(std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
    }
    return out;
  }

  const std::vector<VertexDescriptor>& points() const { return points_; }

private:
  std::vector<VertexDescriptor> points_;
};

/// Deduces the descriptor type: `make_fixed_feature_points(result.feature_points)`.
template <class VertexRange>
Fixed_feature_points<typename std::decay<decltype(*std::begin(std::declval<const VertexRange&>()))>::type>
make_fixed_feature_points(const VertexRange& points)
{
  return Fixed_feature_points<typename std::decay<decltype(*std::begin(points))>::type>(points);
}

/// \ingroup PkgReebSkeletonMethods
/// Computes Mortara and Patane's affine-invariant skeleton of `tm`.
///
/// Stages: high-curvature regions by Tailor curvature, one representative per
/// region (`curvature_feature_points()`); the topological distance (number of
/// edges) to the closest representative (`Ring_distance`); the ring expansion
/// from all representatives at once (`ring_expansion_graph()`): terminal nodes
/// at the representatives, branching nodes where rings unite or split, one arc
/// per ring set through the centroids of its rings.  The graph depends only on
/// the connectivity and the representatives; the representatives depend on
/// the Tailor curvature, invariant under rigid motions and uniform scaling.
/// Meshes with several connected components are processed component by
/// component; a component without a high-curvature region is swept from its
/// vertex of lowest index (a `root` node).  Boundary loops are capped
/// virtually (a ring set that reaches a hole ends at a `boundary` node).
///
/// It is `compose_skeleton()` with `Curvature_region_features`,
/// `Feature_point_mapping`, `Ring_expansion_graph`, no refinement and
/// `Ring_distance`, each replaceable by a named parameter.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{feature_region_rule} \cgalParamDescription{`Feature_region_rule::scale_discs` (the
///     high-curvature caps of each radius, united) or `components` (components of the largest angle over the
///     radii above the threshold, as in the paper)} \cgalParamDefault{`Feature_region_rule::scale_discs`} \cgalParamNEnd
///   \cgalParamNBegin{tailor_radii} \cgalParamDescription{radii of the Tailor curvature, fractions of the mesh's
///     reference length} \cgalParamDefault{{0.06, 0.12, 0.18} with `scale_discs`,
///     `Tailor_curvature::default_radii()` {0.01, 0.02, 0.04} with `components`} \cgalParamNEnd
///   \cgalParamNBegin{curvature_threshold} \cgalParamDescription{a vertex is of high curvature when its Tailor
///     angle exceeds it at one radius at least} \cgalParamDefault{0.75 pi} \cgalParamNEnd
///   \cgalParamNBegin{tailor_measure} \cgalParamDescription{how the Tailor angle is read from the sphere's curves,
///     a `Tailor_measure`: from their centroid (robust to noise) or their length (the paper's)}
///     \cgalParamDefault{`Tailor_measure::centroid` with `scale_discs`, `length` with `components`} \cgalParamNEnd
///   \cgalParamNBegin{feature_point_policy} \cgalParamDescription{a `FeaturePointPolicy` instead of the curvature
///     regions (e.g. `Crossed_extrema_features`, `Fixed_feature_points`); excludes the four above} \cgalParamNEnd
///   \cgalParamNBegin{distance_policy} \cgalParamDescription{a `VertexDistancePolicy` bound to `tm`; it orders
///     the expansion} \cgalParamDefault{`Ring_distance<TriangleMesh>`} \cgalParamNEnd
///   \cgalParamNBegin{graph_builder} \cgalParamDescription{a `GraphBuilderPolicy` (`Contour_graph()` gives Tierny's
///     dual Reeb graph of the same function)} \cgalParamDefault{`Ring_expansion_graph()`} \cgalParamNEnd
///   \cgalParamNBegin{refine_constrictions} \cgalParamDescription{subdivide the nodes at constrictions as in the
///     enhanced topological skeleton, with `cutoff_frequency` and `curvature_policy`} \cgalParamDefault{`false`} \cgalParamNEnd
///   \cgalParamNBegin{merge_measure} \cgalParamDescription{how the merge of parts measures parts and
///     boundaries, a `Part_measure`: by vertex and edge counts, so that an affine map changes no merge, as it
///     changes no ring} \cgalParamDefault{`Part_measure::combinatorial`} \cgalParamNEnd
///   \cgalParamNBegin{connected_parts, merge_parts, minimum_part_area, merge_rule, merge_continuation_ratio,
///     junction_boundaries}
///     \cgalParamDescription{as in `compose_skeleton()`} \cgalParamNEnd
///   \cgalParamNBegin{refinement_policy, mapping_policy, vertex_function_map, vertex_point_map, geom_traits, progress}
///     \cgalParamDescription{as in `enhanced_topological_skeleton()`} \cgalParamNEnd
///   \cgalParamNBegin{vertex_node_map, face_node_map, vertex_function_output_map, feature_points_output_iterator}
///     \cgalParamDescription{outputs, see `compose_skeleton()`} \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Bad_input when `tm` is not a valid triangle mesh (see `check_input()`)
/// or a parameter is out of range.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Skeleton_result<TriangleMesh>
affine_invariant_skeleton(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  REEB_SKELETON_REJECT_IGNORED(NamedParameters, feature_point_policy_t, tailor_radii_t,
                               "give the radii to the feature-point policy");
  REEB_SKELETON_REJECT_IGNORED(NamedParameters, feature_point_policy_t, curvature_threshold_t,
                               "give the threshold to the feature-point policy");
  REEB_SKELETON_REJECT_IGNORED(NamedParameters, feature_point_policy_t, feature_region_rule_t,
                               "give the region rule to the feature-point policy");
  REEB_SKELETON_REJECT_IGNORED(NamedParameters, feature_point_policy_t, tailor_measure_t,
                               "give the Tailor measure to the feature-point policy");
  static_assert(!internal::has_parameter<NamedParameters, internal_np::epsilon_t>() &&
                  !internal::has_parameter<NamedParameters, internal_np::diameter_iterations_t>() &&
                  !internal::has_parameter<NamedParameters, internal_np::extrema_rule_t>() &&
                  !internal::has_parameter<NamedParameters, internal_np::extrema_persistence_t>(),
                "epsilon, diameter_iterations, extrema_rule and extrema_persistence are parameters of the "
                "crossed extrema: pass Crossed_extrema_features(epsilon, ...) as the feature_point_policy");
  auto tailor = [&] {
    std::vector<double> radii; // empty: Tailor's defaults
    auto r = parameters::get_parameter(np, internal_np::tailor_radii);
    if constexpr(!std::is_same<decltype(r), CGAL::internal_np::Param_not_found>::value) {
      radii = internal::to_radii(r);
      if(radii.empty()) throw Bad_input(Input_problem::invalid_parameter, "tailor_radii must not be empty");
    }
    std::optional<double> threshold;
    auto t = parameters::get_parameter(np, internal_np::curvature_threshold);
    if constexpr(!std::is_same<decltype(t), CGAL::internal_np::Param_not_found>::value) {
      threshold = double(t);
      if(!std::isfinite(*threshold))
        throw Bad_input(Input_problem::invalid_parameter, "curvature_threshold must be finite");
    }
    std::optional<Tailor_measure> measure; // none: the rule's
    auto m = parameters::get_parameter(np, internal_np::tailor_measure);
    if constexpr(!std::is_same<decltype(m), CGAL::internal_np::Param_not_found>::value) measure = Tailor_measure(m);
    return Curvature_region_features<>(
      radii, threshold,
      parameters::choose_parameter(parameters::get_parameter(np, internal_np::feature_region_rule),
                                   Feature_region_rule::scale_discs),
      measure);
  };
  // Parts are merged by vertex and edge counts: areas and lengths change
  // under an affine map, and the merges with them (test_affine_invariant).
  return internal::compose_method<Ring_distance>(tm, tailor, Ring_expansion_graph(), false, np,
                                                 Part_measure::combinatorial);
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_AFFINE_INVARIANT_SKELETON_H
