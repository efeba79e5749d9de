"""The grasp data set of seed 004: two recorded phases per grasp, outcome labels, one file."""

from __future__ import annotations

import io
import json
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from graspkit.errors import GraspkitError, InvalidValueError, UnknownNameError
from graspkit.learn.channels import CHANNELS, SENSOR_GROUPS, group_channels
from graspkit.trace.atomic import atomic_file

__all__ = [
    "CHANNELS",
    "DATASET_FORMAT",
    "PHASES",
    "SENSOR_GROUPS",
    "GraspDataset",
    "load_dataset",
    "save_dataset",
]

PHASES = ("CG", "SL")
"""Close gripper and small lift, the two recorded phases of a grasp (seed 004, sec. IV)."""

DATASET_FORMAT = "graspkit.learn.dataset/1"
"""The ``format`` entry of a saved data set's metadata."""

_ARRAYS = ("cg", "sl", "success", "stable", "objects", "location")


@dataclass(frozen=True, eq=False, repr=False)
class GraspDataset:
    """Grasps recorded in both phases, with their outcomes (seed 004, secs. IV and VI).

    Arrays are copied to fixed dtypes and made read-only; every method returns a new data set.

    Attributes:
        cg: Close-gripper recording, float64 of shape ``(n_grasps, T_cg, n_channels)``, in the
            sensors' own units, one row every ``1 / sample_rate_hz`` [s].
        sl: Small-lift recording, float64 of shape ``(n_grasps, T_sl, n_channels)``.
        channels: Channel names, ``"<finger>.<stem>"`` (see :data:`CHANNELS`).
        success: Object still in hand after the lift, bool ``(n_grasps,)``.
        stable: Object still in hand after the shake, bool ``(n_grasps,)``; meaningful only
            where ``success`` and required to be False elsewhere.
        objects: Object name of each grasp, str ``(n_grasps,)``.
        location: Grasp location class (seed 004, sec. VII-G), int64 ``(n_grasps,)`` with -1
            for unknown; None when the data set has no locations.
        sample_rate_hz: Rate of the rows of ``cg`` and ``sl`` in [Hz] (30 Hz in seed 004).
    """

    cg: np.ndarray
    sl: np.ndarray
    channels: tuple[str, ...]
    success: np.ndarray
    stable: np.ndarray
    objects: np.ndarray
    location: np.ndarray | None = None
    sample_rate_hz: float = 30.0
    _n: int = field(init=False, repr=False)

    def __post_init__(self) -> None:
        channels = tuple(str(name) for name in self.channels)
        if not channels or len(set(channels)) != len(channels):
            raise InvalidValueError("channels", channels, "a non-empty tuple of unique names")
        cg = _recording("cg", self.cg, len(channels))
        sl = _recording("sl", self.sl, len(channels))
        n = cg.shape[0]
        if sl.shape[0] != n:
            raise InvalidValueError("sl", sl.shape, f"{n} grasps like cg {cg.shape}")
        success = _labels("success", self.success, n, bool)
        stable = _labels("stable", self.stable, n, bool)
        contradicting = np.flatnonzero(stable & ~success)
        if contradicting.size:
            raise InvalidValueError(
                "stable", f"True at failed grasps {contradicting[:5].tolist()}", "False there"
            )
        objects = _labels("objects", self.objects, n, str)
        location = None
        if self.location is not None:
            location = _labels("location", self.location, n, np.int64)
            if location.size and location.min() < -1:
                raise InvalidValueError("location", int(location.min()), "a class >= 0 or -1")
        rate = float(self.sample_rate_hz)
        if not (math.isfinite(rate) and rate > 0):
            raise InvalidValueError("sample_rate_hz", self.sample_rate_hz, "a rate > 0 in [Hz]")
        for name, value in (
            ("cg", cg),
            ("sl", sl),
            ("channels", channels),
            ("success", success),
            ("stable", stable),
            ("objects", objects),
            ("location", location),
            ("sample_rate_hz", rate),
            ("_n", n),
        ):
            object.__setattr__(self, name, value)

    def __repr__(self) -> str:
        return (
            f"GraspDataset(n_grasps={self._n}, cg={self.cg.shape}, sl={self.sl.shape}, "
            f"objects={np.unique(self.objects).size}, success_rate={self.success_rate:.3f}, "
            f"location={self.location is not None}, sample_rate_hz={self.sample_rate_hz})"
        )

    @property
    def n_grasps(self) -> int:
        """Number of grasps."""
        return self._n

    @property
    def success_rate(self) -> float:
        """Fraction of successful grasps in [0, 1] (50.90 % in seed 004, sec. VI); NaN if empty."""
        return float(self.success.mean()) if self._n else math.nan

    @property
    def stability_rate(self) -> float:
        """Fraction of stable grasps among the successful ones (66.26 % in seed 004, sec. VI).

        NaN when no grasp succeeded.
        """
        n_success = int(self.success.sum())
        return float(self.stable[self.success].sum()) / n_success if n_success else math.nan

    def phase(self, name: str) -> np.ndarray:
        """The recording of a phase, ``"CG"`` or ``"SL"``, shape ``(n_grasps, T, n_channels)``.

        Raises:
            UnknownNameError: Not a phase.
        """
        if name == "CG":
            return self.cg
        if name == "SL":
            return self.sl
        raise UnknownNameError("phase", name, PHASES)

    def duration_s(self, name: str) -> float:
        """Length of a phase's recording in [s]: rows / sample rate."""
        return float(self.phase(name).shape[1]) / self.sample_rate_hz

    def select_channels(self, selection: str | Sequence[str]) -> GraspDataset:
        """A data set with fewer channels.

        Args:
            selection: A sensor group (``"accelerometer"``, ``"gyroscope"``, ``"magnetometer"``,
                ``"pressure"``) or a sequence of channel names, in the order wanted.

        Raises:
            UnknownNameError: An unknown group or channel name.
        """
        if isinstance(selection, str):
            names = group_channels(self.channels, selection)
        else:
            names = tuple(selection)
            for name in names:
                if name not in self.channels:
                    raise UnknownNameError("channel", name, self.channels)
        index = [self.channels.index(name) for name in names]
        return self._replace(cg=self.cg[:, :, index], sl=self.sl[:, :, index], channels=names)

    def subset(self, indices: npt.ArrayLike) -> GraspDataset:
        """The grasps at ``indices`` (integer positions or a boolean mask of length n_grasps)."""
        idx = np.asarray(indices)
        if idx.dtype == np.bool_:
            if idx.shape != (self._n,):
                raise InvalidValueError("mask", idx.shape, f"a boolean mask of shape ({self._n},)")
            idx = np.flatnonzero(idx)
        idx = idx.astype(np.int64, copy=False).reshape(-1)
        if idx.size and (idx.min() < -self._n or idx.max() >= self._n):
            raise InvalidValueError("indices", (int(idx.min()), int(idx.max())), f"< {self._n}")
        return self._replace(
            cg=self.cg[idx],
            sl=self.sl[idx],
            success=self.success[idx],
            stable=self.stable[idx],
            objects=self.objects[idx],
            location=None if self.location is None else self.location[idx],
        )

    def _replace(self, **changes: Any) -> GraspDataset:
        fields: dict[str, Any] = {
            "cg": self.cg,
            "sl": self.sl,
            "channels": self.channels,
            "success": self.success,
            "stable": self.stable,
            "objects": self.objects,
            "location": self.location,
            "sample_rate_hz": self.sample_rate_hz,
        }
        fields.update(changes)
        return GraspDataset(**fields)


def save_dataset(dataset: GraspDataset, path: str | Path) -> Path:
    """Write a data set to one ``.npz`` file, atomically.

    The archive holds the arrays ``cg``, ``sl``, ``success``, ``stable``, ``objects`` (unicode)
    and, if present, ``location``, plus ``meta.json``: a uint8 array with the UTF-8 JSON of
    ``{"format", "channels", "sample_rate_hz", "n_grasps"}``. No pickles: it reads back with
    ``np.load(path, allow_pickle=False)``. The file is written beside ``path`` under a hidden
    name and renamed into place, so a crash never leaves a half-written file.

    Returns:
        The path written.
    """
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    meta = {
        "format": DATASET_FORMAT,
        "channels": list(dataset.channels),
        "sample_rate_hz": dataset.sample_rate_hz,
        "n_grasps": dataset.n_grasps,
    }
    arrays = {name: getattr(dataset, name) for name in _ARRAYS}
    if arrays["location"] is None:
        del arrays["location"]
    arrays["meta.json"] = np.frombuffer(json.dumps(meta).encode("utf-8"), dtype=np.uint8)
    buffer = io.BytesIO()
    np.savez_compressed(buffer, allow_pickle=False, **arrays)
    return atomic_file(target, lambda tmp: tmp.write_bytes(buffer.getvalue()))


def load_dataset(path: str | Path) -> GraspDataset:
    """Read a data set written by :func:`save_dataset`.

    Raises:
        GraspkitError: The file is missing, not an archive of this format, or incomplete.
        InvalidValueError: The arrays in it fail the data set's checks.
    """
    source = Path(path)
    try:
        with np.load(source, allow_pickle=False) as archive:
            meta = json.loads(bytes(archive["meta.json"]).decode("utf-8"))
            arrays = {name: archive[name] for name in _ARRAYS if name in archive.files}
    except (OSError, ValueError, KeyError) as err:
        raise GraspkitError(f"{source} is not a graspkit data set: {err}") from None
    if meta.get("format") != DATASET_FORMAT:
        raise GraspkitError(
            f"{source} has format {meta.get('format')!r}; expected {DATASET_FORMAT!r}"
        )
    missing = [name for name in _ARRAYS[:-1] if name not in arrays]
    if missing:
        raise GraspkitError(f"{source} lacks the arrays {missing}")
    return GraspDataset(
        channels=tuple(meta["channels"]), sample_rate_hz=float(meta["sample_rate_hz"]), **arrays
    )


def _recording(name: str, value: npt.ArrayLike, n_channels: int) -> np.ndarray:
    array = np.array(value, dtype=np.float64)
    if array.ndim != 3 or array.shape[2] != n_channels or array.shape[1] < 1:
        raise InvalidValueError(
            name, array.shape, f"shape (n_grasps, T >= 1, {n_channels} channels)"
        )
    bad = ~np.isfinite(array)
    if bad.any():
        grasps = np.flatnonzero(bad.any(axis=(1, 2)))
        raise InvalidValueError(
            name, f"{int(bad.sum())} NaN/inf values in grasps {grasps[:5].tolist()}", "finite"
        )
    array.setflags(write=False)
    return array


def _labels(name: str, value: npt.ArrayLike, n: int, dtype: type) -> np.ndarray:
    raw = np.asarray(value)
    if raw.shape != (n,):
        raise InvalidValueError(name, raw.shape, f"shape ({n},), one entry per grasp")
    if dtype is bool and raw.dtype != np.bool_:
        if not np.isin(raw, (0, 1)).all():
            raise InvalidValueError(name, raw[:5].tolist(), "booleans (or 0/1)")
    elif dtype is np.int64 and raw.size and raw.dtype.kind not in "iub":
        raise InvalidValueError(name, raw.dtype.name, "integers")
    array: np.ndarray = np.array(raw, dtype=dtype)
    array.setflags(write=False)
    return array
