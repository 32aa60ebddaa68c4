// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature classification of Lai, Zhou, Hu, Wallner and Pottmann, "Robust
// feature classification and editing", TVCG 2007 (SPEC section 4): integral
// invariants of fs geodesic disks -> feature faces (filter, morphology,
// hysteresis) -> regions (edge-connected components) -> boundary, skeleton
// and class (ridge, valley, prong, bridge, tunnel).

#ifndef REEB_SKELETON_CLASSIFY_FEATURES_H
#define REEB_SKELETON_CLASSIFY_FEATURES_H

#include <Reeb_skeleton/Curvature/Integral_invariants.h>
#include <Reeb_skeleton/Features/internal/classify_regions.h>
#include <Reeb_skeleton/Features/internal/face_table.h>
#include <Reeb_skeleton/check_input.h>
#include <Reeb_skeleton/internal/Stage_timer.h>
#include <Reeb_skeleton/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonFeatures
/// One classified feature region.
template <class TriangleMesh, class Point>
struct Feature_region
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;

  std::size_t id = 0;
  Feature_kind kind = Feature_kind::unknown;
  std::vector<face_descriptor> faces;
  double area = 0.;                                   ///< A
  double boundary_length = 0.;                        ///< l_b, over all loops
  double skeleton_length = 0.;                        ///< l_s
  double convexity = 0.;                              ///< area-weighted mean curvature H (1 / unit length)
  std::vector<std::vector<vertex_descriptor> > boundary_loops; ///< closed vertex cycles, region on the left
  std::vector<std::vector<Point> > skeleton;          ///< polylines (chains between ends and junctions)
  std::vector<std::vector<vertex_descriptor> > skeleton_vertices; ///< the same chains as mesh vertices
  std::optional<vertex_descriptor> top;               ///< prongs: the top point
};

/// \ingroup PkgReebSkeletonFeatures
/// The result of `classify_features()`.
template <class TriangleMesh, class Point>
struct Feature_classification
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef Feature_region<TriangleMesh, Point> Region;

  std::vector<Region> regions;                 ///< ordered by kind of detection, ids are their positions
  /// Region id of every face by the mesh's face index map
  /// (`CGAL::get_initialized_face_index_map`), -1 for none.
  std::vector<int> face_region;
  /// Per vertex (by vertex index): the feature response min over radii of `d_min / r`.
  std::vector<double> response;
  double unit_length = 1.;                     ///< the unit the relative parameters refer to
  std::vector<double> radii;                   ///< the fs radii of the invariants (input units)
  std::vector<std::pair<std::string, double> > timings; ///< seconds per stage

  std::size_t count(Feature_kind k) const
  {
    std::size_t n = 0;
    for(const Region& r : regions) n += r.kind == k;
    return n;
  }
};

/// \ingroup PkgReebSkeletonFeatures
/// Classifies the features of `tm` (SPEC 4): ridges, valleys, prongs,
/// bridges and tunnels, each with its faces, boundary loops and skeleton.
///
/// Stages: integral invariants (`Integral_invariants`: fs disks at
/// `invariant_radii`); filter R1 with hysteresis (by `response_rule`: with
/// `crease_reach`, the default, `d_min / r` below `crease_ratio` at the
/// smallest radius seeds a region and below `weak_ratio` extends it within
/// reach of a seed, so that blends are not taken for creases; with
/// `any_radius`, below `strong_ratio` / `weak_ratio` at some radius; faces with
/// two positive vertices; closing by `closing_rings`; components smaller
/// than `min_region_area` removed and holes as small filled); multi-scale
/// prongs; per region: skeleton by ordered thinning and pruning, then the
/// class: prong (one loop, `prong_area_factor < 2 pi A / l_b^2 < prong_max_area_factor`,
/// less than `prong_max_share` of its component, a top with
/// R1 and R3 `f_com > round_compactness / 4 pi`), bridge/tunnel (two loops
/// of a tube), else split by the sign of the integral mean curvature into
/// ridges (convex) and valleys (concave).
///
/// Named parameters: `fs_weight`, `normal_scale`, `invariant_radii`,
/// `reference_length`, `number_of_threads` (as for `Integral_invariants`);
/// `feature_options` (a `Feature_classification_options`, the thresholds
/// above); `vertex_point_map`.  Preconditions as the package's other methods
/// (`check_input`), `Bad_input` otherwise.  Deterministic; the kind of every
/// face is invariant under re-ordering of the vertices and faces (ties are
/// broken by the geometry, not by the numbering), and under rigid motion and
/// uniform scale up to rounding.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
auto classify_features(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type::Point_3 Point;
  typedef Feature_classification<TriangleMesh, Point> Result;
  typedef Mesh_arrays::index index;

  check_input(tm, np);
  const Feature_classification_options options =
    choose_parameter(get_parameter(np, internal_np::feature_options), Feature_classification_options());
  internal::check_classification_options(options);

  Result result;
  internal::Stage_timer timer(result.timings,
                              choose_parameter(get_parameter(np, internal_np::progress), Progress_callback()));
  const Integral_invariants<TriangleMesh> invariants(tm, np);
  timer.done("integral invariants");
  const Mesh_arrays& a = invariants.arrays();
  const internal::Triangle_arrays& t = invariants.triangles();
  result.unit_length = invariants.embedding().unit / a.scale;
  result.radii = invariants.radii();
  const internal::Feature_classifier classifier(a, t, invariants.samples(), invariants.relative_radii(),
                                                invariants.embedding(), options);
  const internal::Index_classification c = classifier.run();
  timer.done("regions and classification");

  auto vim = CGAL::get_initialized_vertex_index_map(tm);
  auto fim = CGAL::get_initialized_face_index_map(tm);
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> vertex(num_vertices(tm));
  for(auto v : vertices(tm)) vertex[get(vim, v)] = v;
  const auto table = internal::face_table(tm, vim, t);
  result.face_region.assign(num_faces(tm), -1);
  for(std::size_t f = 0; f < table.size(); ++f) result.face_region[get(fim, table[f])] = int(c.face_region[f]);
  result.response = c.response;
  // The classifier measured in the arrays' normalised unit: back to the input's.
  const double s = 1. / a.scale;
  auto point = [&](index v) { return Point(a.point[v][0] * s, a.point[v][1] * s, a.point[v][2] * s); };
  for(std::size_t i = 0; i < c.regions.size(); ++i) {
    const internal::Index_feature_region& r = c.regions[i];
    typename Result::Region out;
    out.id = i;
    out.kind = r.kind;
    for(index f : r.shape.faces) out.faces.push_back(table[f]);
    out.area = r.shape.area * s * s;
    out.boundary_length = r.shape.boundary_length * s;
    out.skeleton_length = r.shape.skeleton_length * s;
    out.convexity = r.convexity; // relative to the unit length: no unit
    for(const auto& l : r.shape.loops) {
      out.boundary_loops.emplace_back();
      for(index v : l) out.boundary_loops.back().push_back(vertex[v]);
    }
    for(const auto& p : r.shape.skeleton_paths) {
      out.skeleton.emplace_back();
      out.skeleton_vertices.emplace_back();
      for(index v : p) out.skeleton.back().push_back(point(v)), out.skeleton_vertices.back().push_back(vertex[v]);
    }
    if(r.top >= 0) out.top = vertex[r.top];
    result.regions.push_back(std::move(out));
  }
  return result;
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_CLASSIFY_FEATURES_H
