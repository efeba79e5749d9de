"""Campaigns: many episodes of one rig, one trace folder per grasp, resumable, on every core.

Every grasp is built from its own seed (campaign seed, grasp index), so a campaign run in
pieces, on any number of workers, or resumed after a crash gives the same grasps. A grasp's
folder is written whole or not at all; a resumed run skips the folders already there. The
campaign's settings (rig, seed, study, the rig's routine config, the live predictor) are stored
in the folder and checked when it is resumed.
"""

from __future__ import annotations

import dataclasses
import json
import os
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Protocol, runtime_checkable

from graspkit.campaign.summary import GRASPS_DIR, CampaignSummary, grasp_folders, summarize
from graspkit.episode.runner import EpisodeSetup, run_episode
from graspkit.errors import InvalidValueError
from graspkit.rigs.base import Rig
from graspkit.trace.atomic import atomic_text
from graspkit.trace.format import episode_meta, episode_table
from graspkit.trace.io import write_folder
from graspkit.trace.jsonable import jsonable

__all__ = ["CAMPAIGN_FORMAT", "SETTINGS_FILE", "CampaignRig", "run_campaign", "run_grasp"]

CAMPAIGN_FORMAT = "graspkit-campaign/2"
SETTINGS_FILE = "campaign_settings.json"
SUMMARY_FILE = "campaign.json"


@runtime_checkable
class CampaignRig(Rig, Protocol):
    """A rig that records campaigns."""

    def campaign_setup(
        self, index: int, seed: int, study: str, predictor: str | None
    ) -> EpisodeSetup:
        """The setup of grasp ``index`` of a campaign (``predictor``: a live-predictor folder)."""
        ...

    def campaign_reference(self) -> dict[str, object] | None:
        """The published data set this campaign stands beside (None: none)."""
        ...

    def check_predictor(self, path: str) -> None:
        """Load a live predictor once, so a bad folder fails before any grasp."""
        ...


def run_grasp(
    rig: CampaignRig, index: int, seed: int, out: Path, study: str, predictor: str | None
) -> dict[str, object]:
    """Build, run and write ``out/grasps/<index>``; its labels."""
    result = run_episode(rig.campaign_setup(index, seed, study, predictor))
    folder = out / GRASPS_DIR / f"{index:05d}"
    write_folder(folder, episode_table(result), episode_meta(result))
    return {"index": index, "object": result.setup.obj.name, **result.labels.to_dict()}


def _settings(rig: CampaignRig, seed: int, study: str, predictor: str | None) -> dict[str, object]:
    config = rig.config
    is_config = dataclasses.is_dataclass(config) and not isinstance(config, type)
    settings: dict[str, object] = jsonable(
        {
            "format": CAMPAIGN_FORMAT,
            "rig": rig.name,
            "seed": seed,
            "study": study,
            "config": dataclasses.asdict(config) if is_config else None,
        }
    )
    if predictor is not None:  # absent when none: folders from before the key still resume
        settings["predictor"] = predictor
    return settings


def check_campaign(
    folder: Path, rig: CampaignRig, seed: int, study: str, predictor: str | None = None
) -> bool:
    """True when ``folder`` holds nothing or this same campaign; raise for another campaign.

    Raises:
        InvalidValueError: The folder holds a campaign of other settings.
    """
    marker = folder / SETTINGS_FILE
    if not marker.exists():
        return False
    try:
        found = json.loads(marker.read_text("utf-8"))
    except (OSError, ValueError) as err:
        raise InvalidValueError(
            "campaign folder", str(folder), f"a readable {SETTINGS_FILE} ({err})"
        ) from None
    wanted = _settings(rig, seed, study, predictor)
    if found != wanted:
        different = sorted(
            k
            for k in set(found) | set(wanted)
            if not isinstance(found, dict) or found.get(k) != wanted.get(k)
        )
        raise InvalidValueError(
            "campaign folder",
            str(folder),
            f"the same settings it was started with (differs in {', '.join(different)}: "
            f"{ {k: found.get(k) for k in different} if isinstance(found, dict) else found })",
        )
    return True


def run_campaign(
    rig: CampaignRig,
    out: str | Path,
    grasps: int,
    seed: int = 0,
    workers: int | None = None,
    study: str = "main",
    progress: Callable[[int, int], None] | None = None,
    predictor: str | Path | None = None,
) -> CampaignSummary:
    """Run the grasps not yet in ``out`` (resumable), on ``workers`` processes (all cores).

    ``progress(advance, total)`` is called once with the grasps already there, then per grasp.

    Raises:
        InvalidValueError: A bad count, study or worker number, or a folder of another campaign.
    """
    studies = rig.supports.studies
    if study not in studies:
        raise InvalidValueError("study", study, f"one of {', '.join(studies)}")
    if grasps < 1:
        raise InvalidValueError("grasps", grasps, "at least 1")
    if seed < 0:
        raise InvalidValueError("seed", seed, "a whole number >= 0")
    if workers is not None and workers < 1:
        raise InvalidValueError("workers", workers, "at least 1 (or none for every core)")
    folder = Path(out)
    live = None if predictor is None else str(Path(predictor).resolve())
    if live is not None:
        rig.check_predictor(live)  # a bad model folder fails here, not in every worker
    started = check_campaign(folder, rig, seed, study, live)
    (folder / GRASPS_DIR).mkdir(parents=True, exist_ok=True)
    if not started:
        atomic_text(folder / SETTINGS_FILE, json.dumps(_settings(rig, seed, study, live)) + "\n")
    done = {int(p.name) for p in grasp_folders(folder) if p.name.isdigit()}
    todo = [i for i in range(grasps) if i not in done]
    tick = progress or (lambda _done, _total: None)
    tick(len(done & set(range(grasps))), grasps)
    count = min(workers or os.cpu_count() or 1, max(1, len(todo)))
    if count == 1:
        for i in todo:
            run_grasp(rig, i, seed, folder, study, live)
            tick(1, grasps)
    else:
        with ProcessPoolExecutor(max_workers=count) as pool:
            for future in as_completed(
                [pool.submit(run_grasp, rig, i, seed, folder, study, live) for i in todo]
            ):
                future.result()
                tick(1, grasps)
    summary = summarize(folder, rig.campaign_reference())
    atomic_text(folder / SUMMARY_FILE, json.dumps(jsonable(summary.to_dict()), indent=2) + "\n")
    return summary
