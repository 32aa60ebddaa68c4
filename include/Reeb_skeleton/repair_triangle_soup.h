// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Repair of a triangle soup into one that `check_input` accepts, with CGAL's
// Polygon_mesh_processing, keeping the maps between the input's vertices and
// faces and the repaired ones, so that every result can be written in the
// input's own numbering.

#ifndef REEB_SKELETON_REPAIR_TRIANGLE_SOUP_H
#define REEB_SKELETON_REPAIR_TRIANGLE_SOUP_H

#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonInput
/// What `repair_triangle_soup()` changed, and where every vertex and face went.
struct Soup_repair
{
  static constexpr std::size_t none = std::size_t(-1);

  /// One line per kind of change, in the order made, e.g. "merged 403 duplicate points".
  std::vector<std::string> changes;
  std::size_t merged_points = 0;         ///< input points equal to an earlier one, merged into it
  std::size_t removed_faces = 0;         ///< faces with a repeated vertex (after merging), duplicates, zero area, or remade by a flip
  std::size_t isolated_vertices = 0;     ///< vertices in no face, removed
  std::size_t duplicated_vertices = 0;   ///< copies made to split non-manifold vertices (and cut non-orientable strips)
  std::size_t reoriented_faces = 0;      ///< faces reversed to agree with their neighbours
  /// Per input vertex: the repaired vertex it became (a split vertex: its
  /// first copy), or `none` when it was removed.
  std::vector<std::size_t> vertex_of_input;
  /// Per input face: the repaired face, or `none` when it was removed.
  std::vector<std::size_t> face_of_input;
  /// Per repaired vertex and face: the input vertex and face it comes from
  /// (`input_face` is `none` for a face an edge flip made).
  std::vector<std::size_t> input_vertex, input_face;

  bool changed() const { return !changes.empty(); }
};

namespace internal {

// Composes `map` (input -> current) with `step` (current -> next).
inline void compose(std::vector<std::size_t>& map, const std::vector<std::size_t>& step)
{
  for(std::size_t& x : map)
    if(x != Soup_repair::none) x = step[x];
}

// `origin` (current -> input) after `step` (current -> next, `next_size` elements).
inline void advance(std::vector<std::size_t>& origin, const std::vector<std::size_t>& step, std::size_t next_size)
{
  std::vector<std::size_t> next(next_size, Soup_repair::none);
  for(std::size_t j = 0; j < step.size(); ++j)
    if(step[j] != Soup_repair::none && next[step[j]] == Soup_repair::none) next[step[j]] = origin[j];
  origin.swap(next);
}

// After a PMP step that removed or merged points without a map: the map from
// the points before to the points after, by value (the points after are
// distinct, so the map is exact).
template <class Point>
std::vector<std::size_t> map_by_value(const std::vector<Point>& before, const std::vector<Point>& after)
{
  std::map<Point, std::size_t> index;
  for(std::size_t i = 0; i < after.size(); ++i) index.emplace(after[i], i);
  std::vector<std::size_t> step(before.size(), Soup_repair::none);
  for(std::size_t i = 0; i < before.size(); ++i) {
    const auto it = index.find(before[i]);
    if(it != index.end()) step[i] = it->second;
  }
  return step;
}

struct Orientation_recorder : CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
  std::vector<std::pair<std::size_t, std::size_t> >* duplicated; // (original, copy)
  std::size_t* reversed;
  void duplicated_vertex(std::size_t original, std::size_t copy) { duplicated->emplace_back(original, copy); }
  void polygon_orientation_reversed(std::size_t) { ++*reversed; }
};

} // namespace internal

/// \ingroup PkgReebSkeletonInput
/// Repairs the triangle soup (`points`, `polygons`) in place with CGAL's
/// Polygon_mesh_processing, in this order, each step reported:
/// 1. `merge_duplicate_points_in_polygon_soup`: points with equal coordinates become one;
/// 2. faces that repeat a vertex (after merging) or repeat another face are removed;
/// 3. `remove_isolated_points_in_polygon_soup`: vertices in no face are removed;
/// 4. `orient_polygon_soup`: faces are oriented consistently, and vertices where
///    the faces do not form one fan (non-manifold vertices and edges, the cut
///    of a non-orientable strip) are duplicated;
/// 5. if faces of zero area remain, `remove_degenerate_faces` on a
///    `Surface_mesh` (edge flips and collapses), then isolated vertices again.
/// Nothing is changed on a soup that needs no repair.  The result satisfies
/// `check_input` unless it still holds a face that is not a triangle or a
/// non-finite coordinate (not repaired).
///
/// \tparam PointRange a `std::vector` of points of a CGAL kernel
/// \tparam PolygonRange a `std::vector` of `std::vector<std::size_t>`
template <class Point, class Polygon>
Soup_repair repair_triangle_soup(std::vector<Point>& points, std::vector<Polygon>& polygons)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  const std::size_t none = Soup_repair::none;
  Soup_repair r;
  r.vertex_of_input.resize(points.size());
  r.face_of_input.resize(polygons.size());
  for(std::size_t i = 0; i < points.size(); ++i) r.vertex_of_input[i] = i;
  for(std::size_t i = 0; i < polygons.size(); ++i) r.face_of_input[i] = i;
  r.input_vertex = r.vertex_of_input; // current vertex -> input vertex, kept up to date
  r.input_face = r.face_of_input;
  auto vertex_step = [&r](const std::vector<std::size_t>& step, std::size_t size) {
    internal::compose(r.vertex_of_input, step);
    internal::advance(r.input_vertex, step, size);
  };
  auto face_step = [&r](const std::vector<std::size_t>& step, std::size_t size) {
    internal::compose(r.face_of_input, step);
    internal::advance(r.input_face, step, size);
  };
  auto report = [&r](std::size_t count, const std::string& what) {
    if(count > 0) r.changes.push_back(what);
  };

  // 1. Duplicate points.
  {
    const std::vector<Point> before = points;
    r.merged_points = PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
    if(r.merged_points > 0) vertex_step(internal::map_by_value(before, points), points.size());
    report(r.merged_points, "merged " + std::to_string(r.merged_points) + " duplicate points");
  }

  // 2. Faces that repeat a vertex, or another face.  (PMP's soup repair has
  // these steps too, but keeps no map of the faces.)
  auto remove_faces = [&](const std::vector<char>& removed) {
    std::vector<std::size_t> step(polygons.size(), none);
    std::size_t kept = 0;
    for(std::size_t f = 0; f < polygons.size(); ++f)
      if(!removed[f]) {
        step[f] = kept;
        polygons[kept++] = polygons[f];
      }
    polygons.resize(kept);
    face_step(step, kept);
  };
  {
    std::vector<char> removed(polygons.size(), 0);
    std::set<std::vector<std::size_t> > seen;
    std::size_t repeated = 0, duplicates = 0;
    for(std::size_t f = 0; f < polygons.size(); ++f) {
      std::vector<std::size_t> key(polygons[f].begin(), polygons[f].end());
      std::sort(key.begin(), key.end());
      if(std::adjacent_find(key.begin(), key.end()) != key.end()) removed[f] = 1, ++repeated;
      else if(!seen.insert(key).second) removed[f] = 1, ++duplicates;
    }
    remove_faces(removed);
    r.removed_faces += repeated + duplicates;
    report(repeated, "removed " + std::to_string(repeated) + " faces that repeat a vertex");
    report(duplicates, "removed " + std::to_string(duplicates) + " duplicate faces");
  }

  // 3. Isolated vertices.
  auto remove_isolated = [&]() {
    const std::vector<Point> before = points;
    const std::size_t n = PMP::remove_isolated_points_in_polygon_soup(points, polygons);
    if(n > 0) vertex_step(internal::map_by_value(before, points), points.size());
    r.isolated_vertices += n;
    report(n, "removed " + std::to_string(n) + " isolated vertices");
  };
  remove_isolated();

  // 4. Orientation; non-manifold vertices and edges are split.
  {
    std::vector<std::pair<std::size_t, std::size_t> > duplicated;
    internal::Orientation_recorder visitor;
    visitor.duplicated = &duplicated;
    visitor.reversed = &r.reoriented_faces;
    PMP::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(visitor));
    r.duplicated_vertices = duplicated.size();
    // A copy comes from the input vertex of its original (copies are made in order).
    r.input_vertex.resize(points.size(), none);
    for(const auto& d : duplicated) r.input_vertex[d.second] = r.input_vertex[d.first];
    report(r.duplicated_vertices,
           "duplicated " + std::to_string(r.duplicated_vertices) +
             " vertices where the faces do not form one fan (non-manifold vertices or edges)");
    report(r.reoriented_faces, "reversed " + std::to_string(r.reoriented_faces) + " faces to orient them consistently");
  }

  // 5. Faces of zero area with three distinct vertices.
  {
    typename Kernel::Collinear_3 collinear;
    std::size_t flat = 0;
    for(const Polygon& p : polygons) flat += p.size() == 3 && collinear(points[p[0]], points[p[1]], points[p[2]]);
    if(flat > 0) {
      typedef CGAL::Surface_mesh<Point> Mesh;
      Mesh m;
      PMP::polygon_soup_to_polygon_mesh(points, polygons, m);
      auto vin = m.template add_property_map<typename Mesh::Vertex_index, std::size_t>("v:soup", none).first;
      auto fin = m.template add_property_map<typename Mesh::Face_index, std::size_t>("f:soup", none).first;
      std::size_t i = 0;
      for(auto v : m.vertices()) vin[v] = i++;
      i = 0;
      for(auto f : m.faces()) fin[f] = i++;
      PMP::remove_degenerate_faces(m);
      m.collect_garbage();
      std::vector<std::size_t> vstep(points.size(), none), fstep(polygons.size(), none);
      const std::vector<Polygon> before = polygons;
      points.clear();
      polygons.clear();
      for(auto v : m.vertices()) {
        vstep[vin[v]] = points.size();
        points.push_back(m.point(v));
      }
      for(auto f : m.faces()) {
        Polygon p;
        for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) p.push_back(std::size_t(v));
        // A face that an edge flip gave other corners is a new face.
        if(fin[f] != none) {
          std::vector<std::size_t> was;
          for(std::size_t v : before[fin[f]]) was.push_back(vstep[v]);
          std::vector<std::size_t> now(p.begin(), p.end());
          std::sort(was.begin(), was.end()), std::sort(now.begin(), now.end());
          if(was == now) fstep[fin[f]] = polygons.size();
        }
        polygons.push_back(p);
      }
      vertex_step(vstep, points.size());
      face_step(fstep, polygons.size());
      std::size_t changed = 0;
      for(std::size_t k : fstep) changed += k == none;
      r.removed_faces += changed;
      report(flat, "removed " + std::to_string(flat) + " faces of zero area with PMP::remove_degenerate_faces (" +
                     std::to_string(changed) + " faces removed or remade)");
      remove_isolated();
    }
  }

  return r;
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_REPAIR_TRIANGLE_SOUP_H
