"""Models of mechanisms without the simulator: actuator drives, flesh, shape-memory coils."""

from graspkit.mechanics.flesh import FleshChain, flesh_chain
from graspkit.mechanics.jaw_drive import JawDrive, JawDriveSpec
from graspkit.mechanics.sma import SmaCoil, SmaSpec

__all__ = ["FleshChain", "JawDrive", "JawDriveSpec", "SmaCoil", "SmaSpec", "flesh_chain"]
