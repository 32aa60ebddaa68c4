// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// File and text helpers shared by the readers and writers of the package.

#ifndef REEB_SKELETON_IO_INTERNAL_FILE_UTILITIES_H
#define REEB_SKELETON_IO_INTERNAL_FILE_UTILITIES_H

#include <Reeb_skeleton/exceptions.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ios>
#include <sstream>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace Reeb_skeleton {
namespace IO {
namespace internal {

// An istream over bytes already in memory (seekable, as CGAL's STL reader needs).
class Memory_streambuf : public std::streambuf
{
public:
  Memory_streambuf(const char* b, std::size_t n)
  {
    char* p = const_cast<char*>(b); // read-only: no put area is set
    setg(p, p, p + n);
  }

protected:
  pos_type seekoff(off_type off, std::ios_base::seekdir dir,
                   std::ios_base::openmode which = std::ios_base::in) override
  {
    if(!(which & std::ios_base::in))
      return pos_type(off_type(-1));
    char* target = (dir == std::ios_base::beg ? eback() : dir == std::ios_base::cur ? gptr() : egptr()) + off;
    if(target < eback() || target > egptr())
      return pos_type(off_type(-1));
    setg(eback(), target, egptr());
    return pos_type(off_type(target - eback()));
  }
  pos_type seekpos(pos_type pos, std::ios_base::openmode which = std::ios_base::in) override
  {
    return seekoff(off_type(pos), std::ios_base::beg, which);
  }
};

inline std::vector<std::string> split_tokens(const std::string& line)
{
  std::vector<std::string> t;
  std::istringstream iss(line);
  std::string s;
  while(iss >> s)
    t.push_back(s);
  return t;
}

// Parses the whole token as a real, accepting nan/inf and overflow (-> inf).
inline bool parse_real(const std::string& s, double& v)
{
  if(s.empty())
    return false;
  const char* b = s.data() + (s[0] == '+');
  const char* e = s.data() + s.size();
  const std::from_chars_result r = std::from_chars(b, e, v);
  if(r.ptr != e || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range))
    return false;
  if(r.ec == std::errc::result_out_of_range)
    v = std::strtod(s.c_str(), nullptr);
  return true;
}

inline bool parse_integer(const std::string& s, long long& v)
{
  if(s.empty())
    return false;
  const char* b = s.data() + (s[0] == '+');
  const char* e = s.data() + s.size();
  const std::from_chars_result r = std::from_chars(b, e, v);
  return r.ptr == e && r.ec == std::errc();
}

inline std::string lower_extension(const std::string& path)
{
  const std::string name = std::filesystem::path(path).filename().string();
  const std::size_t dot = name.rfind('.');
  if(dot == std::string::npos || dot == 0)
    return std::string();
  std::string ext = name.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

inline std::string read_file_bytes(const std::string& path)
{
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if(ec || !std::filesystem::exists(st))
    throw Bad_input(Input_problem::unreadable_file, path + ": no such file");
  if(std::filesystem::is_directory(st))
    throw Bad_input(Input_problem::unreadable_file, path + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if(!in)
    throw Bad_input(Input_problem::unreadable_file, path + ": cannot open (" + std::strerror(errno) + ")");
  std::string data;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if(size > 0) {
    data.resize(std::size_t(size));
    in.seekg(0, std::ios::beg);
    in.read(&data[0], size);
    if(!in)
      throw Bad_input(Input_problem::unreadable_file, path + ": read error");
  } else {
    // Not seekable (a pipe): read as a stream.
    in.clear();
    in.seekg(0, std::ios::beg);
    std::ostringstream os;
    os << in.rdbuf();
    data = os.str();
  }
  if(data.empty())
    throw Bad_input(Input_problem::unreadable_file, path + ": the file is empty (0 bytes)");
  return data;
}

} // namespace internal

/// A file that could not be written completely (full disk, I/O error, no
/// permission).  `what()` is one line naming the file and the reason.
struct Write_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

namespace internal {

/// An output file that appears complete or not at all: a regular file is
/// written under a temporary name in the same folder and renamed onto `path`
/// by `commit()` (atomic on POSIX), so a failed write never leaves a partial
/// file that looks finished.  Paths that are not regular files (`/dev/full`,
/// `/dev/stdout`, a pipe, a symbolic link) are written in place.  Every
/// failure, including one at the final flush, throws `Write_error`.
class Output_file
{
public:
  explicit Output_file(const std::string& path) : path_(path)
  {
    std::error_code ec;
    const std::filesystem::file_status st = std::filesystem::symlink_status(path, ec);
    const bool in_place = !ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st);
    if(in_place) {
      target_ = path;
    } else {
      static unsigned counter = 0;
      const std::filesystem::path p(path);
      target_ = (p.parent_path() / ("." + p.filename().string() + ".tmp" + std::to_string(::getpid()) + "_" +
                                    std::to_string(counter++)))
                  .string();
    }
    os_.open(target_, std::ios::binary | std::ios::trunc);
    if(!os_)
      throw Write_error("cannot write '" + path_ + "': " + std::strerror(errno));
  }
  Output_file(const Output_file&) = delete;
  Output_file& operator=(const Output_file&) = delete;
  ~Output_file()
  {
    if(!committed_ && target_ != path_) {
      os_.close();
      std::error_code ec;
      std::filesystem::remove(target_, ec);
    }
  }

  std::ostream& stream() { return os_; }

  /// Flushes, checks and closes the stream, then renames the file onto its path.
  void commit()
  {
    errno = 0;
    os_.flush();
    const bool flushed = bool(os_);
    const int flush_errno = errno;
    os_.close();
    if(!flushed || !os_)
      throw Write_error("cannot write '" + path_ + "': " +
                        (flush_errno ? std::strerror(flush_errno) : errno ? std::strerror(errno) : "write error"));
    if(target_ != path_) {
      std::error_code ec;
      std::filesystem::rename(target_, path_, ec);
      if(ec)
        throw Write_error("cannot write '" + path_ + "': " + ec.message());
    }
    committed_ = true;
  }

private:
  std::string path_, target_;
  std::ofstream os_;
  bool committed_ = false;
};

/// Runs `write(os)` on an `Output_file` for `path` and commits it.
template <class Write>
void write_file(const std::string& path, Write write)
{
  Output_file out(path);
  write(out.stream());
  out.commit();
}

} // namespace internal
} // namespace IO
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_IO_INTERNAL_FILE_UTILITIES_H
