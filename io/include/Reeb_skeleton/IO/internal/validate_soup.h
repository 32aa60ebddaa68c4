// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Checks that a polygon soup read from a file describes a triangle mesh that
// a halfedge data structure can hold, and orients its faces consistently.
// Every failure names the first offending vertex or face in file order.

#ifndef REEB_SKELETON_IO_INTERNAL_VALIDATE_SOUP_H
#define REEB_SKELETON_IO_INTERNAL_VALIDATE_SOUP_H

#include <Reeb_skeleton/exceptions.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace Reeb_skeleton {
namespace IO {
namespace internal {

typedef std::array<std::size_t, 3> Soup_triangle;

// "(and 3 more faces)" when a problem occurs more than once.
inline std::string and_more(std::size_t count, const char* what)
{
  if(count <= 1)
    return std::string();
  return " (and " + std::to_string(count - 1) + " more " + what + ")";
}

[[noreturn]] inline void soup_fail(Input_problem p, const std::string& path, const std::string& what)
{
  throw Bad_input(p, path + ": " + what);
}

// Union-find with path halving; small and good enough here.  32-bit
// entries: the corners of a soup fit, and half the memory is half the page
// faults, which dominate on large files.
struct Union_find
{
  std::vector<std::uint32_t> parent;
  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::uint32_t(0)); }
  std::size_t find(std::size_t x)
  {
    while(parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  }
  void unite(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if(a != b)
      parent[std::max(a, b)] = std::uint32_t(std::min(a, b));
  }
};

/// A corner of a soup as the edge it starts: corner c = 3f+k runs from
/// vertex k of face f to vertex k+1; (lo, hi) is the unordered edge.
/// 32 bits: see Union_find.
struct Soup_half_edge
{
  std::uint32_t lo, hi, corner;
};

/// The corners of `tris`, grouped by their unordered edge (lo, then hi, then
/// corner), in O(n log d): bucketed by the smaller vertex, then sorted within
/// the buckets, so that a vertex of high valence costs no more than its share.
inline std::vector<Soup_half_edge> sorted_half_edges(const std::vector<Soup_triangle>& tris, std::size_t nv)
{
  std::vector<Soup_half_edge> halves(3 * tris.size());
  std::vector<std::size_t> start(nv + 1, 0);
  for(const Soup_triangle& t : tris)
    for(std::size_t k = 0; k < 3; ++k)
      ++start[std::min(t[k], t[(k + 1) % 3]) + 1];
  for(std::size_t v = 0; v < nv; ++v)
    start[v + 1] += start[v];
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for(std::size_t f = 0; f < tris.size(); ++f)
    for(std::size_t k = 0; k < 3; ++k) {
      const std::size_t a = tris[f][k], b = tris[f][(k + 1) % 3];
      halves[fill[std::min(a, b)]++] =
        Soup_half_edge{std::uint32_t(std::min(a, b)), std::uint32_t(std::max(a, b)), std::uint32_t(3 * f + k)};
    }
  for(std::size_t v = 0; v < nv; ++v)
    std::sort(halves.begin() + std::ptrdiff_t(start[v]), halves.begin() + std::ptrdiff_t(start[v + 1]),
              [](const Soup_half_edge& x, const Soup_half_edge& y) {
                return x.hi != y.hi ? x.hi < y.hi : x.corner < y.corner;
              });
  return halves;
}

/// The checks of a soup that need no adjacency: a face, indices that exist,
/// triangles, finite coordinates, no degenerate face, no isolated vertex.
/// Returns the triangles as read.
template <class Point, class PolygonRange>
std::vector<Soup_triangle> checked_soup_triangles(const std::vector<Point>& points, const PolygonRange& polygons,
                                                  const std::string& path)
{
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  const std::size_t nv = points.size(), nf = polygons.size();

  if(nf == 0)
    soup_fail(Input_problem::empty_mesh, path,
              "the file has no face" + (nv == 0 ? std::string(" and no vertex") : " (" + std::to_string(nv) + " vertices)"));

  if(3 * nf >= std::size_t(0xFFFFFFFFu) || nv >= std::size_t(0xFFFFFFFFu))
    soup_fail(Input_problem::unreadable_file, path, "more than 2^32 corners or vertices: too large for this reader");

  // Parse-level: indices must exist.  (CGAL 5.5's OBJ reader lets index n+1 and 0 through.)
  for(std::size_t f = 0; f < nf; ++f)
    for(std::size_t v : polygons[f])
      if(v >= nv)
        soup_fail(Input_problem::unreadable_file, path,
                  "face " + std::to_string(f) + " refers to vertex " + std::to_string(v) + ", but the file has " +
                  std::to_string(nv) + " vertices (numbered from 0)");

  {
    std::size_t count = 0, first = 0;
    for(std::size_t f = 0; f < nf; ++f)
      if(polygons[f].size() != 3 && count++ == 0)
        first = f;
    if(count > 0)
      soup_fail(Input_problem::non_triangle_face, path,
                "face " + std::to_string(first) + " has " + std::to_string(polygons[first].size()) +
                " vertices" + and_more(count, "faces that are not triangles"));
  }

  {
    std::size_t count = 0, first = 0;
    for(std::size_t v = 0; v < nv; ++v) {
      const Point& p = points[v];
      const bool finite = std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y())) &&
                          std::isfinite(CGAL::to_double(p.z()));
      if(!finite && count++ == 0)
        first = v;
    }
    if(count > 0) {
      std::ostringstream os;
      os << "vertex " << first << " has coordinates (" << CGAL::to_double(points[first].x()) << " "
         << CGAL::to_double(points[first].y()) << " " << CGAL::to_double(points[first].z()) << ")"
         << and_more(count, "vertices");
      soup_fail(Input_problem::non_finite_coordinate, path, os.str());
    }
  }

  std::vector<Soup_triangle> tris(nf);
  for(std::size_t f = 0; f < nf; ++f)
    std::copy(polygons[f].begin(), polygons[f].end(), tris[f].begin());

  {
    typename Kernel::Collinear_3 collinear = Kernel().collinear_3_object();
    std::size_t count = 0, first = 0;
    for(std::size_t f = 0; f < nf; ++f) {
      const Soup_triangle& t = tris[f];
      const bool bad = t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
                       collinear(points[t[0]], points[t[1]], points[t[2]]);
      if(bad && count++ == 0)
        first = f;
    }
    if(count > 0) {
      const Soup_triangle& t = tris[first];
      const std::string vs = std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]);
      const bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
      soup_fail(Input_problem::degenerate_face, path,
                "face " + std::to_string(first) + " (" + vs + ") " +
                (repeated ? "repeats a vertex" : "has zero area: its vertices are collinear") +
                and_more(count, "degenerate faces"));
    }
  }

  {
    std::vector<char> used(nv, 0);
    for(const Soup_triangle& t : tris)
      used[t[0]] = used[t[1]] = used[t[2]] = 1;
    const std::size_t count = std::size_t(std::count(used.begin(), used.end(), char(0)));
    if(count > 0) {
      const std::size_t first = std::size_t(std::find(used.begin(), used.end(), char(0)) - used.begin());
      soup_fail(Input_problem::isolated_vertex, path,
                "vertex " + std::to_string(first) + " belongs to no face" + and_more(count, "isolated vertices"));
    }
  }

  return tris;
}

/// Pairs the edges of the checked triangles `tris` of a soup of `nv`
/// vertices, rejects non-manifold edges and vertices and non-orientable
/// surfaces, and orients every face consistently with its neighbours.
/// Returns the number of faces whose vertex order was reversed (faces keep
/// their index and first vertex).
inline std::size_t orient_soup_triangles(std::vector<Soup_triangle>& tris, std::size_t nv, const std::string& path)
{
  const std::size_t nf = tris.size();
  std::size_t reoriented = 0;
  const std::vector<Soup_half_edge> halves = sorted_half_edges(tris, nv);

  {
    std::size_t count = 0;
    std::size_t first_begin = 0, first_end = 0;
    for(std::size_t i = 0; i < halves.size();) {
      std::size_t j = i;
      while(j < halves.size() && halves[j].lo == halves[i].lo && halves[j].hi == halves[i].hi)
        ++j;
      if(j - i > 2 && count++ == 0) {
        first_begin = i;
        first_end = j;
      }
      i = j;
    }
    if(count > 0) {
      std::string faces;
      for(std::size_t i = first_begin; i < first_end; ++i)
        faces += (i == first_begin ? "" : " ") + std::to_string(halves[i].corner / 3);
      soup_fail(Input_problem::non_manifold_edge, path,
                "edge (" + std::to_string(halves[first_begin].lo) + " " + std::to_string(halves[first_begin].hi) +
                ") is shared by " + std::to_string(first_end - first_begin) + " faces (" + faces + ")" +
                and_more(count, "non-manifold edges"));
    }
  }

  // Interior edges as pairs of corners.  Two faces agree on orientation when
  // they run through their shared edge in opposite directions.
  struct Interior { std::uint32_t c1, c2; bool same_direction; };
  std::vector<Interior> interior;
  interior.reserve(halves.size() / 2);
  // Up to three neighbours per face: (face, must flip relative to it).
  std::vector<std::array<std::pair<std::uint32_t, bool>, 3> > adjacent(nf);
  std::vector<unsigned char> degree(nf, 0);
  for(std::size_t i = 0; i + 1 < halves.size(); ++i) {
    if(halves[i].lo != halves[i + 1].lo || halves[i].hi != halves[i + 1].hi)
      continue;
    const std::uint32_t c1 = halves[i].corner, c2 = halves[i + 1].corner;
    const bool same = tris[c1 / 3][c1 % 3] == tris[c2 / 3][c2 % 3];
    interior.push_back(Interior{c1, c2, same});
    adjacent[c1 / 3][degree[c1 / 3]++] = std::make_pair(c2 / 3, same);
    adjacent[c2 / 3][degree[c2 / 3]++] = std::make_pair(c1 / 3, same);
    ++i;
  }

  // Orientation, one component at a time from its smallest face, by BFS.
  // Components keep the orientation of the majority of their faces.  The
  // flips are applied last: the fan check below reads the corners as read.
  std::vector<int> flip(nf, -1);
  {
    std::vector<std::size_t> queue, component;
    for(std::size_t seed = 0; seed < nf; ++seed) {
      if(flip[seed] >= 0)
        continue;
      flip[seed] = 0;
      queue.assign(1, seed);
      component.clear();
      for(std::size_t q = 0; q < queue.size(); ++q) {
        const std::size_t f = queue[q];
        component.push_back(f);
        for(std::size_t n = 0; n < degree[f]; ++n) {
          const std::pair<std::uint32_t, bool>& a = adjacent[f][n];
          const int wanted = flip[f] ^ int(a.second);
          if(flip[a.first] < 0) {
            flip[a.first] = wanted;
            queue.push_back(a.first);
          } else if(flip[a.first] != wanted) {
            soup_fail(Input_problem::non_orientable, path,
                      "faces " + std::to_string(std::min<std::size_t>(f, a.first)) + " and " +
                      std::to_string(std::max<std::size_t>(f, a.first)) +
                      " cannot be oriented consistently with their neighbours: the surface is not "
                      "orientable (a Moebius strip or a Klein bottle), a halfedge mesh cannot hold it");
          }
        }
      }
      std::size_t flipped = 0;
      for(std::size_t f : component)
        flipped += std::size_t(flip[f]);
      if(2 * flipped > component.size())
        for(std::size_t f : component)
          flip[f] ^= 1;
    }
  }

  // Fans: the corners of a vertex joined across interior edges.  One class
  // per vertex or the vertex is pinched (a bow-tie).
  {
    Union_find fans(3 * nf);
    for(const Interior& e : interior) {
      // Corner c starts the edge tris[c/3][c%3] -> tris[c/3][(c%3+1)%3].
      const std::size_t f1 = e.c1 / 3, k1 = e.c1 % 3, f2 = e.c2 / 3, k2 = e.c2 % 3;
      const std::size_t a1 = 3 * f1 + k1, b1 = 3 * f1 + (k1 + 1) % 3;
      const std::size_t a2 = 3 * f2 + k2, b2 = 3 * f2 + (k2 + 1) % 3;
      if(e.same_direction) {
        fans.unite(a1, a2);
        fans.unite(b1, b2);
      } else {
        fans.unite(a1, b2);
        fans.unite(b1, a2);
      }
    }
    // A vertex is pinched when its corners fall into more than one class.
    const std::size_t none = std::size_t(-1);
    std::vector<std::size_t> root(nv, none);
    std::size_t count = 0, first = none;
    std::vector<char> pinched(nv, 0);
    for(std::size_t c = 0; c < 3 * nf; ++c) {
      const std::size_t v = tris[c / 3][c % 3], r = fans.find(c);
      if(root[v] == none)
        root[v] = r;
      else if(root[v] != r && !pinched[v]) {
        pinched[v] = 1;
        ++count;
        first = std::min(first, v);
      }
    }
    std::size_t first_fans = 0;
    if(count > 0) {
      std::vector<std::size_t> classes;
      for(std::size_t c = 0; c < 3 * nf; ++c)
        if(tris[c / 3][c % 3] == first)
          classes.push_back(fans.find(c));
      std::sort(classes.begin(), classes.end());
      first_fans = std::size_t(std::unique(classes.begin(), classes.end()) - classes.begin());
    }
    if(count > 0)
      soup_fail(Input_problem::non_manifold_vertex, path,
                "vertex " + std::to_string(first) + " has " + std::to_string(first_fans) +
                " fans of faces that share only this vertex" + and_more(count, "non-manifold vertices"));
  }

  for(std::size_t f = 0; f < nf; ++f)
    if(flip[f] == 1) {
      std::swap(tris[f][1], tris[f][2]);
      ++reoriented;
    }
  return reoriented;
}

/// Checks the soup and returns its triangles, each oriented consistently with
/// its neighbours (`checked_soup_triangles`, then `orient_soup_triangles`).
/// `reoriented` receives the number of faces whose vertex order was reversed.
template <class Point, class PolygonRange>
std::vector<Soup_triangle> validate_soup(const std::vector<Point>& points, const PolygonRange& polygons,
                                         const std::string& path, std::size_t& reoriented)
{
  std::vector<Soup_triangle> tris = checked_soup_triangles(points, polygons, path);
  reoriented = orient_soup_triangles(tris, points.size(), path);
  return tris;
}

} // namespace internal
} // namespace IO
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_IO_INTERNAL_VALIDATE_SOUP_H
