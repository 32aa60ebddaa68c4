// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Segmentations in the format of the Princeton Segmentation Benchmark
// (Chen, Golovinskiy, Funkhouser 2009): a text file with one non-negative
// integer per line, line i holding the segment of face i of the model.

#ifndef REEB_SKELETON_IO_WRITE_SEGMENTATION_H
#define REEB_SKELETON_IO_WRITE_SEGMENTATION_H

#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/IO/internal/file_utilities.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <cerrno>
#include <cstddef>
#include <cstring>
#include <fstream>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace Reeb_skeleton {
namespace IO {

namespace internal {
template <class Integer>
void write_segment_id(std::ostream& os, Integer id)
{
  if constexpr(std::is_signed<Integer>::value)
    os << static_cast<long long>(id) << '\n';
  else
    os << static_cast<unsigned long long>(id) << '\n';
}
} // namespace internal

/// Writes one segment id per line, in the order of `face_parts` (integers;
/// the benchmark's ids are non-negative).
template <class IntegerRange>
void write_segmentation(std::ostream& os, const IntegerRange& face_parts)
{
  for(const auto& id : face_parts)
    internal::write_segment_id(os, id);
}

/// Writes the segment of every face of `tm` in the order of `faces(tm)`
/// (the order of the file after `read_mesh()`).
template <class TriangleMesh, class FacePartMap>
void write_segmentation(std::ostream& os, const TriangleMesh& tm, FacePartMap face_parts)
{
  for(typename boost::graph_traits<TriangleMesh>::face_descriptor f : faces(tm))
    internal::write_segment_id(os, get(face_parts, f));
}

/// Writes `face_parts` to the file `path`; throws `Write_error` if it cannot (no partial file is left).
template <class IntegerRange>
void write_segmentation(const std::string& path, const IntegerRange& face_parts)
{
  internal::write_file(path, [&](std::ostream& os) { write_segmentation(os, face_parts); });
}

template <class TriangleMesh, class FacePartMap>
void write_segmentation(const std::string& path, const TriangleMesh& tm, FacePartMap face_parts)
{
  internal::write_file(path, [&](std::ostream& os) { write_segmentation(os, tm, face_parts); });
}

/// Reads a segmentation: one non-negative integer per line (blank lines and
/// a final CR are tolerated).  `name` only labels error messages.  Throws
/// `Bad_input(unreadable_file)` naming the line of the first bad entry.
inline std::vector<std::size_t> read_segmentation(std::istream& is, const std::string& name = "segmentation")
{
  std::vector<std::size_t> ids;
  std::string line;
  std::size_t number = 0;
  while(std::getline(is, line)) {
    ++number;
    const std::size_t b = line.find_first_not_of(" \t\r");
    if(b == std::string::npos)
      continue;
    const std::size_t e = line.find_last_not_of(" \t\r");
    long long v = -1;
    if(!internal::parse_integer(line.substr(b, e - b + 1), v) || v < 0)
      throw Bad_input(Input_problem::unreadable_file,
                      name + ": line " + std::to_string(number) + " is not a segment id: '" + line.substr(b, e - b + 1) + "'");
    ids.push_back(std::size_t(v));
  }
  if(is.bad())
    throw Bad_input(Input_problem::unreadable_file, name + ": read error");
  return ids;
}

/// Reads the segmentation file `path` (e.g. a benchmark's `N/N_k.seg`).
inline std::vector<std::size_t> read_segmentation(const std::string& path)
{
  const std::string data = internal::read_file_bytes(path); // names missing files and directories
  internal::Memory_streambuf buf(data.data(), data.size());
  std::istream is(&buf);
  return read_segmentation(is, path);
}

/// Reads `path` and checks that it has one entry per face.
inline std::vector<std::size_t> read_segmentation(const std::string& path, std::size_t number_of_faces)
{
  std::vector<std::size_t> ids = read_segmentation(path);
  if(ids.size() != number_of_faces)
    throw Bad_input(Input_problem::unreadable_file,
                    path + ": " + std::to_string(ids.size()) + " segment ids for " + std::to_string(number_of_faces) +
                    " faces");
  return ids;
}

} // namespace IO
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_IO_WRITE_SEGMENTATION_H
