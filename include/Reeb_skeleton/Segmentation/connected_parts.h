// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Connected parts: every label of a vertex or face labelling made one
// edge-connected set, by handing each stray piece (a component of a label
// other than its largest) to the neighbouring label it shares the most
// boundary with (doc/shape_quality.md).
//
// Why the regions of a sweep are not connected by themselves: a node of the
// dual Reeb graph owns the vertices swept while its contour lived, and a
// constriction cuts a node at a position of the sweep order; a noise bump
// inside a limb is swept after the contours around it, so its vertices land
// in a later part.  Faces take the node of their last swept vertex, which
// adds single faces along every border.  Handing the pieces over changes no
// arc of the graph: its topology (cycles = genus) is the sweep's.

#ifndef REEB_SKELETON_SEGMENTATION_CONNECTED_PARTS_H
#define REEB_SKELETON_SEGMENTATION_CONNECTED_PARTS_H

#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/Sweep/Region_graph.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// An undirected graph in CSR form: the neighbours of element i are
/// `target[begin[i] .. begin[i + 1])` (an edge appears once per end; a pair
/// of elements joined by several mesh edges appears several times).
struct Adjacency
{
  std::vector<Mesh_arrays::index> begin, target;
  Mesh_arrays::index size() const { return Mesh_arrays::index(begin.size()) - 1; }
};

/// The edge graph of the real vertices of `a`.
inline Adjacency vertex_adjacency(const Mesh_arrays& a)
{
  typedef Mesh_arrays::index index;
  Adjacency g;
  const index n = a.number_of_real_vertices;
  g.begin.assign(n + 1, 0);
  g.target.reserve(a.out.size());
  for(index v = 0; v < n; ++v) {
    g.begin[v] = index(g.target.size());
    for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h)
      if(!a.is_virtual(a.target[*h])) g.target.push_back(a.target[*h]);
  }
  g.begin[n] = index(g.target.size());
  return g;
}

/// The faces of `tm` (by `fim`, contiguous) joined across their interior edges.
template <class TriangleMesh, class FaceIndexMap>
Adjacency face_adjacency(const TriangleMesh& tm, FaceIndexMap fim)
{
  typedef Mesh_arrays::index index;
  Adjacency g;
  const index n = index(num_faces(tm));
  std::vector<std::array<index, 3> > across(n);
  std::vector<int> count(n, 0);
  for(auto f : faces(tm)) {
    const index i = index(get(fim, f));
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const auto o = opposite(h, tm);
      if(CGAL::is_border(o, tm) || count[i] == 3) continue;
      across[i][count[i]++] = index(get(fim, face(o, tm)));
    }
  }
  g.begin.assign(n + 1, 0);
  g.target.reserve(3 * std::size_t(n));
  for(index i = 0; i < n; ++i) {
    g.begin[i] = index(g.target.size());
    for(int k = 0; k < count[i]; ++k) g.target.push_back(across[i][k]);
  }
  g.begin[n] = index(g.target.size());
  return g;
}

/// Makes every label's elements connected in `g`.  Per pass: the components
/// of each label (elements joined by edges of `g` with equal labels); the
/// largest one of a label is its *main* part (ties: the one holding the
/// element of lowest `rank`, a permutation of the elements that does not
/// depend on their numbering, so that the result follows a re-ordering of the
/// mesh); every other piece goes to the label whose main part it shares
/// the most edges with (ties: the lowest label).  A piece that touches no
/// main part waits for the next pass; there is one as long as a stray piece
/// remains (each connected component of `g` has a main part next to its
/// strays), so the passes end.  Returns the number of elements moved.
/// `labels` are non-negative integers.  O(passes * (n + edges)), one pass
/// when every stray piece touches a main part.
template <class Label>
std::size_t make_labels_connected(const Adjacency& g, const std::vector<Mesh_arrays::index>& rank,
                                  std::vector<Label>& labels)
{
  typedef Mesh_arrays::index index;
  const index n = g.size();
  std::size_t moved = 0;
  std::vector<index> parent(n), size(n);
  auto find = [&](index x) {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<index> members_begin, members; // elements of each root, CSR
  std::vector<index> main_of;                // label -> root of its main part
  std::vector<std::int64_t> votes;           // label -> shared edges, for the current piece
  std::vector<Label> touched;
  while(true) {
    std::iota(parent.begin(), parent.end(), index(0));
    for(index v = 0; v < n; ++v)
      for(index k = g.begin[v]; k < g.begin[v + 1]; ++k) {
        const index u = g.target[k];
        if(u > v && labels[u] == labels[v]) {
          const index a = find(u), b = find(v);
          if(a != b) parent[rank[a] < rank[b] ? b : a] = rank[a] < rank[b] ? a : b; // root: the lowest rank
        }
      }
    // Every element's root, once: `parent` becomes flat (the later passes
    // read it directly instead of calling find per element and per edge).
    std::fill(size.begin(), size.end(), 0);
    Label max_label = 0;
    for(index v = 0; v < n; ++v) {
      parent[v] = find(v); // the halving leaves the entries already flat as they are
      ++size[parent[v]], max_label = std::max(max_label, labels[v]);
    }
    main_of.assign(std::size_t(max_label) + 1, -1);
    for(index v = 0; v < n; ++v) {
      if(parent[v] != v) continue;
      index& m = main_of[std::size_t(labels[v])];
      if(m == -1 || size[v] > size[m] || (size[v] == size[m] && rank[v] < rank[m])) m = v;
    }
    std::size_t strays = 0;
    for(index v = 0; v < n; ++v) strays += parent[v] == v && main_of[std::size_t(labels[v])] != v;
    if(strays == 0) return moved;
    // Elements of each stray piece.
    members_begin.assign(n + 1, 0);
    for(index v = 0; v < n; ++v) ++members_begin[parent[v] + 1];
    std::partial_sum(members_begin.begin(), members_begin.end(), members_begin.begin());
    members.resize(n);
    {
      std::vector<index> fill(members_begin.begin(), members_begin.end() - 1);
      for(index v = 0; v < n; ++v) members[fill[parent[v]]++] = v;
    }
    auto is_main = [&](index v) { return main_of[std::size_t(labels[v])] == parent[v]; };
    votes.assign(main_of.size(), 0);
    std::vector<std::pair<index, Label> > decisions;
    for(index r = 0; r < n; ++r) {
      if(parent[r] != r || main_of[std::size_t(labels[r])] == r) continue;
      touched.clear();
      for(index i = members_begin[r]; i < members_begin[r + 1]; ++i) {
        const index v = members[i];
        for(index k = g.begin[v]; k < g.begin[v + 1]; ++k) {
          const index u = g.target[k];
          if(labels[u] == labels[v] || !is_main(u)) continue;
          if(votes[std::size_t(labels[u])]++ == 0) touched.push_back(labels[u]);
        }
      }
      if(touched.empty()) continue;
      Label best = touched[0];
      for(Label l : touched)
        if(votes[std::size_t(l)] > votes[std::size_t(best)] ||
           (votes[std::size_t(l)] == votes[std::size_t(best)] && l < best))
          best = l;
      for(Label l : touched) votes[std::size_t(l)] = 0;
      decisions.emplace_back(r, best);
    }
    // Applied after the pass, so that a decision never depends on the order of the pieces.
    for(const auto& d : decisions)
      for(index i = members_begin[d.first]; i < members_begin[d.first + 1]; ++i) {
        labels[members[i]] = d.second;
        ++moved;
      }
    // When every stray piece went to a main part it touches, each label is
    // its main part and pieces that touch it: connected, no pass to check it.
    if(decisions.size() == strays) return moved;
  }
}

/// The faces of `tm` ranked by the ranks of their vertices, highest first
/// (two faces of a valid mesh never share all three vertices).
template <class TriangleMesh, class VertexIndexMap, class FaceIndexMap>
std::vector<Mesh_arrays::index> face_ranks(const TriangleMesh& tm, VertexIndexMap vim, FaceIndexMap fim,
                                           const std::vector<Mesh_arrays::index>& vertex_rank)
{
  typedef Mesh_arrays::index index;
  std::vector<std::array<index, 3> > key(num_faces(tm), std::array<index, 3>{{-1, -1, -1}});
  for(auto f : faces(tm)) {
    std::array<index, 3>& k = key[std::size_t(get(fim, f))];
    int i = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm))
      if(i < 3) k[i++] = vertex_rank[std::size_t(get(vim, v))];
    std::sort(k.begin(), k.end(), std::greater<index>());
  }
  // Why buckets: sorted through their keys (a comparison that reads them at
  // random), the faces were the largest part of the clean-up on 1M faces.
  // A counting sort by the highest vertex rank orders them, then the few
  // faces of each bucket are sorted by the whole key (the keys are distinct:
  // the same order).
  std::vector<index> begin(vertex_rank.size() + 2, 0), order(key.size());
  for(const auto& k : key) ++begin[std::size_t(k[0] + 2)]; // k[0] >= -1
  std::partial_sum(begin.begin(), begin.end(), begin.begin());
  for(std::size_t x = 0; x < key.size(); ++x) order[std::size_t(begin[std::size_t(key[x][0] + 1)]++)] = index(x);
  for(std::size_t b = 0, first = 0; b + 1 < begin.size(); first = std::size_t(begin[b++])) {
    const std::size_t last = std::size_t(begin[b]);
    if(last - first > 1)
      std::sort(order.begin() + std::ptrdiff_t(first), order.begin() + std::ptrdiff_t(last),
                [&](index x, index y) { return key[x] < key[y]; });
  }
  std::vector<index> rank(order.size());
  for(std::size_t i = 0; i < order.size(); ++i) rank[std::size_t(order[i])] = index(i);
  return rank;
}

/// Makes the vertex set of every node of `g` edge-connected
/// (`make_labels_connected` on the owners, ties by `rank`, see `sweep_ranks`), then rebuilds each node's vertex
/// list (in sweep order), function range and point sum.  Returns the number
/// of vertices that changed node.
inline std::size_t connect_region_vertices(const Mesh_arrays& a, const std::vector<Mesh_arrays::index>& rank,
                                           const std::vector<double>& f, Region_graph& g)
{
  std::size_t moved = make_labels_connected(vertex_adjacency(a), rank, g.owner);
  if(moved == 0) return 0;
  // A node that owns no vertex (a hole's boundary node, or one emptied here)
  // keeps the value range and point its builder gave it.
  struct Kept
  {
    double f_min, f_max;
    Vec3 sum;
  };
  std::vector<Kept> before;
  before.reserve(g.nodes.size());
  for(const Region_node& d : g.nodes) before.push_back({d.f_min, d.f_max, d.sum});
  for(Region_node& d : g.nodes) {
    d.vertices.clear();
    d.f_min = std::numeric_limits<double>::infinity(), d.f_max = -std::numeric_limits<double>::infinity();
    d.sum = {{0., 0., 0.}};
  }
  for(const Index v : g.order) { // a permutation of the vertices: sweep_ranks' precondition
    Region_node& d = g.nodes[std::size_t(g.owner[std::size_t(v)])];
    d.vertices.push_back(v);
    d.f_min = std::min(d.f_min, f[std::size_t(v)]), d.f_max = std::max(d.f_max, f[std::size_t(v)]);
    for(int k = 0; k < 3; ++k) d.sum[k] += a.point[std::size_t(v)][k];
  }
  for(std::size_t n = 0; n < g.nodes.size(); ++n)
    if(g.nodes[n].vertices.empty()) {
      g.nodes[n].f_min = before[n].f_min, g.nodes[n].f_max = before[n].f_max;
      g.nodes[n].sum = before[n].sum;
    }
  for(Contour_record& r : g.contours) r.node = g.owner[std::size_t(r.vertex)];
  return moved;
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SEGMENTATION_CONNECTED_PARTS_H
