"""Steps per second of the engine against bare ``mj_step`` on the same scene, for every rig.

One run per rig (its example object, default controller): (1) the engine runs the episode
while a wrapper on the world's own ``physics_step`` records every step's ``ctrl`` and
``qfrc_applied`` and the state it starts from; (2) a bare loop replays those inputs through
``mj_step`` from that state on a fresh copy of the scene, so both loops see the same contacts;
(3) engine and bare loop are timed interleaved, best of ``--repeats``. Ratio = engine steps/s
over bare steps/s (the engine's time includes compiling the scene and labelling the episode).

Usage: python benchmarks/runner_vs_mj_step.py [--repeats 5] [--rigs parallel soft-skin] [--tiny]
"""

from __future__ import annotations

import argparse
import time

import mujoco
import numpy as np

from graspkit.episode.runner import Episode, EpisodeSetup, simulate
from graspkit.rigs import RIGS
from graspkit.world.backend import MujocoWorld


def _episode(name: str) -> Episode:
    rig = RIGS[name]
    obj = rig.catalog()[rig.example_object]
    return rig.build(EpisodeSetup(rig, obj, rig.controller()))


def _recorded(
    name: str,
) -> tuple[str, dict[str, np.ndarray], np.ndarray, np.ndarray, np.ndarray]:
    """The episode's scene, its start state, every step's inputs and its final ``qpos``."""
    start: dict[str, np.ndarray] = {}
    final: list[np.ndarray] = []
    ctrl: list[np.ndarray] = []
    qfrc: list[np.ndarray] = []

    def hook(world: MujocoWorld) -> None:
        d = world.data
        start.update(qpos=d.qpos.copy(), qvel=d.qvel.copy(), ctrl=d.ctrl.copy())
        step = world.physics_step

        def recording(model: mujoco.MjModel, data: mujoco.MjData) -> None:
            ctrl.append(data.ctrl.copy())
            qfrc.append(data.qfrc_applied.copy())
            step(model, data)

        world.physics_step = recording
        final.append(d.qpos)  # the engine's state array: holds the last state at the end

    episode = _episode(name)
    simulate(episode, hook)
    return episode.scene.xml, start, np.array(ctrl), np.array(qfrc), final[0].copy()


def _bare(
    xml: str, start: dict[str, np.ndarray], ctrl: np.ndarray, qfrc: np.ndarray
) -> tuple[float, np.ndarray]:
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    data.qpos[:], data.qvel[:], data.ctrl[:] = start["qpos"], start["qvel"], start["ctrl"]
    mujoco.mj_forward(model, data)
    step = mujoco.mj_step
    began = time.perf_counter()
    for c, q in zip(ctrl, qfrc, strict=True):
        data.ctrl[:] = c
        data.qfrc_applied[:] = q
        step(model, data)
    return time.perf_counter() - began, data.qpos.copy()


def _engine(name: str) -> float:
    episode = _episode(name)  # built outside the timing, as the bare scene is compiled outside
    began = time.perf_counter()
    simulate(episode)
    return time.perf_counter() - began


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--rigs", nargs="+", default=list(RIGS))
    parser.add_argument("--tiny", action="store_true", help="one repeat: check that it runs")
    args = parser.parse_args(argv)
    repeats = 1 if args.tiny else args.repeats
    print(f"mujoco {mujoco.__version__}; best of {repeats}, engine and bare interleaved")
    print(
        f"{'rig':12s} {'steps':>6s} {'engine [steps/s]':>17s} {'bare mj_step':>13s} {'ratio':>6s}"
        f" {'replay':>7s}"
    )
    for name in args.rigs:
        xml, start, ctrl, qfrc, final = _recorded(name)
        ours: list[float] = []
        bare: list[float] = []
        for _ in range(repeats):  # interleaved, so a busy machine slows both alike
            ours.append(_engine(name))
            seconds, replayed = _bare(xml, start, ctrl, qfrc)
            bare.append(seconds)
        exact = "exact" if np.array_equal(replayed, final) else "DIFFERS"  # same scene, inputs
        steps = len(ctrl)
        engine, plain = steps / min(ours), steps / min(bare)
        print(
            f"{name:12s} {steps:6d} {engine:17.0f} {plain:13.0f} {engine / plain:6.2f} {exact:>7s}"
        )


if __name__ == "__main__":
    main()
