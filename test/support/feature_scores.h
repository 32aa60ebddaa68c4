// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Scores of a feature classification on a CAD model whose features are its
// sharp edges (dihedral angle above a threshold): the share of sharp-edge
// length inside feature regions, the share of the smooth area (faces farther
// than a distance from every sharp edge) inside them, and the share of
// convex (concave) sharp-edge length in ridge (valley) regions.  And
// filleted solids of revolution whose creases and fillets are known exactly,
// with the same scores against that ground truth.

#ifndef REEB_SKELETON_TESTING_FEATURE_SCORES_H
#define REEB_SKELETON_TESTING_FEATURE_SCORES_H

#include <Reeb_skeleton/classify_features.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/boost/graph/helpers.h>

#include <procedural_shapes.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <utility>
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

// A stepped solid of revolution about z: a bottom disk, a wall of radius
// `r1`, a shoulder inwards at height `h1` to a wall of radius `r2`, a top
// disk at `height`.  Its four corners (bottom rim, shoulder's outer and inner
// edges, top rim; the third is concave) are sharp (`fillet[i] == 0`) or
// quarter-circle fillets of that radius.  Rings of edge about `h` lie on
// every sharp corner and at both ends of every fillet, so the ground truth
// is exact: `band_kind` per face (0 flat, 1 on a fillet, 2 beside a sharp
// corner), `band_s` its arc length along the profile, `corner_s` and
// `corner_convex` per sharp corner, `crease_edges` the ring edges on them.
struct Lathe
{
  Soup soup;
  std::vector<int> band_kind;
  std::vector<int> band_corner; ///< fillet faces: the corner (0 - 3) of their fillet, else -1
  std::vector<double> band_s;
  std::vector<double> corner_s;
  std::vector<bool> corner_convex;
  std::vector<std::pair<std::array<std::size_t, 2>, bool> > crease_edges; ///< (edge, convex)
};

inline Lathe filleted_lathe(double r1, double r2, double h1, double height, const std::array<double, 4>& fillet,
                            double h, bool graded = true)
{
  using detail::Ring;
  struct Sample { double rho, z, s; int piece; bool sharp; bool convex; };
  const double corner[4][2] = {{r1, 0.}, {r1, h1}, {r2, h1}, {r2, height}};
  const double path[6][2] = {{0., 0.}, {r1, 0.}, {r1, h1}, {r2, h1}, {r2, height}, {0., height}};
  const bool convex[4] = {true, true, false, true};
  std::vector<Sample> samples{{0., 0., 0., 0, false, false}};
  int piece = 0;
  // Rings at h / 8, h / 4 and h / 2 from a sharp corner (`graded`), as a
  // CAD tessellation resolves its creases: a crease vertex's normal is the mean
  // of its sides', and on an isotropic mesh the crease would be a blend of
  // radius about h, which the fs disks cannot tell from a fillet unless h is
  // well below w (doc/feature_classification.md).
  auto line_to = [&](double rho, double z, bool sharp, bool cvx) {
    const Sample a = samples.back();
    const double len = std::hypot(rho - a.rho, z - a.z);
    std::vector<double> at; // arc lengths from a, increasing, ending at len
    const double steps[3] = {h / 8., h / 4., h / 2.};
    double lo = 0., hi = len;
    std::vector<double> tail;
    if(a.sharp && graded)
      for(double g : steps) at.push_back(g), lo = g;
    if(sharp && graded)
      for(double g : steps) tail.push_back(len - g), hi = len - g;
    const int n = (std::max)(1, int(std::ceil((hi - lo) / h)));
    for(int i = 1; i < n; ++i) at.push_back(lo + (hi - lo) * double(i) / double(n));
    at.insert(at.end(), tail.rbegin(), tail.rend()); // ends at hi when the end is sharp
    at.push_back(len);
    ++piece;
    for(std::size_t i = 0; i < at.size(); ++i) {
      const double u = at[i] / len;
      const bool last = i + 1 == at.size();
      samples.push_back({a.rho + u * (rho - a.rho), a.z + u * (z - a.z), a.s + at[i], piece, last && sharp, cvx});
    }
  };
  std::vector<int> arc_pieces, arc_corner;
  for(int c = 0; c < 4; ++c) {
    const double ain[2] = {(path[c + 1][0] - path[c][0]), (path[c + 1][1] - path[c][1])};
    const double aout[2] = {(path[c + 2][0] - path[c + 1][0]), (path[c + 2][1] - path[c + 1][1])};
    const double li = std::hypot(ain[0], ain[1]), lo = std::hypot(aout[0], aout[1]);
    const double di[2] = {ain[0] / li, ain[1] / li}, dout[2] = {aout[0] / lo, aout[1] / lo};
    const double rho = fillet[c];
    if(rho == 0.) {
      line_to(corner[c][0], corner[c][1], true, convex[c]);
      continue;
    }
    line_to(corner[c][0] - rho * di[0], corner[c][1] - rho * di[1], false, false);
    // The quarter circle from C - rho a_in to C + rho a_out about C + rho (a_out - a_in).
    const double o[2] = {corner[c][0] + rho * (dout[0] - di[0]), corner[c][1] + rho * (dout[1] - di[1])};
    const Sample a = samples.back();
    const int n = (std::max)(2, int(std::ceil(0.5 * detail::pi * rho / h)));
    arc_pieces.push_back(++piece);
    arc_corner.push_back(c);
    for(int i = 1; i <= n; ++i) {
      const double t = 0.5 * detail::pi * double(i) / double(n);
      samples.push_back({o[0] + rho * (-dout[0] * std::cos(t) + di[0] * std::sin(t)),
                         o[1] + rho * (-dout[1] * std::cos(t) + di[1] * std::sin(t)), a.s + rho * t, piece, false, false});
    }
  }
  line_to(0., height, false, false);

  Lathe out;
  Soup& soup = out.soup;
  soup.points.emplace_back(0., 0., 0.);
  std::vector<Ring> rings;
  const double around = 2. * detail::pi * r1 / h;
  for(std::size_t j = 1; j + 1 < samples.size(); ++j) {
    const Ring ring{soup.points.size(), (std::max<std::size_t>)(6, std::size_t(std::lround(around * samples[j].rho / r1))),
                    0.5 * double(j % 2)};
    for(std::size_t m = 0; m < ring.count; ++m) {
      const double phi = detail::ring_angle(ring, double(m));
      soup.points.emplace_back(samples[j].rho * std::cos(phi), samples[j].rho * std::sin(phi), samples[j].z);
    }
    rings.push_back(ring);
    if(samples[j].sharp) {
      out.corner_s.push_back(samples[j].s), out.corner_convex.push_back(samples[j].convex);
      for(std::size_t m = 0; m < ring.count; ++m)
        out.crease_edges.push_back({{ring.first + m, ring.first + (m + 1) % ring.count}, samples[j].convex});
    }
  }
  // Band j lies between samples j and j + 1 (sample 0 and the last are the poles).
  auto label = [&](std::size_t j, std::size_t faces_before) {
    const auto arc = std::find(arc_pieces.begin(), arc_pieces.end(), samples[j + 1].piece);
    const int kind = samples[j].sharp || samples[j + 1].sharp ? 2 : arc != arc_pieces.end() ? 1 : 0;
    const int corner = kind == 1 ? arc_corner[std::size_t(arc - arc_pieces.begin())] : -1;
    for(std::size_t f = faces_before; f < soup.triangles.size(); ++f) {
      out.band_kind.push_back(kind), out.band_corner.push_back(corner);
      out.band_s.push_back(0.5 * (samples[j].s + samples[j + 1].s));
    }
  };
  const Ring& first = rings.front();
  for(std::size_t m = 0; m < first.count; ++m)
    soup.triangles.push_back({0, first.first + (m + 1) % first.count, first.first + m});
  label(0, 0);
  for(std::size_t j = 0; j + 1 < rings.size(); ++j) {
    const std::size_t before = soup.triangles.size();
    detail::zip_rings(rings[j], rings[j + 1], soup.triangles);
    label(j + 1, before);
  }
  const std::size_t north = soup.points.size(), before = soup.triangles.size();
  soup.points.emplace_back(0., 0., height);
  const Ring& last = rings.back();
  for(std::size_t m = 0; m < last.count; ++m)
    soup.triangles.push_back({last.first + m, last.first + (m + 1) % last.count, north});
  label(rings.size(), before);
  return out;
}

struct Lathe_scores
{
  double crease_covered = 0.;     ///< share of the sharp corners' ring length in feature regions
  double convex_in_ridges = 0., concave_in_valleys = 0.;
  double fillet_area = 0.;        ///< the fillet area farther than `margin` from every sharp corner
  double fillet_featured = 0.;    ///< share of it in feature regions
};

/// `corner` >= 0: the fillet of that corner only.
template <class Classification>
Lathe_scores lathe_scores(const Lathe& l, const Classification& c, double margin, int corner = -1)
{
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t> > faces_of_edge;
  for(std::size_t f = 0; f < l.soup.triangles.size(); ++f)
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = l.soup.triangles[f][k], b = l.soup.triangles[f][(k + 1) % 3];
      faces_of_edge[{(std::min)(a, b), (std::max)(a, b)}].push_back(f);
    }
  // Soup face f is mesh face f (`soup_to_mesh`), and the face index map numbers them so.
  Lathe_scores s;
  double total = 0., covered = 0., convex = 0., convex_ok = 0., concave = 0., concave_ok = 0.;
  for(const auto& e : l.crease_edges) {
    const double len = std::sqrt(CGAL::squared_distance(l.soup.points[e.first[0]], l.soup.points[e.first[1]]));
    const auto& fs = faces_of_edge[{(std::min)(e.first[0], e.first[1]), (std::max)(e.first[0], e.first[1])}];
    bool in = false, ok = false;
    for(std::size_t f : fs) {
      const int r = c.face_region[f];
      in = in || r >= 0;
      ok = ok || (r >= 0 && c.regions[r].kind == (e.second ? Feature_kind::ridge : Feature_kind::valley));
    }
    total += len, covered += in ? len : 0.;
    (e.second ? convex : concave) += len;
    (e.second ? convex_ok : concave_ok) += ok ? len : 0.;
  }
  double fillet = 0., featured = 0.;
  for(std::size_t f = 0; f < l.band_kind.size(); ++f) {
    if(l.band_kind[f] != 1 || (corner >= 0 && l.band_corner[f] != corner)) continue;
    bool far = true;
    for(double cs : l.corner_s) far = far && std::abs(l.band_s[f] - cs) > margin;
    if(!far) continue;
    const auto& t = l.soup.triangles[f];
    const double a = std::sqrt(CGAL::squared_area(l.soup.points[t[0]], l.soup.points[t[1]], l.soup.points[t[2]]));
    fillet += a, featured += c.face_region[f] >= 0 ? a : 0.;
  }
  s.crease_covered = total > 0. ? covered / total : 1.;
  s.convex_in_ridges = convex > 0. ? convex_ok / convex : 1.;
  s.concave_in_valleys = concave > 0. ? concave_ok / concave : 1.;
  s.fillet_area = fillet;
  s.fillet_featured = fillet > 0. ? featured / fillet : 0.;
  return s;
}

} // namespace testing
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_TESTING_FEATURE_SCORES_H
