// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tailor curvature (Falcidieno, Mortara, Patane, Rossignac, Spagnuolo 2001;
// used by Mortara & Patane 2002, section 4; SPEC section 2 step 1 and its
// resolution): the length of the intersection of the surface with a sphere
// centred at a vertex, expressed as an angle.
//
// The intersection is exact on the piecewise-linear surface: every triangle
// cuts the sphere along arcs of the circle (plane of the triangle) x (sphere).
// Only the connected component of (surface inside the ball) that holds the
// centre counts, and it is found by growing from the centre over the faces the
// ball reaches, so one query costs O(faces within R of p), not O(mesh).

#ifndef REEB_SKELETON_CURVATURE_TAILOR_CURVATURE_H
#define REEB_SKELETON_CURVATURE_TAILOR_CURVATURE_H

#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/internal/Curvature_policy_base.h>
#include <Reeb_skeleton/internal/run_in_threads.h>
#include <Reeb_skeleton/internal/Graph_distances.h>
#include <Reeb_skeleton/parameters.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <memory>
#include <queue>
#include <tuple>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace Reeb_skeleton {

/// Bits of `Tailor_sample::flags`: what happened at one vertex and radius.
enum Tailor_flag : unsigned char {
  /// The component of the ball around `p` is bounded by more than one curve;
  /// `L` is their total length (SPEC: "the curve(s) through the component of p").
  tailor_several_curves = 1,
  /// A curve ends on the mesh boundary; `L` is extrapolated to a full turn
  /// around `p` (see `Tailor_curvature`).
  tailor_open_curve = 2,
  /// The sphere does not cut the component of `p`: all of it lies in the ball,
  /// `theta = pi`.
  tailor_no_intersection = 4,
  /// `L > 2 pi R` (a saddle or a wavy surface): `sin theta` is clamped to 1,
  /// `theta = pi / 2`.
  tailor_longer_than_circle = 8
};

/// \ingroup PkgReebSkeletonCurvature
/// How `Tailor_curvature` reads the angle theta from the curves where the
/// sphere of radius R about p cuts the surface (named parameter
/// `tailor_measure`, program option `--tailor-measure`).  The two agree on a
/// cone and on a sphere; they differ under noise (doc/curvature_policies.md).
enum class Tailor_measure {
  /// From the total length L of the curves: L = 2 pi R sin(theta) (SPEC,
  /// Mortara and Patane's measure; the default of `Tailor_curvature`).  Noise
  /// makes a curve wiggle and lengthens it (by 3-10 % at the tips of a plush
  /// toy under a normal noise of 0.2 % of the diagonal), which pulls every
  /// angle towards pi / 2.
  length,
  /// From the distance g between p and the centroid of the curves (their
  /// points weighted by length): g = R |cos(theta)|.  The wiggles of noise
  /// average out in the centroid.  Open curves (a boundary in the ball) are
  /// measured by `length`, extrapolated.  `sin(theta)` is then never above 1,
  /// so the flag `tailor_longer_than_circle` is never set.
  centroid
};

/// The Tailor measure at one vertex for one radius.
struct Tailor_sample
{
  double angle = 0.;         ///< theta in [0, pi]: pi/2 flat, > pi/2 convex, < pi/2 concave
  double ratio = 0.;         ///< C = L / (2 pi R) (after extrapolation of open curves; not clamped)
  int curves = 0;            ///< number of intersection curves
  unsigned char flags = 0;   ///< `Tailor_flag` bits
};

namespace internal {

/// One query engine: scratch arrays sized once, reused for every vertex.
class Tailor_engine
{
  typedef Mesh_arrays::index index;

  struct Arc
  {
    double length, height; // length, and integral of the height over the tangent plane at p
    Vec3 moment;           // integral of (x - p) over the arc
    Vec3 start, end, centre, bisector;
    double radius;
    int label[2];          // crossing ids 2 * edge + k of its end points
    bool open;             // an end point lies on a boundary edge
  };
  struct Crossing
  {
    Vec3 x;
    double angle;          // on the circle of the face (general case only)
    int label, side;
    bool boundary, entering;
  };

public:
  Tailor_engine(const Mesh_arrays& a, const Triangle_arrays& t, const std::vector<Vec3>& unit_normal)
    : a_(a), t_(t), normal_(unit_normal), face_normal_(t.number_of_faces()), face_stamp_(t.number_of_faces(), 0)
  {
    for(index f = 0; f < t.number_of_faces(); ++f) {
      const Vec3& v0 = a.point[t.vertex[f][0]];
      face_normal_[f] = normalized(cross(a.point[t.vertex[f][1]] - v0, a.point[t.vertex[f][2]] - v0));
    }
  }

  /// Whether `sample` counts the curves (`Tailor_sample::curves` and the flag
  /// `tailor_several_curves`); the angle does not need them, and they cost
  /// about a tenth of the time.
  void count_curves(bool b) { count_curves_ = b; }
  /// How the angle is read from the curves (`Tailor_measure`).
  void measure(Tailor_measure m) { measure_ = m; }

  /// Fills `out[k]` for vertex `p` and the absolute radius `radii[k]`.
  /// The components are nested (D(R) grows with R), so the radii are taken
  /// in increasing order and each grows the previous one: a face is visited
  /// once, and again only for each larger radius while the sphere cuts it.
  void sample(index p, const std::vector<double>& radii, Tailor_sample* out)
  {
    p_ = a_.point[p];
    n_ = normal_[p];
    order_.resize(radii.size());
    for(std::size_t k = 0; k < radii.size(); ++k) order_[k] = k;
    std::sort(order_.begin(), order_.end(), [&](std::size_t x, std::size_t y) { return radii[x] < radii[y]; });
    ++face_round_;
    queue_.clear();
    cut_.clear();
    for(index j = t_.face_begin[p]; j < t_.face_begin[p + 1]; ++j) push(t_.faces_around[j]);
    isolated_ = queue_.empty();
    for(std::size_t k : order_) {
      // The faces the previous sphere cut are examined again first.
      queue_.insert(queue_.end(), cut_.begin(), cut_.end());
      cut_.clear();
      out[k] = grow(radii[k]);
    }
  }

private:
  double dist2(index v) const
  {
    const Vec3 d = a_.point[v] - p_;
    return dot(d, d);
  }

  void push(index g)
  {
    if(g != -1 && face_stamp_[g] != face_round_) {
      face_stamp_[g] = face_round_;
      queue_.push_back(g);
    }
  }

  // Crossings of the sphere with the side (u, w), `cu = |u - p|^2 - r^2`.
  // Computed along the canonical direction (smaller index first) so that
  // both faces of an edge get the very same points, in the same order.
  int side_crossings(index u, index w, double cu, double cw, Vec3* x) const
  {
    index A = u, B = w;
    double cA = cu, cB = cw;
    if(B < A) std::swap(A, B), std::swap(cA, cB);
    const bool inA = cA < 0., inB = cB < 0.;
    if(inA && inB) return 0;
    const Vec3& pa = a_.point[A];
    const Vec3 d = a_.point[B] - pa, m = pa - p_;
    const double qa = dot(d, d), qb = dot(m, d); // |m + t d|^2 - r^2 = qa t^2 + 2 qb t + cA
    const double disc = qb * qb - qa * cA;
    if(inA != inB) {
      const double s = std::sqrt(std::max(disc, 0.));
      const double t = inA ? (-qb + s) / qa : (-qb - s) / qa;
      x[0] = pa + std::min(1., std::max(0., t)) * d;
      return 1;
    }
    const double tmin = -qb / qa;
    if(!(disc > 0.) || tmin <= 0. || tmin >= 1.) return 0;
    const double s = std::sqrt(disc);
    x[0] = pa + std::max(0., (-qb - s) / qa) * d;
    x[1] = pa + std::min(1., (-qb + s) / qa) * d;
    return 2;
  }

  Tailor_sample grow(double R)
  {
    const double r2 = R * R;
    arcs_.clear();
    // Grow over the faces that meet the open ball, through the sides that meet it.
    for(std::size_t head = 0; head < queue_.size(); ++head) {
      const index f = queue_[head];
      const std::array<index, 3>& fv = t_.vertex[f];
      const std::array<index, 3>& fn = t_.neighbour[f];
      const double c[3] = {dist2(fv[0]) - r2, dist2(fv[1]) - r2, dist2(fv[2]) - r2};
      if(c[0] < 0. && c[1] < 0. && c[2] < 0.) { // inside the ball: the common case, kept cheap
        push(fn[0]), push(fn[1]), push(fn[2]);
        continue;
      }
      cut_.push_back(f);
      Crossing x[6];
      int m = 0;
      for(int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        Vec3 xs[2];
        const int nx = side_crossings(fv[i], fv[j], c[i], c[j], xs);
        if(c[i] < 0. || c[j] < 0. || nx == 2) push(fn[i]);
        for(int k = 0; k < nx; ++k, ++m) {
          x[m].x = xs[k];
          x[m].label = 2 * t_.edge[f][i] + k;
          x[m].side = i;
          x[m].boundary = fn[i] == -1;
        }
      }
      if(m > 1) add_arcs(f, r2, x, m);
    }
    queue_.clear();
    return finish(R, isolated_);
  }

  // The arc of the circle (centre c0, radius rho, plane normal nf) from the
  // crossing s counter-clockwise to e.
  void emit(const Crossing& s, const Crossing& e, const Vec3& nf, const Vec3& c0, double rho)
  {
    const Vec3 rs = s.x - c0, re = e.x - c0;
    const double sn = dot(nf, cross(rs, re)), cs = dot(rs, re);
    double delta;
    const Vec3 chord = re - rs;
    const double x2 = dot(chord, chord) / (4. * rho * rho); // sin^2(delta / 2)
    if(sn > 0. && cs > 0. && x2 < 0.01) {
      // Short arc (the common case): delta = 2 asin(x), series to x^11,
      // relative error < 2e-15 for x < 0.1, at a third of the cost of atan2.
      const double x = std::sqrt(x2);
      delta = 2. * x * (1. + x2 * (1. / 6. + x2 * (3. / 40. + x2 * (5. / 112. + x2 * (35. / 1152. + x2 * (63. / 2816.))))));
    } else {
      delta = std::atan2(sn, cs);
      if(delta < 0.) delta += 2. * pi;
    }
    if(!(delta > 0.)) return;
    Arc arc;
    arc.length = rho * delta;
    // Integral of (x - p).n over the arc: rho^2 [sin(delta) u + (1 - cos(delta)) (nf x u)], u = rs / rho.
    const double rho2 = rho * rho, sin_d = sn / rho2, cos_d = cs / rho2;
    arc.moment = arc.length * (c0 - p_) + rho * (sin_d * rs + (1. - cos_d) * cross(nf, rs));
    arc.height = dot(arc.moment, n_);
    // The middle of the arc, only needed for open curves: kept unnormalised.
    arc.bisector = rs + re;
    if(dot(arc.bisector, arc.bisector) < 1e-12 * rho2) arc.bisector = cross(nf, rs);
    else if(delta > pi) arc.bisector = -1. * arc.bisector;
    arc.start = s.x, arc.end = e.x, arc.centre = c0, arc.radius = rho;
    arc.label[0] = s.label, arc.label[1] = e.label;
    arc.open = s.boundary || e.boundary;
    arcs_.push_back(arc);
  }

  void add_arcs(index f, double r2, Crossing* c, int m)
  {
    const Vec3* v[3] = {&a_.point[t_.vertex[f][0]], &a_.point[t_.vertex[f][1]], &a_.point[t_.vertex[f][2]]};
    const Vec3& nf = face_normal_[f];
    const double h = dot(p_ - *v[0], nf);
    const double rho2 = r2 - h * h;
    if(!(rho2 > 0.)) return;
    const double rho = std::sqrt(rho2);
    const Vec3 c0 = p_ - h * nf;
    // The circle runs counter-clockwise (direction nf x r); it enters the
    // triangle where that direction points to the inner side of the side,
    // i.e. where r . (side vector) > 0.
    for(int j = 0; j < m; ++j)
      c[j].entering = dot(c[j].x - c0, *v[(c[j].side + 1) % 3] - *v[c[j].side]) > 0.;
    if(m == 2 && c[0].entering != c[1].entering) { // the common case: one arc
      if(c[0].entering) emit(c[0], c[1], nf, c0, rho);
      else emit(c[1], c[0], nf, c0, rho);
      return;
    }
    // General case (a circle crossing 4 or 6 times, or a tangency): sort the
    // crossings around the circle and keep the arcs that lie in the triangle.
    const Vec3 e1 = normalized(c[0].x - c0), e2 = cross(nf, e1);
    for(int j = 0; j < m; ++j) {
      const Vec3 r = c[j].x - c0;
      c[j].angle = std::atan2(dot(r, e2), dot(r, e1));
    }
    std::sort(c, c + m, [](const Crossing& x, const Crossing& y) { return x.angle < y.angle; });
    for(int j = 0; j < m; ++j) {
      const Crossing& s = c[j];
      const Crossing& e = c[(j + 1) % m];
      bool in = s.entering;
      if(s.entering == e.entering) { // rounding at a tangency: decide by the midpoint
        const double a0 = s.angle, a1 = j + 1 < m ? e.angle : e.angle + 2. * pi, am = 0.5 * (a0 + a1);
        const Vec3 mid = c0 + rho * (std::cos(am) * e1 + std::sin(am) * e2);
        in = true;
        for(int i = 0; i < 3; ++i) in = in && dot(cross(*v[(i + 1) % 3] - *v[i], mid - *v[i]), nf) >= 0.;
      }
      if(in) emit(s, e, nf, c0, rho);
    }
  }

  int find(int x)
  {
    while(parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }

  // Curves = classes of arcs sharing crossing points.
  void count(Tailor_sample& s)
  {
    const int na = int(arcs_.size());
    // Arcs that share a crossing point belong to the same curve.  The
    // crossings are keyed in a small local hash table (the edge ids are
    // global); stamps spare clearing it for every query.
    parent_.resize(na);
    for(int i = 0; i < na; ++i) parent_[i] = i;
    std::size_t size = 64;
    while(size < 4 * std::size_t(na)) size *= 2;
    if(table_.size() < size) table_.assign(size, Slot());
    ++table_round_;
    for(int i = 0; i < na; ++i)
      for(int k = 0; k < 2; ++k) {
        const int l = arcs_[i].label[k];
        std::size_t h = std::size_t((std::uint64_t(std::uint32_t(l)) * 0x9E3779B97F4A7C15ull) >> 40) & (size - 1);
        while(table_[h].round == table_round_ && table_[h].label != l) h = (h + 1) & (size - 1);
        if(table_[h].round != table_round_) table_[h] = Slot{table_round_, l, i};
        else parent_[find(i)] = find(table_[h].arc);
      }
    for(int i = 0; i < na; ++i)
      if(find(i) == i) ++s.curves;
    if(s.curves > 1) s.flags |= tailor_several_curves;
  }

  Tailor_sample finish(double R, bool isolated)
  {
    Tailor_sample s;
    const int na = int(arcs_.size());
    if(isolated) { // a vertex without face (rejected by the input checks): neutral
      s.angle = pi / 2.;
      s.ratio = 1.;
      return s;
    }
    if(na == 0) {
      s.angle = pi;
      s.flags = tailor_no_intersection;
      return s;
    }
    if(count_curves_) count(s);
    double length = 0., height = 0.;
    Vec3 moment{{0., 0., 0.}};
    bool open = false;
    for(const Arc& arc : arcs_) {
      length += arc.length;
      height += arc.height;
      moment = moment + arc.moment;
      open = open || arc.open;
    }
    if(measure_ == Tailor_measure::centroid && !open) {
      // The curve's centroid lies R cos(alpha) from p on a cone of half-angle
      // alpha (and on a sphere), where its length gives 2 pi R sin(alpha).
      const double g = std::sqrt(dot(moment, moment)) / length;
      s.ratio = std::sqrt(std::max(0., 1. - (g / R) * (g / R)));
      const double a = std::asin(std::min(1., s.ratio));
      s.angle = height < 0. ? pi - a : a;
      return s;
    }
    if(open) {
      // Extrapolate to a full turn: the arcs sweep phi around the normal at p
      // (2 pi for a closed curve around p), so L * 2 pi / phi is what the
      // curve would measure if the surface went on like it does (exact on a plane).
      s.flags |= tailor_open_curve;
      const Vec3 t1 = tangent(n_), t2 = cross(n_, t1);
      auto azimuth = [&](const Vec3& x) { return std::atan2(dot(x - p_, t2), dot(x - p_, t1)); };
      auto wrap = [](double d) { return d > pi ? d - 2. * pi : (d <= -pi ? d + 2. * pi : d); };
      double phi = 0.;
      for(const Arc& arc : arcs_) {
        const double am = azimuth(arc.centre + arc.radius * normalized(arc.bisector));
        phi += wrap(am - azimuth(arc.start)) + wrap(azimuth(arc.end) - am);
      }
      phi = std::min(2. * pi, std::max(pi / 8., phi));
      length *= 2. * pi / phi;
    }
    s.ratio = length / (2. * pi * R);
    // Rounding makes a plane's ratio 1 +- 1e-15: not worth a flag.
    if(s.ratio > 1. + 1e-9) s.flags |= tailor_longer_than_circle;
    const double a = std::asin(std::min(1., s.ratio));
    s.angle = height < 0. ? pi - a : a;
    return s;
  }

  static Vec3 tangent(const Vec3& n)
  {
    // Any unit vector orthogonal to n: cross with the axis least aligned with it.
    const Vec3 axis = std::abs(n[0]) <= std::abs(n[1]) && std::abs(n[0]) <= std::abs(n[2])
                        ? Vec3{{1., 0., 0.}}
                        : (std::abs(n[1]) <= std::abs(n[2]) ? Vec3{{0., 1., 0.}} : Vec3{{0., 0., 1.}});
    return normalized(cross(n, axis));
  }

  const Mesh_arrays& a_;
  const Triangle_arrays& t_;
  const std::vector<Vec3>& normal_;
  std::vector<Vec3> face_normal_;
  std::vector<int> face_stamp_;
  int face_round_ = 0;
  std::vector<int> parent_;
  struct Slot { unsigned round; int label, arc; };
  std::vector<Slot> table_; // crossing label -> first arc, valid when round == table_round_
  unsigned table_round_ = 0;
  std::vector<index> queue_, cut_;
  std::vector<std::size_t> order_;
  std::vector<Arc> arcs_;
  bool count_curves_ = true, isolated_ = false;
  Tailor_measure measure_ = Tailor_measure::length;
  Vec3 p_, n_;
};

/// Twice the largest distance of a vertex of a face from the area centroid
/// of the surface: the diameter of the smallest ball about that centroid
/// holding the mesh.  It equals the diagonal of the bounding box for a box, and unlike an
/// axis-aligned box it does not change when the mesh is rotated.
inline double centroid_ball_diameter(const Mesh_arrays& a, const Triangle_arrays& t)
{
  Vec3 c = {{0., 0., 0.}};
  double area = 0.;
  for(Mesh_arrays::index f = 0; f < t.number_of_faces(); ++f) {
    const Vec3& p = a.point[t.vertex[f][0]];
    const Vec3& q = a.point[t.vertex[f][1]];
    const Vec3& r = a.point[t.vertex[f][2]];
    const double w = norm(cross(q - p, r - p));
    c = c + (w / 3.) * (p + q + r);
    area += w;
  }
  if(area > 0.) c = (1. / area) * c;
  double d2 = 0.;
  for(Mesh_arrays::index v = 0; v < a.number_of_real_vertices; ++v) {
    if(t.face_begin[v] == t.face_begin[v + 1]) continue; // not on the surface
    const Vec3 d = a.point[v] - c;
    d2 = std::max(d2, dot(d, d));
  }
  return 2. * std::sqrt(d2);
}

/// Radii from any range of numbers (`std::vector`, `std::array`, ...).
template <class Range>
std::vector<double> to_radii(const Range& r)
{
  return std::vector<double>(std::begin(r), std::end(r));
}

/// Vertices spread over the surface about `spacing` apart along the edges:
/// taken greedily in increasing edge distance from a canonical vertex of each
/// component (the one farthest from the component's centroid, ties lowest
/// index), a vertex becomes a sample when no sample lies within `spacing` of
/// it.  So the sample depends on the geometry and the connectivity only, not
/// on the numbering (up to exact ties).  `nearest[v]` receives the position in
/// the result of the sample closest to v along the edges.  O(n log n): each
/// acceptance explores only the ball of radius `spacing` where it improves the
/// coverage.
inline std::vector<Mesh_arrays::index> geodesic_sample(const Mesh_arrays& a, double spacing,
                                                       std::vector<Mesh_arrays::index>& nearest)
{
  typedef Mesh_arrays::index index;
  typedef std::pair<double, index> Entry;
  const index n = a.number_of_real_vertices;
  std::vector<index> comp;
  const index nc = connected_components(a, comp);
  std::vector<Vec3> centroid(nc, Vec3{{0., 0., 0.}});
  std::vector<double> count(nc, 0.), far(nc, -1.);
  std::vector<index> seed(nc, -1);
  for(index v = 0; v < n; ++v) {
    for(int k = 0; k < 3; ++k) centroid[comp[v]][k] += a.point[v][k];
    count[comp[v]] += 1.;
  }
  for(index v = 0; v < n; ++v) {
    const Vec3 d = a.point[v] - (1. / count[comp[v]]) * centroid[comp[v]];
    if(dot(d, d) > far[comp[v]]) far[comp[v]] = dot(d, d), seed[comp[v]] = v;
  }
  std::vector<double> d0;
  edge_dijkstra(a, seed, d0);
  std::vector<index> order(n);
  for(index v = 0; v < n; ++v) order[v] = v;
  std::sort(order.begin(), order.end(), [&](index x, index y) { return d0[x] != d0[y] ? d0[x] < d0[y] : x < y; });
  std::vector<double> cover(n, std::numeric_limits<double>::infinity());
  std::vector<index> samples;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > heap;
  for(index s : order) {
    if(cover[s] < spacing) continue;
    samples.push_back(s);
    cover[s] = 0.;
    heap.emplace(0., s);
    while(!heap.empty()) {
      const Entry e = heap.top();
      heap.pop();
      if(e.first > cover[e.second]) continue;
      for(const index* h = a.out_halfedges_begin(e.second); h != a.out_halfedges_end(e.second); ++h) {
        const index u = a.target[*h];
        if(a.is_virtual(u)) continue;
        const double du = e.first + a.length[*h >> 1];
        if(du < cover[u] && du < spacing) cover[u] = du, heap.emplace(du, u);
      }
    }
  }
  // Nearest sample: one multi-source Dijkstra carrying the source (ties: the
  // lower position, i.e. the sample taken first).
  std::vector<double> d(n, std::numeric_limits<double>::infinity());
  nearest.assign(n, -1);
  typedef std::tuple<double, index, index> Labelled; // distance, sample position, vertex
  std::priority_queue<Labelled, std::vector<Labelled>, std::greater<Labelled> > queue;
  for(index i = 0; i < index(samples.size()); ++i) queue.emplace(0., i, samples[i]);
  while(!queue.empty()) {
    const Labelled e = queue.top();
    queue.pop();
    const index v = std::get<2>(e);
    if(nearest[v] != -1) continue;
    nearest[v] = std::get<1>(e);
    d[v] = std::get<0>(e);
    for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
      const index u = a.target[*h];
      if(a.is_virtual(u) || nearest[u] != -1) continue;
      const double du = d[v] + a.length[*h >> 1];
      if(du < d[u]) d[u] = du, queue.emplace(du, std::get<1>(e), u);
      else if(du == d[u]) queue.emplace(du, std::get<1>(e), u);
    }
  }
  return samples;
}

/// Mean length of the real edges of `t`.
inline double mean_edge_length(const Mesh_arrays& a)
{
  double s = 0.;
  std::size_t k = 0;
  for(Mesh_arrays::index h = 0; h < a.number_of_halfedges(); h += 2)
    if(!a.is_virtual(a.target[h]) && !a.is_virtual(a.target[h ^ 1])) s += a.length[h >> 1], ++k;
  return k ? s / double(k) : 0.;
}

inline void check_tailor_radii(const std::vector<double>& radii, double reference_length)
{
  if(radii.empty())
    throw Bad_input(Input_problem::invalid_parameter, "Tailor curvature needs at least one radius");
  for(double r : radii)
    if(!(r > 0.) || !std::isfinite(r))
      throw Bad_input(Input_problem::invalid_parameter,
                      "Tailor radii must be positive and finite, got " + format_value(r));
  if(!(reference_length > 0.) || !std::isfinite(reference_length))
    throw Bad_input(Input_problem::invalid_parameter,
                    "reference_length must be positive and finite, got " + format_value(reference_length));
}

} // namespace internal

/// \ingroup PkgReebSkeletonCurvature
/// Model of `VertexCurvaturePolicy`: the Tailor curvature of Mortara & Patane
/// 2002 as an angle (SPEC section 2 step 1, resolution).
///
/// For a vertex `p` and a radius `R`, let `D` be the connected component of
/// (surface inside the open ball B(p, R)) that contains `p`, and `L` the total
/// length of the sphere curves that bound it (exact on the triangles).  The
/// reported angle `theta` in [0, pi] solves `L = 2 pi R sin theta`, with
/// `theta >= pi/2` when the curves lie below the tangent plane at `p` (the
/// surface bends away from its normal: convex) and `theta < pi/2` above it
/// (concave).  "Below" is decided by the sign of the length-weighted mean
/// height of the curves over the plane through `p` orthogonal to the
/// area-weighted vertex normal.  `theta = pi/2` on a plane, tends to `pi` at a
/// sharp convex tip (`pi - alpha` at the apex of a cone of half-angle `alpha`),
/// is `pi/2 + asin(R / 2r)` on a sphere of radius `r`, and drops below `pi/2`
/// in a pit.  A saddle makes `L > 2 pi R`: `sin theta` is clamped to 1
/// (`theta = pi/2`, flag `tailor_longer_than_circle`).  "Convex" is with
/// respect to the solid on a closed component (normals turned outward by the
/// sign of the enclosed volume, whatever the faces' orientation), and to the
/// faces' orientation on a component with boundary.
///
/// Special cases (each flagged in `Tailor_sample::flags`):
/// - several curves bound `D` (e.g. the ball swallows a limb's whole section
///   and cuts it twice, or a bump pierces it): `L` is their total, as SPEC
///   asks ("the curve(s) through the component of p").  Taking the longest one
///   only would make the middle of a thin limb look like its tip.
/// - a curve ends on the mesh boundary: the arcs sweep an angle `phi` around
///   the normal at `p` (`2 pi` for a full turn) and `L` is extrapolated to
///   `L * 2 pi / phi` (`phi` clamped to [pi/8, 2 pi]), exact on a plane, so a
///   boundary does not look like curvature.  A hole's rim is where the surface
///   ends: seen from far enough inside the ball it looks like a tip.
/// - the sphere misses the component (all of it lies in the ball): `theta = pi`.
/// - a vertex without face (rejected by the package's input checks): `pi/2`.
///
/// Radii are relative to a reference length: by default the diameter of the
/// smallest ball centred at the area centroid of the surface that holds all
/// vertices (the box diagonal for a box; it does not change under rotation,
/// unlike the axis-aligned bounding box).  Default relative radii
/// `default_radii()`; the scalar of `operator()` is the largest `theta` over
/// the radii ("high curvature at one or more radii", SPEC).
///
/// Cost: per vertex, O(faces within the largest radius of p) (the radii
/// grow one component); about 1.7 s for the default radii on the 48k-vertex
/// Cyberware horse with one thread (see `doc/curvature_policies.md`).
/// Deterministic and bit-identical across mesh types (faces visited in an
/// order fixed by vertex numbering) and numbers of threads.
///
/// Named parameters: `vertex_point_map`; `tailor_radii` (a range of
/// relative radii, e.g. `std::vector<double>`); `reference_length` (the
/// length the radii are relative to; pass 1 for absolute radii);
/// `number_of_threads` (default 1; 0 = all hardware threads; the output does
/// not depend on it); `tailor_measure` (`Tailor_measure::length`, default, or
/// `centroid`).
template <class TriangleMesh>
class Tailor_curvature : public internal::Curvature_policy_base<TriangleMesh>
{
  typedef internal::Curvature_policy_base<TriangleMesh> Base;
  typedef Index index;

public:
  /// Relative radii of the multi-resolution set: {0.01, 0.02, 0.04}.
  static std::vector<double> default_radii() { return {0.01, 0.02, 0.04}; }
  /// Default threshold on the scalar (max over radii) of "high curvature":
  /// 0.75 pi (135 degrees), see `doc/curvature_policies.md` for the evidence.
  static double default_threshold() { return 0.75 * internal::pi; }
  /// Radii above this many mean edge lengths are measured on a sample of the
  /// vertices (see `for_each_vertex`); 0 measures every vertex at every radius.
  static double default_sampling() { return 4.; }

  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Tailor_curvature(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
    : Base(tm, np)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    relative_ = internal::to_radii(choose_parameter(get_parameter(np, internal_np::tailor_radii), default_radii()));
    threads_ = choose_parameter(get_parameter(np, internal_np::number_of_threads), 1);
    sampling_ = choose_parameter(get_parameter(np, internal_np::tailor_sampling), default_sampling());
    measure_ = choose_parameter(get_parameter(np, internal_np::tailor_measure), Tailor_measure::length);
    setup(choose_parameter(get_parameter(np, internal_np::reference_length), -1.));
  }

  /// Reuses arrays already built from `tm` with its default vertex index map;
  /// `reference_length <= 0` means the default one.
  Tailor_curvature(const TriangleMesh& tm, std::shared_ptr<const Mesh_arrays> arrays,
                   const std::vector<double>& relative_radii = default_radii(), double reference_length = -1.,
                   int number_of_threads = 1, double sampling = default_sampling(),
                   Tailor_measure measure = Tailor_measure::length)
    : Base(tm, std::move(arrays)), relative_(relative_radii), threads_(number_of_threads), sampling_(sampling),
      measure_(measure)
  {
    setup(reference_length);
  }

  /// `VertexCurvaturePolicy`: the largest `theta` over the radii.
  template <class CurvatureMap>
  void operator()(CurvatureMap k) const { this->write(k, values()); }

  /// All measures: `s[r][v]` for radius `r` and vertex index `v` (counting
  /// the curves makes it about 10% slower than `angles()`).
  void samples(std::vector<std::vector<Tailor_sample> >& s) const
  {
    const index n = this->triangles().number_of_vertices;
    s.assign(radii_.size(), std::vector<Tailor_sample>(n));
    for_each_vertex([&](index v, const std::vector<Tailor_sample>& one) {
      for(std::size_t r = 0; r < one.size(); ++r) s[r][v] = one[r];
    }, true);
  }

  /// `theta[r][v]` for radius `r` and vertex index `v`.
  void angles(std::vector<std::vector<double> >& theta) const
  {
    const index n = this->triangles().number_of_vertices;
    theta.assign(radii_.size(), std::vector<double>(n, 0.));
    for_each_vertex([&](index v, const std::vector<Tailor_sample>& one) {
      for(std::size_t r = 0; r < one.size(); ++r) theta[r][v] = one[r].angle;
    }, false);
  }

  /// Index interface: the largest `theta` over the radii, by vertex index.
  std::vector<double> values() const
  {
    std::vector<double> k(this->triangles().number_of_vertices, 0.);
    for_each_vertex([&](index v, const std::vector<Tailor_sample>& one) {
      for(const Tailor_sample& x : one) k[v] = std::max(k[v], x.angle);
    }, false);
    return k;
  }

  /// The measure at one vertex index for every radius.
  std::vector<Tailor_sample> samples_at(index v) const
  {
    internal::Tailor_engine engine(this->arrays(), this->triangles(), normal_);
    engine.measure(measure_);
    std::vector<Tailor_sample> one(radii_.size());
    engine.sample(v, radii_, one.data());
    return one;
  }

  const std::vector<double>& relative_radii() const { return relative_; }
  /// Absolute radii: relative radii times the reference length, in the input's unit.
  std::vector<double> radii() const
  {
    std::vector<double> r = radii_;
    for(double& x : r) x /= this->arrays().scale;
    return r;
  }
  /// In the input's unit.
  double reference_length() const { return reference_ / this->arrays().scale; }

private:
  // Runs `job(engine, i)` for i in [0, count) over the threads: each has its
  // own engine and owns interleaved blocks of 256, so the output does not
  // depend on the number of threads.
  template <class Job>
  void parallel(index count, bool count_curves, const Job& job) const
  {
    auto work = [&](index first_block, index stride) {
      internal::Tailor_engine engine(this->arrays(), this->triangles(), normal_);
      engine.count_curves(count_curves);
      engine.measure(measure_);
      const index block = 256; // consecutive vertices are close: blocks keep the caches warm
      for(index b = first_block * block; b < count; b += stride * block)
        for(index i = b; i < std::min(count, b + block); ++i) job(engine, i);
    };
    const index threads = std::max<index>(1, std::min<index>(threads_, (count + 255) / 256));
    internal::run_in_threads(int(threads), [&](int t, int stride) { work(index(t), index(stride)); });
  }

  // Calls f(v, samples of v) for every vertex.  A radius above `sampling`
  // mean edge lengths is measured only on a geodesic sample of the vertices
  // (spacing a third of the radius) and every vertex takes the measure of
  // its nearest sample: the measure varies at the scale of the radius, and
  // one query costs the faces in the ball, so measuring every vertex would
  // cost n (R / h)^2, quadratic in n for a radius relative to the shape.
  // Sampled, a radius costs O(n) queries' worth of faces in total.
  template <class F>
  void for_each_vertex(const F& f, bool count_curves) const
  {
    const index n = this->triangles().number_of_vertices;
    std::vector<double> exact;
    std::vector<std::size_t> exact_slot, sampled_slot;
    for(std::size_t k = 0; k < radii_.size(); ++k) {
      if(sampling_ > 0. && radii_[k] > sampling_ * edge_length_) sampled_slot.push_back(k);
      else exact_slot.push_back(k), exact.push_back(radii_[k]);
    }
    // Sampled radii: measure the samples, remember which sample each vertex takes.
    std::vector<std::vector<Tailor_sample> > measured(sampled_slot.size());
    std::vector<std::vector<index> > nearest(sampled_slot.size());
    for(std::size_t j = 0; j < sampled_slot.size(); ++j) {
      const double R = radii_[sampled_slot[j]];
      const std::vector<index> samples = internal::geodesic_sample(this->arrays(), R / 3., nearest[j]);
      measured[j].resize(samples.size());
      const std::vector<double> one_radius(1, R);
      parallel(index(samples.size()), count_curves, [&](internal::Tailor_engine& e, index i) {
        e.sample(samples[i], one_radius, &measured[j][i]);
      });
    }
    std::vector<Tailor_sample> all(radii_.size());
    if(exact.empty()) {
      for(index v = 0; v < n; ++v) {
        for(std::size_t j = 0; j < sampled_slot.size(); ++j) all[sampled_slot[j]] = measured[j][nearest[j][v]];
        f(v, all);
      }
      return;
    }
    // Exact radii at every vertex (in parallel), then f in vertex order.
    std::vector<Tailor_sample> table(std::size_t(n) * exact.size());
    parallel(n, count_curves, [&](internal::Tailor_engine& e, index v) {
      e.sample(v, exact, &table[std::size_t(v) * exact.size()]);
    });
    for(index v = 0; v < n; ++v) {
      for(std::size_t j = 0; j < exact_slot.size(); ++j) all[exact_slot[j]] = table[std::size_t(v) * exact.size() + j];
      for(std::size_t j = 0; j < sampled_slot.size(); ++j) all[sampled_slot[j]] = measured[j][nearest[j][v]];
      f(v, all);
    }
  }

  void setup(double reference_length)
  {
    // Everything here is in the arrays' normalised unit (Mesh_arrays::scale).
    reference_ = reference_length > 0. ? reference_length * this->arrays().scale
                                       : internal::centroid_ball_diameter(this->arrays(), this->triangles());
    internal::check_tailor_radii(relative_, reference_);
    if(threads_ < 0)
      throw Bad_input(Input_problem::invalid_parameter,
                      "number_of_threads must be >= 0, got " + std::to_string(threads_));
    if(threads_ == 0) threads_ = int(std::max(1u, std::thread::hardware_concurrency()));
    radii_.clear();
    for(double r : relative_) radii_.push_back(r * reference_);
    edge_length_ = internal::mean_edge_length(this->arrays());
    const internal::Vertex_geometry g = internal::vertex_geometry(this->arrays(), this->triangles());
    const std::vector<signed char> sign = internal::outward_signs(this->arrays());
    normal_.resize(g.normal.size());
    for(std::size_t v = 0; v < g.normal.size(); ++v) normal_[v] = internal::operator*(double(sign[v]), internal::normalized(g.normal[v]));
  }

  std::vector<double> relative_, radii_;
  double reference_ = 1.;
  int threads_ = 1;
  double sampling_ = default_sampling();
  Tailor_measure measure_ = Tailor_measure::length;
  double edge_length_ = 0.;
  std::vector<Vec3> normal_;
};

/// \ingroup PkgReebSkeletonCurvature
/// Tailor angles of every vertex of `tm` for each radius of `relative_radii`
/// (relative to the reference length of `Tailor_curvature`):
/// `angles[r][v]` for radius `r` and vertex index `v` (the mesh's default
/// vertex index map).  Named parameters: `vertex_point_map`, `reference_length`,
/// `number_of_threads`, `tailor_sampling`, `tailor_measure` (as for `Tailor_curvature`).
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void tailor_angles(const TriangleMesh& tm, const std::vector<double>& relative_radii,
                   std::vector<std::vector<double> >& angles,
                   const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  // Built by hand rather than through `np` so that a CGAL pack works as well.
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tm));
  auto arrays = std::make_shared<const Mesh_arrays>(
    make_mesh_arrays(tm, vpm, CGAL::get_initialized_vertex_index_map(tm)));
  const double reference = choose_parameter(get_parameter(np, internal_np::reference_length), -1.);
  const int threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), 1);
  const double sampling = choose_parameter(get_parameter(np, internal_np::tailor_sampling),
                                           Tailor_curvature<TriangleMesh>::default_sampling());
  const Tailor_measure measure = choose_parameter(get_parameter(np, internal_np::tailor_measure), Tailor_measure::length);
  Tailor_curvature<TriangleMesh>(tm, arrays, relative_radii, reference, threads, sampling, measure).angles(angles);
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_CURVATURE_TAILOR_CURVATURE_H
