// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Laplace-Beltrami operator of a triangle mesh as the generalised
// eigenproblem S phi = lambda M phi: the cotangent stiffness matrix S (the
// P1 finite-element Dirichlet energy, Pinkall and Polthier 1993) and the
// lumped mixed-Voronoi mass matrix M (Meyer, Desbrun, Schroeder, Barr 2002),
// one pair per connected component.

#ifndef REEB_SKELETON_SPECTRAL_COTANGENT_LAPLACIAN_H
#define REEB_SKELETON_SPECTRAL_COTANGENT_LAPLACIAN_H

#include <Reeb_skeleton/Spectral/internal/Intrinsic_triangulation.h>
#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/internal/Triangle_arrays.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <cstddef>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonSpectral
/// On which triangulation the cotangent weights are computed.
enum class Laplacian_triangulation {
  /// The input's triangles as they are: weights may be negative (obtuse
  /// triangles) or very large (needles); the matrix stays positive
  /// semi-definite but the spectrum can be far from the surface's.
  input,
  /// The intrinsic Delaunay triangulation of the same surface, by edge flips
  /// on edge lengths (Fisher et al. 2007): same metric and area, all weights
  /// >= 0.  Nothing changes on a mesh that is already Delaunay.  Default.
  intrinsic_delaunay
};

/// \ingroup PkgReebSkeletonSpectral
/// Stiffness and mass matrices of one connected component, on its local
/// vertex numbering: local vertex `i` is the mesh's vertex index `vertices[i]`
/// (increasing).  In the unit of the arrays' points (`Mesh_arrays::scale`
/// times the input's for `make_mesh_arrays()`): the mass and area are
/// squared lengths, the stiffness is scale-free.
struct Cotangent_laplacian
{
  std::vector<Index> vertices;            ///< local -> vertex index
  Eigen::SparseMatrix<double> stiffness;  ///< S: symmetric, both triangles stored; S 1 = 0
  Eigen::VectorXd mass;                   ///< diagonal of M (mixed Voronoi areas), > 0
  double area = 0.;                       ///< of the component (= mass.sum())
  std::size_t flips = 0;                  ///< intrinsic Delaunay flips done on the whole mesh
  bool delaunay = true;                   ///< false if the flip budget ran out
  double mollification = 0.;              ///< length added to every edge to keep triangles strict
};

namespace internal {

/// Mixed Voronoi area of the three corners of a triangle of side lengths
/// `l[i]` (side i opposite corner i), and its cotangents.
inline void corner_areas(const double l[3], double twice_area, double cot[3], double area[3])
{
  const double A = 0.5 * twice_area;
  bool obtuse = false;
  for(int i = 0; i < 3; ++i) {
    const double a = l[i], b = l[(i + 1) % 3], c = l[(i + 2) % 3];
    cot[i] = (b * b + c * c - a * a) / (2. * twice_area);
    obtuse = obtuse || cot[i] < 0.;
  }
  for(int i = 0; i < 3; ++i) {
    if(!obtuse) {
      // Voronoi area of corner i: (|e_b|^2 cot(b) + |e_c|^2 cot(c)) / 8, the
      // sides from corner i being l[c] (opposite b) and l[b] (opposite c).
      const int b = (i + 1) % 3, c = (i + 2) % 3;
      area[i] = (l[c] * l[c] * cot[c] + l[b] * l[b] * cot[b]) / 8.;
    } else {
      area[i] = cot[i] < 0. ? A / 2. : A / 4.;
    }
  }
}

} // namespace internal

/// \ingroup PkgReebSkeletonSpectral
/// The cotangent Laplacian of every connected component of `a` (real
/// triangles only: a boundary gets natural, i.e. Neumann, conditions), in the
/// order of `component` (components numbered from 0 to `number_of_components - 1`).
///
/// Degenerate triangles: lengths that fail the strict triangle inequality by
/// less than `1e-8` times the mean edge length are mollified (every length
/// grows by the same small amount, Sharp and Crane 2020), so that every
/// cotangent is finite.  With `intrinsic_delaunay`, the edge flips stop after
/// `10 * number of edges` flips (`delaunay` is then false; never seen on a
/// real mesh).
///
/// The stiffness pattern always holds the input's edges (with zero value where
/// a flip removed one) plus the edges flips created, so that frames of a
/// sequence share a pattern as much as possible (`Shift_invert_eigensolver`
/// reuses its symbolic factorisation across them).
inline std::vector<Cotangent_laplacian>
cotangent_laplacians(const Mesh_arrays& a, const std::vector<Index>& component, Index number_of_components,
                     Laplacian_triangulation mode = Laplacian_triangulation::intrinsic_delaunay)
{
  typedef Index index;
  typedef Eigen::Triplet<double> T;
  const internal::Triangle_arrays t = internal::make_triangle_arrays(a);
  internal::Intrinsic_triangulation it = internal::make_intrinsic_triangulation(t, a.point);

  double mean = 0.;
  for(double l : it.length) mean += l;
  if(!it.length.empty()) mean /= double(it.length.size());
  internal::mollify(it, 1e-8 * mean);

  std::vector<Cotangent_laplacian> out(number_of_components);
  bool delaunay = true;
  if(mode == Laplacian_triangulation::intrinsic_delaunay)
    delaunay = internal::make_delaunay(it, 10 * std::size_t(t.number_of_edges));

  // Local numbering: by increasing vertex index within each component.
  const index n = a.number_of_real_vertices;
  std::vector<index> local(n);
  for(index v = 0; v < n; ++v) {
    Cotangent_laplacian& c = out[component[v]];
    local[v] = index(c.vertices.size());
    c.vertices.push_back(v);
  }
  std::vector<std::vector<T> > triplets(number_of_components);
  for(index c = 0; c < number_of_components; ++c) {
    out[c].mass = Eigen::VectorXd::Zero(Eigen::Index(out[c].vertices.size()));
    out[c].flips = it.flips;
    out[c].delaunay = delaunay;
    out[c].mollification = it.mollification;
  }
  // The input's edges, with value 0: the pattern of every frame contains them.
  for(index v = 0; v < n; ++v)
    for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
      const index u = a.target[*h];
      if(!a.is_virtual(u)) triplets[component[v]].emplace_back(local[u], local[v], 0.);
    }
  for(index f = 0; f < it.number_of_faces(); ++f) {
    // Corner i is tail[3f + i]; the side opposite it is slot 3f + (i + 1) % 3.
    double l[3], cot[3], area[3];
    index corner[3];
    for(int i = 0; i < 3; ++i) {
      l[i] = it.length[3 * f + (i + 1) % 3];
      corner[i] = it.tail[3 * f + i];
    }
    const double twice = internal::Intrinsic_triangulation::twice_area(l[0], l[1], l[2]);
    internal::corner_areas(l, twice, cot, area);
    const index c = component[corner[0]];
    Cotangent_laplacian& cl = out[c];
    for(int i = 0; i < 3; ++i) {
      cl.mass[local[corner[i]]] += area[i];
      const index p = local[corner[(i + 1) % 3]], q = local[corner[(i + 2) % 3]];
      const double w = 0.5 * cot[i];
      triplets[c].emplace_back(p, q, -w);
      triplets[c].emplace_back(q, p, -w);
      triplets[c].emplace_back(p, p, w);
      triplets[c].emplace_back(q, q, w);
    }
  }
  for(index c = 0; c < number_of_components; ++c) {
    Cotangent_laplacian& cl = out[c];
    const Eigen::Index m = Eigen::Index(cl.vertices.size());
    cl.stiffness.resize(m, m);
    cl.stiffness.setFromTriplets(triplets[c].begin(), triplets[c].end());
    cl.area = cl.mass.sum();
  }
  return out;
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SPECTRAL_COTANGENT_LAPLACIAN_H
