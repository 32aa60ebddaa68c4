// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The smallest eigenpairs of S phi = lambda M phi (S symmetric positive
// semi-definite and sparse, M diagonal positive) by Spectra's
// shift-and-invert Lanczos solver (`SymGEigsShiftSolver`), with the sparse
// LDL^T factorisation of S - sigma M kept between calls.
//
// Why not Spectra's own `SymShiftInvert` operator: it factors S - sigma M
// with `SparseLU` (a general unsymmetric LU) and repeats the whole analysis
// on every call.  S - sigma M is symmetric (positive definite for sigma < 0,
// indefinite for an interior shift), so an LDL^T (`SimplicialLDLT`) is
// enough; and frames of a mesh sequence
// share their connectivity, so the fill-reducing ordering and the symbolic
// factorisation are computed once and only the numeric factorisation is
// redone per frame.

#ifndef REEB_SKELETON_SPECTRAL_SHIFT_INVERT_EIGENSOLVER_H
#define REEB_SKELETON_SPECTRAL_SHIFT_INVERT_EIGENSOLVER_H

#include <Reeb_skeleton/exceptions.h>

#include <CGAL/assertions.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonSpectral
/// Eigenpairs of a generalised problem, by increasing eigenvalue; the
/// eigenvectors (columns) are M-orthonormal.
struct Eigenpairs
{
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  std::size_t restarts = 0;   ///< Lanczos restarts (0 with the dense solver)
  std::size_t solves = 0;     ///< applications of (S - sigma M)^-1
  bool dense = false;         ///< solved by Eigen's dense solver (small matrices)
  bool warm = false;          ///< accepted by `Shift_invert_eigensolver::solve_warm()`
};

/// \ingroup PkgReebSkeletonSpectral
/// Options of `Shift_invert_eigensolver::solve()`.
struct Eigensolver_options
{
  /// Lanczos basis size; 0 chooses `min(n, 2 k + 1)`, Spectra's advice.
  std::size_t basis_size = 0;
  /// Spectra's relative convergence tolerance on the Ritz values.
  double tolerance = 1e-10;
  /// Restarts before giving up.
  std::size_t max_restarts = 1000;
  /// Problems of at most this many rows are solved densely (Eigen's
  /// `GeneralizedSelfAdjointEigenSolver`), and so are those where `k` comes
  /// close to `n`, which the Lanczos solver cannot do.
  std::size_t dense_limit = 400;
  /// `solve_warm()` accepts the Rayleigh-Ritz pairs from the given start when
  /// every residual `||S phi - lambda M phi|| / ||M phi||` is at most this
  /// times the largest of the `k` eigenvalues (a scale-free bound: the
  /// eigenvalues are then within this relative error of the exact ones);
  /// the pairs of an interior shift (below) must meet the same bound.
  double warm_tolerance = 1e-8;
  /// `solve()` given an estimate of lambda_k first shifts to this fraction
  /// of it, inside the wanted part of the spectrum, where Lanczos converges
  /// in one basis instead of 2.5 k solves (the shared cat and horse frames:
  /// 202 operator applications instead of 253, a third less time); 0 turns
  /// it off.  Any shift below lambda_{k+1} / 2 gives the k smallest
  /// eigenpairs as the k nearest it, so 0.4 tolerates an estimate 1.25
  /// times too large (at 0.3 a third of the shared meshes needed a restart
  /// again); the result is kept only when Sylvester's inertia count proves
  /// that no eigenvalue was missed.  Components of fewer than 10 k vertices
  /// are solved about the negative shift only.  `Laplace_beltrami_spectrum`
  /// requires it in [0, 0.5).
  double interior_shift = 0.4;
};

namespace internal {

/// A fixed pseudo-random start vector (splitmix64 of the row index): the same
/// on every platform, so that runs are reproducible; random so that it has a
/// component along every eigenvector (a smooth vector may miss a symmetry
/// class entirely).
inline Eigen::VectorXd lanczos_start_vector(Eigen::Index n)
{
  Eigen::VectorXd v(n);
  for(Eigen::Index i = 0; i < n; ++i) {
    std::uint64_t z = std::uint64_t(i) + 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    v[i] = double(z >> 11) * (1. / 9007199254740992.) - 0.5;
  }
  return v;
}

/// Spectra's B operator for a diagonal B.
struct Diagonal_product
{
  typedef double Scalar;
  const Eigen::VectorXd* diagonal;
  Eigen::Index rows() const { return diagonal->size(); }
  Eigen::Index cols() const { return diagonal->size(); }
  void perform_op(const double* x, double* y) const
  {
    Eigen::Map<const Eigen::VectorXd> xv(x, rows());
    Eigen::Map<Eigen::VectorXd>(y, rows()) = diagonal->cwiseProduct(xv);
  }
};

} // namespace internal

/// \ingroup PkgReebSkeletonSpectral
/// Computes the `k` smallest eigenpairs of `S phi = lambda M phi` (S sparse
/// symmetric positive semi-definite, M a positive diagonal) by shift and
/// invert about a shift `sigma < 0`, so that S - sigma M is positive definite
/// (a zero shift makes it singular: S 1 = 0), or, given an estimate of
/// lambda_k, first about a shift inside the wanted spectrum, checked by
/// Sylvester's law of inertia (`Eigensolver_options::interior_shift`).
///
/// The object keeps the ordering and symbolic factorisation of the last
/// pattern it saw.  A later matrix whose pattern is contained in it (the
/// next frame of a sequence; a frame whose intrinsic Delaunay flips created
/// no new edge) is scattered into that pattern and only factored
/// numerically; otherwise the analysis is redone on the union of both
/// patterns, so that the pattern grows to cover a whole sequence.
class Shift_invert_eigensolver
{
public:
  typedef Eigen::SparseMatrix<double> Sparse_matrix;

  explicit Shift_invert_eigensolver(const Eigensolver_options& options = Eigensolver_options())
    : options_(options), ldlt_(new Ldlt)
  {}

  /// The `k` smallest eigenpairs (fewer if the matrix has fewer rows).
  /// Throws `Bad_input` if the factorisation fails (S not positive
  /// semi-definite) or the solver does not converge.
  Eigenpairs solve(const Sparse_matrix& S, const Eigen::VectorXd& mass, double sigma, std::size_t k)
  {
    const Eigen::Index n = S.rows();
    Eigenpairs r;
    k = (std::min)(k, std::size_t(n));
    if(k == 0) return r;
    if(std::size_t(n) <= options_.dense_limit || 2 * k + 1 > std::size_t(n)) return dense(S, mass, k);

    factor(S, mass, sigma);
    if(!lanczos(mass, sigma, k, r))
      throw Bad_input(Input_problem::invalid_parameter,
                      "the Laplace-Beltrami eigensolver did not converge for " + std::to_string(k) +
                        " eigenpairs of a component of " + std::to_string(n) + " vertices");
    return r;
  }

  /// The same, shifting first to `interior_shift * lambda_k_estimate`
  /// (`lambda_k_estimate` estimates the k-th eigenvalue, e.g. by Weyl's law
  /// as `Laplace_beltrami_spectrum` does).  S - sigma M is then indefinite,
  /// which LDL^T factors as well; the k pairs nearest that shift are kept
  /// when every one converged, every residual is within `warm_tolerance`
  /// times lambda_k, and S - tau M, tau just above the largest of them, has
  /// exactly k negative pivots (so they are the k smallest).  Otherwise, or
  /// when the estimate is not positive, or the matrix has fewer than 10 k
  /// rows, the solve about `sigma` runs.
  Eigenpairs solve(const Sparse_matrix& S, const Eigen::VectorXd& mass, double sigma, std::size_t k,
                   double lambda_k_estimate)
  {
    const Eigen::Index n = S.rows();
    k = (std::min)(k, std::size_t(n));
    const double shift = options_.interior_shift * lambda_k_estimate;
    // Below 10 vertices per eigenpair the discrete eigenvalues fall well
    // below Weyl's law (the teapot's lid, spout and handle, 450 vertices:
    // lambda_100 is 0.76-0.79 of it), and the shift would be refused.
    if(k == 0 || !(shift > 0.) || !std::isfinite(shift) || std::size_t(n) <= options_.dense_limit ||
       std::size_t(n) < 10 * k)
      return solve(S, mass, sigma, k);
    Eigenpairs r;
    // LDL^T without pivoting of an indefinite matrix may lose accuracy (a
    // small pivot), which Spectra's test on the Ritz values of the inexact
    // operator would not see: the residuals on (S, M) are checked too (one
    // sparse product, a few per cent of the solve).
    if(refactor(S, mass, shift) && lanczos(mass, shift, k, r) &&
       residuals_within(S * r.vectors, r.vectors, r.values, mass) && none_missed(S, mass, r.values))
      return r;
    ++interior_failures_;
    return solve(S, mass, sigma, k);
  }

  /// A warm start for the next frame of a sequence: the Rayleigh-Ritz pairs
  /// of (S, M) on the span of `start`'s eigenvectors (a previous frame's, of
  /// the same size), accepted only when they pass the checks of a converged
  /// solve: every residual `||S phi - lambda M phi|| / ||M phi||` at most
  /// `warm_tolerance` times the largest eigenvalue, `Phi^T M Phi = I` to
  /// 1e-8, and no eigenvalue missed (Sylvester's law of inertia: S - tau M,
  /// tau just above the largest Ritz value, has exactly `k` negative pivots).
  /// Returns false, leaving `out` alone, when they fail; then call `solve()`.
  /// Deterministic: the same inputs give the same pairs; each vector keeps
  /// the sign of its start vector.
  ///
  /// Why so little, and by hand: Spectra's Lanczos starts from one vector,
  /// and a start vector made of the previous eigenvectors does not save a
  /// restart (253 operator applications either way on the shared horse and
  /// cat frames); a block iteration from the previous pose (subspace
  /// iteration, LOBPCG) converges slowly for the eigenpairs near lambda_k,
  /// whose gap to lambda_{k+1} is small, and needs tens of block solves
  /// where the cold Lanczos needs 2.5 k single ones (doc/kinematic_reeb_graph.md,
  /// "Warm start").  So only a start that is already converged is used,
  /// for the price of one sparse product, a few n x k x k products and one
  /// numeric factorisation.
  bool solve_warm(const Sparse_matrix& S, const Eigen::VectorXd& mass, const Eigenpairs& start, Eigenpairs& out)
  {
    const Eigen::Index n = S.rows(), k = start.vectors.cols();
    if(start.dense || k == 0 || start.vectors.rows() != n || start.values.size() != k) return false;
    // Pre-check on the start itself (one sparse product): Rayleigh-Ritz
    // does not lower the residuals of an unconverged start by much.
    const Eigen::MatrixXd SP = S * start.vectors;
    const Eigen::MatrixXd MP = mass.asDiagonal() * start.vectors;
    const double scale = start.values.cwiseAbs().maxCoeff();
    for(Eigen::Index i = 0; i < k; ++i) {
      const double theta = start.vectors.col(i).dot(SP.col(i)) / start.vectors.col(i).dot(MP.col(i));
      if(!((SP.col(i) - theta * MP.col(i)).norm() <= 2. * options_.warm_tolerance * scale * MP.col(i).norm()))
        return false;
    }
    // Rayleigh-Ritz: X = Phi U^-1 is M-orthonormal (U^T U = Phi^T M Phi),
    // H = X^T S X, its eigenvectors Q, Ritz vectors Y = X Q.
    const Eigen::LLT<Eigen::MatrixXd> llt(start.vectors.transpose() * MP);
    if(llt.info() != Eigen::Success) return false;
    const Eigen::MatrixXd u_inv = llt.matrixU().solve(Eigen::MatrixXd::Identity(k, k));
    Eigen::MatrixXd H = u_inv.transpose() * (start.vectors.transpose() * SP) * u_inv;
    H = 0.5 * (H + H.transpose()).eval();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(H);
    if(es.info() != Eigen::Success) return false;
    const Eigen::MatrixXd C = u_inv * es.eigenvectors();
    Eigen::MatrixXd Y = start.vectors * C;
    Eigen::MatrixXd SY = SP * C;
    const Eigen::VectorXd& theta = es.eigenvalues();
    for(Eigen::Index i = 0; i < k; ++i)
      if(Y.col(i).dot(MP.col(i)) < 0.) Y.col(i) = -Y.col(i), SY.col(i) = -SY.col(i);
    if(!residuals_within(SY, Y, theta, mass)) return false;
    const Eigen::MatrixXd gram = Y.transpose() * mass.asDiagonal() * Y;
    if(!((gram - Eigen::MatrixXd::Identity(k, k)).cwiseAbs().maxCoeff() <= 1e-8)) return false;
    // Ritz values bound the eigenvalues from above (theta_i >= lambda_i).
    if(!none_missed(S, mass, theta)) return false;
    out.values = theta;
    out.vectors = std::move(Y);
    out.restarts = out.solves = 0;
    out.dense = false;
    out.warm = true;
    return true;
  }

  /// Number of eigenvalues of `S phi = lambda M phi` below `tau`: the
  /// negative pivots of the LDL^T factorisation of S - tau M on the kept
  /// ordering (Sylvester's law of inertia), or `size_t(-1)` if it cannot be
  /// factored.  The factorisation replaces the one `solve()` made (each
  /// `solve()` factors anew).
  std::size_t negative_pivots(const Sparse_matrix& S, const Eigen::VectorXd& mass, double tau)
  {
    if(!refactor(S, mass, tau)) return std::size_t(-1);
    return std::size_t((ldlt_->vectorD().array() < 0.).count());
  }

  /// Adds the stored entries of `S` to the pattern the next factorisation
  /// is analysed on (a matrix of another size replaces it).  Giving the
  /// patterns of every frame of a sequence first makes them all factored
  /// with one ordering, so that identical frames give identical results
  /// wherever they are in the sequence.
  void add_pattern(const Sparse_matrix& S)
  {
    if(S.rows() == pattern_.rows() && pattern_.nonZeros() != 0) {
      Sparse_matrix u = pattern_ + S; // the union of the patterns
      pattern_ = std::move(u);
    } else {
      pattern_ = S;
    }
    pattern_.makeCompressed();
    analysed_ = false;
  }

  /// Full symbolic analyses done so far (one per new pattern).
  std::size_t number_of_analyses() const { return analyses_; }
  /// Numeric factorisations done so far (one per sparse solve).
  std::size_t number_of_factorizations() const { return factorizations_; }
  /// Solves about an interior shift that were refused (and redone about
  /// the negative shift).
  std::size_t number_of_interior_failures() const { return interior_failures_; }

private:
  // The k eigenpairs of (S, M) nearest `sigma` by Spectra's shift-invert
  // Lanczos on the factorisation of S - sigma M held by `ldlt_`, by
  // increasing eigenvalue; false if it did not converge.
  bool lanczos(const Eigen::VectorXd& mass, double sigma, std::size_t k, Eigenpairs& r) const
  {
    const Eigen::Index n = mass.size();
    Factored_op op{this, sigma};
    internal::Diagonal_product mop{&mass};
    const std::size_t ncv = options_.basis_size ? options_.basis_size : (std::min)(std::size_t(n), 2 * k + 1);
    Spectra::SymGEigsShiftSolver<Factored_op, internal::Diagonal_product, Spectra::GEigsMode::ShiftInvert>
      eigs(op, mop, Eigen::Index(k), Eigen::Index((std::max)(ncv, k + 1)), sigma);
    const Eigen::VectorXd start = internal::lanczos_start_vector(n);
    eigs.init(start.data());
    eigs.compute(Spectra::SortRule::LargestMagn, Eigen::Index(options_.max_restarts), options_.tolerance,
                 Spectra::SortRule::SmallestAlge);
    if(eigs.info() != Spectra::CompInfo::Successful) return false;
    r.values = eigs.eigenvalues();
    r.vectors = eigs.eigenvectors();
    r.restarts = std::size_t(eigs.num_iterations());
    r.solves = std::size_t(eigs.num_operations());
    return true;
  }

  struct Factored_op
  {
    typedef double Scalar;
    const Shift_invert_eigensolver* solver;
    double sigma;
    Eigen::Index rows() const { return solver->pattern_.rows(); }
    Eigen::Index cols() const { return solver->pattern_.cols(); }
    void set_shift(double s)
    {
      // `solve()` factored S - sigma M already; Spectra passes the same shift.
      CGAL_assertion(s == sigma);
      (void)s;
    }
    void perform_op(const double* x, double* y) const
    {
      Eigen::Map<const Eigen::VectorXd> xv(x, rows());
      Eigen::Map<Eigen::VectorXd>(y, rows()) = solver->ldlt_->solve(xv);
    }
  };

  // Whether every stored entry of `S` is in `pattern_`.
  bool in_pattern(const Sparse_matrix& S) const
  {
    if(S.rows() != pattern_.rows() || pattern_.nonZeros() == 0) return false;
    for(Eigen::Index j = 0; j < S.outerSize(); ++j) {
      Sparse_matrix::InnerIterator p(pattern_, j);
      for(Sparse_matrix::InnerIterator s(S, j); s; ++s) {
        while(p && p.index() < s.index()) ++p;
        if(!p || p.index() != s.index()) return false;
      }
    }
    return true;
  }

  // The pattern covers S and is analysed.
  void prepare(const Sparse_matrix& S)
  {
    if(!in_pattern(S)) add_pattern(S);
    if(!analysed_) {
      ldlt_->analyzePattern(pattern_);
      analysed_ = true;
      ++analyses_;
    }
  }

  // Factors S - sigma M on the kept ordering; false if LDL^T fails.
  bool refactor(const Sparse_matrix& S, const Eigen::VectorXd& mass, double sigma)
  {
    prepare(S);
    scatter(S, mass, sigma);
    ldlt_->factorize(pattern_);
    ++factorizations_;
    return ldlt_->info() == Eigen::Success;
  }

  // Whether every residual ||S y_i - values_i M y_i|| / ||M y_i|| is at most
  // `warm_tolerance` times the largest |value| (`SY` = S Y): the test of a
  // converged solve that did not come from a plain cold Lanczos run.
  bool residuals_within(const Eigen::MatrixXd& SY, const Eigen::MatrixXd& Y, const Eigen::VectorXd& values,
                        const Eigen::VectorXd& mass) const
  {
    const double bound = options_.warm_tolerance * values.cwiseAbs().maxCoeff();
    for(Eigen::Index i = 0; i < Y.cols(); ++i) {
      const Eigen::VectorXd My = mass.cwiseProduct(Y.col(i));
      if(!((SY.col(i) - values[i] * My).norm() <= bound * My.norm())) return false;
    }
    return true;
  }

  // No eigenvalue below `values` (increasing, each the Rayleigh quotient of
  // one of k M-orthonormal vectors) was missed: S - tau M, tau = values_k +
  // 1e-6 max |values|, has exactly k negative pivots, so the k pairs are the
  // k smallest (Sylvester's law of inertia).  An eigenvalue within that
  // margin above values_k fails the test (the caller falls back to the cold
  // solve), which is rare and safe.
  bool none_missed(const Sparse_matrix& S, const Eigen::VectorXd& mass, const Eigen::VectorXd& values)
  {
    const Eigen::Index k = values.size();
    return negative_pivots(S, mass, values[k - 1] + 1e-6 * values.cwiseAbs().maxCoeff()) == std::size_t(k);
  }

  void factor(const Sparse_matrix& S, const Eigen::VectorXd& mass, double sigma)
  {
    if(!refactor(S, mass, sigma))
      throw Bad_input(Input_problem::invalid_parameter,
                      "the shifted Laplace-Beltrami matrix of a component of " + std::to_string(S.rows()) +
                        " vertices cannot be factored (not positive definite)");
  }

  // Scatters S - sigma M into the analysed pattern (its other entries are 0).
  void scatter(const Sparse_matrix& S, const Eigen::VectorXd& mass, double sigma)
  {
    for(Eigen::Index j = 0; j < pattern_.outerSize(); ++j) {
      Sparse_matrix::InnerIterator s(S, j);
      for(Sparse_matrix::InnerIterator p(pattern_, j); p; ++p) {
        double v = 0.;
        if(s && s.index() == p.index()) v = s.value(), ++s;
        if(p.index() == j) v -= sigma * mass[j];
        p.valueRef() = v;
      }
    }
  }

  Eigenpairs dense(const Sparse_matrix& S, const Eigen::VectorXd& mass, std::size_t k) const
  {
    const Eigen::MatrixXd A = Eigen::MatrixXd(S);
    const Eigen::MatrixXd B = Eigen::MatrixXd(mass.asDiagonal());
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(A, B);
    if(es.info() != Eigen::Success)
      throw Bad_input(Input_problem::invalid_parameter,
                      "the dense Laplace-Beltrami eigensolver failed on a component of " +
                        std::to_string(S.rows()) + " vertices");
    Eigenpairs r;
    r.values = es.eigenvalues().head(Eigen::Index(k));
    r.vectors = es.eigenvectors().leftCols(Eigen::Index(k));
    r.dense = true;
    return r;
  }

  Eigensolver_options options_;
  Sparse_matrix pattern_;
  typedef Eigen::SimplicialLDLT<Sparse_matrix, Eigen::Lower> Ldlt;
  std::unique_ptr<Ldlt> ldlt_; // Eigen's solvers cannot be copied nor moved
  bool analysed_ = false;
  std::size_t analyses_ = 0, factorizations_ = 0, interior_failures_ = 0;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SPECTRAL_SHIFT_INVERT_EIGENSOLVER_H
