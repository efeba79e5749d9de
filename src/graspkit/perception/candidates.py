"""Top-down grasp candidates from a height map by uniform sampling and a height pattern.

"we uniformly sample x-y positions and z axis orientations. Candidates are rejected if they do
not follow a specific height pattern" (seed 004, sec. IV, Fig. 3): two points between the
fingers must stand above a height threshold, the four points where the fingertips come down
must lie below it. A candidate's yaw is the angle of its closing direction (the line from one
fingertip to the other) from world x about world z.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from graspkit.errors import InvalidValueError
from graspkit.perception.heightmap import HeightMap
from graspkit.trace.atomic import atomic_file

__all__ = [
    "GREEN_FRACTION",
    "GraspCandidate",
    "accepts",
    "draw_candidates",
    "pattern_points",
    "sample_candidates",
]

GREEN_FRACTION = 0.1  # assumed: Fig. 3B's green points sit close to the centre, here +-10 %
# of the opening, so objects from about 15 mm across are found


@dataclass(frozen=True)
class GraspCandidate:
    """A top-down grasp: where the gripper's centre goes and how it is turned.

    Attributes:
        x_m: World x of the grasp centre [m].
        y_m: World y of the grasp centre [m].
        yaw_rad: Angle of the closing direction from world x about z, in [0, pi) [rad].
    """

    x_m: float
    y_m: float
    yaw_rad: float


def pattern_points(
    candidate: GraspCandidate, opening_m: float, finger_width_m: float
) -> tuple[np.ndarray, np.ndarray]:
    """The height-pattern points of a candidate (seed 004, Fig. 3B).

    Green: on the closing line, :data:`GREEN_FRACTION` of the opening either side of the centre
    (between the fingers, on the object). Red: the corners of the two fingertip footprints,
    half the opening either side along the closing line and half a finger width either side
    across it.

    Args:
        candidate: The grasp.
        opening_m: Distance between the open fingertips [m].
        finger_width_m: Width of a fingertip across the closing line [m].

    Returns:
        ``(green, red)``: world (x, y) of shape (2, 2) and (4, 2) [m].
    """
    green, red = _pattern(
        np.array([candidate.x_m]),
        np.array([candidate.y_m]),
        np.array([candidate.yaw_rad]),
        opening_m,
        finger_width_m,
    )
    return green[0], red[0]


def accepts(
    hmap: HeightMap,
    candidate: GraspCandidate,
    opening_m: float,
    finger_width_m: float,
    threshold_m: float,
) -> bool:
    """Whether a candidate follows the height pattern: green points above ``threshold_m``, red
    points below it [m]; a point off the map fails (the map cannot vouch for it)."""
    green, red = pattern_points(candidate, opening_m, finger_width_m)
    green_h, red_h = hmap.at(green[:, 0], green[:, 1]), hmap.at(red[:, 0], red[:, 1])
    return bool(np.all(green_h > threshold_m) and np.all(red_h < threshold_m))


def sample_candidates(
    hmap: HeightMap,
    rng: np.random.Generator,
    n: int,
    opening_m: float,
    finger_width_m: float,
    threshold_m: float,
    max_tries: int = 10_000,
) -> list[GraspCandidate]:
    """Sample grasps uniformly and keep those that follow the height pattern (seed 004, sec. IV).

    ``max_tries`` candidates are drawn at once (x, y uniform over the map, yaw uniform in
    [0, pi), the gripper being symmetric) and the first ``n`` accepted are returned, so the result
    may be shorter than ``n`` (empty on an empty tray).

    Args:
        hmap: The height map.
        rng: Source of the samples.
        n: Candidates wanted.
        opening_m: Distance between the open fingertips [m].
        finger_width_m: Width of a fingertip across the closing line [m].
        threshold_m: Height threshold of the pattern [m].
        max_tries: Candidates drawn.
    """
    for name, count in (("n", n), ("max_tries", max_tries)):
        if isinstance(count, bool) or not isinstance(count, int) or count < 0:
            raise InvalidValueError(name, count, "a non-negative integer")
    _check_pattern(opening_m, finger_width_m, threshold_m)
    x_min, x_max, y_min, y_max = hmap.extent_m
    x = rng.uniform(x_min, x_max, max_tries)
    y = rng.uniform(y_min, y_max, max_tries)
    yaw = rng.uniform(0.0, math.pi, max_tries)
    green, red = _pattern(x, y, yaw, opening_m, finger_width_m)
    green_ok = (hmap.at(green[..., 0], green[..., 1]) > threshold_m).all(axis=1)
    red_ok = (hmap.at(red[..., 0], red[..., 1]) < threshold_m).all(axis=1)
    chosen = np.flatnonzero(green_ok & red_ok)[:n]
    return [GraspCandidate(float(x[i]), float(y[i]), float(yaw[i])) for i in chosen]


def draw_candidates(
    hmap: HeightMap,
    candidates: Sequence[GraspCandidate],
    path: str | Path,
    opening_m: float,
    finger_width_m: float,
    threshold_m: float | None = None,
) -> Path:
    """Write the height map with the candidates' pattern points as a PNG, like seed 004 Fig. 3B.

    Args:
        hmap: The height map.
        candidates: Grasps to mark (green and red points, a line across the fingers).
        path: Output file.
        opening_m: Distance between the open fingertips [m].
        finger_width_m: Width of a fingertip across the closing line [m].
        threshold_m: If given, outline the cells above it (the segmented objects) [m].
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    out = Path(path)
    fig = Figure(figsize=(8, 4.6), constrained_layout=True)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    x_min, x_max, y_min, y_max = hmap.extent_m
    image = ax.imshow(
        hmap.heights_m * 1e3,
        origin="lower",
        extent=(x_min, x_max, y_min, y_max),
        cmap="viridis",
        interpolation="nearest",
    )
    fig.colorbar(image, ax=ax, label="height above tray [mm]", shrink=0.8)
    if threshold_m is not None:
        x, y = hmap.cell_centers()
        ax.contour(x, y, hmap.heights_m, levels=[threshold_m], colors="white", linewidths=0.6)
    for candidate in candidates:
        green, red = pattern_points(candidate, opening_m, finger_width_m)
        tips = red.reshape(2, 2, 2).mean(axis=1)
        ax.plot(tips[:, 0], tips[:, 1], color="white", lw=0.8, alpha=0.8)
        ax.scatter(green[:, 0], green[:, 1], s=10, color="lime", zorder=3)
        ax.scatter(red[:, 0], red[:, 1], s=10, color="red", zorder=3)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"height map and {len(candidates)} grasp candidates")
    ax.set_aspect("equal")
    return atomic_file(out, lambda tmp: fig.savefig(tmp, format="png", dpi=120))


def _check_pattern(opening_m: float, finger_width_m: float, threshold_m: float) -> None:
    if not (math.isfinite(opening_m) and opening_m > 0):
        raise InvalidValueError("opening_m", opening_m, "a positive length [m]")
    if not (math.isfinite(finger_width_m) and finger_width_m >= 0):
        raise InvalidValueError("finger_width_m", finger_width_m, "a non-negative length [m]")
    if not math.isfinite(threshold_m):
        raise InvalidValueError("threshold_m", threshold_m, "a finite height [m]")


def _pattern(
    x: np.ndarray, y: np.ndarray, yaw: np.ndarray, opening_m: float, finger_width_m: float
) -> tuple[np.ndarray, np.ndarray]:
    """Green (k, 2, 2) and red (k, 4, 2) points of k candidates."""
    _check_pattern(opening_m, finger_width_m, 0.0)
    close = np.stack([np.cos(yaw), np.sin(yaw)], axis=1)  # (k, 2), fingertip to fingertip
    across = np.stack([-np.sin(yaw), np.cos(yaw)], axis=1)
    center = np.stack([x, y], axis=1)
    along_g = np.array([-GREEN_FRACTION, GREEN_FRACTION]) * opening_m
    green = center[:, None, :] + along_g[None, :, None] * close[:, None, :]
    along_r = np.array([-0.5, -0.5, 0.5, 0.5]) * opening_m
    side_r = np.array([-0.5, 0.5, -0.5, 0.5]) * finger_width_m
    red = (
        center[:, None, :]
        + along_r[None, :, None] * close[:, None, :]
        + side_r[None, :, None] * across[:, None, :]
    )
    return green, red
