// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One `CGAL::Surface_mesh` copy per connected component of a triangle mesh,
// for the distance policies that run CGAL solvers (heat method, exact
// geodesics).
//
// Why copies:
// - `Heat_method_3` normalises over the whole mesh (one Laplacian, phi shifted
//   by its value at the sources), so a component without a source gets
//   garbage, not +infinity: it needs one solver per component.
// - Its intrinsic-Delaunay mode default-constructs and fills a mesh of the
//   input type, so it cannot run on a `Face_filtered_graph`.
// - `Surface_mesh_shortest_path` needs vertex, halfedge and face index maps;
//   a copy provides them for every input type (plain `Polyhedron_3` too).
// - The copies are built in a canonical order (vertices by index, faces
//   sorted), so the solvers see the same input whatever the storage order of
//   the user's mesh: `Surface_mesh` and `Polyhedron_3` give identical results.
// - Both solvers compute in double anyway: the copy uses `Epick`.

#ifndef REEB_SKELETON_INTERNAL_COMPONENT_MESHES_H
#define REEB_SKELETON_INTERNAL_COMPONENT_MESHES_H

#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/exceptions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/assertions.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Component_kernel;
typedef CGAL::Surface_mesh<Component_kernel::Point_3> Component_surface_mesh;

/// One connected component: its local vertex `i` is the global vertex `global[i]`.
struct Component_mesh
{
  Component_surface_mesh mesh;
  std::vector<std::size_t> global; ///< local vertex index -> global vertex index
};

struct Component_meshes
{
  std::vector<Component_mesh> components; ///< numbered by their smallest vertex index
  std::vector<std::size_t> component;     ///< global vertex -> its component
  std::vector<std::size_t> local;         ///< global vertex -> local index in its component
  /// The copies' points are the input's times `scale` (see `Mesh_arrays::scale`):
  /// distances computed on them are divided by it.
  double scale = 1.;

  std::size_t number_of_vertices() const { return component.size(); }
};

/// Splits `tm` into its connected components (vertices joined by faces).
/// `vim` must be contiguous (0 .. num_vertices-1).  Throws `Bad_input` if a
/// face cannot be added to a copy (a non-manifold input).
template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
Component_meshes make_component_meshes(const TriangleMesh& tm, VertexPointMap vpm,
                                       VertexIndexMap vim)
{
  typedef Component_surface_mesh::Vertex_index SM_vertex;
  typedef std::array<std::size_t, 3> Triple;
  const std::size_t n = num_vertices(tm);

  std::vector<Triple> triples;
  triples.reserve(num_faces(tm));
  for(auto f : faces(tm)) {
    Triple t;
    int k = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm)) {
      if(k == 3) throw Bad_input(Input_problem::non_triangle_face, "a face has more than 3 vertices");
      t[k++] = std::size_t(get(vim, v));
    }
    if(k != 3) throw Bad_input(Input_problem::non_triangle_face, "a face has fewer than 3 vertices");
    // Same cyclic order, smallest index first: independent of face(h) choice.
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    triples.push_back(t);
  }
  std::sort(triples.begin(), triples.end());

  // Union-find on vertices.
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&parent](std::size_t x) {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for(const Triple& t : triples)
    for(int k = 1; k < 3; ++k) {
      const std::size_t a = find(t[0]), b = find(t[k]);
      if(a != b) parent[std::max(a, b)] = std::min(a, b);
    }

  Component_meshes out;
  out.component.assign(n, 0);
  out.local.assign(n, 0);
  std::vector<std::size_t> id_of_root(n, std::size_t(-1));
  for(std::size_t v = 0; v < n; ++v) {
    const std::size_t r = find(v);
    if(id_of_root[r] == std::size_t(-1)) {
      id_of_root[r] = out.components.size();
      out.components.emplace_back();
    }
    Component_mesh& c = out.components[id_of_root[r]];
    out.component[v] = id_of_root[r];
    out.local[v] = c.global.size();
    c.global.push_back(v);
  }

  std::vector<Vec3> xyz(n);
  for(auto v : vertices(tm)) {
    const auto& p = get(vpm, v);
    xyz[get(vim, v)] = {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  }
  out.scale = normalising_scale(bounding_box_extent(xyz, n));
  std::vector<Component_kernel::Point_3> points(n);
  for(std::size_t i = 0; i < n; ++i)
    points[i] = Component_kernel::Point_3(xyz[i][0] * out.scale, xyz[i][1] * out.scale, xyz[i][2] * out.scale);
  for(Component_mesh& c : out.components)
    for(std::size_t g : c.global) c.mesh.add_vertex(points[g]);

  for(const Triple& t : triples) {
    Component_mesh& c = out.components[out.component[t[0]]];
    const auto f = c.mesh.add_face(SM_vertex(Component_surface_mesh::size_type(out.local[t[0]])),
                                   SM_vertex(Component_surface_mesh::size_type(out.local[t[1]])),
                                   SM_vertex(Component_surface_mesh::size_type(out.local[t[2]])));
    if(f == Component_surface_mesh::null_face())
      throw Bad_input(Input_problem::non_manifold_edge,
                      "face (" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
                        std::to_string(t[2]) + ") cannot be added to a manifold copy");
  }
  return out;
}

/// Sources grouped by component: (component, sorted distinct local indices),
/// in increasing component order.  `sources` are global vertex indices.
template <class Index>
std::vector<std::pair<std::size_t, std::vector<std::size_t> > >
group_by_component(const Component_meshes& parts, const std::vector<Index>& sources)
{
  std::vector<std::pair<std::size_t, std::size_t> > cl;
  cl.reserve(sources.size());
  for(Index s : sources) {
    CGAL_precondition(std::size_t(s) < parts.number_of_vertices());
    cl.emplace_back(parts.component[std::size_t(s)], parts.local[std::size_t(s)]);
  }
  std::sort(cl.begin(), cl.end());
  cl.erase(std::unique(cl.begin(), cl.end()), cl.end());
  std::vector<std::pair<std::size_t, std::vector<std::size_t> > > out;
  for(const auto& x : cl) {
    if(out.empty() || out.back().first != x.first) out.emplace_back(x.first, std::vector<std::size_t>());
    out.back().second.push_back(x.second);
  }
  return out;
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_INTERNAL_COMPONENT_MESHES_H
