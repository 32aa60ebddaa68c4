// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef REEB_SKELETON_REFINEMENT_CONCAVE_BOUNDARY_OPTIONS_H
#define REEB_SKELETON_REFINEMENT_CONCAVE_BOUNDARY_OPTIONS_H

#include <Reeb_skeleton/parameters.h>

#include <cstddef>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonRefinement
/// Options of the boundary refinement of the kinematic Reeb graph
/// (`Concave_boundary_refinement`, SPEC 3.6), and of the junction
/// boundaries of the skeletons (`move_junction_boundaries()`).
struct Concave_boundary_options
{
  /// How far a boundary may move, as a fraction of the function extent of
  /// the region it moves into (named parameter `boundary_window`).  The
  /// paper asks for a level "close to" the boundary's own; 0.5 keeps the two
  /// boundaries of a region from crossing.
  double window = 0.5;
  /// Candidate levels tried on each side of a boundary (named parameter
  /// `boundary_levels`).
  std::size_t levels = 8;
  /// Width sigma of the Gaussian that smooths K_min along a boundary curve,
  /// in normalised arc length (named parameter `boundary_smoothing`).
  double smoothing = 0.05;
};

namespace internal {

/// The options with `boundary_window`, `boundary_levels` and
/// `boundary_smoothing` from `np`.
template <class NamedParameters>
Concave_boundary_options concave_boundary_options(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Concave_boundary_options o;
  o.window = choose_parameter(get_parameter(np, internal_np::boundary_window), o.window);
  o.levels = choose_parameter(get_parameter(np, internal_np::boundary_levels), o.levels);
  o.smoothing = choose_parameter(get_parameter(np, internal_np::boundary_smoothing), o.smoothing);
  return o;
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_REFINEMENT_CONCAVE_BOUNDARY_OPTIONS_H
