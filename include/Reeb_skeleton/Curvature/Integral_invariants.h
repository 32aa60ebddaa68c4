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

#include <Reeb_skeleton/Features/internal/canonical_order.h>
#include <Reeb_skeleton/Features/internal/fs_embedding.h>
#include <Reeb_skeleton/Features/internal/fs_fast_marching.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/internal/Curvature_policy_base.h>
#include <Reeb_skeleton/internal/run_in_threads.h>
#include <Reeb_skeleton/parameters.h>

#include <algorithm>
#include <array>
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
  /// H, from the height of the centroid of the disk above the tangent
  /// plane, in 1 / unit length; > 0 convex.  Beside a sharp edge the fs disk
  /// stops at the edge and cannot see it bend: the classification measures
  /// a crease's convexity in Euclidean balls instead (`internal::Ball_mean_curvature`).
  double mean_curvature = 0.;
  bool open = false;          ///< the disk reaches the mesh boundary (L, f_com are then too small)
};

namespace internal {

/// Measures the disks {d < r} of a finished fast-marching front from `v`.
class Disk_measure
{
public:
  typedef Mesh_arrays::index index;

  /// What a face inside a disk adds to it, with its corners: all a disk
  /// reads of a face in one place (the faces are visited in no memory order).
  struct Whole_face
  {
    double area = 0.;
    Vec3 moment{{0., 0., 0.}}; // area times centroid
    std::array<index, 3> vertex{{0, 0, 0}};
    bool boundary = false; // a side on the mesh boundary
  };

  /// Every face's `Whole_face`: computed once for all the disks and threads
  /// (recomputed for every disk that holds a face, they were most of the cost).
  static std::vector<Whole_face> whole_faces(const Mesh_arrays& a, const Triangle_arrays& t)
  {
    std::vector<Whole_face> whole(t.number_of_faces());
    for(index f = 0; f < t.number_of_faces(); ++f) {
      const auto& fv = t.vertex[f];
      Integral_invariant_sample s;
      add_triangle(a.point[fv[0]], a.point[fv[1]], a.point[fv[2]], 1., s, whole[f].moment);
      whole[f].area = s.area;
      whole[f].vertex = fv;
      for(int e = 0; e < 3; ++e) whole[f].boundary = whole[f].boundary || t.neighbour[f][e] < 0;
    }
    return whole;
  }

  /// `whole`: `whole_faces(a, t)`, kept by reference.
  Disk_measure(const Mesh_arrays& a, const Triangle_arrays& t, const std::vector<Whole_face>& whole)
    : a_(a), t_(t), stamp_(t.number_of_faces(), 0u), whole_(whole)
  {}

  /// The disks of every radius of `r` (increasing) at once.  `d`: the
  /// front's values (finite on every vertex next to one below `r.back()`);
  /// `touched`: the vertices with finite values; `n`: the unit normal at `v`.
  /// `Boundary = false` measures A and H only (L, d_min and `open` keep
  /// their defaults): all the Euclidean balls of H need.
  template <bool Boundary = true>
  void measure(index v, const Vec3& n, const std::vector<double>& r, const std::vector<double>& d,
               const std::vector<index>& touched, Integral_invariant_sample* out)
  {
    ++round_;
    const std::size_t nr = r.size();
    const Vec3& o = a_.point[v];
    d_min2_.assign(nr, infinity());
    moment_.assign(nr, Vec3{{0., 0., 0.}});
    for(std::size_t k = 0; k < nr; ++k) out[k] = Integral_invariant_sample();
    // Raw pointers in locals: the loop stores doubles, and the compiler
    // would otherwise reload the vectors' data after every store.
    const double* const dd = d.data();
    const double* const rr = r.data();
    const index* const face_begin = t_.face_begin.data();
    const index* const faces_around = t_.faces_around.data();
    const Whole_face* const wf = whole_.data();
    unsigned* const stamp = stamp_.data();
    Vec3* const moment = moment_.data();
    double* const d_min2 = d_min2_.data();
    const double outer = r.back();
    const unsigned round = round_;
    for(index u : touched) {
      if(!(dd[u] < outer)) continue;
      for(index j = face_begin[u]; j < face_begin[u + 1]; ++j) {
        const index f = faces_around[j];
        if(stamp[f] == round) continue;
        stamp[f] = round;
        const Whole_face& whole = wf[f];
        const double df[3] = {dd[whole.vertex[0]], dd[whole.vertex[1]], dd[whole.vertex[2]]};
        const double lowest = (std::min)(df[0], (std::min)(df[1], df[2]));
        const double highest = (std::max)(df[0], (std::max)(df[1], df[2]));
        for(std::size_t k = 0; k < nr; ++k) {
          if(!(lowest < rr[k])) continue;
          if(!(highest < rr[k])) {
            clip<Boundary>(f, whole, df, rr[k], o, out[k], moment[k], d_min2[k]);
            continue;
          }
          out[k].area += whole.area;
          moment[k] = moment[k] + whole.moment;
          if(Boundary) out[k].open = out[k].open || whole.boundary;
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
  // The part of face `f` (`whole`, its corners' values `df`) inside the disk of radius r.
  template <bool Boundary>
  void clip(index f, const Whole_face& whole, const double* df, double r, const Vec3& o, Integral_invariant_sample& s,
            Vec3& moment, double& d_min2) const
  {
    const auto& fv = whole.vertex;
    int inside = 0;
    for(int i = 0; i < 3; ++i) inside += df[i] < r;
    // The lone vertex k (inside if inside == 1, outside if inside == 2) and
    // the cut points pa, pb at fractions ta, tb of its sides; the corner
    // triangle (p_k, pa, pb) has ta tb times the face's area (no cross product).
    int k = 0;
    for(int i = 0; i < 3; ++i)
      if((df[i] < r) == (inside == 1)) k = i;
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const index vk = fv[k], vi = fv[i], vj = fv[j];
    const Vec3& pk = a_.point[vk];
    const Vec3 ei = a_.point[vi] - pk, ej = a_.point[vj] - pk;
    const double ta = fraction(df[k], df[i], r), tb = fraction(df[k], df[j], r);
    const Vec3 pa = pk + ta * ei, pb = pk + tb * ej;
    const double corner = ta * tb * whole.area;
    const Vec3 corner_moment = (corner / 3.) * (pk + pa + pb);
    if(inside == 1) {
      s.area += corner;
      moment = moment + corner_moment;
    } else {
      s.area += whole.area - corner;
      moment = moment + (whole.moment - corner_moment);
    }
    if(!Boundary) return;
    s.length += norm(pb - pa);
    // The cut points lie on the circle; the chord between them inside it.
    d_min2 = (std::min)(d_min2, (std::min)(dot(pa - o, pa - o), dot(pb - o, pb - o)));
    if(whole.boundary)
      for(int e = 0; e < 3; ++e) // a side on the mesh boundary with a part inside the disk
        if(t_.neighbour[f][e] < 0 && (df[e] < r || df[(e + 1) % 3] < r)) s.open = true;
  }

  // Where the value r lies on a side whose ends have values dp, dq (linear).
  static double fraction(double dp, double dq, double r)
  {
    const double t = dq != dp ? (r - dp) / (dq - dp) : 0.5;
    return (std::min)(1., (std::max)(0., t));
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
  const std::vector<Whole_face>& whole_;
  unsigned round_ = 0;
  std::vector<double> d_min2_;
  std::vector<Vec3> moment_;
};

/// The Euclidean balls of a crease's mean curvature: the vertices within distance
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

/// H at one radius from the Euclidean ball about each vertex (SPEC 4.6's
/// profile convexity), measured on first use and kept.  Why a ball and
/// not the fs disk: beside a sharp edge the fs disk stops at the edge and
/// cannot see it bend, while the ball reaches across it.  Why on demand:
/// the classification reads H only on its feature faces, a small part of
/// the mesh, and measuring a ball at every vertex cost about as much as
/// the three fs disks together.  `operator[]` and `value_type` let it stand
/// where a vector of values does (`Canonical_order::corner_sum`).
class Ball_mean_curvature
{
public:
  typedef Mesh_arrays::index index;
  typedef double value_type;

  /// `normal`: unit normals by vertex; `radius` in the arrays' unit; H is
  /// written in 1 / `unit`.
  Ball_mean_curvature(const Mesh_arrays& a, const Triangle_arrays& t, const std::vector<Vec3>& normal, double radius,
                      double unit)
    : normal_(normal), radius_(1, radius), unit_(unit), whole_(Disk_measure::whole_faces(a, t)), flood_(a, t),
      disk_(a, t, whole_), h_(std::size_t(t.number_of_vertices), 0.), done_(std::size_t(t.number_of_vertices), 0)
  {}

  double operator[](index v) const
  {
    if(!done_[v]) {
      Integral_invariant_sample s;
      flood_.run(v, radius_[0]);
      disk_.measure<false>(v, normal_[v], radius_, flood_.distance(), flood_.touched(), &s);
      h_[v] = s.mean_curvature * unit_, done_[v] = 1;
    }
    return h_[v];
  }

private:
  const std::vector<Vec3>& normal_;
  std::vector<double> radius_;
  double unit_;
  std::vector<Disk_measure::Whole_face> whole_; // before `disk_`, which keeps it by reference
  mutable Ball_flood flood_;
  mutable Disk_measure disk_;
  mutable std::vector<double> h_;
  mutable std::vector<char> done_;
};

/// The vertices in breadth-first order over the faces, component after
/// component: consecutive centres in it are neighbours, so their disks share
/// most faces and vertices and find them in cache (in the input's order a
/// disk's faces are as scattered as the mesh file left them).
inline std::vector<Mesh_arrays::index> breadth_first_order(const Triangle_arrays& t)
{
  typedef Mesh_arrays::index index;
  std::vector<index> order;
  order.reserve(std::size_t(t.number_of_vertices));
  std::vector<char> seen(std::size_t(t.number_of_vertices), 0);
  for(index s = 0; s < t.number_of_vertices; ++s) {
    if(seen[s]) continue;
    seen[s] = 1, order.push_back(s);
    for(std::size_t head = order.size() - 1; head < order.size(); ++head) {
      const index u = order[head];
      for(index j = t.face_begin[u]; j < t.face_begin[u + 1]; ++j)
        for(index w : t.after(t.faces_around[j], u))
          if(!seen[w]) seen[w] = 1, order.push_back(w);
    }
  }
  return order;
}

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
/// A disk comes from one bounded fast-marching run in the fs metric
/// (`Feature_sensitive_distance`) about its centre, clipped linearly inside
/// every triangle; A, L, d_min are measured in R^3.  Radii are fs distances
/// relative to the unit length of the model (the diameter of the smallest
/// ball about its area centroid that holds it, `reference_length` to
/// override), so the invariants do not change under rigid motion and uniform
/// scale; on an input of mean edge length e the radii should span a few e.
///
/// Sampled centres (`invariant_sampling` = s, default 0.6).  A disk costs
/// the vertices inside it, (r / h)^2 for edges of length h, so measuring
/// every vertex costs n (r / h)^2: the cost per vertex grows with the
/// density, while the invariants of a disk of radius r vary at the scale r
/// (they are averages over it).  A radius r whose spacing s r is at least
/// `sampling_threshold()` (1.5) mean edges is therefore measured at centres
/// s r apart (a greedy Poisson-disk sample in an order fixed by the
/// geometry, `internal::poisson_sample`), and every vertex takes the mean of
/// the centres within 1.5 s r, weighted by (1 - (d / 1.5 s r)^2)^2 on their
/// distance d: about n / s^2 disks' worth of work per radius whatever the
/// density.  The disks are sampled and weighted in the fs metric (the
/// spreading does not cross sharp edges, which are far in it).
/// `invariant_sampling(0)` measures every vertex at every radius (the exact
/// invariants; `test_fs_metric.cpp` checks the sampled ones against them).
/// The greedy sample visits the vertices outermost first from the area
/// centroid (`internal::rigid_order`), so sampled invariants follow rigid
/// motions, uniform scale and re-ordering as the exact ones do, up to
/// vertices at equal distance from the centroid (a sphere's), whose order
/// falls back to their coordinates'.
///
/// `operator()` writes the largest `kappa` estimate over the radii
/// (`kappa_max` of the model scaled to the unit length; 0 on a plane).
///
/// Named parameters: `fs_weight` (w, default 0.05, the value of the paper's classification figures), `normal_scale` (default 0),
/// `invariant_radii` (a range of relative radii, default `default_radii()`),
/// `invariant_sampling` (in [0, 2/3], default `default_sampling()`),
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
  /// `invariant_sampling`: the spacing of the centres of a radius r, as a
  /// fraction of r (see the class comment); 0 measures every vertex.
  static double default_sampling() { return 0.6; }
  /// A radius is sampled only where the spacing of its centres is at least
  /// this many mean fs edges: below, sampling saves little, and such meshes
  /// are coarse enough for the exact invariants to be cheap.
  static double sampling_threshold() { return 1.5; }
  /// The weights of a centre reach this many spacings.
  static double reach_factor() { return 1.5; }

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

  /// How many centres the invariants of radius `k` were measured at: the
  /// number of vertices where the radius is measured exactly (`invariant_sampling`).
  std::size_t number_of_centres(std::size_t k) const { return centres_[k]; }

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
    sampling_ = choose_parameter(get_parameter(np, internal_np::invariant_sampling), default_sampling());
    if(!(sampling_ >= 0. && sampling_ <= 2. / 3.)) // 2/3: a centre's weights reach no farther than its disk
      throw Bad_input(Input_problem::invalid_parameter,
                      "invariant_sampling must lie in [0, 2/3], got " + std::to_string(sampling_));
    double sum = 0.;
    std::size_t count = 0;
    for(double l : this->arrays().length)
      if(l > 0.) sum += l, ++count;
    edge_ = count ? sum / double(count) : 0.;
    radii_.clear();
    for(double r : relative_) radii_.push_back(r * embedding_.unit);
    if(defaults) {
      // A disk must span a few triangles to be measured at all: on a coarse
      // mesh the default radii grow to 1.2, 2 and 3 mean edge lengths.
      const double e = edge_;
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
    const index n = this->triangles().number_of_vertices;
    const internal::Fs_fans fans(this->triangles(), internal::fs_edge_lengths(this->arrays(), embedding_));
    const std::vector<internal::Disk_measure::Whole_face> whole =
      internal::Disk_measure::whole_faces(this->arrays(), this->triangles());
    samples_.assign(radii_.size(), std::vector<Integral_invariant_sample>(n));
    centres_.assign(radii_.size(), std::size_t(n));
    // A radius is sampled where the spacing of its centres is at least
    // `sampling_threshold()` mean fs edges; the others are measured at every
    // vertex, all of them in one march.
    double fs_edge = 0.;
    for(const auto& c : fans.corner) fs_edge += c.up;
    fs_edge /= double((std::max)(std::size_t(1), fans.corner.size()));
    std::vector<double> exact;
    std::vector<std::size_t> exact_of(sorted_.size(), sorted_.size()), sampled;
    for(std::size_t j = 0; j < sorted_.size(); ++j) {
      if(sampling_ > 0. && sampling_ * sorted_[j] >= sampling_threshold() * fs_edge) {
        sampled.push_back(j);
      } else {
        exact_of[j] = exact.size();
        exact.push_back(sorted_[j]);
      }
    }
    std::vector<Integral_invariant_sample> out;
    if(!exact.empty()) {
      const std::vector<index> all = internal::breadth_first_order(this->triangles());
      measure_centres(fans, whole, all, exact, threads, out, nullptr, 0.);
      for(std::size_t k = 0; k < radii_.size(); ++k)
        if(exact_of[rank_[k]] < exact.size())
          for(index i = 0; i < n; ++i) samples_[k][all[i]] = out[std::size_t(i) * exact.size() + exact_of[rank_[k]]];
    }
    if(sampled.empty()) return;
    // Sampled radii: centres in an order fixed by the geometry, spaced in
    // the fs metric (the invariants of a disk vary at the scale r in it).
    const internal::Canonical_order canonical(this->arrays(), this->triangles());
    const std::vector<index> order = internal::rigid_order(this->arrays(), this->triangles(), canonical);
    internal::Fs_marcher marcher(fans);
    std::vector<std::vector<std::pair<index, double> > > weights;
    std::vector<Integral_invariant_sample> spread_out;
    std::vector<index> centres;
    for(std::size_t j : sampled) {
      const double spacing = sampling_ * sorted_[j];
      if(threads == 1) {
        sample_and_measure(fans, whole, order, spacing, sorted_[j], centres, out, weights, reach_factor() * spacing);
      } else {
        centres = internal::poisson_sample(marcher, order, spacing);
        measure_centres(fans, whole, centres, std::vector<double>(1, sorted_[j]), threads, out, &weights,
                        reach_factor() * spacing);
      }
      spread(weights, out, spread_out);
      for(std::size_t k = 0; k < radii_.size(); ++k)
        if(rank_[k] == j) {
          centres_[k] = centres.size();
          samples_[k] = spread_out;
        }
    }
  }

  // kappa_max from d_min / r (SPEC 4.3), in 1 / unit length.
  double kappa_of(double distance_ratio) const
  {
    const double W = embedding_.normal_weight();
    if(!(W > 0.) || !(distance_ratio > 0.)) return 0.;
    const double q = 1. / distance_ratio;
    return std::sqrt((std::max)(0., q * q - 1.)) / W * embedding_.unit;
  }

  // Weights (1 - (d / reach)^2)^2 of the vertices closer than `reach` to `v`
  // (reach <= the run's radius: `m` has their distances d).
  static void add_weights(const internal::Fs_marcher& m, double reach, std::vector<std::pair<index, double> >& w)
  {
    const std::vector<double>& d = m.distance();
    for(index u : m.touched())
      if(d[u] < reach) {
        const double x = d[u] / reach, y = 1. - x * x;
        w.emplace_back(u, y * y);
      }
  }

  // The disks of the radii `r` (increasing) about the centres:
  // out[i * r.size() + j] for centre i.  With `weights`, (*weights)[i] gets
  // the weights of centre i (`add_weights`).  `whole`:
  // `Disk_measure::whole_faces`, shared by the threads.  Blocks of
  // consecutive centres (close on the mesh in `breadth_first_order` and in
  // the greedy sample: warm caches), interleaved over the threads; each slot
  // is written once.
  void measure_centres(const internal::Fs_fans& fans, const std::vector<internal::Disk_measure::Whole_face>& whole,
                       const std::vector<index>& centres, const std::vector<double>& r, int threads, std::vector<Integral_invariant_sample>& out,
                       std::vector<std::vector<std::pair<index, double> > >* weights, double reach) const
  {
    const Mesh_arrays& a = this->arrays();
    const internal::Triangle_arrays& t = this->triangles();
    const std::size_t nr = r.size();
    const index count = index(centres.size());
    out.assign(std::size_t(count) * nr, Integral_invariant_sample());
    if(weights) weights->assign(std::size_t(count), {});
    const index block = 256;
    auto work = [&](int first_block, int stride) {
      internal::Fs_marcher marcher(fans);
      internal::Disk_measure disk(a, t, whole);
      for(index b = index(first_block) * block; b < count; b += index(stride) * block)
        for(index i = b; i < (std::min)(count, b + block); ++i) {
          const index v = centres[std::size_t(i)];
          marcher.run(v, r.back());
          measure_disk(marcher, disk, v, r, out.data() + std::size_t(i) * nr);
          if(weights) add_weights(marcher, reach, (*weights)[std::size_t(i)]);
        }
    };
    internal::run_in_threads(int((std::max)(index(1), (std::min)(index(threads), (count + block - 1) / block))), work);
  }

  // The disks of the radii `r` about `v` from the march `m` of `v` to r.back().
  void measure_disk(const internal::Fs_marcher& m, internal::Disk_measure& disk, index v, const std::vector<double>& r,
                    Integral_invariant_sample* s) const
  {
    disk.measure(v, embedding_.normal[v], r, m.distance(), m.touched(), s);
    for(std::size_t j = 0; j < r.size(); ++j) {
      s[j].kappa = kappa_of(s[j].distance_ratio);
      s[j].mean_curvature *= embedding_.unit;
    }
  }

  // One thread: the greedy sample of `internal::poisson_sample` at `spacing`
  // and the disks of radius `r` about its centres (out[i], weights[i] as in
  // `measure_centres`), one march per centre instead of two: the sample's
  // run to r about a centre also measures its disk.  The centres and the
  // output are those of the threaded path.
  void sample_and_measure(const internal::Fs_fans& fans, const std::vector<internal::Disk_measure::Whole_face>& whole,
                          const std::vector<index>& order, double spacing, double r, std::vector<index>& centres,
                          std::vector<Integral_invariant_sample>& out,
                          std::vector<std::vector<std::pair<index, double> > >& weights, double reach) const
  {
    internal::Fs_marcher marcher(fans);
    internal::Disk_measure disk(this->arrays(), this->triangles(), whole);
    const std::vector<double> radius(1, r);
    out.clear(), weights.clear();
    centres = internal::poisson_sample(marcher, order, spacing, r, [&](index v) {
      out.emplace_back();
      measure_disk(marcher, disk, v, radius, &out.back());
      weights.emplace_back();
      add_weights(marcher, reach, weights.back());
    });
  }

  // Every vertex's invariants at one radius from the centres' (`at_centre`,
  // by centre, and their `weights`): the weighted means of A, L, f_com,
  // d_min / r and H; kappa from the mean d_min / r; open where most of the
  // weight is open.  Sums in centre order: the same for every thread count.
  void spread(const std::vector<std::vector<std::pair<index, double> > >& weights,
              const std::vector<Integral_invariant_sample>& at_centre, std::vector<Integral_invariant_sample>& out) const
  {
    const index n = this->triangles().number_of_vertices;
    Integral_invariant_sample zero;
    zero.distance_ratio = 0.;
    out.assign(n, zero);
    std::vector<double> total(n, 0.), open(n, 0.);
    for(std::size_t i = 0; i < weights.size(); ++i) {
      const Integral_invariant_sample& c = at_centre[i];
      for(const auto& uw : weights[i]) {
        const index u = uw.first;
        const double w = uw.second;
        Integral_invariant_sample& s = out[u];
        s.area += w * c.area;
        s.length += w * c.length;
        s.compactness += w * c.compactness;
        s.distance_ratio += w * c.distance_ratio;
        s.mean_curvature += w * c.mean_curvature;
        total[u] += w;
        if(c.open) open[u] += w;
      }
    }
    for(index u = 0; u < n; ++u) { // total > 0: every vertex is within `spacing` of a centre
      Integral_invariant_sample& s = out[u];
      const double f = 1. / total[u];
      s.area *= f, s.length *= f, s.compactness *= f, s.distance_ratio *= f, s.mean_curvature *= f;
      s.kappa = kappa_of(s.distance_ratio);
      s.open = 2. * open[u] > total[u];
    }
  }

  std::vector<double> relative_, radii_, sorted_; // radii_ in the arrays' unit
  std::vector<double> input_radii_;
  double sampling_ = default_sampling();
  double edge_ = 0.; // mean edge length (arrays' unit)
  std::vector<std::size_t> centres_; // per radius
  std::vector<std::size_t> rank_; // radii_[k] == sorted_[rank_[k]]
  internal::Fs_embedding embedding_;
  std::vector<std::vector<Integral_invariant_sample> > samples_;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_CURVATURE_INTEGRAL_INVARIANTS_H
