"""Signal conditioning circuits: sensor resistance -> output voltage, and back."""

from __future__ import annotations

import math
from dataclasses import dataclass

from graspkit.errors import InvalidValueError

__all__ = ["InvertingAmplifier", "VoltageDivider"]


@dataclass(frozen=True)
class VoltageDivider:
    """Sensor resistance on the supply side, fixed resistor to ground.

    ``V_out = V_in * R_m / (R_m + R_S)`` (seed 001, eq. 36); the same circuit as
    ``V_o = V / (1 + R_F / R_M)`` (seed 003, eq. 1).

    Attributes:
        v_in_v: Supply voltage in [V].
        r_fixed_ohm: Fixed resistor R_m in [ohm].
    """

    v_in_v: float
    r_fixed_ohm: float

    def __post_init__(self) -> None:
        for name in ("v_in_v", "r_fixed_ohm"):
            if not getattr(self, name) > 0:
                raise InvalidValueError(f"divider.{name}", getattr(self, name), "> 0")

    def output_v(self, r_sensor_ohm: float) -> float:
        """Output voltage in [V] for a sensor resistance in [ohm] (``inf``: open)."""
        if math.isinf(r_sensor_ohm):
            return 0.0
        return self.v_in_v * self.r_fixed_ohm / (self.r_fixed_ohm + r_sensor_ohm)

    def sensor_ohm(self, v_out_v: float) -> float:
        """Sensor resistance in [ohm] that gives ``v_out_v`` (``inf`` at 0 V)."""
        if v_out_v <= 0:
            return math.inf
        return self.r_fixed_ohm * (self.v_in_v / v_out_v - 1.0)


@dataclass(frozen=True)
class InvertingAmplifier:
    """Transimpedance stage of the FlexiForce board: ``SIG = R_ref * VCC / R`` (seed 000,
    sec. 2.4.2), clipped to the rails [0, VCC].

    Attributes:
        vcc_v: Supply voltage in [V].
        r_ref_ohm: Feedback resistance in [ohm].
    """

    vcc_v: float
    r_ref_ohm: float

    def __post_init__(self) -> None:
        for name in ("vcc_v", "r_ref_ohm"):
            if not getattr(self, name) > 0:
                raise InvalidValueError(f"amplifier.{name}", getattr(self, name), "> 0")

    def output_v(self, r_sensor_ohm: float) -> float:
        """Output voltage in [V] for a sensor resistance in [ohm]."""
        if r_sensor_ohm <= 0:
            return self.vcc_v
        return min(self.r_ref_ohm * self.vcc_v / r_sensor_ohm, self.vcc_v)

    def sensor_ohm(self, v_out_v: float) -> float:
        """Sensor resistance in [ohm] that gives ``v_out_v``."""
        if v_out_v <= 0:
            return math.inf
        return self.r_ref_ohm * self.vcc_v / v_out_v
