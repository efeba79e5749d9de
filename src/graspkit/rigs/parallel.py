"""Rig ``parallel``: the low-cost parallel gripper of seed 001 with an FSR in each jaw."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from graspkit.control.base import Controller
from graspkit.control.open_loop import ConstantForce
from graspkit.control.pid import IncrementalPid, PidGains
from graspkit.errors import UnknownNameError
from graspkit.rigs.base import Rig
from graspkit.sensors.unit import Sensor, calibrated_fsr
from graspkit.world.gripper import ParallelGripperSpec

__all__ = ["PARALLEL"]


def _sensors(rng: np.random.Generator) -> list[Sensor]:
    # seed 001, sec. 4.3: "the force sensor would be in each clamp".
    return [
        calibrated_fsr("fsr_l", "pad_l_force_n", rng),
        calibrated_fsr("fsr_r", "pad_r_force_n", rng),
    ]


def _open_loop(force_n: float, options: Mapping[str, str]) -> Controller:
    _only(options, set(), "open-loop")
    return ConstantForce(force_n)


def _pid(force_n: float, options: Mapping[str, str]) -> Controller:
    _only(options, {"variant"}, "pid")
    return IncrementalPid(force_n, PidGains(), options.get("variant", "PID"))


def _only(options: Mapping[str, str], allowed: set[str], controller: str) -> None:
    for key in options:
        if key not in allowed:
            raise UnknownNameError("option", key, allowed, f"of controller {controller!r}")


PARALLEL = Rig(
    name="parallel",
    description="two-jaw parallel gripper, FSR on each pad, motor-speed drive",
    source="seed 001",
    gripper=ParallelGripperSpec(),
    make_sensors=_sensors,
    grip_sensors=("fsr_l", "fsr_r"),
    controllers={"open-loop": _open_loop, "pid": _pid},
    default_controller="pid",
    default_force_n=3.0,  # assumed: 1.5 x the tomato's minimum force (seed 003, sec. 3.2)
)
