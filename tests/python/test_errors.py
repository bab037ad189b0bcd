"""Bad parameters raise ValueError, bad data scoretrack.InputError naming the file and the place."""

import copy
import json
import math

import pytest

import scoretrack
from conftest import DATA


def first_token(detections):
    return next(iter(detections["results"]))


def test_bad_detection_box_names_sample_and_box(detections, frames):
    bad = copy.deepcopy(detections)
    token = first_token(bad)
    bad["results"][token][1]["translation"][0] = math.nan
    with pytest.raises(scoretrack.InputError) as e:
        scoretrack.track(bad, frames=frames)
    assert e.value.file == "detections"
    assert e.value.place == f"sample {token}, box 1"
    assert f"sample {token}, box 1" in str(e.value) and "translation" in str(e.value)


@pytest.mark.parametrize("mutate,message", [
    (lambda b: b.pop("velocity"), 'missing field "velocity"'),
    (lambda b: b.update(detection_name="lorry"), 'unknown class name "lorry"'),
    (lambda b: b.update(detection_score=1.5), "must be in [0, 1]"),
    (lambda b: b.update(size=[1.0, -2.0, 1.0]), "negative size"),
    (lambda b: b.update(rotation=[2.0, 0.0, 0.0, 0.0]), "far from 1"),
    (lambda b: b.update(translation=[1.0, 2.0]), "must have 3 elements"),
    (lambda b: b.update(translation="1,2,3"), "must be an array of 3 numbers"),
])
def test_tracker_step_checks_boxes(detections, mutate, message):
    boxes = copy.deepcopy(detections["results"][first_token(detections)])
    mutate(boxes[2])
    with pytest.raises(scoretrack.InputError, match="box 2") as e:
        scoretrack.Tracker("centerpoint").step(boxes, 0.0)
    assert message in str(e.value)
    assert e.value.place == "box 2"


def test_file_errors_name_the_file(tmp_path, frames):
    truncated = tmp_path / "truncated.json"
    truncated.write_bytes((DATA / "detections.json").read_bytes()[:5000])
    with pytest.raises(scoretrack.InputError) as e:
        scoretrack.track(str(truncated), frames=frames)
    assert e.value.file == str(truncated)
    assert str(truncated) in str(e.value)


def test_extra_sample_is_refused_unless_ignored(detections, frames):
    extra = copy.deepcopy(detections)
    extra["results"]["not-a-sample"] = []
    with pytest.raises(scoretrack.InputError, match="sample not-a-sample"):
        scoretrack.track(extra, frames=frames)
    assert scoretrack.track(extra, frames=frames, ignore_extra_samples=True)["results"]


def test_score_lifecycle_keys_with_the_count_lifecycle_are_value_errors(detections, frames):
    """decay, score_update and score_model act in the score lifecycle only: refused, not ignored."""
    with pytest.raises(ValueError, match=r"decay 0\.3 applies to the score lifecycle only \(lifecycle is count\)"):
        scoretrack.Tracker({"preset": "centerpoint", "decay": 0.3})
    with pytest.raises(ValueError, match="per_class.car: score_update max applies to the score lifecycle only"):
        scoretrack.Tracker({"preset": "cbmot-count", "per_class": {"car": {"score_update": "max"}}})
    with pytest.raises(ValueError, match="score_update add applies to the score lifecycle only"):
        scoretrack.track(detections, frames=frames, config={"preset": "centerpoint", "score_update": "add"})
    # A grid with such a point is refused as a whole, before the (here missing) detections are read.
    with pytest.raises(ValueError, match=r"grid: decay=0\.1: .*decay 0\.1 applies to the score lifecycle only"):
        scoretrack.sweep("/nonexistent/detections.json", DATA, {"decay": [0, 0.1]}, config="centerpoint")
    count = scoretrack.Tracker({"preset": "cbmot-score", "lifecycle": "count", "decay": 0})
    assert count.config["lifecycle"] == "count"


def test_bad_parameters_are_value_errors(detections, frames, cli_tracks):
    with pytest.raises(ValueError, match="decay"):
        scoretrack.Tracker({"decay": "fast"})
    with pytest.raises(ValueError, match="unknown"):
        scoretrack.Tracker({"no_such_key": 1})
    with pytest.raises(ValueError):
        scoretrack.Tracker("no-such-preset-or-file")
    with pytest.raises(ValueError, match="time_lag"):
        scoretrack.Tracker().step([], -1.0)
    with pytest.raises(ValueError, match="motmetrics_compat"):
        scoretrack.evaluate(str(cli_tracks("centerpoint")), DATA, motmetrics_compat="2.0")
    with pytest.raises(ValueError):
        scoretrack.track(detections, frames=frames, dataroot=str(DATA), split="val")
    with pytest.raises(ValueError, match="scenes"):
        scoretrack.simulate("/tmp/never-written", scenes=0)
    with pytest.raises(ValueError):
        scoretrack.sweep(str(DATA / "detections.json"), DATA, {"no_such_parameter": [1, 2]})
    cfg = scoretrack.config_factory("tracking_nips_2019").serialize()
    cfg["dist_th_tp"] = "two"
    with pytest.raises(ValueError, match="dist_th_tp"):
        scoretrack.evaluate(str(cli_tracks("centerpoint")), DATA, config=cfg)


def test_evaluation_input_errors(tmp_path, cli_tracks):
    with open(cli_tracks("centerpoint")) as f:
        submission = json.load(f)
    token = next(iter(submission["results"]))
    missing = copy.deepcopy(submission)
    del missing["results"][token]
    with pytest.raises(scoretrack.InputError, match=f"sample {token}.*missing from the results") as e:
        scoretrack.evaluate(missing, DATA)
    assert e.value.place == f"sample {token}"
    no_meta = copy.deepcopy(submission)
    del no_meta["meta"]
    with pytest.raises(scoretrack.InputError, match="meta"):
        scoretrack.evaluate(no_meta, DATA)
    bad_score = copy.deepcopy(submission)
    first = next(t for t, boxes in bad_score["results"].items() if boxes)
    bad_score["results"][first][0]["tracking_score"] = math.nan
    with pytest.raises(scoretrack.InputError, match=f"sample {first}, box 0"):
        scoretrack.evaluate(bad_score, DATA)
    with pytest.raises(scoretrack.InputError, match="does not exist"):
        scoretrack.TrackingEval(None, str(tmp_path / "none.json"), "val", str(tmp_path / "out"), "v1.0-trainval",
                                str(DATA))
    assert not (tmp_path / "out").exists()


def test_a_huge_sample_token_is_quoted_as_a_short_prefix(detections, frames):
    bad = copy.deepcopy(detections)
    token = first_token(bad)
    huge = "t" * 1_000_000
    bad["results"][huge] = [dict(bad["results"][token][0], translation=[math.nan, 0.0, 0.0])]
    with pytest.raises(scoretrack.InputError) as e:
        scoretrack.track(bad, frames=frames, ignore_extra_samples=True)
    assert len(str(e.value)) < 300
    assert "(1000000 bytes)" in str(e.value)
