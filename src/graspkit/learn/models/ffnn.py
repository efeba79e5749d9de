"""Feed-forward network on the concatenated recording (seed 004, sec. V, FFNNs)."""

from __future__ import annotations

import numpy as np
import torch
from torch import nn

from graspkit.learn.models.base import flatten
from graspkit.learn.models.net import NetClassifier

__all__ = ["FFNN_HIDDEN", "FfnnClassifier"]

FFNN_HIDDEN = (200, 40, 10)
"""Hidden layer widths, ReLU after each (seed 004, sec. V: "200/40/10 units")."""


class FfnnClassifier(NetClassifier):
    """Three fully connected ReLU layers of 200/40/10 units, then a linear layer to the logits.

    The input is the recording flattened time-major to ``T * n_channels`` values.
    """

    name = "FFNN"

    def _build(self, n_time: int, n_channels: int, n_classes: int) -> nn.Module:
        layers: list[nn.Module] = []
        width = n_time * n_channels
        for hidden in FFNN_HIDDEN:
            layers += [nn.Linear(width, hidden), nn.ReLU()]
            width = hidden
        layers.append(nn.Linear(width, n_classes))
        return nn.Sequential(*layers)

    def _inputs(self, x: np.ndarray) -> torch.Tensor:
        return torch.from_numpy(np.ascontiguousarray(flatten(x), dtype=np.float32))
