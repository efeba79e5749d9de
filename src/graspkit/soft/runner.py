"""One grasp with seed 004's routine (sec. IV), recording the skin at 30 Hz.

Approach open (coils heated) above the candidate, descend until the scale feels the
fingers (or they reach the tray), switch the coils off so the fingers close passively
(CG, 16.5 s), small lift of 10 mm (SL, 1.5 s), lift, two rapid wrist swings of 10 degrees,
release. Success (lifted) and stability (still held after the swings) come from truth.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import StrEnum

import mujoco
import numpy as np

from graspkit.learn.channels import CHANNELS
from graspkit.soft.gripper import SoftGripperSpec
from graspkit.soft.scene import (
    FINGERS,
    MOUNT_JOINTS,
    TRAY_FLOOR_Z,
    PlacedObject,
    build_soft_scene_xml,
)
from graspkit.soft.sma import SmaCoil

__all__ = [
    "AfterSmallLift",
    "SoftConfig",
    "SoftGrasp",
    "SoftPhase",
    "Target",
    "fit_rows",
    "phase_lengths",
    "run_soft_grasp",
]

WRIST_DAMPING = 3.4  # assumed: N m s/rad, about 0.7 of critical for the wrist servo
SkinSampler = Callable[[dict[str, np.ndarray], np.random.Generator], tuple[np.ndarray, np.ndarray]]
# (CG values (T_cg, 28), SL values (T_sl, 28)) -> JSON-ready prediction, called after the SL
AfterSmallLift = Callable[[np.ndarray, np.ndarray], dict[str, object]]


class SoftPhase(StrEnum):
    """Phases of the seed 004 routine."""

    APPROACH = "approach"
    DESCEND = "descend"
    CG = "close_gripper"
    SL = "small_lift"
    LIFT = "lift"
    SHAKE = "shake"
    RELEASE = "release"


SOFT_PHASE_CODES = {p: i for i, p in enumerate(SoftPhase)}


@dataclass(frozen=True)
class SoftConfig:
    """Timing of the routine (seed 004, sec. IV and VII-A unless marked).

    Attributes:
        timestep_s: Physics step in [s] (assumed).
        record_hz: Skin sample rate in [Hz] (sec. IV: 30 Hz).
        approach_s: Move above the candidate, in [s] (assumed).
        descend_m_s: Descent speed in [m/s] (assumed).
        scale_trigger_n: Extra scale load that stops the descent, in [N] (assumed: 5 g).
        back_off_m: Rise after the scale's trigger so the closing fingertips, which reach
            lowest as they pass straight, sweep clear of what they landed on, in [m] (assumed).
        close_s: CG duration in [s] (sec. VII-A: 16.5 s).
        small_lift_m: SL height in [m] (sec. IV: 10 mm).
        small_lift_s: SL duration in [s] (sec. VII-A: 1.5 s).
        lift_m: Full lift in [m] (assumed).
        lift_s: Lift duration in [s] (assumed).
        swing_deg: Wrist swing amplitude in [deg] (sec. IV: 10 degrees).
        swings: Number of swings (sec. IV: twice).
        swing_period_s: Period of one swing in [s] (assumed: "rapidly").
        wrist_speed_deg_s: Top speed of the wrist servo in [deg/s] (assumed: a fast digital
            servo's ~0.045 s per 60 degrees, chosen so the lifted grasps' stability rate
            lands near seed 004's 66.26 %, sec. VI); the swings are steps at this
            speed, not sine waves.
        settle_s: Pause after the lift and after the swings before checking, in [s] (assumed).
        release_s: Open and drop, in [s] (assumed).
        held_rise_m: Rise of the object that counts as lifted, in [m] (assumed).
    """

    timestep_s: float = 0.002
    record_hz: float = 30.0
    approach_s: float = 1.0
    descend_m_s: float = 0.02
    scale_trigger_n: float = 0.049
    back_off_m: float = 0.003
    close_s: float = 16.5
    small_lift_m: float = 0.010
    small_lift_s: float = 1.5
    lift_m: float = 0.06
    lift_s: float = 1.0
    swing_deg: float = 10.0
    swings: int = 2
    swing_period_s: float = 0.3
    wrist_speed_deg_s: float = 1300.0
    settle_s: float = 0.3
    release_s: float = 1.0
    held_rise_m: float = 0.03


@dataclass(frozen=True)
class Target:
    """Where the routine grasps: centre x, y [m] and yaw [rad] of the closing direction,
    and the height of the scene's top there [m] (from the height map)."""

    x_m: float
    y_m: float
    yaw_rad: float
    top_z_m: float


@dataclass
class SoftGrasp:
    """One grasp: recorded rows at ``record_hz`` and the labels."""

    time_s: np.ndarray
    phase: np.ndarray
    counts: np.ndarray
    values: np.ndarray
    truth: dict[str, np.ndarray]
    success: bool
    stable: bool
    events: list[dict[str, object]] = field(default_factory=list)
    scene_xml: str = ""
    prediction: dict[str, object] | None = None

    def segment(self, phase: SoftPhase) -> np.ndarray:
        """Skin values (rows, 28) recorded during ``phase``."""
        rows: np.ndarray = self.values[self.phase == SOFT_PHASE_CODES[phase]]
        return rows


def run_soft_grasp(
    gripper: SoftGripperSpec,
    objects: list[PlacedObject],
    target: Target,
    skin: SkinSampler,
    rng: np.random.Generator,
    config: SoftConfig | None = None,
    after_small_lift: AfterSmallLift | None = None,
) -> SoftGrasp:
    """Run the routine on the first object of ``objects`` (the others are clutter).

    ``after_small_lift`` sees the skin values recorded so far, CG and SL at their fixed lengths
    (:func:`phase_lengths`), before the lift: what a live predictor would see."""
    c = config or SoftConfig()
    reach = gripper.wrist_to_base_m + gripper.root_drop_m  # wrist to finger roots
    above = target.top_z_m + reach + gripper.finger_length_m + 0.04
    xml = build_soft_scene_xml(gripper, objects, (target.x_m, target.y_m, above), c.timestep_s)
    sim = _SoftSim(xml, gripper, c, skin, rng)
    sim.open_fingers(target.yaw_rad)
    rest_z = float(sim.sensor("object_pos")[2])
    sim.run(SoftPhase.APPROACH, c.approach_s, z_to=0.0)
    open_down = gripper.tip_from_root_m(gripper.open_angle_rad)[1]
    sim.descend(TRAY_FLOOR_Z - 0.002 - (above - reach - open_down))  # tips 2 mm into the tray
    sim.coils_heated(False)
    sim.run(SoftPhase.CG, c.close_s)
    sim.run(SoftPhase.SL, c.small_lift_s, z_to=sim.z + c.small_lift_m)
    prediction = None
    if after_small_lift is not None:
        lengths = phase_lengths(c)
        cg, sl = (fit_rows(sim.recorded(p), lengths[p]) for p in (SoftPhase.CG, SoftPhase.SL))
        prediction = after_small_lift(cg, sl)
    sim.run(SoftPhase.LIFT, c.lift_s, z_to=sim.z + c.lift_m)
    sim.run(SoftPhase.LIFT, c.settle_s)
    success = float(sim.sensor("object_pos")[2]) - rest_z > c.held_rise_m
    sim.shake()
    sim.run(SoftPhase.SHAKE, c.settle_s)
    stable = success and float(sim.sensor("object_pos")[2]) - rest_z > c.held_rise_m
    sim.coils_heated(True)
    sim.run(SoftPhase.RELEASE, c.release_s)
    grasp = sim.result(success, stable)
    grasp.prediction = prediction
    return grasp


def phase_lengths(config: SoftConfig) -> dict[SoftPhase, int]:
    """Rows of the recorded phases at the skin's rate: CG 495, SL 45 at 30 Hz."""
    return {
        SoftPhase.CG: round(config.close_s * config.record_hz),
        SoftPhase.SL: round(config.small_lift_s * config.record_hz),
    }


def fit_rows(rows: np.ndarray, length: int) -> np.ndarray:
    """Trim to ``length`` rows or hold the last row (a phase a sample short or long)."""
    if rows.shape[0] >= length:
        return rows[:length]
    if rows.shape[0] == 0:
        return np.zeros((length, rows.shape[1]))
    return np.vstack([rows, np.repeat(rows[-1:], length - rows.shape[0], axis=0)])


class _SoftSim:
    """Stepping, explicit damping, coils and the 30 Hz recording."""

    def __init__(
        self,
        xml: str,
        gripper: SoftGripperSpec,
        c: SoftConfig,
        skin: SkinSampler,
        rng: np.random.Generator,
    ) -> None:
        self.model = mujoco.MjModel.from_xml_string(xml)
        self.data = mujoco.MjData(self.model)
        self.xml, self.gripper, self.config, self.skin, self.rng = xml, gripper, c, skin, rng
        m = self.model
        self.coil = {side: SmaCoil(gripper.sma, c.timestep_s) for side in FINGERS}
        self.coils_heated(True)
        self._sma = [m.actuator(f"{s}_sma").id for s in FINGERS]
        self._mount = [m.actuator(j).id for j in MOUNT_JOINTS]
        mount_dofs = [int(m.jnt_dofadr[m.joint(j).id]) for j in MOUNT_JOINTS]
        finger_dofs = [
            int(m.jnt_dofadr[m.joint(f"{s}_j{k}").id])
            for s in FINGERS
            for k in range(gripper.segments)
        ]
        # Explicit damping (see world/scene.py: implicit damping upstream of a contact drifts).
        self._dofs = np.array(mount_dofs + finger_dofs)
        self._damping = -np.array(
            [400.0, 400.0, 400.0, WRIST_DAMPING] + [gripper.damping_n_m_s_rad] * len(finger_dofs)
        )
        self._adr = {
            m.sensor(i).name: (int(m.sensor_adr[i]), int(m.sensor_dim[i])) for i in range(m.nsensor)
        }
        self.z = 0.0
        self.yaw = 0.0
        self.k = 0
        self._next_record_s = 0.0
        self.rows: list[tuple[float, int, np.ndarray, np.ndarray, np.ndarray]] = []
        self.events: list[dict[str, object]] = []
        mujoco.mj_forward(m, self.data)

    def sensor(self, name: str) -> np.ndarray:
        adr, dim = self._adr[name]
        values: np.ndarray = self.data.sensordata[adr : adr + dim]
        return values

    def coils_heated(self, on: bool) -> None:
        for coil in self.coil.values():
            coil.heated = on

    def open_fingers(self, yaw: float) -> None:
        """Start with hot coils and the fingers at their open balance."""
        g, m, d = self.gripper, self.model, self.data
        for coil in self.coil.values():
            coil.fraction = 1.0
        open_angle = g.open_angle_rad
        for side in FINGERS:
            for k in range(g.segments):
                d.qpos[m.jnt_qposadr[m.joint(f"{side}_j{k}").id]] = open_angle
        self.yaw = yaw
        d.qpos[m.jnt_qposadr[m.joint("wrist").id]] = yaw
        d.ctrl[self._mount[3]] = yaw
        mujoco.mj_forward(m, d)

    def step(self, phase: SoftPhase) -> None:
        m, d = self.model, self.data
        for side, act in zip(FINGERS, self._sma, strict=True):
            d.ctrl[act] = -self.coil[side].step()
        d.qfrc_applied[self._dofs] = self._damping * d.qvel[self._dofs]
        mujoco.mj_step(m, d)
        t = self.k * self.config.timestep_s
        if t + 1e-9 >= self._next_record_s:  # a 30 Hz clock, not a step decimation
            self.record(phase)
            self._next_record_s += 1.0 / self.config.record_hz
        self.k += 1

    def record(self, phase: SoftPhase) -> None:
        truth = {}
        for side in FINGERS:
            truth[f"{side}.acc"] = self.sensor(f"{side}_acc").copy()
            truth[f"{side}.gyro"] = self.sensor(f"{side}_gyro").copy()
            truth[f"{side}.mag"] = self.sensor(f"{side}_mag").copy()
            truth[f"{side}.pressure_forces"] = np.array(
                [self.sensor(f"{side}_p{i}")[0] for i in range(1, 6)]
            )
        counts, values = self.skin(truth, self.rng)
        state = np.concatenate(
            [
                self.sensor("object_pos"),
                self.sensor("object_in_palm"),
                self.sensor("scale"),
                [self.sensor(j)[0] for j in MOUNT_JOINTS],
                self.sensor("l_curl"),
                self.sensor("r_curl"),
                [self.coil["l"].fraction],
                *(truth[f"{s}.pressure_forces"] for s in FINGERS),
            ]
        )
        self.rows.append(
            (self.k * self.config.timestep_s, SOFT_PHASE_CODES[phase], counts, values, state)
        )

    def run(self, phase: SoftPhase, duration_s: float, z_to: float | None = None) -> None:
        """Hold or move the mount (cosine profile) for a duration."""
        self._event(phase)
        n = max(1, round(duration_s / self.config.timestep_s))
        z0, z1 = self.z, self.z if z_to is None else z_to
        for i in range(n):
            s = (i + 1) / n
            self.z = z0 + (z1 - z0) * 0.5 * (1 - math.cos(math.pi * s))
            self.data.ctrl[self._mount[2]] = self.z
            self.step(phase)

    def shake(self) -> None:
        """Step the wrist servo to +-swing and back, ``swings`` times, at its top speed."""
        c = self.config
        self._event(SoftPhase.SHAKE)
        amplitude = math.radians(c.swing_deg)
        max_step = math.radians(c.wrist_speed_deg_s) * c.timestep_s
        targets = [self.yaw + s * amplitude for _ in range(c.swings) for s in (1.0, -1.0)]
        command = self.yaw
        for target in [*targets, self.yaw]:
            for _ in range(max(1, round(c.swing_period_s / 2 / c.timestep_s))):
                command += min(max(target - command, -max_step), max_step)
                self.data.ctrl[self._mount[3]] = command
                self.step(SoftPhase.SHAKE)

    def _event(self, phase: SoftPhase | str) -> None:
        self.events.append(
            {
                "t_s": round(self.k * self.config.timestep_s, 4),
                "event": "phase",
                "phase": str(phase),
            }
        )

    def descend(self, lowest_z: float) -> None:
        """Go down until the scale reads the trigger load more than before, or ``lowest_z``."""
        c = self.config
        self._event(SoftPhase.DESCEND)
        baseline = float(self.sensor("scale")[0])
        while self.z > lowest_z:
            self.z -= c.descend_m_s * c.timestep_s
            self.data.ctrl[self._mount[2]] = self.z
            self.step(SoftPhase.DESCEND)
            if float(self.sensor("scale")[0]) - baseline > c.scale_trigger_n:
                self.events.append(
                    {"t_s": round(self.k * c.timestep_s, 4), "event": "scale_contact"}
                )
                break
        self.run(SoftPhase.DESCEND, 0.2, z_to=self.z + c.back_off_m)

    def recorded(self, phase: SoftPhase) -> np.ndarray:
        """Skin values recorded so far in ``phase``, shape (rows, 28)."""
        code = SOFT_PHASE_CODES[phase]
        rows = [row[3] for row in self.rows if row[1] == code]
        return np.array(rows) if rows else np.empty((0, len(CHANNELS)))

    def result(self, success: bool, stable: bool) -> SoftGrasp:
        t, phase, counts, values, state = zip(*self.rows, strict=True)
        state_arr = np.array(state)
        names = (
            [
                "object_x",
                "object_y",
                "object_z",
                "palm_object_x",
                "palm_object_y",
                "palm_object_z",
                "scale_n",
            ]
            + [f"{j}" for j in MOUNT_JOINTS]
            + ["l_curl", "r_curl", "sma_fraction"]
            + [f"{s}_p{i}_n" for s in FINGERS for i in range(1, 6)]
        )
        truth = {name: state_arr[:, i] for i, name in enumerate(names)}
        return SoftGrasp(
            np.array(t),
            np.array(phase, dtype=np.int8),
            np.array(counts),
            np.array(values),
            truth,
            success,
            stable,
            self.events,
            self.xml,
        )
