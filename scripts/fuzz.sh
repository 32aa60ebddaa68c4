#!/usr/bin/env bash
# Runs the libFuzzer target of every mesh reader for SECONDS each (default 60),
# one process at a time, from the seeds in fuzz/seeds/<reader>/ and the corpus
# grown by earlier runs in build-asan/fuzz-corpus/<reader>/.  Prints one line
# per reader (inputs tried, corpus size, crashes); exits 1 if any input
# crashed, hung (-timeout) or ran out of memory; the inputs are kept in
# build-asan/fuzz-artifacts/.
#   scripts/fuzz.sh [SECONDS] [off|obj|ply|stl ...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${REEB_SKELETON_ASAN_BUILD_DIR:-$root/build-asan}"
seconds="${1:-60}"
[ $# -gt 0 ] && shift
readers=("$@")
[ ${#readers[@]} -eq 0 ] && readers=(off obj ply stl)
binary="$build/fuzz/fuzz_read_mesh"
[ -x "$binary" ] || "$root/scripts/sanitize.sh" --build-only
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:suppressions=$root/scripts/ubsan.supp}"

failed=0
mkdir -p "$build/fuzz-artifacts"
for r in "${readers[@]}"; do
  corpus="$build/fuzz-corpus/$r"
  mkdir -p "$corpus"
  log="$build/fuzz-$r.log"
  before=$(ls "$build/fuzz-artifacts" | wc -l)
  set +e
  REEB_SKELETON_FUZZ_FORMAT="$r" "$binary" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$r-" \
    "$corpus" "$root/fuzz/seeds/$r" >"$log" 2>&1
  code=$?
  set -e
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  after=$(ls "$build/fuzz-artifacts" | wc -l)
  echo "fuzz $r: ${runs:-0} inputs in ${seconds} s, corpus $(ls "$corpus" | wc -l) files, $((after - before)) failing inputs (exit $code; log $log)"
  if [ "$code" -ne 0 ] || [ "$after" -ne "$before" ]; then failed=1; fi
done
exit "$failed"
