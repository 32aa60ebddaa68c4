// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Integral invariants of feature-sensitive geodesic disks (Lai et al. 2007,
// section III-A; SPEC 4.3).  The disk of radius r about a vertex v is the set
// of surface points whose fs distance from v is below r; its boundary is the
// fs geodesic circle C(v, r).  Measured in R^3:
//   compactness  f_com = A / L^2   (<= 1/(4 pi), equality for a circle),
//   d_min        the shortest distance of C(v, r) from v, which satisfies
//                d_min = r / sqrt(1 + w^2 kappa_max^2),
// so small d_min / r means a large principal curvature in one direction and
// small f_com an elongated disk (a ridge, valley or bridge).
//
// Why fs disks from fast marching and not topological rings: the paper's
// rings assume an fs-isotropic mesh; fast marching in the fs metric gives the
// disks on any input mesh, and ring counts on a non-isotropic mesh would
// measure the triangulation rather than the shape.

#ifndef REEB_SKELETON_CURVATURE_INTEGRAL_INVARIANTS_H
#define REEB_SKELETON_CURVATURE_INTEGRAL_INVARIANTS_H

#include <Reeb_skeleton/Features/internal/fs_embedding.h>
#include <Reeb_skeleton/Features/internal/fs_fast_marching.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/internal/Curvature_policy_base.h>
#include <Reeb_skeleton/parameters.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

namespace Reeb_skeleton {

/// The integral invariants of one fs geodesic disk.
struct Integral_invariant_sample
{
  double area = 0.;           ///< A: area of the disk, in R^3
  double length = 0.;         ///< L: length of its boundary C(v, r), in R^3
  double compactness = 0.;    ///< f_com = A / L^2 (0 when L = 0)
  double distance_ratio = 1.; ///< d_min / r, in (0, 1]
  double kappa = 0.;          ///< kappa_max = sqrt((r / d_min)^2 - 1) / w, in 1 / unit length (0 when w = 0)
  /// H, from the height of the centroid of the surface inside the
  /// *Euclidean* ball of the same radius about the vertex (the part a path
  /// inside the ball reaches; an fs disk beside a sharp edge stops at the
  /// edge and cannot see it bend), in 1 / unit length; > 0 convex.
  double mean_curvature = 0.;
  bool open = false;          ///< the disk reaches the mesh boundary (L, f_com are then too small)
};

namespace internal {

/// Measures the disks {d < r} of a finished fast-marching front from `v`.
class Disk_measure
{
public:
  typedef Mesh_arrays::index index;

  Disk_measure(const Mesh_arrays& a, const Triangle_arrays& t) : a_(a), t_(t), stamp_(t.number_of_faces(), 0u) {}

  /// The disks of every radius of `r` (increasing) at once.  `d`: the
  /// front's values (finite on every vertex next to one below `r.back()`);
  /// `touched`: the vertices with finite values; `n`: the unit normal at `v`.
  void measure(index v, const Vec3& n, const std::vector<double>& r, const std::vector<double>& d,
               const std::vector<index>& touched, Integral_invariant_sample* out)
  {
    ++round_;
    const std::size_t nr = r.size();
    const Vec3& o = a_.point[v];
    d_min2_.assign(nr, infinity());
    moment_.assign(nr, Vec3{{0., 0., 0.}});
    for(std::size_t k = 0; k < nr; ++k) out[k] = Integral_invariant_sample();
    for(index u : touched) {
      if(!(d[u] < r.back())) continue;
      for(index j = t_.face_begin[u]; j < t_.face_begin[u + 1]; ++j) {
        const index f = t_.faces_around[j];
        if(stamp_[f] == round_) continue;
        stamp_[f] = round_;
        const auto& fv = t_.vertex[f];
        const double lowest = (std::min)(d[fv[0]], (std::min)(d[fv[1]], d[fv[2]]));
        const double highest = (std::max)(d[fv[0]], (std::max)(d[fv[1]], d[fv[2]]));
        // Most faces lie inside every disk that reaches them: their area and
        // moment are computed once for all radii (the measure, not the march,
        // was most of the invariants' cost).
        Integral_invariant_sample whole;
        Vec3 whole_moment{{0., 0., 0.}};
        bool have_whole = false;
        for(std::size_t k = 0; k < nr; ++k) {
          if(!(lowest < r[k])) continue;
          if(!(highest < r[k])) {
            clip(f, r[k], d, o, out[k], moment_[k], d_min2_[k]);
            continue;
          }
          if(!have_whole) {
            add_triangle(a_.point[fv[0]], a_.point[fv[1]], a_.point[fv[2]], 1., whole, whole_moment);
            have_whole = true;
          }
          out[k].area += whole.area;
          moment_[k] = moment_[k] + whole_moment;
          for(int e = 0; e < 3; ++e) out[k].open = out[k].open || t_.neighbour[f][e] < 0;
        }
      }
    }
    for(std::size_t k = 0; k < nr; ++k) {
      Integral_invariant_sample& s = out[k];
      if(s.length > 0.) s.compactness = s.area / (s.length * s.length);
      s.distance_ratio = std::isfinite(d_min2_[k]) ? (std::min)(1., std::sqrt(d_min2_[k]) / r[k]) : 1.;
      if(s.area > 0.) {
        const Vec3 c = (1. / s.area) * moment_[k];
        const double height = dot(c - o, n);          // mean height over the disk
        s.mean_curvature = -4. * height * pi / s.area; // -x^2 / (2R) averaged over a disk of area A
      }
    }
  }

private:
  void clip(index f, double r, const std::vector<double>& d, const Vec3& o, Integral_invariant_sample& s,
            Vec3& moment, double& d_min2) const
  {
    const auto& fv = t_.vertex[f];
    int inside = 0;
    for(int i = 0; i < 3; ++i) inside += d[fv[i]] < r;
    const Vec3 p[3] = {a_.point[fv[0]], a_.point[fv[1]], a_.point[fv[2]]};
    if(inside == 3) {
      add_triangle(p[0], p[1], p[2], 1., s, moment);
    } else {
      // The lone vertex k (inside if inside == 1, outside if inside == 2) and the cut points.
      int k = 0;
      for(int i = 0; i < 3; ++i)
        if((d[fv[i]] < r) == (inside == 1)) k = i;
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      const Vec3 pa = cut(p[k], p[i], d[fv[k]], d[fv[i]], r), pb = cut(p[k], p[j], d[fv[k]], d[fv[j]], r);
      if(inside == 1) {
        add_triangle(p[k], pa, pb, 1., s, moment);
      } else {
        add_triangle(p[0], p[1], p[2], 1., s, moment);
        add_triangle(p[k], pa, pb, -1., s, moment);
      }
      s.length += norm(pb - pa);
      // The cut points lie on the circle; the chord between them inside it.
      d_min2 = (std::min)(d_min2, (std::min)(dot(pa - o, pa - o), dot(pb - o, pb - o)));
    }
    for(int e = 0; e < 3; ++e) // a side on the mesh boundary with a part inside the disk
      if(t_.neighbour[f][e] < 0 && (d[fv[e]] < r || d[fv[(e + 1) % 3]] < r)) s.open = true;
  }

  static Vec3 cut(const Vec3& p, const Vec3& q, double dp, double dq, double r)
  {
    const double t = dq != dp ? (r - dp) / (dq - dp) : 0.5;
    return p + (std::min)(1., (std::max)(0., t)) * (q - p);
  }

  static void add_triangle(const Vec3& p, const Vec3& q, const Vec3& r, double sign, Integral_invariant_sample& s,
                           Vec3& moment)
  {
    const double area = sign * norm(cross(q - p, r - p)) / 2.;
    s.area += area;
    moment = moment + (area / 3.) * (p + q + r);
  }

  const Mesh_arrays& a_;
  const Triangle_arrays& t_;
  std::vector<unsigned> stamp_;
  unsigned round_ = 0;
  std::vector<double> d_min2_;
  std::vector<Vec3> moment_;
};

/// The Euclidean disks of the mean curvature: the vertices within distance
/// `radius` of `v` in R^3 that a path of such vertices reaches, and their
/// neighbours, with d = |x_u - x_v| (what `Disk_measure` reads).  A
/// breadth-first flood with no heap and no unfolding: on a smooth surface
/// the ball's patch is the geodesic disk up to O(r^3), and the centroid
/// height it gives is the same to leading order, at a fraction of a second
/// fast march's cost (the invariants' dominant stage).
class Ball_flood
{
public:
  typedef Mesh_arrays::index index;

  Ball_flood(const Mesh_arrays& a, const Triangle_arrays& t)
    : a_(a), t_(t), d_(std::size_t(t.number_of_vertices), infinity())
  {}

  void run(index v, double radius)
  {
    for(index u : touched_) d_[u] = infinity();
    touched_.clear();
    const Vec3& o = a_.point[v];
    d_[v] = 0., touched_.push_back(v);
    for(std::size_t head = 0; head < touched_.size(); ++head) {
      const index u = touched_[head];
      if(!(d_[u] < radius)) continue; // outside: its value is all the clipping needs
      for(index j = t_.face_begin[u]; j < t_.face_begin[u + 1]; ++j)
        for(index w : t_.after(t_.faces_around[j], u))
          if(d_[w] == infinity()) d_[w] = norm(a_.point[w] - o), touched_.push_back(w);
    }
  }

  const std::vector<double>& distance() const { return d_; }
  const std::vector<index>& touched() const { return touched_; }

private:
  const Mesh_arrays& a_;
  const Triangle_arrays& t_;
  std::vector<double> d_;
  std::vector<index> touched_;
};

inline void check_invariant_radii(const std::vector<double>& radii)
{
  if(radii.empty()) throw Bad_input(Input_problem::invalid_parameter, "invariant_radii is empty");
  for(double r : radii)
    if(!(r > 0.) || !std::isfinite(r))
      throw Bad_input(Input_problem::invalid_parameter,
                      "invariant_radii must be positive and finite, got " + std::to_string(r));
}

} // namespace internal

/// \ingroup PkgReebSkeletonCurvature
/// Model of `VertexCurvaturePolicy`: integral invariants of fs geodesic disks
/// (Lai et al. 2007, SPEC 4.3) at several radii: compactness `f_com`,
/// `d_min / r`, and the curvature estimates derived from them
/// (`Integral_invariant_sample`).
///
/// Each vertex's disks come from one bounded fast-marching run in the fs
/// metric (`Feature_sensitive_distance`), clipped linearly inside every
/// triangle; A, L, d_min are measured in R^3.  Radii are fs distances
/// relative to the unit length of the model (the diameter of the smallest
/// ball about its area centroid that holds it, `reference_length` to
/// override), so the invariants do not change under rigid motion and uniform
/// scale; on an input of mean edge length e the radii should span a few e.
///
/// `operator()` writes the largest `kappa` estimate over the radii
/// (`kappa_max` of the model scaled to the unit length; 0 on a plane).
///
/// Named parameters: `fs_weight` (w, default 0.05, the value of the paper's classification figures), `normal_scale` (default 0),
/// `invariant_radii` (a range of relative radii, default `default_radii()`),
/// `reference_length`, `number_of_threads` (default 1; 0 = all hardware
/// threads; the output does not depend on it), `vertex_point_map`.
template <class TriangleMesh>
class Integral_invariants : public internal::Curvature_policy_base<TriangleMesh>
{
  typedef internal::Curvature_policy_base<TriangleMesh> Base;
  typedef Mesh_arrays::index index;

public:
  /// {0.015, 0.025, 0.04}: two to four mean edge lengths of the shared test
  /// meshes (their mean edge is 0.9 - 1.8 % of the unit length).  Without
  /// `invariant_radii`, the radii are at least 1.2, 2 and 3 mean edge
  /// lengths of the input (a coarse mesh gets larger disks).
  static std::vector<double> default_radii() { return {0.015, 0.025, 0.04}; }
  /// Default threshold on `kappa` for the consumers of a curvature policy
  /// (`curvature_feature_points`): kappa_max above 5 / unit length, a radius
  /// of curvature below a tenth of the model's half size.
  static double default_threshold() { return 5.; }

  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Integral_invariants(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
    : Base(tm, np)
  {
    setup(np);
  }

  /// Reuses arrays already built from `tm` with its default vertex index map.
  template <class NamedParameters = parameters::Default_named_parameters>
  Integral_invariants(const TriangleMesh& tm, std::shared_ptr<const Mesh_arrays> arrays,
                      const NamedParameters& np = parameters::default_values())
    : Base(tm, std::move(arrays))
  {
    setup(np);
  }

  /// `VertexCurvaturePolicy`: the largest `kappa` over the radii.
  template <class CurvatureMap>
  void operator()(CurvatureMap k) const { this->write(k, values()); }

  /// Index interface: the largest `kappa` over the radii, by vertex index.
  std::vector<double> values() const
  {
    std::vector<double> k(this->triangles().number_of_vertices, 0.);
    for(const auto& per_radius : samples())
      for(std::size_t v = 0; v < k.size(); ++v) k[v] = (std::max)(k[v], per_radius[v].kappa);
    return k;
  }

  /// `samples()[r][v]`: the invariants of vertex index `v` at radius `r`.
  const std::vector<std::vector<Integral_invariant_sample> >& samples() const { return samples_; }

  const std::vector<double>& relative_radii() const { return relative_; }
  /// Absolute fs radii (input units).
  const std::vector<double>& radii() const { return input_radii_; }
  /// In the arrays' unit (`Mesh_arrays::scale` times the input's).
  const internal::Fs_embedding& embedding() const { return embedding_; }

private:
  template <class NamedParameters>
  void setup(const NamedParameters& np)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    auto given = get_parameter(np, internal_np::invariant_radii);
    const bool defaults = std::is_same<decltype(given), CGAL::internal_np::Param_not_found>::value;
    relative_ = internal::to_radii(choose_parameter(given, default_radii()));
    internal::check_invariant_radii(relative_);
    int threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), 1);
    if(threads < 0)
      throw Bad_input(Input_problem::invalid_parameter, "number_of_threads must be >= 0, got " + std::to_string(threads));
    if(threads == 0) threads = int((std::max)(1u, std::thread::hardware_concurrency()));
    embedding_ = internal::make_fs_embedding(
      this->arrays(), this->triangles(), choose_parameter(get_parameter(np, internal_np::fs_weight), 0.05),
      choose_parameter(get_parameter(np, internal_np::normal_scale), 0.),
      choose_parameter(get_parameter(np, internal_np::reference_length), -1.));
    radii_.clear();
    for(double r : relative_) radii_.push_back(r * embedding_.unit);
    if(defaults) {
      // A disk must span a few triangles to be measured at all: on a coarse
      // mesh the default radii grow to 1.2, 2 and 3 mean edge lengths.
      double sum = 0.;
      std::size_t count = 0;
      for(double l : this->arrays().length)
        if(l > 0.) sum += l, ++count;
      const double e = count ? sum / double(count) : 0.;
      const double at_least[3] = {1.2 * e, 2. * e, 3. * e};
      for(std::size_t k = 0; k < radii_.size(); ++k) {
        radii_[k] = (std::max)(radii_[k], at_least[k]);
        relative_[k] = radii_[k] / embedding_.unit;
      }
    }
    input_radii_.clear();
    for(double r : radii_) input_radii_.push_back(r / this->arrays().scale);
    sorted_ = radii_;
    std::sort(sorted_.begin(), sorted_.end());
    rank_.clear();
    for(double r : radii_) rank_.push_back(std::size_t(std::lower_bound(sorted_.begin(), sorted_.end(), r) - sorted_.begin()));
    compute(threads);
  }

  void compute(int threads)
  {
    const Mesh_arrays& a = this->arrays();
    const internal::Triangle_arrays& t = this->triangles();
    const std::vector<double> length = internal::fs_edge_lengths(a, embedding_);
    const index n = t.number_of_vertices;
    const double W = embedding_.normal_weight();
    samples_.assign(radii_.size(), std::vector<Integral_invariant_sample>(n));
    // Blocks of consecutive vertices (close on the mesh: warm caches),
    // interleaved over the threads; each vertex's slots are written once.
    const internal::Fs_fans fans(t, length);
    auto work = [&](index first_block, index stride) {
      internal::Fs_marcher marcher(fans);
      internal::Ball_flood flat_marcher(a, t); // the Euclidean disks of the mean curvature
      internal::Disk_measure disk(a, t);
      std::vector<Integral_invariant_sample> one(radii_.size()), flat_one(radii_.size());
      const index block = 256;
      for(index b = first_block * block; b < n; b += stride * block)
        for(index v = b; v < (std::min)(n, b + block); ++v) {
          marcher.run(v, sorted_.back());
          disk.measure(v, embedding_.normal[v], sorted_, marcher.distance(), marcher.touched(), one.data());
          if(W > 0.) {
            flat_marcher.run(v, sorted_.back());
            disk.measure(v, embedding_.normal[v], sorted_, flat_marcher.distance(), flat_marcher.touched(),
                         flat_one.data());
          } else {
            flat_one = one;
          }
          for(std::size_t k = 0; k < radii_.size(); ++k) {
            Integral_invariant_sample s = one[rank_[k]];
            if(W > 0. && s.distance_ratio > 0.) {
              const double q = 1. / s.distance_ratio;
              s.kappa = std::sqrt((std::max)(0., q * q - 1.)) / W * embedding_.unit;
            }
            s.mean_curvature = flat_one[rank_[k]].mean_curvature * embedding_.unit;
            samples_[k][v] = s;
          }
        }
    };
    const index nt = (std::max)(index(1), (std::min)(index(threads), (n + 255) / 256));
    std::vector<std::thread> pool;
    for(index i = 1; i < nt; ++i) pool.emplace_back(work, i, nt);
    work(0, nt);
    for(std::thread& th : pool) th.join();
  }

  std::vector<double> relative_, radii_, sorted_; // radii_ in the arrays' unit
  std::vector<double> input_radii_;
  std::vector<std::size_t> rank_; // radii_[k] == sorted_[rank_[k]]
  internal::Fs_embedding embedding_;
  std::vector<std::vector<Integral_invariant_sample> > samples_;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_CURVATURE_INTEGRAL_INVARIANTS_H
