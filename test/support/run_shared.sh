#!/bin/sh
# Runs the test cases tagged [shared] of a test program: they read the mesh
# collection made by others (../shared/data).  Without it they are reported to
# CTest as skipped (exit 77), unless REEB_SKELETON_REQUIRE_SHARED_DATA=1 (CI),
# where a missing collection is a failure.
#   run_shared.sh SHARED_DIR PROGRAM [ARGS...]   (ARGS default: [shared])
shared="$1"; program="$2"; shift 2
if [ ! -f "$shared/MANIFEST.md" ]; then
  if [ "${REEB_SKELETON_REQUIRE_SHARED_DATA:-0}" = "1" ]; then
    echo "the shared mesh collection is missing at $shared (required: REEB_SKELETON_REQUIRE_SHARED_DATA=1)"
    exit 1
  fi
  echo "skipped: no shared mesh collection at $shared"
  exit 77
fi
[ $# -eq 0 ] && set -- "[shared]"
exec "$program" "$@"
