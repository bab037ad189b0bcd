#!/usr/bin/env bash
# Checks each `eval --distance-rounding` mode bit for bit against numpy running on that BLAS: every
# libblas.so.3 alternative installed (update-alternatives --list) is loaded in turn by a numpy process
# of its own (LD_LIBRARY_PATH to the alternative's directory, so the system's choice is left alone),
# OpenBLAS once per kernel family this CPU can run (OPENBLAS_CORETYPE=Haswell, and SkylakeX and
# Cooperlake where /proc/cpuinfo lists avx512f / avx512_bf16). Run by scripts/test.sh.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build-test}
python=/usr/bin/python3  # Debian's, with Debian's numpy
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

run_numpy() {  # DIR FILE [VAR=VALUE...]: numpy on the libblas.so.3 in DIR
  local dir=$1 file=$2
  shift 2
  env "$@" LD_LIBRARY_PATH="$dir" "$python" "$root/scripts/numpy_center_distances.py" --out "$file"
}

specs=()
have_openblas=0 have_reference=0
for lib in $(update-alternatives --list libblas.so.3-x86_64-linux-gnu); do
  dir=$(dirname "$lib")
  case $dir in
    */openblas*)
      have_openblas=1
      cores=(Haswell)
      grep -qw avx512f /proc/cpuinfo && cores+=(SkylakeX) ||
        echo "test_distance_rounding: no avx512f in /proc/cpuinfo: OpenBLAS's AVX-512 kernels not tested"
      grep -qw avx512_bf16 /proc/cpuinfo && cores+=(Cooperlake) ||
        echo "test_distance_rounding: no avx512_bf16 in /proc/cpuinfo: OpenBLAS's Cooperlake kernels not tested"
      for core in "${cores[@]}"; do
        file=$out/openblas-$core.txt
        run_numpy "$dir" "$file" OPENBLAS_CORETYPE="$core"
        ran=$(head -n1 "$file")
        if [[ $ran != "# blas openblas $core" ]]; then
          echo "test_distance_rounding: asked OpenBLAS for $core, numpy ran on: ${ran#\# blas }" >&2
          exit 1
        fi
        if [[ $core == Haswell ]]; then specs+=("openblas-avx2=$file"); else specs+=("openblas-avx512=$file"); fi
      done
      ;;
    */blas)
      have_reference=1
      file=$out/reference.txt
      run_numpy "$dir" "$file"
      [[ $(head -n1 "$file") == "# blas reference" ]] || { echo "test_distance_rounding: $lib is not the reference BLAS" >&2; exit 1; }
      specs+=("reference-blas=$file" "exact=$file")
      ;;
  esac
done
if ((!have_openblas || !have_reference)); then
  echo "test_distance_rounding: needs libopenblas0-pthread and libblas3 (scripts/install_deps.sh)" >&2
  exit 1
fi
SCORETRACK_NUMPY_DISTANCES=$(IFS=,; echo "${specs[*]}") \
  "$build/test_eval" --gtest_filter='DistanceRoundingVsNumpy.*' --gtest_brief=0
