"""The simulated world: MJCF built from code, the MuJoCo backend and the jaw drive."""

from graspkit.world.backend import MujocoWorld, truth_columns
from graspkit.world.drive import JawDrive
from graspkit.world.flesh import FleshChain, flesh_chain
from graspkit.world.gripper import JawDriveSpec, ParallelGripperSpec
from graspkit.world.scene import (
    MOUNT_SERVO,
    TRUTH_SENSORS,
    ObjectPose,
    SceneOptions,
    build_scene_xml,
)

__all__ = [
    "MOUNT_SERVO",
    "TRUTH_SENSORS",
    "FleshChain",
    "JawDrive",
    "JawDriveSpec",
    "MujocoWorld",
    "ObjectPose",
    "ParallelGripperSpec",
    "SceneOptions",
    "build_scene_xml",
    "flesh_chain",
    "truth_columns",
]
