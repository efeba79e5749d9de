"""One episode per registry entry, the package's public names, the headless render."""

from __future__ import annotations

import importlib
from pathlib import Path

import numpy as np
import pytest
from matplotlib import image

from graspkit.rigs import RIGS

PACKAGES = (
    "graspkit.catalog",
    "graspkit.sensors",
    "graspkit.episode",
    "graspkit.rigs",
    "graspkit.trace",
    "graspkit.report",
)


@pytest.mark.parametrize(
    "rig_name, controller", [(r, c) for r in RIGS for c in RIGS[r].controllers]
)
def test_every_rig_and_controller_grasps_the_tomato(catalog, rig_name, controller):
    from graspkit.episode import EpisodeSetup, run_episode

    rig = RIGS[rig_name]
    result = run_episode(EpisodeSetup(rig, catalog["tomato"], rig.controller(controller)))
    assert result.labels.success and not result.labels.damaged


@pytest.mark.parametrize("package", PACKAGES)
def test_all_names_exist(package):
    module = importlib.import_module(package)
    for name in module.__all__:
        assert hasattr(module, name), f"{package}.{name}"
    assert len(set(module.__all__)) == len(module.__all__)


def test_snapshot_renders_headless(tmp_path: Path, episode):
    from graspkit.report import render_snapshot

    result = episode("tomato", "open-loop", 3.0)
    pixels = image.imread(render_snapshot(result, tmp_path / "snap.png"))
    assert pixels.shape[:2] == (480, 640)
    assert np.std(pixels[..., :3]) > 0.05  # a scene, not a blank frame
