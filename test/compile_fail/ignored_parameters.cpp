// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters that a method would ignore must not compile (one source
// per setting).  Built by CTest (`check.cmake`), which expects the compiler's
// message for every case: the compiler reports each failed static_assert.

#include <Reeb_skeleton/affine_invariant_skeleton.h>
#include <Reeb_skeleton/enhanced_topological_skeleton.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;
namespace RS = Reeb_skeleton;

int main()
{
  Mesh m;
  // epsilon belongs to the default crossed extrema: ignored with another policy.
  RS::enhanced_topological_skeleton(m, RS::parameters::feature_point_policy(RS::Crossed_extrema_features()).epsilon(0.1));
  // Tailor radii with a user's feature points.
  const std::vector<Mesh::Vertex_index> none;
  RS::affine_invariant_skeleton(
    m, RS::parameters::feature_point_policy(RS::make_fixed_feature_points(none)).tailor_radii(std::vector<double>{0.1}));
  // The Tailor measure with a user's feature points.
  RS::affine_invariant_skeleton(
    m, RS::parameters::feature_point_policy(RS::make_fixed_feature_points(none)).tailor_measure(RS::Tailor_measure::length));
  // A distance with a user's function: nothing is measured.
  std::vector<double> f;
  RS::enhanced_topological_skeleton(
    m, RS::parameters::vertex_function_map(boost::make_iterator_property_map(f.begin(), get(boost::vertex_index, m)))
         .distance_policy(RS::Edge_dijkstra_distance<Mesh>(m)));
  // Refinement options with a refinement policy.
  RS::enhanced_topological_skeleton(m, RS::parameters::refinement_policy(RS::No_refinement()).cutoff_frequency(5));
  return 0;
}
