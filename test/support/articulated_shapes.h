// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Procedural articulated shapes with ground truth, for judging feature
// points, constrictions and parts on shapes nobody tuned for.
//
// A shape is an implicit model: a body (ellipsoid, torus, cup) and limbs,
// each limb a tube of revolution about a polyline axis whose radius profile
// r(s) (s = arc length along the axis) is known, united by smooth minima.
// Every family draws its proportions from a seed: the number of arms, their
// directions, lengths and radii, bends at joints, and where necks are.
// From the model follow, exactly:
//   - the limb tips (apex of each free end cap) and their radii,
//   - the necks: local minima of a limb's r(s) at least `neck_min_depth`
//     (12 %) narrower than the widest section on each side of it within the
//     limb (the body counts as wider than any section on the side where a
//     limb leaves it), with their centre on the axis, axis direction and
//     radius; minima shallower than that but deeper than `shallow_min_depth` (3 %) are
//     `shallow` (neither required nor wrong),
//   - the junctions: where a limb leaves the body (the exit ring's centre),
//     with the limb's radius there,
//   - the genus (checked on every mesh by its Euler characteristic),
//   - a part label for every face: the piece whose own field is lowest at
//     the face's centroid, and for a limb the stretch between two necks.
// The model is meshed by marching tetrahedra (procedural_shapes.h) and then
// re-meshed with CGAL's isotropic remeshing to a target edge length, so the
// triangles look like those of scanned-and-remeshed models, not like a
// lattice.  Variants (`make_variant`): a similarity (random rotation, scale,
// translation), Gaussian noise along the normals of sigma 0.1 / 0.2 / 0.5 %
// of the bounding-box diagonal, and re-meshing at 1.6x and 0.6x the edge
// length.  The ground truth follows every variant.
//
// Families: star (3-8 arms), hand (5 fingers with phalanges, a forearm),
// quadruped (4 two-segment legs, neck and head, tail), humanoid (head on a
// neck, arms, legs with feet), octopus (mantle and 8 tapering tentacles),
// plush (a teddy: round body and head, four stubby limbs, two ears),
// cup (genus 1), torus (plain, chains of genus 2-3, or with arms),
// necked_tube (1-3 necks of known radius), tapered_tube (monotone radius, no
// neck).  Everything is deterministic for a seed (Seeded_random, libm only),
// and the same under every compiler: each random number is drawn in its own
// statement, never two in the arguments of one call (see `chain`).

#ifndef REEB_SKELETON_TESTING_ARTICULATED_SHAPES_H
#define REEB_SKELETON_TESTING_ARTICULATED_SHAPES_H

#include "mesh_transforms.h"
#include "procedural_shapes.h"

#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace Reeb_skeleton {
namespace testing {

/// A neck: a local minimum of a limb's radius (see the file comment).
struct Neck_truth
{
  Point_3 center;           ///< on the limb's axis
  Vector_3 axis;            ///< unit direction of the axis there
  double radius = 0.;       ///< the tube's radius at the neck
  double tube_radius = 0.;  ///< the smaller of the widest radii on its two sides
  double depth = 0.;        ///< 1 - radius / tube_radius
  std::size_t limb = 0;
};

/// Where a limb leaves the body; a detection there is neither right nor wrong.
struct Junction_truth
{
  Point_3 center;
  double radius = 0.;       ///< the limb's radius where it leaves the body
};

struct Tip_truth
{
  Point_3 point;            ///< apex of the end cap
  double radius = 0.;       ///< radius of the cap
};

/// What a generated shape is known to be.
struct Shape_truth
{
  std::string family;
  std::uint32_t seed = 0;
  long genus = 0;
  std::vector<Tip_truth> tips;
  std::vector<Neck_truth> necks;
  std::vector<Neck_truth> shallow;   ///< minima between 3 % and 12 % deep
  std::vector<Junction_truth> junctions;
  std::size_t number_of_parts = 0;
  double min_radius = 0.;            ///< thinnest exposed tube radius

  /// Feature points a shape description should give: one per limb tip, and
  /// at least the two ends of a diameter.
  std::size_t expected_feature_points() const { return std::max<std::size_t>(tips.size(), 2); }
};

namespace articulated {

using detail::Vec;

constexpr double neck_min_depth = 0.12;
constexpr double shallow_min_depth = 0.03;

inline Vec unit(const Vec& v) { return detail::normalized(v); }

/// Rotation of v about the unit axis a by angle t (Rodrigues).
inline Vec rotate(const Vec& v, const Vec& a, double t)
{
  const double c = std::cos(t), s = std::sin(t);
  return c * v + s * detail::cross(a, v) + (1. - c) * detail::dot(a, v) * a;
}

inline double smoothstep(double u) { return u <= 0. ? 0. : (u >= 1. ? 1. : u * u * (3. - 2. * u)); }

/// A tube of revolution about a polyline axis.  Within segment i the base
/// radius goes from R_i to R_{i+1} by a smoothstep (so r' = 0 at every joint,
/// where the segments' spherical caps then meet the tubes tangentially), and
/// is multiplied by 1 - depth (1 - x^2)^3, x = (s - centre) / half_width, for
/// every bump (a neck) whose support holds no joint other than its centre.
/// Each segment's field is (distance to the axis) - r(s) with the projection
/// clamped to the segment: the zero set is the tube, closed by spheres.
struct Limb
{
  struct Bump
  {
    double s, half_width, depth;
  };

  std::vector<Vec> joint;
  std::vector<double> joint_radius;
  std::vector<Bump> bumps;
  bool free_root = false;  ///< the root end is a tip too (no body)
  double blend = 0.;       ///< smooth-union width with what came before

  // derived by `finish`
  std::vector<double> s0, length;
  std::vector<Vec> dir;
  Vec bound_center{0, 0, 0};
  double bound_radius = 0.;

  double total_length() const { return s0.back() + length.back(); }

  void finish()
  {
    s0.clear(), length.clear(), dir.clear();
    double s = 0.;
    for(std::size_t i = 0; i + 1 < joint.size(); ++i) {
      const Vec d = joint[i + 1] - joint[i];
      s0.push_back(s);
      length.push_back(detail::norm(d));
      dir.push_back(unit(d));
      s += length.back();
    }
    Vec lo = joint[0], hi = joint[0];
    for(const Vec& p : joint) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    bound_center = 0.5 * (lo + hi);
    bound_radius = 0.5 * detail::norm(hi - lo) + *std::max_element(joint_radius.begin(), joint_radius.end());
  }

  double base_radius(double s) const
  {
    std::size_t i = 0;
    while(i + 1 < s0.size() && s >= s0[i + 1]) ++i;
    const double u = (s - s0[i]) / length[i];
    return joint_radius[i] + (joint_radius[i + 1] - joint_radius[i]) * smoothstep(u);
  }

  double radius(double s) const
  {
    double r = base_radius(s);
    for(const Bump& b : bumps) {
      const double x = (s - b.s) / b.half_width;
      if(std::abs(x) < 1.) r *= 1. - b.depth * std::pow(1. - x * x, 3);
    }
    return r;
  }

  Vec axis_point(double s) const
  {
    std::size_t i = 0;
    while(i + 1 < s0.size() && s >= s0[i + 1]) ++i;
    return joint[i] + (s - s0[i]) * dir[i];
  }

  Vec axis_direction(double s) const
  {
    std::size_t i = 0;
    while(i + 1 < s0.size() && s >= s0[i + 1]) ++i;
    return dir[i];
  }

  /// Field value at p; `s_at` receives the arc length of p's projection.
  double field(const Vec& p, double* s_at = nullptr) const
  {
    double best = std::numeric_limits<double>::infinity(), best_s = 0.;
    for(std::size_t i = 0; i < dir.size(); ++i) {
      const double t = std::max(0., std::min(length[i], detail::dot(p - joint[i], dir[i])));
      const double v = detail::norm(p - (joint[i] + t * dir[i])) - radius(s0[i] + t);
      if(v < best) best = v, best_s = s0[i] + t;
    }
    if(s_at) *s_at = best_s;
    return best;
  }

  double lower_bound(const Vec& p) const { return detail::norm(p - bound_center) - bound_radius; }
};

/// Ellipsoid with centre c, orthonormal frame e[0..2] and semi-axes a[0..2];
/// the field is Quilez's first-order distance estimate (exact zero set).
struct Ellipsoid
{
  Vec c{0, 0, 0};
  std::array<Vec, 3> e{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  std::array<double, 3> a{{1, 1, 1}};

  double field(const Vec& p) const
  {
    const Vec d = p - c;
    double k0 = 0., k1 = 0.;
    for(int i = 0; i < 3; ++i) {
      const double q = detail::dot(d, e[i]);
      k0 += (q / a[i]) * (q / a[i]);
      k1 += (q / (a[i] * a[i])) * (q / (a[i] * a[i]));
    }
    k0 = std::sqrt(k0), k1 = std::sqrt(k1);
    if(k1 == 0.) return -*std::min_element(a.begin(), a.end());
    return k0 * (k0 - 1.) / k1;
  }

  double bound_radius() const { return *std::max_element(a.begin(), a.end()); }
};

/// One piece of a model: a field, a bound for culling, a blend width, and
/// its part labels.
struct Piece
{
  std::function<double(const Vec&, double*)> field;
  std::function<double(const Vec&)> lower_bound;
  double blend = 0.;                     ///< smooth-union width (0: hard)
  std::function<int(double)> part_at;    ///< part label from the arc length (limbs) or constant
};

/// An implicit shape and its ground truth (in model coordinates).
class Shape_model
{
public:
  Shape_truth truth;
  std::vector<Piece> pieces;
  std::vector<Limb> limbs;           ///< kept for the ground truth
  Vec box_lo{0, 0, 0}, box_hi{0, 0, 0};

  double field(const Vec& p) const
  {
    double f = std::numeric_limits<double>::infinity();
    for(const Piece& q : pieces) {
      if(q.lower_bound(p) > f + q.blend) continue; // cannot change the smooth minimum
      const double v = q.field(p, nullptr);
      f = q.blend > 0. && std::isfinite(f) ? detail::smooth_min(f, v, q.blend) : std::min(f, v);
    }
    return f;
  }

  /// Ground-truth part label at p: the piece of lowest own field.
  int part(const Vec& p) const
  {
    double best = std::numeric_limits<double>::infinity(), s = 0.;
    int label = 0;
    for(const Piece& q : pieces) {
      if(q.lower_bound(p) > best) continue;
      double sq = 0.;
      const double v = q.field(p, &sq);
      if(v < best) best = v, s = sq, label = q.part_at(s);
    }
    return label;
  }
};

/// Builds model pieces and the ground truth while a family lays out its shape.
class Model_builder
{
public:
  explicit Model_builder(std::string family, std::uint32_t seed)
  {
    m_.truth.family = std::move(family);
    m_.truth.seed = seed;
  }

  int new_part() { return int(m_.truth.number_of_parts++); }

  void add_ellipsoid(const Ellipsoid& e, double blend = 0.)
  {
    const int part = new_part();
    Piece p;
    p.field = [e](const Vec& x, double*) { return e.field(x); };
    p.lower_bound = [e](const Vec& x) {
      // the estimate is >= (|d| / a_max - 1) a_min outside
      const double amin = *std::min_element(e.a.begin(), e.a.end());
      return (detail::norm(x - e.c) / e.bound_radius() - 1.) * amin - 1e-9;
    };
    p.blend = blend;
    p.part_at = [part](double) { return part; };
    grow_box(e.c, e.bound_radius());
    body_.push_back(std::make_shared<Ellipsoid>(e));
    m_.pieces.push_back(std::move(p));
  }

  void add_piece(Piece p, const Vec& center, double radius, bool is_body = true)
  {
    grow_box(center, radius);
    if(is_body) {
      auto f = p.field;
      body_fields_.push_back([f](const Vec& x) { return f(x, nullptr); });
    }
    m_.pieces.push_back(std::move(p));
  }

  /// Adds a limb; computes its necks, junction, tips and part labels.
  void add_limb(Limb l)
  {
    l.finish();
    const std::size_t id = m_.limbs.size();
    const double S = l.total_length();
    // Where it leaves the body: the first axis sample outside every body piece.
    double s_exit = 0.;
    if(!l.free_root) {
      const int n = 2000;
      for(int i = 0; i <= n; ++i) {
        const double s = S * double(i) / n;
        if(body_field(l.axis_point(s)) > 0.) { s_exit = s; break; }
      }
      Junction_truth j;
      j.center = detail::to_point(l.axis_point(s_exit));
      j.radius = l.radius(s_exit);
      m_.truth.junctions.push_back(j);
    }
    // Necks: local minima of r(s) on the exposed part.
    const int n = 4000;
    std::vector<double> r(n + 1), s(n + 1);
    for(int i = 0; i <= n; ++i) s[i] = s_exit + (S - s_exit) * double(i) / n, r[i] = l.radius(s[i]);
    std::vector<double> neck_s;
    for(int i = 1; i < n; ++i) {
      if(!(r[i] < r[i - 1] && r[i] <= r[i + 1])) continue;
      // Left of a limb that leaves a body lies the body, wider than the limb.
      const double left = l.free_root ? *std::max_element(r.begin(), r.begin() + i + 1)
                                      : std::numeric_limits<double>::infinity();
      const double right = *std::max_element(r.begin() + i, r.end());
      const double tube = std::min(left, right);
      const double depth = 1. - r[i] / tube;
      if(depth < shallow_min_depth) continue;
      Neck_truth k;
      k.center = detail::to_point(l.axis_point(s[i]));
      const Vec d = l.axis_direction(s[i]);
      k.axis = Vector_3(d.x, d.y, d.z);
      k.radius = r[i], k.tube_radius = tube, k.depth = depth, k.limb = id;
      if(depth >= neck_min_depth) {
        m_.truth.necks.push_back(k);
        neck_s.push_back(s[i]);
      } else {
        m_.truth.shallow.push_back(k);
      }
    }
    // Tips.
    auto tip = [&](const Vec& p, const Vec& out, double rad) {
      Tip_truth t;
      t.point = detail::to_point(p + rad * out);
      t.radius = rad;
      m_.truth.tips.push_back(t);
    };
    tip(l.joint.back(), l.dir.back(), l.joint_radius.back() * bump_factor(l, S));
    if(l.free_root) tip(l.joint.front(), -1. * l.dir.front(), l.joint_radius.front() * bump_factor(l, 0.));
    // Thinnest exposed radius.
    note_radius(*std::min_element(r.begin(), r.end()));
    // Parts: one per stretch between necks.
    const int first = int(m_.truth.number_of_parts);
    m_.truth.number_of_parts += neck_s.size() + 1;
    Piece p;
    auto shared = std::make_shared<Limb>(l);
    p.field = [shared](const Vec& x, double* sa) { return shared->field(x, sa); };
    p.lower_bound = [shared](const Vec& x) { return shared->lower_bound(x); };
    p.blend = l.blend;
    p.part_at = [first, neck_s](double sa) {
      return first + int(std::upper_bound(neck_s.begin(), neck_s.end(), sa) - neck_s.begin());
    };
    grow_box(l.bound_center, l.bound_radius);
    m_.pieces.push_back(std::move(p));
    m_.limbs.push_back(std::move(l));
  }

  void set_genus(long g) { m_.truth.genus = g; }
  void add_junction(const Junction_truth& j) { m_.truth.junctions.push_back(j); }
  /// Records a tube radius of a piece that is not a limb (tori, handles).
  void note_radius(double r) { m_.truth.min_radius = m_.truth.min_radius == 0. ? r : std::min(m_.truth.min_radius, r); }

  Shape_model finish() { return std::move(m_); }

  /// Field of the body pieces added so far (for junctions).
  double body_field(const Vec& p) const
  {
    double f = std::numeric_limits<double>::infinity();
    for(const auto& e : body_) f = std::min(f, e->field(p));
    for(const auto& b : body_fields_) f = std::min(f, b(p));
    return f;
  }

private:
  static double bump_factor(const Limb& l, double s)
  {
    double f = 1.;
    for(const Limb::Bump& b : l.bumps) {
      const double x = (s - b.s) / b.half_width;
      if(std::abs(x) < 1.) f *= 1. - b.depth * std::pow(1. - x * x, 3);
    }
    return f;
  }

  void grow_box(const Vec& c, double r)
  {
    if(first_box_) {
      m_.box_lo = {c.x - r, c.y - r, c.z - r}, m_.box_hi = {c.x + r, c.y + r, c.z + r};
      first_box_ = false;
      return;
    }
    m_.box_lo = {std::min(m_.box_lo.x, c.x - r), std::min(m_.box_lo.y, c.y - r), std::min(m_.box_lo.z, c.z - r)};
    m_.box_hi = {std::max(m_.box_hi.x, c.x + r), std::max(m_.box_hi.y, c.y + r), std::max(m_.box_hi.z, c.z + r)};
  }

  Shape_model m_;
  std::vector<std::shared_ptr<Ellipsoid> > body_;
  std::vector<std::function<double(const Vec&)> > body_fields_;
  bool first_box_ = true;
};

/// Uniform random helpers over `Seeded_random`.
struct Dice
{
  Seeded_random rnd;
  explicit Dice(std::uint32_t seed) : rnd(seed * 2654435761u + 12345u) {}
  double uniform(double a, double b) { return a + (b - a) * rnd.uniform(); }
  bool chance(double p) { return rnd.uniform() < p; }
  std::size_t below(std::size_t n) { return std::size_t(rnd.below(n)); }
  Vec direction()
  {
    // Marsaglia: uniform on the sphere.
    while(true) {
      const double a = uniform(-1, 1), b = uniform(-1, 1), q = a * a + b * b;
      if(q >= 1. || q == 0.) continue;
      const double t = 2. * std::sqrt(1. - q);
      return {a * t, b * t, 1. - 2. * q};
    }
  }
  std::array<Vec, 3> frame()
  {
    const Matrix_3 R = random_rotation(std::uint32_t(rnd.below(1u << 30)));
    return {{{R[0][0], R[1][0], R[2][0]}, {R[0][1], R[1][1], R[2][1]}, {R[0][2], R[1][2], R[2][2]}}};
  }
};

/// Any unit vector perpendicular to d.
inline Vec perpendicular(const Vec& d)
{
  Vec e1, e2;
  detail::frame(d, e1, e2);
  return e1;
}

// The families below draw every random number into a named local before the
// call that uses it: the order in which a compiler evaluates a call's
// arguments is unspecified (GCC goes right to left, clang left to right), so
// draws in two arguments made a seed's shape depend on the compiler.  The
// locals are drawn in GCC's former order, which keeps the shapes that the
// figures of doc/shape_quality.md were measured on.
/// A limb from `start` along the directions `dirs` with segment lengths
/// `lengths`, joint radii `radii` (dirs.size() + 1 of them).
inline Limb chain(const Vec& start, const std::vector<Vec>& dirs, const std::vector<double>& lengths,
                  const std::vector<double>& radii, double blend)
{
  Limb l;
  l.joint.push_back(start);
  for(std::size_t i = 0; i < dirs.size(); ++i) l.joint.push_back(l.joint.back() + lengths[i] * unit(dirs[i]));
  l.joint_radius = radii;
  l.blend = blend;
  return l;
}

/// Adds to `l` (finished or not) a neck of relative depth `depth` at arc
/// length s, half-width w.
inline void add_neck(Limb& l, double s, double w, double depth) { l.bumps.push_back({s, w, depth}); }

/// Arc lengths of the joints of a limb (before `finish`).
inline std::vector<double> joint_arc_lengths(const Limb& l)
{
  std::vector<double> s(1, 0.);
  for(std::size_t i = 0; i + 1 < l.joint.size(); ++i) s.push_back(s.back() + detail::norm(l.joint[i + 1] - l.joint[i]));
  return s;
}

/// Whether a neck at s of half-width w keeps its support clear of joints
/// (other than a joint at its centre) and of [0, lo] and [hi, end].
inline bool neck_fits(const Limb& l, double s, double w, double lo, double hi)
{
  if(s - w < lo || s + w > hi) return false;
  for(double j : joint_arc_lengths(l))
    if(std::abs(j - s) > 1e-9 && std::abs(j - s) < w) return false;
  for(const Limb::Bump& b : l.bumps)
    if(std::abs(b.s - s) < b.half_width + w) return false;
  return true;
}

/// Tries a few times to add a neck somewhere on [lo, hi] of the limb.
inline void try_neck(Dice& dice, Limb& l, double lo, double hi, double depth_lo = 0.2, double depth_hi = 0.42)
{
  for(int attempt = 0; attempt < 12; ++attempt) {
    const double s = dice.uniform(lo, hi);
    double r = 0.;
    {
      Limb t = l;
      t.finish();
      r = t.base_radius(std::min(s, t.total_length()));
    }
    const double w = dice.uniform(1.1, 1.8) * r;
    if(neck_fits(l, s, w, lo, hi)) {
      add_neck(l, s, w, dice.uniform(depth_lo, depth_hi));
      return;
    }
  }
}

/// Directions with pairwise angles of at least `min_angle` (radians), by
/// rejection; lowers the bound by 5 % after every 2000 failures.
inline std::vector<Vec> spread_directions(Dice& dice, std::size_t k, double min_angle)
{
  std::vector<Vec> d;
  int failures = 0;
  while(d.size() < k) {
    const Vec v = dice.direction();
    bool ok = true;
    for(const Vec& u : d) ok = ok && detail::dot(u, v) < std::cos(min_angle);
    if(ok) {
      d.push_back(v);
      continue;
    }
    if(++failures % 2000 == 0) min_angle *= 0.95;
  }
  return d;
}

// ---------------------------------------------------------------------------
// Families
// ---------------------------------------------------------------------------

/// A star with `k` arms (k = 0: 3 to 8, drawn from the seed).
inline Shape_model star(std::uint32_t seed, std::size_t arms = 0)
{
  Dice dice(seed);
  Model_builder b("star", seed);
  const std::size_t drawn = 3 + dice.below(6);
  const std::size_t k = arms ? arms : drawn;
  Ellipsoid body;
  body.e = dice.frame();
  body.a = {{1., dice.uniform(0.78, 1.), dice.uniform(0.78, 1.)}};
  b.add_ellipsoid(body);
  const std::vector<Vec> dirs = spread_directions(dice, k, 1.15);
  for(const Vec& d : dirs) {
    const double R0 = dice.uniform(0.2, 0.32), R1 = R0 * dice.uniform(0.5, 0.95);
    const double L = dice.uniform(1.9, 3.2);
    Limb l;
    if(dice.chance(0.5)) {
      l = chain(0.15 * d, {d}, {L}, {R0, R1}, 0.5 * R0);
    } else { // bent once
      const Vec axis = perpendicular(d);
      const double bend = dice.uniform(0.1, 0.45), turn = dice.uniform(0, 6.283);
      const Vec d2 = rotate(d, rotate(axis, d, turn), bend);
      const double u = dice.uniform(0.5, 0.7);
      l = chain(0.15 * d, {d, d2}, {u * L, (1 - u) * L}, {R0, 0.5 * (R0 + R1), R1}, 0.5 * R0);
    }
    if(dice.chance(0.35)) try_neck(dice, l, 1.3 + 2. * R0, L - 2.5 * R1);
    b.add_limb(l);
  }
  b.set_genus(0);
  return b.finish();
}

inline Shape_model hand(std::uint32_t seed)
{
  Dice dice(seed);
  Model_builder b("hand", seed);
  const double sc = dice.uniform(0.92, 1.08);
  Ellipsoid palm;
  palm.a = {{1.0 * sc, 1.1 * dice.uniform(0.92, 1.08), 0.32 * dice.uniform(0.9, 1.1)}};
  b.add_ellipsoid(palm);
  const double H = palm.a[1];
  // forearm
  {
    const double R = dice.uniform(0.32, 0.4);
    const double wrist = R * dice.uniform(1.0, 1.15), length = H + dice.uniform(0.6, 1.0);
    Limb l = chain({0, -0.3, 0}, {{dice.uniform(-0.1, 0.1), -1, 0}}, {length}, {R, wrist}, 0.5 * R);
    if(dice.chance(0.6)) try_neck(dice, l, H - 0.3 + 0.2, H + 0.4, 0.15, 0.3);
    b.add_limb(l);
  }
  // four fingers, fanned
  const double fan = dice.uniform(0.05, 0.14);
  const double curl_axis_sign = dice.chance(0.5) ? 1. : -1.;
  for(int i = 0; i < 4; ++i) {
    const double x = (-0.66 + 0.44 * i) * palm.a[0];
    const double angle = (i - 1.5) * fan + dice.uniform(-0.04, 0.04);
    Vec d{std::sin(angle), std::cos(angle), 0};
    const double scale = (i == 1 || i == 2 ? 1.25 : 1.05) * dice.uniform(0.85, 1.15);
    const double R = dice.uniform(0.16, 0.19) * sc;
    const std::vector<double> len = {0.55 * scale + 0.45, 0.36 * scale, 0.3 * scale};
    std::vector<Vec> dirs(1, d);
    const Vec side{std::cos(angle), -std::sin(angle), 0}; // curl about this axis, towards the palm side
    for(int j = 1; j < 3; ++j) dirs.push_back(rotate(dirs.back(), side, curl_axis_sign * dice.uniform(0., 0.45)));
    Limb l = chain({x, 0.55 * H, 0}, dirs, len, {R, R * 0.95, R * 0.88, R * 0.8}, 0.45 * R);
    const std::vector<double> js = joint_arc_lengths(l);
    for(int j = 1; j <= 2; ++j)
      if(dice.chance(0.5)) {
        const double w = dice.uniform(0.9, 1.3) * R;
        if(neck_fits(l, js[j], w, js[0] + 0.5 * H, js.back() - 1.5 * R)) add_neck(l, js[j], w, dice.uniform(0.16, 0.3));
      }
    b.add_limb(l);
  }
  // thumb
  {
    const double R = dice.uniform(0.17, 0.21) * sc;
    const Vec d = unit({1, dice.uniform(0.3, 0.9), dice.uniform(-0.2, 0.5)});
    const Vec d2 = rotate(d, unit({0, 0, 1}), dice.uniform(0.1, 0.5));
    Limb l = chain({0.55 * palm.a[0], -0.25 * H, 0}, {d, d2}, {0.55 + dice.uniform(0.25, 0.45), dice.uniform(0.35, 0.5)},
                   {R, 0.9 * R, 0.8 * R}, 0.45 * R);
    const std::vector<double> js = joint_arc_lengths(l);
    if(dice.chance(0.5)) {
      const double w = dice.uniform(0.9, 1.3) * R;
      if(neck_fits(l, js[1], w, 0.6, js.back() - 1.5 * R)) add_neck(l, js[1], w, dice.uniform(0.16, 0.3));
    }
    b.add_limb(l);
  }
  b.set_genus(0);
  return b.finish();
}

inline Shape_model quadruped(std::uint32_t seed)
{
  Dice dice(seed);
  Model_builder b("quadruped", seed);
  Ellipsoid body;
  body.a = {{1.6 * dice.uniform(0.85, 1.15), 0.6 * dice.uniform(0.85, 1.1), 0.62 * dice.uniform(0.85, 1.1)}};
  b.add_ellipsoid(body);
  const double ax = body.a[0], ay = body.a[1], az = body.a[2];
  // legs
  for(int i = 0; i < 4; ++i) {
    const double sx = i < 2 ? 1. : -1., sy = i % 2 ? 1. : -1.;
    const Vec hip{sx * 0.62 * ax, sy * 0.42 * ay, -0.2 * az};
    const double R0 = dice.uniform(0.2, 0.27), Rk = R0 * dice.uniform(0.62, 0.8), Rh = Rk * dice.uniform(0.85, 1.1);
    const Vec d1 = unit({dice.uniform(-0.15, 0.15), sy * dice.uniform(0., 0.15), -1});
    const Vec d2 = rotate(d1, {0, 1, 0}, dice.uniform(-0.35, 0.35));
    Limb l = chain(hip, {d1, d2}, {0.8 * az + dice.uniform(0.7, 1.1), dice.uniform(0.7, 1.0)}, {R0, Rk, Rh}, 0.5 * R0);
    const std::vector<double> js = joint_arc_lengths(l);
    if(dice.chance(0.5)) {
      const double w = dice.uniform(1.0, 1.5) * Rk;
      if(neck_fits(l, js[1], w, 0.8 * az + 2. * R0, js.back() - 2. * Rh)) add_neck(l, js[1], w, dice.uniform(0.16, 0.3));
    }
    b.add_limb(l);
  }
  // neck and head: the head is the widening last segment
  {
    const double Rn = dice.uniform(0.26, 0.34), Rhead = dice.uniform(0.32, 0.42), Rthin = Rhead * dice.uniform(0.55, 0.75);
    const Vec d1 = unit({dice.uniform(0.4, 0.9), 0, dice.uniform(0.6, 1.0)});
    const Vec d2 = unit({1, 0, dice.uniform(-0.5, 0.1)});
    Limb l = chain({0.7 * ax, 0, 0.2 * az}, {d1, d2}, {0.4 * ax + dice.uniform(0.7, 1.1), dice.uniform(0.55, 0.8)},
                   {Rn, Rthin, Rhead}, 0.5 * Rn);
    b.add_limb(l);
  }
  // tail
  {
    const double R = dice.uniform(0.09, 0.13);
    const Vec d1 = unit({-1, 0, dice.uniform(0.1, 0.7)});
    const Vec d2 = rotate(d1, {0, 1, 0}, dice.uniform(-0.5, 0.5));
    Limb l = chain({-0.8 * ax, 0, 0.25 * az}, {d1, d2}, {0.2 * ax + dice.uniform(0.5, 0.8), dice.uniform(0.4, 0.7)},
                   {R, 0.85 * R, 0.75 * R}, 0.6 * R);
    b.add_limb(l);
  }
  b.set_genus(0);
  return b.finish();
}

inline Shape_model humanoid(std::uint32_t seed)
{
  Dice dice(seed);
  Model_builder b("humanoid", seed);
  Ellipsoid torso;
  torso.a = {{0.45 * dice.uniform(0.9, 1.15), 0.26 * dice.uniform(0.9, 1.15), 0.78 * dice.uniform(0.9, 1.1)}};
  b.add_ellipsoid(torso);
  const double W = torso.a[0], Hh = torso.a[2];
  // head on a neck
  {
    const double Rn = dice.uniform(0.13, 0.16), Rhead = dice.uniform(0.22, 0.28);
    const std::vector<double> len = {0.4 * Hh + dice.uniform(0.12, 0.22), dice.uniform(0.25, 0.35)};
    const std::vector<Vec> dirs = {{0, dice.uniform(-0.1, 0.1), 1}, {0, dice.uniform(-0.2, 0.2), 1}};
    Limb l = chain({0, 0, 0.6 * Hh}, dirs, len, {Rn, 0.9 * Rn, Rhead}, 0.5 * Rn);
    b.add_limb(l);
  }
  // arms
  for(int side = -1; side <= 1; side += 2) {
    const double R0 = dice.uniform(0.1, 0.13), Re = R0 * dice.uniform(0.8, 0.92), Rw = Re * dice.uniform(0.75, 0.9);
    const Vec d1 = unit({double(side), 0, -dice.uniform(0.2, 1.4)});
    const Vec d2 = rotate(d1, {0, 1, 0}, -side * dice.uniform(0., 0.6));
    const bool hand_bulb = dice.chance(0.6);
    std::vector<Vec> dirs = {d1, d2};
    std::vector<double> len = {0.55 * W + dice.uniform(0.5, 0.7), dice.uniform(0.5, 0.65)}, rad = {R0, Re, Rw};
    if(hand_bulb) dirs.push_back(d2), len.push_back(dice.uniform(0.18, 0.26)), rad.push_back(Rw * dice.uniform(1.25, 1.5));
    Limb l = chain({side * 0.6 * W, 0, 0.62 * Hh}, dirs, len, rad, 0.5 * R0);
    const std::vector<double> js = joint_arc_lengths(l);
    if(dice.chance(0.4)) {
      const double w = dice.uniform(1.0, 1.4) * Re;
      if(neck_fits(l, js[1], w, 0.55 * W + 2. * R0, js[2] - 2. * Rw)) add_neck(l, js[1], w, dice.uniform(0.16, 0.3));
    }
    b.add_limb(l);
  }
  // legs with feet
  for(int side = -1; side <= 1; side += 2) {
    const double R0 = dice.uniform(0.17, 0.21), Rk = R0 * dice.uniform(0.68, 0.8), Ra = Rk * dice.uniform(0.65, 0.8);
    const Vec d1 = unit({side * dice.uniform(0.05, 0.25), dice.uniform(-0.1, 0.1), -1});
    const Vec d2 = rotate(d1, {1, 0, 0}, dice.uniform(-0.35, 0.1));
    const Vec foot = unit({0, -1, dice.uniform(-0.2, 0.1)});
    const double Rf = Ra * dice.uniform(0.95, 1.1);
    const std::vector<double> len = {0.4 * Hh + dice.uniform(0.7, 0.9), dice.uniform(0.7, 0.9), dice.uniform(0.22, 0.3)};
    Limb l = chain({side * 0.5 * W, 0, -0.6 * Hh}, {d1, d2, foot}, len, {R0, Rk, Ra, Rf}, 0.5 * R0);
    const std::vector<double> js = joint_arc_lengths(l);
    if(dice.chance(0.4)) {
      const double w = dice.uniform(1.0, 1.4) * Rk;
      if(neck_fits(l, js[1], w, 0.4 * Hh + 2. * R0, js[2] - 2. * Ra)) add_neck(l, js[1], w, dice.uniform(0.16, 0.3));
    }
    b.add_limb(l);
  }
  b.set_genus(0);
  return b.finish();
}

inline Shape_model octopus(std::uint32_t seed)
{
  Dice dice(seed);
  Model_builder b("octopus", seed);
  Ellipsoid body;
  body.a = {{0.8 * dice.uniform(0.9, 1.1), 0.8 * dice.uniform(0.9, 1.1), 0.7 * dice.uniform(0.9, 1.1)}};
  b.add_ellipsoid(body);
  // mantle: a rounded sack above the body
  {
    const double R = dice.uniform(0.55, 0.7);
    const double top = R * dice.uniform(0.75, 0.95), length = dice.uniform(1.2, 1.6);
    const Vec up = unit({0, dice.uniform(-0.5, 0.), 1});
    Limb l = chain({0, 0, 0.1}, {up}, {length}, {R, top}, 0.35);
    b.add_limb(l);
  }
  const double phase = dice.uniform(0, 6.283);
  for(int i = 0; i < 8; ++i) {
    const double phi = phase + 6.2831853 * i / 8 + dice.uniform(-0.12, 0.12);
    const Vec out{std::cos(phi), std::sin(phi), 0};
    const Vec tangent{-std::sin(phi), std::cos(phi), 0};
    const Vec d1 = unit(out + Vec{0, 0, -dice.uniform(0.5, 1.3)});
    const Vec d2 = rotate(d1, tangent, dice.uniform(-0.5, 0.3));
    const Vec d3 = rotate(d2, tangent, dice.uniform(-0.5, 0.5));
    const double R0 = dice.uniform(0.19, 0.24);
    const double Rtip = dice.uniform(0.4, 0.46) * R0;
    const std::vector<double> len = {dice.uniform(0.9, 1.2), dice.uniform(0.7, 1.0), dice.uniform(0.6, 0.9)};
    Limb l = chain(0.35 * out + Vec{0, 0, -0.3}, {d1, d2, d3}, len, {R0, 0.72 * R0, 0.52 * R0, Rtip}, 0.3);
    b.add_limb(l);
  }
  b.set_genus(0);
  return b.finish();
}

/// A plush toy: a round body and a round head with short, blunt limbs and
/// two small ears, whose ends are wider than their length (the stubby
/// protrusions of a teddy bear, where the other families' limbs are tubes
/// several times longer than wide).  Six tips: four paws and two ears; eight
/// parts.
inline Shape_model plush(std::uint32_t seed)
{
  Dice dice(seed);
  Model_builder b("plush", seed);
  Ellipsoid body;
  body.a = {{0.55 * dice.uniform(0.9, 1.15), 0.45 * dice.uniform(0.9, 1.15), 0.7 * dice.uniform(0.9, 1.1)}};
  b.add_ellipsoid(body);
  const double ax = body.a[0], ay = body.a[1], az = body.a[2];
  const double Rh = dice.uniform(0.38, 0.48);
  Ellipsoid head;
  head.c = {0, dice.uniform(-0.05, 0.1), az + 0.7 * Rh};
  head.a = {{Rh * dice.uniform(1.0, 1.12), Rh * dice.uniform(0.9, 1.05), Rh}};
  b.add_ellipsoid(head, 0.12);
  // arms at the shoulders and legs at the hips, each a stub of length
  // 0.8-1.6 times its radius beyond the body, its paw as wide as its root
  // (`stub`: from `root` along `d`, `inside` deep in the body or head, of
  // radius R at its root; its length beyond is [lo, hi] R, its end radius
  // [end_lo, end_hi] R, its blend `blend` R)
  auto stub = [&dice](const Vec& root, const Vec& d, double inside, double R, double lo, double hi, double end_lo,
                      double end_hi, double blend) {
    const double end = R * dice.uniform(end_lo, end_hi), length = inside + dice.uniform(lo, hi) * R;
    return chain(root, {d}, {length}, {R, end}, blend * R);
  };
  for(int side = -1; side <= 1; side += 2) {
    const double R = dice.uniform(0.15, 0.2);
    const Vec d = unit({double(side), dice.uniform(0.2, 0.8), -dice.uniform(0.2, 0.9)});
    b.add_limb(stub({side * 0.5 * ax, 0.1 * ay, 0.45 * az}, d, 0.5 * ax, R, 0.8, 1.6, 0.95, 1.15, 0.5));
  }
  for(int side = -1; side <= 1; side += 2) {
    const double R = dice.uniform(0.19, 0.26);
    const Vec d = unit({side * dice.uniform(0.1, 0.5), dice.uniform(0.3, 1.0), -dice.uniform(0.3, 1.0)});
    b.add_limb(stub({side * 0.45 * ax, 0.1 * ay, -0.55 * az}, d, 0.45 * az, R, 0.8, 1.6, 0.95, 1.15, 0.5));
  }
  // ears on the upper sides of the head
  for(int side = -1; side <= 1; side += 2) {
    const double R = Rh * dice.uniform(0.25, 0.35);
    const Vec d = unit({side * dice.uniform(0.5, 0.9), dice.uniform(-0.2, 0.2), 1});
    b.add_limb(stub(head.c + 0.5 * Rh * d, d, 0.5 * Rh, R, 0.6, 1.1, 0.9, 1.1, 0.4));
  }
  b.set_genus(0);
  return b.finish();
}

inline Shape_model cup(std::uint32_t seed)
{
  Dice dice(seed);
  Model_builder b("cup", seed);
  const double Ro = dice.uniform(0.8, 1.1), H = dice.uniform(1.4, 2.2), wall = dice.uniform(0.12, 0.18) * Ro;
  const double bottom = dice.uniform(0.15, 0.25), round = 0.06;
  // iq's rounded cylinder: radius ra, half-height h, rounding rb, centred at cz.
  auto rounded_cylinder = [](const Vec& p, double ra, double h, double rb, double cz) {
    const double dx = std::hypot(p.x, p.y) - ra + rb, dz = std::abs(p.z - cz) - h + rb;
    return std::min(std::max(dx, dz), 0.) + std::hypot(std::max(dx, 0.), std::max(dz, 0.)) - rb;
  };
  const double k = 0.05;
  auto vessel = [=](const Vec& p, double*) {
    const double outer = rounded_cylinder(p, Ro, 0.5 * H, round, 0.5 * H);
    const double inner = rounded_cylinder(p, Ro - wall, 0.5 * H, round, bottom + 0.5 * H);
    return -detail::smooth_min(-outer, inner, k); // smooth max(outer, -inner)
  };
  Piece v;
  v.field = vessel;
  const double bound = std::hypot(Ro, 0.5 * H);
  v.lower_bound = [=](const Vec& p) { return detail::norm(p - Vec{0, 0, 0.5 * H}) - bound - 0.1; };
  const int vessel_part = b.new_part();
  v.part_at = [vessel_part](double) { return vessel_part; };
  b.add_piece(v, {0, 0, 0.5 * H}, bound + 0.1);
  // handle: half a torus in the xz plane, clipped inside the wall
  const double Rh = dice.uniform(0.3, 0.42) * H, rh = dice.uniform(0.07, 0.1) * H;
  const Vec c{Ro + dice.uniform(0.1, 0.35) * Rh, 0, 0.5 * H + dice.uniform(-0.1, 0.1) * H};
  Piece h;
  h.field = [=](const Vec& p, double*) {
    const Vec q = p - c;
    const double t = std::hypot(std::hypot(q.x, q.z) - Rh, q.y) - rh;
    return std::max(t, (Ro - 0.5 * wall) - p.x);
  };
  h.lower_bound = [=](const Vec& p) { return detail::norm(p - c) - Rh - rh - 0.01; };
  h.blend = 0.4 * rh;
  const int handle_part = b.new_part();
  h.part_at = [handle_part](double) { return handle_part; };
  // attachment points: where the torus's centre circle meets the outer wall
  const double dz = std::sqrt(std::max(0., Rh * Rh - (c.x - Ro) * (c.x - Ro)));
  for(double sgn : {-1., 1.}) {
    Junction_truth j;
    j.center = Point_3(Ro, 0, c.z + sgn * dz);
    j.radius = rh;
    b.add_junction(j);
  }
  b.add_piece(h, c, Rh + rh, false);
  b.note_radius(rh);
  b.note_radius(0.5 * wall);
  b.set_genus(1);
  return b.finish();
}

/// A torus piece: centre c, unit normal n, radii R (centre circle) and r (tube).
inline Piece torus_piece(const Vec& c, const Vec& n, double R, double r, int part, double blend)
{
  Piece p;
  p.field = [=](const Vec& x, double*) {
    const Vec q = x - c;
    const double h = detail::dot(q, n);
    const double rho = detail::norm(q - h * n);
    return std::hypot(rho - R, h) - r;
  };
  p.lower_bound = [=](const Vec& x) { return detail::norm(x - c) - R - r - 1e-9; };
  p.blend = blend;
  p.part_at = [part](double) { return part; };
  return p;
}

/// Plain tori, chains of 2-3 tori (genus 2-3), or a torus with 2-4 arms.
inline Shape_model torus(std::uint32_t seed)
{
  Dice dice(seed);
  Model_builder b("torus", seed);
  const std::size_t kind = dice.below(3);
  if(kind == 1) {
    const std::size_t g = 2 + dice.below(2);
    double x = 0.;
    double prev_R = 0.;
    const double r = dice.uniform(0.25, 0.38);
    for(std::size_t i = 0; i < g; ++i) {
      const double R = dice.uniform(0.8, 1.2);
      if(i > 0) x += prev_R + R + dice.uniform(0.1, 0.5) * r;
      const Vec c{x, 0, 0};
      b.add_piece(torus_piece(c, {0, 0, 1}, R, r, b.new_part(), i == 0 ? 0. : 0.15), c, R + r, true);
      prev_R = R;
    }
    b.note_radius(r);
    b.set_genus(long(g));
    return b.finish();
  }
  const double R = dice.uniform(1., 1.6), r = dice.uniform(0.25, 0.5) * (kind == 2 ? 0.9 : 1.);
  const Vec n = dice.direction();
  b.add_piece(torus_piece({0, 0, 0}, n, R, r, b.new_part(), 0.), {0, 0, 0}, R + r, true);
  b.note_radius(r);
  if(kind == 2) {
    const std::size_t k = 2 + dice.below(3);
    const Vec e1 = perpendicular(n), e2 = detail::cross(n, e1);
    const double phase = dice.uniform(0, 6.283);
    for(std::size_t i = 0; i < k; ++i) {
      const double phi = phase + 6.2831853 * double(i) / double(k) + dice.uniform(-0.2, 0.2);
      const Vec out = std::cos(phi) * e1 + std::sin(phi) * e2;
      const Vec d = unit(out + dice.uniform(-0.3, 0.3) * n);
      const double Ra = r * dice.uniform(0.6, 0.85);
      const double Rtip = Ra * dice.uniform(0.6, 1.), length = dice.uniform(1.2, 2.2);
      Limb l = chain(R * out, {d}, {length}, {Ra, Rtip}, 0.5 * Ra);
      b.add_limb(l);
    }
  }
  b.set_genus(1);
  return b.finish();
}

/// A free tube of 1-3 straight segments with bends, `necks`: 1-3 necks of
/// known radius; without, its radius decreases monotonically (no neck).
inline Limb free_tube(Dice& dice, bool necks)
{
  const std::size_t nseg = 1 + dice.below(3);
  const double R0 = dice.uniform(0.35, 0.6), L = dice.uniform(4.5, 7.5) * R0 / 0.45;
  std::vector<Vec> dirs(1, dice.direction());
  for(std::size_t i = 1; i < nseg; ++i) {
    const Vec axis = rotate(perpendicular(dirs.back()), dirs.back(), dice.uniform(0, 6.283));
    dirs.push_back(rotate(dirs.back(), axis, dice.uniform(0.1, 0.55)));
  }
  std::vector<double> len, rad(1, R0);
  double rest = 1.;
  for(std::size_t i = 0; i < nseg; ++i) {
    const double u = i + 1 == nseg ? rest : rest * dice.uniform(0.35, 0.6);
    len.push_back(u * L);
    rest -= u;
    rad.push_back(necks ? R0 * dice.uniform(0.92, 1.08) : rad.back() * dice.uniform(0.6, 0.85));
  }
  Limb l = chain({0, 0, 0}, dirs, len, rad, 0.);
  l.free_root = true;
  if(necks) {
    const std::size_t k = 1 + dice.below(3);
    for(std::size_t i = 0; i < k || l.bumps.empty(); ++i) try_neck(dice, l, 2.5 * R0, L - 2.5 * R0);
  }
  return l;
}

inline Shape_model necked_tube(std::uint32_t seed)
{
  Dice dice(seed);
  Model_builder b("necked_tube", seed);
  b.add_limb(free_tube(dice, true));
  b.set_genus(0);
  return b.finish();
}

inline Shape_model tapered_tube(std::uint32_t seed)
{
  Dice dice(seed);
  Model_builder b("tapered_tube", seed);
  b.add_limb(free_tube(dice, false));
  b.set_genus(0);
  return b.finish();
}

/// The families, by name.
inline const std::vector<std::string>& family_names()
{
  static const std::vector<std::string> names = {"star", "hand",  "quadruped",   "humanoid",     "octopus",
                                                 "plush", "cup", "torus", "necked_tube", "tapered_tube"};
  return names;
}

inline Shape_model make_model(const std::string& family, std::uint32_t seed)
{
  if(family == "star") return star(seed);
  if(family == "hand") return hand(seed);
  if(family == "quadruped") return quadruped(seed);
  if(family == "humanoid") return humanoid(seed);
  if(family == "octopus") return octopus(seed);
  if(family == "plush") return plush(seed);
  if(family == "cup") return cup(seed);
  if(family == "torus") return torus(seed);
  if(family == "necked_tube") return necked_tube(seed);
  if(family == "tapered_tube") return tapered_tube(seed);
  throw std::invalid_argument("unknown shape family '" + family + "'");
}

} // namespace articulated

// ---------------------------------------------------------------------------
// Meshing and variants
// ---------------------------------------------------------------------------

/// The variants of a shape the benchmark scores.
enum class Shape_variant { clean, rigid, noise_0_1, noise_0_2, noise_0_5, coarse, fine };

inline const std::vector<Shape_variant>& all_shape_variants()
{
  static const std::vector<Shape_variant> v = {Shape_variant::clean,     Shape_variant::rigid,
                                               Shape_variant::noise_0_1, Shape_variant::noise_0_2,
                                               Shape_variant::noise_0_5, Shape_variant::coarse,
                                               Shape_variant::fine};
  return v;
}

inline const char* to_string(Shape_variant v)
{
  switch(v) {
    case Shape_variant::clean: return "clean";
    case Shape_variant::rigid: return "rigid";
    case Shape_variant::noise_0_1: return "noise0.1";
    case Shape_variant::noise_0_2: return "noise0.2";
    case Shape_variant::noise_0_5: return "noise0.5";
    case Shape_variant::coarse: return "coarse";
    case Shape_variant::fine: return "fine";
  }
  return "?";
}

/// A mesh of a model with its ground truth and a part label per face.
struct Shape_instance
{
  Soup soup;
  Shape_truth truth;
  std::vector<int> face_part;
  std::string variant;
  double edge_length = 0.;
};

/// What `make_variant` needs of a model: the model, its marching-tetrahedra
/// mesh and the edge length of the clean variant.
struct Meshed_model
{
  articulated::Shape_model model;
  Soup lattice_soup;        ///< marching tetrahedra, finer than any variant
  double edge_length = 0.;  ///< of the clean variant
};

namespace articulated {

inline bool has_topology(const Soup& s, long genus)
{
  return is_closed_manifold(s) && is_consistently_oriented(s) && soup_number_of_components(s) == 1 &&
         soup_genus(s) == genus;
}

inline Soup remesh(const Soup& in, double edge_length, unsigned iterations = 4)
{
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  Mesh m = soup_to_mesh<Mesh>(in);
  CGAL::Polygon_mesh_processing::isotropic_remeshing(
    faces(m), edge_length, m, CGAL::Polygon_mesh_processing::parameters::number_of_iterations(iterations));
  m.collect_garbage();
  return mesh_to_soup(m);
}

inline std::vector<int> face_parts(const Shape_model& model, const Soup& s)
{
  std::vector<int> out;
  out.reserve(s.triangles.size());
  for(const Triangle& t : s.triangles) {
    const Vec c = (1. / 3.) * (detail::to_vec(s.points[t[0]]) + detail::to_vec(s.points[t[1]]) + detail::to_vec(s.points[t[2]]));
    out.push_back(model.part(c));
  }
  return out;
}

inline double bbox_diagonal(const Soup& s)
{
  Vec lo = detail::to_vec(s.points[0]), hi = lo;
  for(const Point_3& p : s.points) {
    lo = {std::min(lo.x, p.x()), std::min(lo.y, p.y()), std::min(lo.z, p.z())};
    hi = {std::max(hi.x, p.x()), std::max(hi.y, p.y()), std::max(hi.z, p.z())};
  }
  return detail::norm(hi - lo);
}

inline double normal_gaussian(Seeded_random& rnd)
{
  // Box-Muller on our own uniforms (the standard's distributions differ between libraries).
  double u = rnd.uniform();
  while(u <= 0.) u = rnd.uniform();
  const double v = rnd.uniform();
  return std::sqrt(-2. * std::log(u)) * std::cos(2. * detail::pi * v);
}

/// Area-weighted vertex normals of a closed soup, unit length.
inline std::vector<Vec> vertex_normals(const Soup& s)
{
  std::vector<Vec> n(s.points.size(), Vec{0, 0, 0});
  for(const Triangle& t : s.triangles) {
    const Vec a = detail::to_vec(s.points[t[0]]), b = detail::to_vec(s.points[t[1]]), c = detail::to_vec(s.points[t[2]]);
    const Vec fn = detail::cross(b - a, c - a);
    for(std::size_t v : t) n[v] = n[v] + fn;
  }
  for(Vec& v : n) v = detail::normalized(v);
  return n;
}

} // namespace articulated

/// Meshes a model: marching tetrahedra with a lattice step of about half
/// its thinnest tube radius (finer when the topology comes out wrong), and
/// the edge length for about `target_faces` faces after re-meshing, but at
/// most 0.75 of the thinnest radius (so a tube keeps >= 8 edges around).
/// Throws std::runtime_error when the mesh never gets the model's topology.
inline Meshed_model mesh_model(articulated::Shape_model model, double target_faces = 16000.)
{
  using articulated::Vec;
  Meshed_model mm;
  const Shape_truth& t = model.truth;
  const Vec ext = model.box_hi - model.box_lo;
  const double min_cell = std::cbrt(ext.x * ext.y * ext.z / 2.5e7); // keep the lattice below ~25M cells
  double cell = std::max(0.5 * t.min_radius, min_cell);
  bool sized = false; // the second pass uses the edge length measured on the first
  for(int attempt = 0; attempt < 4; ++attempt) {
    const double margin = 3. * cell + 0.2;
    const Vec lo = model.box_lo - Vec{margin, margin, margin}, hi = model.box_hi + Vec{margin, margin, margin};
    Soup s = detail::marching_tetrahedra([&](const Vec& p) { return model.field(p); }, lo, hi, cell);
    if(!articulated::has_topology(s, t.genus)) {
      cell = std::max(0.75 * cell, min_cell);
      continue;
    }
    const double h = std::min(std::sqrt(2.31 * soup_area(s) / target_faces), 0.75 * t.min_radius);
    // Marching tetrahedra make ~7 triangles per lattice cell on the surface:
    // a step of 1.5 h gives ~3 times the target, cheap to re-mesh, as long
    // as the thinnest tube keeps 4 steps across.
    const double wanted = std::max(std::min(1.5 * h, 0.5 * t.min_radius), min_cell);
    if(!sized && std::abs(cell - wanted) > 0.2 * wanted) {
      cell = wanted, sized = true;
      continue;
    }
    mm.edge_length = h;
    mm.lattice_soup = std::move(s);
    mm.model = std::move(model);
    return mm;
  }
  throw std::runtime_error("mesh_model: " + t.family + " seed " + std::to_string(t.seed) +
                           ": marching tetrahedra did not give the model's topology");
}

namespace articulated {

/// Moves every vertex onto the model's zero set (Newton steps along the
/// numerical gradient), so that the geometry is the model's and not the
/// lattice's piecewise-linear approximation of it.
inline void project_to_surface(const Shape_model& model, Soup& s)
{
  const double d = 1e-4 * model.truth.min_radius;
  for(Point_3& q : s.points) {
    Vec p = detail::to_vec(q);
    for(int it = 0; it < 6; ++it) {
      const double f = model.field(p);
      if(std::abs(f) < 1e-10) break;
      const Vec g{model.field(p + Vec{d, 0, 0}) - model.field(p - Vec{d, 0, 0}),
                  model.field(p + Vec{0, d, 0}) - model.field(p - Vec{0, d, 0}),
                  model.field(p + Vec{0, 0, d}) - model.field(p - Vec{0, 0, d})};
      const double g2 = detail::dot(g, g) / (4. * d * d);
      if(!(g2 > 0.)) break;
      p = p - (f / g2 / (2. * d)) * g;
    }
    q = detail::to_point(p);
  }
}

} // namespace articulated

/// The clean mesh of a model at `factor` times its edge length, with part labels.
inline Shape_instance make_clean_instance(const Meshed_model& mm, double factor = 1.)
{
  Shape_instance out;
  out.variant = factor == 1. ? "clean" : (factor > 1. ? "coarse" : "fine");
  out.truth = mm.model.truth;
  out.edge_length = factor * mm.edge_length;
  out.soup = articulated::remesh(mm.lattice_soup, out.edge_length, 3);
  articulated::project_to_surface(mm.model, out.soup);
  if(!articulated::has_topology(out.soup, out.truth.genus) || soup_min_face_area(out.soup) <= 0.)
    throw std::runtime_error("make_clean_instance: re-meshing broke " + out.truth.family + " seed " +
                             std::to_string(out.truth.seed));
  out.face_part = articulated::face_parts(mm.model, out.soup);
  return out;
}

/// The variant `v` of a model (see the file comment); `clean` is the model's
/// `make_clean_instance(mm)`, which the noisy and moved variants start from.
inline Shape_instance make_variant(const Meshed_model& mm, const Shape_instance& clean, Shape_variant v)
{
  using articulated::Vec;
  if(v == Shape_variant::coarse) return make_clean_instance(mm, 1.6);
  if(v == Shape_variant::fine) return make_clean_instance(mm, 0.6);
  Shape_instance out = clean;
  out.variant = to_string(v);
  if(v == Shape_variant::noise_0_1 || v == Shape_variant::noise_0_2 || v == Shape_variant::noise_0_5) {
    const double pct = v == Shape_variant::noise_0_1 ? 0.1 : (v == Shape_variant::noise_0_2 ? 0.2 : 0.5);
    const double sigma = pct / 100. * articulated::bbox_diagonal(out.soup);
    const std::vector<Vec> n = articulated::vertex_normals(out.soup);
    Seeded_random rnd(out.truth.seed * 7919u + std::uint32_t(pct * 10.));
    for(std::size_t i = 0; i < out.soup.points.size(); ++i)
      out.soup.points[i] =
        detail::to_point(detail::to_vec(out.soup.points[i]) + articulated::normal_gaussian(rnd) * sigma * n[i]);
  }
  if(v == Shape_variant::rigid) {
    Seeded_random rnd(out.truth.seed * 104729u + 17u);
    const double scale = std::exp(std::log(0.2) + (std::log(5.) - std::log(0.2)) * rnd.uniform());
    const Matrix_3 A = scale * random_rotation(out.truth.seed + 1000u);
    // drawn z first: GCC's former order of the constructor's arguments (see `chain`)
    const double uz = rnd.uniform(), uy = rnd.uniform(), ux = rnd.uniform();
    const Vector_3 shift(20. * (ux - 0.5) * scale, 20. * (uy - 0.5) * scale, 20. * (uz - 0.5) * scale);
    apply_affine(out.soup, A, shift);
    auto move = [&](Point_3& p) { p = transform_point(A, shift, p); };
    auto turn = [&](Vector_3& d) {
      const Point_3 q = transform_point(A, Vector_3(0, 0, 0), Point_3(d.x(), d.y(), d.z()));
      d = Vector_3(q.x() / scale, q.y() / scale, q.z() / scale);
    };
    for(Tip_truth& x : out.truth.tips) move(x.point), x.radius *= scale;
    for(auto* list : {&out.truth.necks, &out.truth.shallow})
      for(Neck_truth& x : *list) move(x.center), turn(x.axis), x.radius *= scale, x.tube_radius *= scale;
    for(Junction_truth& x : out.truth.junctions) move(x.center), x.radius *= scale;
    out.truth.min_radius *= scale;
    out.edge_length *= scale;
  }
  return out;
}

/// Writes `base.off` (the mesh, round-trip precision), `base.parts` (one
/// label per face) and `base.truth` (the ground truth, one record a line), so
/// that experiments need not re-mesh; `read_instance` reads them back.
inline void write_instance(const Shape_instance& s, const std::string& base)
{
  write_off(s.soup, base + ".off");
  std::ofstream parts(base + ".parts");
  for(int l : s.face_part) parts << l << "\n";
  std::ofstream t(base + ".truth");
  t << std::setprecision(17);
  const Shape_truth& g = s.truth;
  t << "family " << g.family << "\nseed " << g.seed << "\nvariant " << s.variant << "\ngenus " << g.genus
    << "\nedge_length " << s.edge_length << "\nmin_radius " << g.min_radius << "\nparts " << g.number_of_parts << "\n";
  for(const Tip_truth& x : g.tips) t << "tip " << x.point << " " << x.radius << "\n";
  for(const char* kind : {"neck", "shallow"})
    for(const Neck_truth& x : std::string(kind) == "neck" ? g.necks : g.shallow)
      t << kind << " " << x.center << " " << x.axis << " " << x.radius << " " << x.tube_radius << " " << x.depth << " "
        << x.limb << "\n";
  for(const Junction_truth& x : g.junctions) t << "junction " << x.center << " " << x.radius << "\n";
  if(!parts || !t) throw std::runtime_error("write_instance: cannot write " + base);
}

inline Shape_instance read_instance(const std::string& base)
{
  Shape_instance s;
  s.soup = read_off(base + ".off");
  std::ifstream parts(base + ".parts");
  for(int l; parts >> l;) s.face_part.push_back(l);
  std::ifstream t(base + ".truth");
  if(!t || s.face_part.size() != s.soup.triangles.size())
    throw std::runtime_error("read_instance: cannot read " + base);
  Shape_truth& g = s.truth;
  for(std::string key; t >> key;) {
    if(key == "family") t >> g.family;
    else if(key == "seed") t >> g.seed;
    else if(key == "variant") t >> s.variant;
    else if(key == "genus") t >> g.genus;
    else if(key == "edge_length") t >> s.edge_length;
    else if(key == "min_radius") t >> g.min_radius;
    else if(key == "parts") t >> g.number_of_parts;
    else if(key == "tip") {
      Tip_truth x;
      t >> x.point >> x.radius;
      g.tips.push_back(x);
    } else if(key == "neck" || key == "shallow") {
      Neck_truth x;
      t >> x.center >> x.axis >> x.radius >> x.tube_radius >> x.depth >> x.limb;
      (key == "neck" ? g.necks : g.shallow).push_back(x);
    } else if(key == "junction") {
      Junction_truth x;
      t >> x.center >> x.radius;
      g.junctions.push_back(x);
    } else {
      throw std::runtime_error("read_instance: unknown record '" + key + "' in " + base + ".truth");
    }
  }
  return s;
}

/// The seeds of a split: `tune` seeds are for choosing thresholds, `test`
/// seeds (disjoint) for the scores that are reported.
inline std::vector<std::uint32_t> shape_seeds(const std::string& split, std::size_t count)
{
  std::vector<std::uint32_t> s;
  const std::uint32_t base = split == "tune" ? 1000u : 5000u;
  for(std::size_t i = 0; i < count; ++i) s.push_back(base + std::uint32_t(i));
  return s;
}

} // namespace testing
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_TESTING_ARTICULATED_SHAPES_H
