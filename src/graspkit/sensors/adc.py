"""Analog-to-digital converter: volts -> integer counts."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from graspkit.errors import InvalidValueError

__all__ = ["Adc"]


@dataclass(frozen=True)
class Adc:
    """A unipolar ADC with input noise, quantization and saturation.

    Counts follow the Arduino convention of seed 000, eq. 19: ``V = counts * vref / 2**bits``.

    Attributes:
        bits: Resolution in bits.
        vref_v: Reference (full-scale) voltage in [V].
        noise_v: Standard deviation of the input-referred noise in [V].
    """

    bits: int = 10
    vref_v: float = 5.0
    noise_v: float = 0.0

    def __post_init__(self) -> None:
        if not 1 <= self.bits <= 24:
            raise InvalidValueError("adc.bits", self.bits, "an integer in [1, 24]")
        if not self.vref_v > 0:
            raise InvalidValueError("adc.vref_v", self.vref_v, "a positive voltage")
        if not self.noise_v >= 0:
            raise InvalidValueError("adc.noise_v", self.noise_v, "a non-negative voltage")

    @cached_property
    def levels(self) -> int:
        """Number of codes, ``2**bits``."""
        return int(2**self.bits)

    @cached_property
    def lsb_v(self) -> float:
        """Voltage of one count in [V]."""
        return self.vref_v / self.levels

    def counts(self, volts: float, rng: np.random.Generator | None = None) -> int:
        """Convert one voltage to counts; ``rng`` adds the input noise (None: noiseless)."""
        if rng is not None and self.noise_v > 0:
            volts = volts + self.noise_v * float(rng.standard_normal())
        if volts != volts:  # NaN passes through as saturation low, like a floating input
            return 0
        code = int(volts / self.lsb_v)
        return min(max(code, 0), self.levels - 1)

    def volts(self, counts: float) -> float:
        """Voltage of a count value in [V] (seed 000, eq. 19)."""
        return float(counts) * self.lsb_v
