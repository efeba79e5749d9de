"""End effectors as scene parts: the parallel jaws of seed 001, the soft SMA gripper of seed 004."""

from graspkit.world.grippers.parallel import JawMotor, ParallelGripperSpec, ParallelJaws
from graspkit.world.grippers.soft_sma import SmaCoils, SmaFingers, SoftGripperSpec

__all__ = [
    "JawMotor",
    "ParallelGripperSpec",
    "ParallelJaws",
    "SmaCoils",
    "SmaFingers",
    "SoftGripperSpec",
]
