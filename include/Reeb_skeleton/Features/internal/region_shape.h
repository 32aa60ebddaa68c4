// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The shape of one feature region (a set of faces): its boundary loops and
// its skeleton (Lai et al. 2007, sections III-C and IV-A; SPEC 4.5, 4.6).
//
// Skeleton: graph-morphological thinning of the region's vertices in order
// of their distance from the region's boundary (an approximate medial axis),
// keeping end points, then pruning of side branches shorter than the local
// width of the region.  A vertex is removed only when it is *simple*: the
// neighbours in the set form exactly one run around it and not the whole
// ring, so neither the set nor its complement changes topology.

#ifndef REEB_SKELETON_FEATURES_INTERNAL_REGION_SHAPE_H
#define REEB_SKELETON_FEATURES_INTERNAL_REGION_SHAPE_H

#include <Reeb_skeleton/Features/internal/canonical_order.h>
#include <Reeb_skeleton/Features/internal/face_sets.h>
#include <Reeb_skeleton/internal/Graph_distances.h>
#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/internal/Triangle_arrays.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <queue>
#include <utility>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

struct Region_shape
{
  typedef Mesh_arrays::index index;
  std::vector<index> faces;
  double area = 0.;
  std::vector<std::vector<index> > loops;   ///< boundary loops, as closed vertex cycles (region on the left)
  double boundary_length = 0.;              ///< l_b
  std::vector<index> skeleton_vertices;     ///< after thinning and pruning
  std::vector<std::pair<index, index> > skeleton_edges;
  std::vector<std::vector<index> > skeleton_paths; ///< the skeleton as vertex chains between ends and junctions
  double skeleton_length = 0.;              ///< l_s
  double max_depth = 0.;                    ///< largest distance from the boundary to a region vertex
};

/// Directed boundary sides (u -> v) of the faces of `in`: region on the
/// left; chained into loops.  At a vertex where the boundary touches itself
/// the next side is the one reached by turning around the vertex through
/// the region's faces (a pinch keeps the loops apart), so the loops depend on
/// the faces and not on how they are numbered.  Each loop starts at its
/// lowest-ranked vertex; loops are ordered by size, then by that vertex.
inline std::vector<std::vector<Mesh_arrays::index> >
boundary_loops(const Triangle_arrays& t, const Canonical_order& order, const std::vector<Mesh_arrays::index>& faces,
               const Face_set& in)
{
  typedef Mesh_arrays::index index;
  // Sides by (face, corner): side c of f runs vertex[c] -> vertex[c + 1].
  std::map<std::pair<index, int>, char> open;
  for(index f : faces)
    for(int i = 0; i < 3; ++i) {
      const index g = t.neighbour[f][i];
      if(!(g >= 0 && in[g])) open[{f, i}] = 1;
    }
  // The side after (f, c): turn around v = its target through the region.
  auto next_side = [&](index f, int c) {
    const index v = t.vertex[f][(c + 1) % 3];
    int k = (c + 1) % 3; // side k of f leaves v
    for(std::size_t guard = 0; guard < t.faces_around.size(); ++guard) {
      const index g = t.neighbour[f][k];
      if(g < 0 || !in[g]) return std::make_pair(f, k);
      f = g, k = t.corner(g, v);
    }
    return std::make_pair(f, k); // not reached on a manifold mesh
  };
  std::vector<std::vector<index> > loops;
  while(!open.empty()) {
    // Start from the open side with the lowest-ranked source vertex.
    auto start = open.begin();
    for(auto it = open.begin(); it != open.end(); ++it)
      if(order.vertex_less(t.vertex[it->first.first][it->first.second],
                           t.vertex[start->first.first][start->first.second]))
        start = it;
    std::pair<index, int> side = start->first;
    std::vector<index> loop;
    while(true) {
      auto it = open.find(side);
      if(it == open.end()) break;
      open.erase(it);
      loop.push_back(t.vertex[side.first][side.second]);
      side = next_side(side.first, side.second);
    }
    loops.push_back(std::move(loop));
  }
  std::sort(loops.begin(), loops.end(), [&](const std::vector<index>& x, const std::vector<index>& y) {
    return x.size() != y.size() ? x.size() > y.size() : order.vertex_less(x.front(), y.front());
  });
  return loops;
}

inline double distance3(const Mesh_arrays& a, Mesh_arrays::index u, Mesh_arrays::index v)
{
  return norm(a.point[u] - a.point[v]);
}

/// Boundary, skeleton and measures of the region made of `faces` (`in` is
/// the indicator of the region's faces).  `prune_ratio`: a side branch is
/// pruned when it is shorter than `prune_ratio` times the distance from the
/// boundary of the vertex it leaves from.
inline Region_shape region_shape(const Mesh_arrays& a, const Triangle_arrays& t, const Canonical_order& rank,
                                 const std::vector<double>& face_area, const std::vector<Mesh_arrays::index>& faces,
                                 const Face_set& in, double prune_ratio = 2.)
{
  typedef Mesh_arrays::index index;
  Region_shape s;
  s.faces = faces;
  for(index f : faces) s.area += face_area[f];
  s.loops = boundary_loops(t, rank, faces, in);
  for(const auto& l : s.loops)
    for(std::size_t i = 0; i < l.size(); ++i) s.boundary_length += distance3(a, l[i], l[(i + 1) % l.size()]);

  // The vertex set and its distance from the boundary (edge Dijkstra inside).
  std::vector<index> verts;
  for(index f : faces)
    for(index v : t.vertex[f]) verts.push_back(v);
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  std::map<index, index> local;
  for(std::size_t i = 0; i < verts.size(); ++i) local[verts[i]] = index(i);
  std::vector<char> alive(verts.size(), 1);
  auto in_set = [&](index u) {
    if(a.is_virtual(u)) return false;
    auto it = local.find(u);
    return it != local.end() && alive[it->second];
  };
  std::vector<double> depth(verts.size(), infinity());
  typedef std::pair<double, index> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > heap;
  for(std::size_t i = 0; i < verts.size(); ++i) {
    const index v = verts[i];
    bool boundary = false;
    for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v) && !boundary; ++h)
      boundary = !in_set(a.target[*h]);
    if(boundary) depth[i] = 0., heap.emplace(0., index(i));
  }
  while(!heap.empty()) {
    const Entry e = heap.top();
    heap.pop();
    if(e.first > depth[e.second]) continue;
    const index v = verts[e.second];
    for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
      const index u = a.target[*h];
      if(!in_set(u)) continue;
      const index j = local[u];
      const double d = e.first + distance3(a, u, v);
      if(d < depth[j]) depth[j] = d, heap.emplace(d, j);
    }
  }
  for(double d : depth)
    if(std::isfinite(d)) s.max_depth = std::max(s.max_depth, d);

  // Ordered thinning.
  std::vector<index> order(verts.size());
  for(std::size_t i = 0; i < order.size(); ++i) order[i] = index(i);
  const double q = quantum(s.max_depth);
  std::vector<std::int64_t> level(verts.size());
  for(std::size_t i = 0; i < verts.size(); ++i) level[i] = std::isfinite(depth[i]) ? quantised(depth[i], q) : INT64_MAX;
  std::sort(order.begin(), order.end(), [&](index x, index y) {
    return level[x] != level[y] ? level[x] < level[y] : rank.vertex_less(verts[x], verts[y]);
  });
  std::vector<char> ring;
  auto removable = [&](index i) {
    const index v = verts[i];
    ring.clear();
    for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) ring.push_back(in_set(a.target[*h]));
    const std::size_t m = ring.size();
    std::size_t runs = 0, count = 0;
    for(std::size_t k = 0; k < m; ++k) {
      count += ring[k];
      runs += ring[k] && !ring[(k + m - 1) % m];
    }
    return runs == 1 && count >= 2 && count < m;
  };
  for(bool changed = true; changed;) {
    changed = false;
    for(index i : order)
      if(alive[i] && removable(i)) alive[i] = 0, changed = true;
  }

  // Skeleton graph: mesh edges between survivors, without the longest edge of
  // every surviving triangle (keeps the graph one edge wide).
  std::map<std::pair<index, index>, char> edges;
  for(std::size_t i = 0; i < verts.size(); ++i) {
    if(!alive[i]) continue;
    const index v = verts[i];
    for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
      const index u = a.target[*h];
      if(u > v && in_set(u)) edges[{v, u}] = 1;
    }
  }
  for(index f = 0; f < t.number_of_faces(); ++f) {
    const auto& fv = rank.corners[f]; // equal lengths (regular meshes): the first in rank order goes
    if(!(in_set(fv[0]) && in_set(fv[1]) && in_set(fv[2]))) continue;
    int longest = 0;
    double best = -1.;
    for(int i = 0; i < 3; ++i) {
      const double l = distance3(a, fv[i], fv[(i + 1) % 3]);
      if(l > best * (1. + 1e-9)) best = l, longest = i; // equal up to rounding: the first in rank order
    }
    const index x = fv[longest], y = fv[(longest + 1) % 3];
    edges.erase({std::min(x, y), std::max(x, y)});
  }
  std::map<index, std::vector<index> > adj;
  for(const auto& e : edges) adj[e.first.first].push_back(e.first.second), adj[e.first.second].push_back(e.first.first);
  for(std::size_t i = 0; i < verts.size(); ++i)
    if(alive[i]) adj[verts[i]];

  // Pruning: remove side branches shorter than prune_ratio x the depth of their junction.
  auto degree = [&](index v) { return index(adj[v].size()); };
  // The shortest prunable branch goes first (ties: its end's rank), then the
  // graph is scanned again: pruning one branch can turn the junction of
  // another into a path vertex, so the order decides what stays.
  for(bool changed = true; changed;) {
    changed = false;
    std::vector<index> best_path;
    double best_length = infinity();
    for(auto& kv : adj) {
      if(degree(kv.first) != 1) continue;
      std::vector<index> path{kv.first};
      double length = 0.;
      index prev = -1, v = kv.first;
      while(true) {
        index next = -1;
        for(index u : adj[v])
          if(u != prev) next = u;
        if(next == -1) break;
        length += distance3(a, v, next);
        prev = v, v = next;
        path.push_back(v);
        if(degree(v) != 2) break;
      }
      if(degree(v) < 3) continue; // a whole path: keep it
      if(length >= prune_ratio * depth[local[v]]) continue;
      const bool tie = !best_path.empty() && std::abs(length - best_length) <= 1e-9 * best_length;
      if((length < best_length && !tie) || (tie && rank.vertex_less(path.front(), best_path.front())))
        best_length = length, best_path = std::move(path);
    }
    if(best_path.empty()) break;
    for(std::size_t k = 0; k + 1 < best_path.size(); ++k) {
      const index x = best_path[k], y = best_path[k + 1];
      auto& ax = adj[x];
      ax.erase(std::remove(ax.begin(), ax.end(), y), ax.end());
      auto& ay = adj[y];
      ay.erase(std::remove(ay.begin(), ay.end(), x), ay.end());
    }
    changed = true;
  }
  for(const auto& kv : adj) {
    if(kv.second.empty() && adj.size() > 1) continue; // a pruned vertex
    s.skeleton_vertices.push_back(kv.first);
    for(index u : kv.second)
      if(u > kv.first) {
        s.skeleton_edges.emplace_back(kv.first, u);
        s.skeleton_length += distance3(a, kv.first, u);
      }
  }
  if(s.skeleton_vertices.empty()) {
    // A region whose vertices all lie on its boundary: its deepest vertex.
    index best = 0;
    for(std::size_t i = 1; i < verts.size(); ++i)
      if(depth[i] > depth[best] || (depth[i] == depth[best] && rank.vertex_less(verts[i], verts[best]))) best = index(i);
    if(!verts.empty()) s.skeleton_vertices.push_back(verts[best]);
  }

  // Chains between ends and junctions.
  std::map<std::pair<index, index>, char> used;
  for(const auto& kv : adj) {
    if(kv.second.empty() || degree(kv.first) == 2) continue;
    for(index u : kv.second) {
      if(used.count({kv.first, u})) continue;
      std::vector<index> chain{kv.first};
      index prev = kv.first, v = u;
      used[{prev, v}] = used[{v, prev}] = 1;
      chain.push_back(v);
      while(degree(v) == 2) {
        const index next = adj[v][0] == prev ? adj[v][1] : adj[v][0];
        if(used.count({v, next})) break;
        used[{v, next}] = used[{next, v}] = 1;
        prev = v, v = next;
        chain.push_back(v);
      }
      s.skeleton_paths.push_back(std::move(chain));
    }
  }
  for(const auto& kv : adj) { // cycles without junctions
    if(degree(kv.first) != 2 || used.count({kv.first, kv.second[0]})) continue;
    std::vector<index> chain{kv.first};
    index prev = kv.first, v = kv.second[0];
    used[{prev, v}] = used[{v, prev}] = 1;
    while(v != kv.first) {
      chain.push_back(v);
      const index next = adj[v][0] == prev ? adj[v][1] : adj[v][0];
      used[{v, next}] = used[{next, v}] = 1;
      prev = v, v = next;
    }
    chain.push_back(kv.first);
    s.skeleton_paths.push_back(std::move(chain));
  }
  if(s.skeleton_paths.empty() && !s.skeleton_vertices.empty()) s.skeleton_paths.push_back({s.skeleton_vertices.front()});
  return s;
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_FEATURES_INTERNAL_REGION_SHAPE_H
