"""One exception tree for every error graspkit reports to a user.

Messages are one line, name the offending value and list the valid choices.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from pathlib import Path

__all__ = [
    "CatalogError",
    "FileProblemError",
    "GraspkitError",
    "InvalidValueError",
    "SimulationError",
    "UnknownNameError",
    "require_positive",
]


class GraspkitError(Exception):
    """Base class of all graspkit errors."""


class UnknownNameError(GraspkitError, LookupError):
    """A name (object, rig, controller, field...) that is not known.

    Attributes:
        kind: What was looked up, e.g. ``"object"``.
        name: The name given.
        choices: The valid names.
    """

    def __init__(self, kind: str, name: str, choices: Iterable[str], where: str = "") -> None:
        self.kind = kind
        self.name = name
        self.choices = tuple(sorted(choices))
        valid = ", ".join(self.choices) if self.choices else "none"
        super().__init__(f"unknown {kind} {name!r}{' ' + where if where else ''}; valid: {valid}")


class InvalidValueError(GraspkitError, ValueError):
    """A value outside its valid range or of the wrong type.

    Attributes:
        field: The field or argument name.
        value: The value given.
        expected: A human description of the valid values.
    """

    def __init__(self, field: str, value: object, expected: str) -> None:
        self.field = field
        self.value = value
        self.expected = expected
        super().__init__(f"invalid {field}={value!r}: expected {expected}")


class FileProblemError(GraspkitError):
    """A file or folder that cannot be used, with what is wrong with it.

    Attributes:
        path: The offending file or folder.
        problem: What is wrong with it.
    """

    def __init__(self, path: Path, problem: str) -> None:
        self.path = path
        self.problem = problem
        super().__init__(f"{path}: {problem}")


class CatalogError(GraspkitError):
    """A catalog file that cannot be read or parsed."""


class SimulationError(GraspkitError):
    """The physics went wrong (diverged, NaN state)."""


def require_positive(obj: object, prefix: str, names: Iterable[str]) -> None:
    """Each named attribute of ``obj`` a finite number > 0.

    Raises:
        InvalidValueError: The first that is not, named ``<prefix>.<name>``.
    """
    for name in names:
        value = getattr(obj, name)
        if not (isinstance(value, int | float) and 0 < value < math.inf):
            raise InvalidValueError(f"{prefix}.{name}", value, "a positive number")
