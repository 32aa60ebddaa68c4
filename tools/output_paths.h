// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Checks of the output paths before any work: a run of minutes must not end
// on a folder that does not exist, nor overwrite its own input.

#ifndef REEB_SKELETON_TOOLS_OUTPUT_PATHS_H
#define REEB_SKELETON_TOOLS_OUTPUT_PATHS_H

#include "cli_options.h"

#include <filesystem>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <unistd.h>

namespace reeb_skeleton_cli {

/// The same file as far as the file system can tell: `equivalent` when both
/// exist, otherwise the same absolute, normalised path.
inline bool same_file(const std::string& a, const std::string& b)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if(fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool eq = fs::equivalent(a, b, ec);
    if(!ec) return eq;
  }
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return ca == cb;
}

/// Throws `Usage_error` naming the option when an output cannot be written
/// where asked: it names the input mesh or another output, it is a folder,
/// or its folder does not exist or is not writable.
inline void check_output_paths(const Options& o)
{
  namespace fs = std::filesystem;
  const std::vector<std::pair<std::string, std::string> > outputs = o.outputs();
  for(std::size_t i = 0; i < outputs.size(); ++i) {
    const std::string& option = outputs[i].first;
    const std::string& path = outputs[i].second;
    for(const std::string& mesh : o.meshes.empty() ? std::vector<std::string>(1, o.mesh) : o.meshes)
      if(same_file(path, mesh)) throw Usage_error(option + " '" + path + "' names the input mesh '" + mesh + "'");
    for(std::size_t j = 0; j < i; ++j)
      if(same_file(path, outputs[j].second))
        throw Usage_error(option + " and " + outputs[j].first + " name the same file '" + path + "'");
    std::error_code ec;
    if(fs::is_directory(path, ec))
      throw Usage_error(option + " '" + path + "' is a folder");
    fs::path folder = fs::path(path).parent_path();
    if(folder.empty()) folder = ".";
    if(!fs::is_directory(folder, ec))
      throw Usage_error(option + " '" + path + "': the folder '" + folder.string() + "' does not exist");
    // A regular file is written next to itself and renamed (see Output_file),
    // so its folder must be writable; a device such as /dev/null need not be.
    const bool in_place = fs::exists(path, ec) && !fs::is_regular_file(fs::symlink_status(path, ec));
    if(!in_place && ::access(folder.c_str(), W_OK) != 0)
      throw Usage_error(option + " '" + path + "': the folder '" + folder.string() + "' is not writable");
  }
}

} // namespace reeb_skeleton_cli

#endif // REEB_SKELETON_TOOLS_OUTPUT_PATHS_H
