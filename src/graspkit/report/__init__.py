"""Figures and the episode report folder."""

from graspkit.report.figure import plot_episode, shade_phases
from graspkit.report.folder import FIGURE_FILE, SNAPSHOT_FILE, episode_name, write_episode

__all__ = [
    "FIGURE_FILE",
    "SNAPSHOT_FILE",
    "episode_name",
    "plot_episode",
    "shade_phases",
    "write_episode",
]
