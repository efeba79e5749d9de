"""Force -> resistance laws of the piezoresistive force sensors in the seeds."""

from __future__ import annotations

import math
from dataclasses import dataclass

from graspkit.errors import InvalidValueError

__all__ = ["GRAM_FORCE_N", "FlexiForceA201", "FsrPowerLaw"]

GRAM_FORCE_N = 9.81e-3  # one gram-force in [N], with the simulator's g = 9.81 m/s^2


@dataclass(frozen=True)
class FsrPowerLaw:
    """Force-sensing resistor, ``R_S = a * F**b`` with F in [g] and R_S in [kohm]
    (seed 001, eqs. 37-38).

    Below the activation force the polymer film does not conduct (open circuit), as the
    zero readings of seed 001 Table 2 at 0 g and 36 g show.

    Attributes:
        a_kohm: Resistance at 1 g in [kohm].
        b: Power-law exponent (negative).
        activation_g: Smallest force that makes the film conduct, in [g].
    """

    a_kohm: float
    b: float
    activation_g: float

    def __post_init__(self) -> None:
        if not self.a_kohm > 0:
            raise InvalidValueError("fsr.a_kohm", self.a_kohm, "> 0")
        if not self.b < 0:
            raise InvalidValueError("fsr.b", self.b, "< 0 (resistance falls with force)")
        if not self.activation_g >= 0:
            raise InvalidValueError("fsr.activation_g", self.activation_g, ">= 0")

    def resistance_ohm(self, force_n: float) -> float:
        """Sensor resistance in [ohm] under a normal force in [N] (``inf`` below activation)."""
        grams = force_n / GRAM_FORCE_N
        if not grams > self.activation_g:
            return math.inf
        return float(1e3 * self.a_kohm * grams**self.b)


@dataclass(frozen=True)
class FlexiForceA201:
    """FlexiForce A201: conductance linear in force above a threshold (seed 000, sec. 2.4.2:
    "the resistance output of the sensor is linear with the force").

    Attributes:
        conductance_s_per_n: Conductance slope in [S/N].
        threshold_n: Force below which the sensor does not conduct, in [N].
    """

    conductance_s_per_n: float
    threshold_n: float

    def __post_init__(self) -> None:
        if not self.conductance_s_per_n > 0:
            raise InvalidValueError(
                "flexiforce.conductance_s_per_n", self.conductance_s_per_n, "> 0"
            )
        if not self.threshold_n >= 0:
            raise InvalidValueError("flexiforce.threshold_n", self.threshold_n, ">= 0")

    def resistance_ohm(self, force_n: float) -> float:
        """Sensor resistance in [ohm] under a normal force in [N] (``inf`` below threshold)."""
        excess = force_n - self.threshold_n
        if not excess > 0:
            return math.inf
        return 1.0 / (self.conductance_s_per_n * excess)
