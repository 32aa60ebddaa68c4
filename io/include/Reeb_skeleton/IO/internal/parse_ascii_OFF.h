// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A fast path for the common ASCII OFF file.
//
// Why not CGAL's reader: `CGAL::IO::read_OFF` parses through iostreams, one
// token at a time, about 2 s for a 1M-face file, which is most of the
// package's whole pipeline at that size.  This parser reads the bytes once
// with `std::from_chars` (about 10x faster).  It accepts only the plain
// "OFF" header with numbers it can parse; on anything else (NOFF, COFF,
// binary, nan, a truncated file...) it returns false and the caller goes
// through CGAL's reader and its diagnostics, so no error message is lost.

#ifndef REEB_SKELETON_IO_INTERNAL_PARSE_ASCII_OFF_H
#define REEB_SKELETON_IO_INTERNAL_PARSE_ASCII_OFF_H

#include <Reeb_skeleton/IO/internal/Flat_polygons.h>
#include <Reeb_skeleton/exceptions.h>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

namespace Reeb_skeleton {
namespace IO {
namespace internal {

class Ascii_OFF_cursor
{
public:
  explicit Ascii_OFF_cursor(const std::string& data) : p_(data.data()), end_(data.data() + data.size()) {}

  /// Skips blanks, and comments from '#' to the end of the line.
  void skip_space()
  {
    while(p_ < end_) {
      if(*p_ == '#')
        while(p_ < end_ && *p_ != '\n') ++p_;
      else if(*p_ == ' ' || *p_ == '\t' || *p_ == '\r' || *p_ == '\n')
        ++p_;
      else
        break;
    }
  }
  /// Skips the rest of the current line (face colours).
  void skip_line()
  {
    while(p_ < end_ && *p_ != '\n') ++p_;
  }
  bool word(const char* w)
  {
    skip_space();
    const char* q = p_;
    for(; *w; ++w, ++q)
      if(q >= end_ || *q != *w) return false;
    if(q < end_ && !(*q == ' ' || *q == '\t' || *q == '\r' || *q == '\n')) return false;
    p_ = q;
    return true;
  }
  template <class Number>
  bool number(Number& x)
  {
    skip_space();
    if(p_ < end_ && *p_ == '+') ++p_; // from_chars does not take a leading '+'
    const std::from_chars_result r = std::from_chars(p_, end_, x);
    // An index such as "0.5" or "1e3": CGAL would truncate it silently.
    if(std::is_integral<Number>::value && r.ec == std::errc() && r.ptr < end_ &&
       (*r.ptr == '.' || *r.ptr == 'e' || *r.ptr == 'E'))
      fractional_ = true;
    if(r.ec != std::errc() || (r.ptr < end_ && !(*r.ptr == ' ' || *r.ptr == '\t' || *r.ptr == '\r' ||
                                                *r.ptr == '\n' || *r.ptr == '#')))
      return false;
    p_ = r.ptr;
    return true;
  }
  /// True when only blanks and comments remain.
  bool at_end()
  {
    skip_space();
    return p_ == end_;
  }
  bool fractional() const { return fractional_; }
  bool on_same_line() const
  {
    for(const char* q = p_; q < end_ && *q != '\n'; ++q)
      if(!(*q == ' ' || *q == '\t' || *q == '\r')) return *q != '#';
    return false;
  }

private:
  const char* p_;
  const char* end_;
  bool fractional_ = false;
};

/// Parses a plain ASCII OFF file; false when it is anything else.
/// Throws `Bad_input` on a vertex index that is not an integer.
template <class Point>
bool parse_ascii_OFF(const std::string& data, const std::string& path, std::vector<Point>& points,
                     Flat_polygons& polygons)
{
  Ascii_OFF_cursor c(data);
  std::size_t nv = 0, nf = 0, ne = 0;
  if(!c.word("OFF") || !c.number(nv) || !c.number(nf) || !c.number(ne)) return false;
  // Every vertex and face takes at least two bytes: refuse impossible counts.
  if(nv > data.size() / 2 || nf > data.size() / 2) return false;
  points.clear();
  polygons.clear();
  points.reserve(nv);
  for(std::size_t i = 0; i < nv; ++i) {
    double x, y, z;
    if(!c.number(x) || !c.number(y) || !c.number(z)) return false;
    if(!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) return false;
    if(c.on_same_line()) return false; // vertex colours or normals: not plain OFF
    points.emplace_back(x, y, z);
  }
  polygons.reserve(nf, 3 * nf);
  for(std::size_t i = 0; i < nf; ++i) {
    std::size_t k;
    if(!c.number(k) || k > data.size() / 2) return false;
    std::size_t* f = polygons.add(k);
    for(std::size_t j = 0; j < k; ++j)
      if(!c.number(f[j])) {
        if(c.fractional())
          throw Bad_input(Input_problem::unreadable_file,
                          path + ": face " + std::to_string(i) + " has a vertex index that is not an integer");
        return false;
      }
    c.skip_line(); // an optional face colour
  }
  return c.at_end();
}

} // namespace internal
} // namespace IO
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_IO_INTERNAL_PARSE_ASCII_OFF_H
