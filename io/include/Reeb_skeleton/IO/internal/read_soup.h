// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading a polygon soup from an OFF, OBJ, PLY or STL file without crashing,
// hanging or allocating what the file cannot hold, and with a message that
// says where the file is broken.
//
// OFF is read by `read_OFF_soup.h` (text: our parser; binary: CGAL's
// scanner), PLY by `read_PLY_soup.h`.  OBJ and STL go through
// `CGAL::IO::read_OBJ/STL`; what CGAL 5.5 does with malformed files (found by
// trying) and what is done about it:
// - OBJ: face indices equal to n+1 or 0 pass CGAL's range check (off by one;
//   they would crash the conversion): ranges are checked again.  `l` lines
//   make CGAL fail: they are blanked.  Tabs end a face after its first index:
//   they become spaces.  No vertex or no face makes CGAL return `false`.
// - STL: an empty file reads as an empty soup; vertices are merged by exact
//   position through a `std::map`, which NaN breaks (wrong merging, no
//   error): binary files are scanned for non-finite floats first.  A binary
//   header whose facet count is below the 50-byte records present makes CGAL
//   drop the extra facets silently: all are read, with a warning.
// - CGAL's readers are given containers that refuse counts the file cannot
//   hold (its `resize()` takes counts from the file).
// Every format: a UTF-8 byte order mark at the start is skipped.  Each file
// goes through one parser; a failed read leaves the soup empty.

#ifndef REEB_SKELETON_IO_INTERNAL_READ_SOUP_H
#define REEB_SKELETON_IO_INTERNAL_READ_SOUP_H

#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/IO/internal/read_PLY_soup.h>
#include <Reeb_skeleton/IO/internal/file_utilities.h>
#include <Reeb_skeleton/IO/internal/read_OFF_soup.h>

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/STL.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <new>
#include <sstream>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <system_error>
#include <vector>

namespace Reeb_skeleton {
namespace IO {
namespace internal {

// ---- containers that refuse sizes the file cannot hold ---------------------

struct Size_limit_exceeded : std::length_error
{
  Size_limit_exceeded(std::size_t requested, std::size_t limit)
    : std::length_error("a count of " + std::to_string(requested) + " where the file can hold at most " +
                        std::to_string(limit))
  {}
};

// Derived from std::vector only to shadow `resize`/`reserve`, which CGAL's
// readers call with counts taken from the file.
template <class T>
class Bounded_vector : public std::vector<T>
{
public:
  explicit Bounded_vector(std::size_t limit) : limit_(limit) {}
  void resize(std::size_t n)
  {
    if(n > limit_)
      throw Size_limit_exceeded(n, limit_);
    std::vector<T>::resize(n);
  }
  void reserve(std::size_t n)
  {
    if(n > limit_)
      throw Size_limit_exceeded(n, limit_);
    std::vector<T>::reserve(n);
  }

private:
  std::size_t limit_;
};

// A polygon: no face of a readable mesh file has a million vertices.
class Bounded_polygon : public std::vector<std::size_t>
{
public:
  static constexpr std::size_t limit = std::size_t(1) << 20;
  void resize(std::size_t n)
  {
    if(n > limit)
      throw Size_limit_exceeded(n, limit);
    std::vector<std::size_t>::resize(n);
  }
  void reserve(std::size_t n)
  {
    if(n > limit)
      throw Size_limit_exceeded(n, limit);
    std::vector<std::size_t>::reserve(n);
  }
};

// ---- diagnosis of files CGAL could not read ---------------------------------

// Lines with their 1-based numbers, comments ('#') removed, blank lines skipped.
class Content_lines
{
public:
  explicit Content_lines(const std::string& data) : data_(data) {}
  bool next(std::string& line, std::size_t& number)
  {
    while(pos_ < data_.size()) {
      std::size_t eol = data_.find('\n', pos_);
      if(eol == std::string::npos)
        eol = data_.size();
      line = data_.substr(pos_, eol - pos_);
      pos_ = eol + 1;
      number = ++line_;
      const std::size_t hash = line.find('#');
      if(hash != std::string::npos)
        line.erase(hash);
      if(line.find_first_not_of(" \t\r\f\v") != std::string::npos)
        return true;
    }
    return false;
  }

private:
  const std::string& data_;
  std::size_t pos_ = 0, line_ = 0;
};

struct Diagnosis
{
  bool found = false;
  Input_problem problem = Input_problem::unreadable_file;
  std::string detail;
  void set(Input_problem p, const std::string& d)
  {
    found = true;
    problem = p;
    detail = d;
  }
};

inline std::string at_line(std::size_t n) { return " (line " + std::to_string(n) + ")"; }

// Checks the first three tokens of a vertex line.
inline bool diagnose_coordinates(const std::vector<std::string>& tokens, std::size_t first, const std::string& what,
                                 Diagnosis& d)
{
  if(tokens.size() < first + 3) {
    d.set(Input_problem::unreadable_file, what + " has fewer than 3 coordinates");
    return true;
  }
  for(std::size_t k = first; k < first + 3; ++k) {
    double x;
    if(!parse_real(tokens[k], x)) {
      d.set(Input_problem::unreadable_file, what + ": '" + tokens[k] + "' is not a number");
      return true;
    }
    if(!std::isfinite(x)) {
      d.set(Input_problem::non_finite_coordinate, what + " has a non-finite coordinate '" + tokens[k] + "'");
      return true;
    }
  }
  return false;
}

inline bool is_OBJ_statement(const std::string& s)
{
  static const char* known[] = {
    "v", "vt", "vn", "vp", "f", "l", "p", "o", "g", "s", "mg", "usemtl", "mtllib", "bevel", "lod", "ctech",
    "c_interp", "d_interp", "usemap", "maplib", "stech", "shadow_obj", "trace_obj", "cstype", "deg", "step",
    "bmat", "con", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "call", "csh"};
  for(const char* k : known)
    if(s == k)
      return true;
  return false;
}

// Runs when CGAL's OBJ reader failed.
inline Diagnosis diagnose_OBJ(const std::string& data)
{
  Diagnosis d;
  Content_lines lines(data);
  std::string line;
  std::size_t ln = 0, nv = 0, nf = 0;
  while(lines.next(line, ln)) {
    const std::vector<std::string> t = split_tokens(line);
    if(!is_OBJ_statement(t[0])) {
      d.set(Input_problem::unreadable_file, "unknown OBJ statement '" + t[0] + "'" + at_line(ln));
      return d;
    }
    if(t[0] == "v") {
      if(diagnose_coordinates(t, 1, "vertex " + std::to_string(nv) + at_line(ln), d))
        return d;
      ++nv;
    } else if(t[0] == "f") {
      for(std::size_t k = 1; k < t.size(); ++k) {
        long long v = 0;
        const std::string s = t[k].substr(0, t[k].find('/'));
        if(!parse_integer(s, v) || v == 0 || v > (long long)(nv) || -v > (long long)(nv)) {
          d.set(Input_problem::unreadable_file, "face " + std::to_string(nf) + at_line(ln) + " refers to vertex '" +
                                                s + "', but only " + std::to_string(nv) +
                                                " vertices precede it (numbered from 1)");
          return d;
        }
      }
      ++nf;
    }
  }
  if(nf == 0)
    d.set(Input_problem::empty_mesh, "the file has no face (" + std::to_string(nv) + " vertices)");
  return d;
}

// Runs when CGAL's STL reader failed on a text file.
inline Diagnosis diagnose_ascii_STL(const std::string& data)
{
  Diagnosis d;
  std::istringstream is(data);
  std::string s;
  std::size_t facet = 0;
  bool any = false;
  while(is >> s) {
    if(s == "facet")
      any = true;
    if(s == "endfacet")
      ++facet;
    if(s != "vertex")
      continue;
    std::vector<std::string> c(3);
    is >> c[0] >> c[1] >> c[2];
    if(diagnose_coordinates(c, 0, "facet " + std::to_string(facet), d))
      return d;
  }
  if(!any)
    d.set(Input_problem::unreadable_file, "neither an ascii STL file (no 'facet') nor a binary one (wrong size)");
  return d;
}

// Binary STL: 80-byte header, a count, 50 bytes per facet.
inline bool is_binary_STL(const std::string& data)
{
  if(data.size() < 84)
    return false;
  std::uint32_t n;
  std::memcpy(&n, data.data() + 80, 4);
  return data.size() == 84 + 50 * std::uint64_t(n);
}

inline void check_binary_STL_floats(const std::string& data, const std::string& path)
{
  std::uint32_t n;
  std::memcpy(&n, data.data() + 80, 4);
  for(std::uint32_t i = 0; i < n; ++i)
    for(int k = 0; k < 9; ++k) {
      float x;
      std::memcpy(&x, data.data() + 84 + 50 * std::size_t(i) + 12 + 4 * k, 4);
      if(!std::isfinite(x))
        throw Bad_input(Input_problem::non_finite_coordinate,
                        path + ": corner " + std::to_string(k / 3) + " of facet " + std::to_string(i) +
                        " has a non-finite coordinate");
    }
}

// ---- the entry point ---------------------------------------------------------

/// Reads `path` into `points` and `polygons` (cleared first), vertices and
/// faces in file order.  Throws `Bad_input(unreadable_file)` when the file
/// cannot be opened or parsed, or another problem when the diagnosis of a
/// failed read finds one (a non-finite coordinate, no face).  Indices are not
/// range-checked here; `validate_soup` does it.
template <class Point>
void parse_soup(std::string data, const std::string& format, const std::string& path, std::vector<Point>& points,
                Flat_polygons& polygons, std::vector<std::string>& warnings);

template <class Point>
void read_soup(const std::string& path, std::vector<Point>& points, Flat_polygons& polygons, std::string& format,
               std::vector<std::string>& warnings)
{
  points.clear();
  polygons.clear();
  format = lower_extension(path);
  if(format != "off" && format != "obj" && format != "ply" && format != "stl")
    throw Bad_input(Input_problem::unreadable_file,
                    path + ": unsupported file extension '" + format + "' (expected .off, .obj, .ply or .stl)");
  parse_soup(read_file_bytes(path), format, path, points, polygons, warnings);
}

/// The same on the bytes of a file already in memory (`path` labels the
/// messages; `format` is "off", "obj", "ply" or "stl"): the entry point of
/// the fuzz targets.
template <class Point>
void parse_soup(std::string data, const std::string& format, const std::string& path, std::vector<Point>& points,
                Flat_polygons& polygons, std::vector<std::string>& warnings)
{
  points.clear();
  polygons.clear();
  if(data.empty()) throw Bad_input(Input_problem::unreadable_file, path + ": the file is empty (0 bytes)");
  if(data.compare(0, 3, "\xEF\xBB\xBF") == 0) {
    data.erase(0, 3);
    if(data.empty()) throw Bad_input(Input_problem::unreadable_file, path + ": the file holds only a byte order mark");
  }
  if(format == "off") {
    read_OFF_soup(data, path, points, polygons);
    return;
  }

  if(format == "ply") {
    std::vector<std::vector<std::size_t> > ply_polygons;
    try {
      read_PLY_soup(data, path, points, ply_polygons);
    } catch(const std::bad_alloc&) {
      throw Bad_input(Input_problem::unreadable_file, path + ": out of memory while reading");
    }
    for(const auto& f : ply_polygons) polygons.add(f);
    return;
  }
  if(format == "stl") {
    // CGAL reads any file shorter than 84 bytes that does not start with
    // "solid" as an empty binary STL: say what it is instead.
    const std::size_t b = data.find_first_not_of(" \t\r\n");
    const bool solid = b != std::string::npos && data.compare(b, 5, "solid") == 0;
    if(!solid) {
      if(data.size() < 84)
        throw Bad_input(Input_problem::unreadable_file,
                        path + ": neither an ascii STL file (it does not start with 'solid') nor a binary one (" +
                        std::to_string(data.size()) + " bytes, less than the 84 of a binary header)");
      std::uint32_t n;
      std::memcpy(&n, data.data() + 80, 4);
      if(84 + 50 * std::uint64_t(n) > data.size())
        throw Bad_input(Input_problem::unreadable_file,
                        path + ": the binary STL header announces " + std::to_string(n) +
                        " facets but the file has room for " + std::to_string((data.size() - 84) / 50) +
                        " (truncated file, or not an STL file)");
      const std::size_t records = (data.size() - 84) / 50;
      if(records > n) {
        if((data.size() - 84) % 50 != 0)
          throw Bad_input(Input_problem::unreadable_file,
                          path + ": the binary STL header announces " + std::to_string(n) + " facets but the file has " +
                          std::to_string(data.size() - 84) + " bytes of facets, not a multiple of 50 (corrupt file)");
        warnings.push_back(path + ": the binary STL header announces " + std::to_string(n) +
                           " facets but the file holds " + std::to_string(records) + ": all " +
                           std::to_string(records) + " were read");
        const std::uint32_t m = std::uint32_t(records);
        std::memcpy(&data[80], &m, 4);
      }
    }
    if(!solid || is_binary_STL(data))
      check_binary_STL_floats(data, path);
  }
  if(format == "obj") {
    // Work around CGAL 5.5's OBJ parser (see the top of this file).
    std::replace(data.begin(), data.end(), '\t', ' ');
    std::size_t pos = 0;
    while(pos < data.size()) {
      std::size_t b = data.find_first_not_of(" \r", pos);
      if(b != std::string::npos && b + 1 < data.size() && data[b] == 'l' && data[b + 1] == ' ')
        data[b] = '#';
      pos = data.find('\n', pos);
      if(pos == std::string::npos)
        break;
      ++pos;
    }
  }

  // No sensible file holds more vertices or faces than half its bytes.
  const std::size_t limit = data.size() / 2 + 1;
  Bounded_vector<Point> pts(limit);
  Bounded_vector<Bounded_polygon> polys(limit);
  bool ok = false;
  std::string failure;
  try {
    Memory_streambuf buf(data.data(), data.size());
    std::istream is(&buf);
    if(format == "obj")
      ok = CGAL::IO::read_OBJ(is, pts, polys, CGAL::parameters::verbose(false));
    else
      ok = CGAL::IO::read_STL(is, pts, polys, CGAL::parameters::verbose(false));
  } catch(const Size_limit_exceeded& e) {
    failure = std::string("the file announces ") + e.what();
  } catch(const std::bad_alloc&) {
    failure = "out of memory while reading";
  } catch(const std::exception& e) { // CGAL's own assertions and conversions
    failure = std::string("CGAL's reader failed: ") + e.what();
  }
  if(!ok) {
    Diagnosis d;
    if(format == "obj")
      d = diagnose_OBJ(data);
    else if(!is_binary_STL(data))
      d = diagnose_ascii_STL(data);
    if(d.found)
      throw Bad_input(d.problem, path + ": " + d.detail);
    if(failure.empty())
      failure = "CGAL's " + format + " reader cannot parse it";
    throw Bad_input(Input_problem::unreadable_file, path + ": " + failure);
  }
  points.assign(pts.begin(), pts.end());
  for(const auto& f : polys) polygons.add(static_cast<const std::vector<std::size_t>&>(f));
}

} // namespace internal
} // namespace IO
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_IO_INTERNAL_READ_SOUP_H
