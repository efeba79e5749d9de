"""Seed 004's sensing skin: a BNO055 IMU and five liquid-metal pressure gauges per finger.

Each finger carries one skin (seed 004, sec. III): a 9-axis IMU (BNO055; accelerometer,
gyroscope, magnetometer), read digitally over I2C, and five liquid-metal pressure gauges whose
resistance rises in proportion to the contact pressure, read through five analog lines by the
Arduino Due (12-bit ADC, 3.3 V). Both skins give the 28 channels of ``graspkit.learn.CHANNELS``
at 30 Hz (seed 004, sec. IV).

The model is driven by simulated truth:

* IMU: per axis, a constant bias drawn once per unit plus white noise, quantised to the
  register LSB and saturated at the range; values are in SI units (``counts * lsb``).
* Pressure gauges: ``R = R0 * (1 + k * p)`` with ``p = F / A`` (seed 004, sec. III: "an increase
  in electrical resistance proportional to the applied pressure"), read by a constant-current
  source and an amplifier into the ADC. The elastomer wears with use, so ``R0`` falls a little
  with every grasp (seed 004, sec. VIII). The value is the pressure in [kPa] from the counts
  through the unit's calibration taken when it was new (its as-built ``R0`` and the nominal
  coefficient ``k``), so wear shows as a downward drift of the idle value, as the paper saw.

Out-of-range truth (infinities included) saturates: an IMU axis at its range, a gauge at the
ADC's full scale (4095 counts; about 460 kPa, 7 N per gauge, with the default values), where the
value stays pinned. A NaN in the truth is a broken reading: that channel gives 0 counts (a failed
I2C read returns zeroed registers; a floating analog input reads as 0, like
:class:`graspkit.sensors.adc.Adc`) and a NaN value, so it is never mistaken for a measurement.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from types import MappingProxyType

import numpy as np
import numpy.typing as npt

from graspkit.errors import InvalidValueError
from graspkit.learn.channels import CHANNELS, FINGERS, SENSOR_GROUPS
from graspkit.sensors.adc import Adc

__all__ = [
    "ARDUINO_DUE_ADC",
    "BNO055",
    "GAUGES_PER_FINGER",
    "LIQUID_METAL_GAUGE",
    "SAMPLE_RATE_HZ",
    "ImuAxisSpec",
    "ImuSpec",
    "PressureSensorSpec",
    "Skin",
    "SkinUnit",
    "truth_keys",
]

SAMPLE_RATE_HZ = 30.0  # seed 004, sec. IV: 28 values sampled at 30 Hz
GAUGES_PER_FINGER = 5  # seed 004, sec. III: five liquid-metal pressure gauges
_G_MPS2 = 9.80665  # standard gravity, the g of the BNO055 datasheet ranges
_DPS = math.pi / 180.0  # one degree per second in [rad/s]
_UT = 1e-6  # one microtesla in [T]
_INT16_MAX = 32767  # BNO055 data registers are signed 16-bit (BNO055 datasheet)


@dataclass(frozen=True)
class ImuAxisSpec:
    """One digital IMU axis: bias, noise, LSB quantisation and saturation.

    Attributes:
        range_si: Full-scale magnitude; readings saturate at ``+-range_si`` [SI unit].
        lsb_si: Value of one register count [SI unit].
        noise_std_si: Standard deviation of the white noise of one sample [SI unit].
        bias_std_si: Standard deviation of the constant offset drawn once per unit [SI unit].
        unit: Name of the SI unit, for the metadata.
    """

    range_si: float
    lsb_si: float
    noise_std_si: float
    bias_std_si: float
    unit: str

    def __post_init__(self) -> None:
        for name in ("range_si", "lsb_si"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise InvalidValueError(f"imu_axis.{name}", value, "a positive finite number")
        for name in ("noise_std_si", "bias_std_si"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise InvalidValueError(f"imu_axis.{name}", value, "a non-negative finite number")
        if self.lsb_si > self.range_si:
            raise InvalidValueError("imu_axis.lsb_si", self.lsb_si, f"<= range_si={self.range_si}")

    @property
    def max_counts(self) -> int:
        """Largest count magnitude, the range or the int16 register, whichever is smaller."""
        # the tolerance keeps an exact multiple (4 g / 1 mg) from flooring one count short
        return min(math.floor(self.range_si / self.lsb_si * (1 + 1e-12)), _INT16_MAX)


@dataclass(frozen=True)
class ImuSpec:
    """The three sensors of the BNO055, each axis an :class:`ImuAxisSpec`.

    Attributes:
        accelerometer: Each accelerometer axis, in [m/s^2].
        gyroscope: Each gyroscope axis, in [rad/s].
        magnetometer_xy: The magnetometer x and y axes, in [T].
        magnetometer_z: The magnetometer z axis, in [T] (larger range than x, y).
    """

    accelerometer: ImuAxisSpec
    gyroscope: ImuAxisSpec
    magnetometer_xy: ImuAxisSpec
    magnetometer_z: ImuAxisSpec

    def axes(self) -> tuple[ImuAxisSpec, ...]:
        """The nine axes in channel order acc x..z, gyro x..z, mag x..z."""
        acc, gyro = self.accelerometer, self.gyroscope
        mag_xy, mag_z = self.magnetometer_xy, self.magnetometer_z
        return (acc, acc, acc, gyro, gyro, gyro, mag_xy, mag_xy, mag_z)


BNO055 = ImuSpec(
    accelerometer=ImuAxisSpec(
        range_si=4.0 * _G_MPS2,  # BNO055 datasheet: +-4 g default range
        lsb_si=1e-3 * _G_MPS2,  # BNO055 datasheet: 1 mg per LSB
        # BNO055 datasheet: noise density 150 ug/sqrt(Hz), over the default
        # 62.5 Hz bandwidth: 150e-6 * sqrt(62.5) = 1.2 mg rms.
        noise_std_si=1.2e-3 * _G_MPS2,
        bias_std_si=80e-3 * _G_MPS2,  # BNO055 datasheet: zero-g offset typ. +-80 mg, as 1 sigma
        unit="m/s^2",
    ),
    gyroscope=ImuAxisSpec(
        range_si=2000.0 * _DPS,  # BNO055 datasheet: +-2000 dps default range
        lsb_si=_DPS / 16.0,  # BNO055 datasheet: 16 LSB per dps
        # BNO055 datasheet: noise density 0.014 dps/sqrt(Hz), over the default
        # 32 Hz bandwidth: 0.014 * sqrt(32) = 0.08 dps rms.
        noise_std_si=0.08 * _DPS,
        bias_std_si=1.0 * _DPS,  # BNO055 datasheet: zero-rate offset typ. +-1 dps, as 1 sigma
        unit="rad/s",
    ),
    magnetometer_xy=ImuAxisSpec(
        range_si=1300.0 * _UT,  # BNO055 datasheet: +-1300 uT (x, y)
        lsb_si=_UT / 16.0,  # BNO055 datasheet: 16 LSB per uT
        noise_std_si=0.6 * _UT,  # assumed: BMM150-class rms noise, regular preset
        # assumed: uncalibrated hard-iron offset of the assembled skin (SMA coils, wiring)
        bias_std_si=10.0 * _UT,
        unit="T",
    ),
    magnetometer_z=ImuAxisSpec(
        range_si=2500.0 * _UT,  # BNO055 datasheet: +-2500 uT (z)
        lsb_si=_UT / 16.0,  # BNO055 datasheet: 16 LSB per uT
        noise_std_si=0.6 * _UT,  # assumed: as x, y
        bias_std_si=10.0 * _UT,  # assumed: as x, y
        unit="T",
    ),
)
"""The BNO055 in its power-on configuration (seed 004, sec. III names the chip)."""


# seed 004, sec. III-IV: Arduino Due, 12 bits over 3.3 V; 1.5 mV input noise assumed
ARDUINO_DUE_ADC = Adc(bits=12, vref_v=3.3, noise_v=1.5e-3)


@dataclass(frozen=True)
class PressureSensorSpec:
    """A liquid-metal pressure gauge and its readout (seed 004, sec. III; values assumed).

    The gauge: ``R = R0 * (1 + k * p)``, ``p = F / A`` (seed 004, sec. III: resistance rises in
    proportion to the applied pressure). The readout: a constant current through the gauge and
    an amplifier, ``V = gain * current * R``, clipped to the ADC input range.

    Attributes:
        r0_ohm: Unloaded resistance of a new gauge in [ohm].
        coefficient_per_kpa: Relative resistance change per pressure in [1/kPa].
        area_m2: Sensing area of one gauge in [m^2] (contact force -> pressure).
        wear_per_grasp: Relative decrease of R0 per grasp performed (seed 004, sec. VIII).
        current_a: Excitation current in [A].
        gain: Voltage gain of the amplifier.
        adc: The Arduino Due's converter.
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


def truth_keys(finger: str) -> tuple[str, str, str, str]:
    """The truth one finger's skin reads: ``"<finger>.acc"``, ``.gyro``, ``.mag``,
    ``.pressure_forces``."""
    if finger not in FINGERS:
        raise InvalidValueError("finger", finger, f"one of {FINGERS}")
    return (f"{finger}.acc", f"{finger}.gyro", f"{finger}.mag", f"{finger}.pressure_forces")


@dataclass(frozen=True, eq=False)
class SkinUnit:
    """The skin of one finger, with its own drawn IMU biases and gauge spread.

    Build it with :meth:`build`. Channels, in order: acc x..z [m/s^2], gyro x..z [rad/s],
    mag x..z [T], pressure 1..5 [kPa] (the stems of ``graspkit.learn.SENSOR_GROUPS``).

    Attributes:
        imu: The IMU model.
        pressure: The gauge and readout model.
        imu_bias_si: The unit's constant IMU offsets, shape (9,) [SI units].
        gauge_r0_ohm: The as-built unloaded resistance of each gauge, shape (5,) [ohm].
        gauge_coefficient_per_kpa: The true coefficient of each gauge, shape (5,) [1/kPa].
    """

    imu: ImuSpec
    pressure: PressureSensorSpec
    imu_bias_si: np.ndarray
    gauge_r0_ohm: np.ndarray
    gauge_coefficient_per_kpa: np.ndarray

    def __post_init__(self) -> None:
        for name, size in (
            ("imu_bias_si", 9),
            ("gauge_r0_ohm", GAUGES_PER_FINGER),
            ("gauge_coefficient_per_kpa", GAUGES_PER_FINGER),
        ):
            array = np.array(getattr(self, name), dtype=np.float64)  # a private, read-only copy
            if array.shape != (size,) or not np.isfinite(array).all():
                raise InvalidValueError(
                    f"skin_unit.{name}", array.tolist(), f"{size} finite numbers"
                )
            array.setflags(write=False)
            object.__setattr__(self, name, array)
        if not (self.gauge_r0_ohm > 0).all():
            raise InvalidValueError("skin_unit.gauge_r0_ohm", self.gauge_r0_ohm.tolist(), "> 0")
        if not (self.gauge_coefficient_per_kpa >= 0).all():
            raise InvalidValueError(
                "skin_unit.gauge_coefficient_per_kpa",
                self.gauge_coefficient_per_kpa.tolist(),
                ">= 0",
            )

    @classmethod
    def build(
        cls,
        rng: np.random.Generator,
        imu: ImuSpec = BNO055,
        pressure: PressureSensorSpec = LIQUID_METAL_GAUGE,
    ) -> SkinUnit:
        """Make one unit: draw its IMU biases and the part-to-part spread of its gauges.

        Args:
            rng: Source of the unit's random parameters.
            imu: The IMU model.
            pressure: The gauge and readout model.
        """
        bias = np.array([axis.bias_std_si for axis in imu.axes()]) * rng.standard_normal(9)
        n = GAUGES_PER_FINGER
        r0 = pressure.r0_ohm * (1.0 + pressure.r0_spread * rng.standard_normal(n))
        k = pressure.coefficient_per_kpa * (
            1.0 + pressure.coefficient_spread * rng.standard_normal(n)
        )
        # a 5 % spread cannot make these non-positive short of a 20-sigma draw; clip regardless
        return cls(imu, pressure, bias, np.maximum(r0, 1e-3 * pressure.r0_ohm), np.maximum(k, 0.0))

    @property
    def channels(self) -> tuple[str, ...]:
        """Channel stems of one finger, in the order of :meth:`sample`."""
        return tuple(stem for stems in SENSOR_GROUPS.values() for stem in stems)

    def sample(
        self,
        acc_mps2: npt.ArrayLike,
        gyro_rad_s: npt.ArrayLike,
        mag_t: npt.ArrayLike,
        gauge_forces_n: npt.ArrayLike,
        grasps_done: int,
        rng: np.random.Generator,
    ) -> tuple[np.ndarray, np.ndarray]:
        """One 14-channel reading of the skin.

        Args:
            acc_mps2: Specific force at the IMU in its frame (gravity included, as an
                accelerometer reads it), shape (3,) [m/s^2].
            gyro_rad_s: Angular velocity of the IMU in its frame, shape (3,) [rad/s].
            mag_t: Magnetic field in the IMU frame, shape (3,) [T].
            gauge_forces_n: Normal contact force on each gauge, shape (5,) [N]; negative
                (pulling) forces read as no contact.
            grasps_done: Grasps the skin has performed so far (wear), >= 0.
            rng: Source of the sample noise.

        Returns:
            ``(counts, values)``, each shape (14,): int64 register / ADC counts, and values in
            [m/s^2], [rad/s], [T] and [kPa]. A NaN truth gives 0 counts and a NaN value.
        """
        imu_truth = np.concatenate(
            [
                _vector(acc_mps2, 3, "acc_mps2"),
                _vector(gyro_rad_s, 3, "gyro_rad_s"),
                _vector(mag_t, 3, "mag_t"),
            ]
        )
        forces = _vector(gauge_forces_n, GAUGES_PER_FINGER, "gauge_forces_n")
        if isinstance(grasps_done, bool) or not isinstance(grasps_done, int | np.integer):
            raise InvalidValueError("grasps_done", grasps_done, "a non-negative integer")
        if grasps_done < 0:
            raise InvalidValueError("grasps_done", grasps_done, "a non-negative integer")
        imu_counts, imu_values = self._imu(imu_truth, rng)
        p_counts, p_values = self._pressure(forces, int(grasps_done), rng)
        return np.concatenate([imu_counts, p_counts]), np.concatenate([imu_values, p_values])

    def _imu(self, truth: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        axes = self.imu.axes()
        lsb = np.array([a.lsb_si for a in axes])
        limit = np.array([a.max_counts for a in axes])
        noise = np.array([a.noise_std_si for a in axes]) * rng.standard_normal(9)
        broken = np.isnan(truth)
        reading = np.where(broken, 0.0, truth) + self.imu_bias_si + noise
        counts = np.clip(np.rint(reading / lsb), -limit, limit).astype(np.int64)
        counts[broken] = 0
        values = np.where(broken, np.nan, counts * lsb)
        return counts, values

    def _pressure(
        self, forces_n: np.ndarray, grasps_done: int, rng: np.random.Generator
    ) -> tuple[np.ndarray, np.ndarray]:
        spec, adc = self.pressure, self.pressure.adc
        worn_r0 = self.gauge_r0_ohm * (1.0 - spec.wear_per_grasp) ** grasps_done
        counts = np.zeros(GAUGES_PER_FINGER, dtype=np.int64)
        values = np.full(GAUGES_PER_FINGER, np.nan)
        for i, force in enumerate(forces_n):
            if math.isnan(force):
                continue  # broken reading: 0 counts, NaN value
            pressure_kpa = max(float(force), 0.0) / spec.area_m2 / 1e3
            r_ohm = worn_r0[i] * (1.0 + self.gauge_coefficient_per_kpa[i] * pressure_kpa)
            # an infinite force saturates; clip before the ADC so its int() stays finite
            counts[i] = adc.counts(min(spec.output_v(r_ohm), 2.0 * adc.vref_v), rng)
            # mid-code voltage undoes the ADC's truncation; the calibration is the unit's new one
            r_read = spec.resistance_ohm(adc.volts(counts[i] + 0.5))
            values[i] = (r_read / self.gauge_r0_ohm[i] - 1.0) / spec.coefficient_per_kpa
        return counts, values

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {
            "imu": asdict(self.imu),
            "pressure": asdict(self.pressure),
            "imu_bias_si": self.imu_bias_si.tolist(),
            "gauge_r0_ohm": self.gauge_r0_ohm.tolist(),
            "gauge_coefficient_per_kpa": self.gauge_coefficient_per_kpa.tolist(),
        }


@dataclass(frozen=True, eq=False)
class Skin:
    """The skins of both fingers; readings come in the order of ``graspkit.learn.CHANNELS``.

    Attributes:
        units: One :class:`SkinUnit` per finger of ``graspkit.learn.FINGERS``.
    """

    units: Mapping[str, SkinUnit]

    def __post_init__(self) -> None:
        if set(self.units) != set(FINGERS):
            raise InvalidValueError("skin.units", sorted(self.units), f"one unit per {FINGERS}")
        object.__setattr__(self, "units", MappingProxyType(dict(self.units)))
        order = tuple(f"{f}.{stem}" for f in FINGERS for stem in self.units[f].channels)
        if order != CHANNELS:  # the canonical order must stay finger-major, as built here
            raise InvalidValueError("skin channel order", order, f"{CHANNELS}")

    @classmethod
    def build(
        cls,
        rng: np.random.Generator,
        imu: ImuSpec = BNO055,
        pressure: PressureSensorSpec = LIQUID_METAL_GAUGE,
    ) -> Skin:
        """Make both skins, the left finger's parameters drawn first.

        Args:
            rng: Source of the units' random parameters.
            imu: The IMU model of both units.
            pressure: The gauge and readout model of both units.
        """
        return cls({finger: SkinUnit.build(rng, imu, pressure) for finger in FINGERS})

    @property
    def channels(self) -> tuple[str, ...]:
        """The 28 channel names, ``graspkit.learn.CHANNELS``."""
        return CHANNELS

    @property
    def rate_hz(self) -> float:
        """Sample rate in [Hz] (seed 004, sec. IV)."""
        return SAMPLE_RATE_HZ

    @property
    def truth_columns(self) -> tuple[str, ...]:
        """The truth keys :meth:`sample` reads, finger by finger."""
        return tuple(key for finger in FINGERS for key in truth_keys(finger))

    def sample(
        self, truth: Mapping[str, npt.ArrayLike], grasps_done: int, rng: np.random.Generator
    ) -> tuple[np.ndarray, np.ndarray]:
        """One 28-channel reading of both skins.

        Args:
            truth: ``"<finger>.acc"`` (3,) [m/s^2], ``"<finger>.gyro"`` (3,) [rad/s],
                ``"<finger>.mag"`` (3,) [T] and ``"<finger>.pressure_forces"`` (5,) [N], each in
                that finger's IMU frame (see :meth:`SkinUnit.sample`).
            grasps_done: Grasps performed so far (wear), >= 0.
            rng: Source of the sample noise.

        Returns:
            ``(counts, values)``, each shape (28,), in the order of :attr:`channels`.

        Raises:
            InvalidValueError: A truth key is missing or an array has the wrong shape.
        """
        missing = [key for key in self.truth_columns if key not in truth]
        if missing:
            raise InvalidValueError("truth", sorted(truth), f"the keys {list(self.truth_columns)}")
        counts, values = [], []
        for finger in FINGERS:
            acc, gyro, mag, forces = (truth[key] for key in truth_keys(finger))
            c, v = self.units[finger].sample(acc, gyro, mag, forces, grasps_done, rng)
            counts.append(c)
            values.append(v)
        return np.concatenate(counts), np.concatenate(values)

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {
            "kind": "soft-gripper sensor skin (seed 004, sec. III)",
            "rate_hz": SAMPLE_RATE_HZ,
            "channels": list(CHANNELS),
            "truth": list(self.truth_columns),
            "units": {finger: self.units[finger].describe() for finger in FINGERS},
        }


def _vector(values: npt.ArrayLike, size: int, name: str) -> np.ndarray:
    array = np.asarray(values, dtype=np.float64)
    if array.shape != (size,):
        raise InvalidValueError(name, array.shape, f"shape ({size},)")
    return array
