"""Sensors as transduction chains (force -> resistance -> voltage -> counts) and calibrations."""

from graspkit.sensors.adc import Adc
from graspkit.sensors.calibration import (
    Calibration,
    LinearCalibration,
    PowerLawCalibration,
    calibrate,
    fit_linear,
    fit_power_law,
)
from graspkit.sensors.chain import ForceSensorChain
from graspkit.sensors.circuits import InvertingAmplifier, VoltageDivider
from graspkit.sensors.presets import (
    SEED000_EQ17,
    SEED001_TABLE2_COUNTS,
    SEED001_TABLE2_GRAMS,
    flexiforce_a201,
    fsr_seed001,
    seed001_table2_fit,
)
from graspkit.sensors.transducers import GRAM_FORCE_N, FlexiForceA201, FsrPowerLaw
from graspkit.sensors.unit import DisplacementGauge, ForceSensorUnit, Sensor, calibrated_fsr

__all__ = [
    "GRAM_FORCE_N",
    "SEED000_EQ17",
    "SEED001_TABLE2_COUNTS",
    "SEED001_TABLE2_GRAMS",
    "Adc",
    "Calibration",
    "DisplacementGauge",
    "FlexiForceA201",
    "ForceSensorChain",
    "ForceSensorUnit",
    "FsrPowerLaw",
    "InvertingAmplifier",
    "LinearCalibration",
    "PowerLawCalibration",
    "Sensor",
    "VoltageDivider",
    "calibrate",
    "calibrated_fsr",
    "fit_linear",
    "fit_power_law",
    "flexiforce_a201",
    "fsr_seed001",
    "seed001_table2_fit",
]
