// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef REEB_SKELETON_REFINEMENT_CONSTRICTION_OPTIONS_H
#define REEB_SKELETON_REFINEMENT_CONSTRICTION_OPTIONS_H

#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/internal/with_policies.h>
#include <Reeb_skeleton/parameters.h>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonRefinement
/// Which strong minima of the concavity curves are constrictions (named
/// parameter `constriction_rule`, program option `--constriction-rule`).
enum class Constriction_rule {
  /// Every strong minimum of the filtered concavity that passes the depth,
  /// prominence, scaled-depth and part-size tests, accepted left to right
  /// along the node (the rules before the narrowing test).
  concavity,
  /// Those minima whose contour is also narrower than the contours on both
  /// sides of it in its node (`min_narrowing`), taken by decreasing
  /// narrowing rather than left to right (default).
  narrowing
};

/// \ingroup PkgReebSkeletonRefinement
/// Options of the constriction detection (doc/constrictions.md).  Every
/// field is a named parameter of the methods, `constriction_` + its name
/// (`cutoff` is `cutoff_frequency`).  The defaults were chosen on the
/// procedural shapes of the tuning split and the segmentation benchmark
/// (doc/constrictions.md, "Options and tuning"; doc/shape_quality.md).
struct Constriction_options
{
  std::size_t cutoff = 10;          ///< low-pass cutoff f (cycles over a node), >= 1
  /// A minimum of the filtered curve is at least this fraction as deep as
  /// the node's deepest point, in [0, 1].
  double min_depth = 0.5;
  /// And it rises by at least this fraction of that depth on both sides
  /// before a lower point or an end (drops the ideal filter's ripples), in [0, 1].
  double min_prominence = 0.5;
  /// A part keeps at least this fraction of its node's vertices between two
  /// cuts (and at the node's ends with the `concavity` rule), in [0, 1).
  double min_part_fraction = 0.1;
  /// And at least this many vertices.
  std::size_t min_part_vertices = 8;
  /// Nodes with fewer closed contours are not analysed.
  std::size_t min_samples = 16;
  /// A minimum's filtered concavity times the mean squared radius of its
  /// contour (a dimensionless depth, -K r^2; -r r'' on a surface of
  /// revolution) is at least this, >= 0.  The relative tests above are
  /// scale-free but always find minima, also in the rounding noise of K
  /// along a cylinder (|K r^2| ~ 0.01) or a coarse tube (0.07 - 0.21 on the
  /// plier and octopus of the segmentation benchmark).
  double min_scaled_depth = 0.1;
  Constriction_rule rule = Constriction_rule::narrowing;
  /// With `Constriction_rule::narrowing`: the contour's radius (root mean
  /// square distance of its vertices to their centroid) is at most
  /// (1 - min_narrowing) times the widest contour on each side of it within
  /// its node, in [0, 1).
  double min_narrowing = 0.12;
  /// With `Constriction_rule::narrowing`: contours sampled along a node to
  /// find the widest on each side, >= 2.
  std::size_t width_samples = 48;
  /// Passes of 1-ring averaging applied to the vertex curvature before it is
  /// averaged along the contours (0: the curvature as the policy gives it,
  /// as in the paper; with the default Gaussian curvature, the angle defects
  /// and the mixed areas are averaged and divided).  On a noisy surface the discrete Gaussian curvature
  /// of a vertex is dominated by the noise (its angle defect grows with the
  /// noise over the edge length), and the contour means that O = min(mean K,
  /// 0) keeps are negative everywhere, hiding the necks.
  std::size_t curvature_smoothing = 4;
};

namespace internal {

inline void check_constriction_options(const Constriction_options& o)
{
  auto fail = [](const char* name, double value, const char* range) {
    std::ostringstream os;
    os << name << " must " << range << ", got " << value;
    throw Bad_input(Input_problem::invalid_parameter, os.str());
  };
  if(o.cutoff < 1) fail("cutoff_frequency", double(o.cutoff), "be >= 1");
  if(!(o.min_depth >= 0. && o.min_depth <= 1.)) fail("constriction_min_depth", o.min_depth, "lie in [0, 1]");
  if(!(o.min_prominence >= 0. && o.min_prominence <= 1.))
    fail("constriction_min_prominence", o.min_prominence, "lie in [0, 1]");
  if(!(o.min_part_fraction >= 0. && o.min_part_fraction < 1.))
    fail("constriction_min_part_fraction", o.min_part_fraction, "lie in [0, 1)");
  if(!(o.min_scaled_depth >= 0. && std::isfinite(o.min_scaled_depth)))
    fail("constriction_min_scaled_depth", o.min_scaled_depth, "be finite and >= 0");
  if(!(o.min_narrowing >= 0. && o.min_narrowing < 1.))
    fail("constriction_min_narrowing", o.min_narrowing, "lie in [0, 1)");
  if(o.width_samples < 2) fail("constriction_width_samples", double(o.width_samples), "be >= 2");
}

/// Whether `NamedParameters` names one of the `constriction_` options.
template <class NP>
constexpr bool has_constriction_parameter()
{
  return has_parameter<NP, internal_np::constriction_rule_t>() ||
         has_parameter<NP, internal_np::constriction_min_depth_t>() ||
         has_parameter<NP, internal_np::constriction_min_prominence_t>() ||
         has_parameter<NP, internal_np::constriction_min_part_fraction_t>() ||
         has_parameter<NP, internal_np::constriction_min_part_vertices_t>() ||
         has_parameter<NP, internal_np::constriction_min_samples_t>() ||
         has_parameter<NP, internal_np::constriction_min_scaled_depth_t>() ||
         has_parameter<NP, internal_np::constriction_min_narrowing_t>() ||
         has_parameter<NP, internal_np::constriction_width_samples_t>() ||
         has_parameter<NP, internal_np::constriction_curvature_smoothing_t>();
}

/// `options` with every field that `np` names replaced.
template <class NamedParameters>
Constriction_options constriction_options_from(const NamedParameters& np, Constriction_options o = {})
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  o.cutoff = choose_parameter(get_parameter(np, internal_np::cutoff_frequency), o.cutoff);
  o.min_depth = choose_parameter(get_parameter(np, internal_np::constriction_min_depth), o.min_depth);
  o.min_prominence = choose_parameter(get_parameter(np, internal_np::constriction_min_prominence), o.min_prominence);
  o.min_part_fraction =
    choose_parameter(get_parameter(np, internal_np::constriction_min_part_fraction), o.min_part_fraction);
  o.min_part_vertices =
    choose_parameter(get_parameter(np, internal_np::constriction_min_part_vertices), o.min_part_vertices);
  o.min_samples = choose_parameter(get_parameter(np, internal_np::constriction_min_samples), o.min_samples);
  o.min_scaled_depth =
    choose_parameter(get_parameter(np, internal_np::constriction_min_scaled_depth), o.min_scaled_depth);
  o.rule = choose_parameter(get_parameter(np, internal_np::constriction_rule), o.rule);
  o.min_narrowing = choose_parameter(get_parameter(np, internal_np::constriction_min_narrowing), o.min_narrowing);
  o.width_samples = choose_parameter(get_parameter(np, internal_np::constriction_width_samples), o.width_samples);
  o.curvature_smoothing =
    choose_parameter(get_parameter(np, internal_np::constriction_curvature_smoothing), o.curvature_smoothing);
  check_constriction_options(o);
  return o;
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_REFINEMENT_CONSTRICTION_OPTIONS_H
