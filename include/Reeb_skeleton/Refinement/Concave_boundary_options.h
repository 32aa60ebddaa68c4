// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef REEB_SKELETON_REFINEMENT_CONCAVE_BOUNDARY_OPTIONS_H
#define REEB_SKELETON_REFINEMENT_CONCAVE_BOUNDARY_OPTIONS_H

#include <cstddef>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonRefinement
/// Options of the boundary refinement of the kinematic Reeb graph
/// (`Concave_boundary_refinement`, SPEC 3.6).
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

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_REFINEMENT_CONCAVE_BOUNDARY_OPTIONS_H
