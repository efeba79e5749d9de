"""The episode trace: one Arrow table of per-step columns and one JSON-ready metadata dict."""

from __future__ import annotations

import dataclasses
import math
import platform
from importlib.metadata import version
from typing import Any

import mujoco
import numpy as np
import pyarrow as pa

from graspkit.control.command import DriveMode
from graspkit.episode.labels import damage_mask
from graspkit.episode.routine import Phase
from graspkit.episode.runner import EpisodeResult

__all__ = ["FORMAT", "episode_meta", "episode_table", "jsonable"]

FORMAT = "graspkit-trace/1"


def episode_table(result: EpisodeResult) -> pa.Table:
    """Columns: ``t_s``, ``phase``, ``<sensor>.counts|value|fresh``, ``cmd.*``, ``drive.*``,
    ``damaged``, ``ctrl.<status>`` (what the controller reports of itself) and
    ``truth.<channel>``; one row per physics step."""
    columns: dict[str, pa.Array] = {
        "t_s": pa.array(result.time_s),
        "phase": _categorical(result.phase, [str(p) for p in Phase]),
    }
    for j, sensor in enumerate(result.sensors):
        columns[f"{sensor.name}.counts"] = pa.array(result.counts[:, j])
        columns[f"{sensor.name}.value"] = pa.array(result.values[:, j])
        columns[f"{sensor.name}.fresh"] = pa.array(result.fresh[:, j])
    columns["cmd.mode"] = _categorical(result.cmd_mode, [str(m) for m in DriveMode])
    columns["cmd.value"] = pa.array(result.cmd_value)
    columns["drive.force_n"] = pa.array(result.drive_force_n)
    columns["drive.target_m"] = pa.array(result.drive_target_m)
    pads = np.maximum(result.truth_column("pad_l_force_n"), result.truth_column("pad_r_force_n"))
    columns["damaged"] = pa.array(damage_mask(pads, result.setup.obj))
    for key, values in result.status.items():
        columns[f"ctrl.{key}"] = pa.array(values)
    for i, name in enumerate(result.truth_columns):
        columns[f"truth.{name}"] = pa.array(result.truth[:, i])
    return pa.table(columns)


def episode_meta(result: EpisodeResult) -> dict[str, Any]:
    """Rig, object, seed, versions, config, controller, sensors, labels and events."""
    setup = result.setup
    meta = {
        "format": FORMAT,
        "rig": {
            "name": setup.rig.name,
            "source": setup.rig.source,
            "gripper": dataclasses.asdict(setup.rig.gripper),
        },
        "object": setup.obj.to_dict(),
        "seed": setup.seed,
        "versions": {
            "graspkit": version("graspkit"),
            "mujoco": mujoco.__version__,
            "numpy": np.__version__,
            "python": platform.python_version(),
        },
        "config": dataclasses.asdict(setup.config),
        "phases": [str(p) for p in setup.phases],
        "controller": setup.controller.describe(),
        "sensors": {s.name: s.describe() for s in result.sensors},
        "labels": result.labels.to_dict(),
        "events": result.events,
        "rows": len(result.time_s),
    }
    clean: dict[str, Any] = jsonable(meta)
    return clean


def jsonable(value: Any) -> Any:
    """Plain JSON types: tuples to lists, NaN to None, infinities to ``"inf"``/``"-inf"``."""
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [jsonable(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float):
        if math.isnan(value):
            return None
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
    return value


def _categorical(codes: np.ndarray, names: list[str]) -> pa.DictionaryArray:
    return pa.DictionaryArray.from_arrays(pa.array(codes.astype(np.int8)), pa.array(names))
