"""Height maps from point clouds (seed 004, sec. IV): crop, grid, fill the occlusion shadows.

Frames: the world frame, z up. The crop is axis-aligned: map rows run along world y (the 15 cm
side of seed 004's tray), columns along world x (the 30 cm side), row 0 and column 0 at the
smallest y and x.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from graspkit.errors import InvalidValueError

__all__ = ["CROP_SHAPE", "CROP_SIZE_M", "HeightMap", "height_map"]

CROP_SIZE_M = (0.15, 0.30)  # seed 004, sec. IV: a 15x30 cm region within the tray
CROP_SHAPE = (200, 400)  # seed 004, sec. IV: a 200x400 height map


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
        from scipy import ndimage

        nearest = ndimage.distance_transform_edt(
            ~observed, sampling=cell, return_distances=False, return_indices=True
        )
        grid = grid[nearest[0], nearest[1]]
    return HeightMap(grid, origin, cell, observed)
