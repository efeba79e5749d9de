"""The published numbers of seed 004, to print beside ours. Accuracies as fractions in [0, 1].

Two inconsistencies of the paper are kept as published, not resolved:

* sec. VII-B's text says "LSTMs perform best for CG data (85.67 % ± 1.5 %) and FFNNs perform
  best for SL data (91.94 % ± 1.0 %)", while Table I has 85.67 ± 1.5 for the FFNN on CG and
  91.71 ± 1.0 for the LSTM on SL (sec. VII-A agrees with the table). We hold Table I.
* The success rate is 50.90 % in sec. VI and 50.91 % in sec. VII-B; we hold 50.90 %
  (1316 / 2585 = 50.91 %, so both round the same count).

Table I has no polynomial SVM; the polynomial SVM appears only as the best stability model.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

__all__ = [
    "PAPER_DATASET",
    "PAPER_LOCATION",
    "PAPER_NOVEL_OBJECTS",
    "PAPER_SENSOR_FINDINGS",
    "PAPER_STABILITY_BEST",
    "PAPER_STABILITY_OTHERS",
    "PAPER_TABLE_I",
    "PublishedScore",
    "paper_reference",
]


@dataclass(frozen=True)
class PublishedScore:
    """An accuracy the paper reports.

    Attributes:
        mean: Mean accuracy in [0, 1].
        std: Its standard deviation in [0, 1]; None where the paper gives none.
        source: Where it is printed, e.g. ``"seed 004, Table I"``.
    """

    mean: float
    std: float | None
    source: str

    def to_json(self) -> dict[str, Any]:
        """``{"mean", "std", "source"}``."""
        return {"mean": self.mean, "std": self.std, "source": self.source}


def _table_i(cg: tuple[float, float], sl: tuple[float, float]) -> Mapping[str, PublishedScore]:
    where = "seed 004, Table I"
    return MappingProxyType(
        {"CG": PublishedScore(cg[0], cg[1], where), "SL": PublishedScore(sl[0], sl[1], where)}
    )


PAPER_TABLE_I: Mapping[str, Mapping[str, PublishedScore]] = MappingProxyType(
    {
        "LSTM": _table_i((0.8288, 0.017), (0.9171, 0.010)),
        "FFNN": _table_i((0.8567, 0.015), (0.9078, 0.012)),
        "SVM-RBF": _table_i((0.8311, 0.017), (0.8953, 0.014)),
        "SVM-linear": _table_i((0.8218, 0.022), (0.7868, 0.020)),
        "ST-HMP": _table_i((0.7529, 0.031), (0.8054, 0.014)),
    }
)
"""Grasp success, model -> phase -> score (seed 004, Table I; no SVM-poly row)."""

PAPER_STABILITY_BEST: Mapping[str, tuple[str, PublishedScore]] = MappingProxyType(
    {
        "CG": ("SVM-poly", PublishedScore(0.7123, 0.043, "seed 004, sec. VII-C")),
        "SL": ("LSTM", PublishedScore(0.7043, 0.036, "seed 004, sec. VII-C")),
    }
)
"""Grasp stability, phase -> (best model, its score) (seed 004, sec. VII-C)."""

PAPER_STABILITY_OTHERS = (0.65, 0.68)
"""Range of "most other methods" on stability, in [0, 1] (seed 004, sec. VII-C)."""

PAPER_DATASET: Mapping[str, float | int] = MappingProxyType(
    {
        "n_grasps": 2585,
        "n_objects": 38,
        "n_successful": 1316,
        "n_stable": 872,
        "success_rate": 0.5090,
        "stability_rate": 0.6626,
        "sample_rate_hz": 30.0,
        "n_channels": 28,
        "cg_duration_s": 16.5,
        "sl_duration_s": 1.5,
    }
)
"""The main data set (seed 004, secs. IV, VI and VII-A)."""

PAPER_LOCATION = PublishedScore(0.796, 0.044, "seed 004, sec. VII-G")
"""Five-class grasp location, linear SVM on accelerometer SL data, 10 random 80/20 splits of
5 x 50 grasps of one wooden block (seed 004, sec. VII-G); Fig. 11's matrix is not in the text."""

PAPER_NOVEL_OBJECTS: Mapping[str, float | int] = MappingProxyType(
    {
        "success_accuracy": 0.90,
        "stability_accuracy": 0.71,
        "success_rate": 0.35,
        "stability_rate": 0.70,
        "n_objects": 13,
        "grasps_per_object": 10,
    }
)
"""LSTMs predicting live on 13 objects never trained on (seed 004, sec. VII-E)."""

PAPER_SENSOR_FINDINGS: Mapping[str, str] = MappingProxyType(
    {
        "accelerometer": "on par with all sensors, CG and SL",
        "gyroscope": "cannot predict success from CG; higher on SL, far below all sensors",
        "magnetometer": "no meaningful results, CG and SL",
        "pressure": "about 10 % below all sensors",
    }
)
"""LSTM success accuracy with one sensor group, as described (seed 004, sec. VII-F, Figs. 7-8;
the figures' numbers are not in the text)."""


def paper_reference() -> dict[str, Any]:
    """The published numbers in the layout of :func:`~graspkit.learn.study.run_study`."""
    return {
        "success": {
            phase: {model: scores[phase].to_json() for model, scores in PAPER_TABLE_I.items()}
            for phase in ("SL", "CG")
        },
        "stability": {
            phase: {model: score.to_json()}
            for phase, (model, score) in PAPER_STABILITY_BEST.items()
        },
        "stability_others": list(PAPER_STABILITY_OTHERS),
        "success_rate": PAPER_DATASET["success_rate"],
        "stability_rate": PAPER_DATASET["stability_rate"],
        "dataset": dict(PAPER_DATASET),
        "location": PAPER_LOCATION.to_json(),
        "novel_objects": dict(PAPER_NOVEL_OBJECTS),
        "sensor_ablation": dict(PAPER_SENSOR_FINDINGS),
    }
