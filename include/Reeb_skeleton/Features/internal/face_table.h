// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The faces of a FaceGraph in the canonical numbering of `Triangle_arrays`
// (each face by its vertex triple, smallest first, counter-clockwise), so
// that per-face results go back to the user's face descriptors.

#ifndef REEB_SKELETON_FEATURES_INTERNAL_FACE_TABLE_H
#define REEB_SKELETON_FEATURES_INTERNAL_FACE_TABLE_H

#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/internal/Triangle_arrays.h>

#include <CGAL/boost/graph/helpers.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// `table[i]` = the face of `tm` that is triangle `i` of `t` (built from
/// `tm` with the vertex index map `vim`).
template <class TriangleMesh, class VertexIndexMap>
std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>
face_table(const TriangleMesh& tm, VertexIndexMap vim, const Triangle_arrays& t)
{
  typedef Mesh_arrays::index index;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  std::vector<face_descriptor> table(t.number_of_faces());
  for(face_descriptor f : faces(tm)) {
    const auto h = halfedge(f, tm);
    std::array<index, 3> v = {{index(get(vim, source(h, tm))), index(get(vim, target(h, tm))),
                               index(get(vim, target(next(h, tm), tm)))}};
    while(v[0] > v[1] || v[0] > v[2]) v = {{v[1], v[2], v[0]}};
    for(index j = t.face_begin[v[0]]; j < t.face_begin[v[0] + 1]; ++j)
      if(t.vertex[t.faces_around[j]] == v) table[t.faces_around[j]] = f;
  }
  return table;
}

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_FEATURES_INTERNAL_FACE_TABLE_H
