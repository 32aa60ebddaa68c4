// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the robustness of a function on a mesh is measured with (issue 11,
// paper 002: noise, a punched hole, a cut-off limb): the Spearman rank
// correlation of two functions, ring distances in a soup, a soup with
// vertices removed, and uniform noise.  Shared by test_kinematic.cpp and
// benchmark/kinematic_robustness_benchmark.cpp.

#ifndef REEB_SKELETON_TESTING_ROBUSTNESS_MEASURES_H
#define REEB_SKELETON_TESTING_ROBUSTNESS_MEASURES_H

#include "mesh_transforms.h"
#include "procedural_shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

namespace Reeb_skeleton {
namespace testing {

/// Ranks of `x` (0-based; ties get the mean of their ranks).
inline std::vector<double> ranks(const std::vector<double>& x)
{
  std::vector<std::size_t> o(x.size());
  std::iota(o.begin(), o.end(), std::size_t(0));
  std::sort(o.begin(), o.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> r(x.size());
  for(std::size_t i = 0; i < o.size();) {
    std::size_t j = i;
    while(j < o.size() && x[o[j]] == x[o[i]]) ++j;
    for(std::size_t k = i; k < j; ++k) r[o[k]] = 0.5 * double(i + j - 1);
    i = j;
  }
  return r;
}

/// Spearman's rank correlation of `a` and `b` (same size).
inline double spearman(const std::vector<double>& a, const std::vector<double>& b)
{
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double mean = 0.5 * (double(ra.size()) - 1.);
  double s = 0., sa = 0., sb = 0.;
  for(std::size_t i = 0; i < ra.size(); ++i) {
    s += (ra[i] - mean) * (rb[i] - mean);
    sa += (ra[i] - mean) * (ra[i] - mean);
    sb += (rb[i] - mean) * (rb[i] - mean);
  }
  return s / std::sqrt(sa * sb);
}

/// Ring distance of every vertex of `s` from `source` (-1: another component).
inline std::vector<int> rings_from(const Soup& s, std::size_t source)
{
  std::vector<std::vector<std::size_t> > adjacent(s.points.size());
  for(const auto& t : s.triangles)
    for(int i = 0; i < 3; ++i) adjacent[t[i]].push_back(t[(i + 1) % 3]), adjacent[t[(i + 1) % 3]].push_back(t[i]);
  std::vector<int> d(s.points.size(), -1);
  d[source] = 0;
  std::vector<std::size_t> queue{source};
  for(std::size_t i = 0; i < queue.size(); ++i)
    for(std::size_t w : adjacent[queue[i]])
      if(d[w] < 0) d[w] = d[queue[i]] + 1, queue.push_back(w);
  return d;
}

/// The soup without the vertices `drop` marks and their faces, and without
/// the vertices this leaves with two fans of faces (until none is left);
/// `kept[i]` is the old index of new vertex i.
inline Soup without_vertices(const Soup& s, std::vector<char> drop, std::vector<std::size_t>& kept)
{
  auto alive = [&](const std::array<std::size_t, 3>& t) { return !drop[t[0]] && !drop[t[1]] && !drop[t[2]]; };
  for(bool again = true; again;) {
    again = false;
    std::map<std::pair<std::size_t, std::size_t>, int> edge_faces;
    for(const auto& t : s.triangles)
      if(alive(t))
        for(int i = 0; i < 3; ++i) ++edge_faces[std::minmax(t[i], t[(i + 1) % 3])];
    std::vector<int> border(s.points.size(), 0);
    for(const auto& e : edge_faces)
      if(e.second == 1) ++border[e.first.first], ++border[e.first.second];
    for(std::size_t v = 0; v < s.points.size(); ++v)
      if(!drop[v] && border[v] > 2) drop[v] = 1, again = true;
  }
  Soup out;
  std::vector<std::size_t> id(s.points.size(), std::size_t(-1));
  std::vector<char> used(s.points.size(), 0);
  for(const auto& t : s.triangles)
    if(alive(t)) used[t[0]] = used[t[1]] = used[t[2]] = 1;
  kept.clear();
  for(std::size_t v = 0; v < s.points.size(); ++v)
    if(used[v]) id[v] = out.points.size(), out.points.push_back(s.points[v]), kept.push_back(v);
  for(const auto& t : s.triangles)
    if(alive(t)) out.triangles.push_back({{id[t[0]], id[t[1]], id[t[2]]}});
  return out;
}

/// `s` with uniform noise of +-`fraction` of its mean edge length on every
/// coordinate of every point (paper 002's noise), drawn from `seed`.
inline Soup with_uniform_noise(const Soup& s, double fraction, std::uint32_t seed)
{
  double h = 0.;
  std::size_t count = 0;
  for(const auto& t : s.triangles)
    for(int i = 0; i < 3; ++i) h += std::sqrt(CGAL::squared_distance(s.points[t[i]], s.points[t[(i + 1) % 3]])), ++count;
  h = count ? fraction * h / double(count) : 0.;
  Soup noisy = s;
  Seeded_random rnd(seed);
  for(auto& p : noisy.points) {
    const double dx = (2. * rnd.uniform() - 1.) * h, dy = (2. * rnd.uniform() - 1.) * h, dz = (2. * rnd.uniform() - 1.) * h;
    p = Point_3(p.x() + dx, p.y() + dy, p.z() + dz);
  }
  return noisy;
}

} // namespace testing
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_TESTING_ROBUSTNESS_MEASURES_H
