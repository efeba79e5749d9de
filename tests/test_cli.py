"""The command-line contract: names, JSON keys, exit codes, nothing left behind on errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from graspkit.catalog.loader import _FIELDS
from graspkit.cli import app

runner = CliRunner()


def run(*args: str):
    return runner.invoke(app, list(args))


def test_objects_json_lists_every_field_of_every_object(catalog):
    result = run("objects", "--json")
    assert result.exit_code == 0
    data = json.loads(result.stdout)
    assert set(data) == set(catalog)
    for entry in data.values():
        assert set(_FIELDS) <= set(entry)


def test_objects_table():
    result = run("objects")
    assert result.exit_code == 0 and "tomato" in result.stdout


def test_rigs_lists_parallel():
    result = run("rigs", "--json")
    assert result.exit_code == 0
    rigs = {r["name"]: r for r in json.loads(result.stdout)}
    assert set(rigs["parallel"]["controllers"]) >= {"open-loop", "pid"}
    assert rigs["parallel"]["sensors"] == ["fsr_l", "fsr_r"]


def test_grasp_json_and_report_folder(tmp_path: Path):
    result = run(
        "grasp",
        "tomato",
        "--controller",
        "pid",
        "--force",
        "3",
        "--seed",
        "2",
        "--out",
        str(tmp_path),
        "--json",
        "--no-snapshot",
    )
    assert result.exit_code == 0, result.output
    labels = json.loads(result.stdout)
    for key in ("success", "stable", "slip_mm", "peak_force_n", "damaged"):
        assert key in labels
    assert labels["success"] is True
    folder = Path(labels["folder"])
    assert {p.name for p in folder.iterdir()} == {"trace.parquet", "meta.json", "figure.png"}


def test_grasp_with_overrides(tmp_path: Path):
    result = run(
        "grasp",
        "tomato",
        "--controller",
        "open-loop",
        "--force",
        "2.5",
        "--set",
        "mass_kg=0.3",
        "--set",
        "episode.hold_s=1",
        "--out",
        str(tmp_path),
        "--json",
        "--no-snapshot",
    )
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["success"] is False  # 300 g needs 4.2 N


def test_min_force_json(tmp_path: Path):
    result = run("min-force", "wooden_block", "--json")
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["min_force_n"] == pytest.approx(data["coulomb_n"], rel=0.1)


@pytest.mark.parametrize(
    "args, fragment",
    [
        (("grasp", "tomatoo"), "unknown object 'tomatoo'; valid: apple"),
        (("grasp", "tomato", "--set", "mass_kg=-0.1"), "mass_kg"),
        (("grasp", "tomato", "--force", "100"), "force=100.0"),
        (("grasp", "tomato", "--controller", "fuzzy"), "valid: open-loop, pid"),
        (("grasp", "tomato", "--rig", "nao"), "unknown rig 'nao'"),
        (("grasp", "tomato", "--set", "episode.hold_s=-1"), "episode.hold_s"),
        (("grasp", "tomato", "--set", "gripper.x=1"), "--set prefix"),
        (("min-force", "tomato", "--set", "controller.variant=PI"), "option"),
    ],
)
def test_bad_input_is_one_clear_line_and_no_trace(tmp_path: Path, args, fragment):
    out = tmp_path / "runs"
    result = run(*args, "--out", str(out)) if args[0] == "grasp" else run(*args)
    assert result.exit_code == 2
    message = result.stderr.strip()
    assert message.startswith("error: ") and fragment in message
    assert "\n" not in message and "Traceback" not in result.output
    assert not out.exists()


def test_malformed_catalog_file(tmp_path: Path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[plum\nmass_kg = 1")
    result = run("grasp", "plum", "--catalog", str(bad), "--out", str(tmp_path / "runs"))
    assert result.exit_code == 2 and "not valid TOML" in result.stderr
    assert not (tmp_path / "runs").exists()


def test_object_too_wide_for_the_gripper(tmp_path: Path):
    result = run("grasp", "tomato", "--set", "size_m=0.05", "--out", str(tmp_path / "runs"))
    assert result.exit_code == 2 and "grasp width" in result.stderr
