"""graspkit: adaptive grasping of fragile objects.

A MuJoCo world in which every sensor goes through its transduction chain, controllers see
only calibrated readings, and every episode leaves a columnar trace.
"""

import os

# Headless rendering by default (software EGL); a user's own MUJOCO_GL wins.
os.environ.setdefault("MUJOCO_GL", "egl")

__version__ = "0.1.0"

__all__ = ["__version__"]
