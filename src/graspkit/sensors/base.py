"""The sensor protocol: truth channels in, named channels of counts and calibrated values out."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Protocol

import numpy as np

__all__ = ["Counts", "Sample", "ScalarSensor", "Sensor", "Values"]

Counts = Sequence[int] | np.ndarray
Values = Sequence[float] | np.ndarray
Sample = tuple[Counts, Values]
"""One sample: counts and calibrated values, one per channel."""


class Sensor(Protocol):
    """A sampled sensor with one or more named channels.

    The runner calls ``reset`` once per episode with physical facts of the scene (e.g. the
    pad-object friction a slip sensor's contact model needs), then ``sample`` at ``rate_hz`` with
    the current values of ``truth_columns``. Each sample gives one integer count and one
    calibrated value per channel: what the acquisition electronics and the calibration give,
    and all a controller ever sees.
    """

    @property
    def name(self) -> str:
        """Sensor name (metadata key)."""
        ...

    @property
    def channels(self) -> tuple[str, ...]:
        """Channel names, unique in a rig: readings' keys and the trace's column stems."""
        ...

    @property
    def units(self) -> tuple[str, ...]:
        """Unit of each channel's calibrated value."""
        ...

    @property
    def truth_columns(self) -> tuple[str, ...]:
        """Names of the truth columns it reads, in the order ``sample`` receives them."""
        ...

    @property
    def rate_hz(self) -> float:
        """Sample rate in [Hz]."""
        ...

    def reset(self, facts: Mapping[str, object]) -> None:
        """Start an episode (clear internal state, take scene facts)."""
        ...

    def sample(self, truth: np.ndarray, rng: np.random.Generator) -> Sample:
        """Counts and calibrated values, one per channel, for the current truth values."""
        ...

    def describe(self) -> dict[str, object]:
        """Parameters for the trace metadata."""
        ...


class ScalarSensor:
    """The parts of a one-channel sensor that reads one truth column: its channel is its name.

    A subclass (a frozen dataclass) has ``name``, ``truth`` (the column) and ``rate_hz``
    fields and a class attribute ``unit``.
    """

    name: str
    truth: str
    unit: str

    @property
    def channels(self) -> tuple[str, ...]:
        """One channel, the sensor's name."""
        return (self.name,)

    @property
    def units(self) -> tuple[str, ...]:
        """The unit of its value."""
        return (self.unit,)

    @property
    def truth_columns(self) -> tuple[str, ...]:
        """The one truth column it reads."""
        return (self.truth,)

    def reset(self, facts: Mapping[str, object]) -> None:
        """Stateless: nothing to reset."""
