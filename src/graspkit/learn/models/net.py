"""The PyTorch networks' shared part: seeding, threads, Adam with early stopping."""

from __future__ import annotations

import math
import os
from abc import ABC, abstractmethod
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np
import torch
from torch import nn

from graspkit.errors import GraspkitError, InvalidValueError
from graspkit.learn.models.base import LabelCodes, Training, check_recordings

__all__ = ["NetClassifier", "NetState", "TrainingLog", "torch_session"]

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


@dataclass(frozen=True, eq=False)
class NetState:
    """Everything a fitted network needs to predict again: weights, classes, input shape.

    Plain tensors, arrays and numbers, so it can be written without pickling objects
    (``torch.save(state.weights, ...)`` and ``torch.load(..., weights_only=True)``).

    Attributes:
        weights: The module's ``state_dict``: parameter name -> float32 tensor.
        classes: The sorted training labels; class index ``k`` is ``classes[k]``.
        n_time: Time steps of the recordings the network was trained on.
        n_channels: Channels of those recordings.
        log: How its training went; None when unknown.
    """

    weights: Mapping[str, torch.Tensor]
    classes: np.ndarray
    n_time: int
    n_channels: int
    log: TrainingLog | None = None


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
        self._input_shape: tuple[int, int] | None = None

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
        self._input_shape = (x_train.shape[1], x_train.shape[2])

    @property
    def classes(self) -> np.ndarray:
        """The training labels in class-index order (columns of :meth:`predict_proba`)."""
        if self._codes is None:
            raise GraspkitError(f"{self.name} is not fitted")
        return self._codes.classes

    def predict(self, x: np.ndarray) -> np.ndarray:
        """Labels of the highest logit."""
        logits, codes = self._logits(x)
        if logits.shape[0] == 0:
            return codes.decode(np.zeros(0, dtype=np.int64))
        return codes.decode(logits.argmax(dim=1).numpy())

    def predict_proba(self, x: np.ndarray) -> np.ndarray:
        """Softmax of the logits, float64 ``(n_grasps, n_classes)``, columns as :attr:`classes`."""
        logits, _ = self._logits(x)
        proba: np.ndarray = torch.softmax(logits, dim=1).numpy().astype(np.float64)
        return proba

    def state(self) -> NetState:
        """A copy of the trained state, for :meth:`load_state` (here or in a new instance).

        Raises:
            GraspkitError: Not fitted.
        """
        if self._module is None or self._codes is None or self._input_shape is None:
            raise GraspkitError(f"{self.name} is not fitted")
        weights = {k: v.detach().clone() for k, v in self._module.state_dict().items()}
        n_time, n_channels = self._input_shape
        return NetState(weights, self._codes.classes.copy(), n_time, n_channels, self.log)

    def load_state(self, state: NetState) -> None:
        """Become the fitted network of ``state``, as if :meth:`fit` had produced it.

        Raises:
            InvalidValueError: The classes are not two or more sorted distinct labels, the
                input shape is not positive, or the weights do not fit this network's module
                (names, shapes or dtypes).
        """
        classes = np.asarray(state.classes)
        codes = LabelCodes.fit(classes)
        if not np.array_equal(codes.classes, classes):
            raise InvalidValueError("state.classes", classes.tolist(), "sorted distinct labels")
        if state.n_time < 1 or state.n_channels < 1:
            raise InvalidValueError(
                "state input shape", (state.n_time, state.n_channels), "(T >= 1, n_channels >= 1)"
            )
        with torch_session(self.seed, self.training.threads):
            module = self._build(state.n_time, state.n_channels, codes.classes.size)
        expected = {k: (tuple(v.shape), v.dtype) for k, v in module.state_dict().items()}
        given = {k: (tuple(v.shape), v.dtype) for k, v in state.weights.items()}
        if given != expected:
            wrong = sorted(
                k for k in given.keys() | expected.keys() if given.get(k) != expected.get(k)
            )
            raise InvalidValueError(
                f"{self.name} weights {wrong}",
                [given.get(k) for k in wrong],
                f"{[expected.get(k) for k in wrong]} for input ({state.n_time}, "
                f"{state.n_channels}) and {codes.classes.size} classes",
            )
        module.load_state_dict(dict(state.weights), strict=True)
        module.eval()
        self._module, self._codes, self.log = module, codes, state.log
        self._input_shape = (state.n_time, state.n_channels)

    def _logits(self, x: np.ndarray) -> tuple[torch.Tensor, LabelCodes]:
        """Logits ``(n_grasps, n_classes)`` of the fitted network, in batches, and its codes."""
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
            return torch.zeros((0, self._codes.classes.size)), self._codes
        return torch.cat(logits), self._codes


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
