#!/usr/bin/env bash
# Installs what is missing, builds with AddressSanitizer + UBSan, and runs every test through ctest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_deps.sh"
# -O1 -g1 keeps the sanitizer build quick on 2 cores; reports still give file and line.
BUILD_DIR=${BUILD_DIR:-$root/build-test} BUILD_TYPE=RelWithDebInfo \
  "$root/scripts/build.sh" -DSCORETRACK_SANITIZE=ON -DSCORETRACK_BUILD_BENCH=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"
cd "${BUILD_DIR:-$root/build-test}"
ctest --output-on-failure -j"$(nproc)" --timeout 600
