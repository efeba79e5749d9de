"""What each grasp of seed 004's campaign does: a random scene, a depth image of it, a height
map, a candidate (sec. IV, Fig. 3); or the wooden bar grasped at one of five places (sec. VII-G).

Every grasp is planned from its own seed (campaign seed, grasp index), so a campaign run in
pieces, on any number of workers, or resumed gives the same grasps.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from graspkit.catalog.spec import ObjectSpec
from graspkit.errors import InvalidValueError
from graspkit.perception import GraspCandidate, height_map, sample_candidates
from graspkit.sensors.depth_camera import DepthCamera
from graspkit.soft.config import Target
from graspkit.soft.placement import TRAY, campaign_objects, place, random_scene
from graspkit.world.grippers.soft_sma import TORSION_M, SoftGripperSpec
from graspkit.world.parts import PlacedObject, PlacedObjects
from graspkit.world.scene import compose

__all__ = [
    "CANDIDATE_THRESHOLD_M",
    "LOCATION_OFFSETS_M",
    "STUDIES",
    "GraspPlan",
    "plan_grasp",
    "plan_rng",
]

STUDIES = ("main", "location")
CANDIDATE_THRESHOLD_M = 0.006  # assumed: height above the tray that counts as object
LOCATION_OFFSETS_M = (-0.03, -0.015, 0.0, 0.015, 0.03)  # along the bar: left ... right (Fig. 9)


@dataclass(frozen=True)
class GraspPlan:
    """One grasp of a campaign.

    Attributes:
        index: Grasp index in the campaign (the skin's wear counts it).
        seed: The campaign seed.
        study: ``main`` or ``location``.
        objects: The scene, the object to grasp first.
        target: Where to grasp.
        location: Grasp-location class (-1: none).
        candidate_found: The height map gave a candidate (else a random spot near the object).
    """

    index: int
    seed: int
    study: str
    objects: list[PlacedObject]
    target: Target
    location: int
    candidate_found: bool

    def describe(self) -> dict[str, object]:
        """The plan for the trace metadata."""
        target = self.objects[0]
        return {
            "index": self.index,
            "seed": self.seed,
            "study": self.study,
            "location": self.location,
            "candidate_found": self.candidate_found,
            "target": {
                "x_m": self.target.x_m,
                "y_m": self.target.y_m,
                "yaw_rad": self.target.yaw_rad,
                "top_z_m": self.target.top_z_m,
            },
            "pose": {"x_m": target.x_m, "y_m": target.y_m, "quat": list(target.quat)},
            "clutter": [o.spec.name for o in self.objects[1:]],
        }


def plan_rng(seed: int, index: int, stream: int) -> np.random.Generator:
    """The generator of one stream of one grasp: 0 plan, 2 sensor noise."""
    return np.random.default_rng(np.random.SeedSequence([seed, index, stream]))


def plan_grasp(
    index: int, seed: int, study: str, gripper: SoftGripperSpec, obj: ObjectSpec | None = None
) -> GraspPlan:
    """The grasp of campaign index ``index``: its scene and its candidate from the height map.

    ``obj`` puts that object alone in the tray instead of a random draw."""
    if study not in STUDIES:
        raise InvalidValueError("study", study, f"one of {', '.join(STUDIES)}")
    rng = plan_rng(seed, index, 0)
    objects = campaign_objects()
    floor = TRAY.floor_z_m
    if study == "location":
        location = index % len(LOCATION_OFFSETS_M)
        yaw = float(rng.uniform(-0.2, 0.2))
        bar = place(objects["wood_bar"], 0.0, 0.0, yaw, lying=False)
        along = LOCATION_OFFSETS_M[location] + float(rng.normal(0, 0.002))
        target = Target(
            along * math.cos(yaw),
            along * math.sin(yaw),
            yaw,  # the palm's y (the closing line) across the bar's long x axis
            floor + 2 * bar.rest_height_m,
        )
        return GraspPlan(index, seed, study, [bar], target, location, True)
    scene = random_scene(objects, rng, obj, clutter=obj is None)
    candidate, top = _perceive(scene, gripper, rng)
    if candidate is None:  # nothing passed the height pattern: grasp at a random spot
        x, y = scene[0].x_m + rng.normal(0, 0.02), scene[0].y_m + rng.normal(0, 0.02)
        random_target = Target(x, y, float(rng.uniform(0, math.pi)), top)
        return GraspPlan(index, seed, study, scene, random_target, -1, False)
    # The grasped-at object is the one nearest the candidate; it goes first in the scene.
    nearest = min(scene, key=lambda o: math.hypot(o.x_m - candidate.x_m, o.y_m - candidate.y_m))
    scene = [nearest] + [o for o in scene if o is not nearest]
    # A candidate's yaw is the closing direction; the fingers close along the palm's y axis.
    yaw = candidate.yaw_rad - math.pi / 2
    return GraspPlan(
        index, seed, study, scene, Target(candidate.x_m, candidate.y_m, yaw, top), -1, True
    )


def _perceive(
    scene: list[PlacedObject], gripper: SoftGripperSpec, rng: np.random.Generator
) -> tuple[GraspCandidate | None, float]:
    """Depth image of the tray (only group-0 geoms: the gripper is never in view), height
    map, candidates."""
    from graspkit.world.backend import MujocoWorld
    from graspkit.world.camera import depth_points

    world = MujocoWorld(
        compose(
            "graspkit-soft-skin-perception",
            [TRAY, PlacedObjects(scene, base_z_m=TRAY.floor_z_m, torsion_m=TORSION_M)],
        )
    )
    groups = np.zeros(6, dtype=np.uint8)
    groups[0] = 1
    points = depth_points(DepthCamera(), world.model, world.data, rng, geomgroup=groups)
    hmap = height_map(points, TRAY.center_xy_m, TRAY.floor_z_m)
    found = sample_candidates(
        hmap, rng, 1, gripper.opening_m, gripper.finger_width_m, CANDIDATE_THRESHOLD_M, 2000
    )
    top = TRAY.floor_z_m + float(np.nanmax(hmap.heights_m))
    if not found:
        return None, top
    c = found[0]
    local = float(
        np.nanmax(hmap.at(c.x_m + np.array([-0.01, 0, 0.01]), c.y_m + np.array([-0.01, 0, 0.01])))
    )
    return c, TRAY.floor_z_m + local
