// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Mathematical morphology on sets of faces (Lai et al. 2007, section III-B;
// SPEC 4.4), with the topological disk (the faces around a vertex) as
// structuring element.

#ifndef REEB_SKELETON_FEATURES_FACE_MORPHOLOGY_H
#define REEB_SKELETON_FEATURES_FACE_MORPHOLOGY_H

#include <Reeb_skeleton/Features/internal/face_sets.h>
#include <Reeb_skeleton/Features/internal/face_table.h>
#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/internal/Triangle_arrays.h>
#include <Reeb_skeleton/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// Runs `op(arrays, triangles, face table, set)` on the selection `is_selected` of `tm` and writes it back.
template <class TriangleMesh, class IsSelectedMap, class NamedParameters, class Op>
void on_face_selection(const TriangleMesh& tm, IsSelectedMap is_selected, const NamedParameters& np, Op op)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tm));
  auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const Mesh_arrays a = make_mesh_arrays(tm, vpm, vim);
  const Triangle_arrays t = make_triangle_arrays(a);
  const auto table = face_table(tm, vim, t);
  Face_set s(t.number_of_faces());
  for(std::size_t f = 0; f < table.size(); ++f) s[f] = bool(get(is_selected, table[f]));
  op(a, t, table, s);
  for(std::size_t f = 0; f < table.size(); ++f) put(is_selected, table[f], bool(s[f]));
}

} // namespace internal

/// \ingroup PkgReebSkeletonFeatures
/// Dilation, `k` times: selects every face that shares a vertex with a
/// selected face.  Same result as `CGAL::expand_face_selection(selection, tm,
/// k, is_selected, out)` (tested on random selections), without descriptor sets.
/// `is_selected`: a read-write face property map of `bool`.
template <class TriangleMesh, class IsSelectedMap>
void dilate_face_selection(const TriangleMesh& tm, IsSelectedMap is_selected, unsigned k = 1)
{
  internal::on_face_selection(tm, is_selected, parameters::default_values(),
                              [&](const auto&, const auto& t, const auto&, auto& s) { internal::dilate(t, s, k); });
}

/// \ingroup PkgReebSkeletonFeatures
/// Erosion, `k` times: unselects every selected face that shares a vertex
/// with an unselected face (the mesh boundary does not count as unselected).
/// Same result as `CGAL::reduce_face_selection` (tested).
template <class TriangleMesh, class IsSelectedMap>
void erode_face_selection(const TriangleMesh& tm, IsSelectedMap is_selected, unsigned k = 1)
{
  internal::on_face_selection(tm, is_selected, parameters::default_values(),
                              [&](const auto&, const auto& t, const auto&, auto& s) { internal::erode(t, s, k); });
}

/// \ingroup PkgReebSkeletonFeatures
/// Closing (`k` dilations, then `k` erosions): fills gaps and holes of the
/// selection; extensive and idempotent.
template <class TriangleMesh, class IsSelectedMap>
void close_face_selection(const TriangleMesh& tm, IsSelectedMap is_selected, unsigned k = 1)
{
  internal::on_face_selection(tm, is_selected, parameters::default_values(),
                              [&](const auto&, const auto& t, const auto&, auto& s) { internal::close(t, s, k); });
}

/// \ingroup PkgReebSkeletonFeatures
/// Opening (`k` erosions, then `k` dilations): removes thin parts of the
/// selection; anti-extensive and idempotent.
template <class TriangleMesh, class IsSelectedMap>
void open_face_selection(const TriangleMesh& tm, IsSelectedMap is_selected, unsigned k = 1)
{
  internal::on_face_selection(tm, is_selected, parameters::default_values(),
                              [&](const auto&, const auto& t, const auto&, auto& s) { internal::open(t, s, k); });
}

/// \ingroup PkgReebSkeletonFeatures
/// Cleaning: unselects every edge-connected component of the selection whose
/// area is below `min_area` (input units).  Named parameters: `vertex_point_map`.
template <class TriangleMesh, class IsSelectedMap, class NamedParameters = parameters::Default_named_parameters>
void remove_small_face_components(const TriangleMesh& tm, IsSelectedMap is_selected, double min_area,
                                  const NamedParameters& np = parameters::default_values())
{
  internal::on_face_selection(tm, is_selected, np, [&](const auto& a, const auto& t, const auto&, auto& s) {
    internal::flip_small_components(t, internal::face_areas(a, t), s, 1, min_area);
  });
}

/// \ingroup PkgReebSkeletonFeatures
/// Hole filling: selects every edge-connected component of unselected faces
/// whose area is below `max_area`.  Named parameters: `vertex_point_map`.
template <class TriangleMesh, class IsSelectedMap, class NamedParameters = parameters::Default_named_parameters>
void fill_small_face_holes(const TriangleMesh& tm, IsSelectedMap is_selected, double max_area,
                           const NamedParameters& np = parameters::default_values())
{
  internal::on_face_selection(tm, is_selected, np, [&](const auto& a, const auto& t, const auto&, auto& s) {
    internal::flip_small_components(t, internal::face_areas(a, t), s, 0, max_area);
  });
}

/// \ingroup PkgReebSkeletonFeatures
/// Hysteresis thresholding (Canny 1986, as in Lai et al. 2007): replaces the
/// selection `weak` by its edge-connected components that hold a face of
/// `strong`.  Both are face property maps of `bool`; `weak` is written.
template <class TriangleMesh, class StrongMap, class WeakMap>
void hysteresis_face_selection(const TriangleMesh& tm, StrongMap strong, WeakMap weak)
{
  internal::on_face_selection(tm, weak, parameters::default_values(),
                              [&](const auto&, const auto& t, const auto& table, auto& s) {
    internal::Face_set st(table.size());
    for(std::size_t f = 0; f < table.size(); ++f) st[f] = bool(get(strong, table[f]));
    s = internal::hysteresis(t, st, s);
  });
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_FEATURES_FACE_MORPHOLOGY_H
