"""Run one episode: physics at its step, sensors and controller at their own rates."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import mujoco
import numpy as np

from graspkit.catalog.spec import ObjectSpec
from graspkit.control.base import Controller, Observation
from graspkit.control.command import DriveMode, GripCommand
from graspkit.episode.config import EpisodeConfig
from graspkit.episode.labels import Labels, compute_labels
from graspkit.episode.routine import (
    CONTROLLED,
    GRASP_PHASES,
    PHASE_CODES,
    Phase,
    PhasePlan,
    plan_routine,
)
from graspkit.errors import InvalidValueError, SimulationError
from graspkit.rigs.base import Rig
from graspkit.sensors.unit import Sensor
from graspkit.world.backend import MujocoWorld
from graspkit.world.drive import JawDrive
from graspkit.world.scene import ObjectPose, SceneOptions, build_scene_xml

__all__ = ["EpisodeResult", "EpisodeSetup", "run_episode"]

MODE_CODES = {mode: i for i, mode in enumerate(DriveMode)}


@dataclass
class EpisodeSetup:
    """Everything one episode needs.

    Attributes:
        rig: The system (gripper, sensors, grip-force estimate).
        obj: The object.
        controller: A fresh controller (it keeps state).
        config: Routine timing and motion.
        seed: Seeds every random draw (sensor units, noise, perception).
        phases: The routine.
        instruments: Lab instruments sampled beside the rig's sensors (e.g. a slip gauge).
        pose: Object placement; the default puts it at the origin.
    """

    rig: Rig
    obj: ObjectSpec
    controller: Controller
    config: EpisodeConfig = field(default_factory=EpisodeConfig)
    seed: int = 0
    phases: tuple[Phase, ...] = GRASP_PHASES
    instruments: tuple[Sensor, ...] = ()
    pose: ObjectPose = field(default_factory=ObjectPose)


@dataclass
class EpisodeResult:
    """Arrays of one episode, one row per physics step, plus events and labels.

    Row ``k`` holds the state at ``time_s[k]`` and the command applied from then on.
    """

    setup: EpisodeSetup
    time_s: np.ndarray
    phase: np.ndarray
    truth: np.ndarray
    truth_columns: list[str]
    sensors: list[Sensor]
    counts: np.ndarray
    values: np.ndarray
    fresh: np.ndarray
    cmd_mode: np.ndarray
    cmd_value: np.ndarray
    drive_force_n: np.ndarray
    drive_target_m: np.ndarray
    events: list[dict[str, object]]
    labels: Labels
    snapshot_qpos: np.ndarray | None
    scene_xml: str

    def truth_column(self, name: str) -> np.ndarray:
        """One truth column by name."""
        return self.truth[:, self.truth_columns.index(name)]

    def sensor_values(self, name: str) -> np.ndarray:
        """Calibrated values of one sensor (held between samples)."""
        return self.values[:, [s.name for s in self.sensors].index(name)]


def run_episode(setup: EpisodeSetup) -> EpisodeResult:
    """Simulate one grasp episode.

    Raises:
        InvalidValueError: The object does not fit the gripper.
        SimulationError: The physics diverged.
    """
    rig, obj, config, controller = setup.rig, setup.obj, setup.config, setup.controller
    build_rng, noise_rng, perception_rng = (
        np.random.default_rng(s) for s in np.random.SeedSequence(setup.seed).spawn(3)
    )
    gripper = rig.gripper
    grasp_z = max(obj.half_height_m, gripper.pad_half_size_m[2] + config.grasp_clearance_m)
    estimate = np.array(
        [setup.pose.x_m, setup.pose.y_m]
    ) + config.perception_noise_m * perception_rng.standard_normal(2)
    start = (
        float(estimate[0]),
        float(estimate[1]),
        2 * obj.half_height_m + gripper.pad_half_size_m[2] + 0.03 + gripper.wrist_to_pad_m,
    )
    xml = build_scene_xml(
        gripper, obj, SceneOptions(timestep_s=config.timestep_s), setup.pose, start
    )
    world = MujocoWorld(xml)
    sensors = [*rig.make_sensors(build_rng), *setup.instruments]
    names = [s.name for s in sensors]
    missing = [g for g in rig.grip_sensors if g not in names]
    if missing:
        raise InvalidValueError("rig.grip_sensors", missing, f"channels among {names}")
    plans = plan_routine(config, setup.phases, start[2], grasp_z + gripper.wrist_to_pad_m)
    loop = _Loop(
        world,
        JawDrive(gripper, config.timestep_s),
        sensors,
        rig.grip_sensors,
        controller,
        config,
        noise_rng,
        sum(round(p.duration_s / config.timestep_s) for p in plans) + 1,
    )
    for plan in plans:
        loop.run_phase(plan)
    arrays = loop.finish()
    truth_cols = {c: arrays["truth"][:, i] for i, c in enumerate(world.columns)}
    labels = compute_labels(
        arrays["time_s"],
        arrays["phase"],
        truth_cols,
        obj,
        config,
        loop.contact,
        getattr(controller, "min_force_n", math.nan),
    )
    return EpisodeResult(
        setup=setup,
        truth_columns=world.columns,
        sensors=sensors,
        events=loop.events,
        labels=labels,
        snapshot_qpos=loop.snapshot,
        scene_xml=xml,
        **arrays,
    )


class _Loop:
    """The stepping loop and its preallocated buffers.

    Per step it writes only what changes every step (truth, drive force and set-point);
    sensor samples, commands and phases are written when they happen and filled forward
    by ``finish``.
    """

    def __init__(
        self,
        world: MujocoWorld,
        drive: JawDrive,
        sensors: list[Sensor],
        grip_sensors: tuple[str, ...],
        controller: Controller,
        config: EpisodeConfig,
        rng: np.random.Generator,
        capacity: int,
    ) -> None:
        self.world, self.drive, self.sensors, self.controller = world, drive, sensors, controller
        self.config, self.rng = config, rng
        dt = world.timestep_s
        self.dt = dt
        self.sensor_truth = [world.column_index(s.truth) for s in sensors]
        self.sensor_every = [max(1, round(1.0 / (s.rate_hz * dt))) for s in sensors]
        self.sample_every = math.gcd(*self.sensor_every)
        self.grip_index = [i for i, s in enumerate(sensors) if s.name in grip_sensors]
        self.control_every = max(1, round(controller.period_s / dt))
        n_truth, n_sensors = world.model.nsensordata, len(sensors)
        self.truth = np.empty((capacity, n_truth))
        self.samples: list[tuple[int, int, int, float]] = []  # (row, sensor, counts, value)
        self.drive_force = np.empty(capacity)
        self.drive_target = np.empty(capacity)
        self.phase_starts: list[tuple[int, int]] = []  # (row, phase code)
        self.command_changes: list[tuple[int, int, float]] = [
            (0, MODE_CODES[drive.command.mode], drive.command.value)
        ]
        self.names = [s.name for s in sensors]
        self.last_values = [0.0] * n_sensors
        self.events: list[dict[str, object]] = []
        self.contact = False
        self.snapshot: np.ndarray | None = None
        self.k = 0
        self.control_start = -1
        m = world.model
        self._qadr = [int(m.jnt_qposadr[m.joint(j).id]) for j in ("jaw_l", "jaw_r")]
        self._vadr = [int(m.jnt_dofadr[m.joint(j).id]) for j in ("jaw_l", "jaw_r")]
        self._act_z = m.actuator("mount_z").id
        self._act_wrist = m.actuator("wrist").id
        self._act_motor = m.actuator("jaw_motor").id
        self._z0 = float(world.mount_start_m[2])

    def event(self, kind: str, **detail: object) -> None:
        self.events.append({"t_s": round(self.k * self.dt, 6), "event": kind, **detail})

    def observation(self, phase: Phase) -> Observation:
        values = self.last_values
        grip = sum(values[i] for i in self.grip_index) / len(self.grip_index)
        return Observation(
            self.k * self.dt, str(phase), dict(zip(self.names, values, strict=True)), grip
        )

    def command(self, cmd: GripCommand) -> None:
        d = self.world.data
        if cmd != self.drive.command:
            self.command_changes.append((self.k, MODE_CODES[cmd.mode], cmd.value))
        self.drive.set_command(cmd, float(d.qpos[self._qadr[0]] + d.qpos[self._qadr[1]]))

    def enter(self, phase: Phase) -> None:
        self.event("phase", phase=str(phase))
        self.phase_starts.append((self.k, PHASE_CODES[phase]))
        spec = self.drive.spec
        if phase is Phase.APPROACH:
            self.command(GripCommand(DriveMode.WIDTH, self.drive.max_opening_m))
        elif phase is Phase.CLOSE:
            self.command(
                GripCommand(DriveMode.MOTOR_SPEED, spec.close_speed_m_s / spec.link_length_m)
            )
        elif phase is Phase.RELEASE:
            self.command(
                GripCommand(DriveMode.MOTOR_SPEED, -spec.open_speed_m_s / spec.link_length_m)
            )
        elif phase in CONTROLLED and self.control_start < 0:
            self.control_start = self.k
            self.command(self.controller.reset(self.observation(phase)))

    def run_phase(self, plan: PhasePlan) -> None:
        phase = plan.phase
        if not self.contact and phase not in (Phase.APPROACH, Phase.CLOSE, Phase.RELEASE):
            return  # nothing to hold: skip to the release
        self.enter(phase)
        world, drive, dt = self.world, self.drive, self.dt
        model, data = world.model, world.data
        sd, ctrl, qpos, qvel = data.sensordata, data.ctrl, data.qpos, data.qvel
        mount_qvel = qvel[world.mount_dofs]  # views: written in place below
        mount_qfrc = data.qfrc_applied[world.mount_dofs]
        mount_damping = world.mount_damping
        ql, qr = self._qadr
        vl, vr = self._vadr
        act_z, act_w, act_m = self._act_z, self._act_wrist, self._act_motor
        truth, drive_force, drive_target = self.truth, self.drive_force, self.drive_target
        motor_force, step, multiply = drive.motor_force, mujoco.mj_step, np.multiply
        n = round(plan.duration_s / dt)
        moving = plan.z_from_m != plan.z_to_m
        swing = plan.swing_rad != 0.0
        heights = plan.mount_z_steps(n, dt) - self._z0 if moving else None
        angles = plan.wrist_steps(n, dt) if swing else None
        ctrl[act_z] = plan.mount_z(0.0) - self._z0
        ctrl[act_w] = 0.0
        controlled = phase in CONTROLLED
        sample_every, control_every, control_start = (
            self.sample_every,
            self.control_every,
            self.control_start,
        )
        k = self.k
        for i in range(n):
            if heights is not None:
                ctrl[act_z] = heights[i]
            if angles is not None:
                ctrl[act_w] = angles[i]
            ctrl[act_m] = motor_force(qpos[ql] + qpos[qr], qvel[vl] + qvel[vr])
            multiply(mount_qvel, mount_damping, out=mount_qfrc)  # explicit mount damping
            step(model, data)
            truth[k] = sd
            drive_force[k] = drive.force_n
            drive_target[k] = drive.target_m
            self.k = k
            done = k % sample_every == 0 and self.sample_sensors(k, phase)
            if controlled and (k - control_start) % control_every == 0:
                if not np.isfinite(sd).all():
                    raise SimulationError(f"physics diverged at t = {k * dt:.3f} s")
                self.command(self.controller.update(self.observation(phase)))
                done = done or bool(getattr(self.controller, "finished", False))
            k += 1
            if done:
                break
        self.k = k
        if phase is Phase.LIFT:
            self.snapshot = data.qpos.copy()
        if phase is Phase.CLOSE and not self.contact:
            self.event("no_contact")

    def sample_sensors(self, k: int, phase: Phase) -> bool:
        """Sample the sensors due at row ``k``; True when the phase should end (contact)."""
        sd, rng, samples, values = (
            self.world.data.sensordata,
            self.rng,
            self.samples,
            self.last_values,
        )
        for j, sensor in enumerate(self.sensors):
            if k % self.sensor_every[j]:
                continue
            counts, value = sensor.sample(float(sd[self.sensor_truth[j]]), rng)
            samples.append((k, j, counts, value))
            values[j] = value
        if phase is Phase.CLOSE and not self.contact:
            reading = max(values[i] for i in self.grip_index)
            if reading >= self.config.contact_threshold_n:
                self.contact = True
                self.event("contact", grip_force_n=round(reading, 4))
                return True
        return False

    def finish(self) -> dict[str, np.ndarray]:
        """Trim to the rows run and fill held values forward."""
        n, n_sensors = self.k, len(self.sensors)
        rows = np.arange(n)
        counts = np.zeros((n, n_sensors), dtype=np.int32)
        values = np.zeros((n, n_sensors))
        fresh = np.zeros((n, n_sensors), dtype=bool)
        if self.samples:
            at, which, code, reading = (np.array(c) for c in zip(*self.samples, strict=True))
            counts[at, which], values[at, which], fresh[at, which] = code, reading, True
        last = np.maximum.accumulate(np.where(fresh, rows[:, None], 0), axis=0)
        columns = np.arange(n_sensors)
        phase = np.zeros(n, dtype=np.int8)
        for start, phase_code in self.phase_starts:
            phase[start:] = phase_code
        mode = np.zeros(n, dtype=np.int8)
        value = np.zeros(n)
        for start, mode_code, v in self.command_changes:
            mode[start:] = mode_code
            value[start:] = v
        return {
            "time_s": rows * self.dt,
            "phase": phase,
            "truth": self.truth[:n],
            "counts": counts[last, columns],
            "values": values[last, columns],
            "fresh": fresh,
            "cmd_mode": mode,
            "cmd_value": value,
            "drive_force_n": self.drive_force[:n],
            "drive_target_m": self.drive_target[:n],
        }
