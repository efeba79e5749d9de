"""Campaign folder -> ``graspkit.learn.GraspDataset`` (CG and SL recordings, labels)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from graspkit.errors import GraspkitError
from graspkit.learn.channels import CHANNELS
from graspkit.learn.dataset import GraspDataset
from graspkit.soft.runner import SoftConfig, SoftPhase, fit_rows, phase_lengths
from graspkit.soft.trace import phase_rows
from graspkit.trace.io import read_trace

__all__ = ["GRASPS_DIR", "grasp_folders", "load_campaign"]

GRASPS_DIR = "grasps"


def grasp_folders(folder: str | Path) -> list[Path]:
    """Complete grasp folders of a campaign, in grasp order."""
    base = Path(folder) / GRASPS_DIR
    if not base.is_dir():
        raise GraspkitError(f"{folder} is not a soft-skin data set: no {GRASPS_DIR}/ folder")
    return sorted(p for p in base.iterdir() if p.is_dir() and not p.name.startswith("."))


def load_campaign(folder: str | Path, config: SoftConfig | None = None) -> GraspDataset:
    """Read every grasp trace; CG and SL padded/trimmed to the routine's 16.5 s and 1.5 s."""
    c = config or SoftConfig()
    lengths = phase_lengths(c)
    cg, sl, success, stable, objects, location = [], [], [], [], [], []
    for path in grasp_folders(folder):
        trace = read_trace(path)
        labels = trace.meta["labels"]
        cg.append(fit_rows(phase_rows(trace.table, SoftPhase.CG), lengths[SoftPhase.CG]))
        sl.append(fit_rows(phase_rows(trace.table, SoftPhase.SL), lengths[SoftPhase.SL]))
        success.append(bool(labels["success"]))
        stable.append(bool(labels["stable"]))
        objects.append(str(trace.meta["object"]["name"]))
        location.append(int(trace.meta.get("location", -1)))
    if not cg:
        raise GraspkitError(f"{folder} holds no grasps yet")
    has_location = any(v >= 0 for v in location)
    return GraspDataset(
        cg=np.stack(cg),
        sl=np.stack(sl),
        channels=CHANNELS,
        success=np.array(success),
        stable=np.array(stable),
        objects=np.array(objects),
        location=np.array(location) if has_location else None,
        sample_rate_hz=c.record_hz,
    )
