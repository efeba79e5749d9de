"""Number formatting for MJCF attributes, shared by the scene builders."""

from __future__ import annotations

__all__ = ["mjcf_number", "mjcf_vector"]


def mjcf_number(value: float) -> str:
    """A float as MJCF text, ten significant digits."""
    return f"{value:.10g}"


def mjcf_vector(values: tuple[float, ...]) -> str:
    """Floats as a space-separated MJCF attribute."""
    return " ".join(mjcf_number(v) for v in values)
