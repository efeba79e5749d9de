"""The columnar trace (Parquet + JSON metadata): build, write atomically, read."""

from graspkit.trace.format import FORMAT, episode_meta, episode_table, jsonable
from graspkit.trace.io import META_FILE, TRACE_FILE, Trace, read_trace, write_folder

__all__ = [
    "FORMAT",
    "META_FILE",
    "TRACE_FILE",
    "Trace",
    "episode_meta",
    "episode_table",
    "jsonable",
    "read_trace",
    "write_folder",
]
