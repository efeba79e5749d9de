"""Headless snapshot of a scene (MuJoCo's renderer; MUJOCO_GL=egl without a screen)."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

from graspkit.errors import GraspkitError

__all__ = ["render_snapshot"]


def render_snapshot(
    scene_xml: str,
    qpos: np.ndarray | None,
    path: str | Path,
    width: int = 640,
    height: int = 480,
) -> Path:
    """Render a state of a scene (its initial state if ``qpos`` is None) from the ``front``
    camera as a PNG.

    Raises:
        GraspkitError: No OpenGL context could be made (set ``MUJOCO_GL=egl`` or ``osmesa``).
    """
    model = mujoco.MjModel.from_xml_string(scene_xml)
    data = mujoco.MjData(model)
    if qpos is not None:
        data.qpos[:] = qpos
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
