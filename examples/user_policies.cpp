// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writing your own policies and composing them with the package's stages.
//
// A user's distance policy (Dijkstra along the mesh edges with the Boost
// Graph Library on the FaceGraph itself, each edge weighted by its length)
// and a user's feature-point policy (the vertices farthest from the shape's
// centre of mass within their geodesic neighbourhood), both written against
// the public concepts of doc/concepts.md only, run with both of the
// package's graph builders, through a composed method and through
// `compose_skeleton()`.  The program checks what must hold and exits 1 if
// it does not: it is run as a test.
//   user_policies [MESH]

#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/Distance/Edge_dijkstra_distance.h>
#include <Reeb_skeleton/Refinement/refinement_policies.h>
#include <Reeb_skeleton/compose_skeleton.h>
#include <Reeb_skeleton/enhanced_topological_skeleton.h>
#include <Reeb_skeleton/skeleton_topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Surface_mesh.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
typedef boost::graph_traits<Mesh>::edge_descriptor edge_descriptor;
namespace RS = Reeb_skeleton;

// A model of VertexDistancePolicy: bound to a mesh, one query on vertex
// indices.  Here the BGL's Dijkstra with a virtual source joined to every
// source would be the classic trick; seeding the queue directly through
// `dijkstra_shortest_paths_no_init` is simpler.
class Bgl_edge_distance
{
public:
  explicit Bgl_edge_distance(const Mesh& m) : mesh_(m) {}

  void operator()(const std::vector<RS::Index>& sources, std::vector<double>& d,
                  double /*radius: not used, the query is exact everywhere*/ = 0.) const
  {
    const double inf = std::numeric_limits<double>::infinity();
    d.assign(num_vertices(mesh_), inf);
    auto dist = boost::make_iterator_property_map(d.begin(), get(boost::vertex_index, mesh_));
    std::vector<vertex_descriptor> pred(num_vertices(mesh_));
    auto pred_map = boost::make_iterator_property_map(pred.begin(), get(boost::vertex_index, mesh_));
    for(vertex_descriptor v : vertices(mesh_)) put(pred_map, v, v);
    std::vector<boost::default_color_type> colour(num_vertices(mesh_), boost::white_color);
    auto colour_map = boost::make_iterator_property_map(colour.begin(), get(boost::vertex_index, mesh_));
    const Mesh& m = mesh_;
    auto length = boost::make_function_property_map<edge_descriptor>([&m](edge_descriptor e) {
      return std::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m)))));
    });
    for(RS::Index s : sources) {
      const vertex_descriptor v(static_cast<Mesh::size_type>(s));
      put(dist, v, 0.);
      // One run per source, keeping the minimum: each run continues from the
      // distances already found, so later runs only visit what they improve.
      boost::dijkstra_shortest_paths_no_init(mesh_, v, pred_map, dist, length, get(boost::vertex_index, mesh_),
                                             std::less<double>(), boost::closed_plus<double>(), 0.,
                                             boost::default_dijkstra_visitor(), colour_map);
      std::fill(colour.begin(), colour.end(), boost::white_color);
    }
  }

private:
  const Mesh& mesh_;
};

// A model of FeaturePointPolicy: per connected component, the vertices whose
// Euclidean distance to the component's centroid is the largest within a
// geodesic ball of radius `fraction` of the largest distance from the first
// such vertex (a crude "extremities" rule, to show the concept).
struct Farthest_from_centroid_features
{
  double fraction = 0.25;

  template <class TriangleMesh, class Distance>
  std::vector<RS::Index> operator()(const RS::Indexed_mesh<TriangleMesh>& mesh, const Distance& distance) const
  {
    const RS::Mesh_arrays& a = mesh.arrays();
    const RS::Index n = mesh.number_of_vertices();
    const std::size_t nv = static_cast<std::size_t>(n);
    std::vector<RS::Vec3> centre(std::size_t(mesh.number_of_components()), RS::Vec3{{0., 0., 0.}});
    std::vector<double> count(centre.size(), 0.);
    for(RS::Index v = 0; v < n; ++v) {
      for(int k = 0; k < 3; ++k) centre[std::size_t(mesh.component(v))][k] += a.point[v][k];
      count[std::size_t(mesh.component(v))] += 1.;
    }
    std::vector<double> spread(nv);
    for(RS::Index v = 0; v < n; ++v) {
      const RS::Vec3& c = centre[std::size_t(mesh.component(v))];
      const double w = count[std::size_t(mesh.component(v))];
      double s = 0.;
      for(int k = 0; k < 3; ++k) s += (a.point[v][k] - c[k] / w) * (a.point[v][k] - c[k] / w);
      spread[std::size_t(v)] = s;
    }
    // Candidates by decreasing spread (ties by index); accept one, block its ball.
    std::vector<RS::Index> order(nv);
    for(RS::Index v = 0; v < n; ++v) order[std::size_t(v)] = v;
    std::sort(order.begin(), order.end(), [&](RS::Index x, RS::Index y) {
      return spread[std::size_t(x)] != spread[std::size_t(y)] ? spread[std::size_t(x)] > spread[std::size_t(y)] : x < y;
    });
    std::vector<double> d;
    distance(std::vector<RS::Index>(1, order.front()), d);
    double reach = 0.;
    for(double x : d)
      if(std::isfinite(x)) reach = std::max(reach, x);
    std::vector<char> blocked(nv, 0);
    std::vector<RS::Index> points;
    for(RS::Index v : order) {
      if(blocked[std::size_t(v)]) continue;
      points.push_back(v);
      distance(std::vector<RS::Index>(1, v), d, fraction * reach);
      for(RS::Index u = 0; u < n; ++u)
        if(d[std::size_t(u)] < fraction * reach) blocked[std::size_t(u)] = 1;
      if(points.size() == 16) break;
    }
    return points;
  }
};

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : REEB_SKELETON_DATA_DIR "/cat.off";
  Mesh mesh;
  try {
    RS::IO::read_mesh(path, mesh);
  } catch(const RS::Bad_input& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  int failures = 0;
  auto check = [&](bool ok, const char* what) {
    std::cout << (ok ? "ok: " : "FAILED: ") << what << "\n";
    failures += ok ? 0 : 1;
  };

  // The user's distance agrees with the package's edge Dijkstra.
  const Bgl_edge_distance mine(mesh);
  const RS::Edge_dijkstra_distance<Mesh> ours(mesh);
  std::vector<double> d_mine, d_ours;
  mine({0, 100}, d_mine);
  ours({0, 100}, d_ours);
  double gap = 0.;
  for(std::size_t i = 0; i < d_ours.size(); ++i) gap = std::max(gap, std::abs(d_mine[i] - d_ours[i]));
  check(gap < 1e-9, "the BGL distance equals Edge_dijkstra_distance");

  // Composed through a method: the user's policies replace its defaults.
  const Farthest_from_centroid_features features;
  const auto tierny = RS::enhanced_topological_skeleton(
    mesh, RS::parameters::distance_policy(std::cref(mine)).feature_point_policy(features));
  // And through the chain itself, with the other graph builder.
  const auto rings = RS::compose_skeleton(mesh, features, RS::Feature_point_mapping(), RS::Ring_expansion_graph(),
                                          RS::No_refinement(), mine);

  const std::size_t genus = 0; // the shipped cat is a sphere
  for(const auto* r : {&tierny, &rings}) {
    const bool contours = r == &tierny;
    std::cout << (contours ? "contour graph: " : "ring expansion: ") << r->feature_points.size()
              << " feature points, " << num_vertices(r->skeleton) << " nodes, " << RS::leaves(r->skeleton).size()
              << " leaves, " << RS::number_of_independent_cycles(r->skeleton) << " cycles\n";
    check(RS::number_of_independent_cycles(r->skeleton) == genus, "cycles = genus");
    check(r->feature_points.size() >= 2, "at least two feature points");
  }
  // The ring expansion has one terminal node per feature point.
  check(RS::leaves(rings.skeleton).size() == rings.feature_points.size(), "one ring-expansion leaf per feature point");
  // Both runs found the same feature points: the policy, not the builder, decides them.
  check(tierny.feature_points == rings.feature_points, "same feature points with both graph builders");
  return failures == 0 ? 0 : 1;
}
