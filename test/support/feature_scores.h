// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Scores of a feature classification on a CAD model whose features are its
// sharp edges (dihedral angle above a threshold): the share of sharp-edge
// length inside feature regions, the share of the smooth area (faces farther
// than a distance from every sharp edge) inside them, and the share of
// convex (concave) sharp-edge length in ridge (valley) regions.

#ifndef REEB_SKELETON_TESTING_FEATURE_SCORES_H
#define REEB_SKELETON_TESTING_FEATURE_SCORES_H

#include <Reeb_skeleton/classify_features.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <limits>
#include <queue>
#include <vector>

namespace Reeb_skeleton {
namespace testing {

struct Sharp_edge_scores
{
  double sharp_length = 0.;     ///< total length of sharp edges
  double covered = 0.;          ///< share of it in feature regions (either side face)
  double convex_in_ridges = 0.; ///< share of convex sharp length in ridge regions
  double concave_in_valleys = 0.;
  double smooth_area = 0.;      ///< area of the faces farther than `margin` from every sharp edge
  double smooth_featured = 0.;  ///< share of it in feature regions
};

/// `margin`: smooth faces are those whose vertices all lie farther than
/// `margin` (edge-path distance) from every sharp-edge vertex.
template <class Mesh, class Classification>
Sharp_edge_scores sharp_edge_scores(const Mesh& m, const Classification& c, double angle_degrees, double margin)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename boost::graph_traits<Mesh>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  auto fim = CGAL::get_initialized_face_index_map(m);
  auto vim = CGAL::get_initialized_vertex_index_map(m);
  const double cos_limit = std::cos(angle_degrees * 3.14159265358979323846 / 180.);
  Sharp_edge_scores s;
  double convex = 0., concave = 0., convex_ok = 0., concave_ok = 0., covered = 0.;
  std::vector<double> dist(num_vertices(m), std::numeric_limits<double>::infinity());
  typedef std::pair<double, std::size_t> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > heap;
  std::vector<vertex_descriptor> vertex(num_vertices(m));
  for(vertex_descriptor v : vertices(m)) vertex[get(vim, v)] = v;
  for(auto e : edges(m)) {
    const auto h = halfedge(e, m);
    if(CGAL::is_border_edge(h, m)) continue;
    const face_descriptor f = face(h, m), g = face(opposite(h, m), m);
    const auto nf = PMP::compute_face_normal(f, m), ng = PMP::compute_face_normal(g, m);
    if(nf * ng > cos_limit) continue;
    const auto p = m.point(source(h, m)), q = m.point(target(h, m));
    const double length = std::sqrt(CGAL::squared_distance(p, q));
    // Convex when the far vertex of g lies below the plane of f.
    const auto r = m.point(target(next(opposite(h, m), m), m));
    const bool is_convex = (r - p) * nf < 0.;
    s.sharp_length += length;
    const int rf = c.face_region[get(fim, f)], rg = c.face_region[get(fim, g)];
    if(rf >= 0 || rg >= 0) covered += length;
    const Feature_kind want = is_convex ? Feature_kind::ridge : Feature_kind::valley;
    const bool ok = (rf >= 0 && c.regions[rf].kind == want) || (rg >= 0 && c.regions[rg].kind == want);
    (is_convex ? convex : concave) += length;
    if(ok) (is_convex ? convex_ok : concave_ok) += length;
    for(auto v : {source(h, m), target(h, m)}) {
      const std::size_t i = get(vim, v);
      if(dist[i] != 0.) dist[i] = 0., heap.emplace(0., i);
    }
  }
  while(!heap.empty()) {
    const Entry e = heap.top();
    heap.pop();
    if(e.first > dist[e.second] || e.first > margin) continue;
    const vertex_descriptor v = vertex[e.second];
    for(auto h : CGAL::halfedges_around_target(halfedge(v, m), m)) {
      const auto u = source(h, m);
      const double d = e.first + std::sqrt(CGAL::squared_distance(m.point(u), m.point(v)));
      if(d < dist[get(vim, u)]) dist[get(vim, u)] = d, heap.emplace(d, get(vim, u));
    }
  }
  double featured = 0.;
  for(face_descriptor f : faces(m)) {
    bool smooth = true;
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) smooth = smooth && dist[get(vim, v)] > margin;
    if(!smooth) continue;
    const auto h = halfedge(f, m);
    const double area = std::sqrt(CGAL::squared_area(m.point(source(h, m)), m.point(target(h, m)),
                                                     m.point(target(next(h, m), m))));
    s.smooth_area += area;
    if(c.face_region[get(fim, f)] >= 0) featured += area;
  }
  s.covered = s.sharp_length > 0. ? covered / s.sharp_length : 1.;
  s.convex_in_ridges = convex > 0. ? convex_ok / convex : 1.;
  s.concave_in_valleys = concave > 0. ? concave_ok / concave : 1.;
  s.smooth_featured = s.smooth_area > 0. ? featured / s.smooth_area : 0.;
  return s;
}

} // namespace testing
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_TESTING_FEATURE_SCORES_H
