"""Shared fixtures: the CLI binary, data_samples, and CLI outputs to compare the binding with.

Environment: SCORETRACK_BINARY (the `scoretrack` executable; default build-py/scoretrack) and the
scoretrack package importable (PYTHONPATH=BUILD/python, or installed with pip).
"""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "data_samples"


def presets():
    """Every preset with a regression golden (tests/e2e/golden/NAME.json, configs/NAME.json)."""
    return sorted(p.stem for p in (ROOT / "tests" / "e2e" / "golden").glob("*.json"))


def has_fusion(preset):
    """The preset fuses camera tracklets (a "fusion" stage), so it needs data_samples/camera_tracks.json."""
    with open(ROOT / "configs" / f"{preset}.json") as f:
        return "fusion" in json.load(f)


def step_presets():
    """The presets Tracker.step can run: all but those with a fusion stage."""
    return [p for p in presets() if not has_fusion(p)]


def fuse_args(preset):
    """The CLI arguments giving a preset its camera tracklets (none for lidar-only presets)."""
    return ["--fuse", DATA / "camera_tracks.json"] if has_fusion(preset) else []


def config_path(preset):
    """The preset's config file (built-in names and file-only presets alike)."""
    return str(ROOT / "configs" / f"{preset}.json")


@pytest.fixture(scope="session")
def binary():
    path = Path(os.environ.get("SCORETRACK_BINARY", ROOT / "build-py" / "scoretrack"))
    if not path.is_file():
        pytest.fail(f"scoretrack binary not found at {path} (set SCORETRACK_BINARY)")
    return path


@pytest.fixture(scope="session")
def cli(binary):
    def run(*args):
        r = subprocess.run([str(binary), "-q", *map(str, args)], capture_output=True, text=True)
        if r.returncode != 0:
            raise AssertionError(f"scoretrack {' '.join(map(str, args))} failed ({r.returncode}): {r.stderr}")
        return r.stdout

    return run


@pytest.fixture(scope="session")
def cli_tracks(cli, tmp_path_factory):
    """preset -> path of `scoretrack track` output on data_samples."""
    out = tmp_path_factory.mktemp("cli-tracks")
    cache = {}

    def get(preset):
        if preset not in cache:
            path = out / f"{preset}.json"
            cli("track", "--detections", DATA / "detections.json", "--frames", DATA / "frames_meta.json",
                "--config", config_path(preset), "--output", path, *fuse_args(preset))
            cache[preset] = path
        return cache[preset]

    return get


@pytest.fixture(scope="session")
def cli_eval(cli, cli_tracks, tmp_path_factory):
    """preset -> directory of `scoretrack eval` output for that preset's tracks."""
    cache = {}

    def get(preset, *extra):
        key = (preset,) + extra
        if key not in cache:
            out = tmp_path_factory.mktemp(f"cli-eval-{preset}")
            cli("eval", "--results", cli_tracks(preset), "--dataroot", DATA, "--version", "v1.0-trainval",
                "--split", "val", "--output-dir", out, *extra)
            cache[key] = out
        return cache[key]

    return get


@pytest.fixture(scope="session")
def detections():
    with open(DATA / "detections.json") as f:
        return json.load(f)


@pytest.fixture(scope="session")
def frames():
    with open(DATA / "frames_meta.json") as f:
        return json.load(f)["frames"]


def without_eval_time(summary):
    s = dict(summary)
    s.pop("eval_time", None)
    return s
