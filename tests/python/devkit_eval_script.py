"""A tracking evaluation script written for the nuScenes devkit (as CenterPoint's pub_test.py evaluates).

test_drop_in.py runs it after replacing the two devkit imports with
`from scoretrack import TrackingEval, config_factory`; nothing else changes.
Usage: devkit_eval_script.py RESULTS OUTPUT_DIR DATAROOT
"""
import json
import sys

from nuscenes.eval.common.config import config_factory
from nuscenes.eval.tracking.evaluate import TrackingEval


def eval_tracking(res_path, eval_set="val", output_dir=None, root_path=None):
    cfg = config_factory("tracking_nips_2019")
    nusc_eval = TrackingEval(
        config=cfg,
        result_path=res_path,
        eval_set=eval_set,
        output_dir=output_dir,
        verbose=True,
        nusc_version="v1.0-trainval",
        nusc_dataroot=root_path,
    )
    metrics_summary = nusc_eval.main()
    return metrics_summary


if __name__ == "__main__":
    summary = eval_tracking(sys.argv[1], "val", sys.argv[2], sys.argv[3])
    print("AMOTA", summary["amota"])
    with open(sys.argv[2] + "/returned_summary.json", "w") as f:
        json.dump(summary, f, indent=2)
