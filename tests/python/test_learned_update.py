"""The learned score update (score_update "learned") against a NumPy re-implementation of the network.

The model is the small fixed one in tests/tracking/data (2 -> 6 leaky_relu -> 5 relu -> 4 tanh -> 1 sigmoid).
NumPy evaluates it in float32 in torch's order for one input row (the products summed over the inputs in
order, then the bias added; tanh and sigmoid in float64 rounded once), which is the order scoretrack
documents: the scores must be equal bit for bit.
"""

import json

import numpy as np
import pytest

import scoretrack
from conftest import ROOT

MODEL = ROOT / "tests" / "tracking" / "data" / "score_model_small.json"


def numpy_score(model, track_score, detection_score):
    """The network on one row in float32: x @ W.T accumulated input by input, then + bias, then activation."""
    x = np.array([track_score, detection_score], dtype=np.float32)
    for layer in model["layers"]:
        w = np.array(layer["weight"], dtype=np.float32)
        acc = np.zeros(w.shape[0], dtype=np.float32)
        for k in range(w.shape[1]):
            acc = acc + w[:, k] * x[k]
        y = acc + np.array(layer["bias"], dtype=np.float32)
        act = layer["activation"]
        if act == "leaky_relu":
            y = np.where(y > 0, y, y * np.float32(layer["negative_slope"]))
        elif act == "relu":
            y = np.where(y > 0, y, np.float32(0))
        elif act == "tanh":  # tanh and sigmoid in float64, rounded once to float32 (as scoretrack does)
            y = np.tanh(y.astype(np.float64)).astype(np.float32)
        elif act == "sigmoid":
            y = (1.0 / (1.0 + np.exp(-y.astype(np.float64)))).astype(np.float32)
        x = y.astype(np.float32)
    return float(x[0])


def box(x, score):
    return {"translation": [x, 5.0, 1.0], "size": [4.0, 2.0, 1.5], "rotation": [1.0, 0.0, 0.0, 0.0],
            "velocity": [0.0, 0.0], "detection_name": "car", "detection_score": score}


def run_tracker(config, frames):
    tracker = scoretrack.Tracker(config)
    tracker.reset()
    out = []
    for i, scores in enumerate(frames):
        boxes = [box(40.0 * j, s) for j, s in enumerate(scores)]
        got = tracker.step(boxes, 0.0 if i == 0 else 0.5)
        out.append({round(b["translation"][0]): b["detection_score"] for b in got})
    return out


@pytest.mark.parametrize("decay", [0.0, 0.15])
def test_point_tracker_scores_equal_numpy(decay):
    with open(MODEL) as f:
        model = json.load(f)
    rng = np.random.default_rng(7)
    frames = [list(rng.uniform(0.0, 1.0, size=12)) for _ in range(6)]
    config = {"preset": "cbmot-score", "score_update": "learned", "score_model": str(MODEL), "decay": decay}
    got = run_tracker(config, frames)
    track = list(frames[0])
    distinct = set()
    for i in range(1, len(frames)):
        for j in range(12):
            decayed = min(max(track[j] - decay, 0.0), 1.0)
            track[j] = numpy_score(model, decayed, frames[i][j])
            assert got[i][40 * j] == track[j], (i, j)
            distinct.add(round(track[j], 3))
    assert len(distinct) > 20  # scores vary: the comparison is not vacuous


def test_numpy_float32_order_is_close_to_float64():
    """The float32 evaluation stays within 1e-6 of the float64 one (the tolerance of the torch parity)."""
    with open(MODEL) as f:
        model = json.load(f)

    def f64(t, d):
        x = np.array([np.float32(t), np.float32(d)], dtype=np.float64)
        for layer in model["layers"]:
            y = np.array(layer["weight"]) @ x + np.array(layer["bias"])
            act = layer["activation"]
            if act == "leaky_relu":
                y = np.where(y > 0, y, y * layer["negative_slope"])
            elif act == "relu":
                y = np.maximum(y, 0)
            elif act == "tanh":
                y = np.tanh(y)
            elif act == "sigmoid":
                y = 1 / (1 + np.exp(-y))
            x = y
        return x[0]

    for t in np.linspace(0, 1, 11):
        for d in np.linspace(0, 1, 11):
            assert abs(numpy_score(model, t, d) - f64(t, d)) < 1e-6


def test_kalman_tracker_scores_equal_numpy():
    with open(MODEL) as f:
        model = json.load(f)
    with open(ROOT / "configs" / "scoretrack.json") as f:
        config = json.load(f)
    config.update({"score_update": "learned", "score_model": str(MODEL)})
    decay = config["decay"]
    frames = [[0.9, 0.6, 0.5], [0.5, 0.8, 0.7], [0.65, 0.9, 0.6], [0.7, 0.55, 0.95]]
    got = run_tracker(config, frames)
    track = list(frames[0])
    for i in range(1, len(frames)):
        assert len(got[i]) == 3
        for j in range(3):
            track[j] = numpy_score(model, min(max(track[j] - decay, 0.0), 1.0), frames[i][j])
            assert got[i][40 * j] == track[j], (i, j)
    config["score_update"] = "mul"
    del config["score_model"]  # read by the learned update only: refused beside mul
    assert run_tracker(config, frames)[-1] != got[-1]  # the learned update is not the closed form


def test_learned_update_without_a_model_is_a_value_error():
    with pytest.raises(ValueError, match="score-model"):
        scoretrack.Tracker({"preset": "cbmot-score", "score_update": "learned"})
    with pytest.raises(ValueError, match="nonexistent"):
        scoretrack.Tracker({"preset": "cbmot-score", "score_update": "learned", "score_model": "/nonexistent.json"})


def test_converter_matches_torch_forward(tmp_path):
    """scripts/convert_torch_score_model.py on a model saved as CBMOT saves its network (torch.save of a
    module with linear_functions, functions_array, final_linear and a dropout): the converted model gives
    torch's outputs to 1e-6. Needs torch (optional; skipped without it)."""
    torch = pytest.importorskip("torch")
    import subprocess
    import sys

    torch.manual_seed(5)
    model = _cbmot_like_network(tmp_path)
    model.eval()
    pth = tmp_path / "model.pth"
    torch.save(model, pth)
    out = tmp_path / "model.json"
    # A fresh interpreter, where the module class is not importable, as for CBMOT's own files.
    subprocess.run([sys.executable, str(ROOT / "scripts" / "convert_torch_score_model.py"), str(pth), str(out)],
                   check=True, cwd=ROOT)
    with open(out) as f:
        converted = json.load(f)
    assert [layer["activation"] for layer in converted["layers"]] == ["leaky_relu"] * 4 + ["sigmoid"]
    worst = 0.0
    with torch.no_grad():
        for t in np.linspace(0, 1, 9):
            for d in np.linspace(0, 1, 9):
                want = model(torch.Tensor(np.array([t, d]))).item()
                worst = max(worst, abs(numpy_score(converted, t, d) - want))
    assert worst < 1e-6


_NET_SOURCE = """
import torch
from torch import nn


class Net(nn.Module):
    def __init__(self):
        super().__init__()
        sizes = [2, 100, 100, 100, 100]
        self.functions_array = [nn.LeakyReLU() for _ in range(4)]
        self.linear_functions = nn.ModuleList([nn.Linear(sizes[i], sizes[i + 1]) for i in range(4)])
        self.final_linear = nn.Linear(100, 1)
        self.dropout = nn.Dropout(0.5)

    def forward(self, x):
        for lin, f in zip(self.linear_functions, self.functions_array):
            x = self.dropout(f(lin(x)))
        return torch.sigmoid(self.final_linear(x))
"""


def _cbmot_like_network(tmp_path):
    """A module-level class (picklable by name) in a file of its own, importable only in this process."""
    import importlib.util

    src = tmp_path / "cbmot_like_net.py"
    src.write_text(_NET_SOURCE)
    spec = importlib.util.spec_from_file_location("cbmot_like_net", src)
    module = importlib.util.module_from_spec(spec)
    import sys

    sys.modules["cbmot_like_net"] = module
    spec.loader.exec_module(module)
    return module.Net()
