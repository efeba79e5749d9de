"""The ``graspkit`` command line: parse, call one library function, print."""

from __future__ import annotations

import functools
import json
import math
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any, TypeVar

import numpy as np
import typer
from rich.console import Console
from rich.table import Table

from graspkit import api
from graspkit.catalog import load_catalog
from graspkit.errors import GraspkitError, UnknownNameError
from graspkit.experiments.slip_anfis.training import TRAINING_OBJECTS
from graspkit.report.folder import write_episode
from graspkit.rigs import RIGS
from graspkit.soft.rig import SOFT_SKIN
from graspkit.trace.format import jsonable

__all__ = ["app", "main"]

app = typer.Typer(
    name="graspkit",
    help="Adaptive grasping of fragile objects in a simulated, sensor-honest world.",
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
)
out_console = Console(width=None if sys.stdout.isatty() else 160)

F = TypeVar("F", bound=Callable[..., Any])

CatalogOpt = Annotated[Path | None, typer.Option("--catalog", help="Extra objects in a TOML file.")]
SetOpt = Annotated[
    list[str] | None,
    typer.Option(
        "--set", help="Override FIELD=VALUE (object field, episode.FIELD, controller.OPTION)."
    ),
]
JsonOpt = Annotated[bool, typer.Option("--json", help="Print one JSON object instead of tables.")]
RigOpt = Annotated[str, typer.Option("--rig", help="Rig name (see `graspkit rigs`).")]
SeedOpt = Annotated[int, typer.Option("--seed", help="Seed of every random draw.")]


def _guard(command: F) -> F:
    """Turn a ``GraspkitError`` into one line on stderr and exit code 2."""

    @functools.wraps(command)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return command(*args, **kwargs)
        except GraspkitError as err:
            sys.stderr.write(f"error: {err}\n")
            raise typer.Exit(2) from None

    return wrapper  # type: ignore[return-value]


def _print_json(value: object) -> None:
    sys.stdout.write(json.dumps(jsonable(value), allow_nan=False) + "\n")


@app.command("objects")
@_guard
def objects_command(catalog: CatalogOpt = None, as_json: JsonOpt = False) -> None:
    """List the object catalog with every field of every object."""
    objects = load_catalog(catalog)
    if as_json:
        _print_json(
            {
                name: {**spec.to_dict(), "coulomb_force_n": spec.coulomb_force_n}
                for name, spec in objects.items()
            }
        )
        return
    table = Table(title="object catalog (sources: graspkit objects --json)")
    for column in (
        "name",
        "shape",
        "size [mm]",
        "mass [g]",
        "friction",
        "stiffness [N/m]",
        "relaxed",
        "tau [s]",
        "damage [N]",
        "surface",
        "mg/2mu [N]",
    ):
        table.add_column(
            column, justify="left" if column in ("name", "shape", "surface") else "right"
        )
    for name, s in objects.items():
        table.add_row(
            name,
            s.shape,
            " ".join(f"{1e3 * v:g}" for v in s.size_m),
            f"{1e3 * s.mass_kg:g}",
            f"{s.friction:g}",
            f"{s.stiffness_n_per_m:g}",
            f"{s.relaxed_fraction:g}",
            f"{s.relaxation_s:g}",
            f"{s.damage_force_n:g}",
            s.surface,
            f"{s.coulomb_force_n:.3f}",
        )
    out_console.print(table)


@app.command("rigs")
@_guard
def rigs_command(as_json: JsonOpt = False) -> None:
    """List the rigs: the seed systems as gripper, sensors and controllers."""
    rows: list[dict[str, Any]] = []
    for name, rig in RIGS.items():
        sensors = [s.name for s in rig.make_sensors(np.random.default_rng(0))]
        rows.append(
            {
                "name": name,
                "source": rig.source,
                "description": rig.description,
                "sensors": sensors,
                "controllers": list(rig.controllers),
                "default_controller": rig.default_controller,
                "default_force_n": {
                    c: rig.controller_forces.get(c, rig.default_force_n) for c in rig.controllers
                },
                "max_force_n": rig.gripper.drive.max_force_n,
            }
        )
    soft = SOFT_SKIN
    rows.append(
        {
            "name": soft.name,
            "source": soft.source,
            "description": soft.description,
            "sensors": soft.sensors,
            "controllers": list(soft.controllers),
            "default_controller": soft.controllers[0],
            "default_force_n": None,
            "max_force_n": None,
            "channels": list(soft.channels),
        }
    )
    if as_json:
        _print_json(rows)
        return
    table = Table(title="rigs")
    for column in ("name", "source", "description", "sensors", "controllers", "force range [N]"):
        table.add_column(column)
    for row in rows:
        table.add_row(
            row["name"],
            row["source"],
            row["description"],
            ", ".join(row["sensors"]),
            ", ".join(row["controllers"]),
            "passive" if row["max_force_n"] is None else f"(0, {row['max_force_n']:g}]",
        )
    out_console.print(table)


@app.command("grasp")
@_guard
def grasp_command(
    object_name: Annotated[str, typer.Argument(metavar="OBJECT", help="Catalog object name.")],
    rig: RigOpt = "parallel",
    controller: Annotated[
        str | None, typer.Option("--controller", help="Controller of the rig.")
    ] = None,
    force: Annotated[
        float | None, typer.Option("--force", help="Target or constant force [N].")
    ] = None,
    seed: SeedOpt = 0,
    catalog: CatalogOpt = None,
    assignments: SetOpt = None,
    out: Annotated[Path, typer.Option("--out", help="Folder for the episode report.")] = Path(
        "runs"
    ),
    as_json: JsonOpt = False,
    snapshot: Annotated[bool, typer.Option(help="Render a scene snapshot (needs EGL).")] = True,
) -> None:
    """Run one grasp episode; write its trace, metadata, figure and snapshot under --out."""
    if rig == SOFT_SKIN.name:
        _soft_grasp(object_name, controller, force, seed, catalog, assignments, out, as_json)
        return
    result = api.grasp(object_name, rig, controller, force, seed, catalog, assignments or ())
    folder = write_episode(result, out, snapshot=snapshot)
    labels = result.labels.to_dict()
    summary = {
        "object": object_name,
        "rig": rig,
        "controller": result.setup.controller.name,
        "seed": seed,
        **labels,
        "folder": str(folder),
    }
    if as_json:
        _print_json(summary)
        return
    table = Table(title=f"grasp: {object_name} on {rig} with {result.setup.controller.name}")
    table.add_column("label")
    table.add_column("value", justify="right")
    for key, value in labels.items():
        table.add_row(key, _fmt(value))
    out_console.print(table)
    out_console.print(f"report written to {folder}/ (trace.parquet, meta.json, figure.png)")


@app.command("min-force")
@_guard
def min_force_command(
    object_name: Annotated[str, typer.Argument(metavar="OBJECT", help="Catalog object name.")],
    rig: RigOpt = "parallel",
    seed: SeedOpt = 0,
    catalog: CatalogOpt = None,
    assignments: SetOpt = None,
    start: Annotated[
        float | None, typer.Option("--start", help="Start force of the search [N].")
    ] = None,
    out: Annotated[
        Path | None, typer.Option("--out", help="Also write the search episode here.")
    ] = None,
    as_json: JsonOpt = False,
) -> None:
    """Measure the minimum grip force (seed 003, sec. 2.4) beside Coulomb's m g / (2 mu)."""
    result = api.min_force(object_name, rig, seed, catalog, assignments or (), start)
    summary = result.to_dict()
    if out is not None:
        summary["folder"] = str(write_episode(result.episode, out, snapshot=False))
    if as_json:
        _print_json(summary)
        return
    _print_quantities(f"minimum grip force: {object_name} on {rig}", summary)


@app.command("reproduce")
@_guard
def reproduce_command(
    experiment: Annotated[
        str, typer.Argument(metavar="RIG", help="Experiment: slip-anfis (seed 003).")
    ],
    seeds: Annotated[int, typer.Option("--seeds", min=1, help="Seeds per condition.")] = 5,
    out: Annotated[Path, typer.Option("--out", help="Folder for figures and data.")] = Path(
        "runs/reproduce"
    ),
    as_json: JsonOpt = False,
) -> None:
    """Regenerate a seed paper's experiments, each beside the paper's values."""
    from rich.progress import Progress

    from graspkit.experiments import EXPERIMENTS

    entry = EXPERIMENTS[experiment]
    with Progress(console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task(entry.description, total=entry.work_units(seeds))

        def tick(what: str, n: int) -> None:
            bar.update(task, advance=n, description=f"{experiment}: {what}")

        report = entry.run(seeds, tick)
    paths = entry.write(report, out / experiment)
    if as_json:
        _print_json(entry.to_dict(report))
        return
    for text in entry.tables(report):
        table = Table(title=text.title)
        for header in text.headers:
            table.add_column(header)
        for row in text.rows:
            table.add_row(*row)
        out_console.print(table)
    out_console.print(f"figures and data in {out / experiment}/ ({len(paths)} files)")


@app.command("train-anfis")
@_guard
def train_anfis_command(
    out: Annotated[Path, typer.Option("--out", help="Model file to write.")] = Path(
        "runs/anfis.json"
    ),
    seeds: Annotated[int, typer.Option("--seeds", min=1, help="Trials per object.")] = 5,
    objects: Annotated[
        str, typer.Option("--objects", help="Comma-separated catalog objects.")
    ] = ",".join(TRAINING_OBJECTS),
    radius: Annotated[float, typer.Option("--radius", help="Subtractive-clustering radius.")] = 0.8,
    as_json: JsonOpt = False,
) -> None:
    """Train the slip-anfis rig's ANFIS on successful simulated grasps (seed 003, sec. 2.4)."""
    from rich.progress import Progress

    from graspkit.control.anfis import save_model, seed003_model
    from graspkit.experiments.slip_anfis.training import collect_training_set, train_anfis

    names = [n.strip() for n in objects.split(",") if n.strip()]
    catalog = load_catalog()
    for name in names:
        catalog[name]  # unknown names fail before any simulation
    with Progress(console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task("hand-release trials", total=len(names) * seeds)
        data = collect_training_set(
            names, seeds, lambda what, n: bar.update(task, advance=n, description=what)
        )
    if data.outputs.size < 4:
        raise GraspkitError(
            f"only {data.outputs.size} slip steps from {data.successful} successful trials; "
            "run more --seeds or objects"
        )
    model, history = train_anfis(data, radius)
    save_model(model, out)
    preset = seed003_model().predict_batch(data.inputs)
    summary = {
        "model": str(out),
        "samples": int(data.outputs.size),
        "trials": data.trials,
        "successful_trials": data.successful,
        "rules": model.n_rules,
        "train_rmse_mm": float(history.train_rmse[history.best_epoch]),
        "preset_rmse_mm": float(np.sqrt(np.mean((preset - data.outputs) ** 2))),
    }
    if as_json:
        _print_json(summary)
        return
    _print_quantities("ANFIS trained on successful simulated grasps", summary)
    out_console.print(
        f"use it with: graspkit grasp tomato --rig slip-anfis --set controller.model={out}"
    )


SOFT_RIG_ARG = Annotated[str, typer.Argument(metavar="RIG", help="The rig: soft-skin.")]


def _check_soft_rig(rig: str) -> None:
    if rig != SOFT_SKIN.name:
        raise UnknownNameError("rig", rig, (SOFT_SKIN.name,), "with a grasp data set")


@app.command("dataset")
@_guard
def dataset_command(
    rig: SOFT_RIG_ARG,
    grasps: Annotated[int, typer.Option("--grasps", min=1, help="Grasps in the campaign.")] = 2585,
    out: Annotated[Path, typer.Option("--out", help="Campaign folder (resumable).")] = Path(
        "runs/soft-skin"
    ),
    workers: Annotated[
        int | None, typer.Option("--workers", min=1, help="Processes; default every core.")
    ] = None,
    seed: SeedOpt = 0,
    study: Annotated[
        str, typer.Option("--study", help="main: random objects; location: 5 spots on a bar.")
    ] = "main",
    predictor: Annotated[
        Path | None,
        typer.Option("--predictor", help="Predict live after the small lift with this model."),
    ] = None,
    as_json: JsonOpt = False,
) -> None:
    """Record a seed 004 grasp campaign: one trace per grasp, resumable, on every core."""
    from rich.progress import MofNCompleteColumn, Progress, TimeRemainingColumn

    from graspkit.learn.paper import PAPER_NOVEL_OBJECTS
    from graspkit.soft.campaign import run_campaign

    _check_soft_rig(rig)
    columns = (*Progress.get_default_columns()[:2], MofNCompleteColumn(), TimeRemainingColumn())
    with Progress(*columns, console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task(f"{rig} grasps", total=grasps)
        summary = run_campaign(
            out,
            grasps,
            seed,
            workers,
            study,
            lambda n, total: bar.update(task, advance=n, total=total),
            predictor,
        )
    result = {**summary.to_dict(), "folder": str(out)}
    if as_json:
        _print_json(result)
        return
    paper = result["paper"]
    assert isinstance(paper, dict)
    table = Table(title=f"{rig} campaign: {summary.grasps} grasps in {out}")
    for column in ("quantity", "ours", "paper (seed 004)"):
        table.add_column(column, justify="right")
    table.add_row("grasps", str(summary.grasps), str(paper["grasps"]))
    table.add_row("success rate", _pct(summary.success_rate), _pct(paper["success_rate"]))
    table.add_row(
        "stability rate (of lifted)", _pct(summary.stability_rate), _pct(paper["stability_rate"])
    )
    if summary.live_prediction is not None:
        live = summary.live_prediction
        for key in ("success_accuracy", "stability_accuracy"):
            paper_live = f"{_pct(PAPER_NOVEL_OBJECTS[key])} (novel objects)"
            table.add_row(f"live {key.replace('_', ' ')}", _pct(live[key]), paper_live)
    out_console.print(table)
    objects = Table(title="per object")
    for column in ("object", "grasps", "success rate"):
        objects.add_column(column, justify="right")
    for name, row in summary.per_object.items():
        objects.add_row(name, str(int(row["grasps"])), _pct(row["success_rate"]))
    out_console.print(objects)


@app.command("learn")
@_guard
def learn_command(
    rig: SOFT_RIG_ARG,
    data: Annotated[
        Path,
        typer.Option(
            "--data", help="Campaign folder, recordings folder (labels.csv) or saved data set."
        ),
    ],
    location_data: Annotated[
        Path | None,
        typer.Option("--location-data", help="A --study location campaign for Fig. 11."),
    ] = None,
    models: Annotated[
        str, typer.Option("--models", help="Comma-separated models.")
    ] = "LSTM,FFNN,SVM-RBF,SVM-linear,SVM-poly,ST-HMP",
    phases: Annotated[
        str, typer.Option("--phases", help="Comma-separated recordings: SL, CG.")
    ] = "SL,CG",
    seed: SeedOpt = 0,
    max_epochs: Annotated[
        int, typer.Option("--max-epochs", min=1, help="Most epochs per network fit.")
    ] = 200,
    curves: Annotated[bool, typer.Option(help="Learning curves (Fig. 4).")] = True,
    ablation: Annotated[bool, typer.Option(help="Single-sensor study (Figs. 7-8).")] = True,
    out: Annotated[Path, typer.Option("--out", help="Folder for tables, figures, JSON.")] = Path(
        "runs/soft-skin-study"
    ),
    as_json: JsonOpt = False,
) -> None:
    """Predict grasp success and stability beside seed 004 (Table I, Figs. 4, 7, 8, 11)."""
    from rich.progress import MofNCompleteColumn, Progress, TimeElapsedColumn

    from graspkit.learn import MODELS, Training
    from graspkit.learn.dataset import PHASES
    from graspkit.learn.report import study_tables, write_study_report
    from graspkit.soft.study import open_dataset, soft_skin_study

    _check_soft_rig(rig)
    names = [m.strip() for m in models.split(",") if m.strip()]
    for name in names:
        MODELS[name]  # an unknown model fails before any loading
    chosen_phases = [p.strip() for p in phases.split(",") if p.strip()]
    for phase in chosen_phases:
        if phase not in PHASES:
            raise UnknownNameError("phase", phase, PHASES)
    dataset = open_dataset(data)
    location = None if location_data is None else open_dataset(location_data)
    columns = (*Progress.get_default_columns()[:2], MofNCompleteColumn(), TimeElapsedColumn())
    with Progress(*columns, console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task("grasp-outcome study", total=None)
        results = soft_skin_study(
            dataset,
            location=location,
            models=names,
            seed=seed,
            training=Training(max_epochs=max_epochs),
            curves=curves,
            ablation=ablation,
            phases=chosen_phases,
            progress=lambda what, n, total: bar.update(
                task, advance=n, total=total, description=what
            ),
        )
    paths = write_study_report(results, out)
    if as_json:
        _print_json(results)
        return
    for table in study_tables(results):
        out_console.print(table)
    out_console.print(f"tables, figures and results.json in {out}/ ({len(paths)} files)")


@app.command("train-predictor")
@_guard
def train_predictor_command(
    rig: SOFT_RIG_ARG,
    data: Annotated[Path, typer.Option("--data", help="Campaign or recordings folder.")],
    out: Annotated[Path, typer.Option("--out", help="Model folder to write.")] = Path(
        "runs/soft-skin-predictor"
    ),
    model: Annotated[str, typer.Option("--model", help="LSTM or FFNN.")] = "LSTM",
    phase: Annotated[str, typer.Option("--phase", help="SL or CG.")] = "SL",
    seed: SeedOpt = 0,
    max_epochs: Annotated[
        int, typer.Option("--max-epochs", min=1, help="Most epochs per network fit.")
    ] = 200,
    overwrite: Annotated[bool, typer.Option(help="Replace a model folder already there.")] = False,
    as_json: JsonOpt = False,
) -> None:
    """Train the live success/stability predictor that `dataset --predictor` runs after SL."""
    from graspkit.learn import Training
    from graspkit.learn.predictor import train_predictor
    from graspkit.soft.study import open_dataset

    _check_soft_rig(rig)
    predictor = train_predictor(
        open_dataset(data), model, phase, seed, Training(max_epochs=max_epochs)
    )
    path = predictor.save(out, overwrite=overwrite)
    summary = {"model": model, "phase": phase, "folder": str(path), **predictor.describe()}
    if as_json:
        _print_json(summary)
        return
    _print_quantities(f"{rig} live predictor", summary)
    out_console.print(f"use it with: graspkit dataset {rig} --predictor {path} --out DIR")


def _pct(value: object) -> str:
    if not isinstance(value, int | float) or math.isnan(value):
        return "n/a"
    return f"{100 * value:.1f} %"


def _soft_grasp(
    object_name: str,
    controller: str | None,
    force: float | None,
    seed: int,
    catalog: Path | None,
    assignments: list[str] | None,
    out: Path,
    as_json: bool,
) -> None:
    """``graspkit grasp OBJECT --rig soft-skin``: one grasp of the seed 004 routine."""
    from graspkit.soft.campaign import run_named_grasp

    for option, value in (
        ("--force", force),
        ("--catalog", catalog),
        ("--set", assignments or None),
    ):
        if value is not None:
            raise GraspkitError(
                f"{option} does not apply to the soft-skin rig (a passive gripper on its own "
                "objects, see src/graspkit/soft/objects.toml)"
            )
    if controller not in (None, *SOFT_SKIN.controllers):
        raise UnknownNameError(
            "controller", str(controller), SOFT_SKIN.controllers, "for soft-skin"
        )
    grasp, folder = run_named_grasp(object_name, seed, out)
    summary = {
        "object": object_name,
        "rig": SOFT_SKIN.name,
        "seed": seed,
        "success": grasp.success,
        "stable": grasp.stable,
        "folder": str(folder),
    }
    if as_json:
        _print_json(summary)
        return
    table = Table(title=f"grasp: {object_name} on soft-skin")
    table.add_column("label")
    table.add_column("value", justify="right")
    for key in ("success", "stable"):
        table.add_row(key, str(summary[key]))
    out_console.print(table)
    out_console.print(f"report written to {folder}/ (trace.parquet, meta.json, figure.png)")


def _print_quantities(title: str, summary: dict[str, Any]) -> None:
    table = Table(title=title)
    table.add_column("quantity")
    table.add_column("value", justify="right")
    for key, value in summary.items():
        table.add_row(key, _fmt(value))
    out_console.print(table)


def _fmt(value: object) -> str:
    if isinstance(value, float):
        return "n/a" if math.isnan(value) else f"{value:.4g}"
    return "n/a" if value is None else str(value)


def main() -> None:
    """Console-script entry point."""
    app()
