"""The shared engine on its own: a toy rig defined here alone runs on it; motions, conditions,
clocks; and the architecture's one-way flow as checks."""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from graspkit.catalog import Catalog, ObjectSpec
from graspkit.control.base import Controller, Observation
from graspkit.control.command import Commands, JointTargets
from graspkit.episode import (
    PHASE_CODES,
    Episode,
    EpisodeResult,
    EpisodeSetup,
    LabelRule,
    Phase,
    Ramp,
    ReadingAtLeast,
    Segment,
    ServoSteps,
    Slew,
    Swing,
    Waypoints,
    run_episode,
)
from graspkit.rigs.base import ControllerFactory, RigSupport
from graspkit.sensors import calibrated_fsr
from graspkit.sensors.base import Sensor
from graspkit.trace import episode_table, read_trace, write_folder
from graspkit.trace.format import episode_meta
from graspkit.world.mjcf import Mjcf
from graspkit.world.parts import PlacedObject, PlacedObjects, PositionServos, Table, quat_about_z
from graspkit.world.parts.base import Drive
from graspkit.world.scene import compose

SRC = Path(__file__).resolve().parents[1] / "src" / "graspkit"

# ---------------------------------------------------------------- a toy rig, defined here alone

BOX = ObjectSpec(
    name="box",
    shape="box",
    size_m=(0.02, 0.02, 0.02),
    mass_kg=0.05,
    friction=0.3,
    stiffness_n_per_m=math.inf,
    relaxed_fraction=1.0,
    relaxation_s=1.0,
    damage_force_n=math.inf,
)


@dataclass(frozen=True)
class Pusher:
    """A finger on a slide along x (group ``finger``, channel ``x``) with a force plate."""

    name: str = "pusher"

    def build(self, doc: Mjcf) -> None:
        body = ET.SubElement(doc.worldbody, "body", name="finger", pos="-0.06 0 0.02")
        ET.SubElement(body, "joint", name="finger_x", type="slide", axis="1 0 0", armature="1")
        ET.SubElement(body, "geom", name="finger", type="box", size="0.005 0.01 0.01", mass="0.1")
        ET.SubElement(body, "site", name="tip", type="box", size="0.0065 0.011 0.011")
        ET.SubElement(
            doc.section("actuator"), "position", name="finger", joint="finger_x", kp="2000"
        )
        doc.truth("finger_force_n", "touch", site="tip")
        doc.truth("finger_x_m", "jointpos", joint="finger_x")
        doc.truth("object_in_palm", "framepos", objtype="xbody", objname="object")

    def drives(self) -> tuple[Drive, ...]:
        return (PositionServos("finger", {"x": "finger"}),)

    def damping(self) -> Mapping[str, float]:
        return {"finger_x": 60.0}

    def initialize(self, world: object) -> None:
        """Nothing to set."""

    def describe(self) -> dict[str, object]:
        return {"part": "pusher"}


class PushUntilFirm:
    """A controller of the toy: once the force plate reads 0.5 N, hold the finger where it is."""

    name = "push-until-firm"
    period_s = 0.01

    def reset(self, obs: Observation) -> Commands:
        return self.update(obs)

    def update(self, obs: Observation) -> Commands:
        return {}

    def describe(self) -> dict[str, object]:
        return {"name": self.name}


def _controller(force_n: float, options: Mapping[str, str], limit: float) -> Controller:
    return PushUntilFirm()


@dataclass(frozen=True)
class PusherRig:
    name: str = "pusher"
    description: str = "one finger that pushes a box along the table"
    source: str = "a test"
    example_object: str = "box"
    config: None = None

    @property
    def supports(self) -> RigSupport:
        return RigSupport(commands=frozenset({"grasp"}))

    @property
    def controllers(self) -> Mapping[str, ControllerFactory]:
        return {"push-until-firm": _controller}

    @property
    def default_controller(self) -> str:
        return "push-until-firm"

    def controller(self, name=None, force_n=None, options=None, max_force_n=None) -> Controller:  # type: ignore[no-untyped-def]
        return PushUntilFirm()

    def catalog(self, extra: object = None) -> Catalog:
        return Catalog({"box": BOX})

    def build(self, setup: EpisodeSetup) -> Episode:
        box = PlacedObject(setup.obj, 0.0, 0.0, quat_about_z(0.0), setup.obj.half_height_m)
        scene = compose("toy-pusher", [Table(), PlacedObjects([box]), Pusher()])
        sensors: list[Sensor] = [
            calibrated_fsr("plate", "finger_force_n", np.random.default_rng(0))
        ]
        routine = (
            Segment(Phase.APPROACH, 1.0, motions={"finger.x": Ramp(to=0.035)}),
            Segment(
                Phase.CLOSE,
                2.0,
                motions={"finger.x": Slew(0.02, 0.1)},
                until=ReadingAtLeast(("plate",), 0.7),
            ),
            Segment(
                Phase.HOLD,
                0.5,
                motions={"finger.x": Ramp(by=0.02)},
                controlled=True,
                requires=("contact",),
            ),
            Segment(Phase.RELEASE, 0.5, motions={"finger.x": Ramp(to=0.0)}),
        )
        rule = LabelRule(finger_forces=("finger_force_n",), rise_m=0.01, rest_phase=None)
        return Episode(
            setup, scene, sensors, routine, rule, ("plate",), {}, np.random.default_rng(setup.seed)
        )

    def figure(self, result: EpisodeResult, path: Path) -> Path:
        path.write_bytes(b"")
        return path

    def describe(self) -> dict[str, object]:
        return {"name": self.name}


@pytest.fixture(scope="module")
def pushed() -> EpisodeResult:
    rig = PusherRig()
    return run_episode(EpisodeSetup(rig, BOX, rig.controller()))  # type: ignore[arg-type]


def test_a_rig_defined_in_a_test_file_runs_on_the_engine(pushed: EpisodeResult) -> None:
    events = [e["event"] for e in pushed.events]
    assert "contact" in events and "no_contact" not in events
    assert pushed.labels.contact and not pushed.labels.success  # pressed on, never lifted
    x = pushed.truth_column("object_pos_x")
    assert 0.015 < x.max() < 0.025  # pushed 20 mm along the table, after contact
    hold = np.flatnonzero(pushed.phase == PHASE_CODES[Phase.HOLD])
    assert hold.size == 250 and pushed.fresh[:, 0].mean() == pytest.approx(0.2, abs=0.01)


def test_the_toy_writes_and_reads_the_common_trace(tmp_path: Path, pushed: EpisodeResult) -> None:
    folder = write_folder(tmp_path / "toy", episode_table(pushed), episode_meta(pushed))
    trace = read_trace(folder)
    assert trace.meta["rig"]["name"] == "pusher"
    assert list(trace.meta["scene"]["parts"]) == ["table", "objects", "pusher"]
    assert {"plate.value", "truth.finger_force_n", "truth.object_pos_x"} <= set(
        trace.table.column_names
    )
    assert trace.table.equals(episode_table(pushed))


# ---------------------------------------------------------------- motions

DT = 0.002


def test_ramp_sampled_at_the_end_reaches_the_target_on_its_last_step() -> None:
    values = Ramp(to=1.0).setpoints(0.0, 0.1, DT)
    assert len(values) == 50 and values[-1] == 1.0 and values[0] > 0.0
    assert np.all(np.diff(values) > 0)
    assert Ramp(by=0.5).final(0.0) is None  # it rests where it ended


def test_ramp_sampled_at_the_start_holds_the_path_and_then_takes_the_target() -> None:
    ramp = Ramp(by=0.5, sampled="start")
    values = ramp.setpoints(1.0, 0.1, DT)
    assert values[0] == 1.0 and values[-1] < 1.5
    assert ramp.final(1.0) == 1.5


def test_slew_stops_past_its_limit_and_swing_returns() -> None:
    down = Slew(-0.02, -0.001).setpoints(0.0, None, DT)
    assert down[-2] > -0.001 >= down[-1] and len(down) == math.ceil(0.001 / (0.02 * DT))
    swing = Swing(0.1, 0.5, sampled="start").setpoints(0.0, 1.0, DT)
    assert max(swing) == pytest.approx(0.1, abs=1e-4) and swing[0] == 0.0
    assert Swing(0.1, 0.5, sampled="start").final(0.3) == 0.3


def test_servo_steps_are_speed_limited() -> None:
    values = ServoSteps((0.2, -0.2, 0.0), 0.1, 1.0).setpoints(0.0, None, DT)
    assert len(values) == 150 and max(np.abs(np.diff([0.0, *values]))) <= 1.0 * DT + 1e-12
    assert values[49] == pytest.approx(0.1) and values[-1] == pytest.approx(0.0)  # 1 rad/s


def test_waypoints_pass_through_their_points() -> None:
    path = Waypoints((0.1, 0.3), (1.0, -1.0))
    values = path.setpoints(0.0, None, DT)
    assert len(values) == 150 and values[49] == pytest.approx(1.0) and values[-1] == -1.0
    assert path.final(0.0) == -1.0


@pytest.mark.parametrize(
    "make",
    [
        lambda: Ramp(),
        lambda: Ramp(to=1.0, by=1.0),
        lambda: Ramp(to=1.0, sampled="middle"),
        lambda: Slew(0.0, 1.0),
        lambda: Swing(0.1, 0.0),
        lambda: Waypoints((0.2, 0.1), (0.0, 1.0)),
        lambda: Segment(Phase.HOLD),
        lambda: Segment(Phase.HOLD, 1.0, motions={"mount": Ramp(by=0.1)}),
    ],
)
def test_bad_motions_and_segments_are_refused(make) -> None:  # type: ignore[no-untyped-def]
    from graspkit.errors import InvalidValueError

    with pytest.raises(InvalidValueError):
        make()


def test_a_controller_can_command_a_group_of_joints() -> None:
    servos = PositionServos("arm", {"a": "a", "b": "b"})
    with pytest.raises(Exception, match="JointTargets of 2"):
        servos.command(JointTargets((0.1,)))


# ---------------------------------------------------------------- the architecture


def _imports(path: Path) -> list[str]:
    text = path.read_text("utf-8")
    return re.findall(r"^\s*(?:from|import)\s+([\w.]+)", text, flags=re.MULTILINE)


def test_only_the_world_imports_mujoco() -> None:
    users = sorted(
        str(p.relative_to(SRC))
        for p in SRC.rglob("*.py")
        if any(name == "mujoco" or name.startswith("mujoco.") for name in _imports(p))
    )
    assert users and all(u.startswith("world/") for u in users), users


@pytest.mark.parametrize(
    "folder", ["control", "slip/detector.py", "slip/dwt.py", "slip/trend.py", "mechanics"]
)
def test_controllers_and_detectors_import_nothing_from_the_world(folder: str) -> None:
    target = SRC / folder
    files = [target] if target.is_file() else list(target.rglob("*.py"))
    for path in files:
        bad = [n for n in _imports(path) if n.startswith(("graspkit.world", "graspkit.episode"))]
        assert not bad, f"{path.relative_to(SRC)} imports {bad}"


def test_nothing_above_the_rigs_names_a_rig() -> None:
    pattern = re.compile(r"if +rig(_name)? *==|== *[A-Z_]+\.name")
    found = [
        f"{p.relative_to(SRC)}:{i + 1}"
        for p in SRC.rglob("*.py")
        for i, line in enumerate(p.read_text("utf-8").splitlines())
        if pattern.search(line)
    ]
    assert not found, found
