"""Seed 004 rig throughput: runner against bare ``mj_step``, campaign grasps per minute, and
training plus 5-fold evaluation time per model, side by side in one run.

(1) One grasp through the routine (skin sampling at 30 Hz, SMA coils, explicit damping,
recording), then a bare loop replaying its recorded ``ctrl`` and ``qfrc_applied`` through
``mj_step`` on a fresh copy of the scene. (2) A campaign of ``--grasps`` grasps on
``--workers`` processes into a temporary folder (perception, grasp, trace writing).
(3) Every model on success/SL of ``--data`` (default: the campaign just recorded), 5 folds.

Usage: python benchmarks/soft_skin.py [--grasps 20] [--workers 2] [--data DIR] [--skip-models]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path
from unittest import mock

import mujoco
import numpy as np

from graspkit.learn import MODEL_NAMES, Training, evaluate
from graspkit.soft import SoftConfig, SoftGripperSpec, plan_grasp, run_campaign, run_soft_grasp
from graspkit.soft import runner as runner_module
from graspkit.soft.skin import Skin
from graspkit.soft.study import open_dataset


def _one_grasp() -> tuple[float, str, np.ndarray, np.ndarray]:
    """Seconds of one grasp through the routine, its scene and the recorded inputs."""
    gripper = SoftGripperSpec()
    plan = plan_grasp(0, 0, "main", gripper)
    skin = Skin.build(np.random.default_rng(0))
    ctrl, qfrc = [], []
    real_step = mujoco.mj_step

    def recording_step(model: mujoco.MjModel, data: mujoco.MjData) -> None:
        ctrl.append(data.ctrl.copy())
        qfrc.append(data.qfrc_applied.copy())
        real_step(model, data)

    def sample(truth: dict[str, np.ndarray], rng: np.random.Generator):  # type: ignore[no-untyped-def]
        return skin.sample(truth, 0, rng)

    start = time.perf_counter()
    with mock.patch.object(runner_module.mujoco, "mj_step", recording_step):
        grasp = run_soft_grasp(
            gripper, plan.objects, plan.target, sample, np.random.default_rng(1), SoftConfig()
        )
    seconds = time.perf_counter() - start
    return seconds, grasp.scene_xml, np.array(ctrl), np.array(qfrc)


def _runner_seconds() -> float:
    gripper = SoftGripperSpec()
    plan = plan_grasp(0, 0, "main", gripper)
    skin = Skin.build(np.random.default_rng(0))
    start = time.perf_counter()
    run_soft_grasp(
        gripper,
        plan.objects,
        plan.target,
        lambda truth, rng: skin.sample(truth, 0, rng),
        np.random.default_rng(1),
        SoftConfig(),
    )
    return time.perf_counter() - start


def _bare_seconds(xml: str, ctrl: np.ndarray, qfrc: np.ndarray) -> float:
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    step = mujoco.mj_step
    start = time.perf_counter()
    for c, q in zip(ctrl, qfrc, strict=True):
        data.ctrl[:] = c
        data.qfrc_applied[:] = q
        step(model, data)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--grasps", type=int, default=20)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--data", type=Path, default=None)
    parser.add_argument("--max-epochs", type=int, default=200)
    parser.add_argument("--skip-models", action="store_true")
    args = parser.parse_args()
    print(f"mujoco {mujoco.__version__}; best of {args.repeats}")

    _, xml, ctrl, qfrc = _one_grasp()
    ours, bare = [], []
    for _ in range(args.repeats):  # interleaved, so load changes hit both
        ours.append(_runner_seconds())
        bare.append(_bare_seconds(xml, ctrl, qfrc))
    steps = len(ctrl)
    r, b = steps / min(ours), steps / min(bare)
    print(f"{'':28s} {'steps':>6s} {'steps/s':>9s} {'s/grasp':>8s}")
    print(f"{'soft-skin runner':28s} {steps:6d} {r:9.0f} {min(ours):8.2f}")
    print(f"{'bare mj_step, same inputs':28s} {steps:6d} {b:9.0f} {min(bare):8.2f}")
    print(f"ratio runner / bare: {r / b:.2f}")

    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        run_campaign(Path(tmp) / "campaign", args.grasps, seed=0, workers=args.workers)
        minutes = (time.perf_counter() - start) / 60
        print(
            f"campaign: {args.grasps} grasps on {args.workers} workers in {60 * minutes:.1f} s: "
            f"{args.grasps / minutes:.1f} grasps/min "
            f"(the paper's 2585: {2585 / (args.grasps / minutes):.0f} min)"
        )
        if args.skip_models:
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
