"""Seed 004 rig throughput: campaign grasps per minute, and training plus 5-fold evaluation
time per model, side by side in one run (the runner against bare ``mj_step`` is in
``runner_vs_mj_step.py``, for every rig).

(1) A campaign of ``--grasps`` grasps on ``--workers`` processes into a temporary folder
(perception, grasp, trace writing). (2) Every model on success/SL of ``--data`` (default: the
campaign just recorded), 5 folds.

Usage: python benchmarks/soft_skin.py [--grasps 20] [--workers 2] [--data DIR] [--skip-models]
       [--max-epochs 200] [--tiny]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from graspkit.campaign import run_campaign
from graspkit.learn import MODEL_NAMES, Training, evaluate
from graspkit.rigs import RIGS
from graspkit.soft.study import open_dataset


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--grasps", type=int, default=20)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--data", type=Path, default=None)
    parser.add_argument("--max-epochs", type=int, default=200)
    parser.add_argument("--skip-models", action="store_true")
    parser.add_argument("--tiny", action="store_true", help="two grasps on one worker, no models")
    args = parser.parse_args(argv)
    grasps, workers = (2, 1) if args.tiny else (args.grasps, args.workers)
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        run_campaign(RIGS["soft-skin"], Path(tmp) / "campaign", grasps, seed=0, workers=workers)
        minutes = (time.perf_counter() - start) / 60
        print(
            f"campaign: {grasps} grasps on {workers} workers in {60 * minutes:.1f} s: "
            f"{grasps / minutes:.1f} grasps/min "
            f"(the paper's 2585: {2585 / (grasps / minutes):.0f} min)"
        )
        if args.skip_models or args.tiny:
            return
        dataset = open_dataset(args.data or Path(tmp) / "campaign")
        training = Training(max_epochs=args.max_epochs)
        print(f"\nmodels on success/SL, {dataset.n_grasps} grasps, 5 folds:")
        print(f"{'model':12s} {'train+5-fold [s]':>17s} {'accuracy':>9s}")
        for name in MODEL_NAMES:
            start = time.perf_counter()
            scores = evaluate(dataset, "success", "SL", name, 0, training=training)
            seconds = time.perf_counter() - start
            print(f"{name:12s} {seconds:17.1f} {scores.mean:9.3f}")


if __name__ == "__main__":
    main()
