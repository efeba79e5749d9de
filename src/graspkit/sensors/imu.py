"""A digital 9-axis IMU (accelerometer, gyroscope, magnetometer) read over a bus.

Per axis: a constant bias drawn once per unit plus white noise, quantised to the register LSB
and saturated at the range; values are in SI units (``counts * lsb``). A NaN in the truth is a
failed read: zeroed registers (0 counts) and a NaN value, never mistaken for a measurement.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field

import numpy as np

from graspkit.errors import InvalidValueError

__all__ = ["BNO055", "IMU_STEMS", "Imu", "ImuAxisSpec", "ImuSpec"]

_G_MPS2 = 9.80665  # standard gravity, the g of the BNO055 datasheet ranges
_DPS = math.pi / 180.0  # one degree per second in [rad/s]
_UT = 1e-6  # one microtesla in [T]
_INT16_MAX = 32767  # BNO055 data registers are signed 16-bit (BNO055 datasheet)

IMU_STEMS = tuple(f"{kind}_{axis}" for kind in ("acc", "gyro", "mag") for axis in "xyz")
"""Channel stems of one IMU, in sample order."""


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
    """The three sensors of an IMU, each axis an :class:`ImuAxisSpec`.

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


@dataclass(frozen=True, eq=False)
class Imu:
    """One IMU unit with its own drawn biases; nine channels ``<prefix>acc_x`` ... ``mag_z``.

    Build it with :meth:`build`. It reads three truth vectors in its own frame: the specific
    force (gravity included, as an accelerometer reads it) [m/s^2], the angular velocity
    [rad/s] and the magnetic field [T].

    Attributes:
        name: Sensor name.
        prefix: Prefix of its channel names (e.g. ``"l."``).
        truth: Truth channels of the three vectors (accelerometer, gyroscope, magnetometer).
        spec: The IMU model.
        bias_si: The unit's constant offsets, shape (9,) [SI units].
        rate_hz: Sample rate in [Hz].
    """

    name: str
    prefix: str
    truth: tuple[str, str, str]
    spec: ImuSpec
    bias_si: np.ndarray
    rate_hz: float
    _lsb: np.ndarray = field(init=False, repr=False)
    _limit: np.ndarray = field(init=False, repr=False)
    _noise: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        bias = np.array(self.bias_si, dtype=np.float64)  # a private, read-only copy
        if bias.shape != (9,) or not np.isfinite(bias).all():
            raise InvalidValueError(f"{self.name}.bias_si", bias.tolist(), "9 finite numbers")
        bias.setflags(write=False)
        object.__setattr__(self, "bias_si", bias)
        if not (math.isfinite(self.rate_hz) and self.rate_hz > 0):
            raise InvalidValueError(f"{self.name}.rate_hz", self.rate_hz, "a positive rate in Hz")
        axes = self.spec.axes()
        object.__setattr__(self, "_lsb", np.array([a.lsb_si for a in axes]))
        object.__setattr__(self, "_limit", np.array([a.max_counts for a in axes], dtype=np.float64))
        object.__setattr__(self, "_noise", np.array([a.noise_std_si for a in axes]))

    @classmethod
    def build(
        cls,
        name: str,
        prefix: str,
        truth: tuple[str, str, str],
        rng: np.random.Generator,
        spec: ImuSpec = BNO055,
        rate_hz: float = 30.0,
    ) -> Imu:
        """Make one unit, drawing its nine biases from ``rng``."""
        bias = np.array([axis.bias_std_si for axis in spec.axes()]) * rng.standard_normal(9)
        return cls(name, prefix, truth, spec, bias, rate_hz)

    @property
    def channels(self) -> tuple[str, ...]:
        """``<prefix>acc_x`` ... ``<prefix>mag_z``."""
        return tuple(self.prefix + stem for stem in IMU_STEMS)

    @property
    def units(self) -> tuple[str, ...]:
        """SI unit of each axis."""
        return tuple(axis.unit for axis in self.spec.axes())

    @property
    def truth_columns(self) -> tuple[str, ...]:
        """The x, y, z columns of the three truth vectors."""
        return tuple(f"{vector}_{axis}" for vector in self.truth for axis in "xyz")

    def reset(self, facts: Mapping[str, object]) -> None:
        """Stateless: nothing to reset."""

    def sample(self, truth: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        """Register counts (int64) and values in [m/s^2], [rad/s], [T], each shape (9,)."""
        lsb, limit = self._lsb, self._limit
        noise = self._noise * rng.standard_normal(9)
        broken = np.isnan(truth)
        if broken.any():
            reading = np.where(broken, 0.0, truth) + self.bias_si + noise
        else:
            reading = truth + self.bias_si + noise
        code = np.rint(reading / lsb)
        np.minimum(code, limit, out=code)
        np.maximum(code, -limit, out=code)
        counts = code.astype(np.int64)
        if broken.any():
            counts[broken] = 0
            return counts, np.where(broken, np.nan, counts * lsb)
        return counts, counts * lsb

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {
            "kind": "imu",
            "truth": list(self.truth),
            "rate_hz": self.rate_hz,
            "spec": asdict(self.spec),
            "bias_si": self.bias_si.tolist(),
        }
