"""Seed 004's grasp planner: a depth camera over the tray, a height map, sampled candidates.

"A RealSense D435 depth camera is mounted 60 cm above the tray ... the point cloud is cropped to
a 15x30 cm region within the tray. The cropped point cloud is used to calculate a 200x400 height
map of the scene. ... we uniformly sample x-y positions and z axis orientations. Candidates are
rejected if they do not follow a specific height pattern" (seed 004, sec. IV, Fig. 3): two
points between the fingers must stand above a height threshold, the four points where the
fingertips come down must lie below it.

Frames: everything is in the world frame of the MuJoCo model, z up. The crop is axis-aligned:
map rows run along world y (the 15 cm side), columns along world x (the 30 cm side), row 0 and
column 0 at the smallest y and x. A candidate's yaw is the angle of its closing direction (the
line from one fingertip to the other) from world x about world z.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import mujoco
import numpy as np
import numpy.typing as npt
from scipy import ndimage

from graspkit.errors import InvalidValueError

__all__ = [
    "CROP_SHAPE",
    "CROP_SIZE_M",
    "GREEN_FRACTION",
    "DepthCamera",
    "GraspCandidate",
    "HeightMap",
    "accepts",
    "draw_candidates",
    "height_map",
    "pattern_points",
    "sample_candidates",
]

CROP_SIZE_M = (0.15, 0.30)  # seed 004, sec. IV: a 15x30 cm region within the tray
CROP_SHAPE = (200, 400)  # seed 004, sec. IV: a 200x400 height map
GREEN_FRACTION = 0.1  # assumed: Fig. 3B's green points sit close to the centre, here +-10 %
# of the opening, so objects from about 15 mm across are found


@dataclass(frozen=True)
class DepthCamera:
    """A pinhole depth camera with stereo-like noise, rendered by ray casting.

    The depth (along the optical axis) of each pixel has a standard deviation
    ``z**2 * subpixel / (focal_px * baseline_m)``, the RMS error of an active stereo camera, and
    is then quantised to ``depth_unit_m``.

    Attributes:
        position_m: Optical centre in the world frame [m].
        look_at_m: A point on the optical axis [m].
        up: World direction that appears upwards in the image (not parallel to the axis).
        vfov_deg: Vertical field of view [deg].
        width_px: Image width [px].
        height_px: Image height [px].
        baseline_m: Stereo baseline [m].
        subpixel: RMS disparity error [px].
        depth_unit_m: Depth quantum of the output [m].
        min_range_m: Nearest depth that is measured [m].
        max_range_m: Farthest depth that is measured [m].
    """

    position_m: tuple[float, float, float] = (0.0, 0.0, 0.6)  # seed 004, sec. IV: 60 cm above
    look_at_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    up: tuple[float, float, float] = (0.0, 1.0, 0.0)
    vfov_deg: float = 58.0  # assumed: D435 depth field of view 87 x 58 deg
    width_px: int = 424  # assumed: a D435 depth mode, 424 x 240
    height_px: int = 240  # assumed: as width_px
    baseline_m: float = 0.050  # assumed: D435 stereo baseline, 50 mm
    subpixel: float = 0.08  # assumed: typical D400 subpixel RMS in Intel's tuning guide
    depth_unit_m: float = 0.001  # assumed: RealSense SDK default depth unit, 1 mm
    min_range_m: float = 0.105  # assumed: D435 minimum depth at 424 x 240
    max_range_m: float = 3.0  # assumed: D435 ideal range 0.3-3 m

    def __post_init__(self) -> None:
        for name in ("position_m", "look_at_m", "up"):
            value = np.asarray(getattr(self, name), dtype=np.float64)
            if value.shape != (3,) or not np.isfinite(value).all():
                raise InvalidValueError(f"camera.{name}", getattr(self, name), "3 finite numbers")
        if not 0.0 < self.vfov_deg < 180.0:
            raise InvalidValueError("camera.vfov_deg", self.vfov_deg, "an angle in (0, 180) deg")
        for name in ("width_px", "height_px"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise InvalidValueError(f"camera.{name}", value, "a positive integer")
        for name in ("baseline_m", "max_range_m"):
            if not getattr(self, name) > 0:
                raise InvalidValueError(f"camera.{name}", getattr(self, name), "> 0")
        for name in ("subpixel", "depth_unit_m", "min_range_m"):
            if not getattr(self, name) >= 0:
                raise InvalidValueError(f"camera.{name}", getattr(self, name), ">= 0")
        if not self.min_range_m < self.max_range_m:
            raise InvalidValueError(
                "camera.min_range_m", self.min_range_m, f"< max_range_m={self.max_range_m}"
            )
        axis = np.subtract(self.look_at_m, self.position_m)
        if not np.linalg.norm(axis) > 0:
            raise InvalidValueError("camera.look_at_m", self.look_at_m, "a point off the centre")
        if np.linalg.norm(np.cross(axis, self.up)) < 1e-9 * np.linalg.norm(axis):
            raise InvalidValueError("camera.up", self.up, "a direction not along the optical axis")

    @cached_property
    def focal_px(self) -> float:
        """Focal length in [px]."""
        return 0.5 * self.height_px / math.tan(math.radians(self.vfov_deg) / 2.0)

    @cached_property
    def rotation(self) -> np.ndarray:
        """Columns: image right, image down and optical axis in the world frame, shape (3, 3)."""
        forward = np.subtract(self.look_at_m, self.position_m).astype(np.float64)
        forward /= np.linalg.norm(forward)
        right = np.cross(forward, self.up)
        right /= np.linalg.norm(right)
        down = np.cross(forward, right)
        rot = np.column_stack([right, down, forward])
        rot.setflags(write=False)
        return rot

    @cached_property
    def ray_directions(self) -> np.ndarray:
        """Unit ray of each pixel in the world frame, row-major, shape (height * width, 3)."""
        u = (np.arange(self.width_px) + 0.5 - 0.5 * self.width_px) / self.focal_px
        v = (np.arange(self.height_px) + 0.5 - 0.5 * self.height_px) / self.focal_px
        uu, vv = np.meshgrid(u, v)
        camera = np.stack([uu.ravel(), vv.ravel(), np.ones(uu.size)], axis=1)
        rays: np.ndarray = camera @ self.rotation.T
        rays /= np.linalg.norm(rays, axis=1, keepdims=True)
        rays.setflags(write=False)
        return rays

    def depth_std_m(self, depth_m: npt.ArrayLike) -> np.ndarray:
        """Standard deviation of the measured depth in [m] at a true depth in [m]."""
        z = np.asarray(depth_m, dtype=np.float64)
        return z**2 * self.subpixel / (self.focal_px * self.baseline_m)

    def points(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        rng: np.random.Generator,
        exclude_body: int = -1,
        geomgroup: npt.ArrayLike | None = None,
    ) -> np.ndarray:
        """The point cloud of one depth frame, in the world frame.

        One ray per pixel (``mujoco.mj_multiRay``) against the geoms mj_ray sees (visible ones,
        static included); the caller has run ``mj_forward``. Pixels whose depth falls outside
        ``[min_range_m, max_range_m]`` are dropped, like a D435's invalid (zero) pixels.

        Args:
            model: The model.
            data: Its data, forwarded.
            rng: Source of the depth noise.
            exclude_body: Body whose geoms the rays pass through (e.g. the arm), -1 for none.
            geomgroup: Six 0/1 flags, the geom groups seen; None sees all groups.

        Returns:
            The measured points, shape (N, 3) [m], N <= width_px * height_px.
        """
        rays = self.ray_directions
        n = rays.shape[0]
        groups = None
        if geomgroup is not None:
            groups = np.asarray(geomgroup, dtype=np.uint8)
            if groups.shape != (6,):
                raise InvalidValueError("geomgroup", groups.tolist(), "six 0/1 flags")
        origin = np.asarray(self.position_m, dtype=np.float64)
        geomid = np.empty(n, dtype=np.int32)
        dist = np.empty(n, dtype=np.float64)
        cos = rays @ self.rotation[:, 2]  # ray length per unit of depth
        cutoff = self.max_range_m / float(cos.min())
        flat_rays = rays.ravel()
        mujoco.mj_multiRay(
            model,
            data,
            origin,
            flat_rays,
            groups,
            True,
            exclude_body,
            geomid,
            dist,
            None,
            n,
            cutoff,
        )
        hit = geomid >= 0
        depth = dist[hit] * cos[hit]
        depth = depth + self.depth_std_m(depth) * rng.standard_normal(depth.size)
        if self.depth_unit_m > 0:
            depth = np.rint(depth / self.depth_unit_m) * self.depth_unit_m
        valid = (depth >= self.min_range_m) & (depth <= self.max_range_m)
        ranges = depth[valid] / cos[hit][valid]
        cloud: np.ndarray = origin + ranges[:, None] * rays[hit][valid]
        return cloud


@dataclass(frozen=True, eq=False)
class HeightMap:
    """Heights above the tray surface on an axis-aligned grid (rows along y, columns along x).

    Attributes:
        heights_m: Height of each cell above the tray surface, shape (rows, cols) [m].
        origin_xy_m: World (x, y) of the grid's outer corner at row 0, column 0 [m].
        cell_m: Cell size (along y, along x) [m].
        observed: Which cells held at least one point (the others were filled), (rows, cols).
    """

    heights_m: np.ndarray
    origin_xy_m: tuple[float, float]
    cell_m: tuple[float, float]
    observed: np.ndarray

    def __post_init__(self) -> None:
        heights = np.array(self.heights_m, dtype=np.float64)
        if heights.ndim != 2 or 0 in heights.shape:
            raise InvalidValueError("heightmap.heights_m", heights.shape, "a non-empty 2-D grid")
        observed = np.array(self.observed, dtype=bool)
        if observed.shape != heights.shape:
            raise InvalidValueError("heightmap.observed", observed.shape, f"{heights.shape}")
        if len(self.cell_m) != 2 or not all(c > 0 for c in self.cell_m):
            raise InvalidValueError("heightmap.cell_m", self.cell_m, "two positive sizes [m]")
        if len(self.origin_xy_m) != 2 or not all(map(math.isfinite, self.origin_xy_m)):
            raise InvalidValueError("heightmap.origin_xy_m", self.origin_xy_m, "finite (x, y)")
        heights.setflags(write=False)
        observed.setflags(write=False)
        object.__setattr__(self, "heights_m", heights)
        object.__setattr__(self, "observed", observed)
        object.__setattr__(self, "origin_xy_m", tuple(map(float, self.origin_xy_m)))
        object.__setattr__(self, "cell_m", tuple(map(float, self.cell_m)))

    @classmethod
    def flat(
        cls,
        center_xy_m: tuple[float, float] = (0.0, 0.0),
        size_m: tuple[float, float] = CROP_SIZE_M,
        shape: tuple[int, int] = CROP_SHAPE,
    ) -> HeightMap:
        """An empty tray (all heights 0), to paint synthetic objects on with :meth:`with_box`."""
        cell = (size_m[0] / shape[0], size_m[1] / shape[1])
        origin = (center_xy_m[0] - size_m[1] / 2, center_xy_m[1] - size_m[0] / 2)
        return cls(np.zeros(shape), origin, cell, np.ones(shape, dtype=bool))

    @property
    def shape(self) -> tuple[int, int]:
        """Rows and columns."""
        rows, cols = self.heights_m.shape
        return int(rows), int(cols)

    @property
    def extent_m(self) -> tuple[float, float, float, float]:
        """``(x_min, x_max, y_min, y_max)`` of the grid [m]."""
        x0, y0 = self.origin_xy_m
        rows, cols = self.shape
        return x0, x0 + cols * self.cell_m[1], y0, y0 + rows * self.cell_m[0]

    def cell_centers(self) -> tuple[np.ndarray, np.ndarray]:
        """World x of each column and y of each row, shapes (cols,) and (rows,) [m]."""
        rows, cols = self.shape
        x = self.origin_xy_m[0] + (np.arange(cols) + 0.5) * self.cell_m[1]
        y = self.origin_xy_m[1] + (np.arange(rows) + 0.5) * self.cell_m[0]
        return x, y

    def at(self, x_m: npt.ArrayLike, y_m: npt.ArrayLike) -> np.ndarray:
        """Bilinear height between cell centres at world points [m]; NaN outside the grid.

        Within half a cell of the border the nearest edge cells are used.
        """
        x = np.asarray(x_m, dtype=np.float64)
        y = np.asarray(y_m, dtype=np.float64)
        x_min, x_max, y_min, y_max = self.extent_m
        inside = (x >= x_min) & (x <= x_max) & (y >= y_min) & (y <= y_max)
        rows, cols = self.shape
        u = np.clip((x - x_min) / self.cell_m[1] - 0.5, 0.0, cols - 1.0)
        v = np.clip((y - y_min) / self.cell_m[0] - 0.5, 0.0, rows - 1.0)
        u = np.where(inside, u, 0.0)
        v = np.where(inside, v, 0.0)
        j0 = np.minimum(np.floor(u).astype(np.intp), max(cols - 2, 0))
        i0 = np.minimum(np.floor(v).astype(np.intp), max(rows - 2, 0))
        j1, i1 = np.minimum(j0 + 1, cols - 1), np.minimum(i0 + 1, rows - 1)
        fu, fv = u - j0, v - i0
        h = self.heights_m
        top = h[i0, j0] * (1 - fu) + h[i0, j1] * fu
        bottom = h[i1, j0] * (1 - fu) + h[i1, j1] * fu
        return np.where(inside, top * (1 - fv) + bottom * fv, np.nan)

    def mask(self, threshold_m: float) -> np.ndarray:
        """Cells above a height threshold, the objects with the tray segmented out."""
        return self.heights_m > threshold_m

    def with_box(
        self, center_xy_m: tuple[float, float], size_xy_m: tuple[float, float], height_m: float
    ) -> HeightMap:
        """A copy with an axis-aligned box raised to ``height_m`` (for synthetic scenes) [m]."""
        x, y = self.cell_centers()
        in_x = np.abs(x - center_xy_m[0]) <= size_xy_m[0] / 2
        in_y = np.abs(y - center_xy_m[1]) <= size_xy_m[1] / 2
        heights = np.where(in_y[:, None] & in_x[None, :], height_m, self.heights_m)
        return HeightMap(heights, self.origin_xy_m, self.cell_m, self.observed)

    def to_image(self, max_height_m: float | None = None) -> np.ndarray:
        """An 8-bit grey image, +y up (row 0 is the largest y): 0 at the tray, 255 at the top.

        Args:
            max_height_m: Height shown as white [m]; None uses the map's maximum.
        """
        top = float(self.heights_m.max()) if max_height_m is None else max_height_m
        scale = 255.0 / top if top > 0 else 0.0
        grey = np.clip(self.heights_m * scale, 0.0, 255.0)
        return np.rint(grey[::-1]).astype(np.uint8)


def height_map(
    points: npt.ArrayLike,
    tray_center_xy: tuple[float, float],
    tray_surface_z: float,
    size_m: tuple[float, float] = CROP_SIZE_M,
    shape: tuple[int, int] = CROP_SHAPE,
) -> HeightMap:
    """Crop a point cloud to the tray region and grid it (seed 004, sec. IV).

    Each cell gets the highest point that falls into it, as height above the tray surface
    (noise can make it slightly negative; it is not clipped). Cells without a point (the grid is
    finer than a 424 x 240 cloud at 60 cm: about 7 % of cells hold a point) take the height of
    the nearest observed cell, so the occlusion shadow beside an object (a few mm wide) takes the
    object's top height, the cautious side for the fingertips. With no point in the region at
    all the map is 0 (empty tray). :attr:`HeightMap.observed` tells measured and filled apart.

    Args:
        points: World points, shape (N, 3) [m].
        tray_center_xy: World (x, y) of the crop centre [m].
        tray_surface_z: World z of the tray's floor [m].
        size_m: Crop size (along y, along x) [m].
        shape: Grid (rows along y, cols along x).
    """
    cloud = np.asarray(points, dtype=np.float64)
    if cloud.ndim != 2 or cloud.shape[1] != 3:
        raise InvalidValueError("points", cloud.shape, "shape (N, 3)")
    if len(size_m) != 2 or not all(s > 0 for s in size_m):
        raise InvalidValueError("size_m", size_m, "two positive sizes [m]")
    if len(shape) != 2 or not all(isinstance(s, int) and s > 0 for s in shape):
        raise InvalidValueError("shape", shape, "two positive integers")
    cell = (size_m[0] / shape[0], size_m[1] / shape[1])
    origin = (tray_center_xy[0] - size_m[1] / 2, tray_center_xy[1] - size_m[0] / 2)
    finite = np.isfinite(cloud).all(axis=1)
    cloud = cloud[finite]
    col = np.floor((cloud[:, 0] - origin[0]) / cell[1]).astype(np.intp)
    row = np.floor((cloud[:, 1] - origin[1]) / cell[0]).astype(np.intp)
    keep = (row >= 0) & (row < shape[0]) & (col >= 0) & (col < shape[1])
    flat = row[keep] * shape[1] + col[keep]
    heights = np.full(shape[0] * shape[1], -np.inf)
    np.maximum.at(heights, flat, cloud[keep, 2] - tray_surface_z)
    grid = heights.reshape(shape)
    observed = np.isfinite(grid)
    if not observed.any():
        grid = np.zeros(shape)
    elif not observed.all():
        nearest = ndimage.distance_transform_edt(
            ~observed, sampling=cell, return_distances=False, return_indices=True
        )
        grid = grid[nearest[0], nearest[1]]
    return HeightMap(grid, origin, cell, observed)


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
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    return out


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
