"""Sensors: transduction chains (force -> resistance -> voltage -> counts), calibrations, and the
sensor modules every rig draws on (FSRs, load cells, encoders, IMUs, liquid-metal gauges, depth
cameras), each with named channels and its own rate."""

from graspkit.sensors.adc import Adc
from graspkit.sensors.base import Sensor
from graspkit.sensors.bridge import BridgeAmplifier, StrainGauge, load_cell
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
from graspkit.sensors.depth_camera import DepthCamera
from graspkit.sensors.encoder import JawEncoder
from graspkit.sensors.force import (
    ForceSensorUnit,
    calibrated_force_sensor,
    calibrated_fsr,
    describe_chain,
)
from graspkit.sensors.gauge import DisplacementGauge
from graspkit.sensors.imu import BNO055, IMU_STEMS, Imu, ImuAxisSpec, ImuSpec
from graspkit.sensors.liquid_metal import (
    ARDUINO_DUE_ADC,
    LIQUID_METAL_GAUGE,
    LiquidMetalGauges,
    PressureSensorSpec,
)
from graspkit.sensors.presets import (
    SEED000_EQ17,
    SEED001_TABLE2_COUNTS,
    SEED001_TABLE2_GRAMS,
    flexiforce_a201,
    fsr_seed001,
    seed001_table2_fit,
)
from graspkit.sensors.transducers import GRAM_FORCE_N, FlexiForceA201, FsrPowerLaw

__all__ = [
    "ARDUINO_DUE_ADC",
    "BNO055",
    "GRAM_FORCE_N",
    "IMU_STEMS",
    "LIQUID_METAL_GAUGE",
    "SEED000_EQ17",
    "SEED001_TABLE2_COUNTS",
    "SEED001_TABLE2_GRAMS",
    "Adc",
    "BridgeAmplifier",
    "Calibration",
    "DepthCamera",
    "DisplacementGauge",
    "FlexiForceA201",
    "ForceSensorChain",
    "ForceSensorUnit",
    "FsrPowerLaw",
    "Imu",
    "ImuAxisSpec",
    "ImuSpec",
    "InvertingAmplifier",
    "JawEncoder",
    "LinearCalibration",
    "LiquidMetalGauges",
    "PowerLawCalibration",
    "PressureSensorSpec",
    "Sensor",
    "StrainGauge",
    "VoltageDivider",
    "calibrate",
    "calibrated_force_sensor",
    "calibrated_fsr",
    "describe_chain",
    "fit_linear",
    "fit_power_law",
    "flexiforce_a201",
    "fsr_seed001",
    "load_cell",
    "seed001_table2_fit",
]
