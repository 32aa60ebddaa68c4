// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A compact, index-based copy of the connectivity of a triangle mesh: the
// currency of the package's stages and of the policy concepts (see
// doc/concepts.md), public so that a user can write a model.
//
// Why not work on the FaceGraph directly: the contour sweep and the graph
// distances touch every halfedge a few times in tight loops.  Through BGL
// adaptors and property maps this costs several times more on
// `CGAL::Surface_mesh` and about 5x more again on a `Polyhedron_3` without ids
// (hash-map indices).  Contiguous int arrays make the hot loops independent of
// the mesh type, and let the sweep close holes with virtual vertices without
// touching the user's mesh.  The copy is O(n) and is made once per call.

#ifndef REEB_SKELETON_MESH_ARRAYS_H
#define REEB_SKELETON_MESH_ARRAYS_H

#include <Reeb_skeleton/exceptions.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonConcepts
/// A vertex index: `get(CGAL::get_initialized_vertex_index_map(tm), v)`, in
/// `[0, num_vertices(tm))`.  32 bits: the arrays of a mesh take half the
/// memory of 64-bit indices, and meshes beyond that range are rejected with
/// `Bad_input` before anything is allocated (`Input_problem::too_large`).
typedef std::int32_t Index;

/// \ingroup PkgReebSkeletonConcepts
/// A point or vector of the arrays, in double precision.
typedef std::array<double, 3> Vec3;

namespace internal {

/// The largest number of vertices or halfedges (virtual ones included) the
/// arrays accept: the range of `Index`.  A function, so that a test can lower
/// it to check the guard on a small mesh.
inline std::size_t& mesh_index_limit()
{
  static std::size_t limit = std::size_t((std::numeric_limits<Index>::max)());
  return limit;
}

} // namespace internal

/// \ingroup PkgReebSkeletonConcepts
/// The connectivity and geometry of a triangle mesh in contiguous arrays.
///
/// Vertices are numbered by the mesh's vertex index map (0 .. n-1).  Each
/// boundary loop is capped by one *virtual* vertex (n, n+1, ...) joined to
/// every vertex of the loop, so that the connectivity is that of a closed
/// surface.  Halfedges come in pairs: `opposite(h) == h ^ 1`.
/// Around every vertex the outgoing halfedges are stored in rotation order,
/// starting at the neighbour of smallest index, so that everything derived
/// from these arrays depends only on vertex numbering and face orientation,
/// never on how a mesh type stores its halfedges.
struct Mesh_arrays
{
  typedef Reeb_skeleton::Index index;

  index number_of_real_vertices = 0; ///< vertices of the input mesh
  index number_of_vertices = 0;      ///< real + virtual
  std::vector<index> target;         ///< per halfedge
  std::vector<index> next;           ///< per halfedge, next in its face
  std::vector<index> out_begin;      ///< CSR offsets, size number_of_vertices + 1
  std::vector<index> out;            ///< outgoing halfedges in rotation order
  std::vector<double> length;        ///< per edge, i.e. halfedge h >> 1 (0 for virtual edges)
  std::vector<Vec3> point;           ///< per vertex, times `scale`; virtual: centroid of its loop
  /// The points and lengths are the input's times `scale`, a power of two
  /// that brings the largest extent of the bounding box into [1, 2): the
  /// arithmetic of every stage (squared lengths, areas, curvatures) then
  /// neither overflows nor underflows whatever the input's unit, and since a
  /// product by a power of two is exact, an ordinary mesh gives bit for bit
  /// the results it would give in its own unit.  Results in units of length
  /// are divided by `scale` (exactly) where they leave the package.
  double scale = 1.;
  std::vector<index> loop_of_virtual; ///< virtual vertex - number_of_real_vertices -> loop id

  static index opposite(index h) { return h ^ 1; }
  index source(index h) const { return target[opposite(h)]; }
  bool is_virtual(index v) const { return v >= number_of_real_vertices; }
  index degree(index v) const { return out_begin[v + 1] - out_begin[v]; }
  index number_of_halfedges() const { return index(target.size()); }
  const index* out_halfedges_begin(index v) const { return out.data() + out_begin[v]; }
  const index* out_halfedges_end(index v) const { return out.data() + out_begin[v + 1]; }
};

namespace internal {

/// Throws `Bad_input` (too large) unless `vertices` and `halfedges` (virtual
/// ones included) fit in an `Index`; called before anything is allocated.
/// The power of two that brings `extent` into [1, 2); 1 when `extent` is not
/// positive and finite (such meshes are rejected by the entry points).
inline double normalising_scale(double extent)
{
  if(!(extent > 0.) || !std::isfinite(extent)) return 1.;
  return std::ldexp(1., -std::ilogb(extent));
}

/// The largest extent of the bounding box of `points[0 .. n)`.
inline double bounding_box_extent(const std::vector<Vec3>& points, std::size_t n)
{
  if(n == 0) return 0.;
  Vec3 lo = points[0], hi = points[0];
  for(std::size_t i = 1; i < n; ++i)
    for(int k = 0; k < 3; ++k) lo[k] = (std::min)(lo[k], points[i][k]), hi[k] = (std::max)(hi[k], points[i][k]);
  double extent = 0.;
  // Halved first: hi - lo of coordinates near the largest double would overflow.
  for(int k = 0; k < 3; ++k) extent = (std::max)(extent, 0.5 * hi[k] - 0.5 * lo[k]);
  return 2. * extent;
}

inline void check_index_range(std::size_t vertices, std::size_t halfedges)
{
  const std::size_t limit = mesh_index_limit();
  if(vertices > limit || halfedges > limit)
    throw Bad_input(Input_problem::too_large,
                    "the mesh has " + std::to_string(vertices) + " vertices and needs " + std::to_string(halfedges) +
                      " halfedges (boundary caps included); at most " + std::to_string(limit) +
                      " of each are supported (32-bit indices)");
}

} // namespace internal

/// \ingroup PkgReebSkeletonConcepts
/// Builds the arrays from any `FaceGraph` whose faces are triangles.
/// `vim` must be a contiguous vertex index map (0 .. num_vertices-1).
/// Coordinates are read with the kernel functors of `gt` (a model of
/// `Kernel` whose `Point_3` is the value type of `vpm`).
/// \throws Bad_input when the mesh exceeds the range of `Index`.
template <class TriangleMesh, class VertexPointMap, class VertexIndexMap, class GeomTraits>
Mesh_arrays make_mesh_arrays(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim, const GeomTraits& gt)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef Mesh_arrays::index index;

  {
    // Border halfedges each add a spoke edge (two halfedges) to the caps.
    std::size_t border = 0;
    for(halfedge_descriptor h : halfedges(tm))
      if(CGAL::is_border(h, tm)) ++border;
    internal::check_index_range(std::size_t(num_vertices(tm)), std::size_t(num_halfedges(tm)) + 2 * border);
  }

  Mesh_arrays a;
  const index n = index(num_vertices(tm));
  a.number_of_real_vertices = n;

  // Pair the halfedges: edge i gives halfedges 2i and 2i+1.
  auto him = CGAL::get_initialized_halfedge_index_map(tm);
  std::vector<index> id(num_halfedges(tm), -1);
  index count = 0;
  for(auto e : edges(tm)) {
    halfedge_descriptor h = halfedge(e, tm);
    id[get(him, h)] = count++;
    id[get(him, opposite(h, tm))] = count++;
  }

  // Boundary loops, in order of their first border halfedge, get a virtual vertex each.
  std::vector<char> in_loop(num_halfedges(tm), 0);
  std::vector<std::vector<halfedge_descriptor> > loops;
  for(halfedge_descriptor h : halfedges(tm)) {
    if(!CGAL::is_border(h, tm) || in_loop[get(him, h)]) continue;
    loops.emplace_back();
    for(halfedge_descriptor b : CGAL::halfedges_around_face(h, tm)) {
      in_loop[get(him, b)] = 1;
      loops.back().push_back(b);
    }
  }
  const index n_virtual = index(loops.size());
  a.number_of_vertices = n + n_virtual;

  // Spoke edges (boundary vertex x, virtual z): halfedges x->z and z->x.
  std::size_t n_spokes = 0;
  for(const auto& l : loops) n_spokes += l.size();
  const index n_he = count + index(2 * n_spokes);
  a.target.assign(n_he, -1);
  a.next.assign(n_he, -1);
  a.length.assign(n_he / 2, 0.);

  for(halfedge_descriptor h : halfedges(tm)) {
    const index i = id[get(him, h)];
    a.target[i] = index(get(vim, target(h, tm)));
    if(!CGAL::is_border(h, tm)) a.next[i] = id[get(him, next(h, tm))];
  }

  a.point.resize(a.number_of_vertices);
  const auto x = gt.compute_x_3_object();
  const auto y = gt.compute_y_3_object();
  const auto z = gt.compute_z_3_object();
  for(auto v : vertices(tm)) {
    const auto& p = get(vpm, v);
    a.point[get(vim, v)] = {{CGAL::to_double(x(p)), CGAL::to_double(y(p)), CGAL::to_double(z(p))}};
  }
  a.scale = internal::normalising_scale(internal::bounding_box_extent(a.point, std::size_t(n)));
  if(a.scale != 1.)
    for(index v = 0; v < n; ++v)
      for(int k = 0; k < 3; ++k) a.point[v][k] *= a.scale;

  // Cap each loop: border halfedge b = (x -> y) gets the face (x->y, y->z, z->x).
  index spoke = count;
  a.loop_of_virtual.resize(n_virtual);
  for(index l = 0; l < n_virtual; ++l) {
    const index z = n + l;
    a.loop_of_virtual[l] = l;
    const auto& loop = loops[l];
    const std::size_t m = loop.size();
    // spoke_out[j]: halfedge (source of loop[j]) -> z ;  spoke_in[j] = its opposite.
    std::vector<index> to_z(m);
    std::array<double, 3> c = {{0., 0., 0.}};
    for(std::size_t j = 0; j < m; ++j) {
      to_z[j] = spoke;
      a.target[spoke] = z;                                        // x_j -> z
      a.target[spoke + 1] = index(get(vim, source(loop[j], tm))); // z -> x_j
      spoke += 2;
      const auto& p = a.point[a.target[to_z[j] + 1]];
      for(int k = 0; k < 3; ++k) c[k] += p[k];
    }
    for(int k = 0; k < 3; ++k) c[k] /= double(m);
    a.point[z] = c;
    for(std::size_t j = 0; j < m; ++j) {
      const index b = id[get(him, loop[j])];      // x_j -> x_{j+1}
      const index y_to_z = to_z[(j + 1) % m];     // x_{j+1} -> z
      const index z_to_x = to_z[j] + 1;           // z -> x_j
      a.next[b] = y_to_z;
      a.next[y_to_z] = z_to_x;
      a.next[z_to_x] = b;
    }
  }

  for(index h = 0; h < count; h += 2) {
    const auto& p = a.point[a.target[h]];
    const auto& q = a.point[a.target[h ^ 1]];
    a.length[h >> 1] = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                            (p[2] - q[2]) * (p[2] - q[2]));
  }

  // Rotation around each vertex: rot(h) = next(opposite(h)) is the next
  // outgoing halfedge; start at the neighbour of smallest index.
  std::vector<index> any_out(a.number_of_vertices, -1);
  for(index h = 0; h < n_he; ++h) {
    const index s = a.target[h ^ 1];
    if(any_out[s] == -1 || a.target[h] < a.target[any_out[s]]) any_out[s] = h;
  }
  a.out_begin.assign(a.number_of_vertices + 1, 0);
  a.out.reserve(n_he);
  for(index v = 0; v < a.number_of_vertices; ++v) {
    a.out_begin[v] = index(a.out.size());
    const index h0 = any_out[v];
    if(h0 == -1) continue; // isolated vertex: rejected by the entry points
    index h = h0;
    do {
      a.out.push_back(h);
      h = a.next[h ^ 1];
    } while(h != h0 && h != -1);
  }
  a.out_begin[a.number_of_vertices] = index(a.out.size());
  return a;
}

/// \ingroup PkgReebSkeletonConcepts
/// Connected components of the vertices (virtual ones with their loop),
/// numbered in order of their smallest vertex; returns the number of them.
inline Mesh_arrays::index connected_components(const Mesh_arrays& a, std::vector<Mesh_arrays::index>& component)
{
  typedef Mesh_arrays::index index;
  component.assign(a.number_of_vertices, -1);
  std::vector<index> stack;
  index nc = 0;
  for(index s = 0; s < a.number_of_real_vertices; ++s) {
    if(component[s] != -1) continue;
    component[s] = nc;
    stack.assign(1, s);
    while(!stack.empty()) {
      const index v = stack.back();
      stack.pop_back();
      for(const index* h = a.out_halfedges_begin(v); h != a.out_halfedges_end(v); ++h) {
        const index u = a.target[*h];
        if(component[u] != -1) continue;
        component[u] = nc;
        if(!a.is_virtual(u)) stack.push_back(u);
      }
    }
    ++nc;
  }
  return nc;
}

/// \ingroup PkgReebSkeletonConcepts
/// The arrays with the kernel of the points of `vpm`.
template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
Mesh_arrays make_mesh_arrays(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim)
{
  typedef typename boost::property_traits<VertexPointMap>::value_type Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  return make_mesh_arrays(tm, vpm, vim, Kernel());
}

/// \ingroup PkgReebSkeletonConcepts
/// The arrays of `tm` with its internal point map, its vertex index map and
/// the kernel of its points.
template <class TriangleMesh>
Mesh_arrays make_mesh_arrays(const TriangleMesh& tm)
{
  typedef typename CGAL::GetGeomTraits<TriangleMesh>::type Traits;
  return make_mesh_arrays(tm, get(CGAL::vertex_point, tm), CGAL::get_initialized_vertex_index_map(tm), Traits());
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_MESH_ARRAYS_H
