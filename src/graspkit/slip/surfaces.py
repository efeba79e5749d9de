"""Surface materials against the ridged rubber skin of seed 003's slip sensor."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

from graspkit.errors import UnknownNameError

__all__ = ["SURFACES", "Surface", "surface"]


@dataclass(frozen=True)
class Surface:
    """How a surface slides on the skin.

    Attributes:
        name: Material name (the catalog's ``surface`` field).
        friction: Coulomb coefficient against the ridged rubber skin.
        stick_slip: Relative strength of the stick-slip events it excites (wood = 1).
        source: Where the numbers come from.
    """

    name: str
    friction: float
    stick_slip: float
    source: str


SURFACES: Mapping[str, Surface] = MappingProxyType(
    {
        s.name: s
        for s in (
            Surface("wood", 0.60, 1.0, "assumed: dry wood on rubber; the reference surface"),
            Surface("plastic", 0.45, 1.4, "assumed: hard smooth polymer, strong stick-slip"),
            Surface(
                "cloth", 0.70, 0.5, "assumed: soft weave damps stick-slip (seed 003, sec. 3.1)"
            ),
            Surface(
                "paper", 0.40, 0.45, "assumed: smooth paper, weakest signal (seed 003, sec. 3.1)"
            ),
            Surface("skin", 0.35, 0.8, "assumed: fruit skin; friction from seed 003's tomato"),
            Surface("rubber", 0.80, 0.6, "assumed"),
            Surface("ceramic", 0.55, 1.2, "assumed"),
        )
    }
)


def surface(name: str) -> Surface:
    """Look a surface up; unknown names raise ``UnknownNameError`` listing the valid ones."""
    try:
        return SURFACES[name]
    except KeyError:
        raise UnknownNameError("surface", name, SURFACES) from None
