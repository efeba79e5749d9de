"""Subtractive clustering (Chiu 1994), the rule-finding step of seed 003, sec. 2.4.

S. L. Chiu, "Fuzzy model identification based on cluster estimation", J. Intelligent and Fuzzy
Systems 2(3), 1994. Every data point is a candidate centre; its potential is a sum of Gaussians
of its distances to all points. The point of highest potential becomes a centre, the potential
around it is subtracted, and the search repeats until the remaining potential is too low. Seed
003 makes one rule per centre ("each clustering center would correspond to one rule").

Deterministic: ties between equal potentials go to the lowest row index.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import numpy.typing as npt

from graspkit.errors import InvalidValueError

__all__ = ["Clusters", "subtractive_clustering"]

FloatArray = npt.NDArray[np.float64]

_BLOCK_ROWS = 1024  # potentials are summed over row blocks to bound memory to ~8 MB per block


class Clusters(NamedTuple):
    """Result of :func:`subtractive_clustering` (``M`` centres in ``D`` dimensions).

    Attributes:
        centres: ``(M, D)`` cluster centres, in the units of the data columns.
        sigmas: ``(D,)`` Gaussian standard deviation per column, ``r_a * range_j / sqrt(8)``,
            in the units of the data columns (shared by all centres, as MATLAB ``genfis2``).
        potentials: ``(M,)`` potential of each centre when accepted, relative to the first.
        indices: ``(M,)`` row index of each centre in the data.
    """

    centres: FloatArray
    sigmas: FloatArray
    potentials: FloatArray
    indices: npt.NDArray[np.intp]

    @property
    def n_clusters(self) -> int:
        """Number of centres ``M`` found."""
        return int(self.centres.shape[0])


def subtractive_clustering(
    data: npt.ArrayLike,
    radius: float = 0.5,
    squash: float = 1.25,
    accept_ratio: float = 0.5,
    reject_ratio: float = 0.15,
) -> Clusters:
    """Find cluster centres by Chiu's subtractive clustering.

    Each column is scaled to [0, 1] by its range. With ``alpha = 4 / r_a^2`` the potential of
    point ``i`` is ``P_i = sum_j exp(-alpha ||x_i - x_j||^2)``. After accepting centre ``k``
    with potential ``P_k``, every potential drops by ``P_k exp(-beta ||x_i - x_k||^2)`` with
    ``beta = 4 / r_b^2``, ``r_b = squash * r_a``. A candidate with ``P_k > accept_ratio * P_1``
    is accepted; one with ``P_k < reject_ratio * P_1`` ends the search; in between it is
    accepted if ``d_min / r_a + P_k / P_1 >= 1`` (``d_min``: normalised distance to the nearest
    centre so far), otherwise its potential is set to 0 and the next candidate is tried.

    Args:
        data: ``(N, D)`` data, one row per point, any units per column; ``N >= 2``.
        radius: Range of influence ``r_a`` as a fraction of each column's range, > 0
            (Chiu suggests 0.2 to 0.5; larger gives fewer clusters).
        squash: ``r_b / r_a``, > 0 (1.25 in Chiu 1994 and MATLAB ``subclust``).
        accept_ratio: Upper potential threshold as a fraction of ``P_1``, in (0, 1].
        reject_ratio: Lower potential threshold as a fraction of ``P_1``, in [0, accept_ratio].

    Returns:
        The centres in the original units and the per-column Gaussian sigmas.

    Raises:
        InvalidValueError: Bad shape, fewer than 2 points, non-finite values, a constant column
            (zero range, named by index) or a parameter out of range.
    """
    x = np.asarray(data, dtype=np.float64)
    if x.ndim != 2 or x.shape[1] < 1:
        raise InvalidValueError("data", x.shape, "a 2-D array of shape (N, D), D >= 1")
    if x.shape[0] < 2:
        raise InvalidValueError("data", x.shape, "at least 2 points (rows)")
    if not np.all(np.isfinite(x)):
        raise InvalidValueError("data", "non-finite values", "finite numbers")
    if not 0.0 < radius < math.inf:
        raise InvalidValueError("radius", radius, "a fraction of the data range > 0, e.g. 0.5")
    if not 0.0 < squash < math.inf:
        raise InvalidValueError("squash", squash, "a finite number > 0")
    if not 0.0 < accept_ratio <= 1.0:
        raise InvalidValueError("accept_ratio", accept_ratio, "a number in (0, 1]")
    if not 0.0 <= reject_ratio <= accept_ratio:
        raise InvalidValueError("reject_ratio", reject_ratio, f"a number in [0, {accept_ratio}]")
    lo = x.min(axis=0)
    span = x.max(axis=0) - lo
    flat = np.flatnonzero(~(span > 0))
    if flat.size:
        raise InvalidValueError(
            f"data[:, {int(flat[0])}]", float(lo[flat[0]]), "a column that is not constant"
        )
    u = (x - lo) / span
    alpha = 4.0 / radius**2
    beta = 4.0 / (squash * radius) ** 2
    potential = _potentials(u, alpha)
    chosen: list[int] = []
    ratios: list[float] = []
    first = float(potential.max())
    for _ in range(u.shape[0]):
        k = int(np.argmax(potential))
        p_k = float(potential[k])
        if p_k <= 0.0 or p_k < reject_ratio * first:
            break
        if chosen and p_k <= accept_ratio * first:
            d_min = float(np.sqrt(np.min(np.sum((u[chosen] - u[k]) ** 2, axis=1))))
            if d_min / radius + p_k / first < 1.0:  # Chiu's grey zone: too close, too weak
                potential[k] = 0.0
                continue
        chosen.append(k)
        ratios.append(p_k / first)
        potential -= p_k * np.exp(-beta * np.sum((u - u[k]) ** 2, axis=1))
        np.maximum(potential, 0.0, out=potential)
    idx = np.asarray(chosen, dtype=np.intp)
    return Clusters(
        centres=x[idx].copy(),
        sigmas=radius * span / math.sqrt(8.0),
        potentials=np.asarray(ratios, dtype=np.float64),
        indices=idx,
    )


def _potentials(u: FloatArray, alpha: float) -> FloatArray:
    """``P_i = sum_j exp(-alpha ||u_i - u_j||^2)`` in row blocks."""
    sq = np.sum(u * u, axis=1)
    out = np.empty(u.shape[0], dtype=np.float64)
    for start in range(0, u.shape[0], _BLOCK_ROWS):
        stop = min(start + _BLOCK_ROWS, u.shape[0])
        d2 = sq[start:stop, None] + sq[None, :] - 2.0 * (u[start:stop] @ u.T)
        np.maximum(d2, 0.0, out=d2)
        out[start:stop] = np.sum(np.exp(-alpha * d2), axis=1)
    return out
