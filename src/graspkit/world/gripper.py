"""The parallel two-jaw gripper of seed 001 and its jaw drive, as frozen parameter sets."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from graspkit.errors import InvalidValueError

__all__ = ["JawDriveSpec", "ParallelGripperSpec"]


@dataclass(frozen=True)
class JawDriveSpec:
    """Motor, gearing and servo firmware that move both jaws.

    Attributes:
        max_force_n: Largest per-pad squeeze force the motor can hold, in [N].
        link_length_m: Driving link L2 of the parallel linkage in [m] (seed 001, sec. 3.3).
        theta_open_rad: Link angle at full opening in [rad]; the stroke then spans
            ``x = L2 (sin(theta) - sin(theta_open))`` (seed 001, eqs. 43-44, 51).
        max_motor_speed_rad_s: Motor speed limit in [rad/s].
        servo_kp_n_per_m: Position-loop stiffness of the servo firmware, per jaw, in [N/m].
        servo_kd_n_s_per_m: Position-loop damping, per jaw, in [N s/m].
        close_speed_m_s: Jaw speed while closing onto the object, per jaw, in [m/s].
        open_speed_m_s: Jaw speed while releasing, per jaw, in [m/s].
        jaw_armature_kg: Motor inertia reflected to one jaw's travel, J of seed 001 eq. 45,
            in [kg].
        jaw_damping_n_s_per_m: Viscous loss b of seed 001 eq. 45 at one jaw, in [N s/m].
    """

    max_force_n: float = 15.0  # assumed: covers seed 000's heaviest grasp (tea pot, 11.2 N)
    link_length_m: float = 0.040  # seed 001, sec. 3.3: L1 = L2 = 40 mm
    theta_open_rad: float = -math.pi / 6  # assumed: stroke from -30 deg to +30 deg
    max_motor_speed_rad_s: float = 6.0  # assumed: hobby servo, 0.17 s per 60 deg
    servo_kp_n_per_m: float = 50_000.0  # assumed
    servo_kd_n_s_per_m: float = 100.0  # assumed: explicit term, kept below 2 m/dt
    close_speed_m_s: float = 0.010  # assumed
    open_speed_m_s: float = 0.020  # assumed
    jaw_armature_kg: float = 0.2  # assumed
    jaw_damping_n_s_per_m: float = 20.0  # assumed

    def __post_init__(self) -> None:
        for name in (
            "max_force_n",
            "link_length_m",
            "max_motor_speed_rad_s",
            "servo_kp_n_per_m",
            "servo_kd_n_s_per_m",
            "close_speed_m_s",
            "open_speed_m_s",
            "jaw_armature_kg",
            "jaw_damping_n_s_per_m",
        ):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and 0 < value < math.inf):
                raise InvalidValueError(f"gripper.drive.{name}", value, "a positive number")


@dataclass(frozen=True)
class ParallelGripperSpec:
    """Two parallel jaws with rubber pads over a compliant backing (seed 001, sec. 3.3).

    Attributes:
        max_opening_m: Gap between the pads when fully open, D in [m] (seed 001, sec. 3.3).
        pad_half_size_m: Pad box half-sizes (along x, thickness along y, along z) in [m].
        pad_stiffness_n_per_m: Stiffness of the pad's rubber and foam backing in [N/m].
        pad_damping_n_s_per_m: Damping of the pad backing in [N s/m].
        contact_patch_radius_m: Radius of the pad-object contact patch in [m]; sets the
            torsional friction ``(2/3) mu a`` of a uniform circular patch.
        wrist_to_pad_m: Distance from the wrist axis down to the pad centres in [m].
        drive: The jaw drive.
    """

    max_opening_m: float = 0.080  # seed 001, sec. 3.3: D = 80 mm
    pad_half_size_m: tuple[float, float, float] = (0.015, 0.002, 0.020)  # assumed: 30 x 40 mm pad
    # assumed: soft foam backing. Seed 001 tuned its gains on a foam box (sec. 5.2); its loop
    # gain k L2 Kp Ts (eqs. 51, 54) stays below 1 for k < ~900 N/m at Ts = 0.1 s.
    pad_stiffness_n_per_m: float = 600.0
    pad_damping_n_s_per_m: float = 5.0  # assumed
    contact_patch_radius_m: float = 0.006  # assumed
    wrist_to_pad_m: float = 0.10  # assumed
    drive: JawDriveSpec = field(default_factory=JawDriveSpec)

    def __post_init__(self) -> None:
        for name in (
            "max_opening_m",
            "pad_stiffness_n_per_m",
            "pad_damping_n_s_per_m",
            "contact_patch_radius_m",
            "wrist_to_pad_m",
        ):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and 0 < value < math.inf):
                raise InvalidValueError(f"gripper.{name}", value, "a positive number")
        if len(self.pad_half_size_m) != 3 or min(self.pad_half_size_m) <= 0:
            raise InvalidValueError(
                "gripper.pad_half_size_m", self.pad_half_size_m, "3 positive sizes"
            )

    @property
    def stroke_per_jaw_m(self) -> float:
        """Travel of one jaw from fully open to touching the other, in [m]."""
        return self.max_opening_m / 2
