"""One-layer LSTM over the time steps (seed 004, sec. V, LSTMs)."""

from __future__ import annotations

import numpy as np
import torch
from torch import nn

from graspkit.learn.models.net import NetClassifier

__all__ = ["LSTM_HIDDEN", "LstmClassifier"]

LSTM_HIDDEN = 20
"""Hidden units of the single LSTM layer (seed 004, sec. V: "a single layer of 20 hidden units")."""


class _LstmHead(nn.Module):
    """LSTM over ``(batch, T, C)``; the final hidden state goes through a linear layer."""

    def __init__(self, n_channels: int, n_classes: int) -> None:
        super().__init__()
        self.lstm = nn.LSTM(n_channels, LSTM_HIDDEN, num_layers=1, batch_first=True)
        self.head = nn.Linear(LSTM_HIDDEN, n_classes)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        _, (h_n, _) = self.lstm(x)
        logits: torch.Tensor = self.head(h_n[-1])
        return logits


class LstmClassifier(NetClassifier):
    """The time steps are fed one by one, not concatenated; the last hidden state classifies."""

    name = "LSTM"

    def _build(self, n_time: int, n_channels: int, n_classes: int) -> nn.Module:
        return _LstmHead(n_channels, n_classes)

    def _inputs(self, x: np.ndarray) -> torch.Tensor:
        return torch.from_numpy(np.ascontiguousarray(x, dtype=np.float32))
