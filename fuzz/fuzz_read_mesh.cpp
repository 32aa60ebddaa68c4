// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target for the mesh readers: the bytes of one file, read as the
// format named by the environment variable REEB_SKELETON_FUZZ_FORMAT (off,
// obj, ply or stl; one binary, one run per reader: see scripts/fuzz.sh),
// then checked and, when valid, built as a Surface_mesh and a Polyhedron_3.
// Any outcome but a `Bad_input` (a crash, a sanitizer report, another
// exception, a hang, a mesh that is not valid) is a bug.

#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/check_input.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Surface_mesh;
typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron;
namespace IO = Reeb_skeleton::IO;

std::string format;

template <class Mesh>
void build(const std::vector<K::Point_3>& points, const std::vector<std::array<std::size_t, 3> >& triangles)
{
  Mesh m;
  IO::internal::checked_triangles_to_mesh(points, triangles, m, get(CGAL::vertex_point, m));
  if(!CGAL::is_valid_polygon_mesh(m) || num_faces(m) != triangles.size() || num_vertices(m) != points.size()) {
    std::fprintf(stderr, "built an invalid mesh from a soup the checks accepted\n");
    std::abort();
  }
  try {
    Reeb_skeleton::check_input(m); // the in-memory checks agree with the file checks
  } catch(const Reeb_skeleton::Bad_input& e) {
    std::fprintf(stderr, "check_input rejects a mesh the file checks accepted: %s\n", e.what());
    std::abort();
  }
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  const char* f = std::getenv("REEB_SKELETON_FUZZ_FORMAT");
  format = f ? f : "off";
  if(format != "off" && format != "obj" && format != "ply" && format != "stl") {
    std::fprintf(stderr, "REEB_SKELETON_FUZZ_FORMAT must be off, obj, ply or stl\n");
    std::exit(2);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::vector<K::Point_3> points;
  IO::internal::Flat_polygons polygons;
  std::vector<std::string> warnings;
  try {
    IO::internal::parse_soup(std::string(reinterpret_cast<const char*>(data), size), format, "fuzz." + format, points,
                             polygons, warnings);
    std::size_t reoriented = 0;
    const std::vector<std::array<std::size_t, 3> > triangles =
      IO::internal::validate_soup(points, polygons, "fuzz." + format, reoriented);
    build<Surface_mesh>(points, triangles);
    build<Polyhedron>(points, triangles);
  } catch(const Reeb_skeleton::Bad_input&) {
    // the expected answer to a bad file
  }
  return 0;
}
