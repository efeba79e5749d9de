"""First-order thermal model of the shape-memory coils."""

from __future__ import annotations

import math

from graspkit.soft.gripper import SmaSpec

__all__ = ["SmaCoil"]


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
        self._rise = 1.0 - math.exp(-timestep_s / spec.heating_s)
        self._fall = 1.0 - math.exp(-timestep_s / spec.cooling_s)

    def step(self) -> float:
        """Advance one step; the opening torque per joint in [N m]."""
        if self.heated:
            self.fraction += (1.0 - self.fraction) * self._rise
        else:
            self.fraction -= self.fraction * self._fall
        return self.fraction * self.spec.max_torque_n_m
