"""Controllers: calibrated readings in, commands per actuator group out; never simulation truth."""

from graspkit.control.base import Controller, Observation, Passive
from graspkit.control.command import (
    JAW,
    Command,
    Commands,
    DriveMode,
    GripCommand,
    HeatCommand,
    JointTargets,
)
from graspkit.control.open_loop import ConstantForce
from graspkit.control.pid import IncrementalPid, PidGains, PidVariant
from graspkit.control.step_down import ForceStepDown

__all__ = [
    "JAW",
    "Command",
    "Commands",
    "ConstantForce",
    "Controller",
    "DriveMode",
    "ForceStepDown",
    "GripCommand",
    "HeatCommand",
    "IncrementalPid",
    "JointTargets",
    "Observation",
    "Passive",
    "PidGains",
    "PidVariant",
]
