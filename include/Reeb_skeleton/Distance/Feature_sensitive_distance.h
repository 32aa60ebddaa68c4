// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The feature-sensitive (fs) metric of Lai, Zhou, Hu, Wallner and Pottmann
// 2007 (SPEC 4.1) as a distance policy: geodesic distance on the image
// manifold x -> (x, w n(x)) in R^6, by fast marching on the mesh's triangles.

#ifndef REEB_SKELETON_DISTANCE_FEATURE_SENSITIVE_DISTANCE_H
#define REEB_SKELETON_DISTANCE_FEATURE_SENSITIVE_DISTANCE_H

#include <Reeb_skeleton/Features/internal/fs_embedding.h>
#include <Reeb_skeleton/Features/internal/fs_fast_marching.h>
#include <Reeb_skeleton/internal/Graph_distances.h>
#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/internal/Triangle_arrays.h>
#include <Reeb_skeleton/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <memory>
#include <mutex>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonDistance
/// Model of `VertexDistancePolicy`: the feature-sensitive distance, i.e. the
/// geodesic distance of the surface's image `(x, W n(x))` in R^6, where `n`
/// is the unit normal estimated at scale `normal_scale` and
/// `W = fs_weight * unit` (the paper's `w` for the model scaled to the unit
/// cube; the unit is the diameter of the smallest ball about the area
/// centroid holding the mesh, which does not change under rotation).
/// An edge measures `sqrt(|dx|^2 + W^2 |dn|^2)`: distances across features
/// are longer, on flat parts they are Euclidean geodesics.  Values are in the
/// input's length unit; with `fs_weight(0)` this is a fast-marching geodesic
/// distance in R^3.
///
/// Computed by fast marching on the triangles mapped to R^6 (each is a flat
/// triangle with its three fs edge lengths, see
/// `Features/internal/fs_fast_marching.h`); bounded queries stop at `radius`
/// (vertices beyond it get +infinity).  Invariant under rigid motion and
/// uniform scale (distances scale with the model), deterministic, identical
/// on every mesh type for the same vertex numbering.
///
/// Named parameters of the constructor:
/// - `fs_weight`: `w`, relative to the unit length (default 0.05; the paper
///   uses 0.03 - 0.2, smaller for models with many small features);
/// - `normal_scale`: `epsilon`, the radius of the normal estimation relative
///   to the unit length (default 0: the angle-weighted normal of the
///   vertex's faces; a noisy scan needs about its noise wavelength, e.g. 0.01);
/// - `reference_length`: the unit length in input units (default: the ball
///   diameter above);
/// - `vertex_point_map`.
///
/// The object keeps a pointer to `tm`, which must outlive it and stay
/// unchanged.  Copies share the per-mesh data; queries are serialised.
template <class TriangleMesh>
class Feature_sensitive_distance
{
public:
  typedef Index index;

  static double default_weight() { return 0.05; }

  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Feature_sensitive_distance(const TriangleMesh& tm,
                                      const NamedParameters& np = parameters::default_values())
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    typedef typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type Traits;
    auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                get_const_property_map(CGAL::vertex_point, tm));
    setup(std::make_shared<const Mesh_arrays>(
            make_mesh_arrays(tm, vpm, CGAL::get_initialized_vertex_index_map(tm),
                             choose_parameter<Traits>(get_parameter(np, CGAL::internal_np::geom_traits)))),
          np);
  }

  /// Reuses arrays already built from `tm` with its default vertex index map;
  /// `np` as for the other constructor (its `vertex_point_map` is not used).
  template <class NamedParameters = parameters::Default_named_parameters>
  Feature_sensitive_distance(const TriangleMesh&, std::shared_ptr<const Mesh_arrays> arrays,
                             const NamedParameters& np = parameters::default_values())
  {
    setup(std::move(arrays), np);
  }

  /// `VertexDistancePolicy`: distances by vertex index (of the default
  /// vertex index map), +infinity beyond `radius` and in components without source.
  void operator()(const std::vector<Index>& sources, std::vector<double>& d,
                  double radius = internal::infinity()) const
  {
    std::lock_guard<std::mutex> lock(data_->mutex);
    data_->marcher.run(sources, radius * data_->arrays->scale); // to the arrays' unit
    d.assign(data_->triangles.number_of_vertices, internal::infinity());
    // The marcher runs in the arrays' normalised unit (exact power of two).
    const double to_input = 1. / data_->arrays->scale;
    for(index v : data_->marcher.touched())
      if(data_->marcher.accepted(v)) d[v] = data_->marcher.distance()[v] * to_input;
  }

  double weight() const { return data_->embedding.weight; }
  /// The unit length `w` is relative to, in input units.
  double unit_length() const { return data_->embedding.unit / data_->arrays->scale; }
  /// `W = w * unit`, the weight of the normals in input units.
  double normal_weight() const { return data_->embedding.normal_weight() / data_->arrays->scale; }
  /// The estimated unit normals, by vertex index.
  const std::vector<internal::Vec3>& normals() const { return data_->embedding.normal; }
  /// fs length of each edge (by edge id of `arrays()`), in the arrays' unit.
  const std::vector<double>& edge_lengths() const { return data_->length; }
  const Mesh_arrays& arrays() const { return *data_->arrays; }
  const std::shared_ptr<const Mesh_arrays>& shared_arrays() const { return data_->arrays; }
  const internal::Triangle_arrays& triangles() const { return data_->triangles; }
  /// In the arrays' unit (`Mesh_arrays::scale` times the input's).
  const internal::Fs_embedding& embedding() const { return data_->embedding; }

private:
  struct Data
  {
    Data(std::shared_ptr<const Mesh_arrays> a, internal::Triangle_arrays t, internal::Fs_embedding e)
      : arrays(std::move(a)), triangles(std::move(t)), embedding(std::move(e)),
        length(internal::fs_edge_lengths(*arrays, embedding)), fans(triangles, length), marcher(fans)
    {}
    std::shared_ptr<const Mesh_arrays> arrays;
    internal::Triangle_arrays triangles;
    internal::Fs_embedding embedding;
    std::vector<double> length;
    internal::Fs_fans fans;
    internal::Fs_marcher marcher; // refers to `fans`: Data never moves
    std::mutex mutex;
  };

  template <class NamedParameters>
  void setup(std::shared_ptr<const Mesh_arrays> arrays, const NamedParameters& np)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    const double w = choose_parameter(get_parameter(np, internal_np::fs_weight), default_weight());
    const double eps = choose_parameter(get_parameter(np, internal_np::normal_scale), 0.);
    const double unit = choose_parameter(get_parameter(np, internal_np::reference_length), -1.);
    internal::Triangle_arrays t = internal::make_triangle_arrays(*arrays);
    internal::Fs_embedding e = internal::make_fs_embedding(*arrays, t, w, eps, unit);
    data_ = std::make_shared<Data>(std::move(arrays), std::move(t), std::move(e));
  }

  std::shared_ptr<Data> data_;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_DISTANCE_FEATURE_SENSITIVE_DISTANCE_H
