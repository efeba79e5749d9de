"""The study report: tables beside the paper's numbers with Δ, files, figures, bad input."""

from __future__ import annotations

import copy
import json

import pytest

from graspkit.errors import InvalidValueError
from graspkit.learn import (
    PAPER_DATASET,
    PAPER_LOCATION,
    PAPER_NOVEL_OBJECTS,
    PAPER_STABILITY_BEST,
    PAPER_TABLE_I,
    SENSOR_GROUPS,
    StudyOptions,
    paper_reference,
    render_tables,
    run_study,
    study_tables,
    write_study_report,
)
from graspkit.learn.report import MAJORITY_ROW, REPORT_FILES
from learn_synthetic import make_synthetic

MODELS = ("SVM-linear", "SVM-RBF")  # fast, and both in Table I
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def results():
    """A real study with every section, on 60 synthetic grasps (well under a second)."""
    options = StudyOptions(
        curve_fractions=(0.5, 1.0),
        ablation_model="SVM-linear",
        location=True,
        held_out_objects=("grape",),
        per_object_model="SVM-linear",
        novel_model="SVM-linear",  # the paper's LSTM would cost seconds here
    )
    ds = make_synthetic(60, seed=2, n_locations=5, signal=3.0)
    return run_study(ds, seed=0, models=MODELS, options=options)


@pytest.fixture
def fresh(results):
    return copy.deepcopy(results)


def rows(table):
    """``{first cell: {column header: cell}}`` of a rich table, as plain strings."""
    headers = [str(column.header) for column in table.columns]
    cells = [[str(cell) for cell in column.cells] for column in table.columns]
    return {line[0]: dict(zip(headers, line, strict=True)) for line in zip(*cells, strict=True)}


def table_titled(tables, words):
    (table,) = [t for t in tables if words in str(t.title)]
    return table


def pct(score):
    """``"mean ± std"`` in percent of a PublishedScore or a ``{"mean", "std"}`` cell."""
    if isinstance(score, dict):
        return f"{100 * score['mean']:.1f} ± {100 * score['std']:.1f}"
    mean, std = score.mean, score.std
    return f"{100 * mean:.1f} ± {100 * std:.1f}"


def test_table_i_puts_the_paper_beside_every_model(results):
    table = rows(table_titled(study_tables(results), "Table I"))
    assert set(PAPER_TABLE_I) | set(MODELS) | {MAJORITY_ROW} == set(table)
    for model in MODELS:
        for phase in ("CG", "SL"):
            ours = results["success"][phase][model]
            published = PAPER_TABLE_I[model][phase]
            assert table[model][f"{phase} ours"] == pct(ours)
            assert table[model][f"{phase} paper"] == pct(published)
            assert table[model][f"{phase} Δ"] == f"{100 * (ours['mean'] - published.mean):+.1f}"
    assert table["LSTM"]["SL paper"] == pct(PAPER_TABLE_I["LSTM"]["SL"])
    assert table["LSTM"]["SL ours"] == table["LSTM"]["SL Δ"] == "—"  # not run: no Δ


def test_score_tables_end_with_the_majority_class_beside_the_papers(fresh):
    fresh["success_rate"], fresh["stability_rate"] = 0.3, 0.9  # majority: failure, stable
    for words, ours, paper in (("Table I", "70.0", "50.9"), ("stability", "90.0", "66.3")):
        table = rows(table_titled(study_tables(fresh), words))
        majority = table[MAJORITY_ROW]
        for phase in ("CG", "SL"):
            assert majority[f"{phase} ours"] == ours
            assert majority[f"{phase} paper"] == paper
            assert majority[f"{phase} Δ"] == f"{float(ours) - float(paper):+.1f}"


def test_delta_of_a_known_case(fresh):
    published = PAPER_TABLE_I["SVM-RBF"]["SL"].mean
    fresh["success"]["SL"]["SVM-RBF"] = {"mean": published - 0.123, "std": 0.01, "folds": []}
    fresh["success"]["CG"]["SVM-linear"]["mean"] = PAPER_TABLE_I["SVM-linear"]["CG"].mean + 0.05
    table = rows(table_titled(study_tables(fresh), "Table I"))
    assert table["SVM-RBF"]["SL Δ"] == "-12.3"
    assert table["SVM-linear"]["CG Δ"] == "+5.0"


def test_stability_shows_the_papers_best_models_and_dashes_elsewhere(results):
    table = rows(table_titled(study_tables(results), "stability"))
    (cg_model, cg), (sl_model, sl) = PAPER_STABILITY_BEST["CG"], PAPER_STABILITY_BEST["SL"]
    assert table[cg_model]["CG paper"] == pct(cg) and table[cg_model]["SL paper"] == "—"
    assert table[sl_model]["SL paper"] == pct(sl)
    for model in MODELS:
        assert table[model]["CG paper"] == table[model]["CG Δ"] == "—"
        assert table[model]["CG ours"] != "—"


def test_rates_location_and_novel_objects_beside_the_paper(results):
    tables = study_tables(results)
    data = rows(table_titled(tables, "Data set"))
    rate = data["success rate [%]"]
    assert rate["paper"] == f"{100 * PAPER_DATASET['success_rate']:.1f}"
    assert rate["ours"] == f"{100 * results['success_rate']:.1f}"
    stab = data["stability rate of the successes [%]"]
    assert stab["paper"] == f"{100 * PAPER_DATASET['stability_rate']:.1f}"
    expected = 100 * (results["stability_rate"] - PAPER_DATASET["stability_rate"])
    assert stab["Δ"] == f"{expected:+.1f}"

    (location,) = rows(table_titled(tables, "Grasp location")).values()
    assert location["paper [%]"] == pct(PAPER_LOCATION)
    ours = results["location"]
    assert location["Δ"] == f"{100 * (ours['mean'] - PAPER_LOCATION.mean):+.1f}"
    assert location["splits"] == str(len(ours["splits"]))

    novel = rows(table_titled(tables, "Novel objects"))
    for target in ("success", "stability"):
        accuracy = novel[f"{target} accuracy"]
        assert accuracy["paper [%]"] == f"{100 * PAPER_NOVEL_OBJECTS[f'{target}_accuracy']:.1f}"
        assert accuracy["ours [%]"] == f"{100 * results['novel_objects'][target]['accuracy']:.1f}"
        assert novel[f"{target} rate of the test grasps"]["paper [%]"] == (
            f"{100 * PAPER_NOVEL_OBJECTS[f'{target}_rate']:.1f}"
        )


def test_ablation_table_compares_with_all_sensors_and_paper_numbers_when_given(results):
    findings_only = table_titled(study_tables(results), "Single sensor")
    assert "Δ" not in str(findings_only.caption)  # no Δ column to explain
    table = rows(findings_only)
    assert list(table) == [*SENSOR_GROUPS, "all"]
    cell = results["sensor_ablation"]["success"]["SL"]
    gap = 100 * (cell["pressure"]["mean"] - cell["all"]["mean"])
    assert table["pressure"]["SL vs all"] == f"{gap:+.1f}"
    assert table["magnetometer"]["paper, sec. VII-F (no numbers)"].startswith("no meaningful")
    assert "SL paper" not in table["pressure"]  # the paper prints no numbers for Figs. 7-8

    paper = paper_reference()
    paper["sensor_ablation"] = {"success": {"SL": {"pressure": {"mean": 0.5, "std": 0.1}}}}
    with_numbers = table_titled(study_tables(results, paper), "Single sensor")
    assert "Δ = ours − paper" in str(with_numbers.caption)
    table = rows(with_numbers)
    assert table["pressure"]["SL paper"] == "50.0 ± 10.0"
    assert table["pressure"]["SL Δ"] == f"{100 * (cell['pressure']['mean'] - 0.5):+.1f}"
    assert table["gyroscope"]["SL paper"] == "—"


def test_text_keeps_brackets_and_has_no_terminal_codes(results):
    text = render_tables(study_tables(results))
    assert "[percentage points]" in text and "[%]" in text
    assert "\x1b" not in text
    for model in (*PAPER_TABLE_I, *MODELS):
        assert model in text


def test_report_files(results, tmp_path):
    written = write_study_report(results, tmp_path / "report")
    names = [path.name for path in written]
    assert names == ["results.json", "tables.txt", *REPORT_FILES.values()]
    for path in written:
        assert path.parent == tmp_path / "report" and path.stat().st_size > 0
        if path.suffix == ".png":
            assert path.read_bytes()[:8] == PNG_MAGIC
    text = (tmp_path / "report" / "results.json").read_text(encoding="utf-8")
    assert json.loads(text, parse_constant=_reject) == results
    assert "Table I" in (tmp_path / "report" / "tables.txt").read_text(encoding="utf-8")
    assert sorted(p.name for p in (tmp_path / "report").iterdir()) == sorted(names)  # no temp


def test_absent_section_no_figure_and_stale_copy_removed(results, fresh, tmp_path):
    write_study_report(results, tmp_path)
    for section in ("location", "per_object", "learning_curves", "sensor_ablation"):
        del fresh[section]
    del fresh["novel_objects"]
    written = write_study_report(fresh, tmp_path)
    assert [p.name for p in written] == ["results.json", "tables.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["results.json", "tables.txt"]
    titles = " ".join(str(t.title) for t in study_tables(fresh))
    assert "Grasp location" not in titles and "Single sensor" not in titles


def test_only_success_target(fresh, tmp_path):
    del fresh["stability"]
    titles = [str(t.title) for t in study_tables(fresh)]
    assert any("Table I" in t for t in titles) and not any("stability" in t for t in titles)
    assert (tmp_path / "fig4_learning_curves.png") in write_study_report(fresh, tmp_path)


def test_missing_main_table_names_the_key(fresh):
    del fresh["success"], fresh["stability"]
    with pytest.raises(InvalidValueError, match=r"missing 'success' or 'stability'"):
        study_tables(fresh)


def test_missing_rate_names_the_key(fresh, tmp_path):
    del fresh["stability_rate"]
    with pytest.raises(InvalidValueError, match=r"missing stability_rate"):
        write_study_report(fresh, tmp_path / "never")
    assert not (tmp_path / "never").exists()


def test_malformed_cell_names_its_path(fresh):
    fresh["success"]["CG"]["SVM-RBF"] = {"folds": [1.0]}
    with pytest.raises(InvalidValueError, match=r"results\['success'\]\['CG'\]\['SVM-RBF'\]"):
        study_tables(fresh)


def test_nan_is_refused_before_writing(fresh, tmp_path):
    fresh["success"]["SL"]["SVM-RBF"]["std"] = float("nan")
    with pytest.raises(InvalidValueError, match="strict JSON"):
        write_study_report(fresh, tmp_path / "never")
    assert not (tmp_path / "never").exists()


def _reject(constant: str) -> None:
    raise AssertionError(f"non-strict JSON constant {constant}")
