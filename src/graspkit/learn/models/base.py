"""What every grasp-outcome classifier offers, and the checks they share."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np
import numpy.typing as npt

from graspkit.errors import InvalidValueError

__all__ = ["GraspClassifier", "LabelCodes", "Training", "check_recordings", "flatten"]


@dataclass(frozen=True)
class Training:
    """Budget of the networks' training (seed 004, sec. VI: early stopping on validation loss).

    The paper gives neither epochs, patience, batch size nor learning rate; these are ours.

    Attributes:
        max_epochs: Most passes over the training grasps.
        patience: Epochs without a lower validation loss before stopping; the weights of the
            epoch with the lowest validation loss are restored.
        batch_size: Grasps per Adam step.
        learning_rate: Adam step size.
        weight_decay: Adam L2 penalty.
        threads: Torch intra-op threads; None means ``min(2, os.cpu_count())``.
    """

    max_epochs: int = 200
    patience: int = 20
    batch_size: int = 32
    learning_rate: float = 1e-3
    weight_decay: float = 0.0
    threads: int | None = None

    def __post_init__(self) -> None:
        for name in ("max_epochs", "patience", "batch_size"):
            if getattr(self, name) < 1:
                raise InvalidValueError(name, getattr(self, name), "an integer >= 1")
        if not (math.isfinite(self.learning_rate) and self.learning_rate > 0):
            raise InvalidValueError("learning_rate", self.learning_rate, "a rate > 0")
        if not (math.isfinite(self.weight_decay) and self.weight_decay >= 0):
            raise InvalidValueError("weight_decay", self.weight_decay, "a penalty >= 0")
        if self.threads is not None and self.threads < 1:
            raise InvalidValueError("threads", self.threads, "None or an integer >= 1")


class GraspClassifier(Protocol):
    """A classifier of recordings ``(n_grasps, T, n_channels)``, already normalised.

    ``fit`` may be called once; labels are any integers or booleans (two classes for success
    and stability, five for grasp location) and ``predict`` answers in the training labels.
    """

    @property
    def name(self) -> str:
        """Registry name, e.g. ``"LSTM"``."""
        ...

    @property
    def uses_validation(self) -> bool:
        """Whether ``fit`` uses the validation grasps (early stopping); if not, it may get none."""
        ...

    def fit(
        self, x_train: np.ndarray, y_train: np.ndarray, x_val: np.ndarray, y_val: np.ndarray
    ) -> None:
        """Train on ``x_train``/``y_train``; ``x_val``/``y_val`` only steer early stopping."""
        ...

    def predict(self, x: np.ndarray) -> np.ndarray:
        """Predicted labels, shape ``(n_grasps,)``, dtype of the training labels."""
        ...


@dataclass(frozen=True, eq=False)
class LabelCodes:
    """Training labels <-> class indices 0..K-1 (K >= 2).

    Attributes:
        classes: The sorted distinct training labels.
    """

    classes: np.ndarray

    @classmethod
    def fit(cls, y: npt.ArrayLike) -> LabelCodes:
        """The classes of training labels ``y``.

        Raises:
            InvalidValueError: Fewer than two classes.
        """
        classes = np.unique(np.asarray(y))
        if classes.size < 2:
            raise InvalidValueError("training labels", classes.tolist(), "at least two classes")
        return cls(classes)

    def encode(self, y: npt.ArrayLike, field: str = "labels") -> np.ndarray:
        """Class indices, int64; a label not seen in training is an error."""
        labels = np.asarray(y)
        codes = np.searchsorted(self.classes, labels)
        codes = np.minimum(codes, self.classes.size - 1)
        unseen = labels[self.classes[codes] != labels] if labels.size else labels
        if unseen.size:
            raise InvalidValueError(
                field, np.unique(unseen).tolist(), f"one of the training classes {self.classes}"
            )
        return codes.astype(np.int64)

    def decode(self, codes: npt.ArrayLike) -> np.ndarray:
        """Labels of class indices."""
        decoded: np.ndarray = self.classes[np.asarray(codes, dtype=np.int64)]
        return decoded


def check_recordings(
    x: npt.ArrayLike, y: npt.ArrayLike | None = None, field: str = "x"
) -> np.ndarray:
    """``x`` as float64 ``(n, T, n_channels)``; with ``y``, also one label per recording."""
    data = np.asarray(x, dtype=np.float64)
    if data.ndim != 3:
        raise InvalidValueError(field, data.shape, "shape (n_grasps, T, n_channels)")
    if y is not None and np.shape(y) != (data.shape[0],):
        raise InvalidValueError(f"labels of {field}", np.shape(y), f"shape ({data.shape[0]},)")
    return data


def flatten(x: np.ndarray) -> np.ndarray:
    """``(n, T, C) -> (n, T * C)``, time-major: the concatenated recording (seed 004, sec. V)."""
    return x.reshape(x.shape[0], -1)
