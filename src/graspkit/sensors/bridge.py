"""Strain-gauge load cell: a Wheatstone bridge and instrumentation amplifier (values assumed)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from graspkit.errors import InvalidValueError
from graspkit.sensors.adc import Adc
from graspkit.sensors.chain import ForceSensorChain
from graspkit.sensors.force import ForceSensorUnit, calibrated_force_sensor

__all__ = ["BridgeAmplifier", "StrainGauge", "load_cell"]


@dataclass(frozen=True)
class StrainGauge:
    """Active gauge of a load cell: ``R = R0 (1 + k F)``.

    Attributes:
        r0_ohm: Unloaded resistance in [ohm].
        k_per_n: Relative resistance change per newton (gauge factor times strain per N).
    """

    r0_ohm: float = 350.0
    k_per_n: float = 2e-4

    def resistance_ohm(self, force_n: float) -> float:
        """Gauge resistance in [ohm] under a force in [N] (compression positive)."""
        return self.r0_ohm * (1.0 + self.k_per_n * force_n)


@dataclass(frozen=True)
class BridgeAmplifier:
    """Quarter bridge with an instrumentation amplifier, offset to mid-scale.

    ``V = offset + gain * V_exc / 4 * (R - R0) / R0``, clipped to [0, rail]; inverse by the
    same line.

    Attributes:
        v_exc_v: Bridge excitation in [V].
        gain: Amplifier gain.
        r0_ohm: Bridge completion resistance in [ohm].
        offset_v: Output at zero load in [V].
        rail_v: Output swing in [V].
    """

    v_exc_v: float = 5.0
    gain: float = 200.0
    r0_ohm: float = 350.0
    offset_v: float = 0.5
    rail_v: float = 5.0

    def __post_init__(self) -> None:
        if not (self.v_exc_v > 0 and self.gain > 0 and self.r0_ohm > 0):
            raise InvalidValueError("bridge", self, "positive excitation, gain and resistance")

    def output_v(self, r_sensor_ohm: float) -> float:
        """Output in [V] for a gauge resistance in [ohm]."""
        if not math.isfinite(r_sensor_ohm):
            return self.rail_v
        v = (
            self.offset_v
            + self.gain * self.v_exc_v / 4 * (r_sensor_ohm - self.r0_ohm) / self.r0_ohm
        )
        return min(max(v, 0.0), self.rail_v)

    def sensor_ohm(self, v_out_v: float) -> float:
        """Gauge resistance in [ohm] for an output in [V]."""
        return self.r0_ohm * (1 + (v_out_v - self.offset_v) * 4 / (self.gain * self.v_exc_v))


def load_cell(
    name: str,
    truth: str,
    rng: np.random.Generator,
    rate_hz: float = 1000.0,
    capacity_n: float = 20.0,
    adc: Adc = Adc(bits=12, vref_v=5.0, noise_v=1e-3),  # noqa: B008 - frozen value object
) -> ForceSensorUnit:
    """A strain-gauge load cell behind an acquisition card, calibrated with a line (seed 000,
    eq. 17 form) on ten loads up to 90 % of ``capacity_n``.

    Seed 003 (sec. 2.2) names only "a force sensor" on the other finger; a strain-gauge cell of
    ``capacity_n`` full scale behind a 12-bit card is assumed. Gauge sensitivity is set so full
    scale uses the amplifier's swing above its offset.
    """
    amp = BridgeAmplifier()
    span_v = amp.rail_v - amp.offset_v
    k = span_v * 4 / (amp.gain * amp.v_exc_v) / capacity_n
    chain = ForceSensorChain(StrainGauge(amp.r0_ohm, k), amp, adc)
    loads = np.linspace(0.0, 0.9 * capacity_n, 10)
    return calibrated_force_sensor(name, truth, chain, loads, rng, "linear", rate_hz)
