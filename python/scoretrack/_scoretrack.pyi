"""Type stubs of the _scoretrack extension module (re-exported by the scoretrack package)."""

import os
from typing import Any, Mapping, Optional, Sequence, Union

PathLike = Union[str, "os.PathLike[str]"]
JsonDict = dict[str, Any]
# A preset name ("centerpoint", "cbmot-count", "cbmot-score"), a config file path, or a dict in the
# config file schema (optionally with "preset").
TrackerConfigLike = Union[None, PathLike, Mapping[str, Any]]
# The devkit's TrackingConfig or scoretrack.TrackingConfig (anything with serialize() or the ten
# attributes), a dict in serialize() layout, "tracking_nips_2019", a config file path, or None.
EvalConfigLike = Union[None, PathLike, Mapping[str, Any], "TrackingConfig", Any]

class InputError(Exception):
    """Bad input data; str(e) names the file and the place."""

    file: str
    place: str

class TrackingConfig:
    """The tracking evaluation config (the devkit's TrackingConfig)."""

    tracking_names: list[str]
    pretty_tracking_names: dict[str, str]
    tracking_colors: dict[str, str]
    class_range: dict[str, float]
    dist_fcn: str
    dist_th_tp: float
    min_recall: float
    max_boxes_per_sample: int
    metric_worst: dict[str, float]
    num_thresholds: int
    class_names: list[str]
    @staticmethod
    def deserialize(content: Mapping[str, Any]) -> TrackingConfig: ...
    def serialize(self) -> JsonDict: ...

def config_factory(configuration_name: str) -> TrackingConfig: ...

class TrackingEval:
    """Drop-in for nuscenes.eval.tracking.evaluate.TrackingEval."""

    def __init__(
        self,
        config: EvalConfigLike,
        result_path: Union[PathLike, Mapping[str, Any]],
        eval_set: str,
        output_dir: PathLike,
        nusc_version: str,
        nusc_dataroot: PathLike,
        verbose: bool = True,
        render_classes: Optional[Sequence[str]] = None,
        *,
        motmetrics_compat: str = "1.4",
        threads: int = 0,
    ) -> None: ...
    def main(self, render_curves: bool = False) -> JsonDict: ...
    @property
    def cfg(self) -> TrackingConfig: ...

def evaluate(
    results: Union[PathLike, Mapping[str, Any]],
    dataroot: PathLike,
    version: str = "v1.0-trainval",
    split: str = "val",
    *,
    output_dir: Optional[PathLike] = None,
    scenes: Optional[Sequence[str]] = None,
    config: EvalConfigLike = None,
    motmetrics_compat: str = "1.4",
    per_scene: bool = False,
    extra_metrics: bool = False,
    distance_rounding: str = "openblas-avx2",
    threads: int = 0,
) -> JsonDict: ...
def track(
    detections: Union[PathLike, Mapping[str, Any]],
    *,
    frames: Union[None, PathLike, Sequence[Mapping[str, Any]], Mapping[str, Any]] = None,
    config: TrackerConfigLike = None,
    dataroot: Optional[PathLike] = None,
    version: str = "v1.0-trainval",
    split: Optional[str] = None,
    scenes: Optional[Sequence[str]] = None,
    ignore_extra_samples: bool = False,
    meta: Optional[Mapping[str, bool]] = None,
    camera: Optional[PathLike] = None,
) -> JsonDict: ...

class Tracker:
    """Incremental tracker with the interface of CenterPoint's PubTracker."""

    def __init__(self, config: TrackerConfigLike = None) -> None: ...
    def reset(self) -> None: ...
    def step(self, detections: Sequence[Mapping[str, Any]], time_lag: float) -> list[JsonDict]: ...
    @property
    def config(self) -> JsonDict: ...

def sweep(
    detections: PathLike,
    dataroot: PathLike,
    grid: Mapping[str, Union[str, Sequence[Any]]],
    *,
    version: str = "v1.0-trainval",
    split: str = "val",
    config: TrackerConfigLike = None,
    jobs: int = 0,
    max_configs: int = 10000,
    eval_config: Optional[PathLike] = None,
    ignore_extra_samples: bool = False,
    extra_metrics: bool = False,
) -> list[JsonDict]: ...
def simulate(
    out_dir: PathLike,
    *,
    scenes: Optional[int] = None,
    seed: int = 0,
    version: Optional[str] = None,
    split: Optional[str] = None,
    boxes_per_sample: Optional[int] = None,
    difficulty: Optional[str] = None,
    samples_per_scene: Optional[int] = None,
    ois: bool = False,
    centroid_noise_scale: Optional[float] = None,
    odometry_drift: Optional[float] = None,
) -> JsonDict: ...

def presets() -> dict[str, dict[str, str]]:
    """The built-in configs by name: {name: {"kind", "description", "json"}}; every config= takes the names."""
    ...

def build_info() -> dict[str, str]:
    """{"version", "commit", "build_type", "dependencies"} of the compiled module."""
    ...
