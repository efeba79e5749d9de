"""Shape-memory coils: their parameters and a first-order thermal model."""

from __future__ import annotations

import math
from dataclasses import dataclass

from graspkit.errors import require_positive

__all__ = ["SmaCoil", "SmaSpec"]


@dataclass(frozen=True)
class SmaSpec:
    """Shape-memory coils along each finger: heated, they pull the finger open (seed 004,
    sec. III: "The coils are activated via Joule heating ... pulling the gripper into the
    'open' configuration. When the shape-memory alloy cools, the fingers relax").

    The coil's transformed fraction follows first order, faster heating than cooling.

    Attributes:
        heating_s: Time constant of activation while heated, in [s].
        cooling_s: Time constant of relaxation while cooling, in [s]; the close takes about
            three of them (seed 004, sec. VII-A: closing takes 16.5 s).
        max_torque_n_m: Opening torque on each finger joint when fully activated, [N m].
    """

    heating_s: float = 1.0  # assumed
    cooling_s: float = 5.0  # assumed: ~95 % closed after 16.5 s
    max_torque_n_m: float = 0.028  # assumed: opens each joint 0.4 rad against its spring

    def __post_init__(self) -> None:
        require_positive(self, "sma", ("heating_s", "cooling_s", "max_torque_n_m"))


class SmaCoil:
    """Transformed fraction of the coil in [0, 1]: 1 fully open, 0 relaxed.

    Args:
        spec: Time constants and torque.
        timestep_s: Integration step in [s].
    """

    def __init__(self, spec: SmaSpec, timestep_s: float) -> None:
        self.spec = spec
        self.heated = False
        self.fraction = 0.0
        self.rise = 1.0 - math.exp(-timestep_s / spec.heating_s)  # per step, heated
        self.fall = 1.0 - math.exp(-timestep_s / spec.cooling_s)  # per step, cooling

    def step(self) -> float:
        """Advance one step; the opening torque per joint in [N m]."""
        if self.heated:
            self.fraction += (1.0 - self.fraction) * self.rise
        else:
            self.fraction -= self.fraction * self.fall
        return self.fraction * self.spec.max_torque_n_m
