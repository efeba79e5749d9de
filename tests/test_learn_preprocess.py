"""Per-time-step normalisation: statistics from the training grasps only."""

from __future__ import annotations

from typing import ClassVar

import numpy as np
import pytest

from graspkit.errors import InvalidValueError
from graspkit.learn import TimeStepNormalizer, evaluate
from graspkit.learn import protocol as protocol_module
from graspkit.learn.models import SvmClassifier
from learn_synthetic import make_synthetic


def test_statistics_per_time_step_and_channel():
    x = np.random.default_rng(0).normal(5.0, 2.0, (20, 7, 3))
    norm = TimeStepNormalizer.fit(x)
    np.testing.assert_allclose(norm.mean, x.mean(axis=0))
    np.testing.assert_allclose(norm.std, x.std(axis=0))
    z = norm.transform(x)
    np.testing.assert_allclose(z.mean(axis=0), 0.0, atol=1e-12)
    np.testing.assert_allclose(z.std(axis=0), 1.0)


def test_held_out_grasps_use_the_training_statistics():
    rng = np.random.default_rng(1)
    train, test = rng.normal(0.0, 1.0, (10, 4, 2)), rng.normal(3.0, 5.0, (6, 4, 2))
    norm = TimeStepNormalizer.fit(train)
    np.testing.assert_allclose(norm.transform(test), (test - train.mean(0)) / train.std(0))


def test_constant_cell_is_only_centred():
    x = np.ones((5, 3, 2))
    x[:, 1, 0] = [1.0, 2.0, 3.0, 4.0, 5.0]
    norm = TimeStepNormalizer.fit(x)
    assert norm.std[0, 0] == 1.0 and np.isfinite(norm.transform(x)).all()
    np.testing.assert_array_equal(norm.transform(x)[:, 0, 0], 0.0)


def test_shape_checks():
    norm = TimeStepNormalizer.fit(np.zeros((3, 4, 2)))
    with pytest.raises(InvalidValueError, match=r"shape \(n_grasps, 4, 2\)"):
        norm.transform(np.zeros((3, 5, 2)))
    with pytest.raises(InvalidValueError):
        TimeStepNormalizer.fit(np.zeros((0, 4, 2)))


class _Spy(SvmClassifier):
    """A linear SVM that keeps what the protocol hands it."""

    seen: ClassVar[list[tuple[np.ndarray, np.ndarray, np.ndarray]]] = []

    def fit(self, x_train, y_train, x_val, y_val):
        self._x = (x_train, x_val)
        super().fit(x_train, y_train, x_val, y_val)

    def predict(self, x):
        _Spy.seen.append((*self._x, x))
        return super().predict(x)


def test_protocol_normalises_with_training_folds_only(monkeypatch):
    ds = make_synthetic(40, seed=2)
    _Spy.seen = []
    monkeypatch.setattr(
        protocol_module, "make_model", lambda name, seed, training: _Spy("linear", seed)
    )
    scores = evaluate(ds, "success", "SL", "SVM-linear", seed=0)
    assert len(_Spy.seen) == 5
    for (x_train, x_val, x_test), fold in zip(_Spy.seen, scores.folds, strict=True):
        np.testing.assert_allclose(x_train.mean(axis=0), 0.0, atol=1e-12)
        np.testing.assert_allclose(x_train.std(axis=0), 1.0)
        raw = ds.sl[fold.train]
        expected = (ds.sl[fold.test] - raw.mean(axis=0)) / raw.std(axis=0)
        np.testing.assert_allclose(x_test, expected)
        np.testing.assert_allclose(x_val, (ds.sl[fold.val] - raw.mean(0)) / raw.std(0))
