// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature points by crossed extrema of two distance functions
// (Tierny, Vandeborre, Daoudi 2006, section 4.1; SPEC section 1 steps 1-2).

#ifndef REEB_SKELETON_FEATURE_POINTS_CROSSED_EXTREMA_FEATURE_POINTS_H
#define REEB_SKELETON_FEATURE_POINTS_CROSSED_EXTREMA_FEATURE_POINTS_H

#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/Indexed_mesh.h>
#include <Reeb_skeleton/check_input.h>
#include <Reeb_skeleton/internal/with_policies.h>
#include <Reeb_skeleton/parameters.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <queue>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonFeaturePoints
/// Which local extrema of the two distance functions the crossed-extrema
/// rule starts from (named parameter `extrema_rule`, program option
/// `--extrema`; doc/shape_quality.md).
enum class Extrema_rule {
  /// Every vertex whose 1-ring neighbours are all higher or all lower (the
  /// paper's rule, SPEC 1.2): every noise bump of the surface is one.
  literal,
  /// The extrema among those whose topological persistence is at least the
  /// threshold `extrema_persistence` (default: 0.2 epsilon), in the normalised
  /// units of fg1, fg2 (default: 0.2 epsilon).
  persistent
};

/// \ingroup PkgReebSkeletonFeaturePoints
/// When an extremum of `fg1` and one of `fg2` are the two ends' view of the
/// same feature (named parameter `extrema_crossing`, program option
/// `--extrema-crossing`; doc/shape_quality.md).
enum class Extrema_crossing {
  /// Within the normalised geodesic distance `epsilon` of each other (SPEC
  /// 1.2 as resolved: the candidates are the `e1` with an `e2` within
  /// `epsilon`).
  epsilon_ball,
  /// Within `epsilon`, or each in the other's cap: the vertices that join the
  /// extremum's component of the superlevel sets (sublevel for a minimum)
  /// before it dies at its saddle, the part of the shape the extremum is the
  /// extremity of.  On a protrusion whose end is wider than
  /// `epsilon` times the diameter (a head, a mantle) the two ends of the
  /// diameter reach it from opposite sides and its extrema of `fg1` and
  /// `fg2` lie on opposite sides of its dome, farther apart than `epsilon`;
  /// they are still both extremities of that protrusion.  No threshold.
  epsilon_ball_or_cap,
  /// As `epsilon_ball_or_cap`, and an extremum of `fg1` or `fg2` that no
  /// extremum of the other function crosses still makes a point when a
  /// maximum of the sum `fg1 + fg2` lies within 2 `epsilon` of it (2
  /// `epsilon`: two vertices within `epsilon` of a common one, the paper's
  /// own bound); the point is that maximum (default).  On a protrusion
  /// shorter than about its width (a teddy's paw, an ear) the two ends'
  /// extrema lie farther apart than `epsilon` with caps too small to hold
  /// each other, and a stub that points at one end is no extremum of that
  /// end's distance at all; but walking out along the stub the sum still
  /// grows, so its end is a maximum of the sum.  The sum's maxima are those
  /// of persistence at least three times `extrema_persistence`
  /// (`internal::sum_persistence_factor`), under either `Extrema_rule`,
  /// whose hill (the vertices joined to the maximum above the level
  /// `extrema_persistence` below it) lies within 2 `epsilon` of it: the end
  /// of a stub, not a bump on the ridge that the sum makes on a round
  /// body's far side (doc/shape_quality.md, "Stubby protrusions").
  epsilon_ball_cap_or_sum
};

namespace internal {

/// The default persistence threshold of `Extrema_rule::persistent`, as a
/// fraction of epsilon: 0.2 (0.01 for epsilon = 0.05).  On the tuning split
/// of the procedural shapes, 0.01 to 0.05 give the right number of feature
/// points on the same shapes (under noise of 0.5 % of the diagonal too) and
/// 0.08 starts losing short limbs; the lowest keeps the short protrusions
/// of real meshes (fingers) best (doc/shape_quality.md).
constexpr double default_persistence_factor = 0.2;

/// The persistence a maximum of (fg1 + fg2) / 2 needs under
/// `Extrema_crossing::epsilon_ball_cap_or_sum`, as a multiple of the
/// extrema's: 3 (0.03 for epsilon = 0.05).  On the tuning split with the
/// stubby plush family (280 meshes, the feature-point stage alone) 1x gives
/// 274 exact counts, 2x and 3x 279, 4x 276, 5x 257; below 3x the round body
/// of a coarse four-armed star (test_skeleton) gets three maxima of the sum
/// beside the far-side extrema of each end's distance, which the crossing
/// had rejected (doc/shape_quality.md).
constexpr double sum_persistence_factor = 3.;

/// What the feature-point stage computes, per connected component `c`:
/// the diameter end points `vs1[c]`, `vs2[c]`, its length `diameter[c]`;
/// per vertex the normalised distances `fg1`, `fg2`.
struct Crossed_extrema
{
  typedef Mesh_arrays::index index;
  std::vector<index> points; // accepted feature points, in acceptance order
  std::vector<index> vs1, vs2;
  std::vector<double> diameter;
  std::vector<double> fg1, fg2;
};

/// Per component, the vertex of largest `d` (ties: lowest index).
inline std::vector<Mesh_arrays::index> farthest_per_component(const std::vector<double>& d,
                                                              const std::vector<Mesh_arrays::index>& comp,
                                                              Mesh_arrays::index nc)
{
  std::vector<Mesh_arrays::index> far(nc, -1);
  for(Mesh_arrays::index v = 0; v < Mesh_arrays::index(d.size()); ++v) {
    Mesh_arrays::index& f = far[comp[v]];
    if(f == -1 || d[v] > d[f]) f = v;
  }
  return far;
}

/// A plateau of `f` (a connected set of real vertices of equal value, as
/// large as it can be) whose outside neighbours are all strictly lower
/// (`maximum`) or all strictly higher.
struct Extremal_plateau
{
  std::vector<Mesh_arrays::index> members; // in the order found
  bool maximum;
};

/// The extremal plateaus of `f`, by increasing lowest member.
inline std::vector<Extremal_plateau> extremal_plateaus(const Mesh_arrays& a, const std::vector<double>& f)
{
  typedef Mesh_arrays::index index;
  const index n = a.number_of_real_vertices;
  std::vector<Extremal_plateau> out;
  std::vector<index> plateau(n, -1), members;
  for(index s = 0; s < n; ++s) {
    if(plateau[s] != -1) continue;
    plateau[s] = s;
    members.assign(1, s);
    bool lower = true, higher = true, any = false;
    for(std::size_t i = 0; i < members.size(); ++i) {
      const index v = members[i];
      for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
        const index u = a.target[*h];
        if(a.is_virtual(u)) continue;
        if(f[u] == f[v]) {
          if(plateau[u] == -1) plateau[u] = s, members.push_back(u);
          continue;
        }
        any = true;
        lower = lower && f[u] > f[v];
        higher = higher && f[u] < f[v];
      }
    }
    if(any && (lower || higher)) out.push_back({members, higher});
  }
  return out;
}

/// Local extrema of `f`: vertices whose real neighbours are all strictly
/// higher (minimum) or all strictly lower (maximum), extended to plateaus
/// (connected sets of vertices of equal value): every vertex of a plateau
/// whose outside neighbours are all strictly higher or all strictly lower.
/// Without ties this is the strict definition; with an integer distance (the
/// ring distance) most extrema are plateaus, and the strict definition finds
/// almost none.  The acceptance in `crossed_extrema_on_indices` keeps one
/// point per epsilon-neighbourhood.  By increasing index.
inline std::vector<Mesh_arrays::index> local_extrema(const Mesh_arrays& a, const std::vector<double>& f)
{
  std::vector<Mesh_arrays::index> e;
  for(const Extremal_plateau& p : extremal_plateaus(a, f)) e.insert(e.end(), p.members.begin(), p.members.end());
  std::sort(e.begin(), e.end());
  return e;
}

/// The real vertices by decreasing `f`, ties by increasing index.  The
/// values are sorted with their indices, not through them: the indirect
/// comparison reads f at random and was most of the cost on 500k vertices.
inline std::vector<Mesh_arrays::index> decreasing_order(const Mesh_arrays& a, const std::vector<double>& f)
{
  typedef Mesh_arrays::index index;
  const index n = a.number_of_real_vertices;
  std::vector<std::pair<double, index> > key(static_cast<std::size_t>(n));
  for(index v = 0; v < n; ++v) key[std::size_t(v)] = {f[std::size_t(v)], v};
  std::sort(key.begin(), key.end(), [](const std::pair<double, index>& x, const std::pair<double, index>& y) {
    return x.first != y.first ? x.first > y.first : x.second < y.second;
  });
  std::vector<index> order(static_cast<std::size_t>(n));
  for(std::size_t i = 0; i < key.size(); ++i) order[i] = key[i].second;
  return order;
}

/// The order of `decreasing_order` for -f, from that of f without a second
/// sort: reversed, then each run of equal values put back in increasing index.
inline std::vector<Mesh_arrays::index> reversed_order(const std::vector<double>& f,
                                                      const std::vector<Mesh_arrays::index>& order)
{
  std::vector<Mesh_arrays::index> r(order.rbegin(), order.rend());
  for(std::size_t i = 0; i < r.size();) {
    std::size_t j = i + 1;
    while(j < r.size() && f[std::size_t(r[j])] == f[std::size_t(r[i])]) ++j;
    std::reverse(r.begin() + std::ptrdiff_t(i), r.begin() + std::ptrdiff_t(j));
    i = j;
  }
  return r;
}

/// The edge graph of the real vertices of `a` renumbered by a permutation:
/// element i is vertex `vertex[i]`, `rank[v]` the element of vertex v, and
/// the neighbours of element i are `target[begin[i] .. begin[i + 1])` (in
/// the order of the vertex's out-halfedges).
struct Renumbered_graph
{
  typedef Mesh_arrays::index index;
  std::vector<index> vertex, rank, begin, target;

  Renumbered_graph(const Mesh_arrays& a, std::vector<index> permutation)
    : vertex(std::move(permutation)), rank(vertex.size()), begin(vertex.size() + 1, 0)
  {
    const index n = index(vertex.size());
    for(index i = 0; i < n; ++i) rank[std::size_t(vertex[std::size_t(i)])] = i;
    for(index v = 0; v < n; ++v)
      for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h)
        if(!a.is_virtual(a.target[*h])) ++begin[std::size_t(rank[std::size_t(v)]) + 1];
    for(index i = 0; i < n; ++i) begin[std::size_t(i) + 1] += begin[std::size_t(i)];
    target.resize(std::size_t(begin[std::size_t(n)]));
    // Filled vertex by vertex (the halfedges are read in memory order; the
    // writes land where the rank says).
    std::vector<index> next(begin.begin(), begin.end() - 1);
    for(index v = 0; v < n; ++v)
      for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h)
        if(!a.is_virtual(a.target[*h]))
          target[std::size_t(next[std::size_t(rank[std::size_t(v)])]++)] = rank[std::size_t(a.target[*h])];
  }
};

/// Topological persistence of the maxima of `g` (0-dimensional persistence
/// of the superlevel sets, elder rule), by union-find over the vertices in
/// decreasing order of g (ties: lowest index first): a component is born at
/// its maximum and dies when it meets an elder one at a saddle s, with
/// persistence g(maximum) - g(s).  Per element of `graph`: the persistence
/// of the maximum whose plateau (the vertices of its value connected to it
/// when it is born) holds the element, +infinity for the highest maximum of
/// each connected component, 0 for every other element.  `g` is indexed by
/// element; `sequence`: the elements by decreasing g, ties by increasing
/// vertex index.  O(n) after the sort.
///
/// Why renumbered: the sweep visits the vertices by value, at random in the
/// mesh's numbering, and each visit reads the union-find entries of the
/// neighbours; numbered by f, neighbours (of close values) are close in
/// memory.  This halved the stage on 500k vertices, with the same answer
/// (test_quality.cpp compares it with the plain union-find).
inline std::vector<double> maximum_persistence(const Renumbered_graph& graph, const std::vector<double>& g,
                                               const std::vector<Mesh_arrays::index>& sequence)
{
  typedef Mesh_arrays::index index;
  const index n = index(graph.vertex.size());
  std::vector<index> parent(n, -1), peak(n, -1), plateau(n, -1);
  auto find = [&](index x) {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<double> persistence(n, 0.);
  std::vector<index> roots;
  for(index v : sequence) {
    roots.clear();
    for(index k = graph.begin[v]; k < graph.begin[v + 1]; ++k) {
      const index u = graph.target[k];
      if(parent[u] == -1) continue;
      const index r = find(u);
      if(std::find(roots.begin(), roots.end(), r) == roots.end()) roots.push_back(r);
    }
    if(roots.empty()) { // a new maximum
      parent[v] = v, peak[v] = v, plateau[v] = v;
      persistence[v] = std::numeric_limits<double>::infinity();
      continue;
    }
    // The elder: the component of the highest peak (ties: lowest vertex index).
    index elder = roots[0];
    for(index r : roots) {
      const index p = peak[r], q = peak[elder];
      if(g[p] > g[q] || (g[p] == g[q] && graph.vertex[p] < graph.vertex[q])) elder = r;
    }
    for(index r : roots)
      if(r != elder) {
        persistence[peak[r]] = g[peak[r]] - g[v];
        parent[r] = elder;
      }
    parent[v] = elder;
    // v extends the plateau of its peak when it has the peak's value and joins no other component.
    if(roots.size() == 1 && g[v] == g[peak[elder]]) plateau[v] = peak[elder];
  }
  std::vector<double> out(n, 0.);
  for(index v = 0; v < n; ++v)
    if(plateau[v] != -1) out[v] = persistence[plateau[v]];
  return out;
}

/// `persistent_extrema` from the persistence of every vertex: one sort
/// serves both functions (the order of -f is that of f reversed).
inline std::vector<Mesh_arrays::index> persistent_extrema_by_union_find(const Mesh_arrays& a, const std::vector<double>& f,
                                                          double threshold)
{
  typedef Mesh_arrays::index index;
  const std::vector<index> order = decreasing_order(a, f);
  std::vector<index> down_order = reversed_order(f, order);
  const Renumbered_graph graph(a, order);
  const index n = index(order.size());
  std::vector<index> sequence(static_cast<std::size_t>(n));
  for(index i = 0; i < n; ++i) sequence[std::size_t(i)] = i;
  std::vector<double> g(static_cast<std::size_t>(n));
  for(index i = 0; i < n; ++i) g[std::size_t(i)] = f[std::size_t(graph.vertex[std::size_t(i)])];
  const std::vector<double> up = maximum_persistence(graph, g, sequence);
  for(index& v : down_order) v = graph.rank[std::size_t(v)];
  for(double& x : g) x = -x;
  const std::vector<double> down = maximum_persistence(graph, g, down_order);
  std::vector<index> e;
  for(index v : local_extrema(a, f)) {
    const std::size_t i = std::size_t(graph.rank[std::size_t(v)]);
    if(up[i] >= threshold || down[i] >= threshold) e.push_back(v);
  }
  return e;
}

/// The members of `members` (an extremal plateau of a maximum of g) that
/// the union-find of `maximum_persistence` attaches to the plateau's lowest
/// member p0, which carries the plateau's persistence: the members join in
/// increasing index (their value is equal, their outside neighbours come
/// later), a member that meets no earlier member starts its own component
/// (persistence 0: it meets p0's inside the plateau), one that meets two
/// components joins none.  By increasing index.
inline std::vector<Mesh_arrays::index> members_on_first_peak(const Mesh_arrays& a, const std::vector<double>& f,
                                                             std::vector<Mesh_arrays::index> members)
{
  typedef Mesh_arrays::index index;
  std::sort(members.begin(), members.end());
  const index m = index(members.size());
  std::vector<index> parent(m), roots, out;
  auto find = [&](index x) {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for(index i = 0; i < m; ++i) {
    const index v = members[i];
    roots.clear();
    for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
      const index u = a.target[*h];
      if(a.is_virtual(u) || f[u] != f[v] || u > v) continue; // an equal neighbour is a member
      const index r = find(index(std::lower_bound(members.begin(), members.end(), u) - members.begin()));
      if(std::find(roots.begin(), roots.end(), r) == roots.end()) roots.push_back(r);
    }
    // A root is its component's lowest member, its peak (the elder among equal values).
    const index elder = roots.empty() ? i : *std::min_element(roots.begin(), roots.end());
    for(index r : roots) parent[r] = elder;
    parent[i] = elder;
    if(roots.size() <= 1 && elder == 0) out.push_back(v);
  }
  return out;
}

/// A priority flood from an extremal plateau of f, earliest vertex of the
/// union-find's order of `maximum_persistence` first (g = sign f
/// decreasing, ties by increasing index): what the persistence test and the
/// caps share.  `mark`: per real vertex, the last flood (`stamp`) that
/// reached it.
class Elder_flood
{
public:
  typedef Mesh_arrays::index index;
  typedef std::pair<double, index> Entry; // (g, vertex)

  /// Whether x comes after y in the union-find's order.
  struct Later
  {
    bool operator()(const Entry& x, const Entry& y) const
    {
      return x.first != y.first ? x.first < y.first : x.second > y.second;
    }
  };
  static bool later(const Entry& x, const Entry& y) { return Later()(x, y); }

  Elder_flood(const Mesh_arrays& a, const std::vector<double>& f, double sign, const std::vector<index>& plateau,
              std::vector<index>& mark, index stamp)
    : a_(a), f_(f), sign_(sign), mark_(mark), stamp_(stamp)
  {
    const index p0 = *std::min_element(plateau.begin(), plateau.end());
    first_ = Entry{sign_ * f_[std::size_t(p0)], p0};
    for(index v : plateau) mark_[std::size_t(v)] = stamp_;
    for(index v : plateau) push_neighbours(v);
  }

  /// The plateau's lowest member p0, which carries its persistence.
  const Entry& first() const { return first_; }
  bool empty() const { return queue_.empty(); }
  Entry pop()
  {
    const Entry w = queue_.top();
    queue_.pop();
    return w;
  }
  void push_neighbours(index v)
  {
    for(const index* h = a_.out_halfedges_begin(v); h != a_.out_halfedges_end(v); ++h) {
      const index u = a_.target[*h];
      if(a_.is_virtual(u) || mark_[std::size_t(u)] == stamp_) continue;
      mark_[std::size_t(u)] = stamp_;
      queue_.emplace(sign_ * f_[std::size_t(u)], u);
    }
  }

private:
  const Mesh_arrays& a_;
  const std::vector<double>& f_;
  double sign_;
  std::vector<index>& mark_;
  index stamp_;
  Entry first_;
  std::priority_queue<Entry, std::vector<Entry>, Later> queue_; // top: the earliest
};

/// Whether the persistence of the extremal plateau `p` of f (as a maximum
/// of g = f, or of g = -f for a minimum), that of `maximum_persistence` at
/// its lowest member p0, is at least `threshold` > 0.  An `Elder_flood`
/// from the plateau: p0's component dies at the latest vertex flooded before
/// the first one earlier than p0 (the minimax path to an elder component),
/// so the flood stops there, or as soon as it is `threshold` below p0 (the
/// persistence can only grow), or when it has flooded the whole component
/// (p0 is its highest point).  Floods at most `budget` vertices (less what
/// it floods is taken from it); -1 when that is not enough.  `mark`: per
/// real vertex, the last flood that reached it.
inline int plateau_is_persistent(const Mesh_arrays& a, const std::vector<double>& f, const Extremal_plateau& p,
                                 double threshold, Mesh_arrays::index flood, std::vector<Mesh_arrays::index>& mark,
                                 std::size_t& budget)
{
  typedef Elder_flood::Entry Entry;
  Elder_flood queue(a, f, p.maximum ? 1. : -1., p.members, mark, flood);
  const Entry first = queue.first();
  // The latest vertex flooded so far, where p0's component would die now
  // (the plateau's outside neighbours all come after the plateau).
  Entry latest = first;
  while(!queue.empty()) {
    const Entry w = queue.pop();
    if(Elder_flood::later(first, w)) return first.first - latest.first >= threshold; // w is earlier than p0: p0 dies at latest
    if(Elder_flood::later(w, latest)) latest = w;
    if(first.first - latest.first >= threshold) return 1;
    if(budget == 0) return -1;
    --budget;
    queue.push_neighbours(w.second);
  }
  return 1; // p0 is the highest point of its component: infinite persistence
}

/// The local extrema of `local_extrema()` whose persistence (as a maximum
/// of f, or as a maximum of -f for a minimum) is at least `threshold`:
/// a bump of the surface makes a maximum of a distance function that dies
/// at a saddle only as far below it as the bump is high; a limb's tip rises
/// by the limb's length above the saddle where the limb joins the body.
///
/// Why floods: the persistence of every vertex (`maximum_persistence`, a
/// sort and two union-finds over the mesh) was the largest part of the
/// feature-point stage, and only the extrema's is needed, and only whether
/// it reaches the threshold: a flood from each extremum stops a threshold
/// below it or at its saddle, a few vertices for a bump, a cap for a tip.
/// The union-find answers when the floods would visit more than
/// `flood_budget` vertices (default: a quarter of the mesh); both give the
/// same answer (test_quality.cpp compares them).  Only the plateaus that
/// `keep` (a predicate on `Extremal_plateau`) accepts are tested, and only
/// their members returned: the sum's maxima near an unpaired extremum are a
/// few of its many plateaus (`crossed_by_sum`).  By increasing index.
template <class Keep>
std::vector<Mesh_arrays::index> persistent_extrema_if(const Mesh_arrays& a, const std::vector<double>& f,
                                                      double threshold, const Keep& keep,
                                                      std::size_t flood_budget = std::size_t(-1))
{
  typedef Mesh_arrays::index index;
  const index n = a.number_of_real_vertices;
  std::vector<Extremal_plateau> plateaus = extremal_plateaus(a, f);
  plateaus.erase(std::remove_if(plateaus.begin(), plateaus.end(), [&](const Extremal_plateau& p) { return !keep(p); }),
                 plateaus.end());
  std::vector<index> e;
  if(!(threshold > 0.)) { // every persistence is at least 0
    for(const Extremal_plateau& p : plateaus) e.insert(e.end(), p.members.begin(), p.members.end());
    std::sort(e.begin(), e.end());
    return e;
  }
  std::size_t budget = flood_budget == std::size_t(-1) ? std::size_t(n) / 4 : flood_budget;
  std::vector<index> mark(static_cast<std::size_t>(n), -1);
  for(std::size_t k = 0; k < plateaus.size(); ++k) {
    const int persistent = plateau_is_persistent(a, f, plateaus[k], threshold, index(k), mark, budget);
    if(persistent == -1) { // the union-find, then only the kept plateaus' members
      std::vector<char> kept(static_cast<std::size_t>(n), 0);
      for(const Extremal_plateau& p : plateaus)
        for(index v : p.members) kept[std::size_t(v)] = 1;
      e = persistent_extrema_by_union_find(a, f, threshold);
      e.erase(std::remove_if(e.begin(), e.end(), [&](index v) { return !kept[std::size_t(v)]; }), e.end());
      return e;
    }
    if(persistent == 1) {
      const std::vector<index> on_peak = members_on_first_peak(a, f, plateaus[k].members);
      e.insert(e.end(), on_peak.begin(), on_peak.end());
    }
  }
  std::sort(e.begin(), e.end());
  return e;
}

/// `persistent_extrema_if` over every extremal plateau.
inline std::vector<Mesh_arrays::index> persistent_extrema(const Mesh_arrays& a, const std::vector<double>& f,
                                                          double threshold, std::size_t flood_budget = std::size_t(-1))
{
  return persistent_extrema_if(a, f, threshold, [](const Extremal_plateau&) { return true; }, flood_budget);
}

/// The caps of extrema of one function `f`, by priority floods that share
/// their marks (`Extrema_crossing::epsilon_ball_or_cap`).
class Extremum_caps
{
public:
  typedef Mesh_arrays::index index;

  Extremum_caps(const Mesh_arrays& a, const std::vector<double>& f)
    : a_(a), f_(f), mark_(std::size_t(a.number_of_real_vertices), -1)
  {}

  /// The cap of the local extremum `v` of f (a vertex of an extremal
  /// plateau): the vertices of the component of {g > g(s)} that holds v,
  /// where g = f for a maximum, -f for a minimum, and s is the saddle where
  /// the component of v's plateau meets an elder one (the elder rule of
  /// `maximum_persistence`, ties by index); the whole connected component
  /// for the highest maximum.  A priority flood from the plateau, earliest
  /// vertex of the union-find's order first: it passes the saddle, then
  /// climbs the elder's side until it meets a vertex earlier than the
  /// plateau; the cap is what it flooded before the saddle.  O(c log c) for
  /// a cap of c vertices.  Unordered.
  std::vector<index> cap(index v)
  {
    ++flood_;
    // The plateau of v: its connected vertices of equal value.
    std::vector<index> flooded(1, v);
    mark_[std::size_t(v)] = flood_;
    double sign = 0.;
    for(std::size_t i = 0; i < flooded.size(); ++i)
      for(const index* h = a_.out_halfedges_begin(flooded[i]); h != a_.out_halfedges_end(flooded[i]); ++h) {
        const index u = a_.target[*h];
        if(a_.is_virtual(u)) continue;
        if(f_[std::size_t(u)] == f_[std::size_t(v)]) {
          if(mark_[std::size_t(u)] != flood_) mark_[std::size_t(u)] = flood_, flooded.push_back(u);
        } else if(sign == 0.) {
          sign = f_[std::size_t(u)] < f_[std::size_t(v)] ? 1. : -1.;
        }
      }
    if(sign == 0.) return flooded; // a component of equal values
    typedef Elder_flood::Entry Entry;
    Elder_flood queue(a_, f_, sign, flooded, mark_, flood_);
    const Entry first = queue.first();
    Entry latest = first;
    std::size_t before_saddle = flooded.size();
    while(!queue.empty()) {
      const Entry w = queue.pop();
      if(Elder_flood::later(first, w)) { // an elder: the plateau died at `latest`
        flooded.resize(before_saddle);
        return flooded;
      }
      if(Elder_flood::later(w, latest)) latest = w, before_saddle = flooded.size();
      flooded.push_back(w.second);
      queue.push_neighbours(w.second);
    }
    return flooded; // the highest point of its component
  }

private:
  const Mesh_arrays& a_;
  const std::vector<double>& f_;
  std::vector<index> mark_;
  index flood_ = -1;
};

/// The positions i in `e1` of the extrema of fg1 (not yet candidates:
/// `crossed[i]` is 0) that an extremum `e2` of fg2 lies in the cap of, while
/// e1[i] lies in e2's cap (`Extrema_crossing::epsilon_ball_or_cap`): both are
/// extremities of the same part of the shape.  The caps are flooded only from
/// the extrema left over by the epsilon test.
inline std::vector<std::size_t> crossed_by_caps(const Mesh_arrays& a, const std::vector<double>& fg1,
                                                const std::vector<double>& fg2,
                                                const std::vector<Mesh_arrays::index>& e1,
                                                const std::vector<Mesh_arrays::index>& e2,
                                                const std::vector<char>& crossed)
{
  typedef Mesh_arrays::index index;
  const std::size_t n = std::size_t(a.number_of_real_vertices);
  std::vector<index> slot(n, -1); // position in e2
  for(std::size_t k = 0; k < e2.size(); ++k) slot[std::size_t(e2[k])] = index(k);
  Extremum_caps caps1(a, fg1), caps2(a, fg2);
  // Caps nest (a younger extremum's lies in an elder's), so one e2's cap can
  // be asked for by several e1: each is flooded once.
  std::vector<std::vector<index> > cap2(e2.size());
  std::vector<char> flooded2(e2.size(), 0);
  std::vector<std::size_t> out;
  for(std::size_t i = 0; i < e1.size(); ++i) {
    if(crossed[i]) continue;
    const std::vector<index> cap1 = caps1.cap(e1[i]);
    bool both = false;
    for(index w : cap1) {
      const index k = slot[std::size_t(w)];
      if(k < 0) continue;
      if(!flooded2[std::size_t(k)]) cap2[std::size_t(k)] = caps2.cap(w), flooded2[std::size_t(k)] = 1;
      both = std::find(cap2[std::size_t(k)].begin(), cap2[std::size_t(k)].end(), e1[i]) != cap2[std::size_t(k)].end();
      if(both) break;
    }
    if(both) out.push_back(i);
  }
  return out;
}

/// Whether the hill of `f` at its maximum `v`, the component of {f >= f(v) -
/// depth} that holds v, lies within `limit` of v (`to_v`: the distances from
/// v, bounded at `limit` or beyond).  The flood stops at the first vertex
/// outside: O(hill).  `mark` is all 0 on entry and on return.
inline bool hill_within(const Mesh_arrays& a, const std::vector<double>& f, Mesh_arrays::index v, double depth,
                        const std::vector<double>& to_v, double limit, std::vector<char>& mark)
{
  typedef Mesh_arrays::index index;
  const double floor = f[std::size_t(v)] - depth;
  std::vector<index> stack(1, v), seen(1, v);
  mark[std::size_t(v)] = 1;
  bool inside = true;
  while(inside && !stack.empty()) {
    const index x = stack.back();
    stack.pop_back();
    inside = to_v[std::size_t(x)] < limit;
    for(const index* h = a.out_halfedges_begin(x); inside && h != a.out_halfedges_end(x); ++h) {
      const index y = a.target[*h];
      if(a.is_virtual(y) || mark[std::size_t(y)] || !(f[std::size_t(y)] >= floor)) continue;
      mark[std::size_t(y)] = 1;
      seen.push_back(y);
      stack.push_back(y);
    }
  }
  for(index x : seen) mark[std::size_t(x)] = 0;
  return inside;
}

/// `Extrema_crossing::epsilon_ball_cap_or_sum`: the persistent maxima of
/// (fg1 + fg2) / 2 within 2 epsilon of an extremum the crossing left
/// unpaired, an `e1` that is not a candidate (`paired1[i]` is 0) or an `e2`
/// that crosses no `e1` (within epsilon or by caps); by decreasing sum, ties
/// by index.  Persistence `sum_persistence_factor` times `persistence`
/// whatever the extrema's rule: the sum is constant along a geodesic between
/// the two ends, and its 1-ring maxima there are rounding.  And a maximum is
/// kept only when its hill down to `persistence` below it lies within 2
/// epsilon of it (`hill_within`): on a round body the sum is nearly constant
/// along the arc between the far-side extrema of the two distances (on a
/// sphere exactly: d(a, x) + d(b, x) is the same all along it), so the
/// maxima it has there are bumps on a ridge whose hill is the ridge, where
/// at the end of a stub the hill is the stub's end.  `radius` bounds the
/// queries: the largest epsilon times a component's diameter.
template <class Distance>
std::vector<Mesh_arrays::index> crossed_by_sum(const Mesh_arrays& a, const std::vector<Mesh_arrays::index>& comp,
                                               const Distance& dist, const Crossed_extrema& r,
                                               const std::vector<Mesh_arrays::index>& e1,
                                               const std::vector<Mesh_arrays::index>& e2,
                                               const std::vector<char>& paired1, double epsilon, double radius,
                                               double persistence)
{
  typedef Mesh_arrays::index index;
  const index n = a.number_of_real_vertices;
  // The e2 that cross an e1, seen from the e2 side.
  std::vector<double> to_e1;
  dist(e1, to_e1, radius);
  std::vector<char> paired2(e2.size(), 0);
  for(std::size_t k = 0; k < e2.size(); ++k)
    paired2[k] = to_e1[std::size_t(e2[k])] < epsilon * r.diameter[std::size_t(comp[std::size_t(e2[k])])];
  for(std::size_t k : crossed_by_caps(a, r.fg2, r.fg1, e2, e1, paired2)) paired2[k] = 1;
  std::vector<index> unpaired;
  for(std::size_t i = 0; i < e1.size(); ++i)
    if(!paired1[i]) unpaired.push_back(e1[i]);
  for(std::size_t k = 0; k < e2.size(); ++k)
    if(!paired2[k]) unpaired.push_back(e2[k]);
  if(unpaired.empty()) return {};

  std::vector<double> sum(static_cast<std::size_t>(n));
  for(index v = 0; v < n; ++v) sum[std::size_t(v)] = 0.5 * (r.fg1[std::size_t(v)] + r.fg2[std::size_t(v)]);
  std::vector<double> to_unpaired;
  dist(unpaired, to_unpaired, 2. * radius);
  auto limit_of = [&](index v) { return 2. * epsilon * r.diameter[std::size_t(comp[std::size_t(v)])]; };
  auto near = [&](index v) { return to_unpaired[std::size_t(v)] < limit_of(v); };
  // Only the maxima near an unpaired extremum are tested for persistence:
  // the sum is level along the geodesic between the diameter's ends and on
  // a round body's far side, so its plateaus are many, and testing them all
  // fell back to the union-find over the whole mesh (0.3 s of the 1M-face
  // star's 0.7 s feature-point stage).
  const std::vector<index> tops =
    persistent_extrema_if(a, sum, sum_persistence_factor * persistence, [&](const Extremal_plateau& p) {
      return p.maximum && std::any_of(p.members.begin(), p.members.end(), near);
    });
  std::vector<index> out;
  std::vector<char> mark;
  std::vector<double> to_v;
  for(index v : tops) {
    if(!near(v)) continue;
    const double limit = limit_of(v);
    mark.resize(std::size_t(n), 0);
    dist(std::vector<index>(1, v), to_v, limit);
    if(hill_within(a, sum, v, persistence, to_v, limit, mark)) out.push_back(v);
  }
  std::sort(out.begin(), out.end(), [&](index x, index y) {
    return sum[std::size_t(x)] != sum[std::size_t(y)] ? sum[std::size_t(x)] > sum[std::size_t(y)] : x < y;
  });
  return out;
}

/// SPEC section 1 steps 1-2 on indices.  `dist` is a `VertexDistancePolicy`.
template <class Distance>
Crossed_extrema crossed_extrema_on_indices(const Mesh_arrays& a, const std::vector<Mesh_arrays::index>& comp,
                                           Mesh_arrays::index nc, const Distance& dist,
                                           double epsilon, int diameter_iterations,
                                           Extrema_rule rule = Extrema_rule::persistent,
                                           double persistence = -1.,
                                           Extrema_crossing crossing = Extrema_crossing::epsilon_ball_cap_or_sum)
{
  typedef Mesh_arrays::index index;
  const index n = a.number_of_real_vertices;
  Crossed_extrema r;

  // 1. Diameter by repeated double sweep, in every component at once (the
  //    distance of a vertex is the one to the source of its own component).
  //    The sweep starts from the vertex farthest from its component's
  //    centroid, already a peripheral vertex, taken as the first end point
  //    a: the result of a double sweep depends on its start, and this one is
  //    the same under any numbering of the vertices and any rotation,
  //    translation or scaling (ties: lowest index).
  //    The double sweep is exact on trees only: on a prolate spheroid started
  //    on its equator it stalls on two antipodal equator points.  When it is
  //    stable we probe from the vertex farthest from both end points (there:
  //    a tip; its distance is min(d_a, d_b), no query needed) and continue
  //    from there if that gives a longer path.  Usually three queries.
  std::vector<index> va(nc, -1);
  {
    std::vector<Vec3> centroid(nc, Vec3{{0., 0., 0.}});
    std::vector<double> count(nc, 0.);
    for(index v = 0; v < n; ++v) {
      for(int k = 0; k < 3; ++k) centroid[comp[v]][k] += a.point[v][k];
      count[comp[v]] += 1.;
    }
    std::vector<double> far(nc, -1.);
    for(index v = 0; v < n; ++v) {
      const Vec3& c = centroid[comp[v]];
      double d = 0.;
      for(int k = 0; k < 3; ++k) {
        const double x = a.point[v][k] - c[k] / count[comp[v]];
        d += x * x;
      }
      if(d > far[comp[v]]) far[comp[v]] = d, va[comp[v]] = v;
    }
  }
  std::vector<double> da, db, dp;
  dist(va, da);
  std::vector<index> vb = farthest_per_component(da, comp, nc);
  dist(vb, db);
  auto longer_than = [&](const std::vector<double>& d, const std::vector<index>& far) {
    std::vector<char> l(nc, 0);
    for(index c = 0; c < nc; ++c) l[c] = d[far[c]] > da[vb[c]] * (1. + 1e-12);
    return l;
  };
  auto any = [](const std::vector<char>& l) { return std::find(l.begin(), l.end(), 1) != l.end(); };
  for(int it = 0; it < diameter_iterations; ++it) {
    // Where the eccentricity of b exceeds d(a, b), continue with (b, c).
    std::vector<index> vc = farthest_per_component(db, comp, nc);
    std::vector<char> longer = longer_than(db, vc);
    if(!any(longer)) {
      // Stable: probe from p, the vertex farthest from both a and b.
      dp.resize(n);
      for(index v = 0; v < n; ++v) dp[v] = std::min(da[v], db[v]);
      const std::vector<index> vp = farthest_per_component(dp, comp, nc);
      dist(vp, dp);
      vc = farthest_per_component(dp, comp, nc);
      longer = longer_than(dp, vc);
      if(!any(longer)) break;
      // Where longer, (b, c) becomes (p, c): b and its distances are p's.
      for(index c = 0; c < nc; ++c)
        if(longer[c]) vb[c] = vp[c];
      for(index v = 0; v < n; ++v)
        if(longer[comp[v]]) db[v] = dp[v];
    }
    for(index v = 0; v < n; ++v)
      if(longer[comp[v]]) da[v] = db[v];
    for(index c = 0; c < nc; ++c)
      if(longer[c]) va[c] = vb[c], vb[c] = vc[c];
    dist(vb, db);
  }
  r.vs1 = va, r.vs2 = vb;
  r.diameter.resize(nc);
  for(index c = 0; c < nc; ++c) r.diameter[c] = da[vb[c]];

  // 2. Normalised distance functions and their local extrema.
  std::vector<double> max1(nc, 0.), max2(nc, 0.);
  for(index v = 0; v < n; ++v) max1[comp[v]] = std::max(max1[comp[v]], da[v]), max2[comp[v]] = std::max(max2[comp[v]], db[v]);
  r.fg1.resize(n), r.fg2.resize(n);
  for(index v = 0; v < n; ++v) {
    r.fg1[v] = max1[comp[v]] > 0. ? da[v] / max1[comp[v]] : 0.;
    r.fg2[v] = max2[comp[v]] > 0. ? db[v] / max2[comp[v]] : 0.;
  }
  if(persistence < 0.) persistence = default_persistence_factor * epsilon;
  const std::vector<index> e1 = rule == Extrema_rule::literal ? local_extrema(a, r.fg1)
                                                              : persistent_extrema(a, r.fg1, persistence);
  const std::vector<index> e2 = rule == Extrema_rule::literal ? local_extrema(a, r.fg2)
                                                              : persistent_extrema(a, r.fg2, persistence);

  // Normalised geodesic distance: divided by the component's diameter.  One
  // bounded query finds which e1 have an e2 within epsilon.
  double radius = 0.;
  for(double D : r.diameter) radius = std::max(radius, epsilon * D);
  std::vector<double> to_e2;
  dist(e2, to_e2, radius);
  std::vector<index> candidates;
  std::vector<char> crossed(e1.size(), 0);
  for(std::size_t i = 0; i < e1.size(); ++i)
    if(to_e2[e1[i]] < epsilon * r.diameter[comp[e1[i]]]) candidates.push_back(e1[i]), crossed[i] = 1;
  std::vector<index> by_sum;
  if(crossing != Extrema_crossing::epsilon_ball) {
    std::vector<char> paired = crossed;
    for(std::size_t i : crossed_by_caps(a, r.fg1, r.fg2, e1, e2, crossed)) candidates.push_back(e1[i]), paired[i] = 1;
    if(crossing == Extrema_crossing::epsilon_ball_cap_or_sum)
      by_sum = crossed_by_sum(a, comp, dist, r, e1, e2, paired, epsilon, radius, persistence);
  }

  // 3. Greedy acceptance by decreasing fg2, ties by index (SPEC resolution):
  //    a candidate is rejected when an accepted point lies within epsilon.
  //    Components do not interact, so each round accepts, in every component
  //    at once, its first candidate not yet decided, and one multi-source
  //    bounded query from all of them blocks what they cover: the rounds are
  //    as many as the most points a component accepts, not as many as all
  //    the points (100k small components: 2 rounds, not 200k queries).
  std::sort(candidates.begin(), candidates.end(), [&](index x, index y) {
    return r.fg2[x] != r.fg2[y] ? r.fg2[x] > r.fg2[y] : x < y;
  });
  std::vector<char> blocked(n, 0);
  auto accept = [&](const std::vector<index>& ordered) {
    std::vector<std::vector<index> > of(nc); // candidates per component, in acceptance order
    for(index v : ordered) of[comp[v]].push_back(v);
    std::vector<std::size_t> next(nc, 0);
    std::vector<double> around;
    std::vector<index> accepted_now, active;
    for(index c = 0; c < nc; ++c)
      if(!of[c].empty()) active.push_back(c);
    while(!active.empty()) {
      accepted_now.clear();
      double round_radius = 0.;
      for(index c : active) {
        while(next[c] < of[c].size() && blocked[of[c][next[c]]]) ++next[c];
        if(next[c] == of[c].size()) continue;
        accepted_now.push_back(of[c][next[c]++]);
        round_radius = std::max(round_radius, epsilon * r.diameter[c]);
      }
      if(accepted_now.empty()) break;
      r.points.insert(r.points.end(), accepted_now.begin(), accepted_now.end());
      dist(accepted_now, around, round_radius);
      std::vector<index> still;
      for(index c : active) {
        const double rc = epsilon * r.diameter[c];
        for(std::size_t i = next[c]; i < of[c].size(); ++i)
          if(around[of[c][i]] < rc) blocked[of[c][i]] = 1;
        if(next[c] < of[c].size()) still.push_back(c);
      }
      active.swap(still);
    }
  };
  accept(candidates);
  // The sum's maxima come after every crossed candidate (by decreasing
  // sum), and none within epsilon of a point already accepted.
  if(!by_sum.empty()) {
    if(!r.points.empty()) {
      std::vector<double> near;
      dist(r.points, near, radius);
      for(index v : by_sum)
        if(near[v] < epsilon * r.diameter[comp[v]]) blocked[v] = 1;
    }
    accept(by_sum);
  }
  // Acceptance order within each component is kept; across components the
  // points come round by round: put them back in the order of the
  // sequential rule (by decreasing fg2, ties by index).
  std::sort(r.points.begin(), r.points.end(), [&](index x, index y) {
    return r.fg2[x] != r.fg2[y] ? r.fg2[x] > r.fg2[y] : x < y;
  });

  // A component always gets its diameter end points if nothing else.
  std::vector<char> has(nc, 0);
  for(index v : r.points) has[comp[v]] = 1;
  for(index c = 0; c < nc; ++c)
    if(!has[c]) {
      r.points.push_back(r.vs1[c]);
      if(r.vs2[c] != r.vs1[c]) r.points.push_back(r.vs2[c]);
    }
  return r;
}

inline void check_epsilon(double epsilon)
{
  if(!(epsilon > 0. && epsilon < 1.)) {
    std::ostringstream os;
    os << "epsilon must lie in (0, 1), got " << epsilon;
    throw Bad_input(Input_problem::invalid_parameter, os.str());
  }
}

/// A persistence threshold in [0, 1] (the normalised units of fg1, fg2); -1: the default.
inline void check_persistence(double persistence)
{
  if(!(persistence <= 1.) || (persistence < 0. && persistence != -1.)) {
    std::ostringstream os;
    os << "extrema_persistence must lie in [0, 1], got " << persistence;
    throw Bad_input(Input_problem::invalid_parameter, os.str());
  }
}

inline void check_diameter_iterations(int iterations)
{
  if(iterations < 0)
    throw Bad_input(Input_problem::invalid_parameter,
                    "diameter_iterations must be >= 0, got " + std::to_string(iterations));
}

} // namespace internal

/// \ingroup PkgReebSkeletonFeaturePoints
/// Writes to `out` the feature points of `tm`: vertices near which a local
/// extremum of the distance from each end of the mesh's geodesic diameter
/// falls within the normalised distance `epsilon` (Tierny et al. 2006, 4.1).
/// Works per connected component.  The points are written in acceptance
/// order (decreasing distance from the second diameter end point).
///
/// Named parameters: `distance_policy` (a `VertexDistancePolicy` bound to
/// `tm`; default `Edge_dijkstra_distance`), `epsilon` (default 0.05),
/// `diameter_iterations` (rounds of double sweeps and probes, default 8),
/// `extrema_rule` (`Extrema_rule::persistent`, default, or `literal`, the
/// paper's 1-ring extrema), `extrema_persistence` (the persistence a
/// persistent extremum needs, in [0, 1], as a fraction of the largest
/// distance; default 0.2 `epsilon`), `extrema_crossing`
/// (`Extrema_crossing::epsilon_ball_cap_or_sum`, default, `epsilon_ball_or_cap`,
/// or `epsilon_ball`, SPEC 1.2 as resolved), `vertex_point_map`.
template <class TriangleMesh, class OutputIterator,
          class NamedParameters = parameters::Default_named_parameters>
OutputIterator crossed_extrema_feature_points(const TriangleMesh& tm, OutputIterator out,
                                              const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const double epsilon = choose_parameter(get_parameter(np, internal_np::epsilon), 0.05);
  const int iterations = choose_parameter(get_parameter(np, internal_np::diameter_iterations), 8);
  const Extrema_rule rule = choose_parameter(get_parameter(np, internal_np::extrema_rule), Extrema_rule::persistent);
  const double persistence = choose_parameter(get_parameter(np, internal_np::extrema_persistence), -1.);
  const Extrema_crossing crossing =
    choose_parameter(get_parameter(np, internal_np::extrema_crossing), Extrema_crossing::epsilon_ball_cap_or_sum);
  internal::check_epsilon(epsilon);
  internal::check_diameter_iterations(iterations);
  internal::check_persistence(persistence);
  check_input(tm, np);
  const Indexed_mesh<TriangleMesh> mesh(tm, np);
  const internal::Crossed_extrema r = internal::with_distance(mesh, np, [&](const auto& dist) {
    return internal::crossed_extrema_on_indices(mesh.arrays(), mesh.components(), mesh.number_of_components(),
                                                dist, epsilon, iterations, rule, persistence, crossing);
  });
  for(auto v : r.points) *out++ = mesh.vertex(v);
  return out;
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_FEATURE_POINTS_CROSSED_EXTREMA_FEATURE_POINTS_H
