"""The soft gripper's sensor skin (seed 004, sec. III): channels, IMU, pressure gauges, wear."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from graspkit.errors import InvalidValueError
from graspkit.learn import CHANNELS
from graspkit.sensors import (
    BNO055,
    LIQUID_METAL_GAUGE,
    Imu,
    ImuAxisSpec,
    LiquidMetalGauges,
    PressureSensorSpec,
)
from graspkit.soft.skin import Skin, SkinUnit

G = 9.81
STILL = [0.0, 0.0, G, 0.0, 0.0, 0.0, 0.0, -50e-6, 0.0]  # acc, gyro, mag
ACC_Z, GYRO_X, MAG_Z = 2, 3, 8


def _unit(rng: np.random.Generator) -> SkinUnit:
    return Skin.build(rng).units["l"]


def _read(unit: SkinUnit, forces: list[float], grasps: int, rng: np.random.Generator, n: int):
    """Mean IMU values and mean gauge values of n still samples."""
    gauges = unit.gauges.worn(grasps)
    imu = np.mean([unit.imu.sample(np.array(STILL), rng)[1] for _ in range(n)], axis=0)
    pressure = np.mean([gauges.sample(np.array(forces), rng)[1] for _ in range(n)], axis=0)
    return imu, pressure


def test_channel_order_is_learn_channels() -> None:
    """The 28 channels follow graspkit.learn.CHANNELS, each truth landing in its own channels."""
    skin = Skin.build(np.random.default_rng(0))
    assert skin.channels == CHANNELS
    sensors = skin.sensors(0)
    assert [s.name for s in sensors] == ["l.imu", "l.pressure", "r.imu", "r.pressure"]
    assert sensors[0].truth_columns[:3] == ("l_acc_x", "l_acc_y", "l_acc_z")
    assert sensors[3].truth_columns == tuple(f"r_p{i}" for i in range(1, 6))
    rng = np.random.default_rng(1)
    gyro = np.array(STILL)
    gyro[3] = 10.0
    values = np.concatenate(
        [
            sensors[0].sample(gyro, rng)[1],
            sensors[1].sample(np.zeros(5), rng)[1],
            sensors[2].sample(np.array([*STILL[:8], 500e-6]), rng)[1],
            sensors[3].sample(np.array([0.0, 0.0, 3.0, 0.0, 0.0]), rng)[1],
        ]
    )
    big = {CHANNELS[i] for i in np.flatnonzero(np.abs(values) > 5.0)}
    assert big == {"l.acc_z", "l.gyro_x", "r.acc_z", "r.pressure_3"}
    assert abs(values[CHANNELS.index("r.mag_z")] - 500e-6) < 100e-6


def test_units_are_drawn_in_the_campaigns_order() -> None:
    """Left finger first: IMU biases, then the gauges' R0, then their coefficients."""
    rng, again = np.random.default_rng(2), np.random.default_rng(2)
    skin = Skin.build(rng)
    bias = np.array([a.bias_std_si for a in BNO055.axes()]) * again.standard_normal(9)
    r0 = LIQUID_METAL_GAUGE.r0_ohm * (1 + LIQUID_METAL_GAUGE.r0_spread * again.standard_normal(5))
    np.testing.assert_array_equal(skin.units["l"].imu.bias_si, bias)
    np.testing.assert_array_equal(skin.units["l"].gauges.r0_ohm, r0)


def test_static_finger_reads_gravity_within_bias_and_noise() -> None:
    """A still finger reads g on the up axis: each unit within its bias, the mean of units at g."""
    rng = np.random.default_rng(1)
    acc = BNO055.accelerometer
    readings = []
    for _ in range(200):
        imu = _unit(rng).imu
        _, values = imu.sample(np.array(STILL), rng)
        spread = 5 * math.hypot(acc.bias_std_si, acc.noise_std_si) + acc.lsb_si
        assert abs(values[ACC_Z] - G) < spread
        assert abs(values[ACC_Z] - G - imu.bias_si[ACC_Z]) < 5 * acc.noise_std_si + acc.lsb_si
        readings.append(values[ACC_Z])
    assert abs(np.mean(readings) - G) < 4 * acc.bias_std_si / math.sqrt(200)


def test_pressure_rises_with_force_and_is_zero_unloaded() -> None:
    rng = np.random.default_rng(2)
    unit = _unit(rng)
    forces = [0.0, 0.1, 0.5, 1.0, 2.0]
    means = [_read(unit, [f] * 5, 0, rng, 20)[1] for f in forces]
    assert np.all(np.abs(means[0]) < 0.5)  # kPa, unloaded
    assert np.all(np.diff(np.array(means), axis=0) > 0)
    nominal_kpa = 2.0 / LIQUID_METAL_GAUGE.area_m2 / 1e3
    assert np.all(np.abs(means[-1] / nominal_kpa - 1.0) < 0.25)  # part-to-part spread of k


def test_wear_drifts_the_idle_value_down() -> None:
    """Seed 004, sec. VIII: idle values decreased over two months of use."""
    rng = np.random.default_rng(3)
    unit = _unit(rng)
    idle = [_read(unit, [0.0] * 5, grasps, rng, 30)[1].mean() for grasps in (0, 2585, 20000)]
    assert idle[0] > idle[1] > idle[2]
    spec = LIQUID_METAL_GAUGE
    expected = -(1 - (1 - spec.wear_per_grasp) ** 20000) / spec.coefficient_per_kpa
    assert abs(idle[2] - idle[0] - expected) < 0.5
    imu_new, imu_worn = (_read(unit, [0.0] * 5, g, rng, 30)[0] for g in (0, 20000))
    assert np.allclose(imu_new, imu_worn, atol=0.05)  # the epoxy-packaged IMU does not wear


def test_quantisation_to_the_lsb() -> None:
    """IMU values are whole register LSBs; pressure values move in whole ADC counts."""
    rng = np.random.default_rng(4)
    unit = _unit(rng)
    counts, values = unit.imu.sample(
        np.array([0.1, 0.2, 9.7, 0.01, 0.02, 0.03, 1e-5, 2e-5, 3e-5]), rng
    )
    assert counts.dtype == np.int64
    lsb = np.array([axis.lsb_si for axis in BNO055.axes()])
    np.testing.assert_allclose(values, counts * lsb, rtol=0, atol=1e-15)
    idle = np.unique([unit.gauges.sample(np.zeros(5), rng)[1][0] for _ in range(60)])
    spec = LIQUID_METAL_GAUGE
    step_kpa = spec.adc.lsb_v / (
        spec.gain * spec.current_a * unit.gauges.r0_ohm[0] * spec.coefficient_per_kpa
    )
    assert idle.size > 1
    steps = np.diff(idle) / step_kpa
    np.testing.assert_allclose(steps, np.rint(steps), atol=1e-6)


def test_saturation() -> None:
    rng = np.random.default_rng(5)
    unit = _unit(rng)
    counts, values = unit.imu.sample(
        np.array([100.0, -100.0, math.inf, 50.0, 0, 0, 0, 0, 0.01]), rng
    )
    assert counts[0] == 4000 and counts[1] == -4000 and counts[ACC_Z] == 4000
    assert counts[GYRO_X] == 32000  # 2000 dps * 16 LSB/dps
    assert counts[MAG_Z] == 32767  # the int16 register limits the 2500 uT z range
    assert values[0] == pytest.approx(4 * 9.80665)
    gauge_counts, _ = unit.gauges.sample(np.array([50.0, 50.0, 50.0, 50.0, math.inf]), rng)
    assert np.all(gauge_counts == 4095)


def test_nan_truth_is_a_broken_reading() -> None:
    rng = np.random.default_rng(6)
    unit = _unit(rng)
    counts, values = unit.imu.sample(np.array([math.nan, 0, G, 0, 0, 0, 0, 0, 0]), rng)
    assert counts[0] == 0 and math.isnan(values[0]) and np.isfinite(values[1:]).all()
    counts, values = unit.gauges.sample(np.array([0.1, math.nan, 0.1, 0.1, 0.1]), rng)
    assert counts[1] == 0 and math.isnan(values[1])
    assert np.isfinite(values[[0, 2, 3, 4]]).all()


def test_determinism_with_a_seeded_generator() -> None:
    def run(seed: int) -> np.ndarray:
        rng = np.random.default_rng(seed)
        sensors = Skin.build(rng).sensors(100)
        return np.concatenate(
            [s.sample(np.full(len(s.truth_columns), 0.3), rng)[0] for s in sensors]
        )

    a, b, c = run(7), run(7), run(8)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)


def test_describe_is_json() -> None:
    skin = Skin.build(np.random.default_rng(9))
    json.dumps(skin.describe())
    for sensor in skin.sensors(3):
        meta = sensor.describe()
        json.dumps(meta)
        assert meta["rate_hz"] == 30.0
    assert skin.sensors(3)[1].describe()["grasps_done"] == 3


@pytest.mark.parametrize(
    ("make", "field"),
    [
        (lambda: ImuAxisSpec(1.0, -0.1, 0.0, 0.0, "T"), "imu_axis.lsb_si"),
        (lambda: ImuAxisSpec(1.0, 2.0, 0.0, 0.0, "T"), "imu_axis.lsb_si"),
        (lambda: ImuAxisSpec(1.0, 0.1, math.nan, 0.0, "T"), "imu_axis.noise_std_si"),
        (lambda: ImuAxisSpec(math.inf, 0.1, 0.0, 0.0, "T"), "imu_axis.range_si"),
        (lambda: PressureSensorSpec(area_m2=0.0), "pressure.area_m2"),
        (lambda: PressureSensorSpec(r0_ohm=-2.0), "pressure.r0_ohm"),
        (lambda: PressureSensorSpec(wear_per_grasp=1.5), "pressure.wear_per_grasp"),
        (lambda: PressureSensorSpec(gain=500.0), "pressure.gain"),
        (lambda: Imu("i", "", ("a", "g", "m"), BNO055, np.zeros(8), 30.0), "i.bias_si"),
        (lambda: Imu("i", "", ("a", "g", "m"), BNO055, np.zeros(9), 0.0), "i.rate_hz"),
        (
            lambda: LiquidMetalGauges(
                "p", "", ("a", "b"), LIQUID_METAL_GAUGE, [2.0], [0.005, 0.005]
            ),
            "p.r0_ohm",
        ),
    ],
)
def test_bad_parameters_name_the_field(make, field: str) -> None:
    with pytest.raises(InvalidValueError) as info:
        make()
    assert info.value.field == field


@pytest.mark.parametrize("grasps", [-1, 1.5, True])
def test_bad_grasp_count(grasps: object) -> None:
    gauges = Skin.build(np.random.default_rng(11)).units["l"].gauges
    with pytest.raises(InvalidValueError) as info:
        gauges.worn(grasps)  # type: ignore[arg-type]
    assert info.value.field == "grasps_done"
