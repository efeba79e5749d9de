"""Support vector machines on the flattened, normalised recording (seed 004, sec. V, SVMs)."""

from __future__ import annotations

from types import MappingProxyType

import numpy as np
from sklearn.svm import SVC

from graspkit.errors import GraspkitError, InvalidValueError, UnknownNameError
from graspkit.learn.models.base import LabelCodes, check_recordings, flatten

__all__ = ["SVM_KERNELS", "SvmClassifier"]

SVM_KERNELS = MappingProxyType({"linear": "SVM-linear", "rbf": "SVM-RBF", "poly": "SVM-poly"})
"""scikit-learn kernel -> registry name (seed 004, Table I and sec. VII-C)."""


class SvmClassifier:
    """scikit-learn's ``SVC`` on the concatenated recording; the validation grasps are unused.

    seed 004 names the kernels but no hyperparameters; these are scikit-learn's defaults
    (``C=1``, ``gamma="scale"``, polynomial degree 3).

    Args:
        kernel: ``"linear"``, ``"rbf"`` or ``"poly"``.
        seed: Passed to ``SVC(random_state=...)``; the fit itself is deterministic.
        c: Penalty of margin violations.
        degree: Degree of the polynomial kernel.
    """

    uses_validation = False

    def __init__(self, kernel: str, seed: int = 0, c: float = 1.0, degree: int = 3) -> None:
        if kernel not in SVM_KERNELS:
            raise UnknownNameError("SVM kernel", kernel, SVM_KERNELS)
        if not c > 0:
            raise InvalidValueError("c", c, "a penalty > 0")
        self.kernel = kernel
        self.seed = seed
        self.c = c
        self.degree = degree
        self._svc: SVC | None = None
        self._codes: LabelCodes | None = None

    @property
    def name(self) -> str:
        """``"SVM-linear"``, ``"SVM-RBF"`` or ``"SVM-poly"``."""
        return SVM_KERNELS[self.kernel]

    def fit(
        self, x_train: np.ndarray, y_train: np.ndarray, x_val: np.ndarray, y_val: np.ndarray
    ) -> None:
        """Fit the SVM on the training grasps."""
        features = flatten(check_recordings(x_train, y_train, "x_train"))
        codes = LabelCodes.fit(y_train)
        svc = SVC(
            kernel=self.kernel, C=self.c, degree=self.degree, gamma="scale", random_state=self.seed
        )
        svc.fit(features, codes.encode(y_train, "y_train"))
        self._svc, self._codes = svc, codes

    def predict(self, x: np.ndarray) -> np.ndarray:
        """Predicted labels."""
        if self._svc is None or self._codes is None:
            raise GraspkitError(f"{self.name} is not fitted")
        return self._codes.decode(self._svc.predict(flatten(check_recordings(x))))
