"""Sensors as mounted on a rig: a chain bound to truth channels, sampled at a rate."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from graspkit.errors import InvalidValueError
from graspkit.sensors.calibration import Calibration, calibrate
from graspkit.sensors.chain import ForceSensorChain
from graspkit.sensors.presets import SEED001_TABLE2_GRAMS, fsr_seed001
from graspkit.sensors.transducers import GRAM_FORCE_N

__all__ = ["DisplacementGauge", "ForceSensorUnit", "Sensor", "calibrated_fsr"]


class Sensor(Protocol):
    """A sampled sensor: truth channels in, integer counts and a calibrated value out.

    The runner calls ``reset`` once per episode with physical facts of the scene (e.g. the
    pad-object friction a slip sensor's contact model needs), then ``sample`` at ``rate_hz``
    with the current values of ``truth_columns``.
    """

    @property
    def name(self) -> str:
        """Channel name in readings and traces."""
        ...

    @property
    def truth_columns(self) -> tuple[str, ...]:
        """Names of the truth columns it reads, in the order ``sample`` receives them."""
        ...

    @property
    def rate_hz(self) -> float:
        """Sample rate in [Hz]."""
        ...

    @property
    def unit(self) -> str:
        """Unit of the calibrated value."""
        ...

    def reset(self, facts: Mapping[str, object]) -> None:
        """Start an episode (clear internal state, take scene facts)."""
        ...

    def sample(self, truth: np.ndarray, rng: np.random.Generator) -> tuple[int, float]:
        """Counts and calibrated value for the current truth values."""
        ...

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        ...


@dataclass(frozen=True)
class ForceSensorUnit:
    """A force sensor on a pad: transduction chain plus the calibration fitted for it.

    Attributes:
        name: Channel name, e.g. ``"fsr_l"``.
        truth: Truth channel of the pad normal force, e.g. ``"pad_l_force_n"``.
        chain: Force -> counts.
        calibration: Counts -> force.
        rate_hz: Sample rate in [Hz].
    """

    name: str
    truth: str
    chain: ForceSensorChain
    calibration: Calibration
    rate_hz: float = 100.0  # assumed: Arduino-class ADC polling
    unit: str = "N"
    _force_of_counts: list[float | None] = dataclasses.field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if not self.rate_hz > 0:
            raise InvalidValueError(f"{self.name}.rate_hz", self.rate_hz, "a positive rate in Hz")
        # Counts are integers, so the calibration is exactly a lookup table (as firmware has),
        # filled on first use of each code.
        object.__setattr__(self, "_force_of_counts", [None] * self.chain.adc.levels)

    @property
    def truth_columns(self) -> tuple[str, ...]:
        """The one truth column it reads."""
        return (self.truth,)

    def reset(self, facts: Mapping[str, object]) -> None:
        """Stateless: nothing to reset."""

    def sample(self, truth: np.ndarray, rng: np.random.Generator) -> tuple[int, float]:
        """Counts and calibrated force in [N] for a true pad force ``truth[0]`` in [N]."""
        counts = self.chain.counts(float(truth[0]), rng)
        force = self._force_of_counts[counts]
        if force is None:
            force = self._force_of_counts[counts] = self.calibration.force_n(counts)
        return counts, force

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {
            "kind": "force",
            "truth": self.truth,
            "rate_hz": self.rate_hz,
            "chain": _describe_chain(self.chain),
            "calibration": self.calibration.to_dict(),
        }


@dataclass(frozen=True)
class DisplacementGauge:
    """A lab reference gauge (camera on a mark, as seed 003 read slip off a line on the cup):
    object height in the gripper frame, quantized to its resolution. Not a gripper sensor;
    only measurement procedures such as the minimum-force search read it.

    Attributes:
        name: Channel name.
        truth: Truth channel (object height in the palm frame).
        resolution_m: Quantization step in [m].
        rate_hz: Sample rate in [Hz].
    """

    name: str = "slip_gauge"
    truth: str = "object_in_palm_z"
    resolution_m: float = 1e-4  # assumed: 0.1 mm
    rate_hz: float = 100.0
    unit: str = "m"

    @property
    def truth_columns(self) -> tuple[str, ...]:
        """The one truth column it reads."""
        return (self.truth,)

    def reset(self, facts: Mapping[str, object]) -> None:
        """Stateless: nothing to reset."""

    def sample(self, truth: np.ndarray, rng: np.random.Generator) -> tuple[int, float]:
        """Counts of ``resolution_m`` and the height in [m]."""
        counts = round(float(truth[0]) / self.resolution_m)
        return counts, counts * self.resolution_m

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {
            "kind": "reference gauge",
            "truth": self.truth,
            "rate_hz": self.rate_hz,
            "resolution_m": self.resolution_m,
        }


def calibrated_fsr(
    name: str,
    truth: str,
    rng: np.random.Generator,
    unit_variation: float = 0.05,
    rate_hz: float = 100.0,
) -> ForceSensorUnit:
    """A seed 001 FSR with its own part-to-part spread, calibrated on Table 2's loads.

    Args:
        name: Channel name.
        truth: Truth channel it reads.
        rng: Draws the unit's deviation and the calibration readings.
        unit_variation: Log-normal spread of ``a`` between units (assumed 5 %).
        rate_hz: Sample rate in [Hz].
    """
    chain = fsr_seed001(a_scale=float(np.exp(unit_variation * rng.standard_normal())))
    loads = SEED001_TABLE2_GRAMS * GRAM_FORCE_N
    return ForceSensorUnit(name, truth, chain, calibrate(chain, loads, rng), rate_hz)


def _describe_chain(chain: ForceSensorChain) -> dict[str, object]:
    return {
        "transducer": {"type": type(chain.transducer).__name__, **vars(chain.transducer)},
        "circuit": {"type": type(chain.circuit).__name__, **vars(chain.circuit)},
        "adc": {"bits": chain.adc.bits, "vref_v": chain.adc.vref_v, "noise_v": chain.adc.noise_v},
    }
