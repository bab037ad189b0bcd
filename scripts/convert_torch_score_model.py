#!/usr/bin/env python3
"""Converts a learned score update saved by torch (CBMOT's `torch.save(model)` of its `sc_up_fc_nn`, or an
`nn.Sequential` of Linear layers and activations) into scoretrack's JSON score model
(include/scoretrack/tracking/score_model.hpp, docs/learned_update.md):

    scripts/convert_torch_score_model.py MODEL.pth OUT.json

Needs torch (Debian: python3-torch); an optional tool, not a build dependency. CBMOT's module classes need
not be importable: a pickled class whose module is missing is loaded as a bare nn.Module, whose sub-modules
(linear_functions, functions_array, final_linear) are read as CBMOT's forward() uses them: each hidden
Linear followed by its activation (dropout is inactive in eval mode), then final_linear and a sigmoid.
The weights are written as the float32 values they are (a float64 that rounds back exactly).
"""
import argparse
import inspect
import json
import os
import sys
import tempfile
import types


def _torch():
    try:
        import torch  # noqa: PLC0415
    except ImportError:
        sys.exit("convert_torch_score_model.py: torch is not installed (Debian: apt-get install python3-torch)")
    return torch


def _load(path):
    """torch.load, with a module that cannot be imported replaced by one whose classes are bare modules
    (some torch builds ignore a custom pickle_module, so the stand-in goes into sys.modules)."""
    torch = _torch()

    class _Placeholder(torch.nn.Module):
        """Stands for a pickled module class that is not importable here (CBMOT's sc_up_fc_nn)."""

    def stand_in_class(name):
        if name.startswith("__"):
            raise AttributeError(name)
        return _Placeholder

    kwargs = {"map_location": "cpu"}
    if "weights_only" in inspect.signature(torch.load).parameters:
        kwargs["weights_only"] = False
    added = []
    try:
        for _ in range(20):
            try:
                return torch.load(path, **kwargs)
            except ModuleNotFoundError as e:
                if not e.name or e.name in sys.modules:
                    raise
                stand_in = types.ModuleType(e.name)
                stand_in.__path__ = []  # a package, so that its submodules can be stood in for too
                stand_in.__getattr__ = stand_in_class
                sys.modules[e.name] = stand_in
                added.append(e.name)
        raise SystemExit(f"{path}: too many modules missing to load it")
    finally:
        for name in added:
            del sys.modules[name]


def _activation(module):
    nn = _torch().nn
    if isinstance(module, nn.LeakyReLU):
        return {"activation": "leaky_relu", "negative_slope": float(module.negative_slope)}
    if isinstance(module, nn.ReLU):
        return {"activation": "relu"}
    if isinstance(module, nn.Tanh):
        return {"activation": "tanh"}
    if isinstance(module, nn.Sigmoid):
        return {"activation": "sigmoid"}
    if isinstance(module, (nn.Identity, nn.Dropout)):
        return None
    raise SystemExit(f"unsupported module in the score model: {type(module).__name__}")


def _dense(linear, activation):
    w = linear.weight.detach().to("cpu").float().numpy()
    if linear.bias is None:
        b = [0.0] * w.shape[0]
    else:
        b = [float(v) for v in linear.bias.detach().to("cpu").float().numpy()]
    layer = {"in": int(w.shape[1]), "out": int(w.shape[0]), "weight": [[float(v) for v in row] for row in w],
             "bias": b}
    layer.update(activation or {"activation": "identity"})
    return layer


def layers_of(model):
    """The dense layers of a CBMOT sc_up_fc_nn (by its attributes) or an nn.Sequential."""
    nn = _torch().nn
    if isinstance(model, dict):
        raise SystemExit("the file holds a state_dict, not a model: save the model itself (torch.save(model))")
    if isinstance(model, nn.Sequential):
        layers = []
        for m in model:
            if isinstance(m, nn.Linear):
                layers.append(_dense(m, None))
            else:
                act = _activation(m)
                if act is None:
                    continue
                if not layers or layers[-1]["activation"] != "identity":
                    raise SystemExit("an activation that does not follow a Linear layer")
                layers[-1].update(act)
        return layers
    if hasattr(model, "linear_functions") and hasattr(model, "final_linear"):
        hidden = list(model.linear_functions)
        functions = list(getattr(model, "functions_array", []))
        if len(functions) != len(hidden):
            raise SystemExit(f"{len(hidden)} hidden layers but {len(functions)} activations")
        layers = [_dense(lin, _activation(f)) for lin, f in zip(hidden, functions)]
        layers.append(_dense(model.final_linear, {"activation": "sigmoid"}))  # forward(): torch.sigmoid
        return layers
    raise SystemExit(f"not a score model this converter knows: {type(model).__name__}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("model", help="the .pth file (torch.save of the model)")
    ap.add_argument("out", help="the JSON score model to write")
    args = ap.parse_args()
    model = _load(args.model)
    doc = {"format": "scoretrack-score-model", "version": 1, "layers": layers_of(model)}
    if doc["layers"][0]["in"] != 2 or doc["layers"][-1]["out"] != 1:
        raise SystemExit("a score model maps 2 inputs to 1 output")
    # scoretrack refuses any other last activation: the output is a tracklet score in [0, 1].
    if doc["layers"][-1]["activation"] != "sigmoid":
        raise SystemExit("the last layer must end in a sigmoid (scores are in [0, 1]), not "
                         + doc["layers"][-1]["activation"])
    out_dir = os.path.dirname(os.path.abspath(args.out))
    fd, tmp = tempfile.mkstemp(dir=out_dir, prefix=".score-model-", suffix=".json")
    try:
        with os.fdopen(fd, "w") as f:
            json.dump(doc, f)
            f.write("\n")
        os.replace(tmp, args.out)
    except BaseException:
        os.unlink(tmp)
        raise


if __name__ == "__main__":
    main()
