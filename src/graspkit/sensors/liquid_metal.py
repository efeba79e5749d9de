"""Liquid-metal pressure gauges read through a constant-current source and an ADC (seed 004).

A gauge: ``R = R0 * (1 + k * p)`` with ``p = F / A`` (seed 004, sec. III: "an increase in
electrical resistance proportional to the applied pressure"), read by a constant current and an
amplifier into the ADC. The elastomer wears with use, so ``R0`` falls a little with every grasp
(seed 004, sec. VIII). The value is the pressure in [kPa] from the counts through the unit's
calibration taken when it was new (its as-built ``R0`` and the nominal coefficient ``k``), so
wear shows as a downward drift of the idle value, as the paper saw.

An infinite force saturates at the ADC's full scale (4095 counts; about 460 kPa, 7 N per gauge,
with the default values). A NaN force is a broken line: 0 counts (a floating analog input
reads as 0, like :class:`graspkit.sensors.adc.Adc`) and a NaN value.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field

import numpy as np

from graspkit.errors import InvalidValueError
from graspkit.sensors.adc import Adc

__all__ = ["ARDUINO_DUE_ADC", "LIQUID_METAL_GAUGE", "LiquidMetalGauges", "PressureSensorSpec"]

# seed 004, sec. III-IV: Arduino Due, 12 bits over 3.3 V; 1.5 mV input noise assumed
ARDUINO_DUE_ADC = Adc(bits=12, vref_v=3.3, noise_v=1.5e-3)


@dataclass(frozen=True)
class PressureSensorSpec:
    """A liquid-metal pressure gauge and its readout (seed 004, sec. III; values assumed).

    The readout: a constant current through the gauge and an amplifier,
    ``V = gain * current * R``, clipped to the ADC input range.

    Attributes:
        r0_ohm: Unloaded resistance of a new gauge in [ohm].
        coefficient_per_kpa: Relative resistance change per pressure in [1/kPa].
        area_m2: Sensing area of one gauge in [m^2] (contact force -> pressure).
        wear_per_grasp: Relative decrease of R0 per grasp performed (seed 004, sec. VIII).
        current_a: Excitation current in [A].
        gain: Voltage gain of the amplifier.
        adc: The converter.
        r0_spread: Relative standard deviation of R0 from gauge to gauge.
        coefficient_spread: Relative standard deviation of the coefficient from gauge to gauge.
    """

    r0_ohm: float = 2.0  # assumed: eGaIn serpentine, 200 um channel (seed 004, sec. III), ~7 cm
    coefficient_per_kpa: float = 0.005  # assumed: +50 % at 100 kPa, liquid-metal gauges of [41]
    area_m2: float = 16e-6  # assumed: a 4 mm x 4 mm gauge pad
    # assumed: -1.3 % of R0 over the 2585 grasps of two months, "slightly decreased idle
    # values ... due to general wear of the elastomer" (seed 004, sec. VIII)
    wear_per_grasp: float = 5e-6
    current_a: float = 10e-3  # assumed: 10 mA source (0.2 mW in the gauge)
    gain: float = 50.0  # assumed: puts the idle output at 1.0 V, a third of the ADC range
    adc: Adc = ARDUINO_DUE_ADC
    r0_spread: float = 0.05  # assumed: hand-made channels, 5 % part-to-part
    coefficient_spread: float = 0.05  # assumed: as R0

    def __post_init__(self) -> None:
        for name in ("r0_ohm", "coefficient_per_kpa", "area_m2", "current_a", "gain"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
                raise InvalidValueError(f"pressure.{name}", value, "a positive finite number")
        for name in ("wear_per_grasp", "r0_spread", "coefficient_spread"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and 0 <= value < 1):
                raise InvalidValueError(f"pressure.{name}", value, "a number in [0, 1)")
        idle_v = self.output_v(self.r0_ohm)
        if not idle_v < self.adc.vref_v:
            raise InvalidValueError(
                "pressure.gain",
                self.gain,
                f"an idle output {idle_v:.3g} V below {self.adc.vref_v} V",
            )

    def output_v(self, r_ohm: float) -> float:
        """Amplifier output in [V] for a gauge resistance in [ohm] (before the ADC clips)."""
        return self.gain * self.current_a * r_ohm

    def resistance_ohm(self, v_out_v: float) -> float:
        """Gauge resistance in [ohm] that gives ``v_out_v``."""
        return v_out_v / (self.gain * self.current_a)


LIQUID_METAL_GAUGE = PressureSensorSpec()
"""The default gauge and readout (seed 004, sec. III; values assumed, see the fields)."""


@dataclass(frozen=True, eq=False)
class LiquidMetalGauges:
    """A row of gauges on one skin, with its own drawn part-to-part spread.

    Build it with :meth:`build`; :meth:`worn` gives the same unit after some grasps. Channels
    ``<prefix>pressure_1`` ... in [kPa]; it reads one truth column per gauge, the normal contact
    force on the gauge in [N] (negative, pulling forces read as no contact).

    Attributes:
        name: Sensor name.
        prefix: Prefix of its channel names (e.g. ``"l."``).
        truth: Truth channel of each gauge's normal force.
        spec: The gauge and readout model.
        r0_ohm: The as-built unloaded resistance of each gauge [ohm].
        coefficient_per_kpa: The true coefficient of each gauge [1/kPa].
        grasps_done: Grasps the skin has performed (wear), >= 0.
        rate_hz: Sample rate in [Hz].
    """

    name: str
    prefix: str
    truth: tuple[str, ...]
    spec: PressureSensorSpec
    r0_ohm: np.ndarray
    coefficient_per_kpa: np.ndarray
    grasps_done: int = 0
    rate_hz: float = 30.0
    _worn: list[float] = field(init=False, repr=False)
    _k: list[float] = field(init=False, repr=False)
    _r0: list[float] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        n = len(self.truth)
        for name in ("r0_ohm", "coefficient_per_kpa"):
            array = np.array(getattr(self, name), dtype=np.float64)  # a private, read-only copy
            if array.shape != (n,) or not np.isfinite(array).all():
                raise InvalidValueError(
                    f"{self.name}.{name}", array.tolist(), f"{n} finite numbers"
                )
            array.setflags(write=False)
            object.__setattr__(self, name, array)
        if not (self.r0_ohm > 0).all():
            raise InvalidValueError(f"{self.name}.r0_ohm", self.r0_ohm.tolist(), "> 0")
        if not (self.coefficient_per_kpa >= 0).all():
            raise InvalidValueError(
                f"{self.name}.coefficient_per_kpa", self.coefficient_per_kpa.tolist(), ">= 0"
            )
        done = self.grasps_done
        if isinstance(done, bool) or not isinstance(done, int | np.integer) or done < 0:
            raise InvalidValueError("grasps_done", done, "a non-negative integer")
        if not (math.isfinite(self.rate_hz) and self.rate_hz > 0):
            raise InvalidValueError(f"{self.name}.rate_hz", self.rate_hz, "a positive rate in Hz")
        worn = self.r0_ohm * (1.0 - self.spec.wear_per_grasp) ** int(done)
        object.__setattr__(self, "_worn", worn.tolist())
        object.__setattr__(self, "_k", self.coefficient_per_kpa.tolist())
        object.__setattr__(self, "_r0", self.r0_ohm.tolist())

    @classmethod
    def build(
        cls,
        name: str,
        prefix: str,
        truth: tuple[str, ...],
        rng: np.random.Generator,
        spec: PressureSensorSpec = LIQUID_METAL_GAUGE,
        rate_hz: float = 30.0,
    ) -> LiquidMetalGauges:
        """Make one unit: draw every gauge's R0, then every gauge's coefficient."""
        n = len(truth)
        r0 = spec.r0_ohm * (1.0 + spec.r0_spread * rng.standard_normal(n))
        k = spec.coefficient_per_kpa * (1.0 + spec.coefficient_spread * rng.standard_normal(n))
        # a 5 % spread cannot make these non-positive short of a 20-sigma draw; clip regardless
        r0, k = np.maximum(r0, 1e-3 * spec.r0_ohm), np.maximum(k, 0.0)
        return cls(name, prefix, truth, spec, r0, k, 0, rate_hz)

    def worn(self, grasps_done: int) -> LiquidMetalGauges:
        """The same unit after ``grasps_done`` grasps."""
        return LiquidMetalGauges(
            self.name,
            self.prefix,
            self.truth,
            self.spec,
            self.r0_ohm,
            self.coefficient_per_kpa,
            grasps_done,
            self.rate_hz,
        )

    @property
    def channels(self) -> tuple[str, ...]:
        """``<prefix>pressure_1`` ... ``<prefix>pressure_<n>``."""
        return tuple(f"{self.prefix}pressure_{i}" for i in range(1, len(self.truth) + 1))

    @property
    def units(self) -> tuple[str, ...]:
        """Kilopascal."""
        return ("kPa",) * len(self.truth)

    @property
    def truth_columns(self) -> tuple[str, ...]:
        """One normal-force column per gauge."""
        return self.truth

    def reset(self, facts: Mapping[str, object]) -> None:
        """Stateless: nothing to reset."""

    def sample(self, truth: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        """ADC counts (int64) and pressures in [kPa] for the gauges' normal forces in [N].

        Five gauges are cheaper one by one in plain floats than as arrays; the arithmetic is
        the same IEEE operations either way."""
        spec, adc = self.spec, self.spec.adc
        forces = truth.tolist()
        live = [f == f for f in forces]  # NaN: a broken line
        noise = (
            (adc.noise_v * rng.standard_normal(sum(live))).tolist()
            if adc.noise_v > 0
            else [0.0] * sum(live)
        )
        lsb, top, ceiling = adc.lsb_v, adc.levels - 1, 2.0 * adc.vref_v
        gain = spec.gain * spec.current_a  # volts per ohm of the readout
        counts = np.zeros(len(forces), dtype=np.int64)
        values = np.full(len(forces), np.nan)
        n = 0
        for i, force in enumerate(forces):
            if not live[i]:
                continue
            pressure_kpa = (force if force > 0.0 else 0.0) / spec.area_m2 / 1e3
            r_ohm = self._worn[i] * (1.0 + self._k[i] * pressure_kpa)
            # an infinite force saturates; clip before the ADC so the conversion stays finite
            volts = min(gain * r_ohm, ceiling)
            if adc.noise_v > 0:
                volts = volts + noise[n]
            n += 1
            code = int(volts / lsb)
            code = 0 if code < 0 else top if code > top else code
            # mid-code voltage undoes the ADC's truncation; the calibration is the unit's new one
            r_read = float(code + 0.5) * lsb / gain
            counts[i] = code
            values[i] = (r_read / self._r0[i] - 1.0) / spec.coefficient_per_kpa
        return counts, values

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {
            "kind": "liquid-metal pressure gauges",
            "truth": list(self.truth),
            "rate_hz": self.rate_hz,
            "spec": asdict(self.spec),
            "r0_ohm": self.r0_ohm.tolist(),
            "coefficient_per_kpa": self.coefficient_per_kpa.tolist(),
            "grasps_done": int(self.grasps_done),
        }
