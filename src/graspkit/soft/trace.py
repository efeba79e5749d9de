"""A soft grasp as a trace (Parquet + JSON sidecar), rows at the skin's 30 Hz."""

from __future__ import annotations

from typing import Any

import numpy as np
import pyarrow as pa

from graspkit.learn.channels import CHANNELS
from graspkit.soft.runner import SoftGrasp, SoftPhase

__all__ = ["grasp_table", "phase_rows"]


def grasp_table(grasp: SoftGrasp) -> pa.Table:
    """Columns ``t_s``, ``phase``, ``<channel>.counts``, ``<channel>.value`` (28 skin
    channels, ``graspkit.learn.CHANNELS`` order) and ``truth.<name>``."""
    columns: dict[str, Any] = {
        "t_s": pa.array(grasp.time_s),
        "phase": pa.DictionaryArray.from_arrays(
            pa.array(grasp.phase), pa.array([str(p) for p in SoftPhase])
        ),
    }
    for j, name in enumerate(CHANNELS):
        columns[f"{name}.counts"] = pa.array(grasp.counts[:, j].astype(np.int32))
        columns[f"{name}.value"] = pa.array(grasp.values[:, j])
    for name, values in grasp.truth.items():
        columns[f"truth.{name}"] = pa.array(values)
    return pa.table(columns)


def phase_rows(table: pa.Table, phase: SoftPhase) -> np.ndarray:
    """The 28 skin values of the rows of one phase, shape (rows, 28)."""
    codes = table["phase"].combine_chunks().indices.to_numpy()
    rows = codes == list(SoftPhase).index(phase)
    return np.column_stack([table[f"{name}.value"].to_numpy()[rows] for name in CHANNELS])
