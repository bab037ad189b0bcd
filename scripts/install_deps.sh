#!/usr/bin/env bash
# Installs the Debian packages scoretrack builds and tests with, if any is missing. Run as root on Debian 12.
# Usage: scripts/install_deps.sh [GROUP...]       installs the missing packages of the groups (default: base)
#        scripts/install_deps.sh --list [GROUP...]  prints the packages of the groups, one a line
# Groups: base (build, tests, Python module, .deb, fuzzers: what scripts/test.sh, demo.sh and the benchmarks
# need), parallel (scripts/test_parallel.sh), slurm (scripts/test_slurm.sh). This is the one list of packages.
set -euo pipefail
base=(build-essential cmake libsimdjson-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev
      libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev time
      libnlopt-cxx-dev  # tune --search bobyqa|neldermead|sbplx
      dpkg-dev file  # cpack -G DEB: dpkg-shlibdeps finds the .deb's library dependencies
      pybind11-dev python3-dev python3-pytest python3-setuptools python3-wheel python3-pip python3-matplotlib
      python3-numpy libopenblas0-pthread libblas3  # numpy on both BLAS: scripts/test_distance_rounding.sh
      clang libclang-rt-14-dev llvm)  # clang, libFuzzer and llvm-symbolizer: scripts/fuzz.sh
parallel=(parallel)
slurm=(slurm-wlm munge)
list=0
groups=()
for a in "$@"; do
  case $a in
    --list) list=1 ;;
    base | parallel | slurm) groups+=("$a") ;;
    *) echo "install_deps.sh: unknown group '$a' (base, parallel, slurm)" >&2; exit 2 ;;
  esac
done
((${#groups[@]})) || groups=(base)
packages=()
for g in "${groups[@]}"; do
  declare -n group=$g
  packages+=("${group[@]}")
  unset -n group
done
if ((list)); then
  printf '%s\n' "${packages[@]}"
  exit 0
fi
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
