"""A force sensor as a transduction chain: force -> resistance -> voltage -> counts."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from graspkit.sensors.adc import Adc

__all__ = ["Circuit", "ForceSensorChain", "Transducer"]


class Transducer(Protocol):
    """Physical quantity -> sensor resistance."""

    def resistance_ohm(self, force_n: float) -> float:
        """Resistance in [ohm] for a force in [N]."""
        ...


class Circuit(Protocol):
    """Sensor resistance -> output voltage, and its inverse."""

    def output_v(self, r_sensor_ohm: float) -> float:
        """Output in [V] for a resistance in [ohm]."""
        ...

    def sensor_ohm(self, v_out_v: float) -> float:
        """Resistance in [ohm] for an output in [V]."""
        ...


@dataclass(frozen=True)
class ForceSensorChain:
    """Transducer, conditioning circuit and ADC in series.

    Attributes:
        transducer: Force -> resistance law.
        circuit: Resistance -> voltage.
        adc: Voltage -> counts.
    """

    transducer: Transducer
    circuit: Circuit
    adc: Adc

    def output_v(self, force_n: float) -> float:
        """Noiseless conditioned voltage in [V] for a force in [N]."""
        return self.circuit.output_v(self.transducer.resistance_ohm(force_n))

    def counts(self, force_n: float, rng: np.random.Generator | None = None) -> int:
        """ADC counts for a force in [N]; ``rng`` adds the ADC input noise."""
        if force_n != force_n:  # NaN truth (diverged physics) reads like a floating input
            return 0
        return self.adc.counts(self.output_v(force_n), rng)
