// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the input and answer checks cost (issue 9: at most 5 % of the
// pipeline on the 1M-face benchmark mesh), measured in the same run as the
// pipeline they guard, on the pipeline benchmark's ~1M-face star.
//
//   input_checks_benchmark [--quick]
//
// The pipeline: IO::read_mesh + enhanced_topological_skeleton with its
// defaults (wall clock).  The checks, each timed alone on the same mesh:
//   read_checks      the reader's checks of the soup's elements
//                    (IO::internal::checked_soup_triangles: indices,
//                    triangles, non-finite coordinates, degenerate faces,
//                    isolated vertices)
//   read_pairing     the reader's edge pairing and orientation of the soup
//                    (IO::internal::orient_soup_triangles), which rejects
//                    non-manifold edges and vertices on the way: a soup must
//                    be oriented to become a halfedge mesh, checked or not
//                    (CGAL's way: orient_polygon_soup), so it is printed
//                    beside the checks and counted apart in the summary
//   check_input      the entry point's check of the in-memory mesh
//   normalisation    the bounding box and the power-of-two scaling of the
//                    arrays (the scale guard of issue 9 item 5)
//   answer_scans     the scan of every distance answer (as many as the
//                    pipeline asks: counted by a wrapper in a separate run)
//                    and of the curvature, for NaN and negative values
// One JSON line per stage, then
//   {"bench":"input_checks_summary",...,"checks_over_pipeline":...}
// Times are CPU seconds of the process (std::clock: all threads), so that the
// ratio is a ratio of costs and holds on a loaded machine; the pipeline's
// wall clock is printed beside.  Best of three runs of each check, one of the
// pipeline.

#include "benchmark_support.h"

#include "mesh_transforms.h"
#include "procedural_shapes.h"

#include <Reeb_skeleton/Distance/Edge_dijkstra_distance.h>
#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/check_input.h>
#include <Reeb_skeleton/enhanced_topological_skeleton.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace {

namespace RS = Reeb_skeleton;
namespace T = Reeb_skeleton::testing;
typedef T::Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;

/// CPU seconds of the process (every thread) spent by `f()`, best of `runs`.
template <class F>
double cpu_seconds(int runs, F f)
{
  double best = 1e300;
  for(int i = 0; i < runs; ++i) {
    const std::clock_t t = std::clock();
    f();
    best = std::min(best, double(std::clock() - t) / CLOCKS_PER_SEC);
  }
  return best;
}

void line(const std::string& mesh, std::size_t faces, const std::string& stage, double seconds,
          const std::string& extra = "")
{
  std::printf("{\"bench\":\"input_checks\",\"mesh\":\"%s\",\"F\":%zu,\"stage\":\"%s\",\"seconds\":%.6f%s}\n",
              mesh.c_str(), faces, stage.c_str(), seconds, extra.c_str());
  std::fflush(stdout);
}

/// The default distance, counting the queries whose answers the pipeline
/// scans in full (the unbounded ones; bounded answers are checked for their
/// size only).
struct Counting_distance
{
  RS::Edge_dijkstra_distance<Mesh> distance;
  std::size_t* full;
  void operator()(const std::vector<RS::Index>& sources, std::vector<double>& d,
                  double radius = std::numeric_limits<double>::infinity()) const
  {
    if(!(radius < std::numeric_limits<double>::infinity())) ++*full;
    distance(sources, d, radius);
  }
};

/// The scan `internal::checked_distances` runs on an answer; returns the
/// number of bad values so that the loop is not optimised away.
std::size_t scan(const std::vector<double>& d)
{
  std::size_t bad = 0;
  for(double x : d) bad += !(x >= 0.);
  return bad;
}

} // namespace

int main(int argc, char** argv)
{
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  RS::benchmark::print_build_line();
  const T::Soup soup = T::star(5, quick ? 120 : 723);
  const std::string name = "star5_" + std::to_string(soup.triangles.size() / 1000) + "k";
  const std::string path = "/tmp/reeb_skeleton_checks_" + name + ".off";
  T::write_off(soup, path);
  const std::size_t nf = soup.triangles.size();

  // The pipeline, read included.
  const auto t0 = std::chrono::steady_clock::now();
  Mesh m;
  std::size_t nodes = 0;
  const double pipeline = cpu_seconds(1, [&] {
    RS::IO::read_mesh(path, m);
    nodes = num_vertices(RS::enhanced_topological_skeleton(m).skeleton);
  });
  line(name, nf, "pipeline", pipeline,
       ",\"wall_seconds\":" + std::to_string(RS::benchmark::seconds_since(t0)) + ",\"nodes\":" + std::to_string(nodes));

  // The reader's checks, on the soup it parses.
  std::vector<Point> points;
  RS::IO::internal::Flat_polygons polygons;
  std::string format;
  std::vector<std::string> warnings;
  RS::IO::internal::read_soup(path, points, polygons, format, warnings);
  std::vector<RS::IO::internal::Soup_triangle> triangles;
  const double read_checks =
    cpu_seconds(3, [&] { triangles = RS::IO::internal::checked_soup_triangles(points, polygons, path); });
  line(name, nf, "read_checks", read_checks);
  const double read_pairing = cpu_seconds(3, [&] {
    std::vector<RS::IO::internal::Soup_triangle> t = triangles; // (the copy is counted: 24 bytes a face)
    (void)RS::IO::internal::orient_soup_triangles(t, points.size(), path);
  });
  line(name, nf, "read_pairing", read_pairing);

  const double check_input = cpu_seconds(3, [&] { RS::check_input(m); });
  line(name, nf, "check_input", check_input);

  RS::Mesh_arrays arrays = RS::make_mesh_arrays(m);
  const std::size_t nv = std::size_t(arrays.number_of_real_vertices);
  double scale = 0.;
  const double normalisation = cpu_seconds(3, [&] {
    scale = RS::internal::normalising_scale(RS::internal::bounding_box_extent(arrays.point, nv));
    for(std::size_t v = 0; v < nv; ++v)
      for(int k = 0; k < 3; ++k) arrays.point[v][k] *= scale; // the arrays are not used again
  });
  line(name, nf, "normalisation", normalisation, ",\"scale\":" + std::to_string(scale));

  // How many answers the pipeline scans: one run with a counting distance.
  std::size_t full = 0;
  (void)RS::enhanced_topological_skeleton(
    m, RS::parameters::distance_policy(Counting_distance{RS::Edge_dijkstra_distance<Mesh>(m), &full}));
  std::vector<double> d;
  const RS::Edge_dijkstra_distance<Mesh> dijkstra(m);
  dijkstra(std::vector<RS::Index>{0}, d);
  std::size_t bad = 0;
  const double one_scan = cpu_seconds(3, [&] { bad += scan(d); });
  const double answer_scans = one_scan * double(full + 1); // + 1: the curvature
  line(name, nf, "answer_scans", answer_scans,
       ",\"full_distance_answers\":" + std::to_string(full) + ",\"bad\":" + std::to_string(bad));

  const double checks = read_checks + check_input + normalisation + answer_scans;
  std::printf("{\"bench\":\"input_checks_summary\",\"mesh\":\"%s\",\"F\":%zu,\"pipeline_seconds\":%.6f,"
              "\"checks_seconds\":%.6f,\"checks_over_pipeline\":%.4f,\"largest_check_over_pipeline\":%.4f,"
              "\"with_pairing_over_pipeline\":%.4f,\"goal\":0.05}\n",
              name.c_str(), nf, pipeline, checks, checks / pipeline,
              std::max({read_checks, check_input, normalisation, answer_scans}) / pipeline,
              (checks + read_pairing) / pipeline);
}
