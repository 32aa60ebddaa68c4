// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What a graph builder returns and a refinement changes: the regions of the
// surface swept between two events of a sweep, on vertex indices.  The
// composed methods turn it into a `Skeleton` at the end of their chain.

#ifndef REEB_SKELETON_SWEEP_REGION_GRAPH_H
#define REEB_SKELETON_SWEEP_REGION_GRAPH_H

#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/Skeleton.h>

#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonSweep
/// The contour delta(v) of one sweep step, as the constriction analysis
/// (Tierny et al. 2006, section 7) needs it.
struct Contour_record
{
  Index vertex = -1;             ///< the swept vertex v
  Index node = -1;               ///< the node v belongs to
  Index size = 0;                ///< real mesh edges crossed by the contour
  bool simple = false;           ///< a closed contour (see doc/constrictions.md)
  Vec3 centroid = {{0., 0., 0.}};///< mean of the crossed edges' midpoints
  double mean_scalar = 0.;       ///< mean of `Sweep_request::contour_scalar` over the contour
};

/// \ingroup PkgReebSkeletonSweep
/// A node of a `Region_graph`: one connected region of the surface.
struct Region_node
{
  std::vector<Index> vertices;   ///< owned vertices, in sweep order
  Node_kind kind = Node_kind::branch;
  bool born_at_seed = false;     ///< starts at a seed of the sweep (kind stays `root` / `terminal`)
  double f_min = std::numeric_limits<double>::infinity();  ///< range of the swept function
  double f_max = -std::numeric_limits<double>::infinity(); ///< over `vertices`
  Vec3 sum = {{0., 0., 0.}};     ///< sum of the owned vertices' points
  Vec3 entry = {{0., 0., 0.}};   ///< centroid of its first contour (where the arc from its parent ends)
  Index component = 0;           ///< connected component of the mesh

  /// The mean of its vertices; a node without vertices (the ring left
  /// around a hole) is placed at its first contour's centroid.
  Vec3 barycentre() const
  {
    if(vertices.empty()) return entry;
    const double n = double(vertices.size());
    return {{sum[0] / n, sum[1] / n, sum[2] / n}};
  }
};

/// \ingroup PkgReebSkeletonSweep
/// The graph of the regions of a sweep, on vertex indices.
struct Region_graph
{
  std::vector<Region_node> nodes;
  std::vector<std::pair<Index, Index> > arcs; ///< (earlier node, later node)
  std::vector<Index> owner;                   ///< per vertex: its node
  std::vector<Index> order;                   ///< the vertices in sweep order
  std::vector<Contour_record> contours;       ///< per sweep step, in sweep order (when recorded)
  /// Optional drawing, for builders whose nodes are not placed at the
  /// barycentre of their vertices or whose arcs run through more than one
  /// contour (the ring expansion).  Used only while their sizes match `nodes`
  /// and `arcs`, so a stage that rebuilds the graph drops them.
  std::vector<Vec3> node_points;
  std::vector<std::vector<Vec3> > arc_polylines;
};

/// \ingroup PkgReebSkeletonSweep
/// Each vertex's position in `g.order`: the rank by which the stages after
/// the sweep (face map, connected parts, merge, constrictions) break ties.
/// \pre `g.order` is a permutation of the vertices (the composed chain
/// checks a builder's answer, and completes an empty order, before any stage
/// reads it).
inline std::vector<Index> sweep_ranks(const Region_graph& g)
{
  std::vector<Index> rank(g.order.size());
  for(std::size_t i = 0; i < g.order.size(); ++i) rank[std::size_t(g.order[i])] = Index(i);
  return rank;
}

/// \ingroup PkgReebSkeletonSweep
/// What a refinement asks of the sweep, and the sweep's progress report.
struct Sweep_request
{
  /// Per-vertex scalar averaged over every recorded contour
  /// (`Contour_record::mean_scalar`); empty: none.
  std::vector<double> contour_scalar;
  /// Record one `Contour_record` per sweep step.
  bool record_contours = false;
  /// Called with the fraction of the sweep done.
  std::function<void(double)> progress;

  const std::vector<double>* scalar() const { return contour_scalar.empty() ? nullptr : &contour_scalar; }
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SWEEP_REGION_GRAPH_H
