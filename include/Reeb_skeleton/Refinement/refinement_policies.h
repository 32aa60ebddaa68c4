// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Models of `RefinementPolicy`: the last stage of a composed method, which
// tells the sweep what to record and then changes the region graph
// (doc/concepts.md):
//
//   template <class TriangleMesh>
//   Sweep_request request(const Indexed_mesh<TriangleMesh>&) const;
//   template <class TriangleMesh, class Result>
//   void operator()(const Indexed_mesh<TriangleMesh>&, const Mapping&, Region_graph&, Result&) const;

#ifndef REEB_SKELETON_REFINEMENT_REFINEMENT_POLICIES_H
#define REEB_SKELETON_REFINEMENT_REFINEMENT_POLICIES_H

#include <Reeb_skeleton/Curvature/Gaussian_curvature.h>
#include <Reeb_skeleton/Indexed_mesh.h>
#include <Reeb_skeleton/Mapping/Mapping.h>
#include <Reeb_skeleton/Refinement/Constriction_options.h>
#include <Reeb_skeleton/Refinement/internal/Constriction_refinement.h>
#include <Reeb_skeleton/Sweep/Region_graph.h>
#include <Reeb_skeleton/exceptions.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonRefinement
/// Model of `RefinementPolicy` that records nothing and changes nothing: the
/// graph builder's regions are the result.
struct No_refinement
{
  template <class TriangleMesh>
  Sweep_request request(const Indexed_mesh<TriangleMesh>&) const { return Sweep_request(); }

  template <class TriangleMesh, class Result>
  void operator()(const Indexed_mesh<TriangleMesh>&, const Mapping&, Region_graph&, Result&) const {}
};

/// \ingroup PkgReebSkeletonRefinement
/// Model of `RefinementPolicy`: Tierny et al.'s constriction approximation
/// (section 7).  The sweep records its closed contours with the mean
/// curvature along each; per node, the concavity curve O = min(mean K, 0) is
/// low-pass filtered, and the node is subdivided at the contours of its
/// strong minima (`Constriction_options`, doc/constrictions.md).  The
/// constrictions and concavity curves go to the result (`Skeleton_result`).
///
/// \tparam CurvaturePolicy a `VertexCurvaturePolicy` bound to the mesh whose
/// values are a Gaussian curvature (1 / length^2: the depth test multiplies
/// them by squared contour radii), kept by reference; `void` (default):
/// the Gaussian curvature of `Gaussian_curvature`, from the arrays of the
/// method's `Indexed_mesh`.
template <class CurvaturePolicy = void>
class Constriction_refinement
{
  typedef std::conditional_t<std::is_void<CurvaturePolicy>::value, int, CurvaturePolicy> Policy_type;

public:
  explicit Constriction_refinement(const Constriction_options& options = Constriction_options())
    : options_(options), policy_(nullptr)
  {
    static_assert(std::is_void<CurvaturePolicy>::value, "give the curvature policy");
    check(options);
  }

  Constriction_refinement(const Policy_type& curvature, const Constriction_options& options = Constriction_options())
    : options_(options), policy_(&curvature)
  {
    static_assert(!std::is_void<CurvaturePolicy>::value, "Constriction_refinement<void> takes no curvature policy");
    check(options);
  }

  const Constriction_options& options() const { return options_; }

  template <class TriangleMesh>
  Sweep_request request(const Indexed_mesh<TriangleMesh>& mesh) const
  {
    Sweep_request r;
    r.record_contours = true;
    // The analysis runs in the arrays' normalised unit (Mesh_arrays::scale),
    // where curvatures stay finite at any input scale.
    const std::size_t passes = options_.curvature_smoothing;
    if constexpr(std::is_void<CurvaturePolicy>::value) {
      // The Gaussian curvature (`Gaussian_curvature`'s defects and mixed
      // areas) from the mesh's own arrays, built from the same vertex point
      // map; only the two arrays the ratio needs (on 1M faces every array
      // of the vertices' size touched for the first time costs).
      internal::Defects_and_areas g = internal::angle_defects_and_areas(mesh.arrays());
      // Without smoothing, K itself; else smooth the angle defects and the
      // mixed areas with the same operator and divide: the ratio of two
      // local integrals, so that by Gauss-Bonnet the noise cancels (a mean of
      // the density K itself is biased: its noise is skewed towards the
      // peaks).  The defects are unitless and the areas those of the
      // normalised arrays.
      internal::smooth_over_rings(mesh.arrays(), g.defect, passes);
      internal::smooth_over_rings(mesh.arrays(), g.mixed_area, passes);
      r.contour_scalar.resize(g.defect.size());
      for(std::size_t v = 0; v < g.defect.size(); ++v)
        r.contour_scalar[v] = g.mixed_area[v] > 0. ? g.defect[v] / g.mixed_area[v] : 0.;
    } else {
      r.contour_scalar = internal::checked_curvature(mesh, *policy_);
      const double s2 = mesh.arrays().scale * mesh.arrays().scale;
      for(double& k : r.contour_scalar) k /= s2;
      if(passes > 0)
        internal::smooth_over_rings(mesh.arrays(), r.contour_scalar, passes, internal::barycentric_areas(mesh.arrays()));
    }
    return r;
  }

  template <class TriangleMesh, class Result>
  void operator()(const Indexed_mesh<TriangleMesh>& mesh, const Mapping& m, Region_graph& g, Result& r) const
  {
    std::vector<internal::Index_concavity_curve> curves;
    const std::vector<internal::Index_constriction> cs =
      internal::refine_at_constrictions(mesh.arrays(), m.function, g, options_, curves);
    typedef typename Result::Graph::vertex_property_type Node;
    typedef decltype(Node().point) Point;
    const double s2 = mesh.arrays().scale * mesh.arrays().scale;
    for(const internal::Index_constriction& k : cs) {
      const Contour_record& rec = g.contours[k.record];
      typename decltype(r.constrictions)::value_type c;
      c.reeb_node = std::size_t(k.node);
      c.node_before = std::size_t(k.before), c.node_after = std::size_t(k.after);
      c.vertex = mesh.vertex(rec.vertex);
      const double unit = 1. / mesh.arrays().scale; // the records are normalised (Mesh_arrays::scale)
      c.centroid = Point(rec.centroid[0] * unit, rec.centroid[1] * unit, rec.centroid[2] * unit);
      c.value = m.function[rec.vertex];
      c.concavity = k.filtered * s2; // back to 1 / length^2 of the input
      for(Index v : k.loop) c.loop.push_back(mesh.vertex(v));
      r.constrictions.push_back(std::move(c));
    }
    for(const internal::Index_concavity_curve& c : curves) {
      if(c.records.empty()) continue;
      typename decltype(r.concavity_curves)::value_type out;
      out.reeb_node = std::size_t(c.node);
      for(std::size_t i : c.records) {
        out.vertices.push_back(mesh.vertex(g.contours[i].vertex));
        out.value.push_back(m.function[g.contours[i].vertex]);
      }
      for(double x : c.raw) out.raw.push_back(x * s2);
      for(double x : c.filtered) out.filtered.push_back(x * s2);
      r.concavity_curves.push_back(std::move(out));
    }
  }

private:
  static void check(const Constriction_options& o) { internal::check_constriction_options(o); }

  Constriction_options options_;
  const Policy_type* policy_;
};

/// \ingroup PkgReebSkeletonRefinement
/// Model of `RefinementPolicy`: `refinement` when `enabled`, else none; a
/// refinement switched at run time with one instantiation of the chain
/// instead of two (what `refine_constrictions(bool)` selects).
template <class Refinement>
struct Optional_refinement
{
  Refinement refinement;
  bool enabled;

  template <class TriangleMesh>
  Sweep_request request(const Indexed_mesh<TriangleMesh>& mesh) const
  {
    return enabled ? refinement.request(mesh) : Sweep_request();
  }

  template <class TriangleMesh, class Result>
  void operator()(const Indexed_mesh<TriangleMesh>& mesh, const Mapping& m, Region_graph& g, Result& r) const
  {
    if(enabled) refinement(mesh, m, g, r);
  }
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_REFINEMENT_REFINEMENT_POLICIES_H
