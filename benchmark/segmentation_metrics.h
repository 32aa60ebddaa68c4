// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The four measures of the Princeton segmentation benchmark (Chen,
// Golovinskiy, Funkhouser, "A Benchmark for 3D Mesh Segmentation",
// SIGGRAPH 2009): Cut Discrepancy, Hamming distance, Rand index error and the
// consistency errors GCE / LCE.  Each compares a segmentation S1 to a
// reference S2; both are one integer label per face, by face index.

#ifndef REEB_SKELETON_BENCHMARK_SEGMENTATION_METRICS_H
#define REEB_SKELETON_BENCHMARK_SEGMENTATION_METRICS_H

#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/internal/Graph_distances.h>
#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <queue>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonSegmentation
/// Directional Hamming distances of S1 to the reference S2, as fractions of
/// the surface area (each in [0, 1]).
struct Hamming_distance
{
  /// `Rm = D_H(S1 => S2) / A`: for every reference segment, the area outside
  /// its best-matching segment of S1.  High when S1 over-segments.
  double missing_rate = 0.;
  /// `Rf = D_H(S2 => S1) / A`: for every segment of S1, the area outside its
  /// best-matching reference segment.  High when S1 under-segments.
  double false_alarm_rate = 0.;
  /// `HD = (Rm + Rf) / 2`.
  double distance = 0.;
};

/// \ingroup PkgReebSkeletonSegmentation
/// Global and local consistency errors (Martin et al., ICCV 2001), area-weighted, in [0, 1].
struct Consistency_errors
{
  double global = 0.; ///< GCE
  double local = 0.;  ///< LCE
};

/// \ingroup PkgReebSkeletonSegmentation
/// All four measures of `segmentation_metrics()`.
struct Segmentation_metrics
{
  /// Cut Discrepancy, see `cut_discrepancy()`; NaN where undefined.
  double cut_discrepancy = 0.;
  Hamming_distance hamming;
  /// `1 - RI`, see `rand_index_error()`.
  double rand_index_error = 0.;
  Consistency_errors consistency;
};

namespace internal {
namespace segmentation_metrics {

/// Labels mapped to 0..k-1 (in increasing label order), by face index.
struct Compact_labels
{
  std::vector<std::size_t> id;
  std::size_t count = 0;
};

template <class FaceLabelRange>
Compact_labels compact_labels(const FaceLabelRange& labels, std::size_t number_of_faces, const char* which)
{
  using std::begin;
  using std::end;
  typedef typename std::iterator_traits<decltype(begin(labels))>::value_type Label;
  const std::size_t n = std::size_t(std::distance(begin(labels), end(labels)));
  if(n != number_of_faces)
    throw Bad_input(Input_problem::invalid_parameter,
                    std::string(which) + " has " + std::to_string(n) + " labels for " +
                      std::to_string(number_of_faces) + " faces");
  std::vector<Label> values(begin(labels), end(labels));
  std::vector<Label> distinct(values);
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  Compact_labels c;
  c.count = distinct.size();
  c.id.resize(n);
  for(std::size_t i = 0; i < n; ++i)
    c.id[i] = std::size_t(std::lower_bound(distinct.begin(), distinct.end(), values[i]) - distinct.begin());
  return c;
}

/// The non-empty cells of the area-weighted contingency table of two
/// labellings, with its margins.
struct Contingency
{
  struct Cell
  {
    std::size_t i, j;
    double area;
  };
  std::vector<Cell> cells;  // non-zero cells only
  std::vector<double> row;  // area of each segment of S1
  std::vector<double> col;  // area of each segment of S2
  double total = 0.;
};

/// O(F + k1 k2) with a dense table when `k1 k2 <= dense_limit`, else O(F)
/// expected with a hash of the occupied cells (there are at most F of them,
/// which matters when a labelling has nearly one segment per face).
inline Contingency contingency(const Compact_labels& s1, const Compact_labels& s2,
                               const std::vector<double>& face_area, std::size_t dense_limit)
{
  Contingency t;
  t.row.assign(s1.count, 0.);
  t.col.assign(s2.count, 0.);
  const std::size_t n = face_area.size();
  for(std::size_t f = 0; f < n; ++f) {
    t.row[s1.id[f]] += face_area[f];
    t.col[s2.id[f]] += face_area[f];
    t.total += face_area[f];
  }
  const bool dense = s2.count == 0 || s1.count <= dense_limit / s2.count;
  if(dense) {
    std::vector<double> table(s1.count * s2.count, 0.);
    std::vector<char> used(table.size(), 0);
    for(std::size_t f = 0; f < n; ++f) {
      const std::size_t c = s1.id[f] * s2.count + s2.id[f];
      table[c] += face_area[f];
      used[c] = 1;
    }
    for(std::size_t c = 0; c < table.size(); ++c)
      if(used[c]) t.cells.push_back({c / s2.count, c % s2.count, table[c]});
  } else {
    std::unordered_map<std::uint64_t, std::size_t> where;
    where.reserve(2 * (s1.count + s2.count));
    for(std::size_t f = 0; f < n; ++f) {
      const std::uint64_t key = std::uint64_t(s1.id[f]) * std::uint64_t(s2.count) + s2.id[f];
      auto it = where.emplace(key, t.cells.size());
      if(it.second) t.cells.push_back({s1.id[f], s2.id[f], 0.});
      t.cells[it.first->second].area += face_area[f];
    }
    // Same order as the dense path, so that sums are bitwise identical.
    std::sort(t.cells.begin(), t.cells.end(),
              [](const Contingency::Cell& a, const Contingency::Cell& b) {
                return a.i != b.i ? a.i < b.i : a.j < b.j;
              });
  }
  return t;
}

inline Hamming_distance hamming_from(const Contingency& t)
{
  std::vector<double> best_row(t.row.size(), 0.), best_col(t.col.size(), 0.);
  for(const auto& c : t.cells) {
    best_row[c.i] = (std::max)(best_row[c.i], c.area);
    best_col[c.j] = (std::max)(best_col[c.j], c.area);
  }
  // Summed per segment (not as A - sum of best overlaps) so that a segment
  // matched entirely contributes exactly 0.
  double dh12 = 0., dh21 = 0.;
  for(std::size_t j = 0; j < t.col.size(); ++j) dh12 += t.col[j] - best_col[j]; // reference segment outside its best S1 match
  for(std::size_t i = 0; i < t.row.size(); ++i) dh21 += t.row[i] - best_row[i]; // S1 segment outside its best reference match
  Hamming_distance h;
  h.missing_rate = (std::max)(0., dh12 / t.total);
  h.false_alarm_rate = (std::max)(0., dh21 / t.total);
  h.distance = 0.5 * (h.missing_rate + h.false_alarm_rate);
  return h;
}

inline double rand_index_error_from(const Contingency& t)
{
  double rows = 0., cols = 0., cells = 0.;
  const double A = t.total;
  for(double a : t.row) rows += (a / A) * (a / A);
  for(double a : t.col) cols += (a / A) * (a / A);
  for(const auto& c : t.cells) cells += (c.area / A) * (c.area / A);
  return (std::max)(0., rows + cols - 2. * cells);
}

inline Consistency_errors consistency_from(const Contingency& t)
{
  double e12 = 0., e21 = 0., local = 0.;
  for(const auto& c : t.cells) {
    // Every face of the cell has the same R(S1,f) and R(S2,f).
    const double d12 = 1. - c.area / t.row[c.i];
    const double d21 = 1. - c.area / t.col[c.j];
    e12 += c.area * d12;
    e21 += c.area * d21;
    local += c.area * (std::min)(d12, d21);
  }
  Consistency_errors e;
  e.global = (std::max)(0., (std::min)(e12, e21) / t.total);
  e.local = (std::max)(0., local / t.total);
  return e;
}

/// What the measures need from the mesh, by face / vertex index.
struct Mesh_data
{
  std::vector<double> face_area;
  // The edge graph, for the package's Dijkstra.
  Mesh_arrays arrays;
  // Interior edges: their two faces, end vertices and length.
  struct Edge
  {
    std::size_t f0, f1, v0, v1;
    double length;
  };
  std::vector<Edge> interior_edges;
  double average_radius = 0.;
};

template <class TriangleMesh, class NamedParameters>
Mesh_data mesh_data(const TriangleMesh& tm, const NamedParameters& np, bool with_edges)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  typedef typename Geom_traits::Point_3 Point_3;
  using parameters::choose_parameter;
  using parameters::get_parameter;

  if(num_faces(tm) == 0) throw Bad_input(Input_problem::empty_mesh, "the mesh has no face");
  if(!CGAL::is_triangle_mesh(tm))
    throw Bad_input(Input_problem::non_triangle_face, "segmentation metrics need a triangle mesh");

  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  auto squared_area = gt.compute_squared_area_3_object();
  auto squared_distance = gt.compute_squared_distance_3_object();
  auto midpoint = gt.construct_midpoint_3_object();

  Mesh_data m;
  m.face_area.assign(num_faces(tm), 0.);
  // Area-weighted surface centroid, from the face centroids (exact for a
  // piecewise-linear surface).
  double cx = 0., cy = 0., cz = 0., total = 0.;
  for(face_descriptor f : faces(tm)) {
    const halfedge_descriptor h = halfedge(f, tm);
    const Point_3 p = get(vpm, source(h, tm)), q = get(vpm, target(h, tm)), r = get(vpm, target(next(h, tm), tm));
    const double a = std::sqrt(CGAL::to_double(squared_area(p, q, r)));
    m.face_area[get(fim, f)] = a;
    cx += a * CGAL::to_double(p.x() + q.x() + r.x()) / 3.;
    cy += a * CGAL::to_double(p.y() + q.y() + r.y()) / 3.;
    cz += a * CGAL::to_double(p.z() + q.z() + r.z()) / 3.;
    total += a;
  }
  if(!(total > 0.)) throw Bad_input(Input_problem::degenerate_face, "the mesh has zero area");
  const Point_3 centroid(cx / total, cy / total, cz / total);

  if(!with_edges) return m;

  // Average distance from the surface to its centroid, by the edge-midpoint
  // rule on every triangle (exact for quadratics; |x - c| is smooth away from c).
  double radius = 0.;
  for(face_descriptor f : faces(tm)) {
    double s = 0.;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      s += std::sqrt(CGAL::to_double(
        squared_distance(midpoint(get(vpm, source(h, tm)), get(vpm, target(h, tm))), centroid)));
    radius += m.face_area[get(fim, f)] * s / 3.;
  }
  m.average_radius = radius / total;

  m.arrays = make_mesh_arrays(tm, vpm, vim);
  for(edge_descriptor e : edges(tm)) {
    const halfedge_descriptor h = halfedge(e, tm);
    const vertex_descriptor a = source(h, tm), b = target(h, tm);
    const std::size_t ia = get(vim, a), ib = get(vim, b);
    const double l = std::sqrt(CGAL::to_double(squared_distance(get(vpm, a), get(vpm, b))));
    if(!is_border(h, tm) && !is_border(opposite(h, tm), tm))
      m.interior_edges.push_back({get(fim, face(h, tm)), get(fim, face(opposite(h, tm), tm)), ia, ib, l});
  }
  return m;
}

/// The cut edges of a labelling (indices into `m.interior_edges`).
inline std::vector<std::size_t> cut_edges(const Mesh_data& m, const Compact_labels& s)
{
  std::vector<std::size_t> cut;
  for(std::size_t e = 0; e < m.interior_edges.size(); ++e)
    if(s.id[m.interior_edges[e].f0] != s.id[m.interior_edges[e].f1]) cut.push_back(e);
  return cut;
}

/// DCD(from => to): length-weighted mean, over the cut edges `from`, of the
/// distance to the cut `to`, integrated along each edge with the distance
/// interpolated linearly between its ends.  Edges that cannot reach `to`
/// (another connected component) are left out; NaN when none remains.
inline double directed_cut_discrepancy(const Mesh_data& m, const std::vector<std::size_t>& from,
                                       const std::vector<std::size_t>& to)
{
  std::vector<Mesh_arrays::index> sources;
  sources.reserve(2 * to.size());
  for(std::size_t e : to) {
    sources.push_back(Mesh_arrays::index(m.interior_edges[e].v0));
    sources.push_back(Mesh_arrays::index(m.interior_edges[e].v1));
  }
  std::vector<double> d;
  edge_dijkstra(m.arrays, sources, d);
  for(double& x : d) x /= m.arrays.scale; // the arrays are normalised (Mesh_arrays::scale)
  double sum = 0., weight = 0.;
  for(std::size_t e : from) {
    const auto& edge = m.interior_edges[e];
    const double mean = 0.5 * (d[edge.v0] + d[edge.v1]);
    if(!std::isfinite(mean)) continue;
    sum += edge.length * mean;
    weight += edge.length;
  }
  return weight > 0. ? sum / weight : std::numeric_limits<double>::quiet_NaN();
}

inline double cut_discrepancy_from(const Mesh_data& m, const Compact_labels& s1, const Compact_labels& s2)
{
  const std::vector<std::size_t> c1 = cut_edges(m, s1), c2 = cut_edges(m, s2);
  if(c1.empty() && c2.empty()) return 0.;
  if(c1.empty() || c2.empty()) return std::numeric_limits<double>::quiet_NaN();
  return (directed_cut_discrepancy(m, c1, c2) + directed_cut_discrepancy(m, c2, c1)) / m.average_radius;
}

} // namespace segmentation_metrics
} // namespace internal

/// \ingroup PkgReebSkeletonSegmentation
/// Cut Discrepancy of the segmentation `s1` to the reference `s2` (Chen et al. 2009, section 4.1).
///
/// The *cut* of a segmentation is the set of interior edges whose two faces
/// carry different labels.  The directed discrepancy `DCD(S1 => S2)` is the
/// mean, over the points of the cut of S1, of their geodesic distance to the
/// cut of S2, and
///
///     CD(S1, S2) = (DCD(S1 => S2) + DCD(S2 => S1)) / avgRadius,
///
/// `avgRadius` being the mean Euclidean distance from a point of the surface
/// to the surface's centroid (area-weighted; integrated on each triangle with
/// the edge-midpoint rule).  As the paper writes it, the two directions are
/// averaged separately and then added (the benchmark's code instead pools the
/// samples of both directions into one mean, which weighs the longer cut more).
///
/// Approximations, as in the benchmark's software: the geodesic distance is the
/// shortest path along mesh edges (a multi-source Dijkstra from the vertices of
/// the other cut, Euclidean edge lengths; it overestimates the true geodesic
/// distance by a few percent on irregular triangulations).  Points of a cut are
/// weighted by length: each cut edge contributes its length times the mean of
/// the distances at its two ends (the exact integral of the linearly
/// interpolated distance along the edge), so a shared cut edge contributes 0.
///
/// Conventions: 0 when neither segmentation has a cut; NaN (undefined) when
/// exactly one has; cut edges in a connected component where the other
/// segmentation has no cut are left out.
///
/// \param s1, s2 ranges of integer labels (any values, not necessarily
///   contiguous), one per face, in face-index order (`face_index_map`).
/// \param np optional: `vertex_point_map`, `geom_traits`, `vertex_index_map`, `face_index_map`.
/// \pre `tm` is a triangle mesh of non-zero area.
/// \throws Bad_input when a label range does not hold `num_faces(tm)` labels,
///   the mesh is empty, not triangulated, or of zero area.
template <class TriangleMesh, class FaceLabelRange1, class FaceLabelRange2,
          class NamedParameters = parameters::Default_named_parameters>
double cut_discrepancy(const TriangleMesh& tm, const FaceLabelRange1& s1, const FaceLabelRange2& s2,
                       const NamedParameters& np = parameters::default_values())
{
  namespace M = internal::segmentation_metrics;
  const M::Mesh_data m = M::mesh_data(tm, np, true);
  return M::cut_discrepancy_from(m, M::compact_labels(s1, num_faces(tm), "s1"),
                                 M::compact_labels(s2, num_faces(tm), "s2"));
}

/// \ingroup PkgReebSkeletonSegmentation
/// Hamming distance of the segmentation `s1` to the reference `s2` (Chen et al.
/// 2009, section 4.2, after Huang and Dom 1995), area-weighted.
///
/// With segments `R1^k` of S1, `R2^i` of S2, `|.|` the area of a face set and
/// `A` the area of the surface:
///
///     D_H(S1 => S2) = sum_i |R2^i \ R1^{k(i)}|,  k(i) = argmax_k |R2^i ∩ R1^k|,
///     Rm = D_H(S1 => S2) / A  (missing rate),
///     Rf = D_H(S2 => S1) / A  (false alarm rate),
///     HD = (Rm + Rf) / 2.
///
/// All three are in [0, 1], 0 for identical segmentations up to relabelling.
/// Computed from the contingency table of the two labellings.
///
/// Parameters, preconditions and exceptions: as `cut_discrepancy()`.
template <class TriangleMesh, class FaceLabelRange1, class FaceLabelRange2,
          class NamedParameters = parameters::Default_named_parameters>
Hamming_distance hamming_distance(const TriangleMesh& tm, const FaceLabelRange1& s1, const FaceLabelRange2& s2,
                                  const NamedParameters& np = parameters::default_values())
{
  namespace M = internal::segmentation_metrics;
  const M::Mesh_data m = M::mesh_data(tm, np, false);
  return M::hamming_from(M::contingency(M::compact_labels(s1, num_faces(tm), "s1"),
                                        M::compact_labels(s2, num_faces(tm), "s2"), m.face_area,
                                        std::size_t(1) << 22));
}

/// \ingroup PkgReebSkeletonSegmentation
/// Rand index error `1 - RI` of the segmentation `s1` to the reference `s2`
/// (Chen et al. 2009, section 4.3), the benchmark's way of reporting the Rand index.
///
/// `RI` is the probability that two points drawn independently and uniformly
/// (by area) on the surface are treated alike by both segmentations: in the
/// same segment in both, or in different segments in both.  With `p_k`, `q_i`
/// the area fractions of the segments of S1 and S2 and `n_ki` those of their
/// intersections,
///
///     1 - RI = sum_k p_k^2 + sum_i q_i^2 - 2 sum_{k,i} n_ki^2,
///
/// computed in O(F + k1 k2) from the contingency table rather than over pairs
/// of faces.  One segment against two of area fractions `a`, `1 - a` gives
/// `2 a (1 - a)`.  (The benchmark's code counts pairs of distinct faces,
/// unweighted; that differs by O(1/F) on a uniform triangulation.)
///
/// Parameters, preconditions and exceptions: as `cut_discrepancy()`.
template <class TriangleMesh, class FaceLabelRange1, class FaceLabelRange2,
          class NamedParameters = parameters::Default_named_parameters>
double rand_index_error(const TriangleMesh& tm, const FaceLabelRange1& s1, const FaceLabelRange2& s2,
                        const NamedParameters& np = parameters::default_values())
{
  namespace M = internal::segmentation_metrics;
  const M::Mesh_data m = M::mesh_data(tm, np, false);
  return M::rand_index_error_from(M::contingency(M::compact_labels(s1, num_faces(tm), "s1"),
                                                 M::compact_labels(s2, num_faces(tm), "s2"), m.face_area,
                                                 std::size_t(1) << 22));
}

/// \ingroup PkgReebSkeletonSegmentation
/// Global and local consistency errors of `s1` and `s2` (Chen et al. 2009,
/// section 4.4, after Martin, Fowlkes, Tal, Malik 2001), area-weighted.
///
/// With `R(S, f)` the segment of S that holds face `f`, `|.|` the area and
/// `a_f` the area of `f`, the local refinement error is
///
///     E(S1, S2, f) = |R(S1, f) \ R(S2, f)| / |R(S1, f)|,
///
/// 0 where the segment of S1 at f lies inside that of S2, and
///
///     GCE = min( sum_f a_f E(S1,S2,f), sum_f a_f E(S2,S1,f) ) / A,
///     LCE = sum_f a_f min( E(S1,S2,f), E(S2,S1,f) ) / A.
///
/// Both are symmetric, in [0, 1], and 0 when one segmentation refines the other
/// (so a single segment, or one segment per face, scores 0 against anything:
/// read them with the Hamming distance or the segment counts).
///
/// Parameters, preconditions and exceptions: as `cut_discrepancy()`.
template <class TriangleMesh, class FaceLabelRange1, class FaceLabelRange2,
          class NamedParameters = parameters::Default_named_parameters>
Consistency_errors consistency_errors(const TriangleMesh& tm, const FaceLabelRange1& s1, const FaceLabelRange2& s2,
                                      const NamedParameters& np = parameters::default_values())
{
  namespace M = internal::segmentation_metrics;
  const M::Mesh_data m = M::mesh_data(tm, np, false);
  return M::consistency_from(M::contingency(M::compact_labels(s1, num_faces(tm), "s1"),
                                            M::compact_labels(s2, num_faces(tm), "s2"), m.face_area,
                                            std::size_t(1) << 22));
}

/// \ingroup PkgReebSkeletonSegmentation
/// GCE of `consistency_errors()`.
template <class TriangleMesh, class FaceLabelRange1, class FaceLabelRange2,
          class NamedParameters = parameters::Default_named_parameters>
double global_consistency_error(const TriangleMesh& tm, const FaceLabelRange1& s1, const FaceLabelRange2& s2,
                                const NamedParameters& np = parameters::default_values())
{
  return consistency_errors(tm, s1, s2, np).global;
}

/// \ingroup PkgReebSkeletonSegmentation
/// LCE of `consistency_errors()`.
template <class TriangleMesh, class FaceLabelRange1, class FaceLabelRange2,
          class NamedParameters = parameters::Default_named_parameters>
double local_consistency_error(const TriangleMesh& tm, const FaceLabelRange1& s1, const FaceLabelRange2& s2,
                               const NamedParameters& np = parameters::default_values())
{
  return consistency_errors(tm, s1, s2, np).local;
}

/// \ingroup PkgReebSkeletonSegmentation
/// The four measures at once, sharing the face areas, the contingency table
/// and the edge graph.  Definitions, parameters and exceptions: see
/// `cut_discrepancy()`, `hamming_distance()`, `rand_index_error()` and
/// `consistency_errors()`.
template <class TriangleMesh, class FaceLabelRange1, class FaceLabelRange2,
          class NamedParameters = parameters::Default_named_parameters>
Segmentation_metrics segmentation_metrics(const TriangleMesh& tm, const FaceLabelRange1& s1,
                                          const FaceLabelRange2& s2,
                                          const NamedParameters& np = parameters::default_values())
{
  namespace M = internal::segmentation_metrics;
  const M::Mesh_data m = M::mesh_data(tm, np, true);
  const M::Compact_labels l1 = M::compact_labels(s1, num_faces(tm), "s1");
  const M::Compact_labels l2 = M::compact_labels(s2, num_faces(tm), "s2");
  const M::Contingency t = M::contingency(l1, l2, m.face_area, std::size_t(1) << 22);
  Segmentation_metrics r;
  r.cut_discrepancy = M::cut_discrepancy_from(m, l1, l2);
  r.hamming = M::hamming_from(t);
  r.rand_index_error = M::rand_index_error_from(t);
  r.consistency = M::consistency_from(t);
  return r;
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_BENCHMARK_SEGMENTATION_METRICS_H
