#!/usr/bin/env bash
# tests/fuzz/make_seeds.sh BUILD_DIR: writes again the seeds of the fuzz
# targets that cannot take files from the tree as they are (docs/fuzzing.md):
#  - corpus/robot_log/: a small log made by RobotLogWriter, one message of each
#    type, and one edit per message type holding its valid bytes;
#  - corpus/memory/: the memory file of one 1.2 s run on seed_sources/tiny_world.yaml
#    (a coarse world model: seed_sources/tiny_planner.yaml), and the same
#    without the learner's state and with an empty learner's.
# Run it when a format changes; the regression inputs in corpus/ stay as they are.
set -euo pipefail
build=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
LAGR_FUZZ_WRITE_SEEDS="$here/corpus/robot_log" "$build/bin/fuzz_robot_log"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/bin/lagr" course "$here/seed_sources/tiny_world.yaml" --runs 1 --planner "$here/seed_sources/tiny_planner.yaml" \
  --memory "$tmp/course.mem" --out "$tmp/course" --no-report --quiet >/dev/null
mkdir -p "$here/corpus/memory"
LAGR_FUZZ_WRITE_SEEDS="$here/corpus/memory" LAGR_FUZZ_MEMORY="$tmp/course.mem" "$build/bin/fuzz_memory"
ls -l "$here/corpus/robot_log" "$here/corpus/memory"
