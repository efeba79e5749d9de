"""Write episode folders whole or not at all; read them back."""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq

from graspkit.errors import GraspkitError

__all__ = ["META_FILE", "TRACE_FILE", "Trace", "read_trace", "write_folder"]

TRACE_FILE = "trace.parquet"
META_FILE = "meta.json"


@dataclass(frozen=True)
class Trace:
    """A trace read back: the table and its metadata."""

    table: pa.Table
    meta: dict[str, Any]
    path: Path


def write_folder(
    folder: str | Path,
    table: pa.Table,
    meta: dict[str, Any],
    extras: Callable[[Path], None] | None = None,
) -> Path:
    """Write ``trace.parquet``, ``meta.json`` and whatever ``extras(tmp_dir)`` adds.

    Everything goes to a hidden temporary folder beside ``folder`` that is renamed into
    place when complete, so a crash never leaves a half-written episode; an existing folder
    of the same name is replaced.
    """
    target = Path(folder)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent))
    try:
        pq.write_table(table, tmp / TRACE_FILE, compression="zstd")
        (tmp / META_FILE).write_text(json.dumps(meta, indent=2, allow_nan=False) + "\n", "utf-8")
        if extras is not None:
            extras(tmp)
        if target.exists():
            old = Path(
                tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".old", dir=target.parent)
            )
            os.replace(target, old / target.name)
            os.replace(tmp, target)
            shutil.rmtree(old)
        else:
            os.replace(tmp, target)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp)
    return target


def read_trace(folder: str | Path) -> Trace:
    """Read an episode folder.

    Raises:
        GraspkitError: The folder lacks a complete trace.
    """
    path = Path(folder)
    try:
        meta = json.loads((path / META_FILE).read_text("utf-8"))
        table = pq.read_table(path / TRACE_FILE)
    except (OSError, ValueError) as err:
        raise GraspkitError(f"{path} is not a complete graspkit trace: {err}") from None
    return Trace(table, meta, path)
