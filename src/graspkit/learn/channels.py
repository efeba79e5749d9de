"""The 28 sensor-skin channels of seed 004 and the four sensor groups they form."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from types import MappingProxyType

from graspkit.errors import InvalidValueError, UnknownNameError

__all__ = ["CHANNELS", "FINGERS", "SENSOR_GROUPS", "group_channels"]

FINGERS = ("l", "r")
"""Left and right finger, each with its own sensor skin (seed 004, sec. III)."""

SENSOR_GROUPS: Mapping[str, tuple[str, ...]] = MappingProxyType(
    {
        "accelerometer": ("acc_x", "acc_y", "acc_z"),
        "gyroscope": ("gyro_x", "gyro_y", "gyro_z"),
        "magnetometer": ("mag_x", "mag_y", "mag_z"),
        "pressure": tuple(f"pressure_{i}" for i in range(1, 6)),
    }
)
"""Sensor group -> channel stems; a channel ``"<finger>.<stem>"`` belongs to the group of its stem.

A 9-axis IMU plus five liquid-metal pressure gauges per finger (seed 004, sec. III-IV); the
groups are the inputs of the single-sensor study (seed 004, sec. VII-F, Figs. 7-8).
"""

CHANNELS: tuple[str, ...] = tuple(
    f"{finger}.{stem}" for finger in FINGERS for stems in SENSOR_GROUPS.values() for stem in stems
)
"""The 28 channels in the canonical order: left finger then right, each acc, gyro, mag, pressure."""


def group_channels(channels: Sequence[str], group: str) -> tuple[str, ...]:
    """The channels of ``channels`` that belong to a sensor group, in their given order.

    Args:
        channels: Channel names ``"<finger>.<stem>"``.
        group: A key of :data:`SENSOR_GROUPS`.

    Raises:
        UnknownNameError: ``group`` is not a sensor group.
        InvalidValueError: None of ``channels`` belongs to the group.
    """
    if group not in SENSOR_GROUPS:
        raise UnknownNameError("sensor group", group, SENSOR_GROUPS)
    stems = set(SENSOR_GROUPS[group])
    chosen = tuple(name for name in channels if name.rpartition(".")[2] in stems)
    if not chosen:
        raise InvalidValueError(
            "channels", tuple(channels), f"at least one {group} channel (stems {sorted(stems)})"
        )
    return chosen
