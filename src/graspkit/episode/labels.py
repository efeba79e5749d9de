"""Episode outcome labels, computed from simulation truth after the run (never fed back)."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from graspkit.catalog.spec import ObjectSpec
from graspkit.episode.config import EpisodeConfig
from graspkit.episode.routine import PHASE_CODES, Phase

__all__ = ["HELD_FORCE_N", "Labels", "compute_labels", "damage_mask"]

HELD_FORCE_N = 0.05  # total pad force below which nothing is held, in [N]
_HELD_PHASES = (Phase.SMALL_LIFT, Phase.LIFT, Phase.HOLD, Phase.SHAKE, Phase.SEARCH)


@dataclass(frozen=True)
class Labels:
    """What happened, from truth.

    Attributes:
        contact: The close phase ended on sensed contact.
        success: Lifted and still held at the end of the hold.
        stable: Still held after the shake (only if successful).
        slip_mm: Largest object travel relative to the pads while held, in [mm].
        peak_force_n: Largest pad normal force, in [N].
        min_force_n: Minimum grip force from a search, in [N] (NaN if not measured).
        damaged: The object's damage force was exceeded.
        damage_time_s: When it was first exceeded, in [s] (NaN if never).
        lifted_mm: Height gained at the end of the lift, in [mm].
        drop_time_s: When the object was lost from the pads while lifting or holding, in [s].
    """

    contact: bool
    success: bool
    stable: bool
    slip_mm: float
    peak_force_n: float
    min_force_n: float
    damaged: bool
    damage_time_s: float
    lifted_mm: float
    drop_time_s: float

    def to_dict(self) -> dict[str, object]:
        """JSON-ready mapping (NaN becomes None)."""
        return {
            k: (None if isinstance(v, float) and math.isnan(v) else v)
            for k, v in asdict(self).items()
        }


def damage_mask(pad_force_n: np.ndarray, obj: ObjectSpec) -> np.ndarray:
    """Per row: has the damage force been exceeded at or before this row."""
    return np.maximum.accumulate(pad_force_n > obj.damage_force_n)


def compute_labels(
    time_s: np.ndarray,
    phase: np.ndarray,
    truth: dict[str, np.ndarray],
    obj: ObjectSpec,
    config: EpisodeConfig,
    contact: bool,
    min_force_n: float = math.nan,
) -> Labels:
    """Labels of one episode.

    Args:
        time_s: Row times in [s].
        phase: Row phase codes (``PHASE_CODES``).
        truth: Truth columns by name (``pad_l_force_n``, ``object_pos_z``, ...).
        obj: The object, for its damage limit.
        config: The routine, for the lift heights.
        contact: Whether the close phase sensed contact.
        min_force_n: Result of a minimum-force search, if one ran.
    """
    pads = np.maximum(truth["pad_l_force_n"], truth["pad_r_force_n"])
    total = truth["pad_l_force_n"] + truth["pad_r_force_n"]
    z = truth["object_pos_z"]
    peak = float(pads.max()) if pads.size else 0.0
    damaged_rows = np.flatnonzero(pads > obj.damage_force_n)
    rest_z = _value_at_end(z, phase, Phase.APPROACH, default=float(z[0]))
    rise_goal = config.small_lift_m + config.lift_m

    def held_at_end(p: Phase) -> bool:
        rows = np.flatnonzero(phase == PHASE_CODES[p])
        if rows.size == 0:
            return False
        last = rows[-1]
        return bool(z[last] - rest_z >= 0.5 * rise_goal and total[last] > HELD_FORCE_N)

    held = np.isin(phase, [PHASE_CODES[p] for p in _HELD_PHASES])
    lost = held & (total <= HELD_FORCE_N)
    drop_time = float(time_s[np.argmax(lost)]) if lost.any() else math.nan
    success = contact and held_at_end(Phase.HOLD)
    return Labels(
        contact=contact,
        success=success,
        stable=success and held_at_end(Phase.SHAKE),
        slip_mm=_slip_mm(truth, phase, held & ~_after_first(lost)),
        peak_force_n=peak,
        min_force_n=min_force_n,
        damaged=bool(damaged_rows.size),
        damage_time_s=float(time_s[damaged_rows[0]]) if damaged_rows.size else math.nan,
        lifted_mm=1e3 * (_value_at_end(z, phase, Phase.LIFT, default=rest_z) - rest_z),
        drop_time_s=drop_time,
    )


def _slip_mm(truth: dict[str, np.ndarray], phase: np.ndarray, rows: np.ndarray) -> float:
    """Largest travel in the pad plane (palm x, z) since the end of the squeeze."""
    x, z = truth["object_in_palm_x"], truth["object_in_palm_z"]
    squeeze = np.flatnonzero(phase == PHASE_CODES[Phase.SQUEEZE])
    if squeeze.size == 0 or not rows.any():
        return 0.0
    ref = squeeze[-1]
    travel = np.hypot(x[rows] - x[ref], z[rows] - z[ref])
    return float(1e3 * travel.max())


def _after_first(mask: np.ndarray) -> np.ndarray:
    return np.maximum.accumulate(mask) if mask.size else mask


def _value_at_end(values: np.ndarray, phase: np.ndarray, p: Phase, default: float) -> float:
    rows = np.flatnonzero(phase == PHASE_CODES[p])
    return float(values[rows[-1]]) if rows.size else default
