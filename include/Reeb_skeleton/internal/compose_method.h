// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How a composed method turns its named parameters into the policies of
// `compose_skeleton()`: the user's policy where one is named, the method's
// default otherwise, and a named parameter that would be ignored is an error
// (one source per setting).

#ifndef REEB_SKELETON_INTERNAL_COMPOSE_METHOD_H
#define REEB_SKELETON_INTERNAL_COMPOSE_METHOD_H

#include <Reeb_skeleton/Mapping/feature_point_mapping_function.h>
#include <Reeb_skeleton/Refinement/refinement_policies.h>
#include <Reeb_skeleton/compose_skeleton.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/internal/with_policies.h>
#include <Reeb_skeleton/parameters.h>

#include <type_traits>
#include <utility>

namespace Reeb_skeleton {
namespace internal {

/// `f(policy)` with the policy named by `Tag` in `np`, else with `fallback()`.
template <class Tag, class NamedParameters, class Fallback, class F>
decltype(auto) with_policy(const NamedParameters& np, Fallback&& fallback, F&& f)
{
  if constexpr(has_parameter<NamedParameters, Tag>())
    return f(parameters::get_parameter_reference(np, Tag()));
  else
    return f(fallback());
}

/// The refinement of a method: `refinement_policy(np)`, or the constriction
/// refinement (`curvature_policy`, `cutoff_frequency`) switched by
/// `refine_constrictions` (default `refine_by_default`).
template <class NamedParameters, class F>
decltype(auto) with_refinement(const NamedParameters& np, bool refine_by_default, F&& f)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  REEB_SKELETON_REJECT_IGNORED(NamedParameters, refinement_policy_t, refine_constrictions_t,
                               "the refinement policy decides");
  REEB_SKELETON_REJECT_IGNORED(NamedParameters, refinement_policy_t, cutoff_frequency_t,
                               "give the options to the refinement policy");
  REEB_SKELETON_REJECT_IGNORED(NamedParameters, refinement_policy_t, curvature_policy_t,
                               "give the curvature policy to the refinement policy");
  static_assert(!(has_parameter<NamedParameters, internal_np::refinement_policy_t>() &&
                  has_constriction_parameter<NamedParameters>()),
                "the constriction_ parameters are ignored with a refinement_policy: give the options to it");
  if constexpr(has_parameter<NamedParameters, internal_np::refinement_policy_t>()) {
    return f(parameters::get_parameter_reference(np, internal_np::refinement_policy));
  } else {
    const bool refine = choose_parameter(get_parameter(np, internal_np::refine_constrictions), refine_by_default);
    if(!refine && (has_parameter<NamedParameters, internal_np::cutoff_frequency_t>() ||
                   has_parameter<NamedParameters, internal_np::curvature_policy_t>() ||
                   has_constriction_parameter<NamedParameters>()))
      throw Bad_input(Input_problem::invalid_parameter,
                      "cutoff_frequency, curvature_policy and the constriction_ parameters are used by the "
                      "constriction refinement only, which is off (refine_constrictions(false))");
    const Constriction_options options = constriction_options_from(np);
    if constexpr(has_parameter<NamedParameters, internal_np::curvature_policy_t>()) {
      auto&& curvature = parameters::get_parameter_reference(np, internal_np::curvature_policy);
      typedef std::remove_cv_t<std::remove_reference_t<decltype(curvature)> > Curvature;
      return f(Optional_refinement<Constriction_refinement<Curvature> >{
        Constriction_refinement<Curvature>(curvature, options), refine});
    } else {
      return f(Optional_refinement<Constriction_refinement<> >{Constriction_refinement<>(options), refine});
    }
  }
}

/// A composed method: `DefaultDistance` when no `distance_policy` is named;
/// `default_features()` and `default_builder` when no `feature_point_policy`
/// or `graph_builder` is; the feature-point mapping f_m unless a
/// `mapping_policy` or a `vertex_function_map` (the user's function: no
/// feature points) is named.
template <template <class> class DefaultDistance, class TriangleMesh, class DefaultFeatures,
          class DefaultBuilder, class NamedParameters>
Skeleton_result<TriangleMesh> compose_method(const TriangleMesh& tm, DefaultFeatures&& default_features,
                                             const DefaultBuilder& default_builder, bool refine_by_default,
                                             const NamedParameters& np,
                                             Part_measure measure_by_default = Part_measure::geometric)
{
  typedef NamedParameters NP;
  constexpr bool user_function = has_parameter<NP, internal_np::vertex_function_map_t>();
  REEB_SKELETON_REJECT_IGNORED(NP, vertex_function_map_t, feature_point_policy_t,
                               "a user's function has no feature points");
  REEB_SKELETON_REJECT_IGNORED(NP, vertex_function_map_t, mapping_policy_t, "the user's function is swept");
  REEB_SKELETON_REJECT_IGNORED(NP, vertex_function_map_t, distance_policy_t,
                               "no distance is measured when the user gives the function");
  REEB_SKELETON_REJECT_IGNORED(NP, vertex_function_map_t, epsilon_t, "a user's function has no feature points");

  return with_checked_mesh(tm, np, [&](const auto& mesh, auto& timer, auto& r) {
    auto features = [&]() {
      if constexpr(user_function) return No_feature_points();
      else return default_features();
    };
    auto mapping = [&]() {
      if constexpr(user_function)
        return Vertex_function_mapping<std::decay_t<decltype(
          parameters::get_parameter(np, internal_np::vertex_function_map))> >{
          parameters::get_parameter(np, internal_np::vertex_function_map)};
      else return Feature_point_mapping();
    };
    with_policy<internal_np::feature_point_policy_t>(np, features, [&](const auto& fp) {
      with_policy<internal_np::mapping_policy_t>(np, mapping, [&](const auto& mp) {
        with_policy<internal_np::graph_builder_t>(np, [&] { return default_builder; }, [&](const auto& gb) {
          with_refinement(np, refine_by_default, [&](const auto& rp) {
            with_distance<DefaultDistance>(mesh, np, [&](const auto& d) {
              compose_on(mesh, fp, mp, gb, rp, d, np, timer, r, true, measure_by_default);
              return 0;
            });
            return 0;
          });
          return 0;
        });
        return 0;
      });
      return 0;
    });
  });
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_INTERNAL_COMPOSE_METHOD_H
