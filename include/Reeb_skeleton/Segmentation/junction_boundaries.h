// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The boundary of a limb's part where the sweep joined it to the body, moved
// to the limb's concave crease (named parameter `junction_boundaries`,
// doc/shape_quality.md, "Junction boundaries").

#ifndef REEB_SKELETON_SEGMENTATION_JUNCTION_BOUNDARIES_H
#define REEB_SKELETON_SEGMENTATION_JUNCTION_BOUNDARIES_H

#include <Reeb_skeleton/Refinement/Concave_boundary_refinement.h>
#include <Reeb_skeleton/Sweep/Region_graph.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

namespace Reeb_skeleton {

namespace internal {

// The `forced` callback of `Concave_boundaries::run()` that holds every
// boundary (a forced move of 0 steps) except those between a leaf of `g`
// and its one neighbour that are not constrictions (`cuts`).
inline std::function<bool(Index, Index, int&)> hold_all_but_junctions(const Region_graph& g,
                                                                     std::vector<std::pair<Index, Index> > cuts)
{
  std::vector<std::size_t> degree(g.nodes.size(), 0);
  for(const auto& arc : g.arcs) ++degree[std::size_t(arc.first)], ++degree[std::size_t(arc.second)];
  return [degree, cuts](Index lower, Index upper, int& step) {
    step = 0;
    const bool one_leaf = (degree[std::size_t(lower)] == 1) != (degree[std::size_t(upper)] == 1);
    const bool is_cut = std::find(cuts.begin(), cuts.end(), std::make_pair(lower, upper)) != cuts.end() ||
                        std::find(cuts.begin(), cuts.end(), std::make_pair(upper, lower)) != cuts.end();
    return !one_leaf || is_cut;
  };
}

} // namespace internal

/// \ingroup PkgReebSkeletonSegmentation
/// Moves the boundary between each leaf of the region graph `g` (a part with
/// one neighbour: a limb up to its tip) and its neighbour, unless that
/// boundary is one of the constrictions `cuts` (pairs of nodes), to the
/// level of `f` whose level curve passes through the deepest concavity: the
/// boundary refinement of the kinematic Reeb graph (`Concave_boundary_refinement`,
/// SPEC 3.6: the least Gaussian-smoothed minimum principal curvature along
/// the curve, candidate levels within `options.window` of each part's
/// extent, only bands that are a collar of the boundary) applied to these
/// boundaries alone.  `kmin`: the minimum principal curvature per vertex, in
/// the unit of `a`.
///
/// Why: the dual Reeb graph of the distance from the feature points joins a
/// limb to the body where the limb's contour meets the body's, a geodesic
/// circle about the limb's tip that lies well inside the body when the limb
/// is short or wide at its base (a teddy's arm, a star's arm, a paw), while
/// people cut limbs at the crease where they leave the body.  The crease is
/// the deepest concavity near that boundary; a constriction is already at a
/// narrowing, and the other boundaries of the graph separate body parts, so
/// both stay.  The graph, the number of parts and which parts touch do not
/// change: only which vertices a leaf and its neighbour own.
inline void move_junction_boundaries(const Mesh_arrays& a, const std::vector<double>& f,
                                     const std::vector<double>& kmin, Region_graph& g,
                                     const std::vector<std::pair<Index, Index> >& cuts,
                                     const Concave_boundary_options& options = Concave_boundary_options())
{
  Concave_boundary_refinement<>(options).refine(a, f, kmin, g, internal::hold_all_but_junctions(g, cuts));
}

/// The same with K_min jet-fitted (2 rings, as `Principal_curvatures`) at
/// the vertices the candidate curves cross only: what `compose_skeleton()`
/// runs with `junction_boundaries(true)`.
inline void move_junction_boundaries(const Mesh_arrays& a, const std::vector<double>& f, Region_graph& g,
                                     const std::vector<std::pair<Index, Index> >& cuts,
                                     const Concave_boundary_options& options = Concave_boundary_options())
{
  Concave_boundary_refinement<>(options).refine(a, f, g, internal::hold_all_but_junctions(g, cuts));
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SEGMENTATION_JUNCTION_BOUNDARIES_H
