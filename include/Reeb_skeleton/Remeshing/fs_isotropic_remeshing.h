// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature-sensitive isotropic remeshing (Lai et al. 2007, section II; SPEC
// 4.2): Botsch and Kobbelt's local operations (split, collapse, flip,
// tangential relaxation) with every length and area measured on the image
// (x, W n(x)) in R^6, every new vertex projected back onto the input.  The
// result is isotropic in R^6: dense, elongated triangles along features,
// large ones on flat parts.
//
// Why our own: CGAL 5.5's `isotropic_remeshing` takes one uniform target
// length (no sizing field, no metric).  The operations are CGAL's Euler
// operations on a `Surface_mesh`; the projection is CGAL's AABB tree.

#ifndef REEB_SKELETON_REMESHING_FS_ISOTROPIC_REMESHING_H
#define REEB_SKELETON_REMESHING_FS_ISOTROPIC_REMESHING_H

#include <Reeb_skeleton/Features/internal/fs_embedding.h>
#include <Reeb_skeleton/check_input.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/Mesh_arrays.h>
#include <Reeb_skeleton/internal/Triangle_arrays.h>
#include <Reeb_skeleton/parameters.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace Reeb_skeleton {
namespace internal {

/// The remesher's working state: a Surface_mesh with a normal per vertex,
/// the input's triangles in an AABB tree and its vertex normals.
class Fs_remesher
{
public:
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef K::Point_3 Point;
  typedef K::Vector_3 Vector;
  typedef CGAL::Surface_mesh<Point> Mesh;
  typedef Mesh::Vertex_index vertex_descriptor;
  typedef Mesh::Halfedge_index halfedge_descriptor;
  typedef Mesh::Face_index face_descriptor;
  typedef std::vector<K::Triangle_3>::const_iterator Iterator;
  typedef CGAL::AABB_triangle_primitive<K, Iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;

  Fs_remesher(const Mesh_arrays& a, const Triangle_arrays& t, const Fs_embedding& e)
    : t_(t), W_(e.normal_weight())
  {
    for(Mesh_arrays::index v = 0; v < t.number_of_vertices; ++v) {
      input_normal_.emplace_back(e.normal[v][0], e.normal[v][1], e.normal[v][2]);
      mesh_.add_vertex(Point(a.point[v][0], a.point[v][1], a.point[v][2]));
    }
    for(Mesh_arrays::index f = 0; f < t.number_of_faces(); ++f) {
      const auto& fv = t.vertex[f];
      triangles_.emplace_back(mesh_.point(vertex_descriptor(fv[0])), mesh_.point(vertex_descriptor(fv[1])),
                              mesh_.point(vertex_descriptor(fv[2])));
      mesh_.add_face(vertex_descriptor(fv[0]), vertex_descriptor(fv[1]), vertex_descriptor(fv[2]));
    }
    tree_.insert(triangles_.begin(), triangles_.end());
    tree_.accelerate_distance_queries();
    normal_ = mesh_.add_property_map<vertex_descriptor, Vector>("v:fs_normal", Vector(0, 0, 0)).first;
    for(vertex_descriptor v : mesh_.vertices()) normal_[v] = input_normal_[v];
  }

  void run(double target, unsigned iterations, unsigned relaxation_steps)
  {
    high_ = 4. / 3. * target;
    low_ = 4. / 5. * target;
    min3_ = 0.05 * target;
    for(unsigned i = 0; i < iterations; ++i) {
      split_long_edges();
      collapse_short_edges();
      mesh_.collect_garbage();
      flip_edges();
      for(unsigned k = 0; k < relaxation_steps; ++k) relax();
    }
  }

  const Mesh& mesh() const { return mesh_; }
  const Vector& normal(vertex_descriptor v) const { return normal_[v]; }
  double length(halfedge_descriptor h) const { return length(source(h, mesh_), target(h, mesh_)); }
  double length(vertex_descriptor u, vertex_descriptor v) const
  {
    const Vector dx = mesh_.point(u) - mesh_.point(v), dn = normal_[u] - normal_[v];
    return std::sqrt(dx * dx + W_ * W_ * (dn * dn));
  }

private:
  /// Closest point of the input to `p` and the input's interpolated normal there.
  std::pair<Point, Vector> project(const Point& p) const
  {
    const auto hit = tree_.closest_point_and_primitive(p);
    const std::size_t f = std::size_t(hit.second - triangles_.begin());
    const auto& fv = t_.vertex[f];
    const K::Triangle_3& tri = triangles_[f];
    // Barycentric coordinates of the projection.
    const Vector v0 = tri[1] - tri[0], v1 = tri[2] - tri[0], v2 = hit.first - tri[0];
    const double d00 = v0 * v0, d01 = v0 * v1, d11 = v1 * v1, d20 = v2 * v0, d21 = v2 * v1;
    const double den = d00 * d11 - d01 * d01;
    double b1 = den != 0. ? (d11 * d20 - d01 * d21) / den : 1. / 3., b2 = den != 0. ? (d00 * d21 - d01 * d20) / den : 1. / 3.;
    b1 = (std::min)(1., (std::max)(0., b1)), b2 = (std::min)(1. - b1, (std::max)(0., b2));
    const double b0 = 1. - b1 - b2;
    Vector n = b0 * input_normal_[fv[0]] + b1 * input_normal_[fv[1]] + b2 * input_normal_[fv[2]];
    const double l = std::sqrt(n * n);
    if(l > 0.) n = n / l;
    return {hit.first, n};
  }

  Vector face_normal(const Point& p, const Point& q, const Point& r) const { return CGAL::cross_product(q - p, r - p); }

  void split_long_edges()
  {
    std::vector<halfedge_descriptor> todo;
    for(auto e : mesh_.edges())
      if(length(mesh_.halfedge(e)) > high_) todo.push_back(mesh_.halfedge(e));
    while(!todo.empty()) {
      const halfedge_descriptor h = todo.back();
      todo.pop_back();
      if(!(length(h) > high_)) continue;
      const vertex_descriptor a = source(h, mesh_), b = target(h, mesh_);
      const auto pn = project(CGAL::midpoint(mesh_.point(a), mesh_.point(b)));
      if(!splittable(h, pn.first)) continue;
      const halfedge_descriptor hnew = CGAL::Euler::split_edge(h, mesh_);
      const vertex_descriptor m = target(hnew, mesh_);
      mesh_.point(m) = pn.first;
      normal_[m] = pn.second;
      const halfedge_descriptor ho = opposite(h, mesh_);
      if(!is_border(hnew, mesh_)) CGAL::Euler::split_face(hnew, next(next(hnew, mesh_), mesh_), mesh_);
      if(!is_border(ho, mesh_)) CGAL::Euler::split_face(ho, next(opposite(hnew, mesh_), mesh_), mesh_);
      for(halfedge_descriptor g : CGAL::halfedges_around_target(m, mesh_))
        if(length(g) > high_) todo.push_back(g);
    }
  }

  /// A split at `p` must leave four proper triangles in R^3: where a sharp
  /// edge maps to a strip of R^6 (normals turning at one position), splits
  /// would otherwise pile vertices on the crease line in degenerate faces.
  bool splittable(halfedge_descriptor h, const Point& p) const
  {
    const Point &pa = mesh_.point(source(h, mesh_)), &pb = mesh_.point(target(h, mesh_));
    const double min2 = min3_ * min3_;
    if(CGAL::squared_distance(p, pa) < min2 || CGAL::squared_distance(p, pb) < min2) return false;
    for(halfedge_descriptor g : {h, opposite(h, mesh_)}) {
      if(is_border(g, mesh_)) continue;
      const Point& pc = mesh_.point(target(next(g, mesh_), mesh_));
      for(const Point* q : {&pa, &pb}) {
        const Vector n = face_normal(*q, p, pc);
        if(n * n < min2 * min2) return false;
      }
    }
    return true;
  }

  /// May `from` be merged into `into` (which keeps its position)?
  bool can_collapse(halfedge_descriptor h, vertex_descriptor from, vertex_descriptor into) const
  {
    if(!CGAL::Euler::does_satisfy_link_condition(edge(h, mesh_), mesh_)) return false;
    if(is_border(edge(h, mesh_), mesh_) || is_border(from, mesh_)) return false;
    const Point& p = mesh_.point(into);
    for(halfedge_descriptor g : CGAL::halfedges_around_target(from, mesh_)) {
      const vertex_descriptor u = source(g, mesh_);
      if(u != into && length(u, into) > high_) return false;
      if(is_border(g, mesh_)) continue;
      const vertex_descriptor x = target(next(g, mesh_), mesh_);
      if(u == into || x == into) continue; // a face that disappears
      // The face (u, from, x) becomes (u, into, x): keep its orientation and
      // do not tilt it far (that would cut across a feature).
      const Vector before = face_normal(mesh_.point(u), mesh_.point(from), mesh_.point(x));
      const Vector after = face_normal(mesh_.point(u), p, mesh_.point(x));
      const double lb = std::sqrt(before * before), la = std::sqrt(after * after);
      if(!(la > 0.) || before * after < 0.9 * lb * la) return false;
    }
    return true;
  }

  void collapse_short_edges()
  {
    bool changed = true;
    for(int round = 0; changed && round < 10; ++round) {
      changed = false;
      std::vector<halfedge_descriptor> todo;
      for(auto e : mesh_.edges())
        if(length(mesh_.halfedge(e)) < low_) todo.push_back(mesh_.halfedge(e));
      for(halfedge_descriptor h : todo) {
        if(mesh_.is_removed(h) || mesh_.is_removed(edge(h, mesh_)) || !(length(h) < low_)) continue;
        vertex_descriptor from = source(h, mesh_), into = target(h, mesh_);
        if(!can_collapse(h, from, into)) {
          std::swap(from, into);
          if(!can_collapse(h, from, into)) continue;
        }
        const Point p = mesh_.point(into);
        const Vector n = normal_[into];
        const vertex_descriptor kept = CGAL::Euler::collapse_edge(edge(h, mesh_), mesh_);
        mesh_.point(kept) = p;
        normal_[kept] = n;
        changed = true;
      }
    }
  }

  int valence(vertex_descriptor v) const { return int(degree(v, mesh_)); }

  void flip_edges()
  {
    for(auto e : mesh_.edges()) {
      if(is_border(e, mesh_)) continue;
      const halfedge_descriptor h = mesh_.halfedge(e), o = opposite(h, mesh_);
      const vertex_descriptor a = source(h, mesh_), b = target(h, mesh_);
      const vertex_descriptor c = target(next(h, mesh_), mesh_), d = target(next(o, mesh_), mesh_);
      if(c == d || halfedge(c, d, mesh_).second) continue;
      if(valence(a) <= 3 || valence(b) <= 3) continue;
      const int before = std::abs(valence(a) - 6) + std::abs(valence(b) - 6) + std::abs(valence(c) - 6) +
                         std::abs(valence(d) - 6);
      const int after = std::abs(valence(a) - 7) + std::abs(valence(b) - 7) + std::abs(valence(c) - 5) +
                        std::abs(valence(d) - 5);
      if(after >= before) continue;
      // Only nearly planar quads: a flip across a crease would cut it off.
      const Point &pa = mesh_.point(a), &pb = mesh_.point(b), &pc = mesh_.point(c), &pd = mesh_.point(d);
      const Vector n1 = face_normal(pa, pb, pc), n2 = face_normal(pb, pa, pd);
      const Vector m1 = face_normal(pc, pd, pb), m2 = face_normal(pd, pc, pa);
      auto cosine = [](const Vector& x, const Vector& y) {
        const double l = std::sqrt((x * x) * (y * y));
        return l > 0. ? (x * y) / l : -1.;
      };
      if(cosine(n1, n2) < 0.97 || cosine(m1, m2) < 0.97 || cosine(m1, n1) < 0.9 || cosine(m2, n2) < 0.9) continue;
      CGAL::Euler::flip_edge(h, mesh_);
    }
  }

  /// Tangential relaxation: each vertex moves towards the centroid of its
  /// faces weighted by their area in R^6 (a Lloyd step for a density that
  /// is uniform on the image), within its tangent plane, then back onto the input.
  void relax()
  {
    std::vector<std::pair<vertex_descriptor, std::pair<Point, Vector> > > moves;
    for(vertex_descriptor v : mesh_.vertices()) {
      if(is_border(v, mesh_)) continue;
      Vector sum(0, 0, 0);
      double weight = 0.;
      const Point& p = mesh_.point(v);
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, mesh_)) {
        if(is_border(h, mesh_)) continue;
        const vertex_descriptor x = source(h, mesh_), y = target(next(h, mesh_), mesh_);
        const double a = length(v, x), b = length(x, y), c = length(y, v);
        const double s = (a + b + c) / 2.;
        const double area6 = std::sqrt((std::max)(0., s * (s - a) * (s - b) * (s - c))); // Heron, in R^6
        const Point centroid = CGAL::centroid(p, mesh_.point(x), mesh_.point(y));
        sum = sum + area6 * (centroid - p);
        weight += area6;
      }
      if(!(weight > 0.)) continue;
      Vector step = sum / weight;
      const Vector& n = normal_[v];
      step = step - (step * n) * n;
      moves.push_back({v, project(p + step)});
    }
    for(const auto& m : moves) {
      // Keep the move only if no face around the vertex flips.
      const vertex_descriptor v = m.first;
      bool ok = true;
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, mesh_)) {
        if(is_border(h, mesh_)) continue;
        const Point& x = mesh_.point(source(h, mesh_));
        const Point& y = mesh_.point(target(next(h, mesh_), mesh_));
        const Vector before = face_normal(x, mesh_.point(v), y), after = face_normal(x, m.second.first, y);
        if(before * after <= 0.9 * std::sqrt((before * before) * (after * after))) ok = false;
      }
      if(!ok) continue;
      mesh_.point(v) = m.second.first;
      normal_[v] = m.second.second;
    }
  }

  const Triangle_arrays& t_;
  double W_;
  std::vector<Vector> input_normal_;
  std::vector<K::Triangle_3> triangles_;
  Tree tree_;
  Mesh mesh_;
  Mesh::Property_map<vertex_descriptor, Vector> normal_;
  double high_ = 0., low_ = 0., min3_ = 0.;
};

} // namespace internal

/// \ingroup PkgReebSkeletonRemeshing
/// Remeshes `tm` isotropically in the feature-sensitive metric (SPEC 4.2)
/// and writes the result to `out` (any `MutableFaceGraph`, e.g. the same
/// type): split edges longer than 4/3 of `target_edge_length`, collapse those
/// shorter than 4/5 of it, flip towards valence 6, relax tangentially, every
/// new position projected onto `tm` (AABB tree) with its normal interpolated
/// from the input's vertex normals; lengths and areas in R^6.
/// `target_edge_length` is relative to the unit length of the model (like
/// `fs_weight`); with `fs_weight(0)` this is a plain isotropic remeshing.
///
/// Named parameters: `fs_weight` (default 0.05), `normal_scale`,
/// `reference_length`, CGAL's `number_of_iterations` (default 5) and
/// `number_of_relaxation_steps` (default 1), `vertex_point_map` (of `tm`),
/// `vertex_normal_map` (a writable vertex property map of `out` that receives
/// the unit normal of each output vertex, the n of its image (x, W n)).
/// `out` should be empty: a non-empty one is cleared first, which removes
/// the property maps of a `Surface_mesh` (including a `vertex_normal_map`).
/// Closed or open inputs (boundary vertices do not move, boundary edges are
/// only split).  Throws `Bad_input` on invalid input or parameters.
template <class TriangleMesh, class OutputMesh, class NamedParameters = parameters::Default_named_parameters>
void fs_isotropic_remeshing(const TriangleMesh& tm, double target_edge_length, OutputMesh& out,
                            const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  check_input(tm, np);
  if(!(target_edge_length > 0.) || !std::isfinite(target_edge_length))
    throw Bad_input(Input_problem::invalid_parameter,
                    "target_edge_length must be positive, got " + std::to_string(target_edge_length));
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tm));
  const Mesh_arrays a = make_mesh_arrays(tm, vpm, CGAL::get_initialized_vertex_index_map(tm));
  const internal::Triangle_arrays t = internal::make_triangle_arrays(a);
  const internal::Fs_embedding e = internal::make_fs_embedding(
    a, t, choose_parameter(get_parameter(np, internal_np::fs_weight), 0.05),
    choose_parameter(get_parameter(np, internal_np::normal_scale), 0.),
    choose_parameter(get_parameter(np, internal_np::reference_length), -1.));
  internal::Fs_remesher remesher(a, t, e);
  remesher.run(target_edge_length * e.unit, choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 5u),
               choose_parameter(get_parameter(np, CGAL::internal_np::number_of_relaxation_steps), 1u));
  if(num_vertices(out) != 0) clear(out); // (clearing a Surface_mesh drops its property maps)
  typedef typename boost::graph_traits<OutputMesh>::vertex_descriptor out_vertex;
  std::vector<std::pair<internal::Fs_remesher::vertex_descriptor, out_vertex> > copies;
  CGAL::copy_face_graph(remesher.mesh(), out, CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(copies)));
  // The remesher worked in the arrays' normalised unit: back to the input's (exact).
  if(a.scale != 1.) {
    const double s = 1. / a.scale;
    auto out_vpm = get(CGAL::vertex_point, out);
    for(const auto& c : copies) {
      const auto& p = get(out_vpm, c.second);
      put(out_vpm, c.second, typename boost::property_traits<decltype(out_vpm)>::value_type(p.x() * s, p.y() * s, p.z() * s));
    }
  }
  auto normals = get_parameter(np, CGAL::internal_np::vertex_normal_map);
  if constexpr(!std::is_same<decltype(normals), CGAL::internal_np::Param_not_found>::value) {
    for(const auto& c : copies) put(normals, c.second, remesher.normal(c.first));
  }
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_REMESHING_FS_ISOTROPIC_REMESHING_H
