"""sweep rows, simulate output and log forwarding."""

import json
import logging

import scoretrack
from conftest import DATA


def test_sweep_rows_equal_the_cli_results(tmp_path, cli):
    grid = {"decay": "0.1:0.2:0.1", "score_update": ["mul", "max"]}
    rows = scoretrack.sweep(str(DATA / "detections.json"), str(DATA), grid, config="cbmot-score", jobs=2)
    assert [r["index"] for r in rows] == [0, 1, 2, 3]
    assert rows[1]["params"] == {"decay": 0.1, "score_update": "max"}
    out = tmp_path / "sweep"
    cli("sweep", "--detections", DATA / "detections.json", "--dataroot", DATA, "--split", "val", "--config",
        "cbmot-score", "--grid", "decay=0.1:0.2:0.1", "--grid", "score_update=mul,max", "--jobs", "2", "--out", out)
    with open(out / "results.jsonl") as f:
        assert rows == [json.loads(line) for line in f]


def test_sweep_extra_metrics_rows_equal_the_cli_ranked_by_hota(tmp_path, cli):
    grid = {"decay": "0.05,0.3"}
    rows = scoretrack.sweep(str(DATA / "detections.json"), str(DATA), grid, config="cbmot-score", jobs=2,
                            extra_metrics=True)
    assert all(isinstance(r["extra_metrics"]["hota"], float) for r in rows)
    out = tmp_path / "sweep"
    cli("sweep", "--detections", DATA / "detections.json", "--dataroot", DATA, "--split", "val", "--config",
        "cbmot-score", "--grid", "decay=0.05,0.3", "--metric", "hota", "--jobs", "2", "--out", out)
    with open(out / "results.jsonl") as f:
        assert rows == [json.loads(line) for line in f]
    plain = scoretrack.sweep(str(DATA / "detections.json"), str(DATA), grid, config="cbmot-score", jobs=2)
    assert all("extra_metrics" not in r for r in plain)


def test_simulate_equals_the_cli(tmp_path, cli):
    a, b = tmp_path / "py", tmp_path / "cli"
    summary = scoretrack.simulate(str(a), scenes=1, seed=5, boxes_per_sample=20, samples_per_scene=6)
    assert summary["scenes"] == 1 and summary["samples"] == 6
    cli("simulate", "--out", b, "--scenes", 1, "--seed", 5, "--boxes-per-sample", 20, "--samples-per-scene", 6)
    files = sorted(p.relative_to(a) for p in a.rglob("*") if p.is_file())
    assert files == sorted(p.relative_to(b) for p in b.rglob("*") if p.is_file())
    for rel in files:
        assert (a / rel).read_bytes() == (b / rel).read_bytes(), rel


def test_progress_goes_to_logging(caplog, cli_tracks):
    with caplog.at_level(logging.INFO, logger="scoretrack"):
        scoretrack.evaluate(str(cli_tracks("centerpoint")), DATA)
    messages = [r.getMessage() for r in caplog.records if r.name == "scoretrack"]
    assert any(m.startswith("ground truth: 4 scenes") for m in messages), messages
    caplog.clear()
    with caplog.at_level(logging.WARNING, logger="scoretrack"):
        scoretrack.evaluate(str(cli_tracks("centerpoint")), DATA)
    assert not [r for r in caplog.records if r.name == "scoretrack" and r.levelno < logging.WARNING]


def test_warnings_reach_logging(caplog, detections, frames):
    partial = {"results": {k: v for k, v in list(detections["results"].items())[:10]}, "meta": detections["meta"]}
    with caplog.at_level(logging.WARNING, logger="scoretrack"):
        scoretrack.track(partial, frames=frames)
    assert any("have no detections" in r.getMessage() for r in caplog.records)


def test_help_and_stubs_are_there():
    import pathlib

    assert "PubTracker" in scoretrack.Tracker.__doc__
    assert "step_centertrack" in scoretrack.Tracker.step.__doc__
    pkg = pathlib.Path(scoretrack.__file__).parent
    assert (pkg / "py.typed").exists() and (pkg / "_scoretrack.pyi").exists()
