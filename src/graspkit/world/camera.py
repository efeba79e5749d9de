"""Depth images from the scene: one ray per pixel of a depth camera, cast by MuJoCo."""

from __future__ import annotations

import mujoco
import numpy as np
import numpy.typing as npt

from graspkit.errors import InvalidValueError
from graspkit.sensors.depth_camera import DepthCamera

__all__ = ["depth_points", "true_ranges"]


def true_ranges(
    camera: DepthCamera,
    model: mujoco.MjModel,
    data: mujoco.MjData,
    geomgroup: npt.ArrayLike | None = None,
    exclude_body: int = -1,
) -> np.ndarray:
    """Distance along each pixel's ray to the first geom it hits (``mujoco.mj_multiRay``).

    The rays see the geoms mj_ray sees (visible ones, static included); the caller has run
    ``mj_forward``.

    Args:
        camera: The camera's pose and pixels.
        model: The model.
        data: Its data, forwarded.
        geomgroup: Six 0/1 flags, the geom groups seen; None sees all groups.
        exclude_body: Body whose geoms the rays pass through (e.g. the arm), -1 for none.

    Returns:
        Ranges in [m], shape (pixels,), NaN where a ray hits nothing within the camera's range.
    """
    rays = camera.ray_directions
    n = rays.shape[0]
    groups = None
    if geomgroup is not None:
        groups = np.asarray(geomgroup, dtype=np.uint8)
        if groups.shape != (6,):
            raise InvalidValueError("geomgroup", groups.tolist(), "six 0/1 flags")
    origin = np.asarray(camera.position_m, dtype=np.float64)
    geomid = np.empty(n, dtype=np.int32)
    dist = np.empty(n, dtype=np.float64)
    mujoco.mj_multiRay(
        model,
        data,
        origin,
        rays.ravel(),
        groups,
        True,
        exclude_body,
        geomid,
        dist,
        None,
        n,
        camera.max_ray_m,
    )
    return np.where(geomid >= 0, dist, np.nan)


def depth_points(
    camera: DepthCamera,
    model: mujoco.MjModel,
    data: mujoco.MjData,
    rng: np.random.Generator,
    geomgroup: npt.ArrayLike | None = None,
    exclude_body: int = -1,
) -> np.ndarray:
    """One depth frame of the scene as the camera reports it: a point cloud, shape (N, 3) [m]."""
    return camera.measure(true_ranges(camera, model, data, geomgroup, exclude_body), rng)
