"""The simulated world: scenes composed from parts as MJCF, the MuJoCo backend, depth images.

Only this package (and snapshot rendering) imports MuJoCo; everything above it sees truth
snapshots and sensor readings.
"""

from graspkit.world.mjcf import Mjcf, TruthChannel, mjcf_number, mjcf_vector
from graspkit.world.parts.base import Drive, ScenePart
from graspkit.world.scene import PhysicsOptions, Scene, compose

__all__ = [
    "Drive",
    "Mjcf",
    "PhysicsOptions",
    "Scene",
    "ScenePart",
    "TruthChannel",
    "compose",
    "mjcf_number",
    "mjcf_vector",
]
