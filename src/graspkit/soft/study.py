"""The seed 004 learning study on a campaign folder or a user's own recordings."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from graspkit.campaign.summary import GRASPS_DIR
from graspkit.errors import GraspkitError
from graspkit.learn import (
    MODEL_NAMES,
    GraspDataset,
    Progress,
    StudyOptions,
    Training,
    load_dataset,
    load_recordings,
    location_study,
    run_study,
    task_data,
)
from graspkit.learn.external import LABELS_FILE
from graspkit.learn.protocol import CURVE_FRACTIONS
from graspkit.learn.study import LOCATION_SPLITS
from graspkit.soft.dataset import load_campaign
from graspkit.soft.placement import CAMPAIGN_WEIGHTS

__all__ = ["NOVEL_OBJECTS", "novel_objects_in", "open_dataset", "soft_skin_study"]

# seed 004, sec. VI: 75 % of the grasps on 10 objects; the campaign's other objects are the
# ones held out for the novel-object test (sec. VII-E tested 13 new ones live).
NOVEL_OBJECTS = tuple(list(CAMPAIGN_WEIGHTS)[10:])


def open_dataset(path: str | Path) -> GraspDataset:
    """A data set from a campaign folder (``grasps/<n>/`` traces), a recordings folder
    (``labels.csv`` and per-grasp CSV or Parquet files) or a saved ``.npz`` data set."""
    where = Path(path)
    if where.is_file():
        return load_dataset(where)
    if (where / LABELS_FILE).is_file():
        return load_recordings(where)
    if (where / GRASPS_DIR).is_dir():
        return load_campaign(where)
    raise GraspkitError(
        f"{where} is not a data set: expected a campaign folder (with {GRASPS_DIR}/ of traces), "
        f"a recordings folder (with {LABELS_FILE}) or a saved data set file"
    )


def novel_objects_in(
    dataset: GraspDataset, wanted: Sequence[str] = NOVEL_OBJECTS
) -> tuple[str, ...]:
    """The held-out objects present in ``dataset`` if both targets can be tested on them
    and trained without them; empty otherwise."""
    names = tuple(n for n in wanted if n in set(dataset.objects.tolist()))
    if not names:
        return ()
    held = np.isin(dataset.objects, names)
    for target in ("success", "stability"):
        _, y, rows = task_data(dataset, target, "SL")
        train = ~held[rows]
        if held[rows].sum() == 0 or np.unique(y[train]).size < 2:
            return ()
    return names


def soft_skin_study(
    dataset: GraspDataset,
    *,
    location: GraspDataset | None = None,
    models: Sequence[str] = MODEL_NAMES,
    seed: int = 0,
    training: Training | None = None,
    curves: bool = True,
    ablation: bool = True,
    novel: bool = True,
    phases: Sequence[str] = ("SL", "CG"),
    progress: Progress | None = None,
) -> dict[str, Any]:
    """Table I, stability, learning curves (Fig. 4), sensor ablation (Figs. 7-8), novel objects
    (sec. VII-E) and, from a location campaign, the grasp-location study (Fig. 11).

    ``phases`` restricts the main table, curves and ablation to some recordings (``("SL",)``
    skips the 16.5 s CG recordings, by far the longest to train on)."""
    held_out = novel_objects_in(dataset) if novel else ()
    options = StudyOptions(
        phases=tuple(dict.fromkeys(phases)),
        training=training or Training(),
        curve_fractions=CURVE_FRACTIONS if curves else None,
        ablation_model="LSTM" if ablation and "LSTM" in models else None,
        held_out_objects=held_out,
        per_object_model="LSTM" if "LSTM" in models else None,
    )
    location_fits = LOCATION_SPLITS if location is not None else 0
    total = options.n_fits(len(dict.fromkeys(models))) + location_fits

    def tick(description: str, advance: int, _total: int) -> None:
        if progress is not None:
            progress(description, advance, total)

    results = run_study(dataset, seed, models, options=options, progress=tick)
    if location is not None:
        if location.location is None:
            raise GraspkitError(
                "the location data set has no grasp locations (run --study location)"
            )
        results["location"] = location_study(
            location,
            seed,
            n_splits=LOCATION_SPLITS,
            training=options.training,
            on_fit=lambda what: tick(what, 1, total),
        ).to_json()
    results["novel_objects_held_out"] = list(held_out)
    return results
