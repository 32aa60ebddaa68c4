// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Multi-source shortest paths on the edge graph of `Mesh_arrays`.
//
// Why not `boost::dijkstra_shortest_paths` on the FaceGraph: it goes through
// halfedge adaptors and property maps (about 0.7 s at 1M vertices on a
// `Surface_mesh`, five times that on a `Polyhedron_3` without ids), and it
// cannot stop at a radius.  The loop below runs on contiguous arrays, stops
// at `radius`, and gives the same distances; the benchmark times both.

#ifndef REEB_SKELETON_INTERNAL_GRAPH_DISTANCES_H
#define REEB_SKELETON_INTERNAL_GRAPH_DISTANCES_H

#include <Reeb_skeleton/Mesh_arrays.h>

#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

inline constexpr double infinity() { return std::numeric_limits<double>::infinity(); }

/// Edge-length Dijkstra from all `sources` at once; virtual vertices are
/// skipped.  `d` is resized to the number of real vertices; vertices farther
/// than `radius` (or unreachable) get +infinity.
inline void edge_dijkstra(const Mesh_arrays& a, const std::vector<Mesh_arrays::index>& sources,
                          std::vector<double>& d, double radius = infinity())
{
  typedef Mesh_arrays::index index;
  typedef std::pair<double, index> Entry;
  d.assign(a.number_of_real_vertices, infinity());
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > heap;
  for(index s : sources) {
    d[s] = 0.;
    heap.emplace(0., s);
  }
  while(!heap.empty()) {
    const Entry top = heap.top();
    heap.pop();
    const index v = top.second;
    if(top.first > d[v]) continue; // stale entry
    for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
      const index u = a.target[*h];
      if(a.is_virtual(u)) continue;
      const double du = top.first + a.length[*h >> 1];
      if(du < d[u] && du <= radius) {
        d[u] = du;
        heap.emplace(du, u);
      }
    }
  }
}

/// Breadth-first search: the number of edges to the closest source
/// (topological distance), as a double; virtual vertices are skipped.
inline void edge_count_distance(const Mesh_arrays& a, const std::vector<Mesh_arrays::index>& sources,
                                std::vector<double>& d, double radius = infinity())
{
  typedef Mesh_arrays::index index;
  d.assign(a.number_of_real_vertices, infinity());
  std::vector<index> front, next_front;
  for(index s : sources)
    if(d[s] != 0.) {
      d[s] = 0.;
      front.push_back(s);
    }
  for(double level = 1.; !front.empty() && level <= radius; level += 1.) {
    next_front.clear();
    for(index v : front)
      for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
        const index u = a.target[*h];
        if(a.is_virtual(u) || d[u] != infinity()) continue;
        d[u] = level;
        next_front.push_back(u);
      }
    front.swap(next_front);
  }
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_INTERNAL_GRAPH_DISTANCES_H
