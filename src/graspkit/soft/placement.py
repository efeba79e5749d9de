"""Random scenes for the campaign: which object, where, how it lies (seed 004, sec. VI)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from importlib import resources
from types import MappingProxyType

import numpy as np

from graspkit.catalog import Catalog, ObjectSpec, parse_catalog
from graspkit.world.parts import PlacedObject, Tray

__all__ = ["CAMPAIGN_WEIGHTS", "TRAY", "campaign_objects", "place", "random_scene"]

TRAY = Tray()
"""Seed 004's tray on its scale (sec. IV)."""

# seed 004, sec. VI: "75 % of the grasps have been recorded on 10 objects". The first ten
# share 75 %, the rest 25 % (relative weights assumed).
CAMPAIGN_WEIGHTS: Mapping[str, float] = MappingProxyType(
    {
        "wood_cube": 1.0,
        "wood_bar": 1.0,
        "wooden_peg": 1.0,
        "plastic_ball": 1.0,
        "plastic_cylinder": 1.0,
        "lip_balm": 1.0,
        "plastic_box": 1.0,
        "grape": 1.0,
        "foam_ball": 1.0,
        "rubber_disc": 1.0,
        "figurine": 1.1,
        "sponge": 1.1,
        "wood_cylinder": 1.133,
    }
)
MARGIN_M = 0.035  # assumed: objects stay this far from the tray walls
CLUTTER_PROBABILITY = 0.3  # assumed: a second object lies in the tray


def campaign_objects() -> Catalog:
    """The campaign's objects (``graspkit/soft/objects.toml``)."""
    text = resources.files("graspkit.soft").joinpath("objects.toml").read_text("utf-8")
    return Catalog(parse_catalog(text, origin="soft-skin objects"))


def place(spec: ObjectSpec, x: float, y: float, yaw: float, lying: bool) -> PlacedObject:
    """An object at (x, y) turned by ``yaw``; a cylinder may lie on its side."""
    half_yaw = yaw / 2
    qz = (math.cos(half_yaw), 0.0, 0.0, math.sin(half_yaw))
    if lying and spec.shape == "cylinder":
        qx = (math.cos(math.pi / 4), math.sin(math.pi / 4), 0.0, 0.0)  # axis along y, then yaw
        return PlacedObject(spec, x, y, _multiply(qz, qx), spec.size_m[0])
    return PlacedObject(spec, x, y, qz, spec.half_height_m)


def random_scene(
    objects: Catalog, rng: np.random.Generator, obj: ObjectSpec | None = None, clutter: bool = True
) -> list[PlacedObject]:
    """The object to grasp first (``obj`` or a weighted draw), maybe one more as clutter;
    random poses in the tray."""
    names = list(CAMPAIGN_WEIGHTS)
    weights = np.array([CAMPAIGN_WEIGHTS[n] for n in names])
    specs = [obj if obj is not None else objects[str(rng.choice(names, p=weights / weights.sum()))]]
    if rng.random() < CLUTTER_PROBABILITY and clutter:
        specs.append(objects[str(rng.choice(names, p=weights / weights.sum()))])
    placed: list[PlacedObject] = []
    for spec in specs:
        for _ in range(20):  # keep clutter apart from the target
            x = TRAY.center_xy_m[0] + rng.uniform(-1, 1) * (TRAY.size_m[0] / 2 - MARGIN_M)
            y = TRAY.center_xy_m[1] + rng.uniform(-1, 1) * (TRAY.size_m[1] / 2 - MARGIN_M)
            if all(math.hypot(x - p.x_m, y - p.y_m) > 0.09 for p in placed):
                break
        placed.append(place(spec, x, y, rng.uniform(0, math.pi), bool(rng.random() < 0.5)))
    return placed


def _multiply(a: tuple[float, ...], b: tuple[float, ...]) -> tuple[float, float, float, float]:
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return (
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    )
