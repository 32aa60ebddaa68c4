// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The contour sweep on any FaceGraph, with a visitor on vertex descriptors.

#ifndef REEB_SKELETON_SWEEP_CONTOUR_SWEEP_H
#define REEB_SKELETON_SWEEP_CONTOUR_SWEEP_H

#include <Reeb_skeleton/Sweep/Contour_sweep_engine.h>
#include <Reeb_skeleton/Indexed_mesh.h>
#include <Reeb_skeleton/check_input.h>
#include <Reeb_skeleton/parameters.h>

#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// Forwards the engine's events with vertex descriptors instead of indices.
template <class Visitor, class Mesh>
struct Descriptor_visitor_adapter
{
  typedef Mesh_arrays::index index;
  Visitor& vis;
  const Mesh& mesh;

  template <class E> void start_contour(index v, index c, const E& e) { vis.start_contour(mesh.vertex(v), c, e); }
  template <class E> void examine_vertex(index v, const std::vector<index>& cs, const E& e) { vis.examine_vertex(mesh.vertex(v), cs, e); }
  template <class E> void merge(index v, const std::vector<index>& o, index c, const E& e) { vis.merge(mesh.vertex(v), o, c, e); }
  template <class E> void split(index v, index c, const std::vector<index>& p, const E& e) { vis.split(mesh.vertex(v), c, p, e); }
  template <class E> void merge_split(index v, const std::vector<index>& o, const std::vector<index>& p, const E& e) { vis.merge_split(mesh.vertex(v), o, p, e); }
  template <class E> void vanish(index v, index c, const E& e) { vis.vanish(mesh.vertex(v), c, e); }
  template <class E> void finish_contour(index c, const E& e) { vis.finish_contour(c, e); }
  template <class E> void loops(index v, index c, index n, const E& e) { vis.loops(mesh.vertex(v), c, n, e); }
  template <class E> void finish_vertex(index v, const E& e) { vis.finish_vertex(mesh.vertex(v), e); }
};

} // namespace internal

/// \ingroup PkgReebSkeletonSweep
/// Sweeps `tm` in the order of the vertex function `f` (a readable vertex
/// property map of `double`) and reports to `vis` (a model of
/// `ContourSweepVisitor`, e.g. derived from `Default_contour_sweep_visitor`,
/// whose functions receive vertex descriptors) the births, merges, splits and
/// vanishings of the contours, and every swept vertex with its contours.
/// Contours are identified by integers; the engine passed to every event
/// answers queries about them (`contour_size()`, `is_simple()`).
///
/// Named parameters: `vertex_point_map`; `sweep_seeds` (a range of vertices
/// where fronts start; default: the vertex of lowest value, ties by index, of
/// every connected component).
template <class TriangleMesh, class VertexFunctionMap, class Visitor,
          class NamedParameters = parameters::Default_named_parameters>
void contour_sweep(const TriangleMesh& tm, VertexFunctionMap f, Visitor& vis,
                   const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef Indexed_mesh<TriangleMesh> Mesh;
  check_input(tm, np);
  const Mesh mesh(tm, np);
  const std::vector<double> values = internal::checked_vertex_function(mesh, f);
  // Copied: a reference to the pack's value would dangle.
  const std::vector<typename Mesh::vertex_descriptor> seed_vertices =
    choose_parameter(get_parameter(np, internal_np::sweep_seeds), std::vector<typename Mesh::vertex_descriptor>());
  std::vector<Index> seeds;
  for(auto v : seed_vertices) seeds.push_back(mesh.index(v));
  Contour_sweep_engine<> engine(mesh.arrays(), values);
  internal::Descriptor_visitor_adapter<Visitor, Mesh> adapter{vis, mesh};
  engine.run(adapter, seeds);
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SWEEP_CONTOUR_SWEEP_H
