"""Partial slip of a loaded elastic contact (Cattaneo 1938, Mindlin 1949)."""

from __future__ import annotations

__all__ = ["slip_ratio", "slipped_fraction"]


def slip_ratio(tangential_n: float, normal_n: float, friction: float) -> float:
    """Tangential over limiting friction force, q = |F_t| / (mu N), clipped to [0, 1]."""
    if normal_n <= 0.0:
        return 1.0 if tangential_n > 0.0 else 0.0
    q = tangential_n / (friction * normal_n)
    return 1.0 if q > 1.0 else q


def slipped_fraction(q: float) -> float:
    """Area fraction of a circular Hertzian contact in micro-slip at load ratio q.

    The stick zone shrinks to radius ``c = a (1 - q)**(1/3)`` as the tangential load rises
    (Johnson, Contact Mechanics, 1985, sec. 7.2), so the slipping annulus covers
    ``1 - (1 - q)**(2/3)`` of the contact: 0 with no tangential load, 1 at gross slip.
    """
    if q <= 0.0:
        return 0.0
    if q >= 1.0:
        return 1.0
    return 1.0 - float((1.0 - q) ** (2.0 / 3.0))
