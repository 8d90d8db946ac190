#!/usr/bin/env bash
# tests/fuzz/fuzz.sh [-j N] BUILD_DIR SECONDS [TARGET...]: runs the fuzz
# targets (world, config, memory, robot_log; all when none is named) built in
# BUILD_DIR, N at a time (default 1). docs/fuzzing.md has the details.
#
# SECONDS = 0: runs each target once on every input of its committed corpus
# (tests/fuzz/corpus/TARGET) and its seeds from the tree (worlds, vehicle and
# planner files): the regression test CTest runs, in any build.
# SECONDS > 0: fuzzes each target that long (a build with -DLAGR_FUZZ=ON),
# starting from the same inputs; what it finds new is kept in
# BUILD_DIR/fuzz/TARGET/corpus for the next run. A crash, a hang (an input
# taking more than 10 s), a leak or a sanitizer report fails the run, and the
# input that caused it is left in BUILD_DIR/fuzz/TARGET/artifacts/, named in
# the output: add it to tests/fuzz/corpus/TARGET once the bug is fixed.
set -euo pipefail

jobs=1
if [ "${1:-}" = "-j" ]; then jobs=$2; shift 2; fi
if [ $# -lt 2 ]; then
  echo "usage: $0 [-j N] BUILD_DIR SECONDS [TARGET...]" >&2
  exit 2
fi
build=$(cd "$1" && pwd)
seconds=$2
shift 2
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then targets=(world config memory robot_log experiment); fi
src=$(cd "$(dirname "$0")/../.." && pwd)

# The inputs a target starts from, besides its committed corpus.
seeds_of() {
  case "$1" in
    world) echo "$src/worlds" "$src/tests/data/worlds" "$src/tests/data/bad_worlds" ;;
    config) echo "$src/vehicle/lagr.yaml" "$src/planner/planner.yaml" ;;
    experiment) echo "$src/experiments" ;;
    memory | robot_log) ;;
    *) echo "unknown fuzz target '$1' (one of world, config, memory, robot_log, experiment)" >&2; return 2 ;;
  esac
}

# Runs one target; its output goes to BUILD_DIR/fuzz/TARGET/log.txt.
run_target() {
  local target=$1 bin="$build/bin/fuzz_$1" work="$build/fuzz/$1"
  if [ ! -x "$bin" ]; then
    echo "fuzz $target: $bin is not built" >&2
    return 1
  fi
  mkdir -p "$work/corpus" "$work/artifacts"
  rm -rf "$work/seeds" && mkdir -p "$work/seeds"
  local from
  for from in "$src/tests/fuzz/corpus/$target" $(seeds_of "$target"); do
    if [ -d "$from" ]; then
      find "$from" -maxdepth 1 -type f -exec cp {} "$work/seeds/" \;
    elif [ -f "$from" ]; then
      cp "$from" "$work/seeds/"
    fi
  done
  local status=0
  if [ "$seconds" = 0 ]; then
    "$bin" -runs=0 -print_final_stats=1 -artifact_prefix="$work/artifacts/" "$work/seeds" >"$work/log.txt" 2>&1 ||
      status=$?
  else
    local help
    help=$("$bin" -help=1 2>&1 || true)
    if [[ "$help" != *max_total_time* ]]; then
      echo "fuzz $target: $bin is not linked with libFuzzer (configure with -DLAGR_FUZZ=ON and clang)" >&2
      return 1
    fi
    "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -use_value_profile=1 -print_final_stats=1 \
      -artifact_prefix="$work/artifacts/" "$work/corpus" "$work/seeds" >"$work/log.txt" 2>&1 || status=$?
  fi
  if [ $status -ne 0 ]; then
    echo "fuzz $target: FAILED (exit status $status); the last lines of $work/log.txt:" >&2
    tail -n 40 "$work/log.txt" >&2
    ls "$work/artifacts"/* 2>/dev/null | sed 's/^/  input: /' >&2 || true
    return 1
  fi
  echo "fuzz $target: ok ($(grep -Eo '(stat::number_of_executed_units: [0-9]+|[0-9]+ inputs ran)' "$work/log.txt" | tail -n 1))"
}

failed=0
pids=()
for target in "${targets[@]}"; do
  seeds_of "$target" >/dev/null || exit 2
  run_target "$target" &
  pids+=($!)
  if [ ${#pids[@]} -ge "$jobs" ]; then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
  fi
done
for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
exit $failed
