// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How the public stages read their policies and settings from a named-
// parameter pack: the user's policy, or the stage's default built on the
// stage's `Indexed_mesh`; and the compile-time rule that a setting has one
// source only.

#ifndef REEB_SKELETON_INTERNAL_WITH_POLICIES_H
#define REEB_SKELETON_INTERNAL_WITH_POLICIES_H

#include <Reeb_skeleton/Distance/Edge_dijkstra_distance.h>
#include <Reeb_skeleton/Distance/vertex_distances.h>
#include <Reeb_skeleton/Indexed_mesh.h>
#include <Reeb_skeleton/parameters.h>

#include <type_traits>

namespace Reeb_skeleton {
namespace internal {

/// Whether the pack `NamedParameters` holds the parameter `Tag`.
template <class NamedParameters, class Tag>
constexpr bool has_parameter()
{
  typedef decltype(parameters::get_parameter(std::declval<const NamedParameters&>(), Tag())) P;
  return !std::is_same<std::remove_cv_t<std::remove_reference_t<P> >, CGAL::internal_np::Param_not_found>::value;
}

/// A `VertexDistancePolicy` that forwards to `policy` and checks each answer
/// (`checked_distances()`): what the stages hand to the other policies, so
/// that a user's distance that breaks the concept is reported, not followed.
template <class Policy>
struct Checked_distance
{
  const Policy& policy;
  std::size_t number_of_vertices;

  void operator()(const std::vector<Index>& sources, std::vector<double>& d,
                  double radius = std::numeric_limits<double>::infinity()) const
  {
    checked_distances(policy, sources, d, number_of_vertices, radius);
  }
};

/// Calls `f(distance)` with the `VertexDistancePolicy` named by
/// `distance_policy(np)`, or with a `Default<TriangleMesh>` sharing the
/// arrays of `mesh` (a policy with a `(tm, shared arrays)` constructor),
/// wrapped in a `Checked_distance`.
template <template <class> class Default = Edge_dijkstra_distance, class TriangleMesh, class NamedParameters,
          class F>
decltype(auto) with_distance(const Indexed_mesh<TriangleMesh>& mesh, const NamedParameters& np, F&& f)
{
  auto&& p = parameters::get_parameter_reference(np, internal_np::distance_policy);
  typedef std::remove_cv_t<std::remove_reference_t<decltype(p)> > P;
  if constexpr(std::is_same<P, CGAL::internal_np::Param_not_found>::value) {
    const Default<TriangleMesh> policy(mesh.mesh(), mesh.shared_arrays());
    return f(Checked_distance<Default<TriangleMesh> >{policy, std::size_t(mesh.number_of_vertices())});
  } else {
    return f(Checked_distance<P>{p, std::size_t(mesh.number_of_vertices())});
  }
}

} // namespace internal
} // namespace Reeb_skeleton

/// Rejects at compile time a pack that sets `B` while `A` is given: the
/// setting `B` would be ignored (one source per setting).
#define REEB_SKELETON_REJECT_IGNORED(NP, A, B, WHY)                                                \
  static_assert(!(::Reeb_skeleton::internal::has_parameter<NP, ::Reeb_skeleton::internal_np::A>() && \
                  ::Reeb_skeleton::internal::has_parameter<NP, ::Reeb_skeleton::internal_np::B>()),  \
                #B " is ignored when " #A " is given: " WHY)

#endif // REEB_SKELETON_INTERNAL_WITH_POLICIES_H
