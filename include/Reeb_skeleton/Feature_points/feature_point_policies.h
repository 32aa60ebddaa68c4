// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Models of `FeaturePointPolicy`: the feature-point stage of a composed
// method (named parameter `feature_point_policy`).  A model is a small
// function object; the composed methods call it with their indexed mesh and
// their distance policy (doc/concepts.md):
//
//   template <class TriangleMesh, class Distance>
//   std::vector<Index> operator()(const Indexed_mesh<TriangleMesh>&, const Distance&) const;
//
// returning feature points as vertex indices, in a deterministic order.

#ifndef REEB_SKELETON_FEATURE_POINTS_FEATURE_POINT_POLICIES_H
#define REEB_SKELETON_FEATURE_POINTS_FEATURE_POINT_POLICIES_H

#include <Reeb_skeleton/Curvature/Tailor_curvature.h>
#include <Reeb_skeleton/Feature_points/crossed_extrema_feature_points.h>
#include <Reeb_skeleton/Feature_points/curvature_feature_points.h>

#include <boost/property_map/property_map.hpp>

#include <optional>
#include <type_traits>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonFeaturePoints
/// Tierny et al.'s crossed extrema of the distances from the two ends of the
/// geodesic diameter (`crossed_extrema_feature_points()`), measured with the
/// method's distance policy.  `rule` chooses the extrema the rule starts
/// from: `Extrema_rule::persistent` (default) keeps those of topological
/// persistence at least `persistence` (a fraction of the largest distance;
/// negative: 0.2 `epsilon`), `Extrema_rule::literal` every 1-ring extremum as
/// in the paper; `crossing` when an extremum of each function makes a
/// candidate (`Extrema_crossing`; doc/shape_quality.md).
class Crossed_extrema_features
{
public:
  explicit Crossed_extrema_features(double epsilon = 0.05, int diameter_iterations = 8,
                                    Extrema_rule rule = Extrema_rule::persistent, double persistence = -1.,
                                    Extrema_crossing crossing = Extrema_crossing::epsilon_ball_cap_or_sum)
    : epsilon_(epsilon), iterations_(diameter_iterations), rule_(rule), persistence_(persistence), crossing_(crossing)
  {
    internal::check_epsilon(epsilon);
    internal::check_diameter_iterations(diameter_iterations);
    internal::check_persistence(persistence);
  }

  template <class TriangleMesh, class Distance>
  std::vector<Index> operator()(const Indexed_mesh<TriangleMesh>& mesh, const Distance& distance) const
  {
    return internal::crossed_extrema_on_indices(mesh.arrays(), mesh.components(), mesh.number_of_components(),
                                                distance, epsilon_, iterations_, rule_, persistence_, crossing_)
      .points;
  }

  double epsilon() const { return epsilon_; }
  int diameter_iterations() const { return iterations_; }
  Extrema_rule extrema_rule() const { return rule_; }
  Extrema_crossing extrema_crossing() const { return crossing_; }
  /// The persistence threshold in effect.
  double extrema_persistence() const
  {
    return persistence_ < 0. ? internal::default_persistence_factor * epsilon_ : persistence_;
  }

private:
  double epsilon_;
  int iterations_;
  Extrema_rule rule_;
  double persistence_;
  Extrema_crossing crossing_;
};

/// \ingroup PkgReebSkeletonFeaturePoints
/// How `Curvature_region_features` with Tailor's curvature forms its regions
/// (named parameter `feature_region_rule`, program option `--region-rule`).
enum class Feature_region_rule {
  /// Connected components of the vertices whose largest Tailor angle over
  /// the radii exceeds the threshold (Mortara and Patane as written, SPEC
  /// 2.2), default radii `Tailor_curvature::default_radii()`.
  components,
  /// Per radius, the high-curvature components that are topological discs
  /// (caps), united over the radii (`internal::scale_disc_regions`), default
  /// radii `Curvature_region_features<>::default_disc_radii()` (default).
  scale_discs
};

/// \ingroup PkgReebSkeletonFeaturePoints
/// Mortara and Patane's high-curvature regions (`curvature_feature_points()`):
/// one representative per connected region of high curvature.  With
/// `CurvaturePolicy = void` the curvature is Tailor's, built on the method's
/// mesh, and the regions follow `Feature_region_rule`; otherwise the
/// regions are the components of the given `VertexCurvaturePolicy` (bound to
/// the same mesh) above a threshold.  The method's distance policy is not
/// used.
template <class CurvaturePolicy = void>
class Curvature_region_features
{
  // With `void` the policy constructor takes a placeholder type: a
  // `const void&` parameter would make the class impossible to instantiate.
  typedef std::conditional_t<std::is_void<CurvaturePolicy>::value, int, CurvaturePolicy> Policy_type;
  typedef const Policy_type* Policy_pointer;

public:
  /// Radii of the `scale_discs` rule, relative to the reference length of
  /// `Tailor_curvature`: {0.06, 0.12, 0.18}.  The two smaller are about the
  /// thickness of the limbs of articulated shapes; the largest sees the
  /// blunt ends (a head, an octopus' mantle, a forearm) as caps, and the
  /// two ends of a long body too (doc/shape_quality.md, chosen on the
  /// tuning split).
  static std::vector<double> default_disc_radii() { return {0.06, 0.12, 0.18}; }

  /// Tailor curvature at `relative_radii` (fractions of the mesh's reference
  /// length; empty: the rule's default), regions above `threshold` (default
  /// `Tailor_curvature::default_threshold()`, 0.75 pi), formed by `rule`,
  /// the angles read by `measure` (default: `Tailor_measure::centroid` with
  /// `scale_discs`, which noise does not pull towards flat, and the paper's
  /// `length` with `components`; doc/shape_quality.md).
  explicit Curvature_region_features(std::vector<double> relative_radii = {},
                                     std::optional<double> threshold = std::nullopt,
                                     Feature_region_rule rule = Feature_region_rule::scale_discs,
                                     std::optional<Tailor_measure> measure = std::nullopt)
    : radii_(std::move(relative_radii)), threshold_(threshold), rule_(rule), policy_(nullptr),
      measure_(measure ? *measure
                       : rule == Feature_region_rule::scale_discs ? Tailor_measure::centroid : Tailor_measure::length)
  {
    static_assert(std::is_void<CurvaturePolicy>::value, "give the curvature policy and a threshold");
  }

  /// Regions where `policy` (kept by reference) exceeds `threshold`.
  Curvature_region_features(const Policy_type& policy, double threshold)
    : threshold_(threshold), rule_(Feature_region_rule::components), policy_(&policy)
  {
    static_assert(!std::is_void<CurvaturePolicy>::value, "give a radius set and a threshold");
  }

  Feature_region_rule rule() const { return rule_; }
  /// How the Tailor angles are read (with `CurvaturePolicy = void`).
  Tailor_measure measure() const { return measure_; }

  template <class TriangleMesh, class Distance>
  std::vector<Index> operator()(const Indexed_mesh<TriangleMesh>& mesh, const Distance&) const
  {
    std::vector<double> k;
    double threshold;
    if constexpr(std::is_void<CurvaturePolicy>::value) {
      typedef Tailor_curvature<TriangleMesh> Tailor;
      threshold = threshold_ ? *threshold_ : Tailor::default_threshold();
      if(rule_ == Feature_region_rule::scale_discs) {
        const Tailor tailor(mesh.mesh(), mesh.shared_arrays(), radii_.empty() ? default_disc_radii() : radii_, -1.,
                            1, Tailor::default_sampling(), measure_);
        std::vector<std::vector<double> > theta;
        tailor.angles(theta);
        // The regions are measured on the normalised arrays: radii in their unit
        // (times the power of two Mesh_arrays::scale, exactly).
        std::vector<double> radii = tailor.radii();
        for(double& r : radii) r *= mesh.arrays().scale;
        const std::vector<char> high =
          internal::scale_disc_regions(mesh.arrays(), tailor.triangles(), theta, radii, threshold);
        k.assign(high.begin(), high.end());
        return internal::curvature_regions(mesh.arrays(), k, 0.5).representative;
      }
      const Tailor tailor(mesh.mesh(), mesh.shared_arrays(), radii_.empty() ? Tailor::default_radii() : radii_,
                          -1., 1, Tailor::default_sampling(), measure_);
      k = internal::checked_curvature(mesh, tailor);
    } else {
      k = internal::checked_curvature(mesh, *policy_);
      threshold = *threshold_;
    }
    return internal::curvature_regions(mesh.arrays(), k, threshold).representative;
  }

private:
  std::vector<double> radii_;
  std::optional<double> threshold_;
  Feature_region_rule rule_;
  Policy_pointer policy_;
  Tailor_measure measure_ = Tailor_measure::length;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_FEATURE_POINTS_FEATURE_POINT_POLICIES_H
