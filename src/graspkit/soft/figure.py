"""The soft grasp figure: the skin's pressure, IMU and the object's height, phases shaded."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from graspkit.episode.runner import EpisodeResult
from graspkit.learn.channels import FINGERS
from graspkit.report.figure import pyplot, shade_phases

__all__ = ["plot_soft_grasp"]


def plot_soft_grasp(result: EpisodeResult, path: str | Path) -> Path:
    """Five gauges per finger [kPa], accelerometer and gyroscope norms, object height; at the
    skin's 30 Hz samples."""
    plt = pyplot()
    rows = result.record_rows()
    t = result.time_s[rows]
    phase = result.phase[rows]
    column = {name: j for j, name in enumerate(result.channels)}
    fig, axes = plt.subplots(4, 1, figsize=(9, 9), sharex=True, constrained_layout=True)
    for i, ax in enumerate(axes):
        shade_phases(ax, t, phase, label=i == 0)
    values = result.values[rows]
    for finger, style in zip(FINGERS, ("-", "--"), strict=True):
        for k in range(1, 6):
            axes[0].plot(
                t,
                values[:, column[f"{finger}.pressure_{k}"]],
                style,
                color=plt.get_cmap("viridis")(k / 6),
                lw=0.9,
                label=f"gauge {k} (tip: 5), l finger" if finger == "l" else None,
            )
        for ax, stem, unit in ((axes[1], "acc", "m/s²"), (axes[2], "gyro", "rad/s")):
            xyz = values[:, [column[f"{finger}.{stem}_{a}"] for a in "xyz"]]
            ax.plot(t, np.linalg.norm(xyz, axis=1), style, lw=0.9, label=f"{finger} finger")
            ax.set_ylabel(f"|{stem}| [{unit}]")
    axes[0].plot([], [], "--", color="0.4", label="r finger: dashed")
    axes[0].set_ylabel("pressure [kPa]")
    axes[0].legend(fontsize=6, ncol=3, loc="upper left")
    axes[1].legend(fontsize=7)
    z = result.truth_column("object_pos_z")[rows]
    rise_mm = (z - z[0]) * 1e3
    axes[3].plot(t, rise_mm, color="k", lw=1.0, label="object rise (truth)")
    arm_mm = result.truth_column("mount_z_m")[rows] * 1e3
    axes[3].plot(t, arm_mm, color="tab:blue", lw=0.8, label="arm z")
    axes[3].set_ylabel("height [mm]")
    axes[3].set_xlabel("time [s]")
    axes[3].legend(fontsize=7)
    s, labels = result.setup, result.labels
    fig.suptitle(
        f"{s.rig.name}: {s.obj.name}, seed {s.seed}  success={labels.success} "
        f"stable={labels.stable}",
        fontsize=10,
    )
    out = Path(path)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
