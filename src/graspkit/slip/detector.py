"""Streaming slip detection: Haar detail coefficients under seed 003's trend-conditioned rules."""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum

from graspkit.errors import InvalidValueError
from graspkit.slip.dwt import StreamingHaar
from graspkit.slip.trend import ForceTrend, Trend

__all__ = ["Detection", "SensorHealth", "SlipDetector", "is_slip"]

THRESHOLD_V = 0.13  # seed 003, sec. 2.3


class SensorHealth(StrEnum):
    """State of the slip-sensor channel."""

    OK = "ok"
    NAN = "nan"
    SATURATED = "saturated"
    FROZEN = "frozen"


def is_slip(detail: float, trend: Trend, threshold: float = THRESHOLD_V) -> bool:
    """Seed 003, sec. 2.3: rising force -> slip if d > th; falling -> d < -th; constant -> |d| > th.

    Loading gives negative and unloading positive coefficients, so a coefficient of the sign
    a load change produces is not taken as slip.
    """
    if trend is Trend.RISING:
        return detail > threshold
    if trend is Trend.FALLING:
        return detail < -threshold
    return abs(detail) > threshold


@dataclass(frozen=True)
class Detection:
    """The detector after one sample.

    Attributes:
        detail: Latest detail coefficient in [V] (held between pairs).
        trend: Latest force trend.
        slip: A slip was detected on this sample.
        health: Slip-sensor health.
        fresh: ``detail`` was computed on this sample (every second sample).
    """

    detail: float
    trend: Trend
    slip: bool
    health: SensorHealth
    fresh: bool = False


class SlipDetector:
    """Per-sample slip detector for a 1 kHz loop.

    Args:
        sample_s: Sample period in [s].
        threshold_v: Detail-coefficient threshold in [V] (seed 003: 0.13).
        trend_window_s: Window of the force-trend slope in [s] (assumed 20 ms).
        trend_deadband_n_s: Slope below which the force counts as constant, [N/s] (assumed).
        full_scale_v: Output at which the channel counts as saturated, in [V].
        saturated_samples: Consecutive full-scale samples that make a saturation fault.
        frozen_samples: Consecutive identical samples that make a frozen-channel fault.
    """

    def __init__(
        self,
        sample_s: float = 1e-3,
        threshold_v: float = THRESHOLD_V,
        trend_window_s: float = 0.02,
        trend_deadband_n_s: float = 1.0,
        full_scale_v: float = 4.998,
        saturated_samples: int = 10,
        frozen_samples: int = 100,
    ) -> None:
        if not sample_s > 0:
            raise InvalidValueError("sample_s", sample_s, "a positive period in s")
        if not threshold_v > 0:
            raise InvalidValueError("threshold_v", threshold_v, "a positive voltage")
        self.threshold_v = threshold_v
        self.full_scale_v = full_scale_v
        self.saturated_samples = saturated_samples
        self.frozen_samples = frozen_samples
        self._haar = StreamingHaar()
        self._trend = ForceTrend(
            max(1, round(trend_window_s / sample_s)), sample_s, trend_deadband_n_s
        )
        self.reset()

    def reset(self) -> None:
        """Start afresh."""
        self._haar.reset()
        self._trend.reset()
        self._detail = 0.0
        self._trend_now = Trend.CONSTANT
        self._health = SensorHealth.OK
        self._full = 0
        self._same = 0
        self._previous = math.nan
        self.detections = 0

    def update(self, slip_v: float, force_n: float) -> Detection:
        """Feed one slip-sensor sample in [V] and one force-sensor sample in [N]."""
        trend = self._trend.update(force_n)
        self._trend_now = trend
        health = self._check(slip_v)
        if health is not SensorHealth.OK:
            self._haar.reset()
            return Detection(self._detail, trend, False, health)
        detail = self._haar.update(slip_v)
        if detail is None:
            return Detection(self._detail, trend, False, health)
        self._detail = detail
        slip = is_slip(detail, trend, self.threshold_v)
        self.detections += slip
        return Detection(detail, trend, slip, health, fresh=True)

    def _check(self, slip_v: float) -> SensorHealth:
        """Latch a fault: NaN at once, saturation and a frozen value after a run of samples."""
        if self._health is not SensorHealth.OK:
            return self._health
        if slip_v != slip_v:
            self._health = SensorHealth.NAN
            return self._health
        self._full = self._full + 1 if slip_v >= self.full_scale_v else 0
        self._same = self._same + 1 if slip_v == self._previous else 0
        self._previous = slip_v
        if self._full >= self.saturated_samples:
            self._health = SensorHealth.SATURATED
        elif self._same >= self.frozen_samples:
            self._health = SensorHealth.FROZEN
        return self._health
