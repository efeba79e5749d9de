"""External inputs of experiments (implement ``Disturbance``): a pulling string, added mass."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from graspkit.errors import InvalidValueError

if TYPE_CHECKING:
    from graspkit.world.backend import MujocoWorld

__all__ = ["AddedMass", "HandAway", "StringPull"]


@dataclass
class StringPull:
    """A string between the object and a point moving at constant speed (seed 003, sec. 2.2:
    "the wood block was drawn to slip between the two fingers").

    The string is a spring-damper that can only pull; its tension builds while friction
    holds, so the contact goes from stick through partial slip to sliding on its own.

    Attributes:
        speed_m_s: Speed of the pulling point in [m/s].
        direction: Unit vector of the pull in the world frame.
        start_s: When the pull starts, in [s] of episode time.
        phase: Phase in which pulling happens (pulling pauses outside it).
        stiffness_n_per_m: String stiffness in [N/m] (assumed: a motor-driven cable; MuJoCo's
            soft contacts lift off when sliding faster than about 40 mm/s, so a soft string
            whose stick-slip releases at higher speed would be an artefact).
        damping_n_s_per_m: String damping in [N s/m] (assumed).
    """

    speed_m_s: float
    direction: tuple[float, float, float] = (1.0, 0.0, 0.0)
    start_s: float = 0.0
    phase: str = "hold"
    stiffness_n_per_m: float = 300.0
    damping_n_s_per_m: float = 5.0
    name: str = "string-pull"
    _body: int = field(default=-1, init=False, repr=False)
    _anchor: np.ndarray = field(default_factory=lambda: np.zeros(3), init=False, repr=False)
    _started: float = field(default=math.nan, init=False, repr=False)

    def __post_init__(self) -> None:
        if not self.speed_m_s > 0:
            raise InvalidValueError("pull speed_m_s", self.speed_m_s, "a positive speed in m/s")

    def reset(self, world: MujocoWorld) -> None:
        """Tie the string to the object."""
        self._body = world.model.body("object").id
        self._started = math.nan

    def apply(self, world: MujocoWorld, t_s: float, phase: str) -> None:
        """Spring-damper tension towards the moving point, pulling only."""
        data = world.data
        if phase != self.phase or t_s < self.start_s:
            data.xfrc_applied[self._body, :3] = 0.0
            return
        u = np.asarray(self.direction, dtype=np.float64)
        position = data.xpos[self._body]
        if math.isnan(self._started):
            self._started = t_s
            self._anchor = position.copy()
        point = self._anchor + u * self.speed_m_s * (t_s - self._started)
        stretch = float(u @ (point - position))
        rate = self.speed_m_s - float(u @ data.cvel[self._body, 3:])
        tension = max(0.0, self.stiffness_n_per_m * stretch + self.damping_n_s_per_m * rate)
        data.xfrc_applied[self._body, :3] = tension * u

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {
            "name": self.name,
            "speed_m_s": self.speed_m_s,
            "direction": list(self.direction),
            "start_s": self.start_s,
            "stiffness_n_per_m": self.stiffness_n_per_m,
        }


@dataclass
class AddedMass:
    """Mass added to the object at set times, like coins dropped into a cup (seed 003, sec. 3.2).

    Attributes:
        times_s: When each increment lands, in [s] from the start of ``phase``.
        mass_kg: Mass of one increment in [kg].
        phase: Phase whose start the times count from.
    """

    times_s: tuple[float, ...]
    mass_kg: float
    phase: str = "hold"
    name: str = "added-mass"
    _body: int = field(default=-1, init=False, repr=False)
    _base: tuple[float, np.ndarray] = field(default=(0.0, np.zeros(3)), init=False, repr=False)
    _phase_start: float = field(default=math.nan, init=False, repr=False)
    _added: int = field(default=0, init=False, repr=False)

    def reset(self, world: MujocoWorld) -> None:
        """Remember the object's own mass and inertia."""
        m = world.model
        self._body = m.body("object").id
        self._base = (float(m.body_mass[self._body]), m.body_inertia[self._body].copy())
        self._phase_start = math.nan
        self._added = 0

    def apply(self, world: MujocoWorld, t_s: float, phase: str) -> None:
        """Add the increments that are due (inertia scaled with the mass)."""
        if phase != self.phase:
            return
        if math.isnan(self._phase_start):
            self._phase_start = t_s
        due = sum(1 for t in self.times_s if t_s - self._phase_start >= t)
        if due != self._added:
            self._added = due
            mass, inertia = self._base
            scale = (mass + due * self.mass_kg) / mass
            world.model.body_mass[self._body] = mass * scale
            world.model.body_inertia[self._body] = inertia * scale

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {
            "name": self.name,
            "times_s": list(self.times_s),
            "mass_kg": self.mass_kg,
            "phase": self.phase,
        }


@dataclass
class HandAway:
    """The supporting hand goes away (seed 003, sec. 3.2: "the tomato was placed between two
    fingers of end-effector by hand firstly ... till we moved the hand away").

    It lowers gently by ``drop_m`` over ``duration_s`` (the object's weight passes to the
    fingers), then clears away fast by ``clear_m`` so nothing supports the object any more.

    Attributes:
        start_s: When the hand starts moving, in [s] from the start of ``phase``.
        drop_m: Gentle lowering in [m].
        duration_s: Time of the gentle lowering in [s].
        clear_m: Further fast drop in [m], over ``0.2 * duration_s``.
        phase: Phase whose start ``start_s`` counts from.
    """

    start_s: float = 0.0
    drop_m: float = 0.012
    duration_s: float = 0.5
    clear_m: float = 0.05
    phase: str = "hold"
    name: str = "hand-away"
    _actuator: int = field(default=-1, init=False, repr=False)
    _phase_start: float = field(default=math.nan, init=False, repr=False)

    def reset(self, world: MujocoWorld) -> None:
        """Find the hand."""
        self._actuator = world.model.actuator("hand").id
        self._phase_start = math.nan

    def apply(self, world: MujocoWorld, t_s: float, phase: str) -> None:
        """Lower the hand smoothly once the phase has run ``start_s``, then clear it."""
        if phase != self.phase:
            return
        if math.isnan(self._phase_start):
            self._phase_start = t_s
        t = t_s - self._phase_start - self.start_s
        lowered = _smooth(t / self.duration_s) * self.drop_m
        cleared = _smooth((t - self.duration_s) / (0.2 * self.duration_s)) * self.clear_m
        world.data.ctrl[self._actuator] = -(lowered + cleared)

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {
            "name": self.name,
            "start_s": self.start_s,
            "drop_m": self.drop_m,
            "duration_s": self.duration_s,
            "clear_m": self.clear_m,
            "phase": self.phase,
        }


def _smooth(s: float) -> float:
    """Cosine ramp from 0 to 1 over s in [0, 1]."""
    s = min(max(s, 0.0), 1.0)
    return 0.5 * (1.0 - math.cos(math.pi * s))
