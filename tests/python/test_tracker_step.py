"""Tracker.step frame by frame (CenterPoint's pub_test.py loop) equals `scoretrack track`."""

import copy
import json

import pytest

import scoretrack
from conftest import DATA, config_path, fuse_args, has_fusion, presets, step_presets


def pub_test_loop(tracker, predictions, frames):
    """CenterPoint's tools/nusc_tracking/pub_test.py main loop, with scoretrack.Tracker as the tracker."""
    results = {}
    last_time_stamp = 0.0
    for frame in frames:
        token = frame["token"]
        if frame["first"]:
            tracker.reset()
            last_time_stamp = frame["timestamp"]
        time_lag = frame["timestamp"] - last_time_stamp
        last_time_stamp = frame["timestamp"]
        outputs = tracker.step(predictions.get(token, []), time_lag)
        annos = []
        for item in outputs:
            if item["active"] == 0:
                continue
            annos.append({
                "sample_token": token,
                "translation": item["translation"],
                "size": item["size"],
                "rotation": item["rotation"],
                "velocity": item["velocity"],
                "tracking_id": str(item["tracking_id"]),
                "tracking_name": item["detection_name"],
                "tracking_score": item["detection_score"],
            })
        results[token] = annos
    return results


@pytest.mark.parametrize("preset", step_presets())
def test_step_equals_cli_track(preset, detections, frames, cli_tracks):
    predictions = copy.deepcopy(detections["results"])
    got = pub_test_loop(scoretrack.Tracker(config_path(preset)), predictions, frames)
    with open(cli_tracks(preset)) as f:
        want = json.load(f)["results"]
    assert list(got) == list(want)
    n = 0
    for token in want:
        assert got[token] == want[token], token
        n += len(want[token])
    assert n > 1000  # the comparison is not vacuous
    assert predictions == detections["results"]  # inputs are not modified


@pytest.mark.parametrize("preset", [p for p in presets() if has_fusion(p)])
def test_track_with_camera_equals_cli_track_fuse(preset, frames, cli_tracks):
    got = scoretrack.track(str(DATA / "detections.json"), frames=str(DATA / "frames_meta.json"),
                           config=config_path(preset), camera=str(DATA / "camera_tracks.json"))
    with open(cli_tracks(preset)) as f:
        want = json.load(f)
    assert got == want
    assert sum(len(v) for v in want["results"].values()) > 1000


def test_fusion_configs_need_the_camera_tracklets(detections):
    with pytest.raises(ValueError, match="camera="):
        scoretrack.track(str(DATA / "detections.json"), frames=str(DATA / "frames_meta.json"),
                         config="cbmot-fusion")
    with pytest.raises(ValueError, match="fusion"):
        scoretrack.Tracker("cbmot-fusion")
    with pytest.raises(ValueError, match="file paths"):
        scoretrack.track(detections, frames=str(DATA / "frames_meta.json"), config="cbmot-fusion",
                         camera=str(DATA / "camera_tracks.json"))


def test_step_output_keys(detections, frames):
    tracker = scoretrack.Tracker("cbmot-score")
    out = tracker.step(detections["results"][frames[0]["token"]], 0.0)
    assert out, "the first frame writes its detections"
    assert set(out[0]) == {"translation", "size", "rotation", "velocity", "detection_name", "detection_score",
                           "label_preds", "tracking_id", "age", "active"}
    assert all(isinstance(o["tracking_id"], int) and o["age"] == 1 and o["active"] >= 1 for o in out)
    assert tracker.step([], 0.5) == []  # an empty frame ends every tracklet


def test_tracker_config_forms_agree(detections, frames):
    token_frames = frames[:40]
    preset = pub_test_loop(scoretrack.Tracker("cbmot-score"), detections["results"], token_frames)
    as_file = pub_test_loop(scoretrack.Tracker(str(DATA.parent / "configs" / "cbmot-score.json")),
                            detections["results"], token_frames)
    as_dict = pub_test_loop(scoretrack.Tracker({"preset": "cbmot-score"}), detections["results"], token_frames)
    assert preset == as_file == as_dict
    changed = pub_test_loop(scoretrack.Tracker({"preset": "cbmot-score", "decay": 0.05}), detections["results"],
                            token_frames)
    assert changed != preset
    assert scoretrack.Tracker({"preset": "cbmot-score", "decay": 0.05}).config["decay"] == 0.05


@pytest.mark.parametrize("preset", presets())
def test_this_build_reproduces_the_goldens(preset, cli, tmp_path):
    """The module's tree (position-independent code, its own flags) tracks bit-exactly as the goldens say,
    and evaluate() gives their metrics."""
    import hashlib

    with open(DATA.parent / "tests" / "e2e" / "golden" / f"{preset}.json") as f:
        golden = json.load(f)
    tracks = tmp_path / "tracks.json"
    cli("track", "--detections", DATA / "detections.json", "--dataroot", DATA, "--version", "v1.0-trainval",
        "--split", "val", "--config", DATA.parent / "configs" / f"{preset}.json", "--output", tracks,
        *fuse_args(preset))
    assert hashlib.sha256(tracks.read_bytes()).hexdigest() == golden["tracks_sha256"]
    summary = scoretrack.evaluate(str(tracks), str(DATA))
    for key in ("amota", "amotp", "mota", "motp", "ids", "frag", "tp", "fp", "fn"):
        assert summary[key] == pytest.approx(golden[key], abs=1e-9), key


@pytest.mark.parametrize("config", [
    {"preset": "cbmot-score", "tracker": "kalman"},
    {"preset": "centerpoint", "tracker": "kalman"},
    {"preset": "cbmot-score", "per_class": {"car": {"decay": 0.1}, "pedestrian": {}}},
])
def test_step_equals_cli_track_for_other_trackers(config, detections, frames, cli, tmp_path):
    """The Kalman tracker mode and per-class trackers step as the CLI tracks them."""
    path = tmp_path / "config.json"
    path.write_text(json.dumps(config))
    out = tmp_path / "tracks.json"
    cli("track", "--detections", DATA / "detections.json", "--frames", DATA / "frames_meta.json", "--config", path,
        "--output", out)
    with open(out) as f:
        want = json.load(f)["results"]
    got = pub_test_loop(scoretrack.Tracker(config), detections["results"], frames)
    assert got == want
    assert sum(map(len, want.values())) > 1000
