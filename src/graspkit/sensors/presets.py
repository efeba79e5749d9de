"""The sensors of the seed papers, with every constant sourced or marked assumed."""

from __future__ import annotations

from functools import cache

import numpy as np

from graspkit.sensors.adc import Adc
from graspkit.sensors.calibration import LinearCalibration, PowerLawCalibration, fit_power_law
from graspkit.sensors.chain import ForceSensorChain
from graspkit.sensors.circuits import InvertingAmplifier, VoltageDivider
from graspkit.sensors.transducers import GRAM_FORCE_N, FlexiForceA201, FsrPowerLaw

__all__ = [
    "SEED000_EQ17",
    "SEED001_TABLE2_COUNTS",
    "SEED001_TABLE2_GRAMS",
    "flexiforce_a201",
    "fsr_seed001",
    "seed001_table2_fit",
]

# seed 001, Table 2: calibration loads in [g] and the ADC readings of the real FSR.
SEED001_TABLE2_GRAMS = np.array(
    [0, 36, 92, 148, 204, 260, 316, 428, 484, 540, 596, 651, 706, 761], dtype=np.float64
)
SEED001_TABLE2_COUNTS = np.array(
    [0, 0, 366.6, 518.8, 612.8, 659.8, 697.2, 754.6, 765.8, 781.2, 793.6, 803.8, 813.4, 820.2]
)

# seed 000, eq. 17: F [N] = 0.027 * ADC + 0.053, the FlexiForce A201 calibration line.
SEED000_EQ17 = LinearCalibration(slope_n_per_count=0.027, offset_n=0.053)

FSR_DIVIDER = VoltageDivider(v_in_v=5.0, r_fixed_ohm=10e3)  # assumed: 5 V supply, 10 kohm R_m
FSR_ADC = Adc(bits=10, vref_v=5.0, noise_v=2.5e-3)  # 10 bits: Table 2 codes < 1024; noise assumed
FSR_ACTIVATION_G = 60.0  # assumed: between Table 2's 36 g (0 counts) and 92 g (366.6 counts)

FLEXIFORCE_AMP = InvertingAmplifier(vcc_v=5.0, r_ref_ohm=20e3)  # seed 000, sec. 3.2: 20 k, 5 V
FLEXIFORCE_ADC = Adc(bits=10, vref_v=5.0, noise_v=2.5e-3)  # seed 000, eq. 19; noise assumed


@cache
def seed001_table2_fit() -> PowerLawCalibration:
    """Eq. 38 of seed 001 fitted to its Table 2 through the assumed divider and ADC."""
    return fit_power_law(
        SEED001_TABLE2_GRAMS * GRAM_FORCE_N, SEED001_TABLE2_COUNTS, FSR_DIVIDER, FSR_ADC
    )


def fsr_seed001(noise: bool = True, a_scale: float = 1.0) -> ForceSensorChain:
    """The FSR of seed 001: the Table 2 power law behind the divider of eq. 36, 10-bit ADC.

    Args:
        noise: Include the ADC input noise.
        a_scale: Factor on ``a`` for one unit's deviation from the nominal part.
    """
    fit = seed001_table2_fit()
    adc = FSR_ADC if noise else Adc(FSR_ADC.bits, FSR_ADC.vref_v, 0.0)
    law = FsrPowerLaw(fit.a_kohm * a_scale, fit.b, FSR_ACTIVATION_G)
    return ForceSensorChain(law, FSR_DIVIDER, adc)


def flexiforce_a201(noise: bool = True) -> ForceSensorChain:
    """The FlexiForce A201 of seed 000, its slope chosen so that eq. 17 is its calibration.

    Eq. 17 with eq. 19 gives ``F = 0.027 * 1024 / 5 V * SIG + 0.053``; with ``SIG = R_ref VCC G``
    the conductance slope is ``1 / (R_ref * VCC * 0.027 * 1024 / 5)``.
    """
    volts_per_newton = 5.0 / (SEED000_EQ17.slope_n_per_count * 1024)
    slope = volts_per_newton / (FLEXIFORCE_AMP.r_ref_ohm * FLEXIFORCE_AMP.vcc_v)
    adc = FLEXIFORCE_ADC if noise else Adc(FLEXIFORCE_ADC.bits, FLEXIFORCE_ADC.vref_v, 0.0)
    return ForceSensorChain(FlexiForceA201(slope, SEED000_EQ17.offset_n), FLEXIFORCE_AMP, adc)
