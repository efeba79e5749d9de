"""Learning to predict grasp outcomes from sensor-skin recordings (seed 004, secs. V-VII).

Arrays in, accuracies out: a :class:`GraspDataset` (from the simulator, from
:func:`load_recordings` or from :func:`load_dataset`), per-time-step normalisation, six
classifiers behind one registry, the 5-fold protocol and the study that reproduces the
paper's tables.
"""

from graspkit.learn.channels import CHANNELS, FINGERS, SENSOR_GROUPS, group_channels
from graspkit.learn.dataset import (
    DATASET_FORMAT,
    PHASES,
    GraspDataset,
    load_dataset,
    save_dataset,
)
from graspkit.learn.external import RecordingError, load_recordings
from graspkit.learn.models import MODEL_NAMES, MODELS, GraspClassifier, Training, make_model
from graspkit.learn.paper import (
    PAPER_DATASET,
    PAPER_LOCATION,
    PAPER_NOVEL_OBJECTS,
    PAPER_STABILITY_BEST,
    PAPER_TABLE_I,
    PublishedScore,
    paper_reference,
)
from graspkit.learn.preprocess import TimeStepNormalizer
from graspkit.learn.protocol import (
    TARGETS,
    evaluate,
    learning_curve,
    location_study,
    novel_objects,
    sensor_ablation,
    task_data,
)
from graspkit.learn.scores import (
    FoldResult,
    FoldScores,
    LearningCurve,
    LocationScores,
    NovelObjectScores,
)
from graspkit.learn.splits import FoldSplit, cross_validation_splits
from graspkit.learn.study import Progress, StudyOptions, run_study

__all__ = [
    "CHANNELS",
    "DATASET_FORMAT",
    "FINGERS",
    "MODELS",
    "MODEL_NAMES",
    "PAPER_DATASET",
    "PAPER_LOCATION",
    "PAPER_NOVEL_OBJECTS",
    "PAPER_STABILITY_BEST",
    "PAPER_TABLE_I",
    "PHASES",
    "SENSOR_GROUPS",
    "TARGETS",
    "FoldResult",
    "FoldScores",
    "FoldSplit",
    "GraspClassifier",
    "GraspDataset",
    "LearningCurve",
    "LocationScores",
    "NovelObjectScores",
    "Progress",
    "PublishedScore",
    "RecordingError",
    "StudyOptions",
    "TimeStepNormalizer",
    "Training",
    "cross_validation_splits",
    "evaluate",
    "group_channels",
    "learning_curve",
    "load_dataset",
    "load_recordings",
    "location_study",
    "make_model",
    "novel_objects",
    "paper_reference",
    "run_study",
    "save_dataset",
    "sensor_ablation",
    "task_data",
]
