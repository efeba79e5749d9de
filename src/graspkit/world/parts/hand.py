"""An experimenter's hand under the object: a palm-sized plate on a vertical slide (seed 003,
sec. 3.2: "the tomato was placed between two fingers of end-effector by hand firstly")."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

from graspkit.world.mjcf import Mjcf
from graspkit.world.mjcf import mjcf_vector as _v
from graspkit.world.parts.base import Drive
from graspkit.world.parts.mount import PositionServos

if TYPE_CHECKING:
    from graspkit.world.backend import MujocoWorld

__all__ = ["SupportHand"]


@dataclass(frozen=True)
class SupportHand:
    """A hand holding the object up, on a position servo (group ``hand``, channel ``z``: its
    drop from the start in [m], negative down); an experiment takes it away.

    Attributes:
        x_m: Hand centre x [m].
        y_m: Hand centre y [m].
        top_z_m: Height of the hand's top, where the object rests [m].
        name: Part name.
    """

    x_m: float
    y_m: float
    top_z_m: float
    name: str = "hand"

    def build(self, doc: Mjcf) -> None:
        """The hand body, its slide and servo."""
        hand = ET.SubElement(
            doc.worldbody, "body", name="hand", pos=_v((self.x_m, self.y_m, self.top_z_m - 0.005))
        )
        ET.SubElement(hand, "joint", name="hand_z", type="slide", axis="0 0 1", armature="1")
        ET.SubElement(
            hand,
            "geom",
            name="hand",
            type="box",
            size="0.03 0.015 0.005",
            mass="0.3",
            rgba="0.9 0.75 0.65 1",
            friction="1 0.005 0.0001",
        )
        ET.SubElement(
            doc.section("actuator"), "position", name="hand", joint="hand_z", kp="5000", kv="100"
        )

    def drives(self) -> tuple[Drive, ...]:
        """``hand`` (z)."""
        return (PositionServos("hand", {"z": "hand"}),)

    def damping(self) -> Mapping[str, float]:
        """None (the servo's own ``kv``)."""
        return {}

    def initialize(self, world: MujocoWorld) -> None:
        """Nothing to set."""

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        return {"part": "support hand", "x_m": self.x_m, "y_m": self.y_m, "top_z_m": self.top_z_m}
