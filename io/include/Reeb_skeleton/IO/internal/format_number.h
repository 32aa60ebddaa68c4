// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Locale-independent, deterministic text for a double: the shortest decimal
// that reads back to the same value (so files round-trip exactly).

#ifndef REEB_SKELETON_IO_INTERNAL_FORMAT_NUMBER_H
#define REEB_SKELETON_IO_INTERNAL_FORMAT_NUMBER_H

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace Reeb_skeleton {
namespace IO {
namespace internal {

/// `x` as the shortest round-trip decimal ("0.1", "1e+20", "-3"); "nan",
/// "inf" or "-inf" when not finite (callers decide what to do with those).
inline std::string format_double(double x)
{
  char buf[64];
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, r.ptr);
#else
  // Shortest of %.15g..%.17g that reads back; snprintf follows the C locale
  // unless the program changed it.
  for(int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, x);
    if(precision == 17 || std::strtod(buf, nullptr) == x)
      break;
  }
  return std::string(buf);
#endif
}

} // namespace internal
} // namespace IO
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_IO_INTERNAL_FORMAT_NUMBER_H
