"""What a grip controller asks of the jaw drive."""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum

from graspkit.errors import InvalidValueError

__all__ = ["DriveMode", "GripCommand"]


class DriveMode(StrEnum):
    """How the jaw drive interprets a command value."""

    FORCE = "force"  # per-pad closing force in [N] (current-controlled motor)
    MOTOR_SPEED = "motor_speed"  # motor speed omega in [rad/s] (seed 001, eq. 54: u_F = omega)
    WIDTH = "width"  # jaw separation in [m] (seed 003: finger distance)


@dataclass(frozen=True)
class GripCommand:
    """A drive mode and its set-point.

    Attributes:
        mode: How ``value`` is meant.
        value: Force in [N], motor speed in [rad/s] or width in [m].
    """

    mode: DriveMode
    value: float

    def __post_init__(self) -> None:
        if not math.isfinite(self.value):
            raise InvalidValueError(f"{self.mode} command", self.value, "a finite number")
