#!/usr/bin/env bash
# Installs everything ompl_dqn needs on Debian 12, from Debian's packages only.
# Used by both README commands and by .ci/run. Safe to run again: it only installs what is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libompl-dev ompl-demos
  libboost-filesystem-dev libboost-system-dev libboost-program-options-dev libboost-serialization-dev
  liboctomap-dev
  libeigen3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcairo2-dev fonts-dejavu-core
  sqlite3 libsqlite3-dev libyaml-cpp-dev
  clang-format
  clang libclang-rt-14-dev
  slurm-wlm munge
  valgrind
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} Debian packages are present"
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
