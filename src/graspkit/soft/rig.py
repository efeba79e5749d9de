"""The ``soft-skin`` rig: seed 004's passive soft gripper, its skin and its grasp routine.

It does not share the force-controlled rigs' interface (:class:`graspkit.rigs.Rig`): the SMA
gripper has no force set-point, only open (coils heated) and closed (coils cool, the fingers
relax onto the object). Its episodes are campaign grasps (:mod:`graspkit.soft.campaign`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from graspkit.learn.channels import CHANNELS
from graspkit.soft.gripper import SoftGripperSpec
from graspkit.soft.runner import SoftConfig

__all__ = ["SOFT_SKIN", "SoftRig"]


@dataclass(frozen=True)
class SoftRig:
    """Gripper, skin channels and routine of the soft-skin system.

    Attributes:
        name: Registry name.
        description: One line for listings.
        source: The seed paper.
        gripper: Finger geometry, springs and SMA coils.
        config: The routine's timing.
        channels: The skin's 28 channels, in ``graspkit.learn.CHANNELS`` order.
        controllers: The one routine: open hot, descend, close passively, small lift, lift, shake.
    """

    name: str = "soft-skin"
    description: str = "SMA soft gripper with a 28-channel IMU + pressure skin (seed 004)"
    source: str = "seed 004"
    gripper: SoftGripperSpec = field(default_factory=SoftGripperSpec)
    config: SoftConfig = field(default_factory=SoftConfig)
    channels: tuple[str, ...] = CHANNELS
    controllers: tuple[str, ...] = ("sma-routine",)

    @property
    def sensors(self) -> list[str]:
        """Sensor groups per finger, for listings."""
        return ["l.imu", "l.pressure_1..5", "r.imu", "r.pressure_1..5"]


SOFT_SKIN = SoftRig()
