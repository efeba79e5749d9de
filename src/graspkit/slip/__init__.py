"""Seed 003's slip sensing: the simulated sensor, STFT, streaming Haar DWT and the rules."""

from typing import TYPE_CHECKING

from graspkit.slip.detector import THRESHOLD_V, Detection, SensorHealth, SlipDetector, is_slip
from graspkit.slip.dwt import StreamingHaar, haar_details
from graspkit.slip.mindlin import slip_ratio, slipped_fraction
from graspkit.slip.sensor import FaultKind, SensorFault, SkinModel, SlipSensor, slip_truth_columns
from graspkit.slip.surfaces import SURFACES, Surface, surface
from graspkit.slip.trend import ForceTrend, Trend

if TYPE_CHECKING:
    from graspkit.slip.stft import Spectrogram, spectrogram

__all__ = [
    "SURFACES",
    "THRESHOLD_V",
    "Detection",
    "FaultKind",
    "ForceTrend",
    "SensorFault",
    "SensorHealth",
    "SkinModel",
    "SlipDetector",
    "SlipSensor",
    "Spectrogram",
    "StreamingHaar",
    "Surface",
    "Trend",
    "haar_details",
    "is_slip",
    "slip_ratio",
    "slip_truth_columns",
    "slipped_fraction",
    "spectrogram",
    "surface",
]


def __getattr__(name: str) -> object:
    """The STFT (SciPy) loads on first use, so the slip sensor and detector start fast."""
    if name in ("Spectrogram", "spectrogram"):
        from graspkit.slip import stft

        return getattr(stft, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
