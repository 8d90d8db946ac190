#!/usr/bin/env bash
# Installs the Debian 12 packages lagr needs. Idempotent: a second run installs
# nothing and takes about a second. Run as root (or with sudo available).
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config git
  libbullet-dev libopencv-dev libeigen3-dev libosmesa6-dev libompl-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev libspdlog-dev
  libsqlite3-dev libpng-dev
  chromium
  # `lagr sweep --slurm` is tested on a one-node cluster (tools/slurm/local_cluster.sh);
  # installing them starts no daemon.
  slurm-wlm munge
  clang-14 libclang-rt-14-dev  # the sanitized build and the fuzzers (.ci/run, docs/fuzzing.md)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "lagr setup: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
