"""Headless snapshot of the scene (MuJoCo's renderer; MUJOCO_GL=egl without a screen)."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

from graspkit.episode.runner import EpisodeResult
from graspkit.errors import GraspkitError

__all__ = ["render_snapshot"]


def render_snapshot(
    result: EpisodeResult, path: str | Path, width: int = 640, height: int = 480
) -> Path:
    """Render the state saved at the end of the lift (or the last state) from the front camera.

    Raises:
        GraspkitError: No OpenGL context could be made (set ``MUJOCO_GL=egl`` or ``osmesa``).
    """
    model = mujoco.MjModel.from_xml_string(result.scene_xml)
    data = mujoco.MjData(model)
    if result.snapshot_qpos is not None:
        data.qpos[:] = result.snapshot_qpos
    mujoco.mj_forward(model, data)
    try:
        renderer = mujoco.Renderer(model, height, width)
    except Exception as err:  # the GL back-ends raise several unrelated types
        raise GraspkitError(
            f"cannot render headless ({err}); install EGL (make system-deps) "
            "or set MUJOCO_GL=osmesa"
        ) from None
    try:
        renderer.update_scene(data, camera="front")
        pixels = np.asarray(renderer.render())
    finally:
        renderer.close()
    import matplotlib.image as mpimg

    out = Path(path)
    mpimg.imsave(out, pixels)
    return out
