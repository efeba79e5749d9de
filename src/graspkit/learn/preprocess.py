"""Normalisation per time step and channel across grasps (seed 004, sec. V, Preprocessing)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from graspkit.errors import InvalidValueError

__all__ = ["MIN_STD", "TimeStepNormalizer"]

MIN_STD = 1e-8
"""A standard deviation at or below this (a constant channel at one time step) counts as 1."""


@dataclass(frozen=True, eq=False)
class TimeStepNormalizer:
    """Zero mean and unit variance for every (time step, channel) cell.

    seed 004, sec. V: "we normalize the data per time step across different grasps". The
    statistics come from the training grasps only (:meth:`fit`) and are applied unchanged to
    validation and test grasps (:meth:`transform`), so no held-out grasp leaks into them.

    Attributes:
        mean: Mean over the training grasps, shape ``(T, n_channels)``, in sensor units.
        std: Standard deviation over the training grasps, same shape; cells with a standard
            deviation <= :data:`MIN_STD` hold 1, so they are only centred.
    """

    mean: np.ndarray
    std: np.ndarray

    @classmethod
    def fit(cls, x: npt.ArrayLike) -> TimeStepNormalizer:
        """Statistics of training recordings ``x`` of shape ``(n_grasps >= 1, T, n_channels)``."""
        data = np.asarray(x, dtype=np.float64)
        if data.ndim != 3 or data.shape[0] < 1:
            raise InvalidValueError("x", data.shape, "shape (n_grasps >= 1, T, n_channels)")
        mean = data.mean(axis=0)
        std = data.std(axis=0)
        std = np.where(std > MIN_STD, std, 1.0)
        mean.setflags(write=False)
        std.setflags(write=False)
        return cls(mean, std)

    def transform(self, x: npt.ArrayLike) -> np.ndarray:
        """``(x - mean) / std`` for recordings of shape ``(n_grasps, T, n_channels)``."""
        data = np.asarray(x, dtype=np.float64)
        if data.ndim != 3 or data.shape[1:] != self.mean.shape:
            raise InvalidValueError(
                "x", data.shape, f"shape (n_grasps, {self.mean.shape[0]}, {self.mean.shape[1]})"
            )
        out: np.ndarray = (data - self.mean) / self.std
        return out
