"""First-level Haar DWT detail coefficients: batch (PyWavelets) and streaming."""

from __future__ import annotations

import math

import numpy as np
import pywt

__all__ = ["StreamingHaar", "haar_details"]

_INV_SQRT2 = 1.0 / math.sqrt(2.0)


def haar_details(signal: np.ndarray) -> np.ndarray:
    """Level-1 Haar detail coefficients of a whole record (seed 003, sec. 2.3), via PyWavelets.

    ``pywt.dwt(x, "haar")`` gives ``cD[k] = (x[2k] - x[2k+1]) / sqrt(2)``; an odd final
    sample is dropped so that the result matches the streaming form.
    """
    x = np.asarray(signal, dtype=np.float64)
    x = x[: x.size - x.size % 2]
    if x.size == 0:
        return np.empty(0)
    _, detail = pywt.dwt(x, "haar")
    return np.asarray(detail)


class StreamingHaar:
    """The same coefficients one sample at a time: a coefficient after every second sample.

    ``update`` returns ``None`` on the first sample of a pair and the detail coefficient on
    the second, so a 1 kHz loop gets a coefficient every 2 ms.
    """

    def __init__(self) -> None:
        self._first: float | None = None

    def reset(self) -> None:
        """Forget a half-filled pair."""
        self._first = None

    def update(self, x: float) -> float | None:
        """Feed one sample; the detail coefficient when a pair completes."""
        first = self._first
        if first is None:
            self._first = x
            return None
        self._first = None
        return (first - x) * _INV_SQRT2
