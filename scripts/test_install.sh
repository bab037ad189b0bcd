#!/usr/bin/env bash
# The three ways to install scoretrack, each checked as a user elsewhere would use it: `cmake --install`
# into a prefix, the .deb (`cpack -G DEB`, installed with apt-get and removed again), and `pip install`
# (its console script). Each installed command runs from a scratch folder with the checkout hidden
# (a private mount namespace puts an empty folder over it) and must give the bytes that
# `--config configs/scoretrack.json` and `--config configs/ois-clean.json` give from the checkout.
# Usage: BUILD_DIR=DIR [PIP_SITE=DIR] scripts/test_install.sh   (DIR: a configured, built, unsanitized tree)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${BUILD_DIR:?set BUILD_DIR to a built, unsanitized tree}" && pwd)
scratch=$(mktemp -d)
deb_installed=
cleanup() {
  [[ -n $deb_installed ]] && apt-get remove -y -qq scoretrack >/dev/null 2>&1 || true
  rm -rf "$scratch"
}
trap cleanup EXIT

# The references, from the checkout with the config files.
mkdir -p "$scratch/data" "$scratch/ref"
cp -r "$root/data_samples/." "$scratch/data/"
(cd "$root" && "$build/scoretrack" -q simulate --ois --seed 5 --out "$scratch/data/ois")
(cd "$root" && "$build/scoretrack" -q track --detections data_samples/detections.json --dataroot data_samples \
  --split val --config configs/scoretrack.json --output "$scratch/ref/tracks.json")
(cd "$root" && "$build/scoretrack" -q persist --input "$scratch/data/ois/ois_frames.json" \
  --config configs/ois-clean.json --output "$scratch/ref/map.json")

# Runs the shell command $1 with the checkout hidden.
hidden() {
  if unshare --mount true 2>/dev/null; then
    unshare --mount bash -c "mount -t tmpfs none '$root' && $1"
  else
    echo "test_install: no mount namespace here; the checkout stays visible" >&2
    bash -c "$1"
  fi
}

# Runs the installed command $1 on the copy of the samples, in a scratch folder, with the checkout hidden.
check() {  # label command
  local label=$1 cmd=$2 out=$scratch/out-$1
  mkdir -p "$out"
  # (the folders ois-clean/ and scoretrack/ beside the outputs must not shadow the presets)
  hidden "cd '$out' && mkdir -p ois-clean scoretrack \
    && '$cmd' --version && '$cmd' -q track --detections '$scratch/data/detections.json' \
       --dataroot '$scratch/data' --split val --config scoretrack --output tracks.json \
    && '$cmd' -q persist --input '$scratch/data/ois/ois_frames.json' --config ois-clean --output map.json"
  cmp "$out/tracks.json" "$scratch/ref/tracks.json"
  cmp "$out/map.json" "$scratch/ref/map.json"
  echo "test_install: $label: track --config scoretrack and persist --config ois-clean equal the checkout's"
}

# 1. cmake --install, then the prefix moved elsewhere: nothing may point back to the build or the checkout.
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
mv "$scratch/prefix" "$scratch/moved-prefix"
test -f "$scratch/moved-prefix/share/scoretrack/scripts/render_curves.py"
test -f "$scratch/moved-prefix/share/scoretrack/configs/scoretrack.json"
test -f "$scratch/moved-prefix/share/bash-completion/completions/scoretrack"
check cmake-install "$scratch/moved-prefix/bin/scoretrack"
# Each installed plotting script imports the interpreter rule (plotting_interpreter.py) from its own folder
# (which a script's run puts first on sys.path, as PYTHONPATH does here).
for script in render_curves render_scene plot_sweep plot_detector_stats; do
  hidden "cd '$scratch' && PYTHONPATH='$scratch/moved-prefix/share/scoretrack/scripts' ${PYTHON:-python3} -c 'import $script'"
done
echo "test_install: cmake-install: the plotting scripts import their interpreter rule from the prefix"

# 2. The .deb.
if [[ $(id -u) -eq 0 ]] && command -v apt-get >/dev/null; then
  (cd "$build" && cpack -G DEB -B "$scratch/deb" >/dev/null)
  deb=$(ls "$scratch"/deb/scoretrack_*.deb)
  dpkg-deb -f "$deb" Depends | grep -q libsimdjson
  apt-get install -y -qq "$deb" >/dev/null
  deb_installed=1
  check deb /usr/bin/scoretrack
  apt-get remove -y -qq scoretrack >/dev/null
  deb_installed=
  ! test -e /usr/bin/scoretrack
  echo "test_install: deb: $(basename "$deb") installed, checked and removed"
else
  echo "test_install: not root: the .deb is not installed" >&2
fi

# 3. pip (scripts/test.sh installs it into PIP_SITE): the console script, and python3 -m scoretrack.
if [[ -n ${PIP_SITE:-} ]]; then
  cp -r "$PIP_SITE" "$scratch/site"  # out of the checkout, which check() hides
  site=$scratch/site
  cat >"$scratch/pip-scoretrack" <<SH
#!/bin/sh
PYTHONPATH='$site' exec '$site/bin/scoretrack' "\$@"
SH
  chmod +x "$scratch/pip-scoretrack"
  check pip "$scratch/pip-scoretrack"
  (cd "$scratch" && PYTHONPATH=$site ${PYTHON:-python3} -m scoretrack presets >/dev/null)
  # TrackingEval.main(render_curves=True)'s module, with the interpreter rule it imports from the package.
  (cd "$scratch" && PYTHONPATH=$site ${PYTHON:-python3} -c 'import scoretrack._render_curves')
  set +e
  (cd "$scratch" && PYTHONPATH=$site ${PYTHON:-python3} -m scoretrack trak 2>/dev/null)
  rc=$?
  set -e
  [[ $rc -eq 2 ]] || { echo "test_install: python3 -m scoretrack trak exited $rc, not 2" >&2; exit 1; }
  echo "test_install: pip: the console script and python3 -m scoretrack run the CLI (exit codes kept)"
fi
