#!/usr/bin/env bash
# Installs what is missing, builds with AddressSanitizer + UBSan, and runs every test through ctest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_deps.sh"
BUILD_DIR=${BUILD_DIR:-$root/build-test} BUILD_TYPE=RelWithDebInfo \
  "$root/scripts/build.sh" -DSCORETRACK_SANITIZE=ON -DSCORETRACK_BUILD_BENCH=OFF
cd "${BUILD_DIR:-$root/build-test}"
ctest --output-on-failure -j"$(nproc)" --timeout 600
