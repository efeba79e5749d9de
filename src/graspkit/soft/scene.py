"""MJCF of seed 004's set-up: a tray on a scale, objects in it, the soft gripper on a 4-DOF arm.

Frames: world z up, table top at z = 0, the tray's floor at ``TRAY_FLOOR_Z``. The arm is
modelled by its end effector: x, y, z slides and a wrist about the vertical axis (the uArm
Swift Pro's 4 DOF, seed 004 sec. IV). The fingers close along y; each is a chain of
silicone segments on hinges about x, curled inward at rest.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass

from graspkit.catalog.spec import ObjectSpec
from graspkit.soft.gripper import SoftGripperSpec
from graspkit.world.mjcf import mjcf_number as _f
from graspkit.world.mjcf import mjcf_vector as _v
from graspkit.world.scene import SURFACE_RGBA

__all__ = [
    "FINGERS",
    "MOUNT_JOINTS",
    "PRESSURE_GAUGES",
    "TRAY_CENTER_XY",
    "TRAY_FLOOR_Z",
    "TRAY_SIZE_M",
    "PlacedObject",
    "build_soft_scene_xml",
    "quat_about_z",
]

FINGERS = ("l", "r")
GRIPPER_GROUP = "1"  # geom group of the gripper: the depth camera sees only group 0
MOUNT_JOINTS = ("mount_x", "mount_y", "mount_z", "wrist")
TRAY_CENTER_XY = (0.0, 0.0)
TRAY_SIZE_M = (0.30, 0.15)  # (x, y); seed 004, sec. IV: the 15 x 30 cm region of the height map
TRAY_FLOOR_Z = 0.01  # assumed: 1 cm tray base
MAGNETIC_FIELD_T = (0.0, 2.0e-5, -4.5e-5)  # assumed: Earth's field, ~49 uT, 66 deg inclination
PRESSURE_GAUGES = 5  # seed 004, sec. III: five pressure sensors per finger
# Torsional friction length of a soft contact, 3 pi / 16 * mu * a for a patch of radius a
# (Hertz, uniform slip); assumed a = 3 mm, mu = 0.6.
TORSION_M = 3 * math.pi / 16 * 0.6 * 0.003


@dataclass(frozen=True)
class PlacedObject:
    """An object in the tray: its spec, centre x, y [m], quaternion (w, x, y, z) and the
    height of its centre above the tray floor when resting in that orientation [m]."""

    spec: ObjectSpec
    x_m: float
    y_m: float
    quat: tuple[float, float, float, float]
    rest_height_m: float


def build_soft_scene_xml(
    gripper: SoftGripperSpec,
    objects: list[PlacedObject],
    mount_start_m: tuple[float, float, float],
    timestep_s: float = 0.002,
) -> str:
    """MJCF text of the tray, the objects and the gripper (body of the grasped-at object first)."""
    root = ET.Element("mujoco", model="graspkit-soft-skin")
    ET.SubElement(root, "compiler", angle="radian", autolimits="true")
    ET.SubElement(
        root,
        "option",
        timestep=_f(timestep_s),
        cone="elliptic",
        impratio="10",
        noslip_iterations="10",
        integrator="implicitfast",
        magnetic=_v(MAGNETIC_FIELD_T),
    )
    visual = ET.SubElement(root, "visual")
    ET.SubElement(visual, "global", offwidth="640", offheight="480")
    ET.SubElement(visual, "headlight", ambient="0.45 0.45 0.45", diffuse="0.5 0.5 0.5")
    world = ET.SubElement(root, "worldbody")
    ET.SubElement(world, "light", pos="0.3 -0.4 0.8", dir="-0.3 0.4 -0.8", castshadow="false")
    ET.SubElement(
        world, "camera", name="front", pos="0.35 -0.45 0.35", mode="targetbody", target="tray"
    )
    ET.SubElement(
        world, "geom", name="table", type="plane", size="0.6 0.6 0.01", rgba="0.8 0.8 0.8 1"
    )
    _add_tray(world)
    for i, obj in enumerate(objects):
        _add_object(world, obj, i)
    _add_arm(world, gripper, mount_start_m)
    _add_actuators(root, gripper)
    _add_sensors(root, gripper)
    return ET.tostring(root, encoding="unicode")


def _add_tray(world: ET.Element) -> None:
    x, y = TRAY_CENTER_XY
    hx, hy = TRAY_SIZE_M[0] / 2 + 0.01, TRAY_SIZE_M[1] / 2 + 0.01
    tray = ET.SubElement(world, "body", name="tray", pos=_v((x, y, TRAY_FLOOR_Z / 2)))
    ET.SubElement(
        tray,
        "geom",
        name="tray",
        type="box",
        size=_v((hx, hy, TRAY_FLOOR_Z / 2)),
        rgba="0.55 0.6 0.7 1",
        friction="0.5 0.005 0.0001",
    )
    for sx, sy, size in (
        (1, 0, (0.003, hy, 0.008)),
        (-1, 0, (0.003, hy, 0.008)),
        (0, 1, (hx, 0.003, 0.008)),
        (0, -1, (hx, 0.003, 0.008)),
    ):
        ET.SubElement(
            tray,
            "geom",
            type="box",
            size=_v(size),
            rgba="0.5 0.55 0.65 1",
            pos=_v((sx * hx, sy * hy, TRAY_FLOOR_Z / 2 + 0.008)),
        )
    # The USB scale under the tray (seed 004, sec. IV): everything resting on the floor.
    ET.SubElement(
        tray,
        "site",
        name="scale",
        type="box",
        size=_v((hx, hy, 0.004)),
        pos=_v((0, 0, TRAY_FLOOR_Z / 2)),
        rgba="0 0 0 0",
    )


def _add_object(world: ET.Element, obj: PlacedObject, index: int) -> None:
    name = "object" if index == 0 else f"object_{index}"
    body = ET.SubElement(
        world,
        "body",
        name=name,
        pos=_v((obj.x_m, obj.y_m, TRAY_FLOOR_Z + obj.rest_height_m)),
        quat=_v(obj.quat),
    )
    ET.SubElement(body, "freejoint", name=name)
    spec = obj.spec
    ET.SubElement(
        body,
        "geom",
        name=name,
        type=spec.shape,
        size=_v(spec.size_m),
        mass=_f(spec.mass_kg),
        friction=f"{_f(spec.friction)} {_f(TORSION_M)} 0.0001",
        rgba=SURFACE_RGBA.get(spec.surface, "0.6 0.6 0.6 1"),
    )


def _add_arm(
    world: ET.Element, gripper: SoftGripperSpec, start: tuple[float, float, float]
) -> None:
    mount = ET.SubElement(world, "body", name="mount", pos=_v(start), gravcomp="1")
    for axis, name in (("1 0 0", "mount_x"), ("0 1 0", "mount_y"), ("0 0 1", "mount_z")):
        ET.SubElement(mount, "joint", name=name, type="slide", axis=axis, armature="2")
    ET.SubElement(mount, "joint", name="wrist", type="hinge", axis="0 0 1", armature="0.02")
    ET.SubElement(
        mount,
        "geom",
        type="cylinder",
        size="0.02 0.012",
        mass="0.2",
        rgba="0.3 0.3 0.3 1",
        contype="0",
        conaffinity="0",
        group=GRIPPER_GROUP,
    )
    palm = ET.SubElement(
        mount, "body", name="palm", pos=_v((0, 0, -gripper.wrist_to_base_m)), gravcomp="1"
    )
    ET.SubElement(
        palm,
        "geom",
        type="box",
        size=_v((0.012, gripper.base_gap_m / 2 + 0.01, 0.006)),
        mass="0.05",
        rgba="0.85 0.85 0.9 0.9",
        contype="0",
        conaffinity="0",
        group=GRIPPER_GROUP,
    )  # acrylic mount
    for side, sign in (("l", -1.0), ("r", 1.0)):
        _add_finger(palm, side, sign, gripper)


def _add_finger(palm: ET.Element, side: str, sign: float, g: SoftGripperSpec) -> None:
    half_w, half_t, length = g.finger_width_m / 2, g.finger_thickness_m / 2, g.segment_length_m
    parent = ET.SubElement(
        palm, "body", name=f"{side}_root", pos=_v((0, sign * g.base_gap_m / 2, -g.root_drop_m))
    )
    axis = "1 0 0" if sign < 0 else "-1 0 0"  # positive angle curls inward on both sides
    inward = -sign  # +y for the left finger
    gauge_spacing = g.finger_length_m / PRESSURE_GAUGES
    for k in range(g.segments):
        seg = ET.SubElement(
            parent,
            "body",
            name=f"{side}_seg{k}",
            pos="0 0 0" if k == 0 else _v((0, 0, -length)),
            gravcomp="1",
        )
        ET.SubElement(
            seg,
            "joint",
            name=f"{side}_j{k}",
            type="hinge",
            axis=axis,
            stiffness=_f(g.stiffness_n_m_rad),
            springref=_f(g.rest_angle_rad),
            armature=_f(g.armature_kg_m2),
            range=f"-1.2 {_f(g.rest_angle_rad * 2.5)}",
        )
        ET.SubElement(
            seg,
            "geom",
            name=f"{side}_seg{k}",
            type="box",
            size=_v((half_w, half_t, length / 2)),
            pos=_v((0, 0, -length / 2)),
            mass="0.004",
            rgba="0.15 0.15 0.15 1",
            condim="4",
            group=GRIPPER_GROUP,
            friction=f"{_f(g.friction)} {_f(TORSION_M)} 0.0001",
        )
        for i in range(PRESSURE_GAUGES):
            along = (i + 0.5) * gauge_spacing - k * length
            if 0 <= along < length:
                ET.SubElement(
                    seg,
                    "site",
                    name=f"{side}_p{i + 1}",
                    type="box",
                    pos=_v((0, inward * half_t, -along)),
                    size=_v((half_w + 0.0005, 0.0025, gauge_spacing / 2)),
                    rgba="0.9 0.6 0.1 0.4",
                )
        if k == g.segments // 2:  # the skin's IMU sits mid-finger (seed 004, Fig. 2A)
            ET.SubElement(
                seg,
                "site",
                name=f"{side}_imu",
                type="box",
                pos=_v((0, inward * half_t, -length / 2)),
                size="0.004 0.001 0.004",
                rgba="0.1 0.4 0.9 1",
            )
        parent = seg


def _add_actuators(root: ET.Element, g: SoftGripperSpec) -> None:
    tendons = ET.SubElement(root, "tendon")
    for side in FINGERS:  # the coil runs along the whole finger: one torque on every joint
        fixed = ET.SubElement(tendons, "fixed", name=f"{side}_sma")
        for k in range(g.segments):
            ET.SubElement(fixed, "joint", joint=f"{side}_j{k}", coef="1")
    actuators = ET.SubElement(root, "actuator")
    for name, kp in (("mount_x", 20000), ("mount_y", 20000), ("mount_z", 20000), ("wrist", 300)):
        ET.SubElement(actuators, "position", name=name, joint=name, kp=_f(kp))
    for side in FINGERS:
        ET.SubElement(actuators, "motor", name=f"{side}_sma", tendon=f"{side}_sma")


def _add_sensors(root: ET.Element, g: SoftGripperSpec) -> None:
    sensors = ET.SubElement(root, "sensor")
    for side in FINGERS:
        ET.SubElement(sensors, "accelerometer", name=f"{side}_acc", site=f"{side}_imu")
        ET.SubElement(sensors, "gyro", name=f"{side}_gyro", site=f"{side}_imu")
        ET.SubElement(sensors, "magnetometer", name=f"{side}_mag", site=f"{side}_imu")
        for i in range(PRESSURE_GAUGES):
            ET.SubElement(sensors, "touch", name=f"{side}_p{i + 1}", site=f"{side}_p{i + 1}")
    ET.SubElement(sensors, "touch", name="scale", site="scale")
    ET.SubElement(sensors, "framepos", name="object_pos", objtype="xbody", objname="object")
    ET.SubElement(sensors, "framequat", name="object_quat", objtype="xbody", objname="object")
    ET.SubElement(
        sensors,
        "framepos",
        name="object_in_palm",
        objtype="xbody",
        objname="object",
        reftype="xbody",
        refname="palm",
    )
    for joint in MOUNT_JOINTS:
        ET.SubElement(sensors, "jointpos", name=joint, joint=joint)
    for side in FINGERS:
        ET.SubElement(sensors, "tendonpos", name=f"{side}_curl", tendon=f"{side}_sma")


def quat_about_z(yaw_rad: float) -> tuple[float, float, float, float]:
    """Quaternion (w, x, y, z) of a rotation about z."""
    return (math.cos(yaw_rad / 2), 0.0, 0.0, math.sin(yaw_rad / 2))
