// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Princeton benchmark's measures on a flat triangulated square, where
// segmentations by columns have areas, cuts and distances known by hand.

#include "segmentation_metrics.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <boost/property_map/function_property_map.hpp>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <vector>

// Its own namespace: the test files share translation units (test/CMakeLists.txt).
namespace test_segmentation_metrics {

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
namespace RS = Reeb_skeleton;

// The unit square as an n x n grid of squares, each cut into two triangles;
// faces are stored column by column, two per square.
Mesh unit_square(int n)
{
  std::vector<Point> p;
  std::vector<std::vector<std::size_t> > f;
  for(int i = 0; i <= n; ++i)
    for(int j = 0; j <= n; ++j) p.emplace_back(double(i) / n, double(j) / n, 0.);
  auto at = [n](int i, int j) { return std::size_t(i * (n + 1) + j); };
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) {
      f.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      f.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(p, f, m);
  return m;
}

// Column of every face, by face index (faces keep the soup's order).
std::vector<int> face_columns(int n) {
  std::vector<int> c;
  for(int i = 0; i < n; ++i)
    for(int k = 0; k < 2 * n; ++k) c.push_back(i);
  return c;
}

// Label by column: column i gets the index of the first cut greater than i.
std::vector<int> split_at(const std::vector<int>& column, const std::vector<int>& cuts)
{
  std::vector<int> l;
  for(int c : column) {
    int k = 0;
    while(k < int(cuts.size()) && c >= cuts[k]) ++k;
    l.push_back(k);
  }
  return l;
}

// Mean distance from the centre of the unit square to its points.
const double square_radius = (std::sqrt(2.) + std::log(1. + std::sqrt(2.))) / 6.;

} // namespace

TEST_CASE("identical and relabelled segmentations score 0", "[segmentation_metrics]")
{
  const int n = 12;
  const Mesh m = unit_square(n);
  const std::vector<int> s = split_at(face_columns(n), {3, 7});
  // Arbitrary, non-contiguous labels in another order.
  std::vector<long> relabelled;
  for(int l : s) relabelled.push_back(l == 0 ? 1000 : l == 1 ? -7 : 42);

  for(const RS::Segmentation_metrics& r :
      {RS::segmentation_metrics(m, s, s), RS::segmentation_metrics(m, s, relabelled),
       RS::segmentation_metrics(m, relabelled, s)}) {
    CHECK(r.cut_discrepancy == Approx(0.).margin(1e-12));
    CHECK(r.hamming.missing_rate == Approx(0.).margin(1e-12));
    CHECK(r.hamming.false_alarm_rate == Approx(0.).margin(1e-12));
    CHECK(r.hamming.distance == Approx(0.).margin(1e-12));
    CHECK(r.rand_index_error == Approx(0.).margin(1e-12));
    CHECK(r.consistency.global == Approx(0.).margin(1e-12));
    CHECK(r.consistency.local == Approx(0.).margin(1e-12));
  }
  // The single-measure functions agree with the combined one.
  CHECK(RS::cut_discrepancy(m, s, relabelled) == Approx(0.).margin(1e-12));
  CHECK(RS::hamming_distance(m, s, relabelled).distance == Approx(0.).margin(1e-12));
  CHECK(RS::rand_index_error(m, s, relabelled) == Approx(0.).margin(1e-12));
  CHECK(RS::global_consistency_error(m, s, relabelled) == Approx(0.).margin(1e-12));
  CHECK(RS::local_consistency_error(m, s, relabelled) == Approx(0.).margin(1e-12));
}

TEST_CASE("one segment against two: Rand error 2a(1-a), refinement, undefined CD", "[segmentation_metrics]")
{
  const int n = 20;
  const Mesh m = unit_square(n);
  const std::vector<int> one(num_faces(m), 5);
  const std::vector<int> two = split_at(face_columns(n), {5}); // a = 1/4
  const double a = 0.25;

  CHECK(RS::rand_index_error(m, one, two) == Approx(2 * a * (1 - a)));
  CHECK(RS::rand_index_error(m, two, one) == Approx(2 * a * (1 - a)));
  // Each segment of `two` lies inside the one segment: a refinement.
  const RS::Consistency_errors e = RS::consistency_errors(m, one, two);
  CHECK(e.global == Approx(0.).margin(1e-12));
  CHECK(e.local == Approx(0.).margin(1e-12));
  // S1 = one segment: every reference segment is matched entirely (Rm = 0),
  // the one segment misses the smaller reference part (Rf = a).
  const RS::Hamming_distance h = RS::hamming_distance(m, one, two);
  CHECK(h.missing_rate == Approx(0.).margin(1e-12));
  CHECK(h.false_alarm_rate == Approx(a));
  CHECK(h.distance == Approx(a / 2));
  // No cut on one side: the discrepancy is undefined.
  CHECK(std::isnan(RS::cut_discrepancy(m, one, two)));
  CHECK(RS::cut_discrepancy(m, one, one) == 0.);
}

TEST_CASE("GCE and LCE are 0 when one segmentation refines the other", "[segmentation_metrics]")
{
  const int n = 20;
  const Mesh m = unit_square(n);
  const std::vector<int> col = face_columns(n);
  const std::vector<int> coarse = split_at(col, {10});
  const std::vector<int> fine = split_at(col, {4, 10, 15});
  for(const RS::Consistency_errors& e : {RS::consistency_errors(m, coarse, fine), RS::consistency_errors(m, fine, coarse)}) {
    CHECK(e.global == Approx(0.).margin(1e-12));
    CHECK(e.local == Approx(0.).margin(1e-12));
  }
  // Not a refinement: halves split at 8 and 10 columns (see the next test).
  const RS::Consistency_errors e = RS::consistency_errors(m, split_at(col, {8}), split_at(col, {10}));
  CHECK(e.global > 0.);
}

TEST_CASE("shifted boundary: Hamming, Rand and consistency errors by hand", "[segmentation_metrics]")
{
  // S1 = columns [0,8) | [8,20), S2 = [0,10) | [10,20): area fractions
  // p = (.4, .6), q = (.5, .5), intersections (.4, .1, 0, .5).
  const int n = 20;
  const Mesh m = unit_square(n);
  const std::vector<int> col = face_columns(n);
  const std::vector<int> s1 = split_at(col, {8}), s2 = split_at(col, {10});
  const RS::Segmentation_metrics r = RS::segmentation_metrics(m, s1, s2);
  CHECK(r.hamming.missing_rate == Approx(0.1));
  CHECK(r.hamming.false_alarm_rate == Approx(0.1));
  CHECK(r.hamming.distance == Approx(0.1));
  // .52 + .5 - 2 (.16 + .01 + .25)
  CHECK(r.rand_index_error == Approx(0.18));
  // E(S1,S2): .1 * 5/6 + .5 * 1/6; E(S2,S1): .4 * .2 + .1 * .8.
  CHECK(r.consistency.global == Approx(0.16));
  CHECK(r.consistency.local == Approx(0.08));
  // Symmetric measures.
  const RS::Segmentation_metrics t = RS::segmentation_metrics(m, s2, s1);
  CHECK(t.rand_index_error == Approx(r.rand_index_error));
  CHECK(t.consistency.global == Approx(r.consistency.global));
  CHECK(t.consistency.local == Approx(r.consistency.local));
  CHECK(t.cut_discrepancy == Approx(r.cut_discrepancy));
}

TEST_CASE("cut discrepancy: 0 for identical cuts, grows with the offset", "[segmentation_metrics]")
{
  // Straight cuts along grid lines x = c/n: every cut vertex is d = |c1 - c2|/n
  // away from the other cut along horizontal edges, so CD = 2 d / avgRadius.
  const int n = 20;
  const Mesh m = unit_square(n);
  const std::vector<int> col = face_columns(n);
  const std::vector<int> ref = split_at(col, {10});
  double previous = -1.;
  for(int c = 10; c >= 4; --c) {
    const double cd = RS::cut_discrepancy(m, split_at(col, {c}), ref);
    const double d = double(10 - c) / n;
    CHECK(cd == Approx(2 * d / square_radius).epsilon(1e-3).margin(1e-12));
    CHECK(cd > previous);
    previous = cd;
  }
  // Same cut, other labels on each side.
  CHECK(RS::cut_discrepancy(m, split_at(col, {3, 10}), split_at(col, {3, 10})) == 0.);
}

TEST_CASE("one segment per face; sparse and dense contingency tables agree", "[segmentation_metrics]")
{
  namespace M = RS::internal::segmentation_metrics;
  const int n = 8;
  const Mesh m = unit_square(n);
  std::vector<int> per_face(num_faces(m));
  for(std::size_t f = 0; f < per_face.size(); ++f) per_face[f] = int(3 * f + 1);
  const std::vector<int> halves = split_at(face_columns(n), {4});

  // Against per-face labels: GCE = 0 (a refinement), 1 - RI = 1/2 - 1/F.
  const RS::Segmentation_metrics r = RS::segmentation_metrics(m, per_face, halves);
  CHECK(r.consistency.global == Approx(0.).margin(1e-12));
  CHECK(r.rand_index_error == Approx(0.5 - 1. / per_face.size()));

  const M::Mesh_data data = M::mesh_data(m, RS::parameters::default_values(), false);
  const M::Compact_labels l1 = M::compact_labels(per_face, num_faces(m), "s1");
  const M::Compact_labels l2 = M::compact_labels(halves, num_faces(m), "s2");
  const M::Contingency dense = M::contingency(l1, l2, data.face_area, std::size_t(1) << 22);
  const M::Contingency sparse = M::contingency(l1, l2, data.face_area, 0);
  REQUIRE(dense.cells.size() == sparse.cells.size());
  CHECK(M::rand_index_error_from(dense) == M::rand_index_error_from(sparse));
  CHECK(M::hamming_from(dense).distance == M::hamming_from(sparse).distance);
  CHECK(M::consistency_from(dense).local == M::consistency_from(sparse).local);
}

TEST_CASE("label vectors must hold one label per face", "[segmentation_metrics]")
{
  const Mesh m = unit_square(4);
  const std::vector<int> good(num_faces(m), 0), bad(num_faces(m) - 1, 0);
  CHECK_THROWS_AS(RS::segmentation_metrics(m, good, bad), RS::Bad_input);
  CHECK_THROWS_AS(RS::rand_index_error(m, bad, good), RS::Bad_input);
  // A user vertex point map is honoured: scaling the mesh leaves CD unchanged.
  auto vpm = get(CGAL::vertex_point, m);
  auto scaled = boost::make_function_property_map<Mesh::Vertex_index>(
    [&](Mesh::Vertex_index v) { const Point& p = get(vpm, v); return Point(3 * p.x(), 3 * p.y(), 3 * p.z()); });
  const std::vector<int> col = face_columns(4);
  const std::vector<int> s1 = split_at(col, {1}), s2 = split_at(col, {2});
  CHECK(RS::cut_discrepancy(m, s1, s2, RS::parameters::vertex_point_map(scaled)) ==
        Approx(RS::cut_discrepancy(m, s1, s2)));
}

} // namespace test_segmentation_metrics
