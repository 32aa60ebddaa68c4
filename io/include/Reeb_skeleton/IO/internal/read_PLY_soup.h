// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A small PLY reader (ascii, binary little and big endian) that fills a
// polygon soup from a file held in memory.
//
// Why not `CGAL::IO::read_PLY`: in CGAL 5.5 it ignores `tristrips` elements
// (it returns `true` with no face for e.g. the Cyberware Igea scan), it trusts
// list counts (a truncated or corrupt binary file makes it `resize()` a face to
// an arbitrary, possibly gigantic, size from an uninitialised buffer) and it
// cannot say where a file is broken.  This reader bounds every count by the
// bytes left in the file and names the element and item it failed on.

#ifndef REEB_SKELETON_IO_INTERNAL_READ_PLY_SOUP_H
#define REEB_SKELETON_IO_INTERNAL_READ_PLY_SOUP_H

#include <Reeb_skeleton/IO/internal/format_number.h>
#include <Reeb_skeleton/exceptions.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace Reeb_skeleton {
namespace IO {
namespace internal {

enum class Ply_type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

inline bool parse_ply_type(const std::string& s, Ply_type& t)
{
  if(s == "char"   || s == "int8")    { t = Ply_type::int8;    return true; }
  if(s == "uchar"  || s == "uint8")   { t = Ply_type::uint8;   return true; }
  if(s == "short"  || s == "int16")   { t = Ply_type::int16;   return true; }
  if(s == "ushort" || s == "uint16")  { t = Ply_type::uint16;  return true; }
  if(s == "int"    || s == "int32")   { t = Ply_type::int32;   return true; }
  if(s == "uint"   || s == "uint32")  { t = Ply_type::uint32;  return true; }
  if(s == "float"  || s == "float32") { t = Ply_type::float32; return true; }
  if(s == "double" || s == "float64") { t = Ply_type::float64; return true; }
  return false;
}

inline std::size_t ply_type_size(Ply_type t)
{
  switch(t) {
    case Ply_type::int8: case Ply_type::uint8:     return 1;
    case Ply_type::int16: case Ply_type::uint16:   return 2;
    case Ply_type::int32: case Ply_type::uint32:
    case Ply_type::float32:                        return 4;
    case Ply_type::float64:                        return 8;
  }
  return 1;
}

struct Ply_property
{
  std::string name;
  bool is_list = false;
  Ply_type count_type = Ply_type::uint8;
  Ply_type type = Ply_type::float32;
};

struct Ply_element
{
  std::string name;
  std::size_t count = 0;
  std::vector<Ply_property> properties;
};

enum class Ply_format { ascii, binary_little_endian, binary_big_endian };

// Reads numbers one by one from the body of the file.
class Ply_cursor
{
public:
  Ply_cursor(const char* begin, const char* end, Ply_format format)
    : p_(begin), end_(end), format_(format)
  {
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    swap_ = (format == Ply_format::binary_little_endian) != (first == 1);
  }

  std::size_t bytes_left() const { return std::size_t(end_ - p_); }

  // `false` at the end of the data or on text that is not a number of type `t`.
  bool read(Ply_type t, double& v)
  {
    return format_ == Ply_format::ascii ? read_ascii(t, v) : read_binary(t, v);
  }

private:
  bool read_binary(Ply_type t, double& v)
  {
    const std::size_t n = ply_type_size(t);
    if(bytes_left() < n)
      return false;
    unsigned char b[8];
    std::memcpy(b, p_, n);
    p_ += n;
    if(swap_)
      for(std::size_t i = 0; i < n / 2; ++i)
        std::swap(b[i], b[n - 1 - i]);
    switch(t) {
      case Ply_type::int8:    { std::int8_t x;   std::memcpy(&x, b, 1); v = x; break; }
      case Ply_type::uint8:   { std::uint8_t x;  std::memcpy(&x, b, 1); v = x; break; }
      case Ply_type::int16:   { std::int16_t x;  std::memcpy(&x, b, 2); v = x; break; }
      case Ply_type::uint16:  { std::uint16_t x; std::memcpy(&x, b, 2); v = x; break; }
      case Ply_type::int32:   { std::int32_t x;  std::memcpy(&x, b, 4); v = x; break; }
      case Ply_type::uint32:  { std::uint32_t x; std::memcpy(&x, b, 4); v = x; break; }
      case Ply_type::float32: { float x;         std::memcpy(&x, b, 4); v = x; break; }
      case Ply_type::float64: { double x;        std::memcpy(&x, b, 8); v = x; break; }
    }
    return true;
  }

  bool read_ascii(Ply_type t, double& v)
  {
    while(p_ != end_ && is_space(*p_))
      ++p_;
    const char* b = p_;
    while(p_ != end_ && !is_space(*p_))
      ++p_;
    if(b == p_)
      return false;
    if(t == Ply_type::float32 || t == Ply_type::float64) {
      const std::from_chars_result r = std::from_chars(b + (*b == '+'), p_, v);
      if(r.ptr != p_ || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range))
        return false;
      if(r.ec == std::errc::result_out_of_range) // from_chars leaves v unset: overflow is inf, underflow 0
        v = std::strtod(std::string(b, p_).c_str(), nullptr);
      return true;
    }
    long long x = 0;
    const std::from_chars_result r = std::from_chars(b + (*b == '+'), p_, x);
    if(r.ptr != p_ || r.ec != std::errc())
      return false;
    v = double(x);
    return true;
  }

  static bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t' || c == '\f' || c == '\v'; }

  const char* p_;
  const char* end_;
  Ply_format format_;
  bool swap_;
};

// Throws `Bad_input(unreadable_file)` with "<path>: <what>".
[[noreturn]] inline void ply_fail(const std::string& path, const std::string& what)
{
  throw Bad_input(Input_problem::unreadable_file, path + ": " + what);
}

inline std::size_t parse_ply_header(const std::string& data, const std::string& path,
                                    Ply_format& format, std::vector<Ply_element>& elements)
{
  std::size_t pos = 0, line_number = 0;
  bool format_seen = false;
  for(;;) {
    if(pos >= data.size())
      ply_fail(path, "PLY header has no end_header line");
    std::size_t eol = data.find('\n', pos);
    if(eol == std::string::npos)
      eol = data.size();
    std::string line = data.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_number;
    if(!line.empty() && line.back() == '\r')
      line.pop_back();
    std::istringstream iss(line);
    std::string keyword;
    iss >> keyword;
    const std::string where = "PLY header line " + std::to_string(line_number) + ": ";
    if(line_number == 1) {
      if(keyword != "ply")
        ply_fail(path, "not a PLY file (the first line is not 'ply')");
      continue;
    }
    if(keyword.empty() || keyword == "comment" || keyword == "obj_info")
      continue;
    if(keyword == "end_header")
      break;
    if(keyword == "format") {
      std::string f;
      iss >> f;
      if(f == "ascii")                     format = Ply_format::ascii;
      else if(f == "binary_little_endian") format = Ply_format::binary_little_endian;
      else if(f == "binary_big_endian")    format = Ply_format::binary_big_endian;
      else ply_fail(path, where + "unknown format '" + f + "'");
      format_seen = true;
    } else if(keyword == "element") {
      Ply_element e;
      long long n = -1;
      if(!(iss >> e.name >> n) || n < 0)
        ply_fail(path, where + "malformed element line '" + line + "'");
      e.count = std::size_t(n);
      elements.push_back(e);
    } else if(keyword == "property") {
      if(elements.empty())
        ply_fail(path, where + "property before any element");
      Ply_property p;
      std::string t;
      iss >> t;
      if(t == "list") {
        std::string ct, it;
        p.is_list = true;
        if(!(iss >> ct >> it >> p.name) || !parse_ply_type(ct, p.count_type) || !parse_ply_type(it, p.type))
          ply_fail(path, where + "malformed list property '" + line + "'");
      } else if(!parse_ply_type(t, p.type) || !(iss >> p.name)) {
        ply_fail(path, where + "malformed property '" + line + "'");
      }
      elements.back().properties.push_back(p);
    } else {
      ply_fail(path, where + "unknown keyword '" + keyword + "'");
    }
  }
  if(!format_seen)
    ply_fail(path, "PLY header has no format line");
  return std::min(pos, data.size());
}

/// Appends the vertices of the `vertex` element to `points` and the faces of
/// the `face` (list `vertex_indices` or `vertex_index`) and `tristrips`
/// elements to `polygons`, in file order.  Other elements are skipped.
/// Indices are not range-checked here.
template <class Point, class Polygon>
void read_PLY_soup(const std::string& data, const std::string& path,
                   std::vector<Point>& points, std::vector<Polygon>& polygons)
{
  Ply_format format = Ply_format::ascii;
  std::vector<Ply_element> elements;
  const std::size_t body = parse_ply_header(data, path, format, elements);
  Ply_cursor in(data.data() + body, data.data() + data.size(), format);
  // Smallest size a value can take, to bound counts by the bytes that remain.
  auto min_bytes = [format](Ply_type t) { return format == Ply_format::ascii ? std::size_t(2) : ply_type_size(t); };

  std::vector<double> list;
  for(const Ply_element& e : elements) {
    const bool is_vertex = (e.name == "vertex" || e.name == "vertices");
    const bool is_face = (e.name == "face" || e.name == "faces");
    const bool is_strip = (e.name == "tristrips");
    int ix = -1, iy = -1, iz = -1, iindices = -1;
    for(std::size_t k = 0; k < e.properties.size(); ++k) {
      const Ply_property& p = e.properties[k];
      if(!p.is_list) {
        if(p.name == "x") ix = int(k);
        if(p.name == "y") iy = int(k);
        if(p.name == "z") iz = int(k);
      } else if(p.name == "vertex_indices" || p.name == "vertex_index") {
        iindices = int(k);
      }
    }
    if(is_vertex && (ix < 0 || iy < 0 || iz < 0))
      ply_fail(path, "the PLY vertex element lacks an x, y or z property");
    if((is_face || is_strip) && iindices < 0)
      ply_fail(path, "the PLY " + e.name + " element has no vertex_indices list");
    // An element without properties holds no bytes, whatever its count: a
    // count of 2^62 must not become a loop of 2^62 empty reads.
    if(e.properties.empty())
      continue;

    // A file cannot hold more items than it has bytes left.
    std::size_t item_bytes = 0;
    for(const Ply_property& p : e.properties)
      item_bytes += min_bytes(p.is_list ? p.count_type : p.type);
    if(item_bytes > 0 && e.count > (in.bytes_left() + 1) / item_bytes)
      ply_fail(path, "the PLY header announces " + std::to_string(e.count) + " " + e.name +
                     " items but the file has only " + std::to_string(in.bytes_left()) + " bytes after it");
    if(is_vertex)
      points.reserve(points.size() + e.count);
    if(is_face)
      polygons.reserve(polygons.size() + e.count);

    for(std::size_t i = 0; i < e.count; ++i) {
      // Named only when a message needs it (a string per item costs more than the item).
      auto item_name = [&e, i] { return e.name + " " + std::to_string(i); };
      double c[3] = {0, 0, 0};
      for(std::size_t k = 0; k < e.properties.size(); ++k) {
        const Ply_property& p = e.properties[k];
        double v = 0;
        if(!p.is_list) {
          if(!in.read(p.type, v))
            ply_fail(path, "cannot read property '" + p.name + "' of " + item_name() + " of " +
                           std::to_string(e.count) + (in.bytes_left() == 0 ? " (truncated file)" : ""));
          if(int(k) == ix) c[0] = v;
          if(int(k) == iy) c[1] = v;
          if(int(k) == iz) c[2] = v;
          continue;
        }
        double n = 0;
        if(!in.read(p.count_type, n))
          ply_fail(path, "cannot read the length of list '" + p.name + "' of " + item_name() +
                         (in.bytes_left() == 0 ? " (truncated file)" : ""));
        if(!(n >= 0) || n != std::floor(n))
          ply_fail(path, "list '" + p.name + "' of " + item_name() + " has an invalid length " + format_double(n));
        // Compared as doubles: a float count may exceed every integer type.
        if(n > double((in.bytes_left() + 1) / min_bytes(p.type)))
          ply_fail(path, "list '" + p.name + "' of " + item_name() + " announces " + format_double(n) +
                         " values but only " + std::to_string(in.bytes_left()) +
                         " bytes remain (truncated or corrupt file)");
        const bool keep = int(k) == iindices && (is_face || is_strip);
        if(keep)
          list.clear();
        for(std::size_t j = 0; j < std::size_t(n); ++j) {
          if(!in.read(p.type, v))
            ply_fail(path, "cannot read value " + std::to_string(j) + " of list '" + p.name + "' of " + item_name() +
                           (in.bytes_left() == 0 ? " (truncated file)" : ""));
          if(keep)
            list.push_back(v);
        }
      }
      if(is_vertex) {
        points.push_back(Point(c[0], c[1], c[2]));
        continue;
      }
      if(!is_face && !is_strip)
        continue;
      // Indices of float type may be fractional or beyond every size_t (the
      // conversion would be undefined); the range check against the vertex
      // count comes later, on the soup.
      constexpr double largest_index = 9007199254740992.0; // 2^53: every integer below is exact
      for(double v : list)
        if(v != std::floor(v) || v < (is_strip ? -1 : 0) || v >= largest_index)
          ply_fail(path, item_name() + " has an invalid vertex index " + format_double(v));
      if(is_face) {
        polygons.emplace_back();
        for(double v : list)
          polygons.back().push_back(std::size_t(v));
        continue;
      }
      // A strip (a b c d ...) holds the triangles (a b c), (c b d), ... with
      // alternating orientation; -1 restarts it.  Triangles with a repeated
      // index only turn the strip around and are not faces.
      std::size_t run = 0;
      for(std::size_t j = 0; j < list.size(); ++j) {
        if(list[j] < 0) { run = 0; continue; }
        if(++run < 3)
          continue;
        std::size_t a = std::size_t(list[j - 2]), b = std::size_t(list[j - 1]), d = std::size_t(list[j]);
        if(run % 2 == 0)
          std::swap(a, b);
        if(a == b || b == d || a == d)
          continue;
        polygons.emplace_back();
        polygons.back().push_back(a);
        polygons.back().push_back(b);
        polygons.back().push_back(d);
      }
    }
  }
}

} // namespace internal
} // namespace IO
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_IO_INTERNAL_READ_PLY_SOUP_H
