"""Run one episode: physics at its step, sensors and controller at their own rates."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from graspkit.catalog.spec import ObjectSpec
from graspkit.control.base import Controller
from graspkit.episode.config import EpisodeConfig
from graspkit.episode.disturbance import Disturbance
from graspkit.episode.labels import Labels, compute_labels
from graspkit.episode.loop import StepLoop
from graspkit.episode.routine import GRASP_PHASES, Phase, plan_routine
from graspkit.errors import InvalidValueError
from graspkit.sensors.unit import Sensor
from graspkit.world.backend import MujocoWorld
from graspkit.world.drive import JawDrive
from graspkit.world.scene import ObjectPose, SceneOptions, build_scene_xml

if TYPE_CHECKING:
    from graspkit.rigs.base import Rig

__all__ = ["EpisodeResult", "EpisodeSetup", "run_episode", "scene_facts"]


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
        disturbances: External inputs of an experiment (a pulling string, added coins).
        scene: Contact settings; the rig's when None (the time step comes from ``config``).
    """

    rig: Rig
    obj: ObjectSpec
    controller: Controller
    config: EpisodeConfig = field(default_factory=EpisodeConfig)
    seed: int = 0
    phases: tuple[Phase, ...] = GRASP_PHASES
    instruments: tuple[Sensor, ...] = ()
    pose: ObjectPose = field(default_factory=ObjectPose)
    disturbances: tuple[Disturbance, ...] = ()
    scene: SceneOptions | None = None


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
    status: dict[str, np.ndarray] = field(default_factory=dict)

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
    support = setup.pose.support_z_m
    grasp_z = max(
        support + obj.half_height_m, gripper.pad_half_size_m[2] + config.grasp_clearance_m
    )
    estimate = np.array(
        [setup.pose.x_m, setup.pose.y_m]
    ) + config.perception_noise_m * perception_rng.standard_normal(2)
    start = (
        float(estimate[0]),
        float(estimate[1]),
        support
        + 2 * obj.half_height_m
        + gripper.pad_half_size_m[2]
        + 0.03
        + gripper.wrist_to_pad_m,
    )
    scene = dataclasses.replace(setup.scene or rig.scene, timestep_s=config.timestep_s)
    xml = build_scene_xml(gripper, obj, scene, setup.pose, start)
    world = MujocoWorld(xml)
    sensors = [*rig.make_sensors(build_rng), *setup.instruments]
    names = [s.name for s in sensors]
    missing = [g for g in rig.grip_sensors if g not in names]
    if missing:
        raise InvalidValueError("rig.grip_sensors", missing, f"channels among {names}")
    facts = scene_facts(obj, rig, config)
    for sensor in sensors:
        sensor.reset(facts)
    for disturbance in setup.disturbances:
        disturbance.reset(world)
    plans = plan_routine(config, setup.phases, start[2], grasp_z + gripper.wrist_to_pad_m)
    loop = StepLoop(
        world,
        JawDrive(gripper, config.timestep_s),
        sensors,
        rig.grip_sensors,
        controller,
        config,
        noise_rng,
        sum(round(p.duration_s / config.timestep_s) for p in plans) + 1,
        setup.disturbances,
    )
    for plan in plans:
        loop.run_phase(plan)
    arrays = loop.finish()
    truth_cols = {c: arrays.truth[:, i] for i, c in enumerate(world.columns)}
    labels = compute_labels(
        arrays.time_s,
        arrays.phase,
        truth_cols,
        obj,
        config,
        loop.contact,
        getattr(controller, "min_force_n", math.nan),
    )
    if labels.damaged:
        loop.events.append(
            {
                "t_s": labels.damage_time_s,
                "event": "damage",
                "limit_n": obj.damage_force_n,
                "peak_force_n": labels.peak_force_n,
            }
        )
    if not math.isnan(labels.drop_time_s):
        loop.events.append({"t_s": labels.drop_time_s, "event": "drop"})
    loop.events.sort(key=lambda e: float(e["t_s"]))  # type: ignore[arg-type]
    return EpisodeResult(
        setup=setup,
        truth_columns=world.columns,
        sensors=sensors,
        events=loop.events,
        labels=labels,
        snapshot_qpos=loop.snapshot,
        scene_xml=xml,
        **{f.name: getattr(arrays, f.name) for f in dataclasses.fields(arrays)},
    )


def scene_facts(obj: ObjectSpec, rig: Rig, config: EpisodeConfig) -> dict[str, object]:
    """Physical facts of the scene that sensor models need (never given to controllers)."""
    return {
        "friction": obj.friction,
        "surface": obj.surface,
        "object_half_width_m": obj.grasp_width_m / 2,
        "pad_half_size_m": rig.gripper.pad_half_size_m,
        "timestep_s": config.timestep_s,
    }
