"""Phases of the grasp routine and the mount motion in each."""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum

import numpy as np

from graspkit.episode.config import EpisodeConfig

__all__ = ["GRASP_PHASES", "MIN_FORCE_PHASES", "Phase", "PhasePlan", "plan_routine"]


class Phase(StrEnum):
    """Routine phases, in the order they can occur."""

    APPROACH = "approach"
    CLOSE = "close"
    SQUEEZE = "squeeze"
    SMALL_LIFT = "small_lift"
    LIFT = "lift"
    HOLD = "hold"
    SHAKE = "shake"
    SEARCH = "search"
    RELEASE = "release"


PHASE_CODES = {phase: i for i, phase in enumerate(Phase)}
CONTROLLED = frozenset(
    {Phase.SQUEEZE, Phase.SMALL_LIFT, Phase.LIFT, Phase.HOLD, Phase.SHAKE, Phase.SEARCH}
)
GRASP_PHASES = (
    Phase.APPROACH,
    Phase.CLOSE,
    Phase.SQUEEZE,
    Phase.SMALL_LIFT,
    Phase.LIFT,
    Phase.HOLD,
    Phase.SHAKE,
    Phase.RELEASE,
)
MIN_FORCE_PHASES = (
    Phase.APPROACH,
    Phase.CLOSE,
    Phase.SQUEEZE,
    Phase.SMALL_LIFT,
    Phase.LIFT,
    Phase.HOLD,
    Phase.SEARCH,
    Phase.RELEASE,
)


@dataclass(frozen=True)
class PhasePlan:
    """One phase: its longest duration and the mount's vertical move and wrist swing.

    Attributes:
        phase: Which phase.
        duration_s: Longest duration in [s] (CLOSE and SEARCH may end early).
        z_from_m: Wrist-axis height at the start in [m].
        z_to_m: Wrist-axis height at the end in [m].
        swing_rad: Wrist swing amplitude in [rad] (0: no swing).
        swing_period_s: Period of one swing in [s].
    """

    phase: Phase
    duration_s: float
    z_from_m: float
    z_to_m: float
    swing_rad: float = 0.0
    swing_period_s: float = 1.0

    def mount_z(self, t_s: float) -> float:
        """Wrist-axis height at phase time ``t_s``, a smooth (cosine) move."""
        if self.z_from_m == self.z_to_m or self.duration_s <= 0:
            return self.z_to_m
        s = min(max(t_s / self.duration_s, 0.0), 1.0)
        return self.z_from_m + (self.z_to_m - self.z_from_m) * 0.5 * (1.0 - math.cos(math.pi * s))

    def mount_z_steps(self, n: int, dt_s: float) -> np.ndarray:
        """``mount_z`` at the first ``n`` steps of the phase."""
        return np.array([self.mount_z(i * dt_s) for i in range(n)])

    def wrist_steps(self, n: int, dt_s: float) -> np.ndarray:
        """``wrist`` at the first ``n`` steps of the phase."""
        return np.array([self.wrist(i * dt_s) for i in range(n)])

    def wrist(self, t_s: float) -> float:
        """Wrist angle at phase time ``t_s`` in [rad]."""
        if self.swing_rad == 0.0:
            return 0.0
        return self.swing_rad * math.sin(2.0 * math.pi * t_s / self.swing_period_s)


def plan_routine(
    config: EpisodeConfig, phases: tuple[Phase, ...], start_z_m: float, grasp_z_m: float
) -> list[PhasePlan]:
    """The phase plans for a routine, from a wrist height above the object to grasp height."""
    c = config
    z = start_z_m
    plans = []
    for phase in phases:
        if phase is Phase.APPROACH:
            plan = PhasePlan(phase, c.approach_s, z, grasp_z_m)
        elif phase is Phase.SMALL_LIFT:
            plan = PhasePlan(phase, c.small_lift_s, z, z + c.small_lift_m)
        elif phase is Phase.LIFT:
            plan = PhasePlan(phase, c.lift_s, z, z + c.lift_m)
        elif phase is Phase.SHAKE:
            swing = math.radians(c.shake_amplitude_deg)
            plan = PhasePlan(
                phase, c.shake_swings * c.shake_period_s, z, z, swing, c.shake_period_s
            )
        else:
            duration = {
                Phase.CLOSE: c.close_timeout_s,
                Phase.SQUEEZE: c.squeeze_s,
                Phase.HOLD: c.hold_s,
                Phase.SEARCH: c.search_timeout_s,
                Phase.RELEASE: c.release_s,
            }[phase]
            plan = PhasePlan(phase, duration, z, z)
        plans.append(plan)
        z = plan.z_to_m
    return plans
