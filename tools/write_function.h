// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// `--function FILE`: the mapping function of a run, one value per vertex
// per line, in the input file's vertex order ("%.17g": reads back to the
// same double; "nan" for a vertex that --repair removed).

#ifndef REEB_SKELETON_TOOLS_WRITE_FUNCTION_H
#define REEB_SKELETON_TOOLS_WRITE_FUNCTION_H

#include "input_numbering.h"

#include <Reeb_skeleton/IO/internal/file_utilities.h>

#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

namespace reeb_skeleton_cli {

inline void write_function(const std::string& path, const Input_numbering& input, const std::vector<double>& function)
{
  const std::size_t n = input.repair ? input.points.size() : function.size();
  Reeb_skeleton::IO::internal::write_file(path, [&](std::ostream& os) {
    char buf[32];
    for(std::size_t i = 0; i < n; ++i) {
      const std::size_t v = input.repair ? input.repair->vertex_of_input[i] : i;
      if(v == Reeb_skeleton::Soup_repair::none) os << "nan\n";
      else {
        std::snprintf(buf, sizeof(buf), "%.17g\n", function[v]);
        os << buf;
      }
    }
  });
}

} // namespace reeb_skeleton_cli

#endif // REEB_SKELETON_TOOLS_WRITE_FUNCTION_H
