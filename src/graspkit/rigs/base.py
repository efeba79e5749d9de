"""A rig: gripper, sensors and the controllers it supports, as one preset."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np

from graspkit.control.base import Controller
from graspkit.episode.config import EpisodeConfig
from graspkit.errors import InvalidValueError, UnknownNameError
from graspkit.sensors.unit import Sensor
from graspkit.world.gripper import ParallelGripperSpec
from graspkit.world.scene import SceneOptions

__all__ = ["ControllerFactory", "Rig"]

# (force_n, options, max_force_n) -> controller; max_force_n is the object's force limit
# as an operator knows it from the product catalog (never simulation state).
ControllerFactory = Callable[[float, Mapping[str, str], float], Controller]


@dataclass(frozen=True)
class Rig:
    """Everything that is the same from one episode of a system to the next.

    Attributes:
        name: Registry name.
        description: One line for listings.
        source: The seed paper(s) it follows.
        gripper: Gripper geometry and drive.
        make_sensors: Builds (and calibrates) the rig's sensors from a seeded generator.
        grip_sensors: Channels whose mean is the grip-force estimate controllers see.
        controllers: Controller name -> factory(force_n, options).
        default_controller: Used when none is named.
        default_force_n: Force (target, constant or initial) when none is given, in [N].
        controller_forces: Per-controller defaults that replace ``default_force_n``.
        config: The rig's routine preset (time step, phases' timing).
        scene: The rig's contact settings (the time step comes from ``config``).
    """

    name: str
    description: str
    source: str
    gripper: ParallelGripperSpec
    make_sensors: Callable[[np.random.Generator], list[Sensor]]
    grip_sensors: tuple[str, ...]
    controllers: Mapping[str, ControllerFactory]
    default_controller: str
    default_force_n: float
    config: EpisodeConfig = field(default_factory=EpisodeConfig)
    controller_forces: Mapping[str, float] = field(default_factory=dict)
    scene: SceneOptions = field(default_factory=SceneOptions)

    def controller(
        self,
        name: str | None = None,
        force_n: float | None = None,
        options: Mapping[str, str] | None = None,
        max_force_n: float | None = None,
    ) -> Controller:
        """Build a controller of this rig.

        Raises:
            UnknownNameError: The rig has no controller of that name.
            InvalidValueError: The force is outside the gripper's range.
        """
        name = name or self.default_controller
        if name not in self.controllers:
            raise UnknownNameError("controller", name, self.controllers, f"for rig {self.name!r}")
        force = (
            self.controller_forces.get(name, self.default_force_n) if force_n is None else force_n
        )
        self.check_force(force)
        limit = self.gripper.drive.max_force_n
        cap = limit if max_force_n is None else min(max_force_n, limit)
        return self.controllers[name](force, options or {}, cap)

    def check_force(self, force_n: float) -> None:
        """Raise unless ``0 < force_n <= max force`` of the gripper."""
        limit = self.gripper.drive.max_force_n
        if not 0 < force_n <= limit:
            raise InvalidValueError(
                "force", force_n, f"a force in (0, {limit:g}] N for rig {self.name!r}"
            )
