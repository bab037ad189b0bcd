"""Runs CBMOT's main() (main.py of a cogsys-tuebingen/CBMOT checkout) on one detection file and prints the
wall seconds of the main() call alone (imports and set-up excluded), for scripts/bench_vs_cbmot.sh.

Usage: cbmot_main_timing.py CBMOT_DIR DETECTIONS FRAMES_META WORK_DIR [main.py options...]

main() reads WORK_DIR/frames_meta.json and WORK_DIR/annotations.json (the ground truth it uses only with
--Lidar_traindata); this script puts the given frame list there and an empty ground truth. main.py imports
the nuScenes devkit and tracker.py imports filterpy at module level without the point tracker using either;
when they are not installed, empty stand-in modules take their place (torch too: only --score_update nn uses
it). CBMOT needs numpy and scipy (Debian: python3-numpy, python3-scipy).
"""
import importlib.util
import json
import os
import shutil
import sys
import time
import types


def stand_in(name, **attributes):
    parts = name.split(".")
    if parts[0] not in sys.modules and importlib.util.find_spec(parts[0]) is not None:
        return  # installed
    for i in range(1, len(parts) + 1):
        module = sys.modules.setdefault(".".join(parts[:i]), types.ModuleType(".".join(parts[:i])))
        if i > 1:
            setattr(sys.modules[".".join(parts[: i - 1])], parts[i - 1], module)
    for key, value in attributes.items():
        setattr(sys.modules[name], key, value)


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    cbmot_dir, detections, frames_meta, work_dir = sys.argv[1:5]
    os.makedirs(work_dir, exist_ok=True)
    shutil.copyfile(frames_meta, os.path.join(work_dir, "frames_meta.json"))
    with open(frames_meta) as f:
        count = len(json.load(f)["frames"])
    with open(os.path.join(work_dir, "annotations.json"), "w") as f:
        json.dump({"samples": [None] * count}, f)

    stand_in("nuscenes", NuScenes=None)
    stand_in("nuscenes.utils.splits", val=[], test=[])
    stand_in("filterpy.kalman", KalmanFilter=None)
    stand_in("torch")  # only --score_update nn uses it
    sys.path.insert(0, cbmot_dir)
    sys.path.insert(0, os.path.join(cbmot_dir, "learning_score_update_function"))
    import main as cbmot_main  # noqa: E402  (CBMOT's main.py)

    sys.argv = ["main.py", "--checkpoint", detections, "--work_dir", work_dir] + sys.argv[5:]
    start = time.perf_counter()
    cbmot_main.main()
    print(f"CBMOT main(): {time.perf_counter() - start:.2f} s wall", flush=True)


if __name__ == "__main__":
    main()
