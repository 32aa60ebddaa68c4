// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading meshes: our reader against CGAL's on the same file in the same
// run, and the shapes that once made reading quadratic.
//
//   read_benchmark [--quick]
//
// Meshes (written to /tmp as ascii OFF first):
//   star5_1M      the pipeline benchmark's ~1M-face star;
//   fan_<n>       a double cone whose two tips have valence n (n = 100k);
//   tets_<n>      n disjoint tetrahedra (n = 100k);
//   star5_<F>     a one-component star of about the same face count as each
//                 of the two above: the baseline ("ratio" = time / baseline).
// Stages, one JSON line each ({"bench":"read","mesh":...,"stage":...,"seconds":...}):
//   parse          our parser (file -> polygon soup)
//   validate       our checks and orientation of the soup
//   to_mesh        our build_triangle_mesh into a Surface_mesh
//   cgal_to_mesh   CGAL's polygon_soup_to_polygon_mesh, the same
//   read_mesh_sm / read_mesh_polyhedron   the whole IO::read_mesh
//   cgal_read_OFF         CGAL::IO::read_OFF(stream, points, polygons)
//   cgal_read_polygon_soup CGAL::IO::read_polygon_soup(path, points, polygons)
// Single-threaded, best of three runs below 500k faces.

#include "benchmark_support.h"

#include "mesh_transforms.h"
#include "procedural_shapes.h"

#include <Reeb_skeleton/IO/read_mesh.h>

#include <CGAL/IO/OFF.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace {

namespace RS = Reeb_skeleton;
namespace T = Reeb_skeleton::testing;
typedef T::Kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron;

using RS::benchmark::best_of;

void line(const std::string& mesh, std::size_t faces, const std::string& stage, double seconds, double baseline = -1.)
{
  std::printf("{\"bench\":\"read\",\"mesh\":\"%s\",\"F\":%zu,\"stage\":\"%s\",\"seconds\":%.6f", mesh.c_str(), faces,
              stage.c_str(), seconds);
  if(baseline > 0.) std::printf(",\"ratio\":%.3f", seconds / baseline);
  std::printf("}\n");
  std::fflush(stdout);
}

// A closed double cone: tips 0 and 1, a rim of n vertices; each tip has valence n.
T::Soup fan(std::size_t n)
{
  T::Soup s;
  s.points.push_back(Point(0, 0, 1));
  s.points.push_back(Point(0, 0, -1));
  for(std::size_t i = 0; i < n; ++i) {
    const double a = 2. * 3.14159265358979323846 * double(i) / double(n);
    s.points.push_back(Point(std::cos(a), std::sin(a), 0.));
  }
  for(std::size_t i = 0; i < n; ++i) {
    const std::size_t a = 2 + i, b = 2 + (i + 1) % n;
    s.triangles.push_back({{0, a, b}});
    s.triangles.push_back({{1, b, a}});
  }
  return s;
}

T::Soup tetrahedra(std::size_t n)
{
  T::Soup s;
  for(std::size_t i = 0; i < n; ++i) {
    const double x = 3. * double(i % 1000), y = 3. * double(i / 1000);
    const std::size_t b = s.points.size();
    s.points.push_back(Point(x, y, 0));
    s.points.push_back(Point(x + 1, y, 0));
    s.points.push_back(Point(x, y + 1, 0));
    s.points.push_back(Point(x, y, 1));
    s.triangles.push_back({{b, b + 2, b + 1}});
    s.triangles.push_back({{b, b + 1, b + 3}});
    s.triangles.push_back({{b, b + 3, b + 2}});
    s.triangles.push_back({{b + 1, b + 2, b + 3}});
  }
  return s;
}

// Times every stage on `path`; returns the whole read_mesh_sm time.
// `cgal_to_mesh`: also time CGAL's soup-to-mesh conversion (quadratic in the
// valence: 207 s on fan_100k, so skipped there).
double measure(const std::string& name, const std::string& path, std::size_t faces, double baseline = -1.,
               bool cgal_to_mesh = true)
{
  const int runs = faces < 500000 ? 3 : 1;
  std::vector<Point> points;
  RS::IO::internal::Flat_polygons polygons;
  std::string format;
  std::vector<std::string> warnings;
  line(name, faces, "parse", best_of(runs, [&] { RS::IO::internal::read_soup(path, points, polygons, format, warnings); }));
  std::vector<std::array<std::size_t, 3> > triangles;
  std::size_t reoriented = 0;
  line(name, faces, "validate",
       best_of(runs, [&] { triangles = RS::IO::internal::validate_soup(points, polygons, path, reoriented); }));
  line(name, faces, "to_mesh", best_of(runs, [&] {
         Mesh m;
         RS::IO::internal::build_triangle_mesh(points, triangles, m, get(CGAL::vertex_point, m));
       }));
  if(cgal_to_mesh)
    line(name, faces, "cgal_to_mesh", best_of(runs, [&] {
           Mesh m;
           CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, m);
         }));
  const double sm = best_of(runs, [&] {
    Mesh m;
    RS::IO::read_mesh(path, m);
  });
  line(name, faces, "read_mesh_sm", sm, baseline);
  line(name, faces, "read_mesh_polyhedron", best_of(runs, [&] {
         Polyhedron p;
         RS::IO::read_mesh(path, p);
       }));
  line(name, faces, "cgal_read_OFF", best_of(runs, [&] {
         std::vector<Point> pts;
         std::vector<std::vector<std::size_t> > polys;
         std::ifstream is(path);
         CGAL::IO::read_OFF(is, pts, polys);
       }));
  line(name, faces, "cgal_read_polygon_soup", best_of(runs, [&] {
         std::vector<Point> pts;
         std::vector<std::vector<std::size_t> > polys;
         CGAL::IO::read_polygon_soup(path, pts, polys);
       }));
  return sm;
}

// The one-component star with about `faces` faces, as a baseline.
double star_baseline(std::size_t faces)
{
  const std::size_t res = T::resolution_for_faces([](std::size_t r) { return T::star(5, r); }, faces);
  const T::Soup s = T::star(5, res);
  const std::string path = "/tmp/reeb_skeleton_read_star5_" + std::to_string(res) + ".off";
  T::write_off(s, path);
  return measure("star5_" + std::to_string(s.triangles.size() / 1000) + "k", path, s.triangles.size());
}

} // namespace

int main(int argc, char** argv)
{
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  RS::benchmark::print_build_line();
  const std::size_t n = quick ? 20000 : 100000;
  {
    const T::Soup s = fan(n);
    const double base = star_baseline(s.triangles.size());
    const std::string path = "/tmp/reeb_skeleton_read_fan.off";
    T::write_off(s, path);
    measure("fan_" + std::to_string(n / 1000) + "k", path, s.triangles.size(), base, /*cgal_to_mesh*/ quick);
  }
  {
    const T::Soup s = tetrahedra(n);
    const double base = star_baseline(s.triangles.size());
    const std::string path = "/tmp/reeb_skeleton_read_tets.off";
    T::write_off(s, path);
    measure("tets_" + std::to_string(n / 1000) + "k", path, s.triangles.size(), base);
  }
  if(!quick) {
    const T::Soup s = T::star(5, 723);
    const std::string path = "/tmp/reeb_skeleton_star5_723.off";
    T::write_off(s, path);
    measure("star5_1M", path, s.triangles.size());
  }
}
