"""Episodes on the shared engine: phases, routines as segments of motions, the stepping loop,
the runner, labels from truth and the minimum-force search."""

from graspkit.episode.config import EpisodeConfig
from graspkit.episode.labels import HELD_FORCE_N, LabelRule, Labels
from graspkit.episode.motions import Motion, Ramp, ServoSteps, Slew, Swing, Waypoints
from graspkit.episode.phases import HELD_PHASES, PHASE_CODES, Phase
from graspkit.episode.runner import (
    Episode,
    EpisodeResult,
    EpisodeSetup,
    ObjectPose,
    Probe,
    run_episode,
    simulate,
)
from graspkit.episode.segments import (
    Condition,
    ControllerFinished,
    ReadingAtLeast,
    ReadingRise,
    Routine,
    Segment,
)

__all__ = [
    "HELD_FORCE_N",
    "HELD_PHASES",
    "PHASE_CODES",
    "Condition",
    "ControllerFinished",
    "Episode",
    "EpisodeConfig",
    "EpisodeResult",
    "EpisodeSetup",
    "LabelRule",
    "Labels",
    "Motion",
    "ObjectPose",
    "Phase",
    "Probe",
    "Ramp",
    "ReadingAtLeast",
    "ReadingRise",
    "Routine",
    "Segment",
    "ServoSteps",
    "Slew",
    "Swing",
    "Waypoints",
    "run_episode",
    "simulate",
]
