// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef REEB_SKELETON_MAPPING_MAPPING_H
#define REEB_SKELETON_MAPPING_MAPPING_H

#include <Reeb_skeleton/Mesh_arrays.h>

#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonMapping
/// What the feature-point and mapping stages hand to a graph builder.
struct Mapping
{
  std::vector<Index> feature_points; ///< in the order of the feature-point policy
  std::vector<double> function;      ///< per vertex: the function the graph builder sweeps
  /// Per vertex: the distance to the closest feature point, when the mapping
  /// has one (the ring expansion sweeps it); empty otherwise.
  std::vector<double> distance;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_MAPPING_MAPPING_H
