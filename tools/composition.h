// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Policies chosen by name at run time, for the command-line program and the
// variant benchmark: every combination goes through a method's
// `compose_skeleton` chain, nothing is copied.  The distance policy is
// type-erased so that the 2 feature-point x 4 distance x 2 graph policies
// instantiate the chain 4 times per method and mesh type, not 16.

#ifndef REEB_SKELETON_TOOLS_COMPOSITION_H
#define REEB_SKELETON_TOOLS_COMPOSITION_H

#include <Reeb_skeleton/Distance/Diffusion_distance.h>
#include <Reeb_skeleton/Distance/Edge_dijkstra_distance.h>
#include <Reeb_skeleton/Distance/Exact_geodesic_distance.h>
#include <Reeb_skeleton/Distance/Feature_sensitive_distance.h>
#include <Reeb_skeleton/Distance/Heat_method_distance.h>
#include <Reeb_skeleton/Distance/Ring_distance.h>
#include <Reeb_skeleton/affine_invariant_skeleton.h>
#include <Reeb_skeleton/enhanced_topological_skeleton.h>
#include <Reeb_skeleton/Refinement/refinement_policies.h>
#include <Reeb_skeleton/Sweep/Interval_graph.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace reeb_skeleton_cli {

namespace RS = Reeb_skeleton;

/// Model of `VertexDistancePolicy` that forwards to any other one, chosen at
/// run time (it keeps a copy of the policy; copies of policies share their
/// per-mesh data).
class Any_distance
{
public:
  template <class Policy>
  explicit Any_distance(Policy policy)
  {
    auto p = std::make_shared<const Policy>(std::move(policy));
    query_ = [p](const std::vector<RS::Index>& s, std::vector<double>& d, double radius) { (*p)(s, d, radius); };
  }

  void operator()(const std::vector<RS::Index>& sources, std::vector<double>& d,
                  double radius = std::numeric_limits<double>::infinity()) const
  {
    query_(sources, d, radius);
  }

private:
  std::function<void(const std::vector<RS::Index>&, std::vector<double>&, double)> query_;
};

/// The distance policy named `name` (dijkstra, heat, exact, ring, fs) on
/// `tm`; `fs_weight` is the w of the feature-sensitive distance, `eigenpairs`
/// the k of the diffusion distance.
template <class TriangleMesh>
Any_distance make_distance(const std::string& name, const TriangleMesh& tm, double fs_weight = 0.05,
                           std::size_t eigenpairs = 100)
{
  if(name == "diffusion")
    return Any_distance(RS::Diffusion_distance<TriangleMesh>(tm, RS::parameters::number_of_eigenpairs(eigenpairs)));
  if(name == "fs")
    return Any_distance(RS::Feature_sensitive_distance<TriangleMesh>(tm, RS::parameters::fs_weight(fs_weight)));
  if(name == "dijkstra") return Any_distance(RS::Edge_dijkstra_distance<TriangleMesh>(tm));
  if(name == "heat") return Any_distance(RS::Heat_method_distance<TriangleMesh>(tm));
  if(name == "exact") return Any_distance(RS::Exact_geodesic_distance<TriangleMesh>(tm));
  if(name == "ring") return Any_distance(RS::Ring_distance<TriangleMesh>(tm));
  throw std::invalid_argument("unknown distance policy '" + name + "'");
}

/// A composition: a method (its defaults) and the policies that override them
/// (empty: the method's).
struct Composition
{
  std::string method = "tierny";    ///< tierny | mortara
  std::string features, distance, graph; ///< crossed|tailor, dijkstra|heat|exact|ring|fs|diffusion, contours|rings|intervals
  double fs_weight = 0.05;          ///< w of the fs distance
  int refine = -1;                  ///< -1: the method's default
  double epsilon = 0.05;            ///< crossed extrema
  std::vector<double> radii;        ///< Tailor, relative (empty: default)
  std::optional<double> threshold;  ///< Tailor (none: default)
  std::size_t cutoff = 10;
  RS::Extrema_rule extrema = RS::Extrema_rule::persistent;               ///< crossed extrema
  RS::Extrema_crossing crossing = RS::Extrema_crossing::epsilon_ball_cap_or_sum; ///< crossed extrema
  RS::Constriction_rule constrictions = RS::Constriction_rule::narrowing; ///< refinement
  RS::Feature_region_rule regions = RS::Feature_region_rule::scale_discs; ///< Tailor
  std::optional<RS::Tailor_measure> measure; ///< Tailor (none: the region rule's)
  bool connected_parts = true;
  bool merge_parts = true;                              ///< merge_parts.h
  bool junction_boundaries = false;                     ///< junction_boundaries.h
  double minimum_part_area = 0.05;
  RS::Merge_rule merge_rule = RS::Merge_rule::branches;

  std::string default_features() const { return method == "mortara" ? "tailor" : "crossed"; }
  std::string default_distance() const
  {
    return method == "mortara" ? "ring" : method == "kinematic" ? "diffusion" : "dijkstra";
  }
  std::string default_graph() const
  {
    return method == "mortara" ? "rings" : method == "kinematic" ? "intervals" : "contours";
  }
  bool default_refine() const { return method != "mortara"; }

  /// The policies in effect.
  Composition resolved() const
  {
    Composition c = *this;
    if(c.features.empty()) c.features = default_features();
    if(c.distance.empty()) c.distance = default_distance();
    if(c.graph.empty()) c.graph = default_graph();
    if(c.refine == -1) c.refine = default_refine() ? 1 : 0;
    return c;
  }
};

/// Runs the composition `c` on `tm` with the distance `dist` (from
/// `make_distance(c.distance)`), through the method's function; `np` adds
/// named parameters (progress, ...).
template <class TriangleMesh, class NamedParameters>
RS::Skeleton_result<TriangleMesh> run_composition(const TriangleMesh& tm, const Composition& c,
                                                  const Any_distance& dist,
                                                  const NamedParameters& np)
{
  const Composition r = c.resolved();
  auto with_features = [&](auto&& k) {
    if(r.features == "tailor") return k(RS::Curvature_region_features<>(r.radii, r.threshold, r.regions, r.measure));
    if(r.features == "crossed") return k(RS::Crossed_extrema_features(r.epsilon, 8, r.extrema, -1., r.crossing));
    throw std::invalid_argument("unknown feature-point policy '" + r.features + "'");
  };
  return with_features([&](const auto& features) {
    auto with_graph = [&](auto&& k) {
      if(r.graph == "rings") return k(RS::Ring_expansion_graph());
      if(r.graph == "contours") return k(RS::Contour_graph());
      if(r.graph == "intervals") return k(RS::Interval_graph());
      throw std::invalid_argument("unknown graph builder '" + r.graph + "'");
    };
    return with_graph([&](const auto& graph) {
      RS::Constriction_options options;
      options.cutoff = r.cutoff;
      options.rule = r.constrictions;
      const RS::Optional_refinement<RS::Constriction_refinement<> > refinement{
        RS::Constriction_refinement<>(options), r.refine == 1};
      const auto p = np.feature_point_policy(features)
                       .graph_builder(graph)
                       .distance_policy(std::cref(dist))
                       .refinement_policy(refinement)
                       .connected_parts(r.connected_parts)
                       .junction_boundaries(r.junction_boundaries);
      auto run = [&](const auto& q) {
        if(r.method == "mortara") return RS::affine_invariant_skeleton(tm, q);
        return RS::enhanced_topological_skeleton(tm, q);
      };
      // The merge's options are an error when it is off (one source per setting).
      if(!r.merge_parts) return run(p.merge_parts(false));
      return run(p.minimum_part_area(r.minimum_part_area).merge_rule(r.merge_rule));
    });
  });
}

} // namespace reeb_skeleton_cli

#endif // REEB_SKELETON_TOOLS_COMPOSITION_H
