"""ANFIS: seed 003's controller (eq. 2), subtractive clustering, hybrid learning, JSON files."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import graspkit.control.anfis as anfis
from graspkit.control.anfis import (
    FORMAT,
    AnfisModel,
    AnfisRule,
    ModelFileError,
    fit_anfis,
    from_dict,
    gaussian,
    gaussian_array,
    gaussian_log_partials,
    gaussian_partials,
    load_model,
    save_model,
    seed003_model,
    subtractive_clustering,
    to_dict,
)
from graspkit.errors import GraspkitError, InvalidValueError

# seed 003, sec. 2.4, typed again: ((sigma_F, c_F), (sigma_dwt, c_dwt), (a_F, a_dwt, b))
PAPER_RULES = (
    ((0.308, 2.275), (0.1687, 0.2599), (1.218, 17.32, 1.078)),
    ((0.3097, 2.705), (0.1733, 0.3882), (1.932, 1.705, -6.457)),
    ((0.3097, 0.8942), (0.1814, 0.3441), (-0.1319, 0.2646, 0.745)),
    ((0.3118, 2.151), (0.1604, 0.2769), (-7.352, -11.75, 12.42)),
)


def paper_eq2(f: float, dwt: float) -> float:
    """Seed 003, eq. 2 written out: sum |F_i dwt_i| delta_d_i / sum |F_i dwt_i|."""
    num = den = 0.0
    for (sf, cf), (sd, cd), (af, ad, b) in PAPER_RULES:
        w = abs(
            math.exp(-((f - cf) ** 2) / (2 * sf**2)) * math.exp(-((dwt - cd) ** 2) / (2 * sd**2))
        )
        num += w * (af * f + ad * dwt + b)
        den += w
    return num / den


def two_rule_truth() -> AnfisModel:
    return AnfisModel(
        ("a", "b"),
        (
            AnfisRule((0.2, 0.25), (0.25, 0.3), (2.0, -1.0), 0.5),
            AnfisRule((0.25, 0.2), (0.75, 0.7), (-1.0, 3.0), 1.0),
        ),
    )


def test_all_matches_the_public_names():
    assert sorted(anfis.__all__) == sorted(set(anfis.__all__))
    for name in anfis.__all__:
        assert hasattr(anfis, name), name


def test_seed003_preset_is_eq2_on_a_grid():
    """predict and predict_batch equal eq. 2 of seed 003 for F in [0, 4] N, dwt in [-1, 1]."""
    model = seed003_model()
    assert model.input_names == ("F", "dwt") and model.n_rules == 4
    grid_f, grid_d = np.meshgrid(np.linspace(0.0, 4.0, 41), np.linspace(-1.0, 1.0, 41))
    pts = np.column_stack([grid_f.ravel(), grid_d.ravel()])
    expected = np.array([paper_eq2(f, d) for f, d in pts])
    batch = model.predict_batch(pts)
    scalar = np.array([model.predict(float(f), float(d)) for f, d in pts])
    np.testing.assert_allclose(scalar, expected, rtol=0, atol=1e-9)
    np.testing.assert_allclose(batch, expected, rtol=0, atol=1e-9)


def test_far_from_every_rule_the_output_is_the_nearest_rule():
    """All firing strengths underflow: eq. 2 rescaled, tending to the nearest rule's consequent."""
    model = seed003_model()
    f, dwt = 100.0, 50.0
    assert max(model.firing_strengths(f, dwt)) == 0.0
    nearest = model.rules[2]  # the widest dwt sigma: smallest normalised distance
    assert model.predict(f, dwt) == pytest.approx(nearest.output(f, dwt), abs=1e-12)
    assert model.predict_batch([[f, dwt]])[0] == pytest.approx(nearest.output(f, dwt), abs=1e-12)
    # Just outside the grid, the rescaled and the direct evaluation agree.
    assert model.predict(0.0, -3.0) == pytest.approx(model.predict_batch([[0.0, -3.0]])[0])


@pytest.mark.parametrize("k", [1, 3])
def test_other_input_counts_agree_between_predict_and_predict_batch(k: int):
    rng = np.random.default_rng(k)
    model = AnfisModel.from_arrays(
        [f"x{j}" for j in range(k)],
        sigma=rng.uniform(0.2, 1.0, (5, k)),
        c=rng.uniform(-1.0, 1.0, (5, k)),
        coefficients=rng.normal(size=(5, k)),
        constant=rng.normal(size=5),
    )
    pts = rng.uniform(-2.0, 2.0, (30, k))
    scalar = [model.predict(*map(float, p)) for p in pts]
    np.testing.assert_allclose(model.predict_batch(pts), scalar, rtol=1e-12, atol=1e-12)
    w = np.array(model.firing_strengths(*map(float, pts[0])))
    y = np.array([r.output(*map(float, pts[0])) for r in model.rules])
    assert scalar[0] == pytest.approx(float(w @ y / w.sum()), rel=1e-12)


def test_subtractive_clustering_finds_three_blobs():
    rng = np.random.default_rng(3)
    centres = np.array([[0.0, 0.0], [5.0, 5.0], [10.0, 0.0]])
    data = np.concatenate([c + 0.4 * rng.standard_normal((100, 2)) for c in centres])
    result = subtractive_clustering(data, radius=0.5)
    assert result.n_clusters == 3
    found = result.centres[np.argsort(result.centres[:, 0])]
    np.testing.assert_allclose(found, centres, atol=0.3)
    span = data.max(axis=0) - data.min(axis=0)
    np.testing.assert_allclose(result.sigmas, 0.5 * span / math.sqrt(8))
    assert result.potentials[0] == 1.0
    again = subtractive_clustering(data, radius=0.5)
    np.testing.assert_array_equal(again.centres, result.centres)


@pytest.mark.parametrize(
    ("data", "field"),
    [
        ([[1.0, 2.0]], "data"),
        ([[1.0, 2.0], [1.0, 3.0], [1.0, 4.0]], "data[:, 0]"),
        ([[1.0, 2.0], [math.nan, 3.0]], "data"),
        ([1.0, 2.0, 3.0], "data"),
    ],
)
def test_subtractive_clustering_rejects_degenerate_data(data, field):
    with pytest.raises(InvalidValueError) as err:
        subtractive_clustering(data)
    assert err.value.field == field


def test_hybrid_learning_fits_a_two_rule_tsk_system():
    rng = np.random.default_rng(7)
    truth = two_rule_truth()
    x = rng.uniform(0.0, 1.0, (300, 2))
    y = truth.predict_batch(x)
    x_val = rng.uniform(0.0, 1.0, (100, 2))
    y_val = truth.predict_batch(x_val)
    model, history = fit_anfis(x, y, ("a", "b"), epochs=200, x_val=x_val, y_val=y_val)
    assert history.epochs == 200 and len(history.val_rmse) == 200
    assert history.n_rules == model.n_rules >= 2
    train = np.array(history.train_rmse)
    assert train[-1] < 0.3 * train[0]  # the gradient passes pay off
    assert train[-20:].mean() < train[20:40].mean() < train[:20].mean()  # no overall increase
    assert history.val_rmse[history.best_epoch] == min(history.val_rmse)
    rmse = float(np.sqrt(np.mean((model.predict_batch(x_val) - y_val) ** 2)))
    assert rmse == pytest.approx(history.val_rmse[history.best_epoch], rel=1e-6)
    assert rmse < 0.04 * float(np.std(y))
    assert all(s > 0 for r in model.rules for s in r.sigma)


def test_error_goal_stops_early_and_keeps_the_best_training_epoch():
    rng = np.random.default_rng(8)
    x = rng.uniform(0.0, 1.0, (200, 2))
    y = two_rule_truth().predict_batch(x)
    _, history = fit_anfis(x, y, ("a", "b"), epochs=50, error_goal=1.0)
    assert history.epochs == 1 and history.best_epoch == 0 and history.val_rmse == ()


def test_json_round_trip_is_exact(tmp_path: Path):
    rng = np.random.default_rng(11)
    x = rng.uniform(0.0, 1.0, (150, 2))
    fitted, _ = fit_anfis(x, two_rule_truth().predict_batch(x), ("a", "b"), epochs=5)
    for model in (seed003_model(), fitted):
        path = save_model(model, tmp_path / "sub" / "model.json")
        back = load_model(path)
        assert back == model
        pts = rng.uniform(-1.0, 4.0, (50, 2))
        np.testing.assert_array_equal(back.predict_batch(pts), model.predict_batch(pts))
        assert back.predict(1.5, 0.2) == model.predict(1.5, 0.2)
        assert from_dict(json.loads(json.dumps(to_dict(model)))) == model
    assert [p.name for p in (tmp_path / "sub").iterdir()] == ["model.json"]  # no temp files
    assert json.loads((tmp_path / "sub" / "model.json").read_text())["format"] == FORMAT


@pytest.mark.parametrize(
    ("rule", "field"),
    [
        (((-0.3, 0.2), (1.0, 0.3), (1.0, 1.0), 0.0), "rule.sigma[0]"),
        (((0.3, 0.0), (1.0, 0.3), (1.0, 1.0), 0.0), "rule.sigma[1]"),
        (((0.3, 0.2), (1.0, math.nan), (1.0, 1.0), 0.0), "rule.c[1]"),
        (((0.3, 0.2), (1.0,), (1.0, 1.0), 0.0), "rule.c"),
        (((0.3, 0.2), (1.0, 0.3), (1.0, 1.0), math.inf), "rule.constant"),
    ],
)
def test_invalid_rules_name_the_field(rule, field):
    with pytest.raises(InvalidValueError) as err:
        AnfisRule(*rule)
    assert err.value.field == field
    assert field in str(err.value)


def test_invalid_models_and_inputs_name_the_field():
    rule = AnfisRule((0.3, 0.2), (1.0, 0.3), (1.0, 1.0), 0.0)
    with pytest.raises(InvalidValueError, match=r"rules\[0\]\.sigma"):
        AnfisModel(("F",), (rule,))
    with pytest.raises(InvalidValueError, match="input_names"):
        AnfisModel(("F", "F"), (rule,))
    with pytest.raises(InvalidValueError, match=r"rules\[1\]\.sigma\[0\]"):
        AnfisModel.from_arrays(("F",), [[1.0], [-1.0]], [[0.0], [1.0]], [[1.0], [1.0]], [0, 0])
    model = seed003_model()
    with pytest.raises(InvalidValueError, match="inputs"):
        model.predict(1.0)
    with pytest.raises(InvalidValueError, match="inputs"):
        model.predict(math.nan, 0.2)
    with pytest.raises(InvalidValueError, match="x"):
        model.predict_batch(np.zeros((3, 3)))
    with pytest.raises(InvalidValueError, match="x"):
        model.predict_batch([[math.nan, 0.0]])


def test_invalid_training_data_name_the_field():
    rng = np.random.default_rng(5)
    x = rng.uniform(size=(20, 2))
    y = x.sum(axis=1)
    with pytest.raises(InvalidValueError) as err:
        fit_anfis(x, y[:-1], ("a", "b"))
    assert err.value.field == "y"
    bad = x.copy()
    bad[3, 1] = math.nan
    with pytest.raises(InvalidValueError) as err:
        fit_anfis(bad, y, ("a", "b"))
    assert err.value.field == "x"
    with pytest.raises(InvalidValueError) as err:
        fit_anfis(x, y, ("a", "b"), x_val=x)
    assert err.value.field == "y_val"
    with pytest.raises(InvalidValueError) as err:
        fit_anfis(x, y, ("a", "b", "c"))
    assert err.value.field == "x"
    with pytest.raises(InvalidValueError) as err:
        fit_anfis(x, y, ("a", "a"))
    assert err.value.field == "input_names"


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("{not json", "invalid JSON at line 1"),
        ('{"format": "graspkit-anfis/1", "input_names": ["F"]', "invalid JSON"),
        ('{"format": "other/1"}', "at format"),
        ("[1, 2]", "expected a JSON object"),
        ('{"format": "graspkit-anfis/1", "input_names": ["F"], "output_name": "y"}', "rules"),
        ("SIGMA", r"rules\[0\]\.sigma\[0\]"),
        ("NAN", "non-finite number NaN"),
        ("EXTRA", r"unknown key\(s\) colour"),
    ],
)
def test_malformed_model_files_raise_model_file_error(tmp_path: Path, text: str, match: str):
    good = to_dict(AnfisModel(("F",), (AnfisRule((0.3,), (1.0,), (2.0,), 0.5),)))
    if text == "SIGMA":
        good["rules"][0]["sigma"] = [-0.3]
        text = json.dumps(good)
    elif text == "NAN":
        text = json.dumps(good).replace("0.5", "NaN")
    elif text == "EXTRA":
        good["rules"][0]["colour"] = "red"
        text = json.dumps(good)
    path = tmp_path / "bad.json"
    path.write_text(text)
    with pytest.raises(ModelFileError, match=match) as err:
        load_model(path)
    assert isinstance(err.value, GraspkitError)
    assert str(path) in str(err.value)


def test_missing_model_file_raises_model_file_error(tmp_path: Path):
    with pytest.raises(ModelFileError, match="cannot read"):
        load_model(tmp_path / "absent.json")


def test_membership_value_and_gradients_match_finite_differences():
    rng = np.random.default_rng(2)
    x = rng.uniform(-2.0, 2.0, 50)
    sigma = rng.uniform(0.2, 1.5, 50)
    c = rng.uniform(-1.0, 1.0, 50)
    g = gaussian_array(x, sigma, c)
    assert gaussian(0.3, 0.5, 0.1) == pytest.approx(math.exp(-(0.2**2) / (2 * 0.25)), rel=1e-15)
    np.testing.assert_allclose(g, [gaussian(*p) for p in zip(x, sigma, c, strict=True)])
    h = 1e-6
    dc, ds = gaussian_partials(x, sigma, c)
    fd_c = (gaussian_array(x, sigma, c + h) - gaussian_array(x, sigma, c - h)) / (2 * h)
    fd_s = (gaussian_array(x, sigma + h, c) - gaussian_array(x, sigma - h, c)) / (2 * h)
    np.testing.assert_allclose(dc, fd_c, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(ds, fd_s, rtol=1e-6, atol=1e-9)
    lc, ls = gaussian_log_partials(x, sigma, c)
    np.testing.assert_allclose(lc * g, dc, rtol=1e-12)
    np.testing.assert_allclose(ls * g, ds, rtol=1e-12)
