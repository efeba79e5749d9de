"""Short-time Fourier transform of the slip-sensor output (seed 003, sec. 2.2, Fig. 3)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import signal

__all__ = ["Spectrogram", "spectrogram"]


@dataclass(frozen=True)
class Spectrogram:
    """Power of the signal over time and frequency.

    Attributes:
        time_s: Segment centres in [s].
        frequency_hz: Frequency bins in [Hz].
        power_db: Power in [dB re 1 V^2], shape (frequencies, times).
    """

    time_s: np.ndarray
    frequency_hz: np.ndarray
    power_db: np.ndarray

    def band_power(self, low_hz: float, high_hz: float) -> np.ndarray:
        """Mean linear power in a band, per segment."""
        rows = (self.frequency_hz >= low_hz) & (self.frequency_hz <= high_hz)
        return np.asarray(np.mean(10 ** (self.power_db[rows] / 10), axis=0))


def spectrogram(
    volts: np.ndarray, sample_hz: float, segment_s: float = 0.064, t0_s: float = 0.0
) -> Spectrogram:
    """STFT (Hann window, 75 % overlap) of a voltage record with its mean removed."""
    x = np.asarray(volts, dtype=np.float64)
    x = x - np.mean(x)
    nperseg = max(8, int(segment_s * sample_hz))
    f, t, z = signal.stft(
        x, fs=sample_hz, window="hann", nperseg=nperseg, noverlap=3 * nperseg // 4
    )
    power = 10 * np.log10(np.abs(z) ** 2 + 1e-12)
    return Spectrogram(t + t0_s, f, power)
