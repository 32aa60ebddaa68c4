// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Polylines in CGAL's text format (as read by the CGAL Lab / Polyhedron demo
// and written by CGAL's skeletonization examples): one polyline per line,
// "n x1 y1 z1 ... xn yn zn".

#ifndef REEB_SKELETON_IO_WRITE_POLYLINES_H
#define REEB_SKELETON_IO_WRITE_POLYLINES_H

#include <Reeb_skeleton/Skeleton.h>
#include <Reeb_skeleton/IO/internal/file_utilities.h>
#include <Reeb_skeleton/IO/internal/format_number.h>

#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

namespace Reeb_skeleton {
namespace IO {

namespace internal {
template <class Point>
void write_point(std::ostream& os, const Point& p)
{
  os << ' ' << format_double(CGAL::to_double(p.x())) << ' ' << format_double(CGAL::to_double(p.y())) << ' '
     << format_double(CGAL::to_double(p.z()));
}
} // namespace internal

/// Writes every polyline of `polylines` (a range of ranges of points with
/// `x()`, `y()`, `z()`) on its own line.  Coordinates round-trip.
template <class PolylineRange>
void write_polylines(std::ostream& os, const PolylineRange& polylines)
{
  for(const auto& polyline : polylines) {
    os << std::distance(std::begin(polyline), std::end(polyline));
    for(const auto& p : polyline)
      internal::write_point(os, p);
    os << '\n';
  }
}

/// The same, to the file `path`; throws `Write_error` if it cannot be written (no partial file is left).
template <class PolylineRange>
void write_polylines(const std::string& path, const PolylineRange& polylines)
{
  internal::write_file(path, [&](std::ostream& os) { write_polylines(os, polylines); });
}

/// Writes the arcs of a skeleton in edge order, each as its polyline, or as
/// the segment between its end nodes when the polyline is empty.
template <class TriangleMesh, class Point>
void write_skeleton_polylines(std::ostream& os, const Skeleton<TriangleMesh, Point>& skeleton)
{
  const auto range = edges(skeleton);
  for(auto it = range.first; it != range.second; ++it) {
    const auto e = *it;
    const std::vector<Point>& line = skeleton[e].polyline;
    if(line.empty()) {
      os << 2;
      internal::write_point(os, skeleton[source(e, skeleton)].point);
      internal::write_point(os, skeleton[target(e, skeleton)].point);
      os << '\n';
      continue;
    }
    os << line.size();
    for(const Point& p : line)
      internal::write_point(os, p);
    os << '\n';
  }
}

template <class TriangleMesh, class Point>
void write_skeleton_polylines(const std::string& path, const Skeleton<TriangleMesh, Point>& skeleton)
{
  internal::write_file(path, [&](std::ostream& os) { write_skeleton_polylines(os, skeleton); });
}

} // namespace IO
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_IO_WRITE_POLYLINES_H
