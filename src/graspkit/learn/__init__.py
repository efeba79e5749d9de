"""Learning to predict grasp outcomes from sensor-skin recordings (seed 004, secs. V-VII).

Arrays in, accuracies out: a :class:`GraspDataset` (from the simulator, from
:func:`load_recordings` or from :func:`load_dataset`), per-time-step normalisation, six
classifiers behind one registry, the 5-fold protocol, the study that reproduces the
paper's tables, and a predictor saved to disk for live prediction after the small lift.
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
from graspkit.learn.predictor import (
    PREDICTOR_FORMAT,
    SAVABLE_MODELS,
    GraspPrediction,
    GraspPredictor,
    PredictorError,
    TargetFit,
    load_predictor,
    train_predictor,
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
from graspkit.learn.report import render_tables, study_tables, write_study_report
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
    "PREDICTOR_FORMAT",
    "SAVABLE_MODELS",
    "SENSOR_GROUPS",
    "TARGETS",
    "FoldResult",
    "FoldScores",
    "FoldSplit",
    "GraspClassifier",
    "GraspDataset",
    "GraspPrediction",
    "GraspPredictor",
    "LearningCurve",
    "LocationScores",
    "NovelObjectScores",
    "PredictorError",
    "Progress",
    "PublishedScore",
    "RecordingError",
    "StudyOptions",
    "TargetFit",
    "TimeStepNormalizer",
    "Training",
    "cross_validation_splits",
    "evaluate",
    "group_channels",
    "learning_curve",
    "load_dataset",
    "load_predictor",
    "load_recordings",
    "location_study",
    "make_model",
    "novel_objects",
    "paper_reference",
    "render_tables",
    "run_study",
    "save_dataset",
    "sensor_ablation",
    "study_tables",
    "task_data",
    "train_predictor",
    "write_study_report",
]
