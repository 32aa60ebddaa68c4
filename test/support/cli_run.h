// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Running the `reeb_skeleton` program as a user would, for the tests of the
// program (test_cli, test_corpus, test_stress): its exit code, stdout and
// stderr, and files in a temporary folder.

#ifndef REEB_SKELETON_TEST_SUPPORT_CLI_RUN_H
#define REEB_SKELETON_TEST_SUPPORT_CLI_RUN_H

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#ifndef REEB_SKELETON_CLI
#error "REEB_SKELETON_CLI must name the reeb_skeleton executable"
#endif

namespace Reeb_skeleton {
namespace testing {

struct Cli_run
{
  int code;
  std::string out, err;
};

/// A folder for this test program's files (one per process).
inline std::string cli_temp_dir()
{
  static const std::string dir = [] {
    char pattern[] = "/tmp/reeb_skeleton_cli_XXXXXX";
    const char* d = mkdtemp(pattern);
    if(!d) throw std::runtime_error("mkdtemp failed");
    return std::string(d);
  }();
  return dir;
}

inline std::string slurp(const std::string& path)
{
  std::ifstream is(path, std::ios::binary);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

/// Runs the program with `args` (a shell fragment: quote file names).
inline Cli_run run_cli(const std::string& args)
{
  const std::string out = cli_temp_dir() + "/stdout.txt", err = cli_temp_dir() + "/stderr.txt";
  const std::string cmd = std::string("'") + REEB_SKELETON_CLI + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

/// Writes `content` (bytes) to `name` in the temporary folder; returns its path.
inline std::string write_temp_file(const std::string& name, const std::string& content)
{
  const std::string path = cli_temp_dir() + "/" + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

inline std::size_t count_lines(const std::string& s)
{
  std::size_t n = 0;
  for(char c : s) n += c == '\n';
  return n;
}

inline std::string quoted(const std::string& path) { return "'" + path + "'"; }

} // namespace testing
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_TEST_SUPPORT_CLI_RUN_H
