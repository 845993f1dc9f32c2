#!/usr/bin/env bash
# Runs the libFuzzer targets of the fuzz build side by side, each for a bounded time on a copy of
# its seed corpus (the source tree is never written). Fails on any crash, leak, timeout or
# out-of-memory; the offending input is left in BUILD_DIR/fuzz-artifacts/.
#   tests/fuzz/run.sh [BUILD_DIR [SECONDS]]     (defaults: build-fuzz, 60)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../../build-fuzz}" && pwd)
seconds=${2:-${FIELDLAB_FUZZ_SECONDS:-60}}
work="$build/fuzz-run"
rm -rf "$work"
mkdir -p "$work" "$build/fuzz-artifacts"
targets=(expression scene cli_arguments xpp)
# The targets run side by side, each for long enough to get about SECONDS of processor time:
# SECONDS × targets ÷ cores of wall time when there are fewer cores than targets.
cores=$(nproc)
parallel=$(( ${#targets[@]} < cores ? ${#targets[@]} : cores ))
wall=$(( (seconds * ${#targets[@]} + parallel - 1) / parallel ))
pids=()
for target in "${targets[@]}"; do
  exe="$build/fuzz/fuzz_$target"
  corpus="$work/$target"
  cp -r "$here/corpus/$target" "$corpus"
  echo "fuzz_$target: ${wall} s on $(ls "$corpus" | wc -l) seed inputs (${#targets[@]} targets on $cores cores)"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions="$here/../sanitize/lsan.supp":print_suppressions=0 \
    "$exe" -max_total_time="$wall" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
           -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$target-" \
           "$corpus" >"$work/$target.log" 2>&1 &
  pids+=($!)
done
status=0
total=0
for i in "${!targets[@]}"; do
  target=${targets[$i]}
  log="$work/$target.log"
  if wait "${pids[$i]}"; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    echo "fuzz_$target: ok, ${runs:-?} inputs tried, corpus grew to $(ls "$work/$target" | wc -l)"
    total=$((total + ${runs:-0}))
  else
    status=1
    echo "fuzz_$target: FAILED (crash, leak, timeout or out-of-memory); the report:" >&2
    grep -v '^#[0-9]' "$log" | tail -60 >&2
    ls -l "$build/fuzz-artifacts" >&2
  fi
done
echo "fuzz: $total inputs tried in all"
exit $status
