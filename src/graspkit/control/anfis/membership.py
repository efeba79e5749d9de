"""Gaussian membership function of seed 003, sec. 2.4, and its partial derivatives.

``g(x; sigma, c) = exp(-(x - c)^2 / (2 sigma^2))``, where "sigma denotes standard deviation,
c denotes the mean value, that is the clustering center" (seed 003, sec. 2.4).
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

__all__ = [
    "gaussian",
    "gaussian_array",
    "gaussian_log_partials",
    "gaussian_partials",
]

FloatArray = npt.NDArray[np.float64]


def gaussian(x: float, sigma: float, c: float) -> float:
    """``g(x; sigma, c) = exp(-(x - c)^2 / (2 sigma^2))`` (seed 003, sec. 2.4), scalar.

    Args:
        x: Input value, in input units.
        sigma: Standard deviation (> 0), in input units.
        c: Centre, in input units.

    Returns:
        Membership degree in [0, 1].
    """
    d = (x - c) / sigma
    return math.exp(-0.5 * d * d)


def gaussian_array(x: npt.ArrayLike, sigma: npt.ArrayLike, c: npt.ArrayLike) -> FloatArray:
    """Vectorised :func:`gaussian`; the arguments broadcast against each other."""
    d = (np.asarray(x, dtype=np.float64) - np.asarray(c, dtype=np.float64)) / np.asarray(
        sigma, dtype=np.float64
    )
    return np.exp(-0.5 * d * d)


def gaussian_log_partials(
    x: npt.ArrayLike, sigma: npt.ArrayLike, c: npt.ArrayLike
) -> tuple[FloatArray, FloatArray]:
    """Partial derivatives of ``ln g(x; sigma, c)`` with respect to ``c`` and ``sigma``.

    ``d ln g / d c = (x - c) / sigma^2`` and ``d ln g / d sigma = (x - c)^2 / sigma^3``.
    They stay finite where ``g`` itself underflows, which is why training uses them.

    Args:
        x: Input values, in input units.
        sigma: Standard deviations (> 0), in input units.
        c: Centres, in input units.

    Returns:
        ``(d ln g / d c, d ln g / d sigma)``, each in [1 / input unit], broadcast shape.
    """
    s = np.asarray(sigma, dtype=np.float64)
    d = np.asarray(x, dtype=np.float64) - np.asarray(c, dtype=np.float64)
    dc = d / (s * s)
    return dc, dc * d / s


def gaussian_partials(
    x: npt.ArrayLike, sigma: npt.ArrayLike, c: npt.ArrayLike
) -> tuple[FloatArray, FloatArray]:
    """Partial derivatives of ``g(x; sigma, c)`` with respect to ``c`` and ``sigma``.

    ``dg/dc = g (x - c) / sigma^2`` and ``dg/dsigma = g (x - c)^2 / sigma^3``.

    Args:
        x: Input values, in input units.
        sigma: Standard deviations (> 0), in input units.
        c: Centres, in input units.

    Returns:
        ``(dg/dc, dg/dsigma)``, each in [1 / input unit], broadcast shape.
    """
    g = gaussian_array(x, sigma, c)
    dc, ds = gaussian_log_partials(x, sigma, c)
    return g * dc, g * ds
