#!/usr/bin/env bash
# The safety net's sanitizer build: the tests, the program and the fuzz
# target built with clang, -O1, AddressSanitizer and UndefinedBehaviorSanitizer
# (any report fails), in build-asan/, then the whole CTest suite on it.
#   scripts/sanitize.sh [--build-only] [ctest arguments...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${REEB_SKELETON_ASAN_BUILD_DIR:-$root/build-asan}"
jobs="${JOBS:-$(nproc)}"
build_only=0
if [ "${1:-}" = "--build-only" ]; then build_only=1; shift; fi
"$root/scripts/setup.sh" --sanitizers

# UBSan checks stay recoverable so that scripts/ubsan.supp can silence the
# dependencies' defects; halt_on_error below still makes every other report fatal.
flags="-O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=address,undefined"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Sanitize \
  -DCMAKE_CXX_FLAGS_SANITIZE="$flags" -DCMAKE_EXE_LINKER_FLAGS_SANITIZE="-fsanitize=address,undefined" \
  -DREEB_SKELETON_BUILD_EXAMPLES=OFF -DREEB_SKELETON_BUILD_BENCHMARKS=OFF -DREEB_SKELETON_BUILD_FUZZERS=ON \
  ${REEB_SKELETON_SHARED_DIR:+-DREEB_SKELETON_SHARED_DIR="$REEB_SKELETON_SHARED_DIR"} >/dev/null
cmake --build "$build" -j "$jobs"
[ "$build_only" = 1 ] && exit 0

# Leaks are reported too; a sanitizer report aborts the test that caused it.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:suppressions=$root/scripts/ubsan.supp}"
# The install test builds a plain consumer: nothing to sanitize there.
ctest --test-dir "$build" --output-on-failure -j "$jobs" -E '^install_consumer$' "$@"
