"""The whole grasp-outcome study of seed 004, secs. VI-VII, as one JSON-ready dictionary."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from graspkit.errors import InvalidValueError, UnknownNameError
from graspkit.learn.channels import SENSOR_GROUPS
from graspkit.learn.dataset import PHASES, GraspDataset
from graspkit.learn.models import MODEL_NAMES, MODELS, Training
from graspkit.learn.paper import (
    PAPER_DATASET,
    PAPER_LOCATION,
    PAPER_NOVEL_OBJECTS,
    PAPER_STABILITY_BEST,
    PAPER_TABLE_I,
    paper_reference,
)
from graspkit.learn.protocol import (
    TARGETS,
    evaluate,
    learning_curve,
    location_study,
    novel_objects,
    sensor_ablation,
    task_data,
)
from graspkit.learn.scores import FoldScores

__all__ = [
    "PAPER_DATASET",
    "PAPER_LOCATION",
    "PAPER_NOVEL_OBJECTS",
    "PAPER_STABILITY_BEST",
    "PAPER_TABLE_I",
    "Progress",
    "StudyOptions",
    "paper_reference",
    "run_study",
]

Progress = Callable[[str, int, int], None]
"""``progress(description, advance, total)``: once with ``advance=0`` before the first fit,
then with ``advance=1`` after every fitted model; ``total`` is the number of fits of the run
(for example ``bar.update(task, description=d, advance=a, total=t)`` with Rich)."""

LOCATION_SPLITS = 10  # seed 004, sec. VII-G: 10 random 80/20 splits


@dataclass(frozen=True)
class StudyOptions:
    """What :func:`run_study` runs besides the main table.

    Attributes:
        targets: Learning targets of the main table, ``"success"`` and/or ``"stability"``.
        phases: Recording phases, ``"SL"`` and/or ``"CG"``.
        training: Budget of the networks.
        n_folds: Cross-validation folds (5 in seed 004).
        curve_fractions: Training fractions of the learning curves (seed 004, Fig. 4), run for
            ``curve_target``, every phase and every model; None skips them.
        curve_target: Target of the learning curves (success in Fig. 4).
        ablation_model: Model of the single-sensor study (seed 004, Figs. 7-8: LSTM), run on
            every phase for ``ablation_target``; None skips it.
        ablation_target: Target of the single-sensor study.
        location: Run the grasp-location study (seed 004, sec. VII-G; needs locations).
        held_out_objects: Objects for the novel-object test (seed 004, sec. VII-E), run on SL
            for every target; empty skips it.
        novel_model: Model of the novel-object test (seed 004: LSTM).
        per_object_model: Model whose SL success predictions are broken down per object
            (seed 004, Fig. 5: LSTM), if it is among the models; None skips it.
    """

    targets: tuple[str, ...] = TARGETS
    phases: tuple[str, ...] = ("SL", "CG")
    training: Training = field(default_factory=Training)
    n_folds: int = 5
    curve_fractions: tuple[float, ...] | None = None
    curve_target: str = "success"
    ablation_model: str | None = None
    ablation_target: str = "success"
    location: bool = False
    held_out_objects: tuple[str, ...] = ()
    novel_model: str = "LSTM"
    per_object_model: str | None = "LSTM"

    def __post_init__(self) -> None:
        for target in (*self.targets, self.curve_target, self.ablation_target):
            if target not in TARGETS:
                raise UnknownNameError("target", target, TARGETS)
        if not self.targets or not self.phases:
            raise InvalidValueError(
                "phases/targets", (self.phases, self.targets), "at least one each"
            )
        for phase in self.phases:
            if phase not in PHASES:
                raise UnknownNameError("phase", phase, PHASES)
        for model in (self.ablation_model, self.novel_model):
            if model is not None and model not in MODELS:
                raise UnknownNameError("model", model, MODELS)
        if self.n_folds < 2:
            raise InvalidValueError("n_folds", self.n_folds, "an integer >= 2")

    def n_fits(self, n_models: int) -> int:
        """Models fitted by a run over ``n_models`` models (the progress total)."""
        per_cell = self.n_folds * len(self.phases)
        fits = len(self.targets) * n_models * per_cell
        if self.curve_fractions is not None:
            fits += n_models * len(self.curve_fractions) * per_cell
        if self.ablation_model is not None:
            fits += len(SENSOR_GROUPS) * per_cell
        if self.location:
            fits += LOCATION_SPLITS
        if self.held_out_objects:
            fits += len(self.targets)
        return fits


def run_study(
    dataset: GraspDataset,
    seed: int = 0,
    models: Sequence[str] = MODEL_NAMES,
    *,
    options: StudyOptions | None = None,
    progress: Progress | None = None,
) -> dict[str, Any]:
    """Every model on every target and phase, plus the optional sections of ``options``.

    Returns:
        ``{"success": {"SL": {"LSTM": {"mean", "std", "folds"}, ...}, "CG": {...}},
        "stability": {...}, "success_rate", "stability_rate", "n_grasps", "n_successful",
        "seed", "models", "channels"}`` with, when asked for, ``"per_object"``,
        ``"learning_curves"``, ``"sensor_ablation"``, ``"location"`` and ``"novel_objects"``.
        Accuracies are fractions in [0, 1]; strict JSON (no NaN). Compare with
        :func:`~graspkit.learn.paper.paper_reference`, which has the same layout.
    """
    opts = options if options is not None else StudyOptions()
    names = tuple(dict.fromkeys(models))
    for name in names:
        if name not in MODELS:
            raise UnknownNameError("model", name, MODELS)
    _check_sections(dataset, opts)
    total = opts.n_fits(len(names))

    def on_fit(description: str) -> None:
        if progress is not None:
            progress(description, 1, total)

    if progress is not None:
        progress("grasp-outcome study", 0, total)
    common: dict[str, Any] = {"training": opts.training, "n_folds": opts.n_folds, "on_fit": on_fit}
    results: dict[str, Any] = {
        "seed": seed,
        "models": list(names),
        "channels": list(dataset.channels),
        "n_grasps": dataset.n_grasps,
        "n_successful": int(dataset.success.sum()),
        "success_rate": _finite(dataset.success_rate),
        "stability_rate": _finite(dataset.stability_rate),
    }
    main: dict[tuple[str, str, str], FoldScores] = {}
    for target in opts.targets:
        results[target] = {}
        for phase in opts.phases:
            for name in names:
                main[target, phase, name] = evaluate(dataset, target, phase, name, seed, **common)
            results[target][phase] = {name: main[target, phase, name].to_json() for name in names}
    if ("success", "SL", opts.per_object_model) in main:
        scores = main["success", "SL", str(opts.per_object_model)]
        results["per_object"] = scores.per_object(dataset.objects)
    if opts.curve_fractions is not None:
        curves = results["learning_curves"] = {opts.curve_target: {}}
        for phase in opts.phases:
            curves[opts.curve_target][phase] = {
                name: learning_curve(
                    dataset, opts.curve_target, phase, name, seed, opts.curve_fractions, **common
                ).to_json()
                for name in names
            }
    if opts.ablation_model is not None:
        target, name = opts.ablation_target, opts.ablation_model
        ablation = results["sensor_ablation"] = {target: {}}
        for phase in opts.phases:
            groups = sensor_ablation(dataset, target, phase, name, seed, **common)
            cell = {group: scores.to_json() for group, scores in groups.items()}
            if (target, phase, name) in main:
                cell["all"] = main[target, phase, name].to_json()
            ablation[target][phase] = cell
    if opts.location:
        results["location"] = location_study(
            dataset, seed, n_splits=LOCATION_SPLITS, training=opts.training, on_fit=on_fit
        ).to_json()
    if opts.held_out_objects:
        results["novel_objects"] = {
            target: novel_objects(
                dataset,
                opts.held_out_objects,
                target,
                "SL",
                opts.novel_model,
                seed,
                training=opts.training,
                on_fit=on_fit,
            ).to_json()
            for target in opts.targets
        }
    return results


def _check_sections(dataset: GraspDataset, opts: StudyOptions) -> None:
    """Fail before hours of training, not after, on sections the data set cannot serve."""
    if opts.location and dataset.location is None:
        raise InvalidValueError("dataset.location", None, "grasp locations for the location study")
    if opts.held_out_objects:
        known = set(dataset.objects.tolist())
        for name in opts.held_out_objects:
            if name not in known:
                raise UnknownNameError("object", name, known)
        held = np.isin(dataset.objects, opts.held_out_objects)
        for target in opts.targets:
            _, _, rows = task_data(dataset, target, "SL")
            if held[rows].all() or not held[rows].any():
                raise InvalidValueError(
                    "held_out_objects",
                    opts.held_out_objects,
                    f"objects with {target} grasps, leaving others to train on",
                )


def _finite(value: float) -> float | None:
    return value if math.isfinite(value) else None
