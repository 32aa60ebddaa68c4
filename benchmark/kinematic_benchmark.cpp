// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The kinematic Reeb graph on the mesh sequences of the shared collection,
// in the layout of the paper's Table 1 (model, vertices, frames, regions,
// time per frame, whole sequence), against, in the same run and on the same
// matrices (the first frame's cotangent Laplacian, same k, shift, basis,
// tolerance and start vector):
// - a bare Spectra shift-invert solve whose operator factors S - sigma M
//   with Eigen's SimplicialLDLT from scratch ("bare_ldlt");
// - Spectra's default operator, SymShiftInvert, which factors with SparseLU
//   ("sparselu");
// - our solver as the package runs it ("ours": shifted inside the wanted
//   spectrum, at 0.4 of Weyl's estimate of lambda_k, checked by inertia)
//   and about the bare solves' negative shift ("ours_negative_shift").
//
//   kinematic_benchmark [SHARED_DATA_DIR] [--quick]
//
// Goals (issue 11): the whole per-frame pipeline (Laplacian, eigenpairs,
// feature points, mu, graph, refinement) within 1.5x the bare SimplicialLDLT
// solve; our eigen solve no slower than the SparseLU default; later frames
// of a sequence cheaper than the first (the symbolic factorisation is kept;
// the warm start answers a frame whose previous frame's eigenpairs are
// still converged).
// Paper (Intel Core i3 M350, 2.23 GHz): horse 8,431 vertices, 47 frames,
// 26 regions, 181 s (3.85 s per frame); cat 7,207, 10, 20, 34 s.
//
// Prints JSON lines:
//   {"bench":"kinematic_solve","model":...,"solver":"ours|ours_negative_shift|bare_ldlt|sparselu","seconds":...,"restarts":...}
//   {"bench":"kinematic_frame","model":...,"frame":...,"eigenpairs":...,"warm":...,"analyses_so_far":...,
//    "interior_failures_so_far":...}
//   {"bench":"kinematic","model":...,"vertices":...,"frames":...,"regions":...,"time_per_frame":...,
//    "whole_sequence":...,"whole_sequence_wall":..., "pipeline_over_bare_ldlt":..., "ours_over_sparselu":...,
//    "later_over_first_eigenpairs":..., "warm_frames":..., "paper_time_per_frame":...}
//   {"bench":"kinematic_held","model":...,"frames":4,"warm_frames":...,"later_over_first_eigenpairs":...}
//   (the first frame and three copies moved by 1e-11 of the size: the warm start's case)
// then the table.  Every solve time is the best of two runs; single-threaded.
// Times are the process's CPU seconds (`clock_gettime(CLOCK_PROCESS_CPUTIME_ID)`):
// on a machine shared with other jobs, wall-clock ratios between stages
// measured a minute apart mean little; the whole sequence's wall time is
// printed too ("whole_sequence_wall").

#include "benchmark_support.h"

#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/Spectral/Cotangent_laplacian.h>
#include <Reeb_skeleton/Spectral/Shift_invert_eigensolver.h>
#include <Reeb_skeleton/kinematic_reeb_graph.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/SparseCholesky>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <string>
#include <memory>
#include <vector>

namespace {

namespace RS = Reeb_skeleton;
namespace B = Reeb_skeleton::benchmark;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Eigen::SparseMatrix<double> Sparse;

const std::size_t k = 100;
const double tolerance = 1e-10;

double cpu_seconds()
{
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Spectra operator (S - sigma M)^-1 with a fresh SimplicialLDLT: what a user
// of Spectra writes without the package.
struct Bare_ldlt_op
{
  typedef double Scalar;
  const Sparse* S;
  const Sparse* M;
  Eigen::SimplicialLDLT<Sparse> ldlt;
  Eigen::Index rows() const { return S->rows(); }
  Eigen::Index cols() const { return S->cols(); }
  void set_shift(double sigma)
  {
    const Sparse A = *S - sigma * *M;
    ldlt.compute(A);
  }
  void perform_op(const double* x, double* y) const
  {
    Eigen::Map<const Eigen::VectorXd> xv(x, rows());
    Eigen::Map<Eigen::VectorXd>(y, rows()) = ldlt.solve(xv);
  }
};

template <class Op, class BOp>
std::pair<double, std::size_t> spectra_solve(Op& op, BOp& bop, double sigma, Eigen::Index n)
{
  const double t = cpu_seconds();
  Spectra::SymGEigsShiftSolver<Op, BOp, Spectra::GEigsMode::ShiftInvert> eigs(op, bop, Eigen::Index(k),
                                                                               Eigen::Index(2 * k + 1), sigma);
  const Eigen::VectorXd start = RS::internal::lanczos_start_vector(n);
  eigs.init(start.data());
  eigs.compute(Spectra::SortRule::LargestMagn, 1000, tolerance, Spectra::SortRule::SmallestAlge);
  return {cpu_seconds() - t, std::size_t(eigs.num_iterations())};
}

void solve_line(const std::string& model, const char* solver, double seconds, std::size_t restarts)
{
  std::printf("{\"bench\":\"kinematic_solve\",\"model\":\"%s\",\"solver\":\"%s\",\"seconds\":%.4f,\"restarts\":%zu}\n",
              model.c_str(), solver, seconds, restarts);
  std::fflush(stdout);
}

// The eigen solve of every frame of `frames` as kinematic_reeb_graph_sequence
// does it (every pattern first, warm start on); `first` the first frame's
// CPU seconds, `later` the mean of the others', `warm` the frames answered
// by the warm start.
void eigen_per_frame(const std::string& model, const std::vector<Mesh>& frames, double& first, double& later,
                     std::size_t& warm)
{
  std::vector<std::unique_ptr<const RS::Indexed_mesh<Mesh> > > im;
  for(const Mesh& m : frames) im.emplace_back(new RS::Indexed_mesh<Mesh>(m));
  RS::Spectrum_options options;
  options.warm_start = true;
  RS::Laplace_beltrami_spectrum spectrum(im[0]->components(), im[0]->number_of_components(),
                                         im[0]->number_of_vertices(), options);
  for(const auto& m : im) spectrum.include_pattern(m->arrays());
  first = later = 0.;
  warm = 0;
  for(std::size_t f = 0; f < frames.size(); ++f) {
    const std::size_t warm_before = spectrum.number_of_warm_solves() + spectrum.number_of_reused_solves();
    const double t = cpu_seconds();
    spectrum.update(im[f]->arrays());
    const double eigen = cpu_seconds() - t;
    const bool was_warm = spectrum.number_of_warm_solves() + spectrum.number_of_reused_solves() > warm_before;
    warm += was_warm ? 1 : 0;
    std::printf("{\"bench\":\"kinematic_frame\",\"model\":\"%s\",\"frame\":%zu,\"eigenpairs\":%.4f,"
                "\"warm\":%s,\"analyses_so_far\":%zu,\"interior_failures_so_far\":%zu}\n",
                model.c_str(), f, eigen, was_warm ? "true" : "false", spectrum.number_of_analyses(),
                spectrum.number_of_interior_failures());
    if(f == 0) first = eigen;
    else later += eigen / double(frames.size() - 1);
  }
}

struct Row
{
  std::string model;
  std::size_t vertices = 0, frames = 0, regions = 0, warm = 0;
  double per_frame = 0., whole = 0., whole_wall = 0., pipeline = 0., bare = 0., sparselu = 0., ours = 0., ours_negative = 0., first = 0.,
         later = 0.;
  double paper = 0.;
};

} // namespace

int main(int argc, char** argv)
{
  std::string dir = REEB_SKELETON_SHARED_DIR;
  bool quick = false;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--quick") quick = true;
    else dir = a;
  }
  B::print_build_line();
  struct Sequence { std::string model, folder; double paper; };
  const std::vector<Sequence> sequences = {{"horse_gallop", dir + "/sequences/horse_gallop", 181. / 47.},
                                           {"cat_poses", dir + "/sequences/cat_poses", 34. / 10.}};
  std::vector<Row> rows;
  for(const Sequence& q : sequences) {
    std::vector<std::string> files = B::mesh_files_in(q.folder, false);
    // The cat's reference pose first, as the reference frame.
    std::stable_partition(files.begin(), files.end(), [](const std::string& f) { return f.find("ref") != std::string::npos; });
    if(files.empty()) continue;
    if(quick && files.size() > 3) files.resize(3);
    std::vector<Mesh> frames(files.size());
    for(std::size_t f = 0; f < files.size(); ++f) RS::IO::read_mesh(q.folder + "/" + files[f], frames[f]);

    Row row;
    row.model = q.model;
    row.vertices = num_vertices(frames[0]);
    row.frames = frames.size();
    row.paper = q.paper;

    // The whole sequence.
    {
      const auto wall = std::chrono::steady_clock::now();
      const double t = cpu_seconds();
      const RS::Kinematic_sequence_result<Mesh> s = RS::kinematic_reeb_graph_sequence(frames);
      row.whole = cpu_seconds() - t;
      row.whole_wall = B::seconds_since(wall);
      row.per_frame = row.whole / double(frames.size());
      row.regions = num_vertices(s.sequence.skeleton);
    }

    // The eigen solve of every frame as the sequence does it: every pattern
    // first, then per frame one numeric factorisation and one Lanczos run,
    // or the warm start from the previous frame when it passes.
    eigen_per_frame(q.model, frames, row.first, row.later, row.warm);

    // A held pose: the first frame and three copies whose coordinates moved
    // by 1e-11 of the size (an exporter's rounding), where the warm start
    // applies.  Not a shared sequence: what the warm start is worth when it
    // is used.
    {
      std::vector<Mesh> held(4, frames[0]);
      double size = 0.;
      for(auto v : vertices(frames[0])) size = (std::max)(size, std::abs(frames[0].point(v).x()));
      unsigned z = 12345u;
      for(std::size_t f = 1; f < held.size(); ++f)
        for(auto v : vertices(held[f])) {
          const K::Point_3 p = held[f].point(v);
          auto jitter = [&] { z = z * 1664525u + 1013904223u; return 1e-11 * size * (double(z >> 8) / 16777216. - 0.5); };
          const double dx = jitter(), dy = jitter(), dz = jitter();
          held[f].point(v) = K::Point_3(p.x() + dx, p.y() + dy, p.z() + dz);
        }
      double first = 0., later = 0.;
      std::size_t warm = 0;
      eigen_per_frame(q.model + "_held", held, first, later, warm);
      std::printf("{\"bench\":\"kinematic_held\",\"model\":\"%s\",\"frames\":%zu,\"warm_frames\":%zu,"
                  "\"first_frame_eigenpairs\":%.4f,\"later_frames_eigenpairs\":%.4f,\"later_over_first_eigenpairs\":%.3f}\n",
                  q.model.c_str(), held.size(), warm, first, later, later / first);
      std::fflush(stdout);
    }

    // The first frame alone through the method: the per-frame pipeline.
    row.pipeline = 1e300;
    for(int rep = 0; rep < 2; ++rep) {
      const double t = cpu_seconds();
      const RS::Skeleton_result<Mesh> r = RS::kinematic_reeb_graph(frames[0]);
      row.pipeline = (std::min)(row.pipeline, cpu_seconds() - t);
    }

    // The eigen solves on the first frame's matrices.
    const RS::Indexed_mesh<Mesh> mesh(frames[0]);
    const RS::Cotangent_laplacian L = RS::cotangent_laplacians(mesh.arrays(), mesh.components(),
                                                              mesh.number_of_components())[0];
    const double sigma = -0.01 / L.area;
    Sparse M(L.mass.size(), L.mass.size());
    M.reserve(Eigen::VectorXi::Constant(L.mass.size(), 1));
    for(Eigen::Index i = 0; i < L.mass.size(); ++i) M.insert(i, i) = L.mass[i];
    M.makeCompressed();
    row.bare = row.sparselu = row.ours = row.ours_negative = 1e300;
    for(int rep = 0; rep < 2; ++rep) {
      {
        Bare_ldlt_op op{&L.stiffness, &M, {}};
        Spectra::SparseSymMatProd<double> bop(M);
        const auto r = spectra_solve(op, bop, sigma, L.stiffness.rows());
        row.bare = (std::min)(row.bare, r.first);
        if(rep == 1) solve_line(q.model, "bare_ldlt", row.bare, r.second);
      }
      {
        Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse> op(L.stiffness, M);
        Spectra::SparseSymMatProd<double> bop(M);
        const auto r = spectra_solve(op, bop, sigma, L.stiffness.rows());
        row.sparselu = (std::min)(row.sparselu, r.first);
        if(rep == 1) solve_line(q.model, "sparselu", row.sparselu, r.second);
      }
      {
        // As the package solves: shifted inside the spectrum, at a fraction
        // of Weyl's estimate of lambda_k (as Laplace_beltrami_spectrum; the
        // shared sequences are closed: no boundary term).
        const double t = cpu_seconds();
        RS::Shift_invert_eigensolver solver;
        const RS::Eigenpairs e = solver.solve(L.stiffness, L.mass, sigma, k, RS::internal::weyl_estimate(k, L.area, 0.));
        row.ours = (std::min)(row.ours, cpu_seconds() - t);
        if(rep == 1) solve_line(q.model, "ours", row.ours, e.restarts);
      }
      {
        // The same solver about the negative shift sigma (the bare solves' shift).
        const double t = cpu_seconds();
        RS::Shift_invert_eigensolver solver;
        const RS::Eigenpairs e = solver.solve(L.stiffness, L.mass, sigma, k);
        row.ours_negative = (std::min)(row.ours_negative, cpu_seconds() - t);
        if(rep == 1) solve_line(q.model, "ours_negative_shift", row.ours_negative, e.restarts);
      }
    }
    std::printf("{\"bench\":\"kinematic\",\"model\":\"%s\",\"vertices\":%zu,\"frames\":%zu,\"regions\":%zu,"
                "\"time_per_frame\":%.3f,\"whole_sequence\":%.3f,\"whole_sequence_wall\":%.3f,\"pipeline_one_frame\":%.3f,\"bare_ldlt\":%.3f,"
                "\"sparselu\":%.3f,\"ours\":%.3f,\"ours_negative_shift\":%.3f,\"pipeline_over_bare_ldlt\":%.3f,\"ours_over_sparselu\":%.3f,"
                "\"first_frame_eigenpairs\":%.3f,\"later_frames_eigenpairs\":%.3f,\"later_over_first_eigenpairs\":%.3f,"
                "\"warm_frames\":%zu,\"paper_time_per_frame\":%.2f}\n",
                row.model.c_str(), row.vertices, row.frames, row.regions, row.per_frame, row.whole, row.whole_wall, row.pipeline,
                row.bare, row.sparselu, row.ours, row.ours_negative, row.pipeline / row.bare, row.ours / row.sparselu, row.first, row.later,
                row.later / row.first, row.warm, row.paper);
    std::fflush(stdout);
    rows.push_back(row);
  }
  if(rows.empty()) {
    std::printf("{\"bench\":\"kinematic\",\"error\":\"no sequence under %s\"}\n", B::json_escape(dir).c_str());
    return 0;
  }
  std::printf("\n| model | vertices | frames | regions | time per frame (s) | whole sequence (s) | paper per frame (s) |"
              " one frame alone (s) | bare LDLT solve (s) | SparseLU solve (s) | our solve (s) | later / first eigen solve |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for(const Row& r : rows)
    std::printf("| %s | %zu | %zu | %zu | %.2f | %.1f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n", r.model.c_str(),
                r.vertices, r.frames, r.regions, r.per_frame, r.whole, r.paper, r.pipeline, r.bare, r.sparselu, r.ours,
                r.later / r.first);
  return 0;
}
