"""The seed 004 rig end to end: routine physics, campaign folders, resuming, the data set."""

from __future__ import annotations

import dataclasses
import json
import math
import shutil

import numpy as np
import pytest

from graspkit import api
from graspkit.campaign import grasp_folders, run_campaign, run_grasp, summarize
from graspkit.episode import PHASE_CODES, EpisodeSetup, Phase, run_episode
from graspkit.errors import InvalidValueError, UnknownNameError
from graspkit.learn import CHANNELS
from graspkit.rigs import RIGS
from graspkit.soft.config import Target
from graspkit.soft.dataset import load_campaign
from graspkit.soft.placement import TRAY, campaign_objects, place
from graspkit.soft.plan import LOCATION_OFFSETS_M, GraspPlan, plan_grasp
from graspkit.trace.io import read_trace

RIG = RIGS["soft-skin"]
GRIPPER = RIG.gripper
FLOOR = TRAY.floor_z_m


@pytest.fixture(scope="module")
def campaign(tmp_path_factory: pytest.TempPathFactory):
    out = tmp_path_factory.mktemp("campaign")
    summary = run_campaign(RIG, out, grasps=6, seed=3, workers=2)
    return out, summary


def _grasp(objects, target, probes=()):
    plan = GraspPlan(0, 0, "main", objects, target, -1, True)
    setup = EpisodeSetup(RIG, objects[0].spec, RIG.controller(), RIG.config, 0, plan=plan)
    setup.probes = probes
    return run_episode(setup)


def _rows(result, phase: Phase) -> np.ndarray:
    return np.flatnonzero(result.phase == PHASE_CODES[phase])


def _cube():
    return place(campaign_objects()["wood_cube"], 0.0, 0.0, 0.0, lying=False)


def test_sma_opens_hot_and_the_fingers_close_cold() -> None:
    """Open at the SMA's balance, then the curl rises as the coils cool (seed 004, sec. III)."""
    grasp = _grasp([_cube()], Target(0.0, 0.0, 0.0, FLOOR + 0.03))
    curl, fraction = grasp.truth_column("l_curl"), grasp.drives["sma.fraction"]
    approach = _rows(grasp, Phase.APPROACH)
    np.testing.assert_allclose(curl[approach], GRIPPER.segments * GRIPPER.open_angle_rad, atol=0.02)
    cg = _rows(grasp, Phase.CLOSE)
    assert fraction[cg[0]] > 0.9 and fraction[cg[-1]] < 0.1  # 16.5 s is ~3 cooling constants
    assert curl[cg[-1]] > curl[cg[0]] + 0.2
    assert grasp.labels.success and grasp.labels.stable  # a 30 mm cube centred between the fingers


def test_skin_feels_the_object_and_gravity() -> None:
    grasp = _grasp([_cube()], Target(0.0, 0.0, 0.0, FLOOR + 0.03))
    column = {c: j for j, c in enumerate(grasp.channels)}
    sampled = grasp.fresh[:, column["l.acc_x"]]
    approach = grasp.values[_rows(grasp, Phase.APPROACH)][sampled[_rows(grasp, Phase.APPROACH)]]
    acc = approach[:, [column[f"l.acc_{a}"] for a in "xyz"]]
    assert np.linalg.norm(acc, axis=1).mean() == pytest.approx(9.81, abs=0.6)  # bias + noise
    mag = approach[:, [column[f"l.mag_{a}"] for a in "xyz"]]
    imu = next(s for s in grasp.sensors if s.name == "l.imu")
    # Earth's 49 uT once the unit's own hard-iron bias is taken off (noise 0.6 uT rms)
    earth = np.linalg.norm(mag - imu.bias_si[6:9], axis=1)  # type: ignore[attr-defined]
    assert earth.mean() == pytest.approx(49e-6, abs=1e-6)
    pressure = [column[f"{f}.pressure_{k}"] for f in "lr" for k in range(1, 6)]
    idle = approach[:, pressure].max()
    held = grasp.values[_rows(grasp, Phase.SMALL_LIFT)][:, pressure].max(axis=0)
    assert held.max() > idle + 5.0  # [kPa]: a gauge under the cube
    assert grasp.labels.contact and grasp.labels.peak_force_n > 0.05


def test_closing_on_nothing_is_a_failure_from_the_forces() -> None:
    """The target misses the object: nothing is lifted and the fingers never touch it."""
    cube = place(campaign_objects()["wood_cube"], 0.08, 0.04, 0.0, lying=False)
    grasp = _grasp([cube], Target(-0.08, -0.04, 0.0, FLOOR + 0.01))
    assert not grasp.labels.success and not grasp.labels.stable and not grasp.labels.contact
    assert np.ptp(grasp.truth_column("object_pos_z")) < 1e-3


@dataclasses.dataclass(frozen=True)
class _Shapes:
    name: str = "shapes"
    after: Phase = Phase.SMALL_LIFT

    def __call__(self, recorded) -> dict[str, object]:  # type: ignore[no-untyped-def]
        return {
            p: list(recorded.recorded(phase, CHANNELS).shape)
            for p, phase in (("CG", Phase.CLOSE), ("SL", Phase.SMALL_LIFT), ("lift", Phase.LIFT))
        }


def test_a_probe_sees_cg_and_sl_before_the_lift() -> None:
    grasp = _grasp([_cube()], Target(0.0, 0.0, 0.0, FLOOR + 0.03), probes=(_Shapes(),))
    shapes = grasp.probes["shapes"]
    assert abs(shapes["CG"][0] - 495) <= 1 and abs(shapes["SL"][0] - 45) <= 1  # 30 Hz
    assert shapes["CG"][1] == shapes["SL"][1] == 28
    assert shapes["lift"] == [0, 28]  # the lift has not begun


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
    assert trace.meta["rig"]["name"] == "soft-skin" and trace.meta["format"] == "graspkit-trace/2"
    assert {"success", "stable", "contact", "peak_force_n"} <= set(trace.meta["labels"])
    assert {f"{c}.value" for c in CHANNELS} <= set(trace.table.column_names)
    assert trace.meta["record_hz"] == 30.0
    assert trace.table.num_rows == pytest.approx(trace.meta["rows"])
    assert summary.grasps == 6
    saved = json.loads((out / "campaign.json").read_text())
    assert saved["paper"]["success_rate"] == pytest.approx(0.509)
    # One gripper for the whole campaign: every grasp reads through the same skin unit.
    units = set()
    for folder in folders:
        sensors = read_trace(folder).meta["sensors"]
        unit = {n: {k: v for k, v in s.items() if k != "grasps_done"} for n, s in sensors.items()}
        units.add(json.dumps(unit, sort_keys=True))
    assert len(units) == 1
    wear = [read_trace(f).meta["sensors"]["l.pressure"]["grasps_done"] for f in folders]
    assert wear == list(range(6))


def test_campaign_resumes_without_loss_or_duplicates(campaign, tmp_path) -> None:
    out, _ = campaign
    copy = tmp_path / "copy"
    shutil.copytree(out, copy)
    before = read_trace(grasp_folders(copy)[2])
    shutil.rmtree(grasp_folders(copy)[2])  # a run killed before this grasp was written
    (copy / "grasps" / ".00003.partial.tmp").mkdir()  # and one killed mid-write
    calls: list[int] = []
    summary = run_campaign(RIG, copy, 7, seed=3, workers=1, progress=lambda n, t: calls.append(n))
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


def test_campaign_refuses_other_settings_in_its_folder(campaign) -> None:
    out, _ = campaign
    with pytest.raises(InvalidValueError, match=r"campaign folder.*seed"):
        run_campaign(RIG, out, 6, seed=4, workers=1)
    with pytest.raises(InvalidValueError, match="study"):
        run_campaign(RIG, out, 6, seed=3, study="wrist")
    with pytest.raises(InvalidValueError, match="workers"):
        run_campaign(RIG, out, 6, seed=3, workers=0)
    changed = dataclasses.replace(RIG, config=dataclasses.replace(RIG.config, swing_deg=12.0))
    with pytest.raises(InvalidValueError, match="config"):
        run_campaign(changed, out, 6, seed=3, workers=1)


def test_campaign_loads_as_a_learning_data_set(campaign) -> None:
    out, summary = campaign
    data = load_campaign(out)
    assert data.cg.shape == (6, 495, 28) and data.sl.shape == (6, 45, 28)
    assert data.channels == CHANNELS and data.sample_rate_hz == 30.0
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
    summary = run_grasp(RIG, 2, 0, tmp_path, "location", None)
    assert summary["success"]
    assert read_trace(grasp_folders(tmp_path)[0]).meta["plan"]["location"] == 2


def test_named_grasp_writes_a_figure(tmp_path) -> None:
    report = api.grasp_report("lip_balm", tmp_path, rig="soft-skin", snapshot=False)
    assert (report.folder / "figure.png").read_bytes()[:4] == b"\x89PNG"
    assert read_trace(report.folder).meta["object"]["name"] == "lip_balm"
    with pytest.raises(UnknownNameError, match="pear"):
        api.grasp("pear", "soft-skin")


def test_live_prediction_is_written_to_the_trace(tmp_path) -> None:
    """A saved predictor, loaded by the campaign, predicts after SL (seed 004, sec. VII-E)."""
    from graspkit.learn import Training, train_predictor
    from learn_synthetic import make_synthetic

    synthetic = make_synthetic(60, seed=0, t_cg=495, t_sl=45)
    model = train_predictor(synthetic, "FFNN", "SL", 0, Training(max_epochs=3))
    path = model.save(tmp_path / "predictor")
    summary = run_campaign(RIG, tmp_path / "live", 2, seed=5, workers=1, predictor=path)
    for folder in grasp_folders(tmp_path / "live"):
        prediction = read_trace(folder).meta["probes"]["prediction"]
        assert prediction["model"] == "FFNN" and prediction["phase"] == "SL"
        assert 0.0 <= prediction["success_probability"] <= 1.0
        assert prediction["predictor"] == str(path.resolve())
    assert summary.live_prediction is not None and summary.live_prediction["grasps"] == 2
    with pytest.raises(InvalidValueError, match="predictor"):  # resumed without it: refused
        run_campaign(RIG, tmp_path / "live", 3, seed=5, workers=1)


def test_a_format_1_campaign_still_loads(campaign, tmp_path) -> None:
    """Campaigns recorded before the shared engine (phase ``close_gripper``, format 1) load
    into the same data set."""
    import pyarrow as pa

    from graspkit.trace.io import write_folder

    out, _ = campaign
    old = tmp_path / "old"
    for folder in grasp_folders(out):
        trace = read_trace(folder)
        phases = trace.table["phase"].combine_chunks()
        names = [{"close": "close_gripper"}.get(n, n) for n in phases.dictionary.to_pylist()]
        renamed = pa.DictionaryArray.from_arrays(phases.indices, pa.array(names))
        table = trace.table.set_column(
            trace.table.schema.get_field_index("phase"), "phase", renamed
        )
        meta = {**trace.meta, "format": "graspkit-trace/1"}
        write_folder(old / "grasps" / folder.name, table, meta)
    new, then = load_campaign(out), load_campaign(old)
    np.testing.assert_array_equal(new.cg, then.cg)
    np.testing.assert_array_equal(new.sl, then.sl)
    np.testing.assert_array_equal(new.success, then.success)
