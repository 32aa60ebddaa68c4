// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What every benchmark program shares: the build it reports (so that a line
// of figures can be traced to its flags), the meshes of a shared-data folder
// in a stable order, and small output helpers.

#ifndef REEB_SKELETON_BENCHMARK_SUPPORT_H
#define REEB_SKELETON_BENCHMARK_SUPPORT_H

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <sstream>
#include <string>
#include <vector>

// Set by benchmark/CMakeLists.txt; the defaults keep a hand-compiled program honest.
#ifndef REEB_SKELETON_SHARED_DIR
#define REEB_SKELETON_SHARED_DIR ""
#endif
#ifndef REEB_SKELETON_BUILD_TYPE
#define REEB_SKELETON_BUILD_TYPE "unknown"
#endif
#ifndef REEB_SKELETON_CXX_FLAGS
#define REEB_SKELETON_CXX_FLAGS "unknown"
#endif
#ifndef REEB_SKELETON_CXX_COMPILER
#define REEB_SKELETON_CXX_COMPILER __VERSION__
#endif

namespace Reeb_skeleton {
namespace benchmark {

/// Prints the `{"bench":"build",...}` line that opens every benchmark's output.
inline void print_build_line()
{
  std::printf("{\"bench\":\"build\",\"type\":\"%s\",\"flags\":\"%s\",\"compiler\":\"%s\"}\n", REEB_SKELETON_BUILD_TYPE,
              REEB_SKELETON_CXX_FLAGS, REEB_SKELETON_CXX_COMPILER);
}

/// The `.off` (and, with `with_ply`, `.ply`) files of `dir`, sorted by name so
/// that every run visits the meshes in the same order; empty if `dir` is absent.
inline std::vector<std::string> mesh_files_in(const std::string& dir, bool with_ply = true)
{
  auto ends_with = [](const std::string& f, const char* ext) {
    const std::string e(ext);
    return f.size() > e.size() && f.compare(f.size() - e.size(), e.size(), e) == 0;
  };
  std::vector<std::string> out;
  if(DIR* d = opendir(dir.c_str())) {
    while(dirent* e = readdir(d)) {
      const std::string f = e->d_name;
      if(ends_with(f, ".off") || (with_ply && ends_with(f, ".ply"))) out.push_back(f);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// `text` as the inside of a JSON string (quotes and backslashes escaped,
/// control characters blanked: error messages are one line anyway).
inline std::string json_escape(const std::string& text)
{
  std::string out;
  for(char c : text) {
    if(c == '"' || c == '\\') out += '\\';
    out += static_cast<unsigned char>(c) < 0x20 ? ' ' : c;
  }
  return out;
}

/// The items of a comma-separated list option ("a,b,,c": a, b, c).
inline std::vector<std::string> split_list(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream in(s);
  for(std::string item; std::getline(in, item, ',');)
    if(!item.empty()) out.push_back(item);
  return out;
}

/// The value of the option `argv[i]`, which moves `i` onto it; without one,
/// exits with status 2 after a line naming `program` and the option.
inline std::string option_value(int argc, char** argv, int& i, const char* program)
{
  if(i + 1 >= argc) {
    std::fprintf(stderr, "%s: %s needs a value\n", program, argv[i]);
    std::exit(2);
  }
  return argv[++i];
}

/// Seconds elapsed since `t` on the steady clock.
inline double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// The shortest of `runs` runs of `f()`, in seconds.
template <class F>
double best_of(int runs, F f)
{
  double best = 1e300;
  for(int i = 0; i < runs; ++i) {
    const auto t = std::chrono::steady_clock::now();
    f();
    best = std::min(best, seconds_since(t));
  }
  return best;
}

} // namespace benchmark
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_BENCHMARK_SUPPORT_H
