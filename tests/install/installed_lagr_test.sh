#!/bin/sh
# The installed lagr stands on its own: `cmake --install` puts the program in
# PREFIX/bin and its data in PREFIX/share/lagr, and the installed program runs
# a course from another directory with the source tree and the build tree out
# of reach (a private mount namespace lays an empty tmpfs over each), giving
# the same results as the build tree's program.
# Usage: installed_lagr_test.sh BUILD_DIR SOURCE_DIR
set -eu
build=$(cd "$1" && pwd -P)
src=$(cd "$2" && pwd -P)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
for f in bin/lagr share/lagr/vehicle/lagr.yaml share/lagr/planner/planner.yaml share/lagr/worlds/barrier.yaml \
         share/lagr/assets/heightmaps/rolling_hills.png; do
  [ -e "$tmp/prefix/$f" ] || { echo "FAIL: the install has no $f"; exit 1; }
done
[ ! -L "$tmp/prefix/share/lagr/worlds" ] || { echo "FAIL: share/lagr/worlds is a link, not a copy"; exit 1; }

# The build tree's program, for comparison.
"$build/bin/lagr" course quick --runs 1 --out "$tmp/from_build" --no-report --quiet >/dev/null

# The installed one, with both trees hidden. Needs root (or user namespaces).
cat > "$tmp/run.sh" <<EOS
set -eu
mount -t tmpfs none "$src"
case "$build" in "$src"/*) ;; *) mount -t tmpfs none "$build" ;; esac
[ ! -e "$src/worlds/quick.yaml" ] || { echo "FAIL: the source tree is still reachable"; exit 1; }
cd "$tmp"
"$tmp/prefix/bin/lagr" --version
"$tmp/prefix/bin/lagr" check barrier >/dev/null
"$tmp/prefix/bin/lagr" course quick --runs 1 --out "$tmp/from_install" --no-report --quiet >/dev/null
EOS
if ! unshare --mount --propagation private sh "$tmp/run.sh"; then
  echo "FAIL: the installed lagr did not run with the source tree out of reach (unshare needs root)"
  exit 1
fi

digest() { sed -n 's/.*"output_digest": "\([0-9a-f]*\)".*/\1/p' "$1/results.json"; }
time_s() { sed -n 's/.*"time_s": \([0-9.e+-]*\).*/\1/p' "$1/results.json"; }
b=$(digest "$tmp/from_build"); i=$(digest "$tmp/from_install")
echo "build tree: digest $b, run 1 $(time_s "$tmp/from_build") s; installed: digest $i, run 1 $(time_s "$tmp/from_install") s"
[ -n "$b" ] && [ "$b" = "$i" ] || { echo "FAIL: the installed program's digest differs"; exit 1; }
[ "$(time_s "$tmp/from_build")" = "$(time_s "$tmp/from_install")" ] || { echo "FAIL: run times differ"; exit 1; }
echo "PASS"
