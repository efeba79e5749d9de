"""MJCF for a table, one catalog object and the parallel gripper on a moving, tilting mount.

Frames: world z up, table top at z = 0. The gripper squeezes along y; the mount origin is
the wrist axis (about y), ``wrist_to_pad_m`` above the pad centres.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass

from graspkit.catalog.spec import ObjectSpec
from graspkit.errors import InvalidValueError
from graspkit.world.flesh import FleshChain, flesh_chain
from graspkit.world.gripper import ParallelGripperSpec
from graspkit.world.mjcf import mjcf_number as _f
from graspkit.world.mjcf import mjcf_vector as _v

__all__ = ["MOUNT_SERVO", "TRUTH_SENSORS", "ObjectPose", "SceneOptions", "build_scene_xml"]

SURFACE_RGBA = {
    "skin": "0.85 0.2 0.15 1",
    "wood": "0.72 0.52 0.30 1",
    "paper": "0.95 0.93 0.85 1",
    "plastic": "0.55 0.75 0.95 0.85",
    "ceramic": "0.92 0.92 0.95 1",
    "rubber": "0.2 0.6 0.3 1",
    "cloth": "0.4 0.4 0.7 1",
}


@dataclass(frozen=True)
class SceneOptions:
    """Physics settings of the scene (see ../shared/MUJOCO.md for why these values).

    Attributes:
        timestep_s: Physics step in [s].
        impratio: Frictional-to-normal impedance ratio (elliptic cones).
        noslip_iterations: Post-solver iterations that remove creep below the Coulomb limit.
        table_friction: Coulomb coefficient between object and table.
        contact_timeconst_s: Pad-contact solref time constant in [s] (at least 2 steps).
        object_gravcomp: Fraction of the object's weight cancelled (1: it floats, for
            experiments that load the grip from outside, like a pulled block on a slide).
        hand: Put a hand (a palm-sized plate on a vertical slide, actuator ``hand``) under
            the object at ``ObjectPose.support_z_m``; it can be taken away (seed 003, sec. 3.2).
    """

    timestep_s: float = 0.002
    impratio: float = 10.0
    noslip_iterations: int = 10
    table_friction: float = 0.5  # assumed
    contact_timeconst_s: float = 0.004  # assumed: two physics steps
    object_gravcomp: float = 0.0
    hand: bool = False

    def __post_init__(self) -> None:
        if not 1e-4 <= self.timestep_s <= 0.005:
            raise InvalidValueError("timestep_s", self.timestep_s, "a step in [0.0001, 0.005] s")
        if self.contact_timeconst_s < 2 * self.timestep_s:
            raise InvalidValueError(
                "contact_timeconst_s", self.contact_timeconst_s, ">= 2 * timestep_s"
            )


@dataclass(frozen=True)
class ObjectPose:
    """Where the object rests: centre x, y in [m], yaw about z in [rad], and the height of
    what it rests on in [m] (0: the table; above 0: a supporting hand, see ``SceneOptions``)."""

    x_m: float = 0.0
    y_m: float = 0.0
    yaw_rad: float = 0.0
    support_z_m: float = 0.0


def build_scene_xml(
    gripper: ParallelGripperSpec,
    obj: ObjectSpec,
    options: SceneOptions | None = None,
    pose: ObjectPose | None = None,
    mount_start_m: tuple[float, float, float] | None = None,
) -> str:
    """MJCF text of the scene.

    Args:
        gripper: Gripper geometry and drive.
        obj: The object on the table.
        options: Physics settings.
        pose: Object placement.
        mount_start_m: Initial wrist-axis position in [m]; above the object by default.

    Raises:
        InvalidValueError: The object does not fit between the open jaws.
    """
    options = options or SceneOptions()
    pose = pose or ObjectPose()
    clearance = gripper.max_opening_m - obj.grasp_width_m
    if clearance < 0.004:
        raise InvalidValueError(
            f"{obj.name} grasp width",
            f"{obj.grasp_width_m * 1e3:.1f} mm",
            f"at most {(gripper.max_opening_m - 0.004) * 1e3:.1f} mm for this gripper's "
            f"{gripper.max_opening_m * 1e3:.0f} mm opening",
        )
    if mount_start_m is None:
        top = 2 * obj.half_height_m
        mount_start_m = (
            pose.x_m,
            pose.y_m,
            top + gripper.pad_half_size_m[2] + 0.03 + gripper.wrist_to_pad_m,
        )
    chain = flesh_chain(gripper, obj)
    root = ET.Element("mujoco", model=f"graspkit-parallel-{obj.name}")
    ET.SubElement(root, "compiler", angle="radian", autolimits="true")
    ET.SubElement(
        root,
        "option",
        timestep=_f(options.timestep_s),
        cone="elliptic",
        impratio=_f(options.impratio),
        noslip_iterations=str(options.noslip_iterations),
        integrator="implicitfast",
    )
    visual = ET.SubElement(root, "visual")
    ET.SubElement(visual, "global", offwidth="640", offheight="480")
    ET.SubElement(visual, "quality", shadowsize="0")
    ET.SubElement(visual, "headlight", ambient="0.45 0.45 0.45", diffuse="0.5 0.5 0.5")
    asset = ET.SubElement(root, "asset")
    ET.SubElement(
        asset,
        "texture",
        name="sky",
        type="skybox",
        builtin="gradient",
        rgb1="0.75 0.82 0.9",
        rgb2="0.95 0.95 0.97",
        width="64",
        height="64",
    )
    ET.SubElement(
        asset,
        "texture",
        name="grid",
        type="2d",
        builtin="checker",
        width="256",
        height="256",
        rgb1="0.85 0.85 0.85",
        rgb2="0.75 0.75 0.78",
    )
    ET.SubElement(asset, "material", name="table", texture="grid", texrepeat="8 8")
    world = ET.SubElement(root, "worldbody")
    ET.SubElement(world, "light", pos="0.3 -0.4 0.8", dir="-0.3 0.4 -0.8", castshadow="false")
    ET.SubElement(
        world, "camera", name="front", mode="targetbody", target="object", pos="0.22 -0.26 0.2"
    )
    ET.SubElement(
        world,
        "geom",
        name="table",
        type="box",
        size="0.3 0.3 0.02",
        pos="0 0 -0.02",
        material="table",
        friction=f"{_f(options.table_friction)} 0.005 0.0001",
    )
    ET.SubElement(
        world,
        "site",
        name="table_top",
        type="box",
        size="0.3 0.3 0.004",
        pos="0 0 0.002",
        rgba="0 0 0 0",
    )
    _add_mount(world, gripper, obj, chain, options, mount_start_m)
    _add_object(world, obj, pose, options.object_gravcomp)
    if options.hand:
        _add_hand(world, pose)
    _add_transmission(root, gripper, options.hand)
    _add_sensors(root)
    return ET.tostring(root, encoding="unicode")


def _add_mount(
    world: ET.Element,
    gripper: ParallelGripperSpec,
    obj: ObjectSpec,
    chain: FleshChain,
    options: SceneOptions,
    start: tuple[float, float, float],
) -> None:
    mount = ET.SubElement(world, "body", name="mount", pos=_v(start), gravcomp="1")
    # No passive damping here: MuJoCo integrates joint damping implicitly, outside the
    # constraint solve, and a damped joint upstream of a friction contact makes the held
    # object drift along the pads. The runner damps these joints explicitly (MOUNT_DAMPING).
    for axis, name in (("1 0 0", "mount_x"), ("0 1 0", "mount_y"), ("0 0 1", "mount_z")):
        ET.SubElement(mount, "joint", name=name, type="slide", axis=axis, armature="2")
    ET.SubElement(mount, "joint", name="wrist", type="hinge", axis="0 1 0", armature="0.02")
    ET.SubElement(
        mount,
        "geom",
        type="cylinder",
        size="0.02 0.015",
        mass="0.3",
        rgba="0.3 0.3 0.3 1",
        contype="0",
        conaffinity="0",
    )
    palm = ET.SubElement(
        mount, "body", name="palm", pos=f"0 0 {-gripper.wrist_to_pad_m}", gravcomp="1"
    )
    half_open = gripper.max_opening_m / 2
    _, pad_t, pad_z = gripper.pad_half_size_m
    ET.SubElement(
        palm,
        "geom",
        type="box",
        size=_v((0.02, half_open + 0.012, 0.008)),
        pos=f"0 0 {pad_z + 0.012}",
        mass="0.1",
        rgba="0.25 0.25 0.28 1",
        contype="0",
        conaffinity="0",
    )
    ET.SubElement(
        palm,
        "geom",
        type="capsule",
        fromto=f"0 0 {pad_z + 0.012} 0 0 {gripper.wrist_to_pad_m}",
        size="0.008",
        mass="0.05",
        rgba="0.25 0.25 0.28 1",
        contype="0",
        conaffinity="0",
    )
    torsion = (2.0 / 3.0) * obj.friction * gripper.contact_patch_radius_m
    for side, sign in (("l", -1.0), ("r", 1.0)):
        _add_jaw(palm, side, sign, gripper, obj, chain, options, half_open + pad_t, torsion)


def _add_jaw(
    palm: ET.Element,
    side: str,
    sign: float,
    gripper: ParallelGripperSpec,
    obj: ObjectSpec,
    chain: FleshChain,
    options: SceneOptions,
    pad_centre_y: float,
    torsion_m: float,
) -> None:
    drive = gripper.drive
    pad_x, pad_t, pad_z = gripper.pad_half_size_m
    inward = f"0 {-sign:g} 0"
    outward = f"0 {sign:g} 0"
    jaw = ET.SubElement(
        palm, "body", name=f"jaw_{side}", pos=f"0 {sign * pad_centre_y} 0", gravcomp="1"
    )
    ET.SubElement(
        jaw,
        "joint",
        name=f"jaw_{side}",
        type="slide",
        axis=inward,
        range=f"0 {_f(gripper.stroke_per_jaw_m)}",
        armature=_f(drive.jaw_armature_kg),
        damping=_f(drive.jaw_damping_n_s_per_m),
    )
    ET.SubElement(
        jaw,
        "geom",
        type="box",
        size=_v((pad_x, 0.004, pad_z + 0.012)),
        pos=f"0 {sign * (pad_t + 0.004)} 0.012",
        mass="0.03",
        rgba="0.35 0.35 0.38 1",
        contype="0",
        conaffinity="0",
    )
    mid = ET.SubElement(jaw, "body", name=f"flesh_{side}", gravcomp="1")
    ET.SubElement(
        mid,
        "joint",
        name=f"flesh_a_{side}",
        type="slide",
        axis=outward,
        stiffness=_f(chain.k_a_n_per_m),
        damping=_f(gripper.pad_damping_n_s_per_m),
        armature="0.01",
    )
    ET.SubElement(
        mid, "geom", type="sphere", size="0.001", mass="0.002", contype="0", conaffinity="0"
    )
    pad = ET.SubElement(mid, "body", name=f"pad_{side}", gravcomp="1")
    if chain.k_b_n_per_m is not None:
        # Numerical inertia keeps the explicit spring stable; its time m/c stays far below a step.
        armature = max(0.01, 2.0 * chain.k_b_n_per_m * options.timestep_s**2)
        ET.SubElement(
            pad,
            "joint",
            name=f"flesh_b_{side}",
            type="slide",
            axis=outward,
            stiffness=_f(chain.k_b_n_per_m),
            damping=_f(chain.c_b_n_s_per_m),
            armature=_f(armature),
        )
    ET.SubElement(
        pad,
        "geom",
        name=f"pad_{side}",
        type="box",
        size=_v(gripper.pad_half_size_m),
        mass="0.005",
        condim="4",
        priority="1",
        rgba="0.1 0.1 0.1 1",
        friction=f"{_f(obj.friction)} {_f(torsion_m)} 0.0001",
        solref=f"{_f(options.contact_timeconst_s)} 1",
    )
    ET.SubElement(
        pad,
        "site",
        name=f"pad_{side}",
        type="box",
        size=_v((pad_x + 0.0005, pad_t + 0.0015, pad_z + 0.0005)),
        rgba="0 0 0 0",
    )


def _add_object(world: ET.Element, obj: ObjectSpec, pose: ObjectPose, gravcomp: float) -> None:
    half_yaw = pose.yaw_rad / 2
    body = ET.SubElement(
        world,
        "body",
        name="object",
        pos=_v((pose.x_m, pose.y_m, pose.support_z_m + obj.half_height_m)),
        quat=_v((math.cos(half_yaw), 0.0, 0.0, math.sin(half_yaw))),
        gravcomp=_f(gravcomp),
    )
    ET.SubElement(body, "freejoint", name="object")
    ET.SubElement(
        body,
        "geom",
        name="object",
        type=obj.shape,
        size=_v(obj.size_m),
        mass=_f(obj.mass_kg),
        rgba=SURFACE_RGBA.get(obj.surface, "0.6 0.6 0.6 1"),
    )


def _add_hand(world: ET.Element, pose: ObjectPose) -> None:
    top = pose.support_z_m
    hand = ET.SubElement(world, "body", name="hand", pos=_v((pose.x_m, pose.y_m, top - 0.005)))
    ET.SubElement(hand, "joint", name="hand_z", type="slide", axis="0 0 1", armature="1")
    ET.SubElement(
        hand,
        "geom",
        name="hand",
        type="box",
        size="0.03 0.015 0.005",
        mass="0.3",
        rgba="0.9 0.75 0.65 1",
        friction="1 0.005 0.0001",
    )


def _add_transmission(root: ET.Element, gripper: ParallelGripperSpec, hand: bool) -> None:
    tendon = ET.SubElement(root, "tendon")
    closure = ET.SubElement(tendon, "fixed", name="closure")
    ET.SubElement(closure, "joint", joint="jaw_l", coef="1")
    ET.SubElement(closure, "joint", joint="jaw_r", coef="1")
    equality = ET.SubElement(root, "equality")
    # Gear pair of seed 001, sec. 3.3: both jaws move at the same speed, opposite ways.
    ET.SubElement(equality, "joint", joint1="jaw_l", joint2="jaw_r")
    actuators = ET.SubElement(root, "actuator")
    limit = _f(gripper.drive.max_force_n)
    ET.SubElement(
        actuators, "motor", name="jaw_motor", tendon="closure", ctrlrange=f"-{limit} {limit}"
    )
    for joint, (kp, _) in MOUNT_SERVO.items():
        ET.SubElement(actuators, "position", name=joint, joint=joint, kp=_f(kp))
    if hand:
        ET.SubElement(actuators, "position", name="hand", joint="hand_z", kp="5000", kv="100")


# Mount joint -> (servo stiffness, explicit damping) in SI units (N/m, N s/m or N m/rad,
# N m s/rad). Assumed: a stiff arm that follows its trajectory; armature 2 kg / 0.02 kg m^2
# keeps the explicit damping stable (kv dt / m < 1).
MOUNT_SERVO: dict[str, tuple[float, float]] = {
    "mount_x": (20000.0, 400.0),
    "mount_y": (20000.0, 400.0),
    "mount_z": (20000.0, 400.0),
    "wrist": (60.0, 2.0),
}

# Truth channels: name -> (MJCF sensor tag, attributes). The order fixes the sensordata layout.
TRUTH_SENSORS: tuple[tuple[str, str, dict[str, str]], ...] = (
    ("pad_l_force_n", "touch", {"site": "pad_l"}),
    ("pad_r_force_n", "touch", {"site": "pad_r"}),
    (
        "pad_l_contact_force",
        "contact",
        {"geom1": "pad_l", "geom2": "object", "data": "force", "reduce": "netforce"},
    ),
    (
        "pad_r_contact_force",
        "contact",
        {"geom1": "pad_r", "geom2": "object", "data": "force", "reduce": "netforce"},
    ),
    ("table_force_n", "touch", {"site": "table_top"}),
    ("object_pos", "framepos", {"objtype": "xbody", "objname": "object"}),
    ("object_quat", "framequat", {"objtype": "xbody", "objname": "object"}),
    ("object_linvel", "framelinvel", {"objtype": "xbody", "objname": "object"}),
    (
        "object_in_palm",
        "framepos",
        {"objtype": "xbody", "objname": "object", "reftype": "xbody", "refname": "palm"},
    ),
    (
        "object_vel_in_palm",
        "framelinvel",
        {"objtype": "xbody", "objname": "object", "reftype": "xbody", "refname": "palm"},
    ),
    (
        "object_angvel_in_palm",
        "frameangvel",
        {"objtype": "xbody", "objname": "object", "reftype": "xbody", "refname": "palm"},
    ),
    ("jaw_closure_m", "tendonpos", {"tendon": "closure"}),
    ("jaw_closure_vel_m_s", "tendonvel", {"tendon": "closure"}),
    ("motor_force_n", "actuatorfrc", {"actuator": "jaw_motor"}),
    ("mount_x_m", "jointpos", {"joint": "mount_x"}),
    ("mount_y_m", "jointpos", {"joint": "mount_y"}),
    ("mount_z_m", "jointpos", {"joint": "mount_z"}),
    ("wrist_rad", "jointpos", {"joint": "wrist"}),
)


def _add_sensors(root: ET.Element) -> None:
    sensors = ET.SubElement(root, "sensor")
    for name, tag, attrs in TRUTH_SENSORS:
        ET.SubElement(sensors, tag, {"name": name, **attrs})
