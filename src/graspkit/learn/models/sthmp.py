"""ST-HMP features and a linear SVM on them (Madry et al. 2014, as adapted in seed 004, sec. V).

Spatio-temporal hierarchical matching pursuit: learn a dictionary over the frames of the
recording, sparse-code every frame by orthogonal matching pursuit, and max-pool the absolute
codes over a temporal pyramid. seed 004 uses 50 atoms, temporal pooling 1-2-4-8 and no
spatial pooling ("we only have five pressure sensors per finger").
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from sklearn.decomposition import MiniBatchDictionaryLearning, SparseCoder
from sklearn.exceptions import ConvergenceWarning
from sklearn.preprocessing import StandardScaler
from sklearn.svm import SVC

from graspkit.errors import GraspkitError, InvalidValueError
from graspkit.learn.models.base import LabelCodes, check_recordings

__all__ = ["SthmpClassifier", "SthmpConfig", "SthmpFeatures"]


@dataclass(frozen=True)
class SthmpConfig:
    """ST-HMP settings.

    Attributes:
        n_atoms: Dictionary size (seed 004, sec. V: 50).
        levels: Temporal pyramid, segments per level (seed 004, sec. V: 1-2-4-8).
        n_nonzero: Atoms per frame code in the matching pursuit (ours; capped at the frame
            dimension).
        window: Consecutive time steps per coded frame (1: one time step).
        max_frames: Frames drawn at random from the training grasps to learn the dictionary.
        dictionary_epochs: Passes of the mini-batch dictionary learning over those frames.
        split_sign: Pool the positive and negative parts of each code apart (``2 * n_atoms``
            codes, twice the features) instead of their absolute value. Assumed on (seed 004
            does not say how it pools): after the per-time-step normalisation a class that
            differs only in the sign of a deviation is invisible to absolute pooling. Measured
            on a 2585-grasp soft-skin campaign, success from SL, 2000/585 split: absolute
            pooling 56 % (the majority class is 58 %), split signs 75 %.
    """

    n_atoms: int = 50
    levels: tuple[int, ...] = (1, 2, 4, 8)
    n_nonzero: int = 5
    window: int = 1
    max_frames: int = 20_000
    dictionary_epochs: int = 10
    split_sign: bool = True

    def __post_init__(self) -> None:
        for name in ("n_atoms", "n_nonzero", "window", "max_frames", "dictionary_epochs"):
            if getattr(self, name) < 1:
                raise InvalidValueError(name, getattr(self, name), "an integer >= 1")
        if not self.levels or min(self.levels) < 1:
            raise InvalidValueError("levels", self.levels, "segment counts >= 1")

    @property
    def n_features(self) -> int:
        """Pooled features per grasp: atoms times segments (50 * 15 = 750 in seed 004), twice
        that with split signs."""
        return self.n_atoms * sum(self.levels) * (2 if self.split_sign else 1)


class SthmpFeatures:
    """The learned dictionary and the pooled sparse codes of recordings.

    Args:
        config: Atoms, pyramid, sparsity.
        seed: Seed of the frame sample and the dictionary learning.
    """

    def __init__(self, config: SthmpConfig | None = None, seed: int = 0) -> None:
        self.config = config if config is not None else SthmpConfig()
        self.seed = seed
        self._coder: SparseCoder | None = None

    @property
    def n_features(self) -> int:
        """Length of a grasp's feature vector."""
        return self.config.n_features

    def fit(self, x: np.ndarray) -> SthmpFeatures:
        """Learn the dictionary from the frames of training recordings ``(n, T, C)``."""
        frames = self._frames(check_recordings(x))
        flat = frames.reshape(-1, frames.shape[2])
        rng = np.random.default_rng(self.seed)
        if flat.shape[0] > self.config.max_frames:
            flat = flat[rng.choice(flat.shape[0], self.config.max_frames, replace=False)]
        learner = MiniBatchDictionaryLearning(
            n_components=self.config.n_atoms,
            fit_algorithm="cd",
            max_iter=self.config.dictionary_epochs,
            batch_size=min(256, flat.shape[0]),
            random_state=int(rng.integers(2**31 - 1)),
        )
        with warnings.catch_warnings():
            # Each mini-batch step solves a warm-started lasso that later steps refine; an
            # inexact step is part of the online method, not a failure (and "cd" is several
            # times faster than "lars", which loops over frames in Python).
            warnings.simplefilter("ignore", ConvergenceWarning)
            learner.fit(flat)
        self._coder = SparseCoder(
            learner.components_,
            transform_algorithm="omp",
            transform_n_nonzero_coefs=min(self.config.n_nonzero, flat.shape[1]),
            split_sign=self.config.split_sign,
        )
        return self

    def transform(self, x: np.ndarray) -> np.ndarray:
        """Max-pooled absolute codes ``(n, n_features)``, coarse level first, atoms inner."""
        if self._coder is None:
            raise GraspkitError("ST-HMP features are not fitted")
        frames = self._frames(check_recordings(x))
        n, n_frames, dim = frames.shape
        codes = np.abs(self._coder.transform(frames.reshape(-1, dim))).reshape(n, n_frames, -1)
        pooled = [
            segment.max(axis=1)
            for level in self.config.levels
            for segment in np.array_split(codes, level, axis=1)
        ]
        return np.concatenate(pooled, axis=1)

    def _frames(self, x: np.ndarray) -> np.ndarray:
        """``(n, T - window + 1, window * C)``: each time step with the ``window - 1`` after it."""
        w = self.config.window
        n_frames = x.shape[1] - w + 1
        if n_frames < max(self.config.levels):
            raise InvalidValueError(
                "recording length", x.shape[1], f">= {max(self.config.levels) + w - 1} time steps"
            )
        return np.concatenate([x[:, i : i + n_frames] for i in range(w)], axis=2)


class SthmpClassifier:
    """ST-HMP features, standardised on the training grasps, then a linear SVM (``SVC``).

    Args:
        seed: Seed of the dictionary learning.
        config: ST-HMP settings.
        c: Penalty of the linear SVM.
    """

    name = "ST-HMP"
    uses_validation = False

    def __init__(self, seed: int = 0, config: SthmpConfig | None = None, c: float = 1.0) -> None:
        self.seed = seed
        self.features = SthmpFeatures(config, seed)
        self.c = c
        self._scaler: StandardScaler | None = None
        self._svc: SVC | None = None
        self._codes: LabelCodes | None = None

    def fit(
        self, x_train: np.ndarray, y_train: np.ndarray, x_val: np.ndarray, y_val: np.ndarray
    ) -> None:
        """Learn the dictionary and the SVM on the training grasps; validation is unused."""
        x_train = check_recordings(x_train, y_train, "x_train")
        codes = LabelCodes.fit(y_train)
        pooled = self.features.fit(x_train).transform(x_train)
        scaler = StandardScaler().fit(pooled)
        svc = SVC(kernel="linear", C=self.c, random_state=self.seed)
        svc.fit(scaler.transform(pooled), codes.encode(y_train, "y_train"))
        self._scaler, self._svc, self._codes = scaler, svc, codes

    def predict(self, x: np.ndarray) -> np.ndarray:
        """Predicted labels."""
        if self._scaler is None or self._svc is None or self._codes is None:
            raise GraspkitError("ST-HMP is not fitted")
        pooled = self.features.transform(x)
        return self._codes.decode(self._svc.predict(self._scaler.transform(pooled)))
