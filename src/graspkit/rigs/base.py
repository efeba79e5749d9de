"""A rig: gripper, sensors and the controllers it supports, as one preset."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from graspkit.control.base import Controller
from graspkit.errors import InvalidValueError, UnknownNameError
from graspkit.sensors.unit import Sensor
from graspkit.world.gripper import ParallelGripperSpec

__all__ = ["ControllerFactory", "Rig"]

ControllerFactory = Callable[[float, Mapping[str, str]], Controller]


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
        default_force_n: Force (target or constant) when none is given, in [N].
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

    def controller(
        self,
        name: str | None = None,
        force_n: float | None = None,
        options: Mapping[str, str] | None = None,
    ) -> Controller:
        """Build a controller of this rig.

        Raises:
            UnknownNameError: The rig has no controller of that name.
            InvalidValueError: The force is outside the gripper's range.
        """
        name = name or self.default_controller
        if name not in self.controllers:
            raise UnknownNameError("controller", name, self.controllers, f"for rig {self.name!r}")
        force = self.default_force_n if force_n is None else force_n
        self.check_force(force)
        return self.controllers[name](force, options or {})

    def check_force(self, force_n: float) -> None:
        """Raise unless ``0 < force_n <= max force`` of the gripper."""
        limit = self.gripper.drive.max_force_n
        if not 0 < force_n <= limit:
            raise InvalidValueError(
                "force", force_n, f"a force in (0, {limit:g}] N for rig {self.name!r}"
            )
