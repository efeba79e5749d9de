"""The seed 004 rig end to end: routine physics, campaign folders, resuming, the data set."""

from __future__ import annotations

import json
import math
import shutil

import numpy as np
import pytest

from graspkit.errors import InvalidValueError, UnknownNameError
from graspkit.learn import CHANNELS
from graspkit.soft import (
    SoftConfig,
    SoftGripperSpec,
    SoftPhase,
    grasp_folders,
    load_campaign,
    plan_grasp,
    run_campaign,
    run_grasp,
    run_soft_grasp,
    summarize,
)
from graspkit.soft.campaign import LOCATION_OFFSETS_M, run_named_grasp
from graspkit.soft.placement import campaign_objects, place
from graspkit.soft.runner import Target
from graspkit.soft.scene import TRAY_FLOOR_Z
from graspkit.soft.skin import Skin
from graspkit.trace.io import read_trace

GRIPPER = SoftGripperSpec()


def _column(name: str) -> int:
    return CHANNELS.index(name)


@pytest.fixture(scope="module")
def campaign(tmp_path_factory: pytest.TempPathFactory):
    out = tmp_path_factory.mktemp("campaign")
    summary = run_campaign(out, grasps=6, seed=3, workers=2)
    return out, summary


def _grasp(objects, target, index=0, after=None):
    skin = Skin.build(np.random.default_rng(index))

    def sample(truth, rng):
        return skin.sample(truth, index, rng)

    return run_soft_grasp(
        GRIPPER, objects, target, sample, np.random.default_rng(1), SoftConfig(), after
    )


def test_sma_opens_hot_and_the_fingers_close_cold() -> None:
    """Open at the SMA's balance, then the curl rises as the coils cool (seed 004, sec. III)."""
    cube = place(campaign_objects()["wood_cube"], 0.0, 0.0, 0.0, lying=False)
    grasp = _grasp([cube], Target(0.0, 0.0, 0.0, TRAY_FLOOR_Z + 0.03))
    curl, fraction = grasp.truth["l_curl"], grasp.truth["sma_fraction"]
    approach = grasp.phase == 0
    np.testing.assert_allclose(curl[approach], GRIPPER.segments * GRIPPER.open_angle_rad, atol=0.02)
    cg = np.flatnonzero(grasp.phase == list(SoftPhase).index(SoftPhase.CG))
    assert fraction[cg[0]] > 0.9 and fraction[cg[-1]] < 0.1  # 16.5 s is ~3 cooling constants
    assert curl[cg[-1]] > curl[cg[0]] + 0.2
    assert grasp.success and grasp.stable  # a 30 mm cube centred between the fingers


def test_skin_feels_the_object_and_gravity() -> None:
    cube = place(campaign_objects()["wood_cube"], 0.0, 0.0, 0.0, lying=False)
    grasp = _grasp([cube], Target(0.0, 0.0, 0.0, TRAY_FLOOR_Z + 0.03))
    approach = grasp.segment(SoftPhase.APPROACH)
    acc = approach[:, [_column(f"l.acc_{a}") for a in "xyz"]]
    assert np.linalg.norm(acc, axis=1).mean() == pytest.approx(9.81, abs=0.6)  # bias + noise
    mag = approach[:, [_column(f"l.mag_{a}") for a in "xyz"]]
    # Earth's 49 uT plus the unit's hard-iron bias
    assert np.linalg.norm(mag, axis=1).mean() == pytest.approx(49e-6, abs=20e-6)
    pressure = [_column(f"{f}.pressure_{k}") for f in "lr" for k in range(1, 6)]
    idle = approach[:, pressure].max()
    held = grasp.segment(SoftPhase.SL)[:, pressure].max(axis=0)
    assert held.max() > idle + 5.0  # [kPa]: a gauge under the cube


def test_closing_on_nothing_is_a_failure_from_the_forces() -> None:
    """The target misses the object: nothing is lifted and no gauge sees the object."""
    cube = place(campaign_objects()["wood_cube"], 0.08, 0.04, 0.0, lying=False)
    grasp = _grasp([cube], Target(-0.08, -0.04, 0.0, TRAY_FLOOR_Z + 0.01))
    assert not grasp.success and not grasp.stable
    assert np.ptp(grasp.truth["object_z"]) < 1e-3


def test_live_hook_sees_cg_and_sl_before_the_lift() -> None:
    seen: dict[str, object] = {}

    def after(cg: np.ndarray, sl: np.ndarray) -> dict[str, object]:
        seen["shapes"] = (cg.shape, sl.shape)
        return {"success": True}

    cube = place(campaign_objects()["wood_cube"], 0.0, 0.0, 0.0, lying=False)
    grasp = _grasp([cube], Target(0.0, 0.0, 0.0, TRAY_FLOOR_Z + 0.03), after=after)
    assert seen["shapes"] == ((495, 28), (45, 28))
    assert grasp.prediction == {"success": True}


def test_candidates_come_from_the_height_map() -> None:
    """Planned grasps centre on the object the height map found, not on empty tray."""
    plans = [plan_grasp(i, 11, "main", GRIPPER) for i in range(8)]
    found = [p for p in plans if p.candidate_found]
    assert len(found) >= 6
    for plan in found:
        obj = plan.objects[0]
        assert math.hypot(plan.target.x_m - obj.x_m, plan.target.y_m - obj.y_m) < 0.04


def test_campaign_writes_one_trace_per_grasp(campaign) -> None:
    out, summary = campaign
    folders = grasp_folders(out)
    assert [p.name for p in folders] == [f"{i:05d}" for i in range(6)]
    trace = read_trace(folders[0])
    assert trace.meta["rig"]["name"] == "soft-skin"
    assert trace.meta["labels"].keys() == {"success", "stable"}
    assert {f"{c}.value" for c in CHANNELS} <= set(trace.table.column_names)
    assert summary.grasps == 6
    saved = json.loads((out / "campaign.json").read_text())
    assert saved["paper"]["success_rate"] == pytest.approx(0.509)
    # One gripper for the whole campaign: every grasp reads through the same skin unit.
    units = {json.dumps(read_trace(f).meta["skin"]["units"]) for f in folders}
    assert len(units) == 1


def test_campaign_resumes_without_loss_or_duplicates(campaign, tmp_path) -> None:
    out, _ = campaign
    copy = tmp_path / "copy"
    shutil.copytree(out, copy)
    before = read_trace(grasp_folders(copy)[2])
    shutil.rmtree(grasp_folders(copy)[2])  # a run killed before this grasp was written
    (copy / "grasps" / ".00003.partial.tmp").mkdir()  # and one killed mid-write
    calls: list[int] = []
    summary = run_campaign(copy, grasps=7, seed=3, workers=1, progress=lambda n, t: calls.append(n))
    assert calls[0] == 5  # five grasps were already there
    assert sum(calls) == 7
    names = [p.name for p in grasp_folders(copy)]
    assert names == [f"{i:05d}" for i in range(7)]
    again = read_trace(grasp_folders(copy)[2])
    assert again.meta["labels"] == before.meta["labels"]
    np.testing.assert_array_equal(
        again.table["l.pressure_5.counts"].to_numpy(),
        before.table["l.pressure_5.counts"].to_numpy(),
    )
    assert summary.grasps == 7


def test_campaign_refuses_another_seed_in_its_folder(campaign) -> None:
    out, _ = campaign
    with pytest.raises(InvalidValueError, match="campaign folder"):
        run_campaign(out, grasps=6, seed=4, workers=1)
    with pytest.raises(InvalidValueError, match="study"):
        run_campaign(out, grasps=6, seed=3, study="wrist")
    with pytest.raises(InvalidValueError, match="workers"):
        run_campaign(out, grasps=6, seed=3, workers=0)


def test_campaign_loads_as_a_learning_data_set(campaign) -> None:
    out, summary = campaign
    data = load_campaign(out)
    assert data.cg.shape == (6, 495, 28) and data.sl.shape == (6, 45, 28)
    assert data.channels == CHANNELS
    assert data.success.mean() == pytest.approx(summarize(out).success_rate)
    assert summary.per_object and sum(v["grasps"] for v in summary.per_object.values()) == 6
    assert np.isfinite(data.cg).all()


def test_location_study_grasps_the_bar_at_five_places() -> None:
    plans = [plan_grasp(i, 0, "location", GRIPPER) for i in range(5)]
    assert [p.location for p in plans] == [0, 1, 2, 3, 4]
    assert all(p.objects[0].spec.name == "wood_bar" for p in plans)
    for plan, offset in zip(plans, LOCATION_OFFSETS_M, strict=True):
        bar_yaw = plan.target.yaw_rad  # the fingers close across the bar, along palm y
        dx, dy = plan.target.x_m - plan.objects[0].x_m, plan.target.y_m - plan.objects[0].y_m
        assert dx * math.cos(bar_yaw) + dy * math.sin(bar_yaw) == pytest.approx(offset, abs=0.008)


def test_the_bar_is_lifted_from_its_middle(tmp_path) -> None:
    """The fingers close across the bar, not along it (80 mm would not fit the opening)."""
    summary = run_grasp(2, 0, tmp_path, "location")
    assert summary["location"] == 2 and summary["success"]


def test_named_grasp_writes_a_figure(tmp_path) -> None:
    _, folder = run_named_grasp("lip_balm", 0, tmp_path)
    assert (folder / "figure.png").read_bytes()[:4] == b"\x89PNG"
    assert read_trace(folder).meta["object"]["name"] == "lip_balm"
    with pytest.raises(UnknownNameError, match="pear"):
        run_named_grasp("pear", 0, tmp_path)


def test_live_prediction_is_written_to_the_trace(tmp_path) -> None:
    """A saved predictor, loaded by the campaign, predicts after SL (seed 004, sec. VII-E)."""
    from graspkit.learn import Training, train_predictor
    from learn_synthetic import make_synthetic

    synthetic = make_synthetic(60, seed=0, t_cg=495, t_sl=45)
    model = train_predictor(synthetic, "FFNN", "SL", 0, Training(max_epochs=3))
    path = model.save(tmp_path / "predictor")
    summary = run_campaign(tmp_path / "live", grasps=2, seed=5, workers=1, predictor=path)
    for folder in grasp_folders(tmp_path / "live"):
        prediction = read_trace(folder).meta["prediction"]
        assert prediction["model"] == "FFNN" and prediction["phase"] == "SL"
        assert 0.0 <= prediction["success_probability"] <= 1.0
        assert prediction["predictor"] == str(path.resolve())
    assert summary.live_prediction is not None and summary.live_prediction["grasps"] == 2
