// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef REEB_SKELETON_REFINEMENT_CONSTRICTION_OPTIONS_H
#define REEB_SKELETON_REFINEMENT_CONSTRICTION_OPTIONS_H

#include <cstddef>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonRefinement
/// Options of the constriction detection (doc/constrictions.md).  Only
/// `cutoff` is a named parameter of the methods (`cutoff_frequency`); the
/// other defaults were chosen on procedural shapes and the segmentation
/// benchmark together (doc/constrictions.md, "Options and tuning").
struct Constriction_options
{
  std::size_t cutoff = 10;          ///< low-pass cutoff f (cycles over a node)
  double min_depth = 0.5;           ///< a minimum is at least this fraction as deep as the node's deepest
  double min_prominence = 0.5;      ///< and rises by this fraction of that depth on both sides
  double min_part_fraction = 0.1;   ///< a part keeps at least this fraction of its node's vertices
  std::size_t min_part_vertices = 8;
  std::size_t min_samples = 16;     ///< nodes with fewer closed contours are not analysed
  /// A minimum's filtered concavity times the mean squared radius of its
  /// contour (a dimensionless depth, -K r^2; -r r'' on a surface of
  /// revolution) is at least this.  The relative tests above are scale-free
  /// but always find minima, also in the rounding noise of K along a
  /// cylinder (|K r^2| ~ 0.01) or a coarse tube (0.07 - 0.21 on the plier
  /// and octopus of the segmentation benchmark); the necks and joints of the
  /// procedural tests give 0.5 - 3.
  double min_scaled_depth = 0.25;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_REFINEMENT_CONSTRICTION_OPTIONS_H
