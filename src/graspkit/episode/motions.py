"""Motions: set-point sequences for one actuator channel over a routine segment.

A motion turns the channel's set-point at the segment's start into one set-point per physics
step. Scripted motions (ramp, slew, swing, servo steps) and a planner's output (waypoints, e.g.
from inverse kinematics) are the same kind of thing to the engine. A path sampled at each
step's end (the default) reaches its target on the segment's last step; sampled at each step's
start it is a zero-order hold of the path, and the channel takes the motion's ``final`` value
when the segment is over.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

from graspkit.errors import InvalidValueError

__all__ = ["Motion", "Ramp", "ServoSteps", "Slew", "Swing", "Waypoints", "steps_of"]


def steps_of(duration_s: float, dt_s: float) -> int:
    """Physics steps in a duration: ``round(duration / dt)``."""
    return round(duration_s / dt_s)


class Motion(Protocol):
    """A set-point sequence for one channel."""

    def setpoints(self, start: float, duration_s: float | None, dt_s: float) -> list[float]:
        """One set-point per step, starting from ``start``.

        Args:
            start: The channel's set-point when the segment begins.
            duration_s: The segment's duration in [s]; None when the motion sets its own length.
            dt_s: Physics step in [s].
        """
        ...

    def final(self, start: float) -> float | None:
        """The set-point the channel rests at once the motion has run to its end (None: the
        last set-point)."""
        ...

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        ...


def _needs(duration_s: float | None, what: str) -> float:
    if duration_s is None:
        raise InvalidValueError(f"{what} duration", None, "a segment with a duration")
    return duration_s


_SAMPLED = ("end", "start")


@dataclass(frozen=True)
class Ramp:
    """A smooth (cosine) move to ``to`` or by ``by`` over the segment.

    Attributes:
        to: Target set-point; or
        by: Change of the set-point.
        sampled: ``"end"``: set-point ``i`` is the path at ``(i + 1) / n`` of the way (it is on
            the target at the last step); ``"start"``: at ``i dt / duration`` (the target is
            taken when the segment ends).
    """

    to: float | None = None
    by: float | None = None
    sampled: str = "end"

    def __post_init__(self) -> None:
        if (self.to is None) == (self.by is None):
            raise InvalidValueError("ramp", (self.to, self.by), "exactly one of to= and by=")
        if self.sampled not in _SAMPLED:
            raise InvalidValueError("ramp sampled", self.sampled, f"one of {_SAMPLED}")

    def _end(self, start: float) -> float:
        return self.to if self.to is not None else start + (self.by or 0.0)

    def setpoints(self, start: float, duration_s: float | None, dt_s: float) -> list[float]:
        """Cosine profile of the move."""
        duration = _needs(duration_s, "ramp")
        n = steps_of(duration, dt_s)
        end = self._end(start)
        span = end - start
        if self.sampled == "end":
            return [start + span * 0.5 * (1 - math.cos(math.pi * ((i + 1) / n))) for i in range(n)]
        if start == end or duration <= 0:
            return [end] * n
        return [
            start + span * 0.5 * (1.0 - math.cos(math.pi * min(max(i * dt_s / duration, 0.0), 1.0)))
            for i in range(n)
        ]

    def final(self, start: float) -> float | None:
        """Sampled at the step's start: the target (else the last set-point, on the target)."""
        return self._end(start) if self.sampled == "start" else None

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {"motion": "ramp", "to": self.to, "by": self.by, "sampled": self.sampled}


@dataclass(frozen=True)
class Slew:
    """Constant-speed move until the set-point passes ``limit``; its length is its own.

    Attributes:
        rate_per_s: Change per second (negative moves down), in the channel's unit per [s].
        limit: The set-point it stops at or beyond.
    """

    rate_per_s: float
    limit: float

    def __post_init__(self) -> None:
        if not (math.isfinite(self.rate_per_s) and self.rate_per_s != 0.0):
            raise InvalidValueError("slew rate_per_s", self.rate_per_s, "a non-zero finite rate")

    def setpoints(self, start: float, duration_s: float | None, dt_s: float) -> list[float]:
        """``start + k * rate * dt``, accumulated, while the previous set-point is short of the
        limit."""
        step = abs(self.rate_per_s) * dt_s
        down = self.rate_per_s < 0
        values, value = [], start
        while (value > self.limit) if down else (value < self.limit):
            value = value - step if down else value + step
            values.append(value)
        return values

    def final(self, start: float) -> float | None:
        """The last set-point."""
        return None

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {"motion": "slew", "rate_per_s": self.rate_per_s, "limit": self.limit}


@dataclass(frozen=True)
class Swing:
    """Sine oscillation about the start: ``start + amplitude sin(2 pi t / period)``.

    Attributes:
        amplitude: Half the peak-to-peak swing, in the channel's unit.
        period_s: Period of one swing in [s].
        sampled: The sine at the end (``"end"``) or the start (``"start"``) of each step; sampled
            at the start, the channel takes the start value again when the segment ends.
    """

    amplitude: float
    period_s: float
    sampled: str = "end"

    def __post_init__(self) -> None:
        if not self.period_s > 0:
            raise InvalidValueError("swing period_s", self.period_s, "a positive period in s")
        if self.sampled not in _SAMPLED:
            raise InvalidValueError("swing sampled", self.sampled, f"one of {_SAMPLED}")

    def setpoints(self, start: float, duration_s: float | None, dt_s: float) -> list[float]:
        """The sine at each step."""
        n = steps_of(_needs(duration_s, "swing"), dt_s)
        first = 1 if self.sampled == "end" else 0
        return [
            start + self.amplitude * math.sin(2.0 * math.pi * ((i + first) * dt_s) / self.period_s)
            for i in range(n)
        ]

    def final(self, start: float) -> float | None:
        """Sampled at the step's start: back at the start (else the last set-point)."""
        return start if self.sampled == "start" else None

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {
            "motion": "swing",
            "amplitude": self.amplitude,
            "period_s": self.period_s,
            "sampled": self.sampled,
        }


@dataclass(frozen=True)
class ServoSteps:
    """A servo stepped to each of ``targets`` (relative to the start) in turn, each for
    ``dwell_s``, moving at most ``max_rate_per_s``; its length is its own.

    Attributes:
        targets: Set-points relative to the start, visited in order.
        dwell_s: Time given to each target in [s].
        max_rate_per_s: Top speed of the servo, in the channel's unit per [s].
    """

    targets: tuple[float, ...]
    dwell_s: float
    max_rate_per_s: float

    def __post_init__(self) -> None:
        if not (self.dwell_s > 0 and self.max_rate_per_s > 0):
            raise InvalidValueError(
                "servo steps", (self.dwell_s, self.max_rate_per_s), "positive dwell and speed"
            )

    def setpoints(self, start: float, duration_s: float | None, dt_s: float) -> list[float]:
        """Slew-limited steps toward each target."""
        max_step = self.max_rate_per_s * dt_s
        per_target = max(1, steps_of(self.dwell_s, dt_s))
        values, command = [], start
        for offset in self.targets:
            target = start + offset
            for _ in range(per_target):
                command += min(max(target - command, -max_step), max_step)
                values.append(command)
        return values

    def final(self, start: float) -> float | None:
        """The last set-point."""
        return None

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {
            "motion": "servo_steps",
            "targets": list(self.targets),
            "dwell_s": self.dwell_s,
            "max_rate_per_s": self.max_rate_per_s,
        }


@dataclass(frozen=True)
class Waypoints:
    """Through absolute set-points at given times, cosine-blended between them (a planner's
    output: joint waypoints from inverse kinematics, a pick-and-place path); its length is the
    last time's.

    Attributes:
        times_s: Strictly increasing times of the waypoints from the segment start, in [s].
        values: The set-point at each time; before the first time the motion blends from the
            start value.
    """

    times_s: Sequence[float]
    values: Sequence[float]

    def __post_init__(self) -> None:
        times = list(self.times_s)
        if not times or len(times) != len(self.values):
            raise InvalidValueError("waypoints", len(times), "as many times as values, >= 1")
        if times[0] <= 0 or any(b <= a for a, b in itertools.pairwise(times)):
            raise InvalidValueError("waypoints times_s", times, "positive, increasing times")

    def setpoints(self, start: float, duration_s: float | None, dt_s: float) -> list[float]:
        """A cosine blend between consecutive waypoints (zero speed at each)."""
        times = [0.0, *self.times_s]
        values = [start, *self.values]
        out, j = [], 0
        for i in range(steps_of(times[-1], dt_s)):
            t = (i + 1) * dt_s
            while j < len(times) - 2 and t > times[j + 1]:
                j += 1
            s = min(max((t - times[j]) / (times[j + 1] - times[j]), 0.0), 1.0)
            out.append(values[j] + (values[j + 1] - values[j]) * 0.5 * (1 - math.cos(math.pi * s)))
        return out

    def final(self, start: float) -> float | None:
        """The last waypoint."""
        return float(self.values[-1])

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {"motion": "waypoints", "times_s": list(self.times_s), "values": list(self.values)}
