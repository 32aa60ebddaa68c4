// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Cost and accuracy of the distance policies, one source at vertex 0.
//
//   bench_distance_policies [--exact-max N] [--icosphere K]... [MESH]...
//
// `--icosphere K` generates a unit geodesic sphere (icosahedron faces split
// K x K, 10 K^2 + 2 vertices); its reference is the great-circle distance.
// For a mesh file the reference is `Exact_geodesic_distance`, skipped (and
// with it the errors) above `--exact-max` vertices (default 60000).
// One tab-separated line per (mesh, policy): build and query seconds, and
// the errors relative to the largest reference distance.

#include "benchmark_support.h"

#include "procedural_shapes.h"

#include <Reeb_skeleton/Distance/Edge_dijkstra_distance.h>
#include <Reeb_skeleton/Distance/Exact_geodesic_distance.h>
#include <Reeb_skeleton/Distance/Heat_method_distance.h>
#include <Reeb_skeleton/Distance/Ring_distance.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef std::chrono::steady_clock Clock;

using Reeb_skeleton::benchmark::seconds_since;

// Unit geodesic sphere (icosahedron faces split k x k, projected).
static Mesh icosphere(int k)
{
  return Reeb_skeleton::testing::soup_to_mesh<Mesh>(Reeb_skeleton::testing::geodesic_sphere(std::size_t(k)));
}

template <class Policy>
static std::vector<double> run(const char* mesh, const char* name, const Mesh& m,
                               const std::vector<double>* ref)
{
  auto t = Clock::now();
  Policy p(m);
  const double build = seconds_since(t);
  std::vector<double> d;
  t = Clock::now();
  p({0}, d);
  const double query = seconds_since(t);
  std::printf("%s\t%zu\t%s\t%.4f\t%.4f", mesh, num_vertices(m), name, build, query);
  if(ref) {
    const double scale = *std::max_element(ref->begin(), ref->end());
    double max_err = 0., sum_err = 0., max_over = -1e300, max_under = 1e300;
    for(std::size_t i = 0; i < d.size(); ++i) {
      const double e = d[i] - (*ref)[i];
      max_err = (std::max)(max_err, std::abs(e));
      sum_err += std::abs(e);
      if((*ref)[i] > 0.1 * scale) { // relative error away from the source
        max_over = (std::max)(max_over, d[i] / (*ref)[i] - 1.);
        max_under = (std::min)(max_under, d[i] / (*ref)[i] - 1.);
      }
    }
    std::printf("\t%.5f\t%.5f\t%+.4f\t%+.4f", max_err / scale, sum_err / double(d.size()) / scale,
                max_under, max_over);
  }
  std::printf("\n");
  std::fflush(stdout);
  return d;
}

int main(int argc, char** argv)
{
  using namespace Reeb_skeleton;
  std::size_t exact_max = 60000;
  std::vector<std::pair<std::string, Mesh> > meshes;
  for(int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if(arg == "--exact-max" && a + 1 < argc) exact_max = std::strtoul(argv[++a], nullptr, 10);
    else if(arg == "--icosphere" && a + 1 < argc) {
      const int k = std::atoi(argv[++a]);
      meshes.emplace_back("icosphere" + std::to_string(k), icosphere(k));
    } else {
      Mesh m;
      if(!CGAL::IO::read_polygon_mesh(arg, m) || is_empty(m)) {
        std::fprintf(stderr, "cannot read %s\n", arg.c_str());
        return 1;
      }
      meshes.emplace_back(arg.substr(arg.find_last_of('/') + 1), m);
    }
  }
  std::printf("# flags: %s\n# mesh\tvertices\tpolicy\tbuild_s\tquery_s"
              "\tmax_err/diam\tmean_err/diam\tmin_rel\tmax_rel\n",
#ifdef NDEBUG
              "NDEBUG"
#else
              "assertions on"
#endif
  );
  for(auto& nm : meshes) {
    const char* name = nm.first.c_str();
    const Mesh& m = nm.second;
    std::vector<double> ref;
    const bool sphere = nm.first.rfind("icosphere", 0) == 0;
    if(sphere) {
      const K::Point_3 s = m.point(Mesh::Vertex_index(0));
      for(auto v : vertices(m)) {
        const K::Point_3& p = m.point(v);
        const double c = p.x() * s.x() + p.y() * s.y() + p.z() * s.z();
        ref.push_back(std::acos((std::max)(-1., (std::min)(1., c))));
      }
    }
    // Without a closed form, the exact policy (run first) is the reference.
    if(num_vertices(m) <= exact_max) {
      std::vector<double> d =
        run<Exact_geodesic_distance<Mesh> >(name, "exact", m, sphere ? &ref : nullptr);
      if(!sphere) ref.swap(d);
    }
    const std::vector<double>* r = ref.empty() ? nullptr : &ref;
    run<Edge_dijkstra_distance<Mesh> >(name, "edge_dijkstra", m, r);
    run<Ring_distance<Mesh> >(name, "ring", m, nullptr);
    run<Heat_method_distance<Mesh, CGAL::Heat_method_3::Direct> >(name, "heat_direct", m, r);
    run<Heat_method_distance<Mesh, CGAL::Heat_method_3::Intrinsic_Delaunay> >(name, "heat_idt", m, r);
  }
  return 0;
}
