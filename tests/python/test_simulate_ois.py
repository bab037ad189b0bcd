"""simulate(ois=True) takes what `simulate --ois` takes and refuses, as the command does, what it would ignore."""

import pytest

import scoretrack

IGNORED_WITH_OIS = [
    ("scenes", 3),
    ("version", "v1.0-mini"),
    ("split", "mini_val"),
    ("boxes_per_sample", 20),
    ("difficulty", "hard"),
    ("samples_per_scene", 6),
]


@pytest.mark.parametrize("name,value", IGNORED_WITH_OIS, ids=[n for n, _ in IGNORED_WITH_OIS])
def test_ois_refuses_an_argument_it_would_ignore_and_writes_nothing(tmp_path, name, value):
    out = tmp_path / "ois"
    with pytest.raises(ValueError, match=f"{name} has no effect with ois=True"):
        scoretrack.simulate(str(out), ois=True, **{name: value})
    assert not out.exists()


@pytest.mark.parametrize("name", ["centroid_noise_scale", "odometry_drift"])
def test_the_ois_arguments_without_ois_are_refused(tmp_path, name):
    out = tmp_path / "sim"
    with pytest.raises(ValueError, match="need ois=True"):
        scoretrack.simulate(str(out), scenes=1, samples_per_scene=2, **{name: 0.5})
    assert not out.exists()


def test_ois_with_its_sensor_arguments_equals_the_cli(tmp_path, cli):
    a, b = tmp_path / "py", tmp_path / "cli"
    assert scoretrack.simulate(str(a), ois=True, seed=3, centroid_noise_scale=2, odometry_drift=0.01) == {
        "out_dir": str(a)
    }
    cli("simulate", "--ois", "--out", b, "--seed", 3, "--centroid-noise-scale", 2, "--odometry-drift", 0.01)
    names = sorted(p.name for p in a.iterdir())
    assert names == ["ois_frames.json", "ois_ground_truth.json"]
    assert names == sorted(p.name for p in b.iterdir())
    for name in names:
        assert (a / name).read_bytes() == (b / name).read_bytes(), name
    # The knobs are used: the default sensor gives other frames.
    c = tmp_path / "default"
    scoretrack.simulate(str(c), ois=True, seed=3)
    assert (c / "ois_frames.json").read_bytes() != (a / "ois_frames.json").read_bytes()


def test_ois_sensor_arguments_out_of_range_are_refused_before_writing(tmp_path):
    out = tmp_path / "ois"
    with pytest.raises(ValueError, match="odometry_drift|odometry-drift"):
        scoretrack.simulate(str(out), ois=True, odometry_drift=5)
    assert not out.exists()
