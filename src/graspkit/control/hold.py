"""Close to a force, then hold the jaw position: an industrial gripper's force-set grasp."""

from __future__ import annotations

from graspkit.control.base import Observation
from graspkit.control.command import JAW, Commands, DriveMode, GripCommand
from graspkit.errors import InvalidValueError

__all__ = ["ForceThenHold"]


class ForceThenHold:
    """Narrow the width until the grip force reaches ``target_n``, then keep the width.

    Args:
        target_n: Grip force to reach in [N].
        approach_m_s: Width decrease per second while closing, in [m/s].
        period_s: Control period in [s].
        width_channel: Reading of the jaw encoder in [m].
    """

    name = "force-then-hold"

    def __init__(
        self,
        target_n: float,
        approach_m_s: float = 0.002,
        period_s: float = 1e-3,
        width_channel: str = "jaw_width",
    ) -> None:
        if not target_n > 0:
            raise InvalidValueError("target_n", target_n, "a positive force in N")
        self.target_n, self.approach_m_s, self.period_s = target_n, approach_m_s, period_s
        self.width_channel = width_channel
        self.width_m = 0.0
        self.holding = False

    def reset(self, obs: Observation) -> Commands:
        """Start from the measured width."""
        self.width_m, self.holding = obs.readings[self.width_channel], False
        return self.update(obs)

    def update(self, obs: Observation) -> Commands:
        """Close until the target force, then hold."""
        self.holding = self.holding or obs.grip_force_n >= self.target_n
        if not self.holding:
            self.width_m -= self.approach_m_s * self.period_s
        return {JAW: GripCommand(DriveMode.WIDTH, self.width_m)}

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {"name": self.name, "target_n": self.target_n}
