// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The diffusion distance integrated over log t (SPEC 3.2) as a Euclidean
// distance between per-vertex spectral coordinates.
//
//   d_t^2(x, y) = sum_i e^{-lambda_i t} (phi_i(x) - phi_i(y))^2
//   int_{t1}^{t2} d_t^2(x, y) d(log t) = sum_i w_i (phi_i(x) - phi_i(y))^2,
//   w_i = int_{t1}^{t2} e^{-lambda_i t} dt / t = E1(lambda_i t1) - E1(lambda_i t2)
//
// (E1 the exponential integral), so the integrated distance is the
// Euclidean distance between the points psi(x) = (sqrt(w_i) phi_i(x))_i:
// one query from a source is O(n k), with no quadrature over t.

#ifndef REEB_SKELETON_SPECTRAL_DIFFUSION_EMBEDDING_H
#define REEB_SKELETON_SPECTRAL_DIFFUSION_EMBEDDING_H

#include <Reeb_skeleton/Spectral/Laplace_beltrami_spectrum.h>
#include <Reeb_skeleton/exceptions.h>

#include <boost/math/special_functions/expint.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonSpectral
/// `int_{t1}^{t2} e^{-lambda t} d(log t) = E1(lambda t1) - E1(lambda t2)`
/// for `lambda > 0`, `0 < t1 <= t2` (Boost.Math's `expint(1, x)`).
inline double log_time_heat_weight(double lambda, double t1, double t2)
{
  // E1(x) < 1e-300 beyond x ~ 680; Boost would raise an underflow error.
  auto e1 = [](double x) { return x > 680. ? 0. : boost::math::expint(1, x); };
  return e1(lambda * t1) - e1(lambda * t2);
}

/// \ingroup PkgReebSkeletonSpectral
/// Time range of the diffusion distance (SPEC 3.2, resolution):
/// `t1 = 4 ln 10 / lambda_K`, `t2 = 4 ln 10 / lambda_2`, with
/// `K = min(time_index, number of eigenpairs)` counted from `lambda_1 = 0`.
/// Tying `t1` to a fixed index, not to the largest eigenvalue computed, makes
/// more eigenpairs only add terms below `e^{-4 ln 10} = 1e-4`.
struct Diffusion_options
{
  std::size_t time_index = 100; ///< K (named parameter `diffusion_time_index`)
  double t1 = 0.;               ///< if > 0, replaces 4 ln 10 / lambda_K (in the input's squared length unit)
  double t2 = 0.;               ///< if > 0, replaces 4 ln 10 / lambda_2 (idem)
};

/// \ingroup PkgReebSkeletonSpectral
/// Per-vertex spectral coordinates `A_c sqrt(w_i) phi_i(v)`, `i >= 2`, of a
/// `Laplace_beltrami_spectrum` (`A_c` the area of the vertex's component),
/// so that the Euclidean distance between two vertices of a component,
///
///   D(x, y) = A_c sqrt( int_{t1}^{t2} d_t^2(x, y) d(log t) ),
///
/// is a length: it scales with the mesh (d_t^2 scales as 1/length^2, the
/// weights w_i not at all).  The scale-free squared diffusion distance is
/// `D^2 / A_c`.
///
/// Everything here is in the spectrum's unit (`Laplace_beltrami_spectrum::scale()`
/// times the input's): coordinates and distances are lengths times `scale()`,
/// times `t1()`, `t2()` are squared lengths times `scale()^2`.  The options'
/// times, in the input's unit, are converted on the way in.
class Diffusion_embedding
{
public:
  typedef Index index;

  Diffusion_embedding(const Laplace_beltrami_spectrum& spectrum, const Diffusion_options& options = Diffusion_options())
  {
    if(options.time_index < 2)
      throw Bad_input(Input_problem::invalid_parameter,
                      "diffusion_time_index must be at least 2, got " + std::to_string(options.time_index));
    if(options.t1 < 0. || options.t2 < 0. || (options.t1 > 0. && options.t2 > 0. && options.t1 > options.t2))
      throw Bad_input(Input_problem::invalid_parameter, "the diffusion time range must satisfy 0 < t1 <= t2");
    const std::vector<Component_spectrum>& cs = spectrum.components();
    component_ = spectrum.component();
    number_of_vertices_ = spectrum.number_of_vertices();
    scale_ = spectrum.scale();
    // Given times are in the input's unit; the eigenvalues in the spectrum's.
    const double given_t1 = options.t1 * scale_ * scale_, given_t2 = options.t2 * scale_ * scale_;
    const std::size_t n = component_.size();
    local_.assign(n, 0);
    components_.resize(cs.size());
    std::size_t total = 0;
    for(std::size_t c = 0; c < cs.size(); ++c) {
      for(std::size_t i = 0; i < cs[c].vertices.size(); ++i) local_[cs[c].vertices[i]] = index(i);
      const Eigen::VectorXd& lambda = cs[c].eigenpairs.values;
      Component& out = components_[c];
      out.vertices = cs[c].vertices;
      out.area = cs[c].area;
      out.offset = total;
      const Eigen::Index k = lambda.size();
      if(k < 2) continue; // a single vertex: every distance is 0
      // The first positive eigenvalue is lambda_2 on a connected component;
      // rounding may leave lambda_1 a little either side of 0.
      Eigen::Index p = 1;
      while(p < k && !(lambda[p] > 0.)) ++p;
      if(p == k) continue;
      const double c10 = 4. * std::log(10.);
      const Eigen::Index K = (std::max)(p + 1, (std::min)(Eigen::Index(options.time_index), k));
      out.t1 = options.t1 > 0. ? given_t1 : c10 / lambda[K - 1];
      out.t2 = options.t2 > 0. ? given_t2 : c10 / lambda[p];
      if(!(out.t1 <= out.t2)) out.t1 = out.t2;
      // lambda_1 = 0 is the constant eigenvector: it adds nothing to a
      // difference.  Eigenvalues are increasing, so are the weights decreasing.
      for(Eigen::Index i = 1; i < k; ++i)
        if(lambda[i] > 0.) out.weight.push_back(log_time_heat_weight(lambda[i], out.t1, out.t2));
      out.first = k - Eigen::Index(out.weight.size());
      out.dimension = out.weight.size();
      total += out.dimension * cs[c].vertices.size();
    }
    coordinates_.resize(total);
    for(std::size_t c = 0; c < cs.size(); ++c) {
      const Component& out = components_[c];
      const Eigen::MatrixXd& phi = cs[c].eigenpairs.vectors;
      for(std::size_t i = 0; i < cs[c].vertices.size(); ++i) {
        double* x = coordinates_.data() + out.offset + i * out.dimension;
        for(std::size_t j = 0; j < out.dimension; ++j)
          x[j] = out.area * std::sqrt(out.weight[j]) * phi(Eigen::Index(i), out.first + Eigen::Index(j));
      }
    }
  }

  /// Coordinates of vertex `v` (`dimension(v)` of them).
  const double* coordinates(index v) const
  {
    const Component& c = components_[component_[v]];
    return coordinates_.data() + c.offset + std::size_t(local_[v]) * c.dimension;
  }
  std::size_t dimension(index v) const { return components_[component_[v]].dimension; }
  /// Number of (real) vertices and of connected components.
  index number_of_vertices() const { return number_of_vertices_; }
  index number_of_components() const { return index(components_.size()); }
  /// The vertices of component `c`, increasing.
  const std::vector<index>& vertices_of_component(index c) const { return components_[c].vertices; }
  index component(index v) const { return component_[v]; }
  /// The spectrum's `scale()` (the unit of everything here).
  double scale() const { return scale_; }
  double area_of_component(index c) const { return components_[c].area; }
  double t1(index c) const { return components_[c].t1; }
  double t2(index c) const { return components_[c].t2; }
  /// The weights w_i, i >= 2, of component `c`.
  const std::vector<double>& weights(index c) const { return components_[c].weight; }

  /// D(x, y)^2 if it is below `bound`, else a value >= `bound`: the sum runs
  /// over decreasing weights and stops once it exceeds the bound (the first
  /// few coordinates hold most of the distance).
  double squared_distance(index x, index y, double bound = std::numeric_limits<double>::infinity()) const
  {
    const std::size_t m = dimension(x);
    const double* a = coordinates(x);
    const double* b = coordinates(y);
    double s = 0.;
    std::size_t j = 0;
    for(; j + 8 <= m; j += 8) {
      for(std::size_t q = j; q < j + 8; ++q) s += (a[q] - b[q]) * (a[q] - b[q]);
      if(s >= bound) return s;
    }
    for(; j < m; ++j) s += (a[j] - b[j]) * (a[j] - b[j]);
    return s;
  }

private:
  struct Component
  {
    double area = 0., t1 = 0., t2 = 0.;
    std::vector<index> vertices;
    std::vector<double> weight;
    Eigen::Index first = 0;    // column of the first eigenvector used
    std::size_t dimension = 0;
    std::size_t offset = 0;
  };

  std::vector<index> component_, local_;
  index number_of_vertices_ = 0;
  double scale_ = 1.;
  std::vector<Component> components_;
  std::vector<double> coordinates_;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SPECTRAL_DIFFUSION_EMBEDDING_H
