#!/usr/bin/env bash
# Builds the Doxygen manual in build/doc/html (fails on any Doxygen warning).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${REEB_SKELETON_BUILD_DIR:-$root/build}"
command -v doxygen >/dev/null || { echo "doc.sh: doxygen is missing (apt-get install doxygen)" >&2; exit 1; }
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target doc
echo "manual: $build/doc/html/index.html"
