"""The four trained rules of seed 003's grip-force ANFIS controller (sec. 2.4, Figure 6).

Inputs: the normal grip force ``F`` in [N] and the first-level Haar detail coefficient ``dwt``
of the slip-sensor output (in the units of the sensor signal; seed 003, sec. 2.3 flags slip
above 0.13).
Output: ``delta_d``, the increment of the distance between the two fingers; seed 003 does not
state its unit.
"""

from __future__ import annotations

from graspkit.control.anfis.model import AnfisModel, AnfisRule

__all__ = ["SEED003_INPUTS", "SEED003_OUTPUT", "SEED003_RULES", "seed003_model"]

SEED003_INPUTS = ("F", "dwt")
SEED003_OUTPUT = "delta_d"

# seed 003, sec. 2.4: "Rule i: if F is F_i = g(F; sigma, c) and dwt is dwt_i = g(dwt; sigma, c)
# then delta_d_i = a_F F + a_dwt dwt + b"; each pair below is (sigma, c) for (F, dwt).
SEED003_RULES: tuple[AnfisRule, ...] = (
    # Rule 1: F_1 = g(F; 0.308, 2.275), dwt_1 = g(dwt; 0.1687, 0.2599)
    AnfisRule(
        sigma=(0.308, 0.1687), c=(2.275, 0.2599), coefficients=(1.218, 17.32), constant=1.078
    ),
    # Rule 2: F_2 = g(F; 0.3097, 2.705), dwt_2 = g(dwt; 0.1733, 0.3882)
    AnfisRule(
        sigma=(0.3097, 0.1733), c=(2.705, 0.3882), coefficients=(1.932, 1.705), constant=-6.457
    ),
    # Rule 3: F_3 = g(F; 0.3097, 0.8942), dwt_3 = g(dwt; 0.1814, 0.3441)
    AnfisRule(
        sigma=(0.3097, 0.1814), c=(0.8942, 0.3441), coefficients=(-0.1319, 0.2646), constant=0.745
    ),
    # Rule 4: F_4 = g(F; 0.3118, 2.151), dwt_4 = g(dwt; 0.1604, 0.2769)
    AnfisRule(
        sigma=(0.3118, 0.1604), c=(2.151, 0.2769), coefficients=(-7.352, -11.75), constant=12.42
    ),
)


def seed003_model() -> AnfisModel:
    """The controller of seed 003, sec. 2.4: inputs ``(F, dwt)``, output ``delta_d`` by eq. 2.

    Returns:
        A model whose ``predict(F_n, dwt)`` is seed 003, eq. 2 over :data:`SEED003_RULES`.
    """
    return AnfisModel(SEED003_INPUTS, SEED003_RULES, SEED003_OUTPUT)
