"""The minimum-grip-force search of seed 003 (sec. 2.4), as a controller."""

from __future__ import annotations

import math

from graspkit.control.base import Observation
from graspkit.control.command import JAW, Commands, DriveMode, GripCommand
from graspkit.errors import InvalidValueError

__all__ = ["ForceStepDown"]


class ForceStepDown:
    """Hold a start force, then in the search phase lower it step by step until slip appears.

    "Decrease the grasping force gradually until the slipping signal of grasped object
    appears, and at this moment record the value of gripping force sensor" (seed 003,
    sec. 2.4). The result is the last force step that held: the mean grip-force reading over
    its dwell. Slip is read from a reference channel (a lab gauge or a slip detector).

    Args:
        start_n: Force held until the search starts, in [N].
        step_fraction: Relative decrement per step.
        dwell_s: Time at each step in [s].
        slip_m: Travel of the slip channel, from the start of the search, that counts as slip
            in [m].
        slip_channel: Name of the reading that measures object travel in [m].
        period_s: Control period in [s].
    """

    name = "min-force-search"

    def __init__(
        self,
        start_n: float,
        step_fraction: float = 0.03,
        dwell_s: float = 0.4,
        slip_m: float = 0.0005,
        slip_channel: str = "slip_gauge",
        period_s: float = 0.01,
    ) -> None:
        if not start_n > 0:
            raise InvalidValueError("start force", start_n, "a positive force in N")
        self.start_n = start_n
        self.step_fraction = step_fraction
        self.dwell_s = dwell_s
        self.slip_m = slip_m
        self.slip_channel = slip_channel
        self.period_s = period_s
        self.finished = False
        self.min_force_n = math.nan
        self.slip_force_n = math.nan
        self.steps: list[tuple[float, float]] = []  # (commanded, mean reading) that held
        self._force = start_n
        self._reference: float | None = None
        self._step_start = 0.0
        self._readings: list[float] = []

    def reset(self, obs: Observation) -> Commands:
        """Apply the start force."""
        return {JAW: GripCommand(DriveMode.FORCE, self.start_n)}

    def update(self, obs: Observation) -> Commands:
        """One tick: outside the search hold the start force; inside it, step down."""
        if obs.phase != "search" or self.finished:
            return {JAW: GripCommand(DriveMode.FORCE, self._force)}
        travel_channel = obs.readings[self.slip_channel]
        if self._reference is None:
            self._reference, self._step_start = travel_channel, obs.t_s
        if abs(travel_channel - self._reference) > self.slip_m:
            self.finished = True
            self.slip_force_n = obs.grip_force_n
            if self.steps:
                self.min_force_n = self.steps[-1][1]
            return {JAW: GripCommand(DriveMode.FORCE, self._force)}
        self._readings.append(obs.grip_force_n)
        if obs.t_s - self._step_start >= self.dwell_s:
            self.steps.append((self._force, sum(self._readings) / len(self._readings)))
            self._force *= 1.0 - self.step_fraction
            self._step_start, self._readings = obs.t_s, []
        return {JAW: GripCommand(DriveMode.FORCE, self._force)}

    def describe(self) -> dict[str, object]:
        """Parameters and outcome for the trace metadata."""
        return {
            "name": self.name,
            "start_n": self.start_n,
            "step_fraction": self.step_fraction,
            "dwell_s": self.dwell_s,
            "slip_m": self.slip_m,
            "slip_channel": self.slip_channel,
            "steps": [list(s) for s in self.steps],
        }
