"""Model name -> factory: the single entry point of the protocol and the study."""

from __future__ import annotations

from collections.abc import Callable

from graspkit.learn.models.base import GraspClassifier, Training
from graspkit.learn.models.ffnn import FfnnClassifier
from graspkit.learn.models.lstm import LstmClassifier
from graspkit.learn.models.sthmp import SthmpClassifier
from graspkit.learn.models.svm import SvmClassifier
from graspkit.registry import Registry

__all__ = ["MODELS", "MODEL_NAMES", "ModelFactory", "make_model"]

ModelFactory = Callable[[int, Training], GraspClassifier]
"""``factory(seed, training) -> unfitted classifier``; the SVMs and ST-HMP ignore ``training``."""

MODELS: Registry[ModelFactory] = Registry("model")
MODELS.register("LSTM", lambda seed, training: LstmClassifier(seed, training))
MODELS.register("FFNN", lambda seed, training: FfnnClassifier(seed, training))
MODELS.register("SVM-RBF", lambda seed, training: SvmClassifier("rbf", seed))
MODELS.register("SVM-linear", lambda seed, training: SvmClassifier("linear", seed))
MODELS.register("SVM-poly", lambda seed, training: SvmClassifier("poly", seed))
MODELS.register("ST-HMP", lambda seed, training: SthmpClassifier(seed))

MODEL_NAMES: tuple[str, ...] = tuple(MODELS)
"""The models of seed 004, secs. V and VII, in the order of its Table I (SVM-poly last)."""


def make_model(name: str, seed: int = 0, training: Training | None = None) -> GraspClassifier:
    """An unfitted classifier.

    Raises:
        UnknownNameError: ``name`` is not in :data:`MODEL_NAMES`.
    """
    return MODELS[name](seed, training if training is not None else Training())
