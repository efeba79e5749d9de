"""Steps per second of the full episode runner against bare ``mj_step`` on the same scene.

One run: (1) the runner does a whole episode (sensors, controller, drive, trace buffers);
(2) the same episode again while recording every step's ``ctrl`` and ``qfrc_applied``;
(3) a bare loop replays those inputs through ``mj_step`` on a fresh copy of the scene, so
both loops see the same contacts. Ratio = runner steps/s / bare steps/s (target >= 0.7).

Usage: python benchmarks/runner_vs_mj_step.py [--repeats 3] [--objects tomato wooden_block]
"""

from __future__ import annotations

import argparse
import time
from unittest import mock

import mujoco
import numpy as np

from graspkit.catalog import load_catalog
from graspkit.episode import EpisodeSetup, run_episode
from graspkit.episode import runner as runner_module
from graspkit.rigs import RIGS


def _setup(obj: str, controller: str) -> EpisodeSetup:
    rig = RIGS["parallel"]
    return EpisodeSetup(rig, load_catalog()[obj], rig.controller(controller, 3.0))


def _record_inputs(obj: str, controller: str) -> tuple[str, np.ndarray, np.ndarray]:
    ctrl, qfrc = [], []
    real_step = mujoco.mj_step

    def recording_step(model: mujoco.MjModel, data: mujoco.MjData) -> None:
        ctrl.append(data.ctrl.copy())
        qfrc.append(data.qfrc_applied.copy())
        real_step(model, data)

    with mock.patch.object(runner_module.mujoco, "mj_step", recording_step):
        result = run_episode(_setup(obj, controller))
    return result.scene_xml, np.array(ctrl), np.array(qfrc)


def _bare(xml: str, ctrl: np.ndarray, qfrc: np.ndarray) -> float:
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    step = mujoco.mj_step
    start = time.perf_counter()
    for c, q in zip(ctrl, qfrc, strict=True):
        data.ctrl[:] = c
        data.qfrc_applied[:] = q
        step(model, data)
    return len(ctrl) / (time.perf_counter() - start)


def _runner(obj: str, controller: str) -> tuple[float, int]:
    setup = _setup(obj, controller)
    start = time.perf_counter()
    result = run_episode(setup)
    return len(result.time_s) / (time.perf_counter() - start), len(result.time_s)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument(
        "--objects", nargs="+", default=["tomato", "wooden_block", "plastic_bottle_filled"]
    )
    parser.add_argument("--controller", default="pid")
    args = parser.parse_args()
    print(f"mujoco {mujoco.__version__}, controller {args.controller}, best of {args.repeats}")
    print(
        f"{'object':24s} {'steps':>6s} {'runner [steps/s]':>17s} {'bare mj_step':>13s} "
        f"{'ratio':>6s}"
    )
    for obj in args.objects:
        xml, ctrl, qfrc = _record_inputs(obj, args.controller)
        runner_rates, bare_rates, steps = [], [], 0
        for _ in range(args.repeats):  # interleaved, so load changes hit both
            rate, steps = _runner(obj, args.controller)
            runner_rates.append(rate)
            bare_rates.append(_bare(xml, ctrl, qfrc))
        ours, bare = max(runner_rates), max(bare_rates)
        print(f"{obj:24s} {steps:6d} {ours:17.0f} {bare:13.0f} {ours / bare:6.2f}")


if __name__ == "__main__":
    main()
