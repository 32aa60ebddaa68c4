// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The boundary refinement of the kinematic Reeb graph (SPEC 3.6) as a
// model of `RefinementPolicy`.

#ifndef REEB_SKELETON_REFINEMENT_CONCAVE_BOUNDARY_REFINEMENT_H
#define REEB_SKELETON_REFINEMENT_CONCAVE_BOUNDARY_REFINEMENT_H

#include <Reeb_skeleton/Indexed_mesh.h>
#include <Reeb_skeleton/Mapping/Mapping.h>
#include <Reeb_skeleton/Refinement/Concave_boundary_options.h>
#include <Reeb_skeleton/Refinement/internal/Concave_boundaries.h>
#include <Reeb_skeleton/Sweep/Region_graph.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/internal/Triangle_arrays.h>
#include <Reeb_skeleton/internal/Vertex_jet_fitting.h>

#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonRefinement
/// Model of `RefinementPolicy`: every boundary between two adjacent regions
/// moves to the level mu' near it whose level curve passes through the
/// deepest concavity, i.e. minimises the Gaussian-smoothed minimum principal
/// curvature along the curve (paper 002, eq. 5; SPEC 3.6).  Candidate levels
/// lie within `window` of each region's function extent; a level counts only
/// while the band the boundary sweeps is a collar of it (it touches no third
/// region, the new boundary has as many curves, the region it shrinks stays
/// connected), so the graph does not change: only which vertices its two
/// nodes own.  Asks nothing of the sweep.
///
/// \tparam CurvaturePolicy a `VertexCurvaturePolicy` bound to the mesh giving
/// K_min, kept by reference; `void` (default): jet fitting as
/// `Principal_curvatures` does, at the vertices the candidate curves cross
/// only (the same values there).
template <class CurvaturePolicy = void>
class Concave_boundary_refinement
{
  typedef std::conditional_t<std::is_void<CurvaturePolicy>::value, int, CurvaturePolicy> Policy_type;

public:
  explicit Concave_boundary_refinement(const Concave_boundary_options& options = Concave_boundary_options())
    : options_(options), policy_(nullptr)
  {
    static_assert(std::is_void<CurvaturePolicy>::value, "give the curvature policy");
    check(options);
  }

  Concave_boundary_refinement(const Policy_type& kmin, const Concave_boundary_options& options = Concave_boundary_options())
    : options_(options), policy_(&kmin)
  {
    static_assert(!std::is_void<CurvaturePolicy>::value, "Concave_boundary_refinement<void> takes no curvature policy");
    check(options);
  }

  const Concave_boundary_options& options() const { return options_; }

  template <class TriangleMesh>
  Sweep_request request(const Indexed_mesh<TriangleMesh>&) const { return Sweep_request(); }

  template <class TriangleMesh, class Result>
  void operator()(const Indexed_mesh<TriangleMesh>& mesh, const Mapping& m, Region_graph& g, Result&) const
  {
    if constexpr(std::is_void<CurvaturePolicy>::value)
      refine(mesh.arrays(), m.function, g);
    else
      refine(mesh.arrays(), m.function, internal::checked_curvature(mesh, *policy_), g);
  }

  /// The same on arrays, with K_min given; returns what each boundary did.
  /// `kmin(v)` is asked for only at the ends of the edges the candidate
  /// curves cross, so it may compute K_min on demand.
  /// `forced(lower, upper, step)`, `cost(lower, upper, band, up)`: see
  /// `internal::Concave_boundaries::run()`.
  std::vector<internal::Boundary_move>
  refine(const Mesh_arrays& a, const std::vector<double>& f, std::function<double(Index)> kmin, Region_graph& g,
         std::function<bool(Index, Index, int&)> forced = {},
         std::function<long(Index, Index, const std::vector<Index>&, bool)> cost = {}) const
  {
    internal::Concave_boundaries boundaries(a, f, std::move(kmin), options_);
    return boundaries.run(g, std::move(forced), std::move(cost));
  }

  /// The same with K_min per vertex.
  std::vector<internal::Boundary_move>
  refine(const Mesh_arrays& a, const std::vector<double>& f, const std::vector<double>& kmin, Region_graph& g,
         std::function<bool(Index, Index, int&)> forced = {},
         std::function<long(Index, Index, const std::vector<Index>&, bool)> cost = {}) const
  {
    return refine(a, f, [&kmin](Index v) { return kmin[std::size_t(v)]; }, g, std::move(forced), std::move(cost));
  }

  /// The same with K_min jet-fitted as `Principal_curvatures` does (2 rings),
  /// at the vertices the candidate curves cross only: the same moves as with
  /// K_min fitted everywhere, at a small share of the cost.
  std::vector<internal::Boundary_move>
  refine(const Mesh_arrays& a, const std::vector<double>& f, Region_graph& g,
         std::function<bool(Index, Index, int&)> forced = {},
         std::function<long(Index, Index, const std::vector<Index>&, bool)> cost = {}) const
  {
    const internal::Minimum_curvature_on_demand kmin(a);
    return refine(a, f, std::cref(kmin), g, std::move(forced), std::move(cost));
  }

private:
  static void check(const Concave_boundary_options& o)
  {
    if(!(o.window >= 0. && o.window <= 1.))
      throw Bad_input(Input_problem::invalid_parameter,
                      "boundary_window must lie in [0, 1], got " + std::to_string(o.window));
    if(!(o.smoothing > 0.))
      throw Bad_input(Input_problem::invalid_parameter,
                      "boundary_smoothing must be > 0, got " + std::to_string(o.smoothing));
  }

  Concave_boundary_options options_;
  const Policy_type* policy_;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_REFINEMENT_CONCAVE_BOUNDARY_REFINEMENT_H
