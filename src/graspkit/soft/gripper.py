"""The shape-memory actuated soft gripper of seed 004 as a frozen parameter set."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from graspkit.errors import InvalidValueError

__all__ = ["SmaSpec", "SoftGripperSpec"]


@dataclass(frozen=True)
class SmaSpec:
    """Shape-memory coils along each finger: heated, they pull the finger open (seed 004,
    sec. III: "The coils are activated via Joule heating ... pulling the gripper into the
    'open' configuration. When the shape-memory alloy cools, the fingers relax").

    The coil's transformed fraction follows first order, faster heating than cooling.

    Attributes:
        heating_s: Time constant of activation while heated, in [s].
        cooling_s: Time constant of relaxation while cooling, in [s]; the close takes about
            three of them (seed 004, sec. VII-A: closing takes 16.5 s).
        max_torque_n_m: Opening torque on each finger joint when fully activated, [N m].
    """

    heating_s: float = 1.0  # assumed
    cooling_s: float = 5.0  # assumed: ~95 % closed after 16.5 s
    max_torque_n_m: float = 0.028  # assumed: opens each joint 0.4 rad against its spring

    def __post_init__(self) -> None:
        for name in ("heating_s", "cooling_s", "max_torque_n_m"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and 0 < value < math.inf):
                raise InvalidValueError(f"sma.{name}", value, "a positive number")


@dataclass(frozen=True)
class SoftGripperSpec:
    """Two soft fingers of jointed silicone segments that curl closed on their own.

    Attributes:
        segments: Segments per finger.
        segment_length_m: Length of one segment in [m].
        finger_width_m: Finger width (along x) in [m].
        finger_thickness_m: Segment thickness in [m].
        base_gap_m: Distance between the two finger roots in [m].
        rest_angle_rad: Inward curl of each joint at rest (closed, no contact), in [rad].
        stiffness_n_m_rad: Bending stiffness of each joint in [N m/rad].
        damping_n_m_s_rad: Damping of each joint in [N m s/rad] (applied explicitly).
        armature_kg_m2: Rotor-like inertia of each joint, for the explicit damping's
            stability, in [kg m^2].
        friction: Coulomb coefficient of the silicone skin against the tray and the other
            finger. MuJoCo takes the larger coefficient of two geoms, so against an object
            its own coefficient (given against silicone in ``objects.toml``) holds.
        wrist_to_base_m: Wrist axis down to the acrylic plate in [m].
        root_drop_m: Plate down to the finger roots in [m].
        sma: The opening actuator.
    """

    segments: int = 3
    segment_length_m: float = 0.022  # assumed: 66 mm fingers
    finger_width_m: float = 0.018  # assumed
    finger_thickness_m: float = 0.006  # assumed
    base_gap_m: float = 0.050  # assumed
    rest_angle_rad: float = 0.30  # assumed: tips meet when unobstructed
    stiffness_n_m_rad: float = 0.07  # assumed: ~0.3 N per finger on a 30 mm cube; sets the
    # campaign's success rate near the paper's (0.06: 40 %, 0.07: 57 %, 0.08: 57 % of 30)
    damping_n_m_s_rad: float = 0.004  # assumed
    armature_kg_m2: float = 2e-4  # assumed
    friction: float = 0.2  # assumed: below every object's, so each object's own applies
    wrist_to_base_m: float = 0.05  # assumed
    root_drop_m: float = 0.006  # assumed: half the plate's thickness and the finger's clamp
    sma: SmaSpec = SmaSpec()

    def __post_init__(self) -> None:
        if not (isinstance(self.segments, int) and 1 <= self.segments <= 6):
            raise InvalidValueError("soft_gripper.segments", self.segments, "1 to 6")
        for name in (
            "segment_length_m",
            "finger_width_m",
            "finger_thickness_m",
            "base_gap_m",
            "stiffness_n_m_rad",
            "damping_n_m_s_rad",
            "armature_kg_m2",
            "friction",
            "wrist_to_base_m",
            "root_drop_m",
        ):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and 0 < value < math.inf):
                raise InvalidValueError(f"soft_gripper.{name}", value, "a positive number")

    @property
    def finger_length_m(self) -> float:
        """Length of a finger in [m]."""
        return self.segments * self.segment_length_m

    @property
    def open_angle_rad(self) -> float:
        """Joint angle of a finger held open by fully heated coils, in [rad] (negative: outward)."""
        return self.rest_angle_rad - self.sma.max_torque_n_m / self.stiffness_n_m_rad

    def tip_from_root_m(self, angle_rad: float) -> tuple[float, float]:
        """Fingertip (inward, down) from its root with every joint at ``angle_rad``, in [m]."""
        bends = angle_rad * np.arange(1, self.segments + 1)
        inward = self.segment_length_m * float(np.sin(bends).sum())
        down = self.segment_length_m * float(np.cos(bends).sum())
        return inward, down

    @property
    def opening_m(self) -> float:
        """Gap between the open fingertips, in [m]: what a grasp candidate must clear."""
        return self.base_gap_m - 2 * self.tip_from_root_m(self.open_angle_rad)[0]
