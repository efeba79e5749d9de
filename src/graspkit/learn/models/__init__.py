"""Grasp-outcome classifiers of seed 004, sec. V, behind one protocol and one registry."""

from graspkit.learn.models.base import GraspClassifier, LabelCodes, Training, flatten
from graspkit.learn.models.ffnn import FFNN_HIDDEN, FfnnClassifier
from graspkit.learn.models.lstm import LSTM_HIDDEN, LstmClassifier
from graspkit.learn.models.net import NetClassifier, NetState, TrainingLog, torch_session
from graspkit.learn.models.registry import MODEL_NAMES, MODELS, ModelFactory, make_model
from graspkit.learn.models.sthmp import SthmpClassifier, SthmpConfig, SthmpFeatures
from graspkit.learn.models.svm import SVM_KERNELS, SvmClassifier

__all__ = [
    "FFNN_HIDDEN",
    "LSTM_HIDDEN",
    "MODELS",
    "MODEL_NAMES",
    "SVM_KERNELS",
    "FfnnClassifier",
    "GraspClassifier",
    "LabelCodes",
    "LstmClassifier",
    "ModelFactory",
    "NetClassifier",
    "NetState",
    "SthmpClassifier",
    "SthmpConfig",
    "SthmpFeatures",
    "SvmClassifier",
    "Training",
    "TrainingLog",
    "flatten",
    "make_model",
    "torch_session",
]
