"""Disturbances: external inputs of an experiment, applied to the world every physics step.

A disturbance is part of the experiment, not of the controller: a string pulling a block at
a set speed, coins dropped into a cup. What follows (slip, a drop) is left to the physics.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:
    from graspkit.world.backend import MujocoWorld


__all__ = ["Disturbance"]


class Disturbance(Protocol):
    """An external input to the scene."""

    @property
    def name(self) -> str:
        """Short name for the trace metadata."""
        ...

    def reset(self, world: MujocoWorld) -> None:
        """Start an episode in ``world``."""
        ...

    def apply(self, world: MujocoWorld, t_s: float, phase: str) -> None:
        """Act on the world before the physics step at time ``t_s`` in ``phase``."""
        ...

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        ...
