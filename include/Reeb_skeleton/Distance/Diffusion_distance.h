// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef REEB_SKELETON_DISTANCE_DIFFUSION_DISTANCE_H
#define REEB_SKELETON_DISTANCE_DIFFUSION_DISTANCE_H

#include <Reeb_skeleton/Spectral/Diffusion_embedding.h>
#include <Reeb_skeleton/Spectral/Laplace_beltrami_spectrum.h>
#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/internal/Graph_distances.h>
#include <Reeb_skeleton/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

namespace Reeb_skeleton {

namespace internal {

/// The spectral options named in `np` (defaults of `Spectrum_options`).
template <class NamedParameters>
Spectrum_options spectrum_options(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Spectrum_options o;
  o.number_of_eigenpairs = choose_parameter(get_parameter(np, internal_np::number_of_eigenpairs), o.number_of_eigenpairs);
  o.spectral_shift = choose_parameter(get_parameter(np, internal_np::spectral_shift), o.spectral_shift);
  o.triangulation = choose_parameter(get_parameter(np, internal_np::laplacian_triangulation), o.triangulation);
  o.warm_start = choose_parameter(get_parameter(np, internal_np::warm_start), o.warm_start);
  return o;
}

/// The diffusion options named in `np`: `diffusion_time_index` (K) and
/// `diffusion_time_range` (a `std::pair<double, double>` (t1, t2); an end
/// <= 0 keeps its default).
template <class NamedParameters>
Diffusion_options diffusion_options(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Diffusion_options o;
  o.time_index = choose_parameter(get_parameter(np, internal_np::diffusion_time_index), o.time_index);
  const std::pair<double, double> range =
    choose_parameter(get_parameter(np, internal_np::diffusion_time_range), std::make_pair(0., 0.));
  o.t1 = range.first > 0. ? range.first : 0.;
  o.t2 = range.second > 0. ? range.second : 0.;
  return o;
}

} // namespace internal

/// \ingroup PkgReebSkeletonDistance
/// Model of `VertexDistancePolicy`: the diffusion distance of SPEC 3.2,
/// integrated over log t on [t1, t2],
///
///   D(x, y) = A sqrt( int_{t1}^{t2} sum_i e^{-lambda_i t} (phi_i(x) - phi_i(y))^2 d(log t) ),
///
/// from the smallest `number_of_eigenpairs` eigenpairs of the cotangent
/// Laplace-Beltrami operator of each connected component (`A` its area, so
/// that `D` is a length and scales with the mesh; see `Diffusion_embedding`).
/// `D` is a metric (a Euclidean distance between spectral coordinates); it
/// is smooth and insensitive to small topological noise (a short cut or a
/// thin bridge changes it little), which is why the kinematic Reeb graph
/// uses it.  Open meshes get natural boundary conditions.
///
/// The constructor computes the eigenpairs (about 1 s for 100 of them at 8k
/// vertices); a query from `s` sources costs O(n k s) at most, less with a
/// radius or several sources (partial sums stop early).  Values at the
/// sources are exactly 0; +infinity on components without a source, and
/// beyond `radius`.
///
/// Named parameters of the constructor: `vertex_point_map`,
/// `number_of_eigenpairs` (default 100), `spectral_shift` (0.01),
/// `laplacian_triangulation` (`Laplacian_triangulation::intrinsic_delaunay`),
/// `diffusion_time_index` (K = 100) and `diffusion_time_range`
/// (`std::pair<double, double>`, absolute times overriding t1 and t2, in
/// the input's squared length unit).
///
/// Units: the eigenpairs are computed on the normalised arrays
/// (`Mesh_arrays::scale`), where the factorisation is well conditioned at
/// any input scale; distances, radii and times are in the input's unit.
///
/// Copies share the spectrum.
template <class TriangleMesh>
class Diffusion_distance
{
public:
  typedef Index index;

  /// Copies the mesh's connectivity and points and computes its spectrum.
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Diffusion_distance(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    typedef typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type Traits;
    auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                get_const_property_map(CGAL::vertex_point, tm));
    const Mesh_arrays a = make_mesh_arrays(tm, vpm, CGAL::get_initialized_vertex_index_map(tm),
                                           choose_parameter<Traits>(get_parameter(np, CGAL::internal_np::geom_traits)));
    init(a, internal::spectrum_options(np), internal::diffusion_options(np));
  }

  /// Shares arrays built from `tm` with its default vertex index map
  /// (e.g. `Indexed_mesh::shared_arrays()`).
  template <class NamedParameters = parameters::Default_named_parameters>
  Diffusion_distance(const TriangleMesh&, std::shared_ptr<const Mesh_arrays> arrays,
                     const NamedParameters& np = parameters::default_values())
  {
    init(*arrays, internal::spectrum_options(np), internal::diffusion_options(np));
  }

  /// Uses a spectrum already computed for `tm` (e.g. the current frame of a
  /// sequence, updated in place by its owner between frames).
  Diffusion_distance(const TriangleMesh&, std::shared_ptr<const Laplace_beltrami_spectrum> spectrum,
                     const Diffusion_options& options = Diffusion_options())
    : spectrum_(std::move(spectrum)), embedding_(std::make_shared<const Diffusion_embedding>(*spectrum_, options))
  {}

  /// `VertexDistancePolicy`.
  void operator()(const std::vector<Index>& sources, std::vector<double>& d,
                  double radius = internal::infinity()) const
  {
    const Diffusion_embedding& e = *embedding_;
    const index nc = e.number_of_components();
    d.assign(std::size_t(e.number_of_vertices()), internal::infinity());
    // Sources per component, deduplicated and sorted (the result does not
    // depend on their order).
    std::vector<std::vector<index> > by_component((std::size_t(nc)));
    for(index s : sources) by_component[e.component(s)].push_back(s);
    for(auto& s : by_component) {
      std::sort(s.begin(), s.end());
      s.erase(std::unique(s.begin(), s.end()), s.end());
    }
    // The embedding is in the spectrum's normalised unit (Mesh_arrays::scale):
    // the radius comes in from the input's unit, distances go back to it
    // (exactly: the scale is a power of two).
    const double scale = e.scale(), unit = 1. / scale;
    const double r2 = (radius * scale) * (radius * scale);
    for(index c = 0; c < nc; ++c) {
      const std::vector<index>& s = by_component[c];
      if(s.empty()) continue;
      for(index v : e.vertices_of_component(c)) {
        double best = r2;
        for(index x : s) best = (std::min)(best, e.squared_distance(v, x, best));
        if(best < r2) d[v] = std::sqrt(best) * unit;
      }
      for(index x : s) d[x] = 0.;
    }
  }

  /// The spectrum the distances were computed from.  For a distance built
  /// on a spectrum that its owner updates (the frames of a sequence), this is
  /// the updated one; the distances stay those of the construction.
  const Laplace_beltrami_spectrum& spectrum() const { return *spectrum_; }
  const std::shared_ptr<const Laplace_beltrami_spectrum>& shared_spectrum() const { return spectrum_; }
  /// In the spectrum's normalised unit (see `Diffusion_embedding`).
  const Diffusion_embedding& embedding() const { return *embedding_; }
  /// The time range [t1, t2] of component `c`, in the input's squared length unit.
  double t1(index c) const { return embedding_->t1(c) / embedding_->scale() / embedding_->scale(); }
  double t2(index c) const { return embedding_->t2(c) / embedding_->scale() / embedding_->scale(); }

private:
  void init(const Mesh_arrays& a, const Spectrum_options& so, const Diffusion_options& dof)
  {
    std::vector<index> component;
    const index nc = connected_components(a, component);
    spectrum_ = std::make_shared<const Laplace_beltrami_spectrum>(a, std::move(component), nc, so);
    embedding_ = std::make_shared<const Diffusion_embedding>(*spectrum_, dof);
  }

  std::shared_ptr<const Laplace_beltrami_spectrum> spectrum_;
  std::shared_ptr<const Diffusion_embedding> embedding_;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_DISTANCE_DIFFUSION_DISTANCE_H
