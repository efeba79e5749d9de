"""Figures, snapshots and the episode report folder."""

from graspkit.report.figure import plot_episode, shade_phases
from graspkit.report.folder import episode_name, write_episode
from graspkit.report.render import render_snapshot

__all__ = ["episode_name", "plot_episode", "render_snapshot", "shade_phases", "write_episode"]
