"""The record of a run: what the stepping loop logged, as one row per physics step."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from graspkit.episode.loop import StepLoop

__all__ = ["CommandLog", "StepArrays", "step_arrays"]


@dataclass(frozen=True)
class CommandLog:
    """One actuator group's commands, one row per physics step (held between changes).

    Attributes:
        modes: The mode names, in the order first seen.
        mode: Per step, the index into ``modes`` (-1 before the first command).
        values: Per step, the command's values (NaN before the first), shape (steps, width).
    """

    modes: tuple[str, ...]
    mode: np.ndarray
    values: np.ndarray


@dataclass(frozen=True)
class StepArrays:
    """One row per physics step: row ``k`` holds the state after step ``k`` (time ``k dt``) and
    the commands applied from then on. Sensor values, commands and status hold until they
    change."""

    time_s: np.ndarray
    phase: np.ndarray
    truth: np.ndarray
    counts: np.ndarray
    values: np.ndarray
    fresh: np.ndarray
    commands: dict[str, CommandLog]
    drives: dict[str, np.ndarray]
    status: dict[str, np.ndarray]


def step_arrays(loop: StepLoop) -> StepArrays:
    """Trim to the steps run and fill held values forward."""
    n, n_channels = loop.k, len(loop.channels)
    rows = np.arange(n)
    counts = np.zeros((n, n_channels), dtype=np.int64)
    values = np.zeros((n, n_channels))
    fresh = np.zeros((n, n_channels), dtype=bool)
    for j, samples in enumerate(loop.samples):
        if not samples:
            continue
        at = np.array([s[0] for s in samples])
        cols = loop.slices[j]
        counts[at, cols] = np.array([s[1] for s in samples], dtype=np.int64)
        values[at, cols] = np.array([s[2] for s in samples], dtype=np.float64)
        fresh[at, cols] = True
    last = np.maximum.accumulate(np.where(fresh, rows[:, None], 0), axis=0)
    columns = np.arange(n_channels)
    phase = np.zeros(n, dtype=np.int8)
    for start, code in loop.phase_starts:
        phase[start:] = code
    return StepArrays(
        time_s=rows * loop.dt,
        phase=phase,
        truth=loop.truth[:n],
        counts=counts[last, columns],
        values=values[last, columns],
        fresh=fresh,
        commands={g: _command_log(log, n) for g, log in loop.command_log.items()},
        drives={
            f"{group}.{name}": column[:n]
            for group, drive in loop.world.drives.items()
            for name, column in drive.columns().items()
        },
        status=_status_columns(loop, n),
    )


def _status_columns(loop: StepLoop, n: int) -> dict[str, np.ndarray]:
    """Controller status as columns, held between ticks (NaN before the first)."""
    if not loop.status_rows:
        return {}
    keys = list(loop.status_rows[0][1])
    ticks = np.array([row for row, _ in loop.status_rows])
    table = np.array([[status[key] for key in keys] for _, status in loop.status_rows], dtype=float)
    latest = np.searchsorted(ticks, np.arange(n), side="right") - 1
    held = np.where(latest[:, None] >= 0, table[np.maximum(latest, 0)], np.nan)
    return {key: held[:, j] for j, key in enumerate(keys)}


def _command_log(log: list[tuple[int, str, tuple[float, ...]]], n: int) -> CommandLog:
    modes = tuple(dict.fromkeys(mode for _, mode, _ in log))
    width = max((len(v) for _, _, v in log), default=1)
    mode = np.full(n, -1, dtype=np.int8)
    values = np.full((n, width), np.nan)
    for start, name, v in log:
        mode[start:] = modes.index(name)
        values[start:, : len(v)] = v
        values[start:, len(v) :] = np.nan  # a narrower command leaves no stale values
    return CommandLog(modes, mode, values)
