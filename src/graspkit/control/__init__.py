"""Controllers: calibrated readings in, a grip command out; never simulation truth."""

from graspkit.control.base import Controller, Observation
from graspkit.control.command import DriveMode, GripCommand
from graspkit.control.open_loop import ConstantForce
from graspkit.control.pid import IncrementalPid, PidGains, PidVariant
from graspkit.control.step_down import ForceStepDown

__all__ = [
    "ConstantForce",
    "Controller",
    "DriveMode",
    "ForceStepDown",
    "GripCommand",
    "IncrementalPid",
    "Observation",
    "PidGains",
    "PidVariant",
]
