// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The mesh collection made by others (../shared/data) that the test cases
// tagged [shared] read.  CTest runs them apart (`<test>_shared`) and reports
// them as skipped when the collection is absent (test/support/run_shared.sh);
// run by hand without it, they fail with this message.

#ifndef REEB_SKELETON_TESTING_SHARED_DATA_H
#define REEB_SKELETON_TESTING_SHARED_DATA_H

#include <fstream>
#include <string>

namespace Reeb_skeleton {
namespace testing {

inline std::string shared_dir() { return REEB_SKELETON_SHARED_DIR; }
inline std::string shared_file(const std::string& relative) { return shared_dir() + "/" + relative; }
inline bool has_shared_data() { return std::ifstream(shared_dir() + "/MANIFEST.md").good(); }

} // namespace testing
} // namespace Reeb_skeleton

/// First line of a [shared] test case.
#define REQUIRE_SHARED_DATA()                                                                     \
  do {                                                                                            \
    INFO("no shared mesh collection at " << ::Reeb_skeleton::testing::shared_dir());              \
    REQUIRE(::Reeb_skeleton::testing::has_shared_data());                                         \
  } while(false)

#endif // REEB_SKELETON_TESTING_SHARED_DATA_H
