"""The PyTorch networks' shared part: seeding, threads, Adam with early stopping."""

from __future__ import annotations

import math
import os
from abc import ABC, abstractmethod
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np
import torch
from torch import nn

from graspkit.errors import GraspkitError
from graspkit.learn.models.base import LabelCodes, Training, check_recordings

__all__ = ["NetClassifier", "TrainingLog", "torch_session"]

_PREDICT_BATCH = 1024


@dataclass(frozen=True)
class TrainingLog:
    """How a network's training went.

    Attributes:
        epochs: Epochs run.
        best_epoch: Epoch (1-based) whose weights were kept.
        best_val_loss: Its mean validation cross-entropy in [nat].
    """

    epochs: int
    best_epoch: int
    best_val_loss: float


@contextmanager
def torch_session(seed: int | None, threads: int | None = None) -> Iterator[None]:
    """Deterministic torch for a block; the caller's RNG, threads and flags come back after.

    Args:
        seed: Seed of torch's global generator inside the block (forked, so the caller's
            stream is untouched); None leaves it alone.
        threads: Intra-op threads; None means ``min(2, os.cpu_count())``.
    """
    old_threads = torch.get_num_threads()
    old_deterministic = torch.are_deterministic_algorithms_enabled()
    torch.set_num_threads(threads if threads is not None else min(2, os.cpu_count() or 1))
    torch.use_deterministic_algorithms(True)
    try:
        with torch.random.fork_rng(devices=[]):
            if seed is not None:
                torch.manual_seed(seed)
            yield
    finally:
        torch.set_num_threads(old_threads)
        torch.use_deterministic_algorithms(old_deterministic)


class NetClassifier(ABC):
    """A network trained with Adam on cross-entropy, early-stopped on the validation loss.

    seed 004, secs. V-VI. Subclasses build the module and shape its input.

    Args:
        seed: Seed of the weight initialisation and the batch order.
        training: Epochs, patience, batch size, learning rate.
    """

    name = "network"
    uses_validation = True

    def __init__(self, seed: int = 0, training: Training | None = None) -> None:
        self.seed = seed
        self.training = training if training is not None else Training()
        self.log: TrainingLog | None = None
        self._module: nn.Module | None = None
        self._codes: LabelCodes | None = None

    @abstractmethod
    def _build(self, n_time: int, n_channels: int, n_classes: int) -> nn.Module:
        """The untrained module, mapping ``_inputs(x)`` to class logits."""

    @abstractmethod
    def _inputs(self, x: np.ndarray) -> torch.Tensor:
        """The module's input for recordings ``(n, T, C)``."""

    def fit(
        self, x_train: np.ndarray, y_train: np.ndarray, x_val: np.ndarray, y_val: np.ndarray
    ) -> None:
        """Train until the validation loss stops falling; keep the best epoch's weights."""
        x_train = check_recordings(x_train, y_train, "x_train")
        x_val = check_recordings(x_val, y_val, "x_val")
        if x_val.shape[0] == 0:
            raise GraspkitError(f"{self.name} needs validation grasps for early stopping")
        codes = LabelCodes.fit(y_train)
        y_t = torch.from_numpy(codes.encode(y_train, "y_train"))
        y_v = torch.from_numpy(codes.encode(y_val, "y_val"))
        with torch_session(self.seed, self.training.threads):
            module = self._build(x_train.shape[1], x_train.shape[2], codes.classes.size)
            self.log = _train(
                module, self._inputs(x_train), y_t, self._inputs(x_val), y_v, self.training
            )
        self._module, self._codes = module, codes

    def predict(self, x: np.ndarray) -> np.ndarray:
        """Labels of the highest logit."""
        if self._module is None or self._codes is None:
            raise GraspkitError(f"{self.name} is not fitted")
        inputs = self._inputs(check_recordings(x))
        self._module.eval()
        with torch_session(None, self.training.threads), torch.inference_mode():
            logits = [
                self._module(inputs[i : i + _PREDICT_BATCH])
                for i in range(0, inputs.shape[0], _PREDICT_BATCH)
            ]
        if not logits:
            return self._codes.decode(np.zeros(0, dtype=np.int64))
        return self._codes.decode(torch.cat(logits).argmax(dim=1).numpy())


def _train(
    module: nn.Module,
    x_train: torch.Tensor,
    y_train: torch.Tensor,
    x_val: torch.Tensor,
    y_val: torch.Tensor,
    training: Training,
) -> TrainingLog:
    optimizer = torch.optim.Adam(
        module.parameters(), lr=training.learning_rate, weight_decay=training.weight_decay
    )
    loss_fn = nn.CrossEntropyLoss()
    best_loss, best_epoch, epoch = math.inf, 0, 0
    best_state = {k: v.detach().clone() for k, v in module.state_dict().items()}
    for epoch in range(1, training.max_epochs + 1):
        module.train()
        order = torch.randperm(x_train.shape[0])
        for start in range(0, x_train.shape[0], training.batch_size):
            batch = order[start : start + training.batch_size]
            optimizer.zero_grad()
            loss = loss_fn(module(x_train[batch]), y_train[batch])
            loss.backward()
            optimizer.step()
        module.eval()
        with torch.no_grad():
            val_loss = float(loss_fn(module(x_val), y_val))
        if val_loss < best_loss:
            best_loss, best_epoch = val_loss, epoch
            best_state = {k: v.detach().clone() for k, v in module.state_dict().items()}
        elif epoch - best_epoch >= training.patience:
            break
    module.load_state_dict(best_state)
    return TrainingLog(epoch, best_epoch, best_loss)
