// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The smallest eigenpairs of the Laplace-Beltrami operator of every
// connected component of a mesh, recomputable for new vertex positions of
// the same connectivity (the frames of a mesh sequence) with the symbolic
// factorisations kept.

#ifndef REEB_SKELETON_SPECTRAL_LAPLACE_BELTRAMI_SPECTRUM_H
#define REEB_SKELETON_SPECTRAL_LAPLACE_BELTRAMI_SPECTRUM_H

#include <Reeb_skeleton/Spectral/Cotangent_laplacian.h>
#include <Reeb_skeleton/Spectral/Shift_invert_eigensolver.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/Mesh_arrays.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace Reeb_skeleton {

namespace internal {

/// Weyl's law with its boundary term, N(lambda) ~ (area lambda + boundary
/// sqrt(lambda)) / (4 pi) for Neumann conditions, solved for N = k: the
/// estimate of lambda_k that `Laplace_beltrami_spectrum` gives the
/// eigensolver's interior shift (0 for a component without area).  Within
/// 2-10 % of lambda_100 on the shared closed meshes; the one-term law,
/// 4 pi k / area, is 1.6 times lambda_100 on the open teapot, whose shift it
/// would put past lambda_101 / 2.  It depends on the frame alone, not on the
/// previous one, so that a frame's eigenpairs do not depend on where it is
/// in a sequence.
inline double weyl_estimate(std::size_t k, double area, double boundary)
{
  if(!(area > 0.)) return 0.;
  const double four_pi = 4. * 3.14159265358979323846;
  const double root = (std::sqrt(boundary * boundary + 4. * four_pi * double(k) * area) - boundary) / (2. * area);
  return root * root;
}

} // namespace internal

/// \ingroup PkgReebSkeletonSpectral
/// Options of `Laplace_beltrami_spectrum`.
struct Spectrum_options
{
  /// Eigenpairs per connected component, the constant one included (named
  /// parameter `number_of_eigenpairs`); a component with fewer vertices gets
  /// as many as it has vertices.
  std::size_t number_of_eigenpairs = 100;
  /// Shift of the shift-and-invert solver as a scale-free number: sigma =
  /// -spectral_shift / area of the component (named parameter
  /// `spectral_shift`).  Must be > 0; small compared with lambda_2 * area
  /// (8 pi on a sphere, about 10-20 on an animal), so that the wanted
  /// eigenvalues stay well separated after the transform.  Each solve first
  /// tries a shift inside the wanted spectrum, at `solver.interior_shift`
  /// times Weyl's estimate of lambda_k (with the boundary term), and falls
  /// back to this one when it is refused (`Shift_invert_eigensolver`).
  double spectral_shift = 0.01;
  /// Triangulation the cotangent weights are computed on (named parameter
  /// `laplacian_triangulation`).
  Laplacian_triangulation triangulation = Laplacian_triangulation::intrinsic_delaunay;
  /// `update()` starts from the previous update's eigenpairs (named
  /// parameter `warm_start`; `kinematic_reeb_graph_sequence()` turns it on):
  /// a component whose matrices are those of the previous update keeps its
  /// eigenpairs; otherwise the previous eigenvectors are tried as a converged
  /// start (`Shift_invert_eigensolver::solve_warm()`, within
  /// `solver.warm_tolerance`), and the cold solve runs when they fail.  The
  /// answer is the cold one to that tolerance; the cost of a failed try is
  /// one sparse product per component (about 2 % of the cold solve).
  bool warm_start = false;
  Eigensolver_options solver;
};

/// \ingroup PkgReebSkeletonSpectral
/// Eigenpairs of one connected component, on its local numbering
/// (local vertex `i` is the vertex index `vertices[i]`), in the unit of the
/// arrays they were computed from (`Mesh_arrays::scale` times the input's,
/// where the factorisation is well conditioned at any input scale): in the
/// input's unit, an eigenvalue is `value * scale^2`, a mass or the area
/// `/ scale^2`, an eigenvector `* scale` (`Laplace_beltrami_spectrum::scale()`).
struct Component_spectrum
{
  std::vector<Index> vertices;        ///< local -> vertex index, increasing
  Eigen::VectorXd mass;               ///< lumped mass (vertex areas), local
  double area = 0.;                   ///< of the component
  Eigenpairs eigenpairs;              ///< lambda_1 = 0 first; vectors M-orthonormal
};

/// \ingroup PkgReebSkeletonSpectral
/// The `k` smallest eigenpairs of `S phi = lambda M phi` on every connected
/// component (`cotangent_laplacians()`), by `Shift_invert_eigensolver`, one
/// solver per component kept by the object: `update()` with new points of
/// the same connectivity reuses their orderings and symbolic factorisations.
class Laplace_beltrami_spectrum
{
public:
  typedef Index index;
  typedef Eigen::SparseMatrix<double> Sparse_matrix;

  /// Computes the spectrum of `a` (components given by `component`, numbered
  /// 0 .. `number_of_components - 1`).  Throws `Bad_input` with
  /// `invalid_parameter` on a bad option.
  Laplace_beltrami_spectrum(const Mesh_arrays& a, std::vector<index> component, index number_of_components,
                            const Spectrum_options& options = Spectrum_options())
    : options_(options), component_(std::move(component)), number_of_components_(number_of_components),
      number_of_vertices_(a.number_of_real_vertices)
  {
    check_options();
    for(index c = 0; c < number_of_components_; ++c) solvers_.emplace_back(options_.solver);
    update(a);
  }

  /// For the frames of a sequence: a spectrum with nothing computed yet, for
  /// meshes whose components are `component` (of `a`'s connectivity), to be
  /// given every frame's pattern (`include_pattern()`) and then computed
  /// frame by frame (`update()`), all with one ordering.
  Laplace_beltrami_spectrum(std::vector<index> component, index number_of_components, index number_of_vertices,
                            const Spectrum_options& options)
    : options_(options), component_(std::move(component)), number_of_components_(number_of_components),
      number_of_vertices_(number_of_vertices)
  {
    check_options();
    for(index c = 0; c < number_of_components_; ++c) solvers_.emplace_back(options_.solver);
  }

  /// Adds the stiffness pattern of the frame `a` (same connectivity) to the
  /// pattern every later factorisation uses.
  void include_pattern(const Mesh_arrays& a)
  {
    check_connectivity(a);
    const std::vector<Cotangent_laplacian> L =
      cotangent_laplacians(a, component_, number_of_components_, options_.triangulation);
    for(std::size_t c = 0; c < L.size(); ++c) solvers_[c].add_pattern(L[c].stiffness);
  }

  /// Recomputes every eigenpair for the points of `a`, whose connectivity
  /// must be the one given to the constructor (checked by vertex and
  /// halfedge counts; a full check is `same_connectivity()`'s job).
  void update(const Mesh_arrays& a)
  {
    check_connectivity(a);
    std::vector<Cotangent_laplacian> L =
      cotangent_laplacians(a, component_, number_of_components_, options_.triangulation);
    components_.resize(L.size());
    scale_ = a.scale;
    flips_ = L.empty() ? 0 : L.front().flips;
    const bool warm = options_.warm_start && updates_ > 0;
    last_stiffness_.resize(L.size());
    const std::vector<double> boundary = boundary_lengths(a);
    for(std::size_t c = 0; c < L.size(); ++c) {
      Component_spectrum& s = components_[c]; // the previous update's, if any
      const bool same = warm && same_matrices(L[c], s, last_stiffness_[c]);
      s.vertices = std::move(L[c].vertices);
      s.mass = std::move(L[c].mass);
      s.area = L[c].area;
      Eigenpairs e;
      if(same) {
        ++reused_; // the cold solve is deterministic: it would return these pairs again
      } else if(warm && solvers_[c].solve_warm(L[c].stiffness, s.mass, s.eigenpairs, e)) {
        s.eigenpairs = std::move(e);
        ++warm_;
      } else {
        const double sigma = -options_.spectral_shift / s.area;
        const std::size_t k = (std::min)(options_.number_of_eigenpairs, s.vertices.size());
        s.eigenpairs = solvers_[c].solve(L[c].stiffness, s.mass, sigma, options_.number_of_eigenpairs,
                                         internal::weyl_estimate(k, s.area, boundary[c]));
        ++cold_;
      }
      if(options_.warm_start) last_stiffness_[c] = std::move(L[c].stiffness);
    }
    ++updates_;
  }

  const std::vector<Component_spectrum>& components() const { return components_; }
  /// `Mesh_arrays::scale` of the last update: the components' eigenpairs are
  /// in that unit (see `Component_spectrum`).
  double scale() const { return scale_; }
  /// Number of (real) vertices of the mesh.
  index number_of_vertices() const { return number_of_vertices_; }
  /// Component of each vertex (real vertices first, as in `Mesh_arrays`).
  const std::vector<index>& component() const { return component_; }
  index number_of_components() const { return number_of_components_; }
  const Spectrum_options& options() const { return options_; }
  /// Intrinsic Delaunay flips of the last update.
  std::size_t number_of_flips() const { return flips_; }
  /// Component solves so far: cold (`Shift_invert_eigensolver::solve()`),
  /// accepted warm starts, and eigenpairs kept for unchanged matrices.
  std::size_t number_of_cold_solves() const { return cold_; }
  std::size_t number_of_warm_solves() const { return warm_; }
  std::size_t number_of_reused_solves() const { return reused_; }
  /// Cold solves whose interior shift was refused (redone about the
  /// negative shift), over all components and updates.
  std::size_t number_of_interior_failures() const
  {
    std::size_t n = 0;
    for(const Shift_invert_eigensolver& s : solvers_) n += s.number_of_interior_failures();
    return n;
  }
  /// Symbolic analyses over all components and updates (one per component
  /// if the pattern never grew).
  std::size_t number_of_analyses() const
  {
    std::size_t n = 0;
    for(const Shift_invert_eigensolver& s : solvers_) n += s.number_of_analyses();
    return n;
  }

private:
  // Length of the mesh boundary in each component (edges between two real
  // vertices whose face on one side holds a loop's virtual vertex).
  std::vector<double> boundary_lengths(const Mesh_arrays& a) const
  {
    std::vector<double> length(std::size_t(number_of_components_), 0.);
    for(index h = 0; h < a.number_of_halfedges(); ++h) {
      const index u = a.target[std::size_t(h)], v = a.target[std::size_t(h ^ 1)];
      const index n = a.next[std::size_t(h)];
      if(a.is_virtual(u) || a.is_virtual(v) || n < 0 || !a.is_virtual(a.target[std::size_t(n)])) continue;
      length[std::size_t(component_[std::size_t(u)])] += a.length[std::size_t(h >> 1)];
    }
    return length;
  }

  void check_options() const
  {
    if(options_.number_of_eigenpairs < 2)
      throw Bad_input(Input_problem::invalid_parameter,
                      "number_of_eigenpairs must be at least 2, got " + std::to_string(options_.number_of_eigenpairs));
    if(!(options_.spectral_shift > 0.))
      throw Bad_input(Input_problem::invalid_parameter,
                      "spectral_shift must be > 0, got " + std::to_string(options_.spectral_shift));
    // At 0.5 or more an exact estimate would put the shift at or past
    // lambda_{k+1} / 2, where the k nearest pairs stop being the k smallest.
    if(!(options_.solver.interior_shift >= 0. && options_.solver.interior_shift < 0.5))
      throw Bad_input(Input_problem::invalid_parameter,
                      "solver.interior_shift must be in [0, 0.5) (0: off), got " +
                        std::to_string(options_.solver.interior_shift));
  }

  // Whether the new matrices of a component are bit for bit those of the
  // previous update (`last` its stiffness).
  static bool same_matrices(const Cotangent_laplacian& L, const Component_spectrum& previous, const Sparse_matrix& last)
  {
    if(L.vertices != previous.vertices || L.mass.size() != previous.mass.size() || L.mass != previous.mass ||
       L.stiffness.rows() != last.rows() || L.stiffness.nonZeros() != last.nonZeros())
      return false;
    const Sparse_matrix& S = L.stiffness;
    for(Eigen::Index j = 0; j < S.outerSize(); ++j) {
      Sparse_matrix::InnerIterator a(S, j), b(last, j);
      for(; a && b; ++a, ++b)
        if(a.index() != b.index() || a.value() != b.value()) return false;
      if(a || b) return false;
    }
    return true;
  }

  void check_connectivity(const Mesh_arrays& a) const
  {
    if(index(component_.size()) != a.number_of_vertices || number_of_vertices_ != a.number_of_real_vertices)
      throw Bad_input(Input_problem::different_connectivity,
                      "Laplace_beltrami_spectrum: the mesh has " + std::to_string(a.number_of_real_vertices) +
                        " vertices, not the connectivity of the spectrum");
  }

  Spectrum_options options_;
  std::vector<index> component_;
  index number_of_components_;
  index number_of_vertices_;
  std::vector<Shift_invert_eigensolver> solvers_;
  std::vector<Component_spectrum> components_;
  double scale_ = 1.;
  std::vector<Sparse_matrix> last_stiffness_; // per component, with warm_start
  std::size_t flips_ = 0, updates_ = 0, cold_ = 0, warm_ = 0, reused_ = 0;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SPECTRAL_LAPLACE_BELTRAMI_SPECTRUM_H
