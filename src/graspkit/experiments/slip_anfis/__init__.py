"""Seed 003 reproduction: pulled block, Tables 1-3, the coin-filled cup, tomato and apple."""

from __future__ import annotations

import json
import math
from pathlib import Path

from graspkit.experiments.base import Experiment, TextTable
from graspkit.experiments.slip_anfis.reproduce import (
    PAPER_CONTROLLED_N,
    SlipAnfisReport,
    reproduce,
    work_units,
    write_figures,
)
from graspkit.trace.atomic import atomic_text

__all__ = ["EXPERIMENT", "SlipAnfisReport", "reproduce"]


def _fmt(v: float, digits: int = 3) -> str:
    return (
        "n/a" if v is None or (isinstance(v, float) and not math.isfinite(v)) else f"{v:.{digits}f}"
    )


def _tables(report: SlipAnfisReport) -> list[TextTable]:
    titles = {
        "normal_force": "Table 1: peak detail before visible slip vs normal force (15 mm/s, wood)",
        "surface": "Table 2: vs surface (2 N, 15 mm/s)",
        "speed": "Table 3: vs sliding speed (2 N, wood)",
    }
    out = []
    for key, rows in report.tables.items():
        out.append(
            TextTable(
                titles[key],
                (
                    "condition",
                    "paper [V]",
                    "ours |peak| mean [V]",
                    "ours sd [V]",
                    "ours signed per seed [V]",
                    "lead [ms]",
                ),
                tuple(
                    (
                        r.label,
                        f"{r.paper_v:+.4f}",
                        _fmt(r.ours_mean_abs_v),
                        _fmt(r.ours_std_abs_v),
                        " ".join(f"{p:+.2f}" for p in r.ours_signed_v),
                        " ".join(f"{x:.0f}" for x in r.lead_ms),
                    )
                    for r in rows
                ),
            )
        )
    out.append(
        TextTable(
            "Pulled block at 5-30 mm/s under 2 N (sec. 2.2)",
            ("speed [mm/s]", "visible slip [s]", "first detection [s]", "lead [ms]", "detections"),
            tuple(
                (
                    f"{1e3 * p.speed_m_s:g}",
                    _fmt(p.visible_slip_s),
                    _fmt(p.first_detection_s),
                    _fmt(1e3 * p.lead_s, 0),
                    str(int(p.detections.slip.sum())),
                )
                for p in report.pulls
            ),
        )
    )
    trial_rows = []
    for t in (*report.fruit, *report.cup):
        paper_force = PAPER_CONTROLLED_N.get(t.object_name)
        trial_rows.append(
            (
                t.object_name,
                str(t.dropped),
                _fmt(t.f_min_n, 2),
                _fmt(t.f_max_n, 2),
                _fmt(t.f_max_n / t.f_min_n, 2),
                str(t.success),
                str(t.detections),
                _fmt(t.slip_mm, 2),
                _fmt(1e3 * t.lead_s, 0),
                "n/a" if paper_force is None else f"{paper_force:g}",
            )
        )
    out.append(
        TextTable(
            "Grip control (sec. 3.2): success = no drop and F_max < 1.2 F_min; "
            "paper: all trials succeed, "
            "tomato F_min 2.0 N, apple 2.5 N, cup slip < 2 mm",
            (
                "object",
                "dropped",
                "F_min [N]",
                "F_max [N]",
                "F_max/F_min",
                "success",
                "detections",
                "slip [mm]",
                "lead [ms]",
                "paper F [N]",
            ),
            tuple(trial_rows),
        )
    )
    return out


def _write(report: SlipAnfisReport, folder: Path) -> list[Path]:
    paths = write_figures(report, folder)
    data = atomic_text(
        folder / "slip_anfis.json", json.dumps(report.to_dict(), indent=2, allow_nan=False) + "\n"
    )
    return [*paths, data]


EXPERIMENT = Experiment(
    name="slip-anfis",
    description="seed 003: slip sensor, DWT slip detection and ANFIS grip-force control",
    run=lambda seeds, progress: reproduce(seeds, progress),
    work_units=work_units,
    to_dict=lambda report: report.to_dict(),
    tables=_tables,
    write=_write,
)
