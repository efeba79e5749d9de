"""``graspkit reproduce slip-anfis``: seed 003's experiments, each beside the paper's values."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from graspkit.catalog import load_catalog
from graspkit.experiments.slip_anfis.pull import PullTrial, pull_block
from graspkit.experiments.slip_anfis.trials import (
    ControlTrial,
    cup_trial,
    fruit_trial,
    minimum_force,
)
from graspkit.trace.jsonable import jsonable

__all__ = [
    "PAPER",
    "PAPER_CONTROLLED_N",
    "SlipAnfisReport",
    "reproduce",
    "work_units",
    "write_figures",
]

Progress = Callable[[str, int], None]

# seed 003, Tables 1-3: peak detail coefficients before visible slip (single trials), in [V].
PAPER_TABLE1: dict[float, float] = {1.5: -0.6803, 2.0: -0.5577, 3.0: -0.651, 4.0: -0.1658}
PAPER_TABLE2: dict[str, float] = {
    "wood": -0.5215,
    "plastic": 0.7114,
    "cloth": 0.2728,
    "paper": -0.2331,
}
PAPER_TABLE3: dict[float, float] = {8.0: 0.2954, 15.0: 0.9843, 25.0: -0.3574}
PAPER_MIN_FORCE_N = {"tomato": 2.0, "apple": 2.5}  # sec. 3.2
PAPER_CONTROLLED_N = {"tomato": 2.1, "apple": 2.7}  # sec. 3.2: after adjustment / peak
PAPER_CUP_SLIP_MM = 2.0  # sec. 3.2: "less than 2 mm"
PAPER: dict[str, object] = {
    "table1_normal_force_n": PAPER_TABLE1,
    "table2_surface": PAPER_TABLE2,
    "table3_speed_mm_s": PAPER_TABLE3,
    "min_force_n": PAPER_MIN_FORCE_N,
    "controlled_force_n": PAPER_CONTROLLED_N,
    "cup_total_slip_mm": PAPER_CUP_SLIP_MM,
}
PULL_SPEEDS_MM_S = (5.0, 10.0, 15.0, 20.0, 25.0, 30.0)  # sec. 2.2: 5 to 30 mm/s under 2 N


@dataclass(frozen=True)
class TableRow:
    """One cell of Tables 1-3: ours over seeds beside the paper's single trial."""

    label: str
    paper_v: float
    ours_mean_abs_v: float
    ours_std_abs_v: float
    ours_signed_v: tuple[float, ...]
    lead_ms: tuple[float, ...]


@dataclass
class SlipAnfisReport:
    """Everything the reproduction measured."""

    seeds: int
    pulls: list[PullTrial] = field(default_factory=list)
    tables: dict[str, list[TableRow]] = field(default_factory=dict)
    fruit: list[ControlTrial] = field(default_factory=list)
    cup: list[ControlTrial] = field(default_factory=list)

    def leads_ms(self) -> list[float]:
        """Detection lead over every trial with visible slip: travel past 0.5 mm minus first
        detection, in [ms] (NaN: slipped undetected). Trials without visible slip are left out."""
        leads = [1e3 * p.lead_s for p in self.pulls if math.isfinite(p.visible_slip_s)]
        for rows in self.tables.values():
            leads += [x for row in rows for x in row.lead_ms]
        for trial in (*self.fruit, *self.cup):
            if math.isfinite(trial.travel_mark_s):
                leads.append(1e3 * trial.lead_s)
        return leads

    def to_dict(self) -> dict[str, object]:
        """JSON-ready results."""
        leads = np.array(self.leads_ms())
        trials = [*self.fruit, *self.cup]
        out = {
            "seeds": self.seeds,
            "pull": [_pull_dict(p) for p in self.pulls],
            "tables": {k: [vars(r) for r in rows] for k, rows in self.tables.items()},
            "trials": [t.to_dict() for t in trials],
            "summary": {
                "trials": len(trials),
                "successes": sum(t.success for t in trials),
                "drops": sum(t.dropped for t in trials),
                "detection_first": int(np.sum(leads > 0)),
                "detection_late_or_missed": int(np.sum(~(leads > 0))),
                "lead_ms_median": float(np.median(leads)) if leads.size else math.nan,
                "lead_ms_min": float(np.min(leads)) if leads.size else math.nan,
            },
            "paper": PAPER,
        }
        clean: dict[str, object] = jsonable(out)
        return clean


def reproduce(
    seeds: int = 5, progress: Progress | None = None, tables: bool = True
) -> SlipAnfisReport:
    """Run the pulls at 5-30 mm/s, Tables 1-3, the coin-filled cup, the tomato and the apple."""
    tick = progress or (lambda _what, _n: None)
    report = SlipAnfisReport(seeds)
    for speed in PULL_SPEEDS_MM_S:
        report.pulls.append(pull_block(2.0, speed / 1e3, "wood", seed=0))
        tick("pulls", 1)
    if tables:
        report.tables["normal_force"] = [
            _cell(
                f"{n:g} N",
                PAPER_TABLE1[n],
                [pull_block(n, 0.015, "wood", s) for s in range(seeds)],
                tick,
            )
            for n in PAPER_TABLE1
        ]
        report.tables["surface"] = [
            _cell(
                name,
                PAPER_TABLE2[name],
                [pull_block(2.0, 0.015, name, s) for s in range(seeds)],
                tick,
            )
            for name in PAPER_TABLE2
        ]
        report.tables["speed"] = [
            _cell(
                f"{v:g} mm/s",
                PAPER_TABLE3[v],
                [pull_block(2.0, v / 1e3, "wood", s) for s in range(seeds)],
                tick,
            )
            for v in PAPER_TABLE3
        ]
    catalog = load_catalog()
    for name in ("tomato", "apple"):
        f_min = minimum_force(catalog[name])
        tick("minimum force", 1)
        for s in range(seeds):
            report.fruit.append(fruit_trial(name, s, f_min))
            tick(f"{name} trials", 1)
    for s in range(seeds):
        report.cup.append(cup_trial(s))
        tick("cup trials", 1)
    return report


def work_units(seeds: int, tables: bool = True) -> int:
    """How many ``progress`` ticks ``reproduce`` makes."""
    cells = len(PAPER_TABLE1) + len(PAPER_TABLE2) + len(PAPER_TABLE3)
    return len(PULL_SPEEDS_MM_S) + (cells * seeds if tables else 0) + 2 + 3 * seeds


def _cell(label: str, paper: float, trials: Sequence[PullTrial], tick: Progress) -> TableRow:
    tick("tables", len(trials))
    peaks = np.array([t.peak_detail_v for t in trials])
    leads = tuple(1e3 * t.lead_s for t in trials if math.isfinite(t.visible_slip_s))
    return TableRow(
        label,
        paper,
        float(np.nanmean(np.abs(peaks))),
        float(np.nanstd(np.abs(peaks))),
        tuple(float(p) for p in peaks),
        leads,
    )


def _pull_dict(p: PullTrial) -> dict[str, object]:
    return {
        "speed_mm_s": 1e3 * p.speed_m_s,
        "normal_n": p.normal_n,
        "surface": p.surface,
        "visible_slip_s": p.visible_slip_s,
        "first_detection_s": p.first_detection_s,
        "lead_ms": 1e3 * p.lead_s,
        "peak_detail_v": p.peak_detail_v,
        "detections": int(p.detections.slip.sum()),
    }


def write_figures(report: SlipAnfisReport, out: Path) -> list[Path]:
    """Figures like seed 003 Figs. 2-5 and 8-10 into ``out``."""
    from graspkit.experiments.slip_anfis import figures

    out.mkdir(parents=True, exist_ok=True)
    paths = [
        figures.pull_figure(p, out / f"pull_{1e3 * p.speed_m_s:.0f}mm_s.png") for p in report.pulls
    ]
    reference = next((p for p in report.pulls if abs(p.speed_m_s - 0.015) < 1e-9), report.pulls[0])
    paths.append(figures.stft_figure(reference, out / "stft_15mm_s.png"))
    paths.append(figures.loading_figure(reference, out / "dwt_loading_vs_slip.png"))
    for trial in (
        *report.fruit[:1],
        *[t for t in report.fruit if t.object_name == "apple"][:1],
        *report.cup[:1],
    ):
        paths.append(figures.trial_figure(trial, out / f"control_{trial.object_name}.png"))
    return paths
