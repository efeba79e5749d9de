"""The columnar trace (Parquet + JSON metadata) of every rig: build, write atomically, read.

Importing the package is cheap: the table builder and reader load PyArrow on first use.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from graspkit._lazy import lazy_attributes

if TYPE_CHECKING:
    from graspkit.trace.atomic import atomic_file, atomic_folder, atomic_text
    from graspkit.trace.format import FORMAT, episode_meta, episode_table
    from graspkit.trace.io import META_FILE, TRACE_FILE, Trace, read_trace, write_folder
    from graspkit.trace.jsonable import jsonable

__all__ = [
    "FORMAT",
    "META_FILE",
    "TRACE_FILE",
    "Trace",
    "atomic_file",
    "atomic_folder",
    "atomic_text",
    "episode_meta",
    "episode_table",
    "jsonable",
    "read_trace",
    "write_folder",
]

_MODULES = {
    "atomic_file": "graspkit.trace.atomic",
    "atomic_folder": "graspkit.trace.atomic",
    "atomic_text": "graspkit.trace.atomic",
    "FORMAT": "graspkit.trace.format",
    "episode_meta": "graspkit.trace.format",
    "episode_table": "graspkit.trace.format",
    "jsonable": "graspkit.trace.jsonable",
    "META_FILE": "graspkit.trace.io",
    "TRACE_FILE": "graspkit.trace.io",
    "Trace": "graspkit.trace.io",
    "read_trace": "graspkit.trace.io",
    "write_folder": "graspkit.trace.io",
}


__getattr__ = lazy_attributes(__name__, _MODULES)
