"""The soft gripper's sensor skin (seed 004, sec. III): channels, IMU, pressure gauges, wear."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from graspkit.errors import InvalidValueError
from graspkit.learn import CHANNELS
from graspkit.soft.skin import (
    BNO055,
    LIQUID_METAL_GAUGE,
    ImuAxisSpec,
    PressureSensorSpec,
    Skin,
    SkinUnit,
)

G = 9.81
STILL = {"acc": [0.0, 0.0, G], "gyro": [0.0, 0.0, 0.0], "mag": [0.0, -50e-6, 0.0]}
ACC_Z, GYRO_X, MAG_Z, P1 = 2, 3, 8, 9


def _truth(forces_l: list[float] | None = None, forces_r: list[float] | None = None) -> dict:
    truth = {}
    for finger, forces in (("l", forces_l), ("r", forces_r)):
        truth[f"{finger}.acc"] = np.array(STILL["acc"])
        truth[f"{finger}.gyro"] = np.array(STILL["gyro"])
        truth[f"{finger}.mag"] = np.array(STILL["mag"])
        truth[f"{finger}.pressure_forces"] = np.array(forces or [0.0] * 5)
    return truth


def _read(unit: SkinUnit, forces: list[float], grasps: int, rng: np.random.Generator, n: int):
    """Mean counts and values of n still samples."""
    rows = [unit.sample(*STILL.values(), forces, grasps, rng) for _ in range(n)]
    return np.mean([r[0] for r in rows], axis=0), np.mean([r[1] for r in rows], axis=0)


def test_channel_order_is_learn_channels() -> None:
    """The 28 outputs follow graspkit.learn.CHANNELS, each truth landing in its own channels."""
    rng = np.random.default_rng(0)
    skin = Skin.build(rng)
    assert skin.channels == CHANNELS
    truth = _truth(forces_r=[0.0, 0.0, 3.0, 0.0, 0.0])
    truth["l.gyro"] = np.array([10.0, 0.0, 0.0])
    truth["r.mag"] = np.array([0.0, 0.0, 500e-6])
    _, values = skin.sample(truth, 0, rng)
    assert values.shape == (28,)
    big = {CHANNELS[i] for i in np.flatnonzero(np.abs(values) > 5.0)}
    assert big == {"l.acc_z", "l.gyro_x", "r.acc_z", "r.pressure_3"}
    assert abs(values[CHANNELS.index("r.mag_z")] - 500e-6) < 100e-6


def test_static_finger_reads_gravity_within_bias_and_noise() -> None:
    """A still finger reads g on the up axis: each unit within its bias, the mean of units at g."""
    rng = np.random.default_rng(1)
    acc = BNO055.accelerometer
    readings = []
    for _ in range(200):
        unit = SkinUnit.build(rng)
        _, values = unit.sample(*STILL.values(), [0.0] * 5, 0, rng)
        spread = 5 * math.hypot(acc.bias_std_si, acc.noise_std_si) + acc.lsb_si
        assert abs(values[ACC_Z] - G) < spread
        assert abs(values[ACC_Z] - G - unit.imu_bias_si[ACC_Z]) < 5 * acc.noise_std_si + acc.lsb_si
        readings.append(values[ACC_Z])
    assert abs(np.mean(readings) - G) < 4 * acc.bias_std_si / math.sqrt(200)


def test_pressure_rises_with_force_and_is_zero_unloaded() -> None:
    rng = np.random.default_rng(2)
    unit = SkinUnit.build(rng)
    forces = [0.0, 0.1, 0.5, 1.0, 2.0]
    means = [_read(unit, [f] * 5, 0, rng, 20)[1][P1:] for f in forces]
    assert np.all(np.abs(means[0]) < 0.5)  # kPa, unloaded
    assert np.all(np.diff(np.array(means), axis=0) > 0)
    nominal_kpa = 2.0 / LIQUID_METAL_GAUGE.area_m2 / 1e3
    assert np.all(np.abs(means[-1] / nominal_kpa - 1.0) < 0.25)  # part-to-part spread of k


def test_wear_drifts_the_idle_value_down() -> None:
    """Seed 004, sec. VIII: idle values decreased over two months of use."""
    rng = np.random.default_rng(3)
    unit = SkinUnit.build(rng)
    idle = [_read(unit, [0.0] * 5, grasps, rng, 30)[1][P1:].mean() for grasps in (0, 2585, 20000)]
    assert idle[0] > idle[1] > idle[2]
    spec = LIQUID_METAL_GAUGE
    expected = -(1 - (1 - spec.wear_per_grasp) ** 20000) / spec.coefficient_per_kpa
    assert abs(idle[2] - idle[0] - expected) < 0.5
    imu_new, imu_worn = (_read(unit, [0.0] * 5, g, rng, 30)[1][:P1] for g in (0, 20000))
    assert np.allclose(imu_new, imu_worn, atol=0.05)  # the epoxy-packaged IMU does not wear


def test_quantisation_to_the_lsb() -> None:
    """IMU values are whole register LSBs; pressure values move in whole ADC counts."""
    rng = np.random.default_rng(4)
    unit = SkinUnit.build(rng)
    truth = ([0.1, 0.2, 9.7], [0.01, 0.02, 0.03], [1e-5, 2e-5, 3e-5], [0.3] * 5)
    counts, values = unit.sample(*truth, 0, rng)
    assert counts.dtype == np.int64
    lsb = np.array([axis.lsb_si for axis in BNO055.axes()])
    np.testing.assert_allclose(values[:P1], counts[:P1] * lsb, rtol=0, atol=1e-15)
    idle = np.unique([unit.sample(*STILL.values(), [0.0] * 5, 0, rng)[1][P1] for _ in range(60)])
    spec = LIQUID_METAL_GAUGE
    step_kpa = spec.adc.lsb_v / (
        spec.gain * spec.current_a * unit.gauge_r0_ohm[0] * spec.coefficient_per_kpa
    )
    assert idle.size > 1
    steps = np.diff(idle) / step_kpa
    np.testing.assert_allclose(steps, np.rint(steps), atol=1e-6)


def test_saturation() -> None:
    rng = np.random.default_rng(5)
    unit = SkinUnit.build(rng)
    truth = ([100.0, -100.0, math.inf], [50.0, 0, 0], [0, 0, 0.01], [50.0] * 5)
    counts, values = unit.sample(*truth, 0, rng)
    assert counts[0] == 4000 and counts[1] == -4000 and counts[ACC_Z] == 4000
    assert counts[GYRO_X] == 32000  # 2000 dps * 16 LSB/dps
    assert counts[MAG_Z] == 32767  # the int16 register limits the 2500 uT z range
    assert np.all(counts[P1:] == 4095)
    assert values[0] == pytest.approx(4 * 9.80665)


def test_nan_truth_is_a_broken_reading() -> None:
    rng = np.random.default_rng(6)
    unit = SkinUnit.build(rng)
    forces = [0.1, math.nan, 0.1, 0.1, 0.1]
    counts, values = unit.sample([math.nan, 0, G], [0, 0, 0], [0, 0, 0], forces, 0, rng)
    broken = [0, P1 + 1]
    assert np.all(counts[broken] == 0) and np.all(np.isnan(values[broken]))
    others = np.setdiff1d(np.arange(14), broken)
    assert np.isfinite(values[others]).all()


def test_determinism_with_a_seeded_generator() -> None:
    def run(seed: int) -> tuple[np.ndarray, np.ndarray]:
        rng = np.random.default_rng(seed)
        skin = Skin.build(rng)
        return skin.sample(_truth([0.5] * 5, [0.2] * 5), 100, rng)

    a, b, c = run(7), run(7), run(8)
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])
    assert not np.array_equal(a[0], c[0])


def test_describe_is_json() -> None:
    skin = Skin.build(np.random.default_rng(9))
    meta = skin.describe()
    assert meta["channels"] == list(CHANNELS)
    json.dumps(meta)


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
    ],
)
def test_bad_parameters_name_the_field(make, field: str) -> None:
    with pytest.raises(InvalidValueError) as info:
        make()
    assert info.value.field == field


@pytest.mark.parametrize(
    ("change", "field"),
    [
        (lambda t: t.pop("r.gyro"), "truth"),
        (lambda t: t.__setitem__("l.acc", np.zeros(2)), "acc_mps2"),
        (lambda t: t.__setitem__("r.pressure_forces", np.zeros(4)), "gauge_forces_n"),
    ],
)
def test_bad_truth_names_the_field(change, field: str) -> None:
    rng = np.random.default_rng(10)
    skin, truth = Skin.build(rng), _truth()
    change(truth)
    with pytest.raises(InvalidValueError) as info:
        skin.sample(truth, 0, rng)
    assert info.value.field == field


@pytest.mark.parametrize("grasps", [-1, 1.5, True])
def test_bad_grasp_count(grasps: object) -> None:
    rng = np.random.default_rng(11)
    with pytest.raises(InvalidValueError) as info:
        Skin.build(rng).sample(_truth(), grasps, rng)
    assert info.value.field == "grasps_done"
