"""Constant force, open loop: command it once and never look at the sensors."""

from __future__ import annotations

from graspkit.control.base import Observation
from graspkit.control.command import JAW, Commands, DriveMode, GripCommand
from graspkit.errors import InvalidValueError

__all__ = ["ConstantForce"]


class ConstantForce:
    """Hold a fixed per-pad motor force.

    Args:
        force_n: Closing force per pad in [N].
        period_s: Tick period in [s] (it only re-issues the same command).
    """

    name = "open-loop"

    def __init__(self, force_n: float, period_s: float = 0.1) -> None:
        if not force_n > 0:
            raise InvalidValueError("force_n", force_n, "a positive force in N")
        self.force_n = float(force_n)
        self.period_s = period_s

    def reset(self, obs: Observation) -> Commands:
        """Apply the force."""
        return {JAW: GripCommand(DriveMode.FORCE, self.force_n)}

    def update(self, obs: Observation) -> Commands:
        """Keep the force."""
        return {JAW: GripCommand(DriveMode.FORCE, self.force_n)}

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {"name": self.name, "force_n": self.force_n}
