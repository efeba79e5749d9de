"""``graspkit reproduce`` drivers: each paper's experiments, ours beside theirs."""

from graspkit.experiments.base import Experiment, TextTable
from graspkit.experiments.slip_anfis import EXPERIMENT as SLIP_ANFIS_EXPERIMENT
from graspkit.registry import Registry

__all__ = ["EXPERIMENTS", "Experiment", "TextTable"]

EXPERIMENTS: Registry[Experiment] = Registry("experiment")
EXPERIMENTS.register(SLIP_ANFIS_EXPERIMENT.name, SLIP_ANFIS_EXPERIMENT)
