"""Trend of the normal force (rising, falling, constant) from the force sensor."""

from __future__ import annotations

from collections import deque
from enum import IntEnum

from graspkit.errors import InvalidValueError

__all__ = ["ForceTrend", "Trend"]


class Trend(IntEnum):
    """Direction of the normal grasping force (seed 003, sec. 2.3)."""

    FALLING = -1
    CONSTANT = 0
    RISING = 1


class ForceTrend:
    """Slope of the force over a sliding window against a dead band.

    Args:
        window: Samples between the two ends of the slope, e.g. 20 at 1 kHz (20 ms).
        sample_s: Sample period in [s].
        deadband_n_s: Slopes smaller than this in [N/s] count as constant.
        smoothing: Exponential smoothing factor in (0, 1] applied before the slope (1: none).
    """

    def __init__(
        self, window: int, sample_s: float, deadband_n_s: float, smoothing: float = 0.2
    ) -> None:
        if window < 1:
            raise InvalidValueError("trend window", window, "at least 1 sample")
        if not 0 < smoothing <= 1:
            raise InvalidValueError("trend smoothing", smoothing, "in (0, 1]")
        self.window, self.sample_s, self.deadband_n_s, self.smoothing = (
            window,
            sample_s,
            deadband_n_s,
            smoothing,
        )
        self._history: deque[float] = deque(maxlen=window + 1)
        self._smooth: float | None = None
        self.slope_n_s = 0.0

    def reset(self) -> None:
        """Forget the history."""
        self._history.clear()
        self._smooth = None
        self.slope_n_s = 0.0

    def update(self, force_n: float) -> Trend:
        """Feed one force sample in [N]; the current trend."""
        smooth = (
            force_n
            if self._smooth is None
            else self._smooth + self.smoothing * (force_n - self._smooth)
        )
        self._smooth = smooth
        history = self._history
        history.append(smooth)
        if len(history) <= self.window:
            return Trend.CONSTANT
        self.slope_n_s = (history[-1] - history[0]) / (self.window * self.sample_s)
        if self.slope_n_s > self.deadband_n_s:
            return Trend.RISING
        if self.slope_n_s < -self.deadband_n_s:
            return Trend.FALLING
        return Trend.CONSTANT
