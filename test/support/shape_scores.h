// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Scores of a shape description against the ground truth of a generated
// shape (articulated_shapes.h), written independently of the code under
// test: feature points against limb tips, constrictions against necks,
// connectivity of parts (edge-connected face components per label).

#ifndef REEB_SKELETON_TESTING_SHAPE_SCORES_H
#define REEB_SKELETON_TESTING_SHAPE_SCORES_H

#include "articulated_shapes.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <numeric>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

namespace Reeb_skeleton {
namespace testing {

/// Pairs (a, b) with distance(a, b) <= tolerance(b), matched one to one,
/// closest pairs first; returns for each a the matched b or -1.
template <class Distance, class Tolerance>
std::vector<long> match_greedily(std::size_t na, std::size_t nb, const Distance& distance,
                                 const Tolerance& tolerance)
{
  std::vector<std::tuple<double, std::size_t, std::size_t> > pairs;
  for(std::size_t a = 0; a < na; ++a)
    for(std::size_t b = 0; b < nb; ++b) {
      const double d = distance(a, b);
      if(d <= tolerance(b)) pairs.emplace_back(d, a, b);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<long> of_a(na, -1);
  std::vector<char> used(nb, 0);
  for(const auto& p : pairs) {
    const std::size_t a = std::get<1>(p), b = std::get<2>(p);
    if(of_a[a] != -1 || used[b]) continue;
    of_a[a] = long(b), used[b] = 1;
  }
  return of_a;
}

inline double distance(const Point_3& a, const Point_3& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

/// Feature points against limb tips.  A point matches a tip within twice the
/// tip's cap radius plus one edge length (the extremum of a geodesic distance
/// on a cap lies within about r sqrt 2 of its apex).
struct Tip_score
{
  std::size_t points = 0, expected = 0, tips = 0, matched = 0;
  bool exact() const { return points == expected; }
  bool within_one() const { return points + 1 >= expected && points <= expected + 1; }
};

inline Tip_score score_tips(const Shape_instance& s, const std::vector<Point_3>& points)
{
  Tip_score r;
  r.points = points.size(), r.expected = s.truth.expected_feature_points(), r.tips = s.truth.tips.size();
  const std::vector<long> m = match_greedily(
    points.size(), s.truth.tips.size(), [&](std::size_t a, std::size_t b) { return distance(points[a], s.truth.tips[b].point); },
    [&](std::size_t b) { return 2. * s.truth.tips[b].radius + s.edge_length; });
  r.matched = std::size_t(std::count_if(m.begin(), m.end(), [](long x) { return x != -1; }));
  return r;
}

/// Constrictions against necks.  A detection within two local tube radii of
/// a neck matches it (one detection per neck; a second one is a false
/// positive); an unmatched detection within two radii of a junction or of a
/// shallow minimum is neutral; any other is a false positive.
struct Neck_score
{
  std::size_t detections = 0, necks = 0, true_positives = 0, false_positives = 0, neutral = 0;
};

inline Neck_score score_necks(const Shape_instance& s, const std::vector<Point_3>& detections)
{
  Neck_score r;
  r.detections = detections.size(), r.necks = s.truth.necks.size();
  const std::vector<long> m = match_greedily(
    detections.size(), s.truth.necks.size(),
    [&](std::size_t a, std::size_t b) { return distance(detections[a], s.truth.necks[b].center); },
    [&](std::size_t b) { return 2. * s.truth.necks[b].tube_radius; });
  for(std::size_t a = 0; a < detections.size(); ++a) {
    if(m[a] != -1) {
      ++r.true_positives;
      continue;
    }
    bool neutral = false;
    for(const Junction_truth& j : s.truth.junctions) neutral = neutral || distance(detections[a], j.center) <= 2. * j.radius;
    for(const Neck_truth& k : s.truth.shallow) neutral = neutral || distance(detections[a], k.center) <= 2. * k.tube_radius;
    if(neutral) ++r.neutral;
    else ++r.false_positives;
  }
  return r;
}

/// Connectivity of a face labelling, from the soup's edges alone: for every
/// label the number of edge-connected components of its faces, and the faces
/// that lie outside the largest component of their label.
struct Part_connectivity
{
  std::size_t labels = 0;            ///< distinct labels
  std::size_t split_labels = 0;      ///< labels with more than one component
  std::size_t stray_faces = 0;       ///< faces outside their label's largest component
  std::size_t faces = 0;
  bool all_connected() const { return split_labels == 0; }
  double stray_fraction() const { return faces ? double(stray_faces) / double(faces) : 0.; }
};

namespace detail {

/// Union-find over `n` elements (path halving), for the counters below.
struct Union_find
{
  std::vector<std::size_t> parent;
  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t(0)); }
  std::size_t find(std::size_t x)
  {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

/// The summary of a labelling whose same-label neighbours `uf` has united.
template <class Label>
Part_connectivity summarise(const std::vector<Label>& label, Union_find& uf)
{
  std::map<Label, std::map<std::size_t, std::size_t> > sizes; // label -> root -> elements
  for(std::size_t x = 0; x < label.size(); ++x) ++sizes[label[x]][uf.find(x)];
  Part_connectivity r;
  r.faces = label.size(), r.labels = sizes.size();
  for(const auto& l : sizes) {
    std::size_t total = 0, largest = 0;
    for(const auto& c : l.second) total += c.second, largest = std::max(largest, c.second);
    if(l.second.size() > 1) ++r.split_labels;
    r.stray_faces += total - largest;
  }
  return r;
}

} // namespace detail

template <class Label>
Part_connectivity part_connectivity(const Soup& s, const std::vector<Label>& face_label)
{
  const std::size_t nf = s.triangles.size();
  // faces joined across edges with equal labels
  detail::Union_find uf(nf);
  std::unordered_map<std::uint64_t, std::size_t> first_face; // edge -> a face holding it
  const std::size_t nv = s.points.size();
  for(std::size_t f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const std::uint64_t key = detail::edge_key(s.triangles[f][i], s.triangles[f][(i + 1) % 3], nv);
      const auto it = first_face.find(key);
      if(it == first_face.end())
        first_face.emplace(key, f);
      else if(face_label[it->second] == face_label[f])
        uf.unite(it->second, f);
    }
  return detail::summarise(face_label, uf);
}

/// The same for a vertex labelling (`faces` then counts vertices):
/// components of the soup's edges whose two ends carry the same label.
template <class Label>
Part_connectivity vertex_part_connectivity(const Soup& s, const std::vector<Label>& vertex_label)
{
  detail::Union_find uf(s.points.size());
  for(const Triangle& t : s.triangles)
    for(int i = 0; i < 3; ++i)
      if(vertex_label[t[i]] == vertex_label[t[(i + 1) % 3]]) uf.unite(t[i], t[(i + 1) % 3]);
  return detail::summarise(vertex_label, uf);
}

} // namespace testing
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_TESTING_SHAPE_SCORES_H
