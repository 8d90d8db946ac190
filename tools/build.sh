#!/usr/bin/env bash
# Set-up plus an optimized build into build/ (the `lagr` program lands in build/bin/lagr).
# CI sets CI=true, which makes warnings errors. Extra arguments go to cmake.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
werror=OFF
if [ "${CI:-}" = "true" ]; then werror=ON; fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DLAGR_WERROR=$werror "$@" >/dev/null
cmake --build build
