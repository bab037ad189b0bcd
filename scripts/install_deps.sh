#!/usr/bin/env bash
# Installs the Debian packages scoretrack builds with, if any is missing. Run as root on Debian 12.
set -euo pipefail
packages=(build-essential cmake libsimdjson-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev
          libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev time
          dpkg-dev file  # cpack -G DEB: dpkg-shlibdeps finds the .deb's library dependencies
          pybind11-dev python3-dev python3-pytest python3-setuptools python3-wheel python3-pip python3-matplotlib
          python3-numpy libopenblas0-pthread libblas3  # numpy on both BLAS: scripts/test_distance_rounding.sh
          clang libclang-rt-14-dev llvm)  # clang, libFuzzer and llvm-symbolizer: scripts/fuzz.sh
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; else SUDO=; fi
  $SUDO apt-get update -qq || true  # an index that is already fresh enough must not stop the install
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
