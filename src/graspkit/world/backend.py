"""The MuJoCo backend: one compiled scene, stepping, actuation and truth readout."""

from __future__ import annotations

import mujoco
import numpy as np

from graspkit.errors import SimulationError, UnknownNameError
from graspkit.world.scene import MOUNT_SERVO, TRUTH_SENSORS

__all__ = ["MujocoWorld", "truth_columns"]

_COMPONENTS = {3: ("x", "y", "z"), 4: ("w", "x", "y", "z")}


def truth_columns(model: mujoco.MjModel) -> list[str]:
    """Column names of one truth row (the flattened ``sensordata``)."""
    columns: list[str] = []
    for i, (name, _, _) in enumerate(TRUTH_SENSORS):
        dim = int(model.sensor_dim[i])
        if dim == 1:
            columns.append(name)
        else:
            columns.extend(f"{name}_{c}" for c in _COMPONENTS[dim])
    return columns


class MujocoWorld:
    """A compiled scene with its state.

    Ground truth is read from native MuJoCo sensors, so one copy of ``sensordata`` per
    step is the whole truth snapshot.

    Args:
        xml: MJCF text from ``build_scene_xml``.
    """

    def __init__(self, xml: str) -> None:
        self.model = mujoco.MjModel.from_xml_string(xml)
        self.data = mujoco.MjData(self.model)
        m = self.model
        self.truth_index = {
            name: slice(int(m.sensor_adr[i]), int(m.sensor_adr[i] + m.sensor_dim[i]))
            for i, (name, _, _) in enumerate(TRUTH_SENSORS)
        }
        self.columns = truth_columns(m)
        self._motor = m.actuator("jaw_motor").id
        self._mount = np.array(
            [m.actuator(n).id for n in ("mount_x", "mount_y", "mount_z", "wrist")]
        )
        mount_body = m.body("mount").id
        self.mount_start_m = np.array(m.body_pos[mount_body], dtype=np.float64)
        self.object_start_m = np.array(m.body_pos[m.body("object").id], dtype=np.float64)
        dofs = [int(m.jnt_dofadr[m.joint(j).id]) for j in MOUNT_SERVO]
        if dofs != list(range(dofs[0], dofs[0] + len(dofs))):
            raise RuntimeError("mount joints must be consecutive degrees of freedom")
        self.mount_dofs = slice(dofs[0], dofs[0] + len(dofs))
        self.mount_damping = -np.array([kv for _, kv in MOUNT_SERVO.values()])
        self._closure = self.truth_index["jaw_closure_m"].start
        self._closure_vel = self.truth_index["jaw_closure_vel_m_s"].start
        mujoco.mj_forward(m, self.data)

    @property
    def time_s(self) -> float:
        """Simulation time in [s]."""
        return float(self.data.time)

    @property
    def timestep_s(self) -> float:
        """Physics step in [s]."""
        return float(self.model.opt.timestep)

    def step(self) -> None:
        """Advance the physics by one step, with the mount's explicit damping."""
        d = self.data
        d.qfrc_applied[self.mount_dofs] = self.mount_damping * d.qvel[self.mount_dofs]
        mujoco.mj_step(self.model, d)

    def set_mount_target(self, xyz_m: np.ndarray, wrist_rad: float) -> None:
        """Command the wrist-axis position in world [m] and the wrist angle in [rad]."""
        ctrl = self.data.ctrl
        ctrl[self._mount[:3]] = xyz_m - self.mount_start_m
        ctrl[self._mount[3]] = wrist_rad

    def set_motor_force(self, force_n: float) -> None:
        """Closing force of the jaw motor, per pad, in [N] (negative opens)."""
        self.data.ctrl[self._motor] = force_n

    def jaw_closure_m(self) -> float:
        """Sum of both jaws' travel from fully open, in [m]."""
        return float(self.data.sensordata[self._closure])

    def jaw_closure_vel_m_s(self) -> float:
        """Rate of ``jaw_closure_m`` in [m/s]."""
        return float(self.data.sensordata[self._closure_vel])

    def column_index(self, column: str) -> int:
        """Index into ``sensordata`` of one truth column (e.g. ``"object_in_palm_z"``)."""
        try:
            return self.columns.index(column)
        except ValueError:
            raise UnknownNameError("truth column", column, self.columns) from None

    def truth(self, name: str) -> np.ndarray:
        """The current value of one truth channel (a view; copy it to keep it)."""
        view: np.ndarray = self.data.sensordata[self.truth_index[name]]
        return view

    def check_finite(self) -> None:
        """Raise ``SimulationError`` if the state has diverged."""
        if not (np.all(np.isfinite(self.data.qpos)) and np.all(np.isfinite(self.data.qvel))):
            raise SimulationError(f"physics diverged at t = {self.time_s:.3f} s")
