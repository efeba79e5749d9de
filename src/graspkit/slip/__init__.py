"""Seed 003's slip sensing: the simulated sensor, STFT, streaming Haar DWT and the rules."""

from graspkit.slip.detector import THRESHOLD_V, Detection, SensorHealth, SlipDetector, is_slip
from graspkit.slip.dwt import StreamingHaar, haar_details
from graspkit.slip.mindlin import slip_ratio, slipped_fraction
from graspkit.slip.sensor import FaultKind, SensorFault, SkinModel, SlipSensor, slip_truth_columns
from graspkit.slip.stft import Spectrogram, spectrogram
from graspkit.slip.surfaces import SURFACES, Surface, surface
from graspkit.slip.trend import ForceTrend, Trend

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
