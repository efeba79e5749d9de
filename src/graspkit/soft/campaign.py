"""The seed 004 grasp campaign: random scenes, perceived candidates, one trace per grasp.

Every grasp is planned from its own seed (campaign seed, grasp index), so a campaign run in
pieces, on any number of workers, or resumed after a crash gives the same grasps. A grasp's
folder is written whole or not at all; a resumed run skips the folders already there.
"""

from __future__ import annotations

import functools
import json
import math
import os
import platform
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass
from importlib.metadata import version
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from graspkit.errors import InvalidValueError
from graspkit.learn.paper import PAPER_DATASET
from graspkit.soft.dataset import GRASPS_DIR, grasp_folders
from graspkit.soft.figure import plot_soft_grasp
from graspkit.soft.gripper import SoftGripperSpec
from graspkit.soft.heightmap import DepthCamera, GraspCandidate, height_map, sample_candidates
from graspkit.soft.placement import campaign_objects, place, random_scene
from graspkit.soft.runner import AfterSmallLift, SoftConfig, SoftGrasp, Target, run_soft_grasp
from graspkit.soft.scene import (
    GRIPPER_GROUP,
    TRAY_CENTER_XY,
    TRAY_FLOOR_Z,
    PlacedObject,
    build_soft_scene_xml,
)
from graspkit.soft.skin import Skin
from graspkit.soft.trace import grasp_table
from graspkit.trace.format import jsonable
from graspkit.trace.io import read_trace, write_folder

__all__ = [
    "STUDIES",
    "CampaignSummary",
    "plan_grasp",
    "run_campaign",
    "run_grasp",
    "run_named_grasp",
    "summarize",
]

STUDIES = ("main", "location")
FIGURE = "figure.png"
PAPER_GRASPS = int(PAPER_DATASET["n_grasps"])  # seed 004, sec. VI
CANDIDATE_THRESHOLD_M = 0.006  # assumed: height above the tray that counts as object
LOCATION_OFFSETS_M = (-0.03, -0.015, 0.0, 0.015, 0.03)  # along the bar: left ... right (Fig. 9)


@dataclass(frozen=True)
class GraspPlan:
    """What one grasp does: the scene, where to grasp, the grasp-location class (-1: none)."""

    objects: list[PlacedObject]
    target: Target
    location: int
    candidate_found: bool


def _rng(seed: int, index: int, stream: int) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence([seed, index, stream]))


def _skin_unit(seed: int) -> Skin:
    """The campaign's one pair of skins: its IMU biases and gauge spread are drawn once per
    campaign seed, not per grasp (seed 004 ran one gripper through all 2,585 grasps)."""
    return Skin.build(np.random.default_rng(np.random.SeedSequence([seed, 1])))


def plan_grasp(
    index: int, seed: int, study: str, gripper: SoftGripperSpec, object_name: str | None = None
) -> GraspPlan:
    """The grasp of campaign index ``index``: its scene and its candidate from the height map.

    ``object_name`` puts that object alone in the tray instead of a random draw."""
    rng = _rng(seed, index, 0)
    objects = campaign_objects()
    if study == "location":
        location = index % len(LOCATION_OFFSETS_M)
        yaw = float(rng.uniform(-0.2, 0.2))
        bar = place(objects["wood_bar"], 0.0, 0.0, yaw, lying=False)
        along = LOCATION_OFFSETS_M[location] + float(rng.normal(0, 0.002))
        target = Target(
            along * math.cos(yaw),
            along * math.sin(yaw),
            yaw,  # the palm's y (the closing line) across the bar's long x axis
            TRAY_FLOOR_Z + 2 * bar.rest_height_m,
        )
        return GraspPlan([bar], target, location, True)
    scene = random_scene(objects, rng, object_name, clutter=object_name is None)
    candidate, top = _perceive(scene, gripper, rng)
    if candidate is None:  # nothing passed the height pattern: grasp at a random spot
        x, y = scene[0].x_m + rng.normal(0, 0.02), scene[0].y_m + rng.normal(0, 0.02)
        return GraspPlan(scene, Target(x, y, float(rng.uniform(0, math.pi)), top), -1, False)
    # The grasped-at object is the one nearest the candidate; it goes first in the scene.
    nearest = min(scene, key=lambda o: math.hypot(o.x_m - candidate.x_m, o.y_m - candidate.y_m))
    scene = [nearest] + [o for o in scene if o is not nearest]
    # A candidate's yaw is the closing direction; the fingers close along the palm's y axis.
    yaw = candidate.yaw_rad - math.pi / 2
    return GraspPlan(scene, Target(candidate.x_m, candidate.y_m, yaw, top), -1, True)


def _perceive(
    scene: list[PlacedObject], gripper: SoftGripperSpec, rng: np.random.Generator
) -> tuple[GraspCandidate | None, float]:
    """Depth image of the tray (the gripper parked out of the way), height map, candidates."""
    xml = build_soft_scene_xml(gripper, scene, (0.0, 0.3, 0.5))
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    groups = np.ones(6, dtype=np.uint8)
    groups[int(GRIPPER_GROUP)] = 0
    points = DepthCamera().points(model, data, rng, geomgroup=groups)
    hmap = height_map(points, TRAY_CENTER_XY, TRAY_FLOOR_Z)
    found = sample_candidates(
        hmap, rng, 1, gripper.opening_m, gripper.finger_width_m, CANDIDATE_THRESHOLD_M, 2000
    )
    top = TRAY_FLOOR_Z + float(np.nanmax(hmap.heights_m))
    if not found:
        return None, top
    c = found[0]
    local = float(
        np.nanmax(hmap.at(c.x_m + np.array([-0.01, 0, 0.01]), c.y_m + np.array([-0.01, 0, 0.01])))
    )
    return c, TRAY_FLOOR_Z + local


def run_grasp(
    index: int, seed: int, out: Path, study: str = "main", predictor: Path | None = None
) -> dict[str, object]:
    """Plan, perceive, grasp and write ``out/grasps/<index>``; its summary.

    With ``predictor`` (a folder from ``graspkit.learn.GraspPredictor.save``) the grasp's
    success and stability are predicted right after the small lift and written to the trace.
    """
    grasp, meta = _grasp(index, seed, study, predictor, None)
    write_folder(out / GRASPS_DIR / f"{index:05d}", grasp_table(grasp), meta)
    return {
        "index": index,
        "object": meta["object"]["name"],
        "success": grasp.success,
        "stable": grasp.stable,
        "location": meta["location"],
        "prediction": grasp.prediction,
    }


def run_named_grasp(
    object_name: str, seed: int, out: str | Path, predictor: Path | None = None
) -> tuple[SoftGrasp, Path]:
    """One grasp of ``object_name`` alone in the tray; trace, metadata and figure in a folder
    ``out/soft-skin-<object>-s<seed>``."""
    grasp, meta = _grasp(0, seed, "main", predictor, object_name)
    folder = Path(out) / f"soft-skin-{meta['object']['name']}-s{seed}"

    def figure(tmp: Path) -> None:
        plot_soft_grasp(grasp, tmp / FIGURE, f"soft-skin: {object_name}, seed {seed}")

    write_folder(folder, grasp_table(grasp), meta, figure)
    return grasp, folder


def _grasp(
    index: int, seed: int, study: str, predictor: Path | None, object_name: str | None
) -> tuple[SoftGrasp, dict[str, Any]]:
    gripper = SoftGripperSpec()
    config = SoftConfig()
    plan = plan_grasp(index, seed, study, gripper, object_name)
    skin = _skin_unit(seed)
    noise = _rng(seed, index, 2)

    def sample(
        truth: dict[str, np.ndarray], rng: np.random.Generator
    ) -> tuple[np.ndarray, np.ndarray]:
        return skin.sample(truth, index, rng)  # the skin wears over the campaign (sec. VIII)

    hook = None if predictor is None else _live_prediction(str(predictor))
    grasp = run_soft_grasp(gripper, plan.objects, plan.target, sample, noise, config, hook)
    return grasp, _meta(index, seed, study, plan, grasp, gripper, config, skin)


@functools.cache
def _live_prediction(path: str) -> AfterSmallLift:
    """The predictor of ``path``, loaded once per process."""
    from graspkit.learn.predictor import load_predictor  # torch only when asked for

    model = load_predictor(path)

    def predict(cg: np.ndarray, sl: np.ndarray) -> dict[str, object]:
        return {**model.predict(cg, sl).to_dict(), "predictor": path}

    return predict


def _meta(
    index: int,
    seed: int,
    study: str,
    plan: GraspPlan,
    grasp: SoftGrasp,
    gripper: SoftGripperSpec,
    config: SoftConfig,
    skin: Skin,
) -> dict[str, Any]:
    meta = {
        "format": "graspkit-trace/1",
        "rig": {"name": "soft-skin", "source": "seed 004", "gripper": asdict(gripper)},
        "object": plan.objects[0].spec.to_dict(),
        "clutter": [o.spec.name for o in plan.objects[1:]],
        "pose": {
            "x_m": plan.objects[0].x_m,
            "y_m": plan.objects[0].y_m,
            "quat": list(plan.objects[0].quat),
        },
        "target": asdict(plan.target),
        "candidate_found": plan.candidate_found,
        "study": study,
        "location": plan.location,
        "index": index,
        "seed": seed,
        "versions": {
            "graspkit": version("graspkit"),
            "mujoco": mujoco.__version__,
            "python": platform.python_version(),
        },
        "config": asdict(config),
        "skin": skin.describe(),
        "labels": {"success": grasp.success, "stable": grasp.stable},
        "prediction": grasp.prediction,
        "events": grasp.events,
    }
    clean: dict[str, Any] = jsonable(meta)
    return clean


@dataclass(frozen=True)
class CampaignSummary:
    """Outcome of a campaign folder, beside the paper's data set (sec. VI)."""

    grasps: int
    success_rate: float
    stability_rate: float
    per_object: dict[str, dict[str, float]]
    live_prediction: dict[str, float] | None = None

    def to_dict(self) -> dict[str, object]:
        """JSON-ready summary with the paper's rates."""
        return {
            "grasps": self.grasps,
            "success_rate": self.success_rate,
            "stability_rate": self.stability_rate,
            "paper": {
                "grasps": PAPER_DATASET["n_grasps"],
                "success_rate": PAPER_DATASET["success_rate"],
                "stability_rate": PAPER_DATASET["stability_rate"],
            },
            "per_object": self.per_object,
            "live_prediction": self.live_prediction,
        }


def summarize(out: Path) -> CampaignSummary:
    """Read the labels of every grasp folder."""
    rows = [read_trace(p).meta for p in grasp_folders(out)]
    success = np.array([m["labels"]["success"] for m in rows], dtype=bool)
    stable = np.array([m["labels"]["stable"] for m in rows], dtype=bool)
    names = np.array([m["object"]["name"] for m in rows])
    per = {
        str(n): {
            "grasps": int(np.sum(names == n)),
            "success_rate": float(success[names == n].mean()),
        }
        for n in sorted(set(names))
    }
    return CampaignSummary(
        len(rows),
        float(success.mean()) if rows else math.nan,
        float(stable[success].mean()) if success.any() else math.nan,
        per,
        _live_accuracy(rows, success, stable),
    )


def _live_accuracy(
    rows: list[dict[str, Any]], success: np.ndarray, stable: np.ndarray
) -> dict[str, float] | None:
    """Accuracy of the predictions written after the small lift (seed 004, sec. VII-E)."""
    have = np.array([m.get("prediction") is not None for m in rows], dtype=bool)
    if not have.any():
        return None
    said_success = np.array([bool(m["prediction"]["success"]) for m in rows if m.get("prediction")])
    said_stable = np.array([bool(m["prediction"]["stable"]) for m in rows if m.get("prediction")])
    held = success[have]
    return {
        "grasps": int(have.sum()),
        "success_accuracy": float(np.mean(said_success == held)),
        "stability_accuracy": float(np.mean(said_stable[held] == stable[have][held]))
        if held.any()
        else math.nan,
    }


def run_campaign(
    out: str | Path,
    grasps: int = PAPER_GRASPS,
    seed: int = 0,
    workers: int | None = None,
    study: str = "main",
    progress: Callable[[int, int], None] | None = None,
    predictor: str | Path | None = None,
) -> CampaignSummary:
    """Run the grasps not yet in ``out`` (resumable), on ``workers`` processes (all cores).

    ``progress(advance, total)`` is called once with the grasps already there, then per grasp.
    """
    if study not in STUDIES:
        raise InvalidValueError("study", study, f"one of {', '.join(STUDIES)}")
    if grasps < 1:
        raise InvalidValueError("grasps", grasps, "at least 1")
    if workers is not None and workers < 1:
        raise InvalidValueError("workers", workers, "at least 1 (or none for every core)")
    folder = Path(out)
    (folder / GRASPS_DIR).mkdir(parents=True, exist_ok=True)
    _check_campaign(folder, seed, study)
    done = {int(p.name) for p in grasp_folders(folder) if p.name.isdigit()}
    todo = [i for i in range(grasps) if i not in done]
    tick = progress or (lambda _done, _total: None)
    tick(len(done & set(range(grasps))), grasps)
    count = workers or os.cpu_count() or 1
    live = None if predictor is None else Path(predictor).resolve()
    if live is not None:
        _live_prediction(str(live))  # a bad model folder fails here, not in every worker
    if count == 1:
        for i in todo:
            run_grasp(i, seed, folder, study, live)
            tick(1, grasps)
    else:
        with ProcessPoolExecutor(max_workers=count) as pool:
            for future in as_completed(
                [pool.submit(run_grasp, i, seed, folder, study, live) for i in todo]
            ):
                future.result()
                tick(1, grasps)
    summary = summarize(folder)
    (folder / "campaign.json").write_text(
        json.dumps(jsonable(summary.to_dict()), indent=2) + "\n", "utf-8"
    )
    return summary


def _check_campaign(folder: Path, seed: int, study: str) -> None:
    """A folder holds one campaign: refuse to mix seeds or studies."""
    marker = folder / "campaign_settings.json"
    settings = {"seed": seed, "study": study, "format": "graspkit-soft-campaign/1"}
    if marker.exists():
        found = json.loads(marker.read_text("utf-8"))
        if found != settings:
            raise InvalidValueError(
                "campaign folder",
                str(folder),
                f"the same seed and study it was started with ({found})",
            )
    else:
        marker.write_text(json.dumps(settings) + "\n", "utf-8")
