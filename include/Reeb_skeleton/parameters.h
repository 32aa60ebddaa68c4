// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters of the package.
//
// `Reeb_skeleton::parameters::epsilon(0.05).vertex_point_map(vpm)` chains the
// package's own options with every CGAL named parameter, in any order, and the
// resulting pack is accepted by CGAL's `get_parameter()` / `choose_parameter()`
// and by CGAL functions (the class derives from `CGAL::Named_function_parameters`).

#ifndef REEB_SKELETON_PARAMETERS_H
#define REEB_SKELETON_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <functional>
#include <string>

// The package's own options: (tag type, tag value, setter name).
// A setter may not reuse the name of a CGAL setter (they would collide in the
// derived class), see `CGAL/STL_Extension/internal/parameters_interface.h`.
#define REEB_SKELETON_NAMED_PARAMETERS(X)                                        \
  REEB_SKELETON_CHAIN_PARAMETERS(X)                                              \
  REEB_SKELETON_SKELETON_PARAMETERS(X)                                           \
  REEB_SKELETON_CURVATURE_PARAMETERS(X)                                          \
  REEB_SKELETON_KINEMATIC_PARAMETERS(X)                                          \
  REEB_SKELETON_FEATURE_PARAMETERS(X)                                            \
  REEB_SKELETON_QUALITY_PARAMETERS(X)

// The policies of the chain, its outputs and its reports.
#define REEB_SKELETON_CHAIN_PARAMETERS(X)                                        \
  X(distance_policy_t, distance_policy, distance_policy)                          \
  X(curvature_policy_t, curvature_policy, curvature_policy)                       \
  X(feature_point_policy_t, feature_point_policy, feature_point_policy)           \
  X(mapping_policy_t, mapping_policy, mapping_policy)                             \
  X(graph_builder_t, graph_builder, graph_builder)                                \
  X(refinement_policy_t, refinement_policy, refinement_policy)                    \
  X(vertex_function_map_t, vertex_function_map, vertex_function_map)              \
  X(vertex_node_map_t, vertex_node_map, vertex_node_map)                          \
  X(face_node_map_t, face_node_map, face_node_map)                                \
  X(vertex_function_output_map_t, vertex_function_output_map, vertex_function_output_map) \
  X(feature_points_output_iterator_t, feature_points_output_iterator, feature_points_output_iterator) \
  X(progress_t, progress, progress)                                               \
  X(warning_callback_t, warning_callback, warning_callback)                       \
  X(number_of_threads_t, number_of_threads, number_of_threads)

// Tierny et al.'s and Mortara and Patane's stages.
#define REEB_SKELETON_SKELETON_PARAMETERS(X)                                     \
  X(epsilon_t, epsilon, epsilon)                                                  \
  X(diameter_iterations_t, diameter_iterations, diameter_iterations)              \
  X(cutoff_frequency_t, cutoff_frequency, cutoff_frequency)                       \
  X(refine_constrictions_t, refine_constrictions, refine_constrictions)           \
  X(sweep_seeds_t, sweep_seeds, sweep_seeds)                                      \
  X(max_separate_sources_t, max_separate_sources, max_separate_sources)           \
  X(number_of_blending_rings_t, number_of_blending_rings, number_of_blending_rings)

// Curvature policies and high-curvature regions.
#define REEB_SKELETON_CURVATURE_PARAMETERS(X)                                    \
  X(curvature_threshold_t, curvature_threshold, curvature_threshold)              \
  X(integrated_curvature_t, integrated_curvature, integrated_curvature)           \
  X(tailor_radii_t, tailor_radii, tailor_radii)                                   \
  X(reference_length_t, reference_length, reference_length)                       \
  X(feature_region_map_t, feature_region_map, feature_region_map)

// Diffusion distance and the kinematic Reeb graph (paper 002; SPEC section 3;
// doc/diffusion_distance.md, doc/kinematic_reeb_graph.md).
#define REEB_SKELETON_KINEMATIC_PARAMETERS(X)                                    \
  X(number_of_eigenpairs_t, number_of_eigenpairs, number_of_eigenpairs)          \
  X(spectral_shift_t, spectral_shift, spectral_shift)                            \
  X(laplacian_triangulation_t, laplacian_triangulation, laplacian_triangulation) \
  X(diffusion_time_index_t, diffusion_time_index, diffusion_time_index)          \
  X(diffusion_time_range_t, diffusion_time_range, diffusion_time_range)          \
  X(jet_fitting_rings_t, jet_fitting_rings, jet_fitting_rings)                    \
  X(number_of_intervals_t, number_of_intervals, number_of_intervals)            \
  X(refine_boundaries_t, refine_boundaries, refine_boundaries)                    \
  X(boundary_window_t, boundary_window, boundary_window)                          \
  X(boundary_levels_t, boundary_levels, boundary_levels)                          \
  X(boundary_smoothing_t, boundary_smoothing, boundary_smoothing)                \
  X(warm_start_t, warm_start, warm_start)

// Feature-sensitive metric, integral invariants, feature classification and
// editing (paper 003, SPEC section 4; doc/feature_classification.md).
#define REEB_SKELETON_FEATURE_PARAMETERS(X)                                      \
  X(fs_weight_t, fs_weight, fs_weight)                                            \
  X(normal_scale_t, normal_scale, normal_scale)                                   \
  X(invariant_radii_t, invariant_radii, invariant_radii)                          \
  X(invariant_sampling_t, invariant_sampling, invariant_sampling)                \
  X(feature_options_t, feature_options, feature_options)

// Robust feature points, constriction tests, part clean-up.
#define REEB_SKELETON_QUALITY_PARAMETERS(X)                                      \
  X(extrema_rule_t, extrema_rule, extrema_rule)                                   \
  X(extrema_persistence_t, extrema_persistence, extrema_persistence)             \
  X(extrema_crossing_t, extrema_crossing, extrema_crossing)                      \
  X(constriction_rule_t, constriction_rule, constriction_rule)                   \
  X(constriction_min_depth_t, constriction_min_depth, constriction_min_depth)    \
  X(constriction_min_prominence_t, constriction_min_prominence, constriction_min_prominence) \
  X(constriction_min_part_fraction_t, constriction_min_part_fraction, constriction_min_part_fraction) \
  X(constriction_min_part_vertices_t, constriction_min_part_vertices, constriction_min_part_vertices) \
  X(constriction_min_samples_t, constriction_min_samples, constriction_min_samples) \
  X(constriction_min_scaled_depth_t, constriction_min_scaled_depth, constriction_min_scaled_depth) \
  X(constriction_min_narrowing_t, constriction_min_narrowing, constriction_min_narrowing) \
  X(constriction_width_samples_t, constriction_width_samples, constriction_width_samples) \
  X(constriction_curvature_smoothing_t, constriction_curvature_smoothing, constriction_curvature_smoothing) \
  X(connected_parts_t, connected_parts, connected_parts)                          \
  X(merge_parts_t, merge_parts, merge_parts)                                      \
  X(minimum_part_area_t, minimum_part_area, minimum_part_area)                    \
  X(merge_rule_t, merge_rule, merge_rule)                                         \
  X(merge_continuation_ratio_t, merge_continuation_ratio, merge_continuation_ratio) \
  X(merge_measure_t, merge_measure, merge_measure)                                \
  X(junction_boundaries_t, junction_boundaries, junction_boundaries)              \
  X(tailor_sampling_t, tailor_sampling, tailor_sampling)                          \
  X(tailor_measure_t, tailor_measure, tailor_measure)                             \
  X(feature_region_rule_t, feature_region_rule, feature_region_rule)

namespace Reeb_skeleton {

/// Progress callback of the composed methods (named parameter `progress`):
/// called with a stage name and the fraction of that stage done, in [0, 1].
typedef std::function<void(const std::string& stage, double fraction)> Progress_callback;

namespace internal_np {
#define REEB_SKELETON_DECLARE_TAG(X, Y, Z) enum X { Y };
REEB_SKELETON_NAMED_PARAMETERS(REEB_SKELETON_DECLARE_TAG)
#undef REEB_SKELETON_DECLARE_TAG
} // namespace internal_np

/// Named-parameter pack of the package: a `CGAL::Named_function_parameters`
/// that also offers the package's setters and keeps its own type through
/// CGAL's setters, so that both kinds chain freely.
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_function_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  // CGAL's lookup walks `Base::base`; the name `base` must stay CGAL's.
  typedef CGAL::Named_function_parameters<T, Tag, Base> cgal_pack;
  typedef Named_function_parameters<T, Tag, Base> self;

  Named_function_parameters() : cgal_pack() {}
  Named_function_parameters(const T& v) : cgal_pack(v) {}
  Named_function_parameters(const T& v, const Base& b) : cgal_pack(v, b) {}

#define CGAL_add_named_parameter(X, Y, Z)                                        \
  template <typename K>                                                          \
  Named_function_parameters<K, CGAL::internal_np::X, self> Z(const K& k) const   \
  {                                                                              \
    return Named_function_parameters<K, CGAL::internal_np::X, self>(k, *this);  \
  }
#ifndef DOXYGEN_RUNNING // the manual lists the package's setters, not CGAL's
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#endif
#undef CGAL_add_named_parameter

#define REEB_SKELETON_MEMBER_SETTER(X, Y, Z)                                     \
  template <typename K>                                                          \
  Named_function_parameters<K, internal_np::X, self> Z(const K& k) const         \
  {                                                                              \
    return Named_function_parameters<K, internal_np::X, self>(k, *this);        \
  }
  REEB_SKELETON_NAMED_PARAMETERS(REEB_SKELETON_MEMBER_SETTER)
#undef REEB_SKELETON_MEMBER_SETTER
};

namespace parameters {

typedef Named_function_parameters<bool, CGAL::internal_np::all_default_t>
  Default_named_parameters;

inline Default_named_parameters default_values() { return Default_named_parameters(); }

#define CGAL_add_named_parameter(X, Y, Z)                                        \
  template <typename K>                                                          \
  Named_function_parameters<K, CGAL::internal_np::X> Z(const K& k)               \
  {                                                                              \
    return Named_function_parameters<K, CGAL::internal_np::X>(k);               \
  }
#ifndef DOXYGEN_RUNNING // the manual lists the package's setters, not CGAL's
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#endif
#undef CGAL_add_named_parameter

#define REEB_SKELETON_FREE_SETTER(X, Y, Z)                                       \
  template <typename K>                                                          \
  Named_function_parameters<K, internal_np::X> Z(const K& k)                     \
  {                                                                              \
    return Named_function_parameters<K, internal_np::X>(k);                     \
  }
REEB_SKELETON_NAMED_PARAMETERS(REEB_SKELETON_FREE_SETTER)
#undef REEB_SKELETON_FREE_SETTER

using CGAL::parameters::get_parameter;
using CGAL::parameters::get_parameter_reference;
using CGAL::parameters::choose_parameter;
using CGAL::parameters::is_default_parameter;

} // namespace parameters
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_PARAMETERS_H
