"""A Cartesian carriage with a wrist: the end effector's mount, on position servos.

Three slides (x, y, z, the arm's end point) and a wrist hinge carry the gripper; each joint is
held by a position servo (``mount`` group: channels x, y, z, set-points in [m] from the start
position; ``wrist`` group: channel ``angle`` in [rad]). Their damping is applied explicitly
(see :meth:`graspkit.world.parts.base.ScenePart.damping`).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from graspkit.control.command import Command, JointTargets
from graspkit.errors import InvalidValueError, UnknownNameError
from graspkit.world.mjcf import Mjcf
from graspkit.world.mjcf import mjcf_number as _f
from graspkit.world.mjcf import mjcf_vector as _v
from graspkit.world.parts.base import Drive

if TYPE_CHECKING:
    from graspkit.world.backend import MujocoWorld

__all__ = ["CarriageMount", "PositionServos", "ServoJoint"]


class PositionServos:
    """The drive of a group of position-servo actuators: each channel's control is its
    set-point less an offset (the joint's position in the set-points' frame at its zero).

    Args:
        group: Actuator group name.
        actuators: Channel -> actuator name, in channel order.
        offset_body: For set-points in the world frame: the body whose compiled position (x,
            y, z for channels ``x``, ``y``, ``z``) is each joint's zero. None: set-points are
            the joint positions.
        initial: Set-points at the start (default: where the joints are).
    """

    def __init__(
        self,
        group: str,
        actuators: Mapping[str, str],
        offset_body: str | None = None,
        initial: Mapping[str, float] | None = None,
    ) -> None:
        self._group = group
        self._actuators = dict(actuators)
        self._offset_body = offset_body
        self._offsets = dict.fromkeys(actuators, 0.0)
        # set-points as given, not recomputed from the controls (no round trip through floats)
        self._held: dict[str, float] = dict(initial or {})
        self._index: dict[str, int] = {}
        self._ctrl: np.ndarray | None = None

    @property
    def group(self) -> str:
        """Actuator group name."""
        return self._group

    @property
    def channels(self) -> tuple[str, ...]:
        """The set-point channels."""
        return tuple(self._actuators)

    def bind(self, world: MujocoWorld) -> None:
        """Find the actuators (and the offset body's compiled position)."""
        self._index = {c: world.actuator_id(a) for c, a in self._actuators.items()}
        self._ctrl = world.data.ctrl
        if self._offset_body is not None:
            position = world.model.body_pos[world.body_id(self._offset_body)]
            for axis, value in zip("xyz", position, strict=True):
                if axis in self._offsets:
                    self._offsets[axis] = float(value)

    def command(self, command: Command) -> None:
        """Take ``JointTargets``, one set-point per channel."""
        if not isinstance(command, JointTargets) or len(command.positions) != len(self._actuators):
            raise InvalidValueError(
                f"{self._group} command",
                command,
                f"JointTargets of {len(self._actuators)} positions",
            )
        for channel, position in zip(self._index, command.positions, strict=True):
            self.hold(channel, position)

    def control_index(self, channel: str) -> int:
        """The actuator of a channel."""
        try:
            return self._index[channel]
        except KeyError:
            raise UnknownNameError(f"{self._group} channel", channel, self._actuators) from None

    def offset(self, channel: str) -> float:
        """The channel's offset."""
        self.control_index(channel)
        return self._offsets[channel]

    def setpoint(self, channel: str) -> float:
        """The set-point last held, or the control plus the offset."""
        j = self.control_index(channel)
        if channel in self._held:
            return self._held[channel]
        assert self._ctrl is not None
        return float(self._ctrl[j]) + self._offsets[channel]

    def hold(self, channel: str, value: float) -> None:
        """Set the channel's set-point."""
        j = self.control_index(channel)
        assert self._ctrl is not None
        self._held[channel] = value
        self._ctrl[j] = value - self._offsets[channel]

    @property
    def law(self) -> Callable[[], None] | None:
        """None: a position servo is MuJoCo's own."""
        return None

    def tracks(self, steps: int) -> Sequence[tuple[int, list[float]]]:
        """None: nothing open-loop."""
        return ()

    def advance(self, steps: int) -> None:
        """Nothing to advance."""

    def columns(self) -> Mapping[str, np.ndarray]:
        """None."""
        return {}

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {"drive": "position servos", "actuators": dict(self._actuators)}


@dataclass(frozen=True)
class ServoJoint:
    """Stiffness and explicit damping of one mount servo, in SI units (N/m and N s/m for the
    slides, N m/rad and N m s/rad for the wrist)."""

    kp: float
    damping: float


@dataclass(frozen=True)
class CarriageMount:
    """The x-y-z carriage and wrist that carry a gripper, with its housing.

    Attributes:
        start_m: Initial position of the wrist axis in the world [m].
        setpoints_in: ``"world"``: the x, y, z set-points are world positions of the wrist
            axis; ``"start"``: its displacement from ``start_m``.
        wrist_axis: The wrist's rotation axis in the mount frame.
        wrist_rad: Initial wrist angle [rad].
        servos: Joint -> servo (``mount_x``, ``mount_y``, ``mount_z``, ``wrist``). Assumed: a
            stiff arm that follows its trajectory; armature 2 kg / 0.02 kg m^2 keeps the
            explicit damping stable (``kv dt / m < 1``).
        housing_size_m: Radius and half-length of the housing cylinder [m].
        housing_mass_kg: Its mass [kg].
        group: MJCF geom group of the housing (a depth camera may leave the group out).
        name: Part name.
    """

    start_m: tuple[float, float, float]
    setpoints_in: str = "world"
    wrist_axis: tuple[float, float, float] = (0.0, 1.0, 0.0)
    wrist_rad: float = 0.0
    servos: Mapping[str, ServoJoint] = field(
        default_factory=lambda: {
            "mount_x": ServoJoint(20000.0, 400.0),
            "mount_y": ServoJoint(20000.0, 400.0),
            "mount_z": ServoJoint(20000.0, 400.0),
            "wrist": ServoJoint(60.0, 2.0),
        }
    )
    housing_size_m: tuple[float, float] = (0.02, 0.015)
    housing_mass_kg: float = 0.3
    group: int = 0
    name: str = "mount"

    def __post_init__(self) -> None:
        if self.setpoints_in not in ("world", "start"):
            raise InvalidValueError("mount setpoints_in", self.setpoints_in, "world or start")
        if set(self.servos) != {"mount_x", "mount_y", "mount_z", "wrist"}:
            raise InvalidValueError(
                "mount servos", sorted(self.servos), "mount_x, mount_y, mount_z and wrist"
            )

    def build(self, doc: Mjcf) -> None:
        """The ``mount`` body (joints and housing), its servos and joint-position truth."""
        mount = ET.SubElement(
            doc.worldbody, "body", name="mount", pos=_v(self.start_m), gravcomp="1"
        )
        # No passive damping here: MuJoCo integrates joint damping implicitly, outside the
        # constraint solve, and a damped joint upstream of a friction contact makes the held
        # object drift along the pads. The damping is applied explicitly (``damping``).
        for axis, name in (("1 0 0", "mount_x"), ("0 1 0", "mount_y"), ("0 0 1", "mount_z")):
            ET.SubElement(mount, "joint", name=name, type="slide", axis=axis, armature="2")
        ET.SubElement(
            mount, "joint", name="wrist", type="hinge", axis=_v(self.wrist_axis), armature="0.02"
        )
        housing = {
            "type": "cylinder",
            "size": _v(self.housing_size_m),
            "mass": _f(self.housing_mass_kg),
            "rgba": "0.3 0.3 0.3 1",
            "contype": "0",
            "conaffinity": "0",
        }
        if self.group:
            housing["group"] = str(self.group)
        ET.SubElement(mount, "geom", housing)
        actuators = doc.section("actuator")
        for joint, servo in self.servos.items():
            ET.SubElement(actuators, "position", name=joint, joint=joint, kp=_f(servo.kp))
        for joint, channel in (
            ("mount_x", "mount_x_m"),
            ("mount_y", "mount_y_m"),
            ("mount_z", "mount_z_m"),
            ("wrist", "wrist_rad"),
        ):
            doc.truth(channel, "jointpos", joint=joint)

    def drives(self) -> tuple[Drive, ...]:
        """``mount`` (x, y, z) and ``wrist`` (angle)."""
        axes = {"x": "mount_x", "y": "mount_y", "z": "mount_z"}
        if self.setpoints_in == "world":
            start = dict(zip(axes, self.start_m, strict=True))
            mount = PositionServos("mount", axes, "mount", start)
        else:
            mount = PositionServos("mount", axes)
        return (
            mount,
            PositionServos("wrist", {"angle": "wrist"}),
        )

    def damping(self) -> Mapping[str, float]:
        """The servos' explicit damping."""
        return {joint: servo.damping for joint, servo in self.servos.items()}

    def initialize(self, world: MujocoWorld) -> None:
        """Turn the wrist to its initial angle, servo included."""
        if self.wrist_rad:
            world.data.qpos[world.qpos_adr("wrist")] = self.wrist_rad
            world.data.ctrl[world.actuator_id("wrist")] = self.wrist_rad

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {
            "part": "carriage mount",
            "start_m": list(self.start_m),
            "setpoints_in": self.setpoints_in,
            "wrist_axis": list(self.wrist_axis),
            "wrist_rad": self.wrist_rad,
            "servos": {j: {"kp": s.kp, "damping": s.damping} for j, s in self.servos.items()},
        }
