#!/usr/bin/env bash
# Installs what is missing, builds with AddressSanitizer + UBSan, and runs every test through ctest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_deps.sh"
# The docs: every relative link and anchor resolves (seconds, before anything is built).
python3 "$root/scripts/check_links.py"
# -O1 -g1 keeps the sanitizer build quick on 2 cores; reports still give file and line.
BUILD_DIR=${BUILD_DIR:-$root/build-test} BUILD_TYPE=RelWithDebInfo \
  "$root/scripts/build.sh" -DSCORETRACK_SANITIZE=ON -DSCORETRACK_BUILD_BENCH=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"
cd "${BUILD_DIR:-$root/build-test}"
ctest --output-on-failure -j"$(nproc)" --timeout 600
BUILD_DIR=${BUILD_DIR:-$root/build-test} "$root/scripts/test_distance_rounding.sh"
# The docs' pictures and tables made from data_samples/ are current (docs/ci.md), and the regression-gate
# example of docs/ci.md runs as written.
SCORETRACK_BIN="${BUILD_DIR:-$root/build-test}/scoretrack" "$root/scripts/make_docs_figures.sh" --check
SCORETRACK="${BUILD_DIR:-$root/build-test}/scoretrack" "$root/scripts/test_ci_example.sh"

# The Python package (python/): its own unsanitized build tree, since an unsanitized interpreter cannot
# load an ASan-instrumented module without LD_PRELOAD. Installed with pip (as `pip install .` does, into
# a scratch directory) and tested with pytest, against the CLI of the same tree.
PYTHON=${PYTHON:-/usr/bin/python3}  # Debian's interpreter; any other works the same
py_build=${PY_BUILD_DIR:-$root/build-py}
BUILD_DIR=$py_build BUILD_TYPE=RelWithDebInfo "$root/scripts/build.sh" -DSCORETRACK_PYTHON=ON \
  -DSCORETRACK_BUILD_TESTS=OFF -DSCORETRACK_BUILD_BENCH=OFF "-DPython_EXECUTABLE=$PYTHON" \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g0 -DNDEBUG"
rm -rf "$py_build/site"
(cd "$root" && SCORETRACK_CMAKE_BUILD_DIR=$py_build "$PYTHON" -m pip install --quiet --root-user-action=ignore --no-build-isolation \
  --no-deps --target "$py_build/site" .)
PYTHONPATH=$py_build/site SCORETRACK_BINARY=$py_build/scoretrack \
  "$PYTHON" -m pytest -q -p no:cacheprovider "$root/tests/python"
# The thread-start failures, under an address-space limit that the ASan build cannot run in at all.
SCORETRACK_UNSANITIZED_BINARY=$py_build/scoretrack "${BUILD_DIR:-$root/build-test}/test_e2e" \
  --gtest_filter='ThreadStart.*' --gtest_brief=1
# The installed command three ways (cmake --install, the .deb, pip's console script), from a scratch
# folder with the checkout hidden; the .deb is built from the same tree, installed and removed again.
BUILD_DIR=$py_build PIP_SITE=$py_build/site PYTHON=$PYTHON "$root/scripts/test_install.sh"
# A short run of every fuzz target (about 30 s each, two at a time).
"$root/scripts/fuzz.sh" "${FUZZ_SECONDS:-30}"

# Sweeps on real schedulers: GNU parallel and a one-node Slurm cluster (installed if missing).
SCORETRACK="${BUILD_DIR:-$root/build-test}/scoretrack" "$root/scripts/test_parallel.sh"
SCORETRACK="${BUILD_DIR:-$root/build-test}/scoretrack" "$root/scripts/test_slurm.sh"
