"""The soft grasp figure: the skin's pressure, IMU and the object's height, phases shaded."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from graspkit.learn.channels import CHANNELS, FINGERS
from graspkit.report.figure import shade_phases
from graspkit.soft.runner import SoftGrasp, SoftPhase

__all__ = ["plot_soft_grasp"]


def plot_soft_grasp(grasp: SoftGrasp, path: str | Path, title: str = "") -> Path:
    """Five gauges per finger [kPa], accelerometer and gyroscope norms, object height."""
    t = grasp.time_s
    column = {name: j for j, name in enumerate(CHANNELS)}
    fig, axes = plt.subplots(4, 1, figsize=(9, 9), sharex=True, constrained_layout=True)
    names = [str(p) for p in SoftPhase]
    for i, ax in enumerate(axes):
        shade_phases(ax, t, grasp.phase, label=i == 0, names=names)
    for finger, style in zip(FINGERS, ("-", "--"), strict=True):
        for k in range(1, 6):
            axes[0].plot(
                t,
                grasp.values[:, column[f"{finger}.pressure_{k}"]],
                style,
                color=plt.get_cmap("viridis")(k / 6),
                lw=0.9,
                label=f"gauge {k} (tip: 5), l finger" if finger == "l" else None,
            )
        for ax, stem, unit in ((axes[1], "acc", "m/s²"), (axes[2], "gyro", "rad/s")):
            xyz = grasp.values[:, [column[f"{finger}.{stem}_{a}"] for a in "xyz"]]
            ax.plot(t, np.linalg.norm(xyz, axis=1), style, lw=0.9, label=f"{finger} finger")
            ax.set_ylabel(f"|{stem}| [{unit}]")
    axes[0].plot([], [], "--", color="0.4", label="r finger: dashed")
    axes[0].set_ylabel("pressure [kPa]")
    axes[0].legend(fontsize=6, ncol=3, loc="upper left")
    axes[1].legend(fontsize=7)
    rise_mm = (grasp.truth["object_z"] - grasp.truth["object_z"][0]) * 1e3
    axes[3].plot(t, rise_mm, color="k", lw=1.0, label="object rise (truth)")
    axes[3].plot(t, grasp.truth["mount_z"] * 1e3, color="tab:blue", lw=0.8, label="arm z")
    axes[3].set_ylabel("height [mm]")
    axes[3].set_xlabel("time [s]")
    axes[3].legend(fontsize=7)
    labels = f"success={grasp.success} stable={grasp.stable}"
    fig.suptitle(f"{title}  {labels}".strip(), fontsize=10)
    out = Path(path)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
