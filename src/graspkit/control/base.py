"""The controller protocol: calibrated readings in, a grip command out."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Protocol

from graspkit.control.command import DriveMode, GripCommand

__all__ = ["Controller", "Observation"]


@dataclass(frozen=True)
class Observation:
    """What a real controller sees at one tick: its clock and calibrated sensor readings.

    Attributes:
        t_s: Controller clock in [s].
        phase: Name of the routine phase (the controller may behave per phase).
        readings: Latest calibrated value of every sensor channel, by name.
        grip_force_n: The rig's grip-force estimate from its force sensors, in [N].
    """

    t_s: float
    phase: str
    readings: Mapping[str, float]
    grip_force_n: float


class Controller(Protocol):
    """A grip-force controller. It never sees simulation truth.

    Attributes:
        name: Registry name.
        mode: The drive mode of every command it issues.
        period_s: Its control period in [s].
    """

    name: str
    mode: DriveMode
    period_s: float

    def reset(self, obs: Observation) -> GripCommand:
        """Start control (first tick of the squeeze phase)."""
        ...

    def update(self, obs: Observation) -> GripCommand:
        """One control tick."""
        ...

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        ...
