"""The controller protocol: calibrated readings in, commands per actuator group out."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Protocol

from graspkit.control.command import Commands

__all__ = ["Controller", "Observation", "Passive"]


@dataclass(frozen=True)
class Observation:
    """What a real controller sees at one tick: its clock and calibrated sensor readings.

    Attributes:
        t_s: Controller clock in [s].
        phase: Name of the routine phase (the controller may behave per phase).
        readings: Latest calibrated value of every sensor channel, by channel name.
        grip_force_n: The rig's grip-force estimate from its force sensors, in [N] (NaN for a
            rig without force sensors).
    """

    t_s: float
    phase: str
    readings: Mapping[str, float]
    grip_force_n: float


class Controller(Protocol):
    """A controller. It never sees simulation truth.

    It runs from the first segment of the routine marked ``controlled`` on, every
    ``period_s``; a controller may also expose ``status() -> dict[str, float]`` (traced as
    ``ctrl.<key>`` columns) and ``finished`` (ends a segment waiting on it).

    Attributes:
        name: Registry name.
        period_s: Its control period in [s].
    """

    name: str
    period_s: float

    def reset(self, obs: Observation) -> Commands:
        """Start control (its first tick)."""
        ...

    def update(self, obs: Observation) -> Commands:
        """One control tick."""
        ...

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        ...


class Passive:
    """No feedback: the routine's own commands drive the rig (seed 004's SMA routine).

    Args:
        name: Registry name.
    """

    period_s = 1.0

    def __init__(self, name: str = "passive") -> None:
        self.name = name

    def reset(self, obs: Observation) -> Commands:
        """Nothing to command."""
        return {}

    def update(self, obs: Observation) -> Commands:
        """Nothing to command."""
        return {}

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {"name": self.name, "feedback": "none"}
