"""The rig protocol: what every seed system provides to the shared engine and the CLI.

A rig builds its episodes (scene from parts, sensors, routine, label rule) from a setup, makes
its controllers, lists its objects, draws its own figure, and says which commands and options
it supports. The CLI and the tests iterate the registry and ask the rig; nothing above a rig
names one.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

from graspkit.catalog import Catalog
from graspkit.control.base import Controller

if TYPE_CHECKING:
    from graspkit.episode.runner import Episode, EpisodeResult, EpisodeSetup

__all__ = ["COMMANDS", "ControllerFactory", "Rig", "RigSupport"]

# (force_n, options, max_force_n) -> controller; max_force_n is the object's force limit
# as an operator knows it from the product catalog (never simulation state).
ControllerFactory = Callable[[float, Mapping[str, str], float], Controller]

COMMANDS = ("grasp", "min-force", "dataset", "learn", "train-predictor", "reproduce")
"""CLI commands a rig may support."""


@dataclass(frozen=True)
class RigSupport:
    """What a rig supports.

    Attributes:
        commands: The CLI commands it answers (see :data:`COMMANDS`).
        max_force_n: Largest ``--force`` in [N]; None when the rig has no force set-point.
        set_prefixes: ``--set`` targets it takes: ``object``, ``episode``, ``controller``.
        studies: Campaign studies of ``graspkit dataset`` (empty: no campaigns).
    """

    commands: frozenset[str]
    max_force_n: float | None = None
    set_prefixes: frozenset[str] = field(default_factory=lambda: frozenset({"object", "episode"}))
    studies: tuple[str, ...] = ()


class Rig(Protocol):
    """A seed system as a preset on the shared engine."""

    @property
    def name(self) -> str:
        """Registry name."""
        ...

    @property
    def description(self) -> str:
        """One line for listings."""
        ...

    @property
    def source(self) -> str:
        """The seed paper(s) it follows."""
        ...

    @property
    def supports(self) -> RigSupport:
        """Commands and options it supports."""
        ...

    @property
    def example_object(self) -> str:
        """An object of its catalog it grasps well (smoke tests, examples)."""
        ...

    @property
    def controllers(self) -> Mapping[str, ControllerFactory]:
        """Controller name -> factory."""
        ...

    @property
    def default_controller(self) -> str:
        """Used when none is named."""
        ...

    @property
    def config(self) -> Any:
        """The routine preset (a frozen dataclass; ``--set episode.FIELD`` replaces fields)."""
        ...

    def controller(
        self,
        name: str | None = None,
        force_n: float | None = None,
        options: Mapping[str, str] | None = None,
        max_force_n: float | None = None,
    ) -> Controller:
        """Build one of its controllers.

        Raises:
            UnknownNameError: No controller of that name.
            InvalidValueError: A force outside the rig's range, or a force for a rig without one.
        """
        ...

    def catalog(self, extra: str | Path | None = None) -> Catalog:
        """The objects it grasps, with a user's file of objects added."""
        ...

    def build(self, setup: EpisodeSetup) -> Episode:
        """The episode of a setup: scene, sensors, routine, label rule.

        Raises:
            InvalidValueError: The setup does not fit the rig.
        """
        ...

    def figure(self, result: EpisodeResult, path: Path) -> Path:
        """Write the rig's episode figure as a PNG."""
        ...

    def describe(self) -> dict[str, object]:
        """The rig for listings (``graspkit rigs``): sensors' channels, controllers, range."""
        ...
