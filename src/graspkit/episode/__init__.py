"""Episodes: the grasp routine, its runner, labels and the minimum-force search."""

from graspkit.episode.config import EpisodeConfig
from graspkit.episode.labels import Labels
from graspkit.episode.routine import GRASP_PHASES, MIN_FORCE_PHASES, Phase
from graspkit.episode.runner import EpisodeResult, EpisodeSetup, run_episode

__all__ = [
    "GRASP_PHASES",
    "MIN_FORCE_PHASES",
    "EpisodeConfig",
    "EpisodeResult",
    "EpisodeSetup",
    "Labels",
    "Phase",
    "run_episode",
]
