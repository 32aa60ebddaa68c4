// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The main method: enhanced topological skeletons (Tierny, Vandeborre,
// Daoudi, Pacific Graphics 2006), composed from the package's stages:
//   feature points -> mapping function -> contour sweep -> dual Reeb graph
//   -> constrictions -> refinement into the enhanced skeleton.

#ifndef REEB_SKELETON_ENHANCED_TOPOLOGICAL_SKELETON_H
#define REEB_SKELETON_ENHANCED_TOPOLOGICAL_SKELETON_H

#include <Reeb_skeleton/Feature_points/crossed_extrema_feature_points.h>
#include <Reeb_skeleton/Feature_points/feature_point_policies.h>
#include <Reeb_skeleton/Skeleton_result.h>
#include <Reeb_skeleton/Sweep/graph_builders.h>
#include <Reeb_skeleton/internal/compose_method.h>
#include <Reeb_skeleton/parameters.h>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonMethods
/// Computes the enhanced topological skeleton of `tm`.
///
/// Stages: feature points by crossed extrema (`crossed_extrema_feature_points()`),
/// the mapping function f_m (`feature_point_mapping_function()`), the contour
/// sweep and its dual Reeb graph (`dual_reeb_graph()`), then the analysis of
/// the concavity of its closed contours: every node is subdivided at its
/// constrictions into parts (phalanxes, thigh / calf / foot).  Meshes with several
/// connected components are processed component by component (every node
/// records its component); boundary loops are capped virtually.  It is
/// `compose_skeleton()` with `Crossed_extrema_features`,
/// `Feature_point_mapping`, `Contour_graph`, `Constriction_refinement` and
/// `Edge_dijkstra_distance`, each replaceable by a named parameter.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{distance_policy} \cgalParamDescription{a `VertexDistancePolicy` bound to `tm`}
///     \cgalParamDefault{`Edge_dijkstra_distance<TriangleMesh>`} \cgalParamNEnd
///   \cgalParamNBegin{feature_point_policy} \cgalParamDescription{a `FeaturePointPolicy`; excludes `epsilon`
///     and `diameter_iterations`} \cgalParamDefault{`Crossed_extrema_features(epsilon, diameter_iterations)`} \cgalParamNEnd
///   \cgalParamNBegin{epsilon} \cgalParamDescription{feature-point neighbourhood radius, a fraction of the
///     geodesic diameter, in (0, 1)} \cgalParamDefault{0.05} \cgalParamNEnd
///   \cgalParamNBegin{diameter_iterations} \cgalParamDescription{rounds of double sweep and probe of the diameter}
///     \cgalParamDefault{8} \cgalParamNEnd
///   \cgalParamNBegin{extrema_rule} \cgalParamDescription{`Extrema_rule::persistent` or `literal` (the paper's
///     1-ring extrema)} \cgalParamDefault{`Extrema_rule::persistent`} \cgalParamNEnd
///   \cgalParamNBegin{extrema_persistence} \cgalParamDescription{persistence of a persistent extremum, a fraction
///     of the largest distance, in [0, 1]} \cgalParamDefault{0.2 `epsilon`} \cgalParamNEnd
///   \cgalParamNBegin{extrema_crossing} \cgalParamDescription{when extrema of the two distances make a feature
///     point: `Extrema_crossing::epsilon_ball_cap_or_sum`, `epsilon_ball_or_cap` or `epsilon_ball` (SPEC 1.2)}
///     \cgalParamDefault{`Extrema_crossing::epsilon_ball_cap_or_sum`} \cgalParamNEnd
///   \cgalParamNBegin{mapping_policy} \cgalParamDescription{a `MappingFunctionPolicy`} \cgalParamDefault{`Feature_point_mapping`} \cgalParamNEnd
///   \cgalParamNBegin{vertex_function_map} \cgalParamDescription{a readable vertex map of `double` swept instead of
///     f_m (no feature points are computed); excludes the feature-point, mapping and distance parameters} \cgalParamNEnd
///   \cgalParamNBegin{graph_builder} \cgalParamDescription{a `GraphBuilderPolicy`} \cgalParamDefault{`Contour_graph`} \cgalParamNEnd
///   \cgalParamNBegin{refinement_policy} \cgalParamDescription{a `RefinementPolicy`; excludes the three below}
///     \cgalParamDefault{`Constriction_refinement`} \cgalParamNEnd
///   \cgalParamNBegin{refine_constrictions} \cgalParamDescription{`false` returns the dual Reeb graph} \cgalParamDefault{`true`} \cgalParamNEnd
///   \cgalParamNBegin{cutoff_frequency} \cgalParamDescription{low-pass cutoff of the concavity curves, >= 1} \cgalParamDefault{10} \cgalParamNEnd
///   \cgalParamNBegin{curvature_policy} \cgalParamDescription{a `VertexCurvaturePolicy` bound to `tm` whose values
///     are averaged along the contours} \cgalParamDefault{`Gaussian_curvature<TriangleMesh>`} \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDescription{reads the coordinates} \cgalParamDefault{the kernel of the point type} \cgalParamNEnd
///   \cgalParamNBegin{progress} \cgalParamDescription{a `Progress_callback`} \cgalParamNEnd
///   \cgalParamNBegin{connected_parts, merge_parts, minimum_part_area, merge_rule, merge_continuation_ratio,
///     merge_measure, junction_boundaries} \cgalParamDescription{as in `compose_skeleton()`} \cgalParamNEnd
///   \cgalParamNBegin{vertex_node_map, face_node_map, vertex_function_output_map, feature_points_output_iterator}
///     \cgalParamDescription{outputs, see `compose_skeleton()`} \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Bad_input when `tm` is not a valid triangle mesh (see `check_input()`)
/// or a parameter is out of range.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Skeleton_result<TriangleMesh>
enhanced_topological_skeleton(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  REEB_SKELETON_REJECT_IGNORED(NamedParameters, feature_point_policy_t, epsilon_t,
                               "give epsilon to the feature-point policy");
  REEB_SKELETON_REJECT_IGNORED(NamedParameters, feature_point_policy_t, diameter_iterations_t,
                               "give diameter_iterations to the feature-point policy");
  REEB_SKELETON_REJECT_IGNORED(NamedParameters, feature_point_policy_t, extrema_rule_t,
                               "give the extrema rule to the feature-point policy");
  REEB_SKELETON_REJECT_IGNORED(NamedParameters, feature_point_policy_t, extrema_persistence_t,
                               "give the persistence to the feature-point policy");
  REEB_SKELETON_REJECT_IGNORED(NamedParameters, feature_point_policy_t, extrema_crossing_t,
                               "give the extrema crossing to the feature-point policy");
  static_assert(!internal::has_parameter<NamedParameters, internal_np::tailor_radii_t>() &&
                  !internal::has_parameter<NamedParameters, internal_np::curvature_threshold_t>(),
                "tailor_radii and curvature_threshold are parameters of affine_invariant_skeleton(); "
                "here pass Curvature_region_features(radii, threshold) as the feature_point_policy");
  auto crossed = [&] {
    return Crossed_extrema_features(
      choose_parameter(get_parameter(np, internal_np::epsilon), 0.05),
      choose_parameter(get_parameter(np, internal_np::diameter_iterations), 8),
      choose_parameter(get_parameter(np, internal_np::extrema_rule), Extrema_rule::persistent),
      choose_parameter(get_parameter(np, internal_np::extrema_persistence), -1.),
      choose_parameter(get_parameter(np, internal_np::extrema_crossing), Extrema_crossing::epsilon_ball_cap_or_sum));
  };
  return internal::compose_method<Edge_dijkstra_distance>(tm, crossed, Contour_graph(), true, np);
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_ENHANCED_TOPOLOGICAL_SKELETON_H
