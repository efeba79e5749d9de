"""Object flesh and pad backing as a standard linear solid behind each pad.

Along the squeeze axis the object's compression at a contact acts in series with the jaw,
so the flesh is lumped with the pad backing into a chain of two slide joints:

    jaw --[spring k_a]-- mid --[spring k_b || damper c]-- pad surface

This is the Kelvin form of the standard linear solid: under a held jaw position the force
relaxes from ``k_a x`` to ``k_a k_b / (k_a + k_b) x`` with time constant ``c / (k_a + k_b)``;
under a held force the pad creeps. It does not model the object's lateral deformation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from graspkit.catalog.spec import ObjectSpec

__all__ = ["FleshChain", "flesh_chain"]


@dataclass(frozen=True)
class FleshChain:
    """Series chain parameters for one pad.

    Attributes:
        k_a_n_per_m: Instantaneous series stiffness (pad backing with flesh) in [N/m].
        k_b_n_per_m: Delayed spring in [N/m]; ``None`` for an elastic contact.
        c_b_n_s_per_m: Damper parallel to ``k_b`` in [N s/m].
    """

    k_a_n_per_m: float
    k_b_n_per_m: float | None
    c_b_n_s_per_m: float

    @property
    def relaxed_n_per_m(self) -> float:
        """Stiffness after full relaxation in [N/m]."""
        if self.k_b_n_per_m is None:
            return self.k_a_n_per_m
        return self.k_a_n_per_m * self.k_b_n_per_m / (self.k_a_n_per_m + self.k_b_n_per_m)

    @property
    def relaxation_s(self) -> float:
        """Time constant of force relaxation at a held jaw position, in [s]."""
        if self.k_b_n_per_m is None:
            return 0.0
        return self.c_b_n_s_per_m / (self.k_a_n_per_m + self.k_b_n_per_m)


def flesh_chain(pad_stiffness_n_per_m: float, obj: ObjectSpec) -> FleshChain:
    """Combine the pad backing with the object's flesh (instantaneous k0, relaxed r*k0, tau).

    The flesh alone is a Kelvin-form solid: k0 in series with (k_b || c), with
    ``k_b = k0 r / (1 - r)`` so that the relaxed stiffness is ``r k0``, and
    ``c = tau (k0 + k_b)`` so that its own relaxation time is tau. The pad backing adds in
    series to the instantaneous spring.

    Args:
        pad_stiffness_n_per_m: Stiffness of the pad's rubber and foam backing in [N/m].
        obj: The object, for its flesh.
    """
    k_pad = pad_stiffness_n_per_m
    k0 = obj.stiffness_n_per_m
    k_a = k_pad if math.isinf(k0) else 1.0 / (1.0 / k_pad + 1.0 / k0)
    if obj.relaxed_fraction >= 1.0:
        return FleshChain(k_a, None, 0.0)
    r = obj.relaxed_fraction
    k_b = k0 * r / (1.0 - r)
    return FleshChain(k_a, k_b, obj.relaxation_s * (k0 + k_b))
