"""One-call entry points behind the CLI: resolve names and overrides, run, return results."""

from __future__ import annotations

import dataclasses
import math
import typing
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from graspkit.catalog import ObjectSpec, load_catalog, override_object
from graspkit.episode.config import EpisodeConfig
from graspkit.episode.min_force import MinForceResult, find_min_force
from graspkit.episode.runner import EpisodeResult, EpisodeSetup, run_episode
from graspkit.errors import InvalidValueError, UnknownNameError
from graspkit.rigs import RIGS, Rig

__all__ = ["Overrides", "grasp", "min_force", "parse_overrides", "resolve_object"]


@dataclass(frozen=True)
class Overrides:
    """``--set`` assignments sorted by target.

    Attributes:
        object: Object fields (``mass_kg=0.2`` or ``object.mass_kg=0.2``).
        episode: ``EpisodeConfig`` fields (``episode.hold_s=3``).
        controller: Controller options (``controller.variant=PI``).
    """

    object: Mapping[str, str]
    episode: Mapping[str, str]
    controller: Mapping[str, str]


def parse_overrides(assignments: Iterable[str]) -> Overrides:
    """Split ``FIELD=VALUE`` strings by prefix: none or ``object.``, ``episode.``, ``controller.``.

    Raises:
        InvalidValueError: An assignment without ``=``.
    """
    groups: dict[str, dict[str, str]] = {"object": {}, "episode": {}, "controller": {}}
    for text in assignments:
        key, sep, value = text.partition("=")
        if not sep or not key:
            raise InvalidValueError(
                "--set", text, "FIELD=VALUE, e.g. mass_kg=0.2 or episode.hold_s=3"
            )
        prefix, dot, name = key.partition(".")
        if not dot:
            prefix, name = "object", key
        if prefix not in groups:
            raise UnknownNameError("--set prefix", prefix, groups)
        groups[prefix][name] = value
    return Overrides(groups["object"], groups["episode"], groups["controller"])


def resolve_object(
    name: str, catalog: str | Path | None, overrides: Mapping[str, str]
) -> ObjectSpec:
    """Look an object up in the catalog (plus a user file) and apply field overrides."""
    spec = load_catalog(catalog)[name]
    return override_object(spec, overrides) if overrides else spec


def episode_config(
    overrides: Mapping[str, str], base: EpisodeConfig | None = None
) -> EpisodeConfig:
    """A routine (the default, or ``base``) with ``episode.`` overrides applied.

    Raises:
        UnknownNameError: A field ``EpisodeConfig`` does not have.
        InvalidValueError: A value that does not parse or is out of range.
    """
    config = base or EpisodeConfig()
    fields = {f.name: f for f in dataclasses.fields(config)}
    hints = typing.get_type_hints(EpisodeConfig)
    changes: dict[str, Any] = {}
    for key, raw in overrides.items():
        if key not in fields:
            raise UnknownNameError("episode field", key, fields)
        kind = hints[key]
        try:
            value = kind(raw)
        except ValueError:
            raise InvalidValueError(f"episode.{key}", raw, f"a {kind.__name__}") from None
        if isinstance(value, float) and math.isnan(value):
            raise InvalidValueError(f"episode.{key}", raw, "a number")
        changes[key] = value
    return dataclasses.replace(config, **changes)


def grasp(
    object_name: str,
    rig: str = "parallel",
    controller: str | None = None,
    force_n: float | None = None,
    seed: int = 0,
    catalog: str | Path | None = None,
    assignments: Iterable[str] = (),
) -> EpisodeResult:
    """Run one grasp episode by name. Everything is validated before the physics starts."""
    the_rig: Rig = RIGS[rig]
    overrides = parse_overrides(assignments)
    obj = resolve_object(object_name, catalog, overrides.object)
    config = episode_config(overrides.episode, the_rig.config)
    ctrl = the_rig.controller(controller, force_n, overrides.controller, obj.damage_force_n)
    return run_episode(EpisodeSetup(the_rig, obj, ctrl, config, seed))


def min_force(
    object_name: str,
    rig: str = "parallel",
    seed: int = 0,
    catalog: str | Path | None = None,
    assignments: Iterable[str] = (),
    start_n: float | None = None,
) -> MinForceResult:
    """Run the minimum-grip-force search of seed 003 on one object."""
    the_rig: Rig = RIGS[rig]
    overrides = parse_overrides(assignments)
    if overrides.controller:
        raise UnknownNameError(
            "option", next(iter(overrides.controller)), (), "of the minimum-force search"
        )
    obj = resolve_object(object_name, catalog, overrides.object)
    config = episode_config(overrides.episode, the_rig.config)
    return find_min_force(the_rig, obj, config, seed, start_n)
