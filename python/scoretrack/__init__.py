"""scoretrack: nuScenes-style 3D multi-object tracking and its evaluation, over the C++ library.

Drop-in for the devkit's tracking evaluation::

    from scoretrack import TrackingEval, config_factory   # instead of the two nuscenes imports

and the library's commands as functions: track, Tracker (CenterPoint's PubTracker interface),
evaluate, sweep, simulate. Bad parameters raise ValueError, bad data scoretrack.InputError (with
.file and .place). Progress and warnings go to the logging logger "scoretrack".
"""

import logging as _logging

from ._scoretrack import (
    InputError,
    Tracker,
    TrackingConfig,
    TrackingEval,
    build_info,
    config_factory,
    evaluate,
    presets,
    simulate,
    sweep,
    track,
)

__all__ = [
    "InputError",
    "Tracker",
    "TrackingConfig",
    "TrackingEval",
    "build_info",
    "config_factory",
    "evaluate",
    "presets",
    "simulate",
    "sweep",
    "track",
]

__version__ = "0.1.0"

# A library logs; the application decides where it goes (logging.basicConfig shows the INFO lines).
_logging.getLogger("scoretrack").addHandler(_logging.NullHandler())
