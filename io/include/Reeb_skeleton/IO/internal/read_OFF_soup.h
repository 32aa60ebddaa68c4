// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading an OFF file into a polygon soup: one parser per file, chosen by its
// header, and every failure a `Bad_input` that names the vertex or face and
// the line.  Nothing is left in the soup when a read fails.
//
// - Text OFF (every variant: OFF, COFF, NOFF, CNOFF, STOFF, 4OFF, ...) is
//   parsed here with `std::from_chars`.  Why not `CGAL::IO::read_OFF`: it
//   parses through iostreams one token at a time (measured: see
//   `benchmark/read_benchmark.cpp` and doc/io.md), casts a face's vertex
//   count from a double (a negative count is undefined behaviour), truncates
//   fractional indices silently and cannot say where a file is broken.
//   The layout is CGAL's: a vertex is its first three (four for 4OFF)
//   numbers, the rest of its line (colours, normals, texture coordinates) is
//   skipped; a face is one line "k i1 ... ik [colour]".
// - Binary OFF ("OFF BINARY", as `CGAL::IO::write_OFF` writes it with
//   `use_binary_mode`) is read with CGAL's own `File_scanner_OFF`, including
//   the colour count that ends every face (CGAL 5.5's soup reader forgets to
//   skip it and reads the next face from it).
//
// After the faces the header announces, blank lines, comments ('#' or '%'),
// the keyword "end" and DOS end-of-file bytes (0x1A) are ignored; anything
// else (another face line, text) is rejected with its line number: a file
// with more faces than its header says is corrupt, and silently dropping
// faces would be a wrong answer.

#ifndef REEB_SKELETON_IO_INTERNAL_READ_OFF_SOUP_H
#define REEB_SKELETON_IO_INTERNAL_READ_OFF_SOUP_H

#include <Reeb_skeleton/IO/internal/Flat_polygons.h>
#include <Reeb_skeleton/IO/internal/file_utilities.h>
#include <Reeb_skeleton/exceptions.h>

#include <CGAL/IO/OFF/File_scanner_OFF.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace Reeb_skeleton {
namespace IO {
namespace internal {

class Off_text_cursor
{
public:
  Off_text_cursor(const std::string& data, const std::string& path)
    : begin_(data.data()), p_(data.data()), end_(data.data() + data.size()), path_(path)
  {}

  [[noreturn]] void fail(const std::string& what, const char* at = nullptr) const
  {
    throw Bad_input(Input_problem::unreadable_file, path_ + ": " + what + " (line " + std::to_string(line_of(at ? at : p_)) + ")");
  }
  [[noreturn]] void fail(Input_problem problem, const std::string& what, const char* at) const
  {
    throw Bad_input(problem, path_ + ": " + what + " (line " + std::to_string(line_of(at)) + ")");
  }

  /// Skips blanks, line ends and comments from '#' to the end of the line.
  void skip_space()
  {
    while(p_ < end_) {
      if(*p_ == '#')
        while(p_ < end_ && *p_ != '\n') ++p_;
      else if(is_blank(*p_) || *p_ == '\n')
        ++p_;
      else
        break;
    }
  }
  /// Skips the rest of the current line, line end included.
  void skip_line()
  {
    while(p_ < end_ && *p_ != '\n') ++p_;
    if(p_ < end_) ++p_;
  }
  bool at_end()
  {
    skip_space();
    return p_ == end_;
  }
  const char* position() const { return p_; }

  /// The next token (after blanks and comments, possibly on a later line).
  std::string token()
  {
    skip_space();
    const char* b = p_;
    while(p_ < end_ && !is_blank(*p_) && *p_ != '\n' && *p_ != '#') ++p_;
    return std::string(b, p_);
  }

  /// A non-negative integer token; `what` names it in the error.
  std::size_t count(const std::string& what)
  {
    const std::string t = token();
    std::size_t x = 0;
    if(!parse_index(t, x)) {
      if(t.empty()) fail("the file ends before " + what);
      fail("'" + t + "' is not " + what);
    }
    return x;
  }

  /// A real token; an overflow ("1e999") is infinite, an underflow 0.
  bool real(double& x, std::string& text)
  {
    text = token();
    return parse_real(text, x);
  }

  /// The rest of the current line, its comment removed, as tokens.
  void line_tokens(std::vector<std::pair<const char*, const char*> >& tokens)
  {
    tokens.clear();
    while(p_ < end_ && *p_ != '\n') {
      while(p_ < end_ && is_blank(*p_)) ++p_;
      if(p_ == end_ || *p_ == '\n') break;
      if(*p_ == '#') {
        while(p_ < end_ && *p_ != '\n') ++p_;
        break;
      }
      const char* b = p_;
      while(p_ < end_ && !is_blank(*p_) && *p_ != '\n' && *p_ != '#') ++p_;
      tokens.emplace_back(b, p_);
    }
    if(p_ < end_) ++p_;
  }

  /// Checks what follows the last face (see the rule at the top of the file).
  void check_trailing(std::size_t faces)
  {
    while(p_ < end_) {
      const char* b = p_;
      while(p_ < end_ && (is_blank(*p_) || *p_ == '\x1a')) ++p_;
      const char* e = p_;
      while(e < end_ && *e != '\n') ++e;
      const std::string line(p_, e);
      std::string content = line.substr(0, line.find_last_not_of(" \t\r\f\v\x1a") + 1);
      const bool ignorable = content.empty() || content[0] == '#' || content[0] == '%' || content == "end" ||
                             content == "END";
      if(!ignorable) {
        if(content.size() > 40) content = content.substr(0, 40) + "...";
        fail("content after the " + std::to_string(faces) + " faces the header announces: '" + content +
               "' (a face count too small in the header, or a corrupt file)",
             b);
      }
      p_ = e < end_ ? e + 1 : e;
    }
  }

  static bool parse_index(const std::string& t, std::size_t& x)
  {
    const char* b = t.data() + (!t.empty() && t[0] == '+');
    const std::from_chars_result r = std::from_chars(b, t.data() + t.size(), x);
    return !t.empty() && r.ptr == t.data() + t.size() && r.ec == std::errc();
  }
  static bool parse_index(const char* b, const char* e, std::size_t& x)
  {
    if(b < e && *b == '+') ++b;
    const std::from_chars_result r = std::from_chars(b, e, x);
    return b < e && r.ptr == e && r.ec == std::errc();
  }

private:
  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
  std::size_t line_of(const char* at) const { return std::size_t(std::count(begin_, std::min(at, end_), '\n')) + 1; }

  const char* begin_;
  const char* p_;
  const char* end_;
  const std::string& path_;
};

/// Parses a text OFF file (any variant).  Throws `Bad_input` naming the
/// vertex or face and its line; `points` and `polygons` are filled only on success.
template <class Point>
void read_text_OFF(const std::string& data, const std::string& path, std::vector<Point>& points,
                   Flat_polygons& polygons)
{
  Off_text_cursor c(data, path);
  const char* header_at = (c.skip_space(), c.position());
  const std::string keyword = c.token();
  // [ST][C][N][4][n]OFF
  const bool off = keyword.size() >= 3 && keyword.compare(keyword.size() - 3, 3, "OFF") == 0 &&
                   keyword.find_first_not_of("STCN4n") == keyword.size() - 3;
  if(!off) c.fail("expected an OFF header, found '" + keyword.substr(0, 40) + "'", header_at);
  const bool homogeneous = keyword.find('4') != std::string::npos;
  if(keyword.find('n') != std::string::npos) {
    const std::size_t dimension = c.count("a dimension");
    if(dimension != 3) c.fail("nOFF files of dimension " + std::to_string(dimension) + " are not surfaces in 3D");
  }
  const std::size_t nv = c.count("the number of vertices");
  const std::size_t nf = c.count("the number of faces");
  {
    // The edge count is optional and unused; it must be on the counts' line.
    std::vector<std::pair<const char*, const char*> > rest;
    c.line_tokens(rest);
    std::size_t ne;
    if(rest.size() > 1 || (rest.size() == 1 && !Off_text_cursor::parse_index(rest[0].first, rest[0].second, ne)))
      c.fail("expected 'vertices faces [edges]' after the header");
  }
  // Every vertex and face takes at least two bytes: refuse what the file cannot hold.
  const std::string bytes = " than the " + std::to_string(data.size()) + " bytes of the file can hold";
  if(nv > data.size() / 2) c.fail("the header announces " + std::to_string(nv) + " vertices, more" + bytes);
  if(nf > data.size() / 2) c.fail("the header announces " + std::to_string(nf) + " faces, more" + bytes);

  std::vector<Point> pts;
  pts.reserve(nv);
  std::vector<std::pair<const char*, const char*> > tokens;
  const std::size_t dimension = homogeneous ? 4 : 3;
  for(std::size_t i = 0; i < nv; ++i) {
    // One vertex per line, as CGAL reads them; further numbers are colours,
    // normals or texture coordinates.
    if(c.at_end()) c.fail("the file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    const char* at = c.position();
    c.line_tokens(tokens);
    const std::string where = "vertex " + std::to_string(i);
    if(tokens.size() < dimension)
      c.fail(where + " has " + std::to_string(tokens.size()) + " coordinates instead of " + std::to_string(dimension), at);
    double x[4] = {0., 0., 0., 1.};
    for(std::size_t k = 0; k < dimension; ++k) {
      const std::string text(tokens[k].first, tokens[k].second);
      if(!parse_real(text, x[k])) c.fail(where + ": '" + text.substr(0, 40) + "' is not a number", at);
      if(!std::isfinite(x[k]))
        c.fail(Input_problem::non_finite_coordinate, where + " has a non-finite coordinate '" + text.substr(0, 40) + "'", at);
    }
    if(homogeneous) {
      for(int k = 0; k < 3; ++k) x[k] /= x[3];
      if(!(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2])))
        c.fail(Input_problem::non_finite_coordinate, where + " has the homogeneous weight 0", at);
    }
    pts.emplace_back(x[0], x[1], x[2]);
  }

  Flat_polygons polys;
  polys.reserve(nf, 3 * nf);
  for(std::size_t f = 0; f < nf; ++f) {
    if(c.at_end()) c.fail("the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    const char* at = c.position();
    c.line_tokens(tokens);
    const std::string where = "face " + std::to_string(f);
    std::size_t k = 0;
    if(!Off_text_cursor::parse_index(tokens[0].first, tokens[0].second, k))
      c.fail(where + ": '" + std::string(tokens[0].first, tokens[0].second).substr(0, 40) + "' is not a vertex count",
             at);
    if(k + 1 > tokens.size())
      c.fail(where + " announces " + std::to_string(k) + " vertices but lists " + std::to_string(tokens.size() - 1),
             at);
    std::size_t* out = polys.add(k);
    for(std::size_t j = 0; j < k; ++j)
      if(!Off_text_cursor::parse_index(tokens[j + 1].first, tokens[j + 1].second, out[j]))
        c.fail(where + ": '" + std::string(tokens[j + 1].first, tokens[j + 1].second).substr(0, 40) +
                 "' is not a vertex index",
               at);
    // Further tokens are the face's colour.
  }
  c.check_trailing(nf);
  points.swap(pts);
  polygons = std::move(polys);
}

/// Where the counts of a binary OFF (or SKEL) header start, the header read
/// as CGAL 5.5's `File_header_OFF` reads it: blanks and `#` lines, the
/// keyword (its first character, then alphanumerics up to one terminating
/// character of any kind, which CGAL consumes: "COFF;BINARY" is a binary
/// header to CGAL), blanks and `#` lines, `BINARY`, the rest of its line.
/// `std::string::npos` when the data is not such a header.
inline std::size_t binary_OFF_body(const std::string& data, bool& skel, bool& n_dimensional)
{
  std::size_t at = 0;
  auto skip_blanks_and_comments = [&] {
    while(at < data.size()) {
      if(data[at] == '#')
        while(at < data.size() && data[at] != '\n') ++at;
      else if(std::isspace(static_cast<unsigned char>(data[at])))
        ++at;
      else
        break;
    }
  };
  skip_blanks_and_comments();
  if(at == data.size()) return std::string::npos;
  const std::size_t keyword = at++;
  while(at < data.size() && std::isalnum(static_cast<unsigned char>(data[at]))) ++at;
  const std::string word = data.substr(keyword, at - keyword);
  if(at < data.size()) ++at; // the terminator
  skel = word.size() >= 4 && word.compare(word.size() - 4, 4, "SKEL") == 0;
  if(!skel && (word.size() < 3 || word.compare(word.size() - 3, 3, "OFF") != 0)) return std::string::npos;
  const std::size_t suffix = skel ? 4 : 3;
  n_dimensional = word.size() > suffix && word[word.size() - suffix - 1] == 'n';
  skip_blanks_and_comments();
  if(data.compare(at, 6, "BINARY") != 0) return std::string::npos;
  at += 6;
  if(at < data.size() && data[at++] != '\n')
    while(at < data.size() && data[at++] != '\n') {}
  return at;
}

/// True when `data` starts with a binary OFF header (`binary_OFF_body`).
inline bool is_binary_OFF(const std::string& data)
{
  bool skel = false, n_dimensional = false;
  return binary_OFF_body(data, skel, n_dimensional) != std::string::npos;
}

/// The vertex, face and edge counts of a binary OFF header: big-endian 32-bit
/// integers after `binary_OFF_body`, a dimension first for `nOFF`, no edge
/// count for SKEL; false when the file ends before them.
/// Needed because CGAL computes `2 * ne` and `int(2.1 * (nv + nf))` from them
/// before any check: counts near 2^31 overflow the int (undefined behaviour,
/// found by the fuzzer on `OFF BINARY` followed by arbitrary bytes).
inline bool binary_OFF_counts(const std::string& data, long long& nv, long long& nf, long long& ne)
{
  bool skel = false, n_dimensional = false;
  std::size_t at = binary_OFF_body(data, skel, n_dimensional);
  if(at == std::string::npos) return false;
  auto int32 = [&](long long& v) {
    if(at + 4 > data.size()) return false;
    std::uint32_t u = 0;
    for(int k = 0; k < 4; ++k) u = (u << 8) | static_cast<unsigned char>(data[at++]);
    v = static_cast<std::int32_t>(u);
    return true;
  };
  long long dimension = 0;
  if(n_dimensional && !int32(dimension)) return false;
  ne = 0;
  return int32(nv) && int32(nf) && (skel || int32(ne));
}

/// Reads a binary OFF file with CGAL's scanner.  Counts are bounded by the
/// bytes of the file before anything is allocated.
template <class Point>
void read_binary_OFF(const std::string& data, const std::string& path, std::vector<Point>& points,
                     Flat_polygons& polygons)
{
  auto fail = [&](const std::string& what) { throw Bad_input(Input_problem::unreadable_file, path + ": " + what); };
  // A binary vertex takes 12 bytes, a face at least 8: checked before CGAL's
  // header reader sees counts it would overflow on (binary_OFF_counts).
  // Called on data that `is_binary_OFF` accepted: the counts follow the header.
  long long header_nv = 0, header_nf = 0, header_ne = 0;
  if(!binary_OFF_counts(data, header_nv, header_nf, header_ne))
    fail("the binary header ends before its vertex and face counts");
  if(header_nv < 0 || static_cast<unsigned long long>(header_nv) > data.size() / 12)
    fail("the binary header announces " + std::to_string(header_nv) + " vertices, more than the file can hold");
  if(header_nf < 0 || static_cast<unsigned long long>(header_nf) > data.size() / 8)
    fail("the binary header announces " + std::to_string(header_nf) + " faces, more than the file can hold");
  // Binary OFF stores no edges: the count is unused, but CGAL doubles it.
  if(header_ne <= -(1LL << 30) || header_ne >= (1LL << 30))
    fail("the binary header's edge count " + std::to_string(header_ne) + " is out of range");
  Memory_streambuf buf(data.data(), data.size());
  std::istream is(&buf);
  CGAL::File_scanner_OFF scanner(is, /*verbose*/ false);
  if(!is || !scanner.binary()) fail("cannot read the binary OFF header");
  const std::size_t nv = scanner.size_of_vertices(), nf = scanner.size_of_facets();
  // A binary vertex takes 12 bytes, a face at least 8.
  if(nv > data.size() / 12) fail("the binary header announces " + std::to_string(nv) + " vertices, more than the file can hold");
  if(nf > data.size() / 8) fail("the binary header announces " + std::to_string(nf) + " faces, more than the file can hold");
  std::vector<Point> pts;
  pts.reserve(nv);
  for(std::size_t i = 0; i < nv; ++i) {
    double x = 0., y = 0., z = 0., w = 1.;
    scanner.scan_vertex(x, y, z, w);
    scanner.skip_to_next_vertex(i); // normals, colours
    if(!is) fail("the file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    x /= w, y /= w, z /= w;
    if(!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z)))
      throw Bad_input(Input_problem::non_finite_coordinate,
                      path + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
    pts.emplace_back(x, y, z);
  }
  Flat_polygons polys;
  polys.reserve(nf, 3 * nf);
  for(std::size_t f = 0; f < nf; ++f) {
    std::size_t k = 0;
    scanner.scan_facet(k, f);
    if(!is) fail("the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    if(k > (data.size() - std::size_t(is.tellg())) / 4)
      fail("face " + std::to_string(f) + " announces " + std::to_string(std::int32_t(k)) + " vertices");
    std::size_t* out = polys.add(k);
    for(std::size_t j = 0; j < k; ++j) {
      scanner.scan_facet_vertex_index(out[j], j + 1, f);
      if(!is) fail("face " + std::to_string(f) + " refers to a vertex index out of range, or the file ends in it");
    }
    scanner.skip_to_next_facet(f);
    if(!is) fail("face " + std::to_string(f) + " has a bad colour count, or the file ends in it");
  }
  points.swap(pts);
  polygons = std::move(polys);
}

/// Reads the OFF file held in `data`.
template <class Point>
void read_OFF_soup(const std::string& data, const std::string& path, std::vector<Point>& points,
                   Flat_polygons& polygons)
{
  if(is_binary_OFF(data))
    read_binary_OFF(data, path, points, polygons);
  else
    read_text_OFF(data, path, points, polygons);
}

} // namespace internal
} // namespace IO
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_IO_INTERNAL_READ_OFF_SOUP_H
