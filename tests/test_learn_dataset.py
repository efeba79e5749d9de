"""Grasp data set: channel naming, validation, selection, rates, the .npz round trip."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from graspkit.errors import GraspkitError, InvalidValueError, UnknownNameError
from graspkit.learn import (
    CHANNELS,
    SENSOR_GROUPS,
    GraspDataset,
    group_channels,
    load_dataset,
    save_dataset,
)
from learn_synthetic import make_synthetic


def _tiny(**changes: object) -> GraspDataset:
    rng = np.random.default_rng(0)
    fields: dict[str, object] = {
        "cg": rng.normal(size=(4, 5, 2)),
        "sl": rng.normal(size=(4, 3, 2)),
        "channels": ("l.acc_x", "r.pressure_1"),
        "success": [True, True, False, False],
        "stable": [True, False, False, False],
        "objects": ["a", "b", "a", "c"],
    }
    fields.update(changes)
    return GraspDataset(**fields)


def test_channels_are_28_in_canonical_order():
    assert len(CHANNELS) == 28
    assert CHANNELS[:3] == ("l.acc_x", "l.acc_y", "l.acc_z")
    assert CHANNELS[9] == "l.pressure_1"
    assert CHANNELS[14:17] == ("r.acc_x", "r.acc_y", "r.acc_z")
    assert CHANNELS[-1] == "r.pressure_5"


def test_sensor_groups_partition_the_channels():
    chosen = [group_channels(CHANNELS, group) for group in SENSOR_GROUPS]
    assert [len(c) for c in chosen] == [6, 6, 6, 10]
    assert sorted(sum(chosen, ())) == sorted(CHANNELS)


def test_unknown_group_lists_the_groups():
    with pytest.raises(UnknownNameError, match="accelerometer, gyroscope, magnetometer, pressure"):
        group_channels(CHANNELS, "camera")


def test_arrays_get_fixed_dtypes_and_are_read_only():
    ds = _tiny()
    assert ds.cg.dtype == np.float64 and ds.success.dtype == np.bool_
    assert ds.objects.dtype.kind == "U" and ds.location is None
    with pytest.raises(ValueError, match="read-only"):
        ds.cg[0, 0, 0] = 1.0


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"cg": np.zeros((4, 5))}, "invalid cg"),
        ({"cg": np.zeros((4, 5, 3))}, "2 channels"),
        ({"sl": np.zeros((3, 3, 2))}, "4 grasps"),
        ({"channels": ("a", "a")}, "unique"),
        ({"success": [True, False]}, "one entry per grasp"),
        ({"success": [2, 0, 0, 0]}, "booleans"),
        ({"stable": [False, False, True, False]}, "True at failed grasps \\[2\\]"),
        ({"location": [0, 1, -2, 0]}, "location"),
        ({"location": [0.5, 1, 0, 0]}, "integers"),
        ({"sample_rate_hz": 0.0}, "sample_rate_hz"),
    ],
)
def test_bad_fields_are_named(changes, message):
    with pytest.raises(InvalidValueError, match=message):
        _tiny(**changes)


def test_nan_names_the_grasp():
    cg = np.zeros((4, 5, 2))
    cg[2, 1, 0] = np.nan
    with pytest.raises(InvalidValueError, match=r"cg=.*1 NaN/inf values in grasps \[2\]"):
        _tiny(cg=cg)


def test_rates():
    ds = _tiny()
    assert ds.success_rate == 0.5
    assert ds.stability_rate == 0.5  # one of the two successes
    failed = ds.subset(~ds.success)
    assert math.isnan(failed.stability_rate)


def test_select_by_group_and_by_names():
    ds = make_synthetic(10)
    acc = ds.select_channels("accelerometer")
    assert acc.channels == ("l.acc_x", "l.acc_y", "l.acc_z", "r.acc_x", "r.acc_y", "r.acc_z")
    np.testing.assert_array_equal(acc.sl[:, :, 3], ds.sl[:, :, CHANNELS.index("r.acc_x")])
    two = ds.select_channels(["r.pressure_2", "l.gyro_z"])
    np.testing.assert_array_equal(two.cg[:, :, 0], ds.cg[:, :, CHANNELS.index("r.pressure_2")])
    with pytest.raises(UnknownNameError, match=r"channel 'l\.camera'"):
        ds.select_channels(["l.camera"])


def test_subset_by_positions_and_mask():
    ds = make_synthetic(12, n_locations=3)
    part = ds.subset([3, 1])
    np.testing.assert_array_equal(part.sl, ds.sl[[3, 1]])
    assert part.objects.tolist() == ds.objects[[3, 1]].tolist()
    assert part.location is not None and ds.location is not None
    assert part.location.tolist() == ds.location[[3, 1]].tolist()
    assert ds.subset(ds.success).success.all()
    with pytest.raises(InvalidValueError, match="mask"):
        ds.subset(np.ones(5, dtype=bool))


def test_phase_lookup_and_duration():
    ds = make_synthetic(4, t_cg=30, t_sl=15)
    assert ds.phase("CG") is ds.cg and ds.duration_s("SL") == 0.5
    with pytest.raises(UnknownNameError, match="valid: CG, SL"):
        ds.phase("lift")


@pytest.mark.parametrize("locations", [0, 5])
def test_round_trip(tmp_path: Path, locations: int):
    ds = make_synthetic(10, seed=3, n_locations=locations)
    path = save_dataset(ds, tmp_path / "sub" / "grasps.npz")
    back = load_dataset(path)
    for name in ("cg", "sl", "success", "stable", "objects"):
        np.testing.assert_array_equal(getattr(back, name), getattr(ds, name))
    assert back.channels == ds.channels and back.sample_rate_hz == ds.sample_rate_hz
    if locations:
        assert back.location is not None and ds.location is not None
        np.testing.assert_array_equal(back.location, ds.location)
    else:
        assert back.location is None
    assert [p.name for p in path.parent.iterdir()] == ["grasps.npz"]  # no temporary left


def test_overwrite_replaces_the_file(tmp_path: Path):
    path = tmp_path / "d.npz"
    save_dataset(make_synthetic(10, seed=1), path)
    save_dataset(make_synthetic(6, seed=2), path)
    assert load_dataset(path).n_grasps == 6


def test_loading_something_else_fails_clearly(tmp_path: Path):
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"not an archive")
    with pytest.raises(GraspkitError, match="is not a graspkit data set"):
        load_dataset(bad)
    with pytest.raises(GraspkitError, match="is not a graspkit data set"):
        load_dataset(tmp_path / "missing.npz")
