"""The episode report folder: trace, metadata, the rig's figure and a snapshot."""

from __future__ import annotations

from pathlib import Path

from graspkit.episode.runner import EpisodeResult
from graspkit.trace.format import episode_meta, episode_table
from graspkit.trace.io import write_folder

__all__ = ["FIGURE_FILE", "SNAPSHOT_FILE", "episode_name", "write_episode"]

FIGURE_FILE = "figure.png"
SNAPSHOT_FILE = "snapshot.png"


def episode_name(result: EpisodeResult) -> str:
    """Folder name: ``<rig>-<object>-<controller>-s<seed>``."""
    s = result.setup
    return f"{s.rig.name}-{s.obj.name}-{s.controller.name}-s{s.seed}"


def write_episode(
    result: EpisodeResult, out: str | Path, figure: bool = True, snapshot: bool = True
) -> Path:
    """Write ``<out>/<episode_name>/`` whole or not at all; return its path."""
    table, meta = episode_table(result), episode_meta(result)

    def extras(tmp: Path) -> None:
        if figure:
            result.setup.rig.figure(result, tmp / FIGURE_FILE)
        if snapshot:
            from graspkit.world.render import render_snapshot

            render_snapshot(result.scene_xml, result.snapshot_qpos, tmp / SNAPSHOT_FILE)

    return write_folder(Path(out) / episode_name(result), table, meta, extras)
