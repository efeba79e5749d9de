"""The jaw drive (actuator model): command -> motor force."""

from __future__ import annotations

import math

import pytest

from graspkit.control.command import DriveMode, GripCommand
from graspkit.errors import InvalidValueError
from graspkit.mechanics import JawDrive
from graspkit.world.grippers import ParallelGripperSpec

GRIPPER = ParallelGripperSpec()
DT = 0.002


def make_drive() -> JawDrive:
    return JawDrive(GRIPPER.drive, GRIPPER.stroke_per_jaw_m, GRIPPER.max_opening_m, DT)


def test_force_mode_passes_through_and_saturates():
    drive = make_drive()
    drive.set_command(GripCommand(DriveMode.FORCE, 2.5), 0.0)
    assert drive.motor_force(0.01, 0.0) == 2.5
    drive.set_command(GripCommand(DriveMode.FORCE, 99.0), 0.0)
    assert drive.motor_force(0.01, 0.0) == GRIPPER.drive.max_force_n


def test_motor_speed_integrates_seed001_jaw_kinematics():
    """Set-point speed is omega L2 cos(theta) with x = L2 (sin theta - sin theta_open)."""
    spec = GRIPPER.drive
    drive = make_drive()
    drive.set_command(GripCommand(DriveMode.MOTOR_SPEED, 0.5), 0.0)
    x = 0.0
    for _ in range(200):
        jaw = drive.target_m  # a jaw that tracks perfectly
        drive.motor_force(2 * jaw, 0.0)
        theta = math.asin(x / spec.link_length_m + math.sin(spec.theta_open_rad))
        x += 0.5 * spec.link_length_m * math.cos(theta) * DT
    assert drive.target_m == pytest.approx(x, rel=1e-9)


def test_blocked_jaw_presses_up_to_the_motor_limit():
    drive = make_drive()
    drive.set_command(GripCommand(DriveMode.MOTOR_SPEED, 3.0), 0.02)
    forces = [drive.motor_force(0.02, 0.0) for _ in range(500)]  # jaw never moves
    assert forces[-1] == pytest.approx(GRIPPER.drive.max_force_n)
    assert (
        drive.target_m - 0.01 <= GRIPPER.drive.max_force_n / GRIPPER.drive.servo_kp_n_per_m + 1e-12
    )


def test_width_mode_sets_the_jaw_position():
    drive = make_drive()
    drive.set_command(GripCommand(DriveMode.WIDTH, 0.05), 0.0)
    assert drive.target_m == pytest.approx((GRIPPER.max_opening_m - 0.05) / 2)


def test_command_must_be_finite():
    with pytest.raises(InvalidValueError):
        GripCommand(DriveMode.FORCE, math.nan)
