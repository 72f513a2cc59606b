#!/usr/bin/env bash
# Installs the Debian 12 packages amloc builds, tests and benchmarks with (slurm-wlm
# and munge: the one-node Slurm cluster of tests/slurm); only the missing ones, so
# it is quick (and needs no network) on a ready machine.
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libeigen3-dev libtbb-dev libhwy-dev
  libbenchmark-dev catch2
  libcli11-dev nlohmann-json3-dev libyaml-cpp-dev libpng-dev zlib1g-dev libzip-dev
  libcairo2-dev fonts-dejavu-core
  libvulkan-dev glslang-tools mesa-vulkan-drivers
  python3-dev python3-numpy python3-pytest pybind11-dev
  slurm-wlm munge
)
# Arguments replace the list: `bash .ci/install-deps.sh clang` installs clang if missing.
if (($#)); then packages=("$@"); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
fi
