"""Seed 004's sensing skin: on each finger a BNO055 IMU and five liquid-metal pressure gauges.

Each finger carries one skin (seed 004, sec. III): a 9-axis IMU read digitally over I2C, and
five gauges read through five analog lines by the Arduino Due (12-bit ADC, 3.3 V). Both skins
give the 28 channels of :data:`CHANNELS` at 30 Hz (seed 004, sec. IV); the sensor models are
:class:`graspkit.sensors.Imu` and :class:`graspkit.sensors.LiquidMetalGauges`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from graspkit.errors import InvalidValueError
from graspkit.learn.channels import CHANNELS, FINGERS
from graspkit.sensors.base import Sensor
from graspkit.sensors.imu import BNO055, Imu, ImuSpec
from graspkit.sensors.liquid_metal import LIQUID_METAL_GAUGE, LiquidMetalGauges, PressureSensorSpec
from graspkit.world.grippers.soft_sma import GAUGES_PER_FINGER

__all__ = ["SAMPLE_RATE_HZ", "Skin", "SkinUnit"]

SAMPLE_RATE_HZ = 30.0  # seed 004, sec. IV: 28 values sampled at 30 Hz


@dataclass(frozen=True)
class SkinUnit:
    """The skin of one finger: its IMU and its row of gauges, as built (before wear)."""

    imu: Imu
    gauges: LiquidMetalGauges


@dataclass(frozen=True, eq=False)
class Skin:
    """The skins of both fingers, one unit per finger with its own drawn parameters.

    Attributes:
        units: One :class:`SkinUnit` per finger of :data:`FINGERS`.
    """

    units: Mapping[str, SkinUnit]

    def __post_init__(self) -> None:
        if set(self.units) != set(FINGERS):
            raise InvalidValueError("skin.units", sorted(self.units), f"one unit per {FINGERS}")
        object.__setattr__(self, "units", MappingProxyType(dict(self.units)))
        if self.channels != CHANNELS:  # the canonical order stays finger-major
            raise InvalidValueError("skin channel order", self.channels, f"{CHANNELS}")

    @classmethod
    def build(
        cls,
        rng: np.random.Generator,
        imu: ImuSpec = BNO055,
        pressure: PressureSensorSpec = LIQUID_METAL_GAUGE,
        rate_hz: float = SAMPLE_RATE_HZ,
    ) -> Skin:
        """Make both skins, the left finger's parameters drawn first (IMU biases, then the
        gauges' resistances, then their coefficients).

        Args:
            rng: Source of the units' random parameters.
            imu: The IMU model of both units.
            pressure: The gauge and readout model of both units.
            rate_hz: Sample rate in [Hz].
        """
        units = {}
        for f in FINGERS:
            truth = (f"{f}_acc", f"{f}_gyro", f"{f}_mag")
            gauges = tuple(f"{f}_p{i}" for i in range(1, GAUGES_PER_FINGER + 1))
            units[f] = SkinUnit(
                Imu.build(f"{f}.imu", f"{f}.", truth, rng, imu, rate_hz),
                LiquidMetalGauges.build(f"{f}.pressure", f"{f}.", gauges, rng, pressure, rate_hz),
            )
        return cls(units)

    @property
    def channels(self) -> tuple[str, ...]:
        """The 28 channel names, :data:`CHANNELS`."""
        return tuple(c for s in self.sensors(0) for c in s.channels)

    def sensors(self, grasps_done: int) -> list[Sensor]:
        """The four sensors after ``grasps_done`` grasps of wear, in channel order."""
        out: list[Sensor] = []
        for f in FINGERS:
            out += [self.units[f].imu, self.units[f].gauges.worn(grasps_done)]
        return out

    def describe(self) -> dict[str, object]:
        """The units' drawn parameters, for comparing skins."""
        return {
            f: {"imu": self.units[f].imu.describe(), "gauges": self.units[f].gauges.describe()}
            for f in FINGERS
        }
