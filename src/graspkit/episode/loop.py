"""The stepping loop of one episode and its preallocated buffers."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from graspkit.control.base import Controller, Observation
from graspkit.control.command import DriveMode, GripCommand
from graspkit.episode.config import EpisodeConfig
from graspkit.episode.disturbance import Disturbance
from graspkit.episode.routine import CONTROLLED, PHASE_CODES, Phase, PhasePlan
from graspkit.errors import SimulationError
from graspkit.sensors.unit import Sensor
from graspkit.world.backend import MujocoWorld
from graspkit.world.drive import JawDrive

__all__ = ["MODE_CODES", "StepArrays", "StepLoop"]

MODE_CODES = {mode: i for i, mode in enumerate(DriveMode)}


@dataclass(frozen=True)
class StepArrays:
    """One row per physics step: row ``k`` holds the state at ``time_s[k]`` and the command
    applied from then on. Sensor values, commands and status hold until they change."""

    time_s: np.ndarray
    phase: np.ndarray
    truth: np.ndarray
    counts: np.ndarray
    values: np.ndarray
    fresh: np.ndarray
    cmd_mode: np.ndarray
    cmd_value: np.ndarray
    drive_force_n: np.ndarray
    drive_target_m: np.ndarray
    status: dict[str, np.ndarray]


class StepLoop:
    """Physics at its step; sensors, controller and disturbances at their own rates.

    Per step it writes only what changes every step (truth, drive force and set-point);
    sensor samples, commands, controller status and phases are written when they happen
    and filled forward by ``finish``.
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
        disturbances: Sequence[Disturbance] = (),
    ) -> None:
        self.world, self.drive, self.sensors, self.controller = world, drive, sensors, controller
        self.config, self.rng, self.disturbances = config, rng, tuple(disturbances)
        dt = world.timestep_s
        self.dt = dt
        self.sensor_truth = [
            np.array([world.column_index(c) for c in s.truth_columns]) for s in sensors
        ]
        self.sensor_every = [max(1, round(1.0 / (s.rate_hz * dt))) for s in sensors]
        self.sample_every = math.gcd(*self.sensor_every)
        self.grip_index = [i for i, s in enumerate(sensors) if s.name in grip_sensors]
        self.control_every = max(1, round(controller.period_s / dt))
        self.truth = np.empty((capacity, world.model.nsensordata))
        self.samples: list[tuple[int, int, int, float]] = []  # (row, sensor, counts, value)
        self.drive_force = np.empty(capacity)
        self.drive_target = np.empty(capacity)
        self.phase_starts: list[tuple[int, int]] = []  # (row, phase code)
        self.command_changes: list[tuple[int, int, float]] = [
            (0, MODE_CODES[drive.command.mode], drive.command.value)
        ]
        self.status_rows: list[tuple[int, Mapping[str, float]]] = []
        self._status = getattr(controller, "status", None)
        self.names = [s.name for s in sensors]
        self.last_values = [0.0] * len(sensors)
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
        """Record an event at the current row."""
        self.events.append({"t_s": round(self.k * self.dt, 6), "event": kind, **detail})

    def observation(self, phase: Phase) -> Observation:
        """What the controller sees now."""
        values = self.last_values
        grip = sum(values[i] for i in self.grip_index) / len(self.grip_index)
        readings = dict(zip(self.names, values, strict=True))
        return Observation(self.k * self.dt, str(phase), readings, grip)

    def command(self, cmd: GripCommand) -> None:
        """Hand a command to the drive, logging it when it changes."""
        d = self.world.data
        if cmd != self.drive.command:
            self.command_changes.append((self.k, MODE_CODES[cmd.mode], cmd.value))
        self.drive.set_command(cmd, float(d.qpos[self._qadr[0]] + d.qpos[self._qadr[1]]))

    def control_tick(self, phase: Phase, first: bool) -> bool:
        """One controller tick; True when the controller says the phase is over."""
        obs = self.observation(phase)
        self.command(self.controller.reset(obs) if first else self.controller.update(obs))
        if self._status is not None:
            self.status_rows.append((self.k, self._status()))
        return bool(getattr(self.controller, "finished", False))

    def enter(self, phase: Phase) -> None:
        """Start a phase: the routine's own jaw commands, or the controller's first tick."""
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
            self.control_tick(phase, first=True)

    def run_phase(self, plan: PhasePlan) -> None:
        """Step through one phase until its duration ends or it ends early."""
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
        disturbances, phase_name = self.disturbances, str(phase)
        n = round(plan.duration_s / dt)
        moving = plan.z_from_m != plan.z_to_m
        swing = plan.swing_rad != 0.0
        heights = plan.mount_z_steps(n, dt) - self._z0 if moving else None
        angles = plan.wrist_steps(n, dt) if swing else None
        ctrl[act_z] = plan.mount_z(0.0) - self._z0
        ctrl[act_w] = 0.0
        controlled = phase in CONTROLLED
        sample_every, control_every = self.sample_every, self.control_every
        k = self.k
        for i in range(n):
            if heights is not None:
                ctrl[act_z] = heights[i]
            if angles is not None:
                ctrl[act_w] = angles[i]
            ctrl[act_m] = motor_force(qpos[ql] + qpos[qr], qvel[vl] + qvel[vr])
            multiply(mount_qvel, mount_damping, out=mount_qfrc)  # explicit mount damping
            for disturbance in disturbances:
                disturbance.apply(world, k * dt, phase_name)
            step(model, data)
            truth[k] = sd
            drive_force[k] = drive.force_n
            drive_target[k] = drive.target_m
            self.k = k
            done = k % sample_every == 0 and self.sample_sensors(k, phase)
            if controlled and (k - self.control_start) % control_every == 0:
                if not np.isfinite(sd).all():
                    raise SimulationError(f"physics diverged at t = {k * dt:.3f} s")
                done = self.control_tick(phase, first=False) or done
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
        sd, rng = self.world.data.sensordata, self.rng
        samples, values = self.samples, self.last_values
        for j, sensor in enumerate(self.sensors):
            if k % self.sensor_every[j]:
                continue
            counts, value = sensor.sample(sd[self.sensor_truth[j]], rng)
            samples.append((k, j, counts, value))
            values[j] = value
        if phase is Phase.CLOSE and not self.contact:
            reading = max(values[i] for i in self.grip_index)
            if reading >= self.config.contact_threshold_n:
                self.contact = True
                self.event("contact", grip_force_n=round(reading, 4))
                return True
        return False

    def finish(self) -> StepArrays:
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
        return StepArrays(
            time_s=rows * self.dt,
            phase=phase,
            truth=self.truth[:n],
            counts=counts[last, columns],
            values=values[last, columns],
            fresh=fresh,
            cmd_mode=mode,
            cmd_value=value,
            drive_force_n=self.drive_force[:n],
            drive_target_m=self.drive_target[:n],
            status=self._status_columns(n),
        )

    def _status_columns(self, n: int) -> dict[str, np.ndarray]:
        """Controller status as columns, held between ticks (NaN before the first)."""
        if not self.status_rows:
            return {}
        keys = list(self.status_rows[0][1])
        ticks = np.array([row for row, _ in self.status_rows])
        table = np.array(
            [[status[key] for key in keys] for _, status in self.status_rows], dtype=float
        )
        latest = np.searchsorted(ticks, np.arange(n), side="right") - 1
        held = np.where(latest[:, None] >= 0, table[np.maximum(latest, 0)], np.nan)
        return {key: held[:, j] for j, key in enumerate(keys)}
