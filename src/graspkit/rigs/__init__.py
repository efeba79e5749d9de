"""The seed systems as rig presets, in one registry."""

from graspkit.registry import Registry
from graspkit.rigs.base import ControllerFactory, Rig
from graspkit.rigs.parallel import PARALLEL
from graspkit.rigs.slip_anfis import SLIP_ANFIS

__all__ = ["RIGS", "ControllerFactory", "Rig"]

RIGS: Registry[Rig] = Registry("rig")
RIGS.register(PARALLEL.name, PARALLEL)
RIGS.register(SLIP_ANFIS.name, SLIP_ANFIS)
