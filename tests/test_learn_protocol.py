"""The 5-fold protocol and the studies built on it (seed 004, secs. VI-VII)."""

from __future__ import annotations

import numpy as np
import pytest

from graspkit.errors import InvalidValueError, UnknownNameError
from graspkit.learn import (
    SENSOR_GROUPS,
    Training,
    cross_validation_splits,
    evaluate,
    group_channels,
    learning_curve,
    location_study,
    novel_objects,
    sensor_ablation,
    task_data,
)
from learn_synthetic import make_synthetic

FAST = Training(max_epochs=20, patience=5, batch_size=16, learning_rate=3e-3)


@pytest.fixture(scope="module")
def ds():
    return make_synthetic(60, seed=5, signal=3.0)


def test_splits_are_disjoint_and_cover_every_grasp():
    y = np.array([True] * 23 + [False] * 31)
    splits = cross_validation_splits(y, 5, seed=1)
    assert len(splits) == 5
    tests = np.concatenate([s.test for s in splits])
    vals = np.concatenate([s.val for s in splits])
    assert sorted(np.concatenate([tests, vals]).tolist()) == list(range(54))
    for s in splits:
        assert not set(s.train) & set(s.val) and not set(s.train) & set(s.test)
        assert not set(s.val) & set(s.test)
        assert len(s.train) + len(s.val) + len(s.test) == 54
        assert abs(len(s.val) - len(s.test)) <= 2
        for label in (True, False):  # stratified: each class spread evenly over the folds
            held = np.concatenate([s.val, s.test])
            assert abs(np.sum(y[held] == label) - np.sum(y == label) / 5) <= 1


def test_splits_depend_on_the_seed_only():
    y = np.arange(40) % 2 == 0
    a, b = cross_validation_splits(y, 5, 3), cross_validation_splits(y, 5, 3)
    assert all(np.array_equal(x.test, z.test) for x, z in zip(a, b, strict=True))
    c = cross_validation_splits(y, 5, 4)
    assert not all(np.array_equal(x.test, z.test) for x, z in zip(a, c, strict=True))
    with pytest.raises(InvalidValueError, match="2 per fold"):
        cross_validation_splits(y[:9], 5)


def test_evaluate_reports_five_test_scores(ds):
    scores = evaluate(ds, "success", "SL", "SVM-linear", seed=0)
    assert len(scores.folds) == 5 and len(scores.scores) == 5
    assert all(0.0 <= s <= 1.0 for s in scores.scores)
    assert scores.mean > 0.8 and scores.std == pytest.approx(np.std(scores.scores))
    for fold in scores.folds:
        assert not set(fold.train) & (set(fold.val) | set(fold.test))
        assert not set(fold.val) & set(fold.test)
        np.testing.assert_array_equal(fold.y_true, ds.success[fold.test])
    tested = np.concatenate([f.test for f in scores.folds])
    assert len(set(tested)) == len(tested)  # every grasp is tested at most once


def test_stability_uses_successful_grasps_only(ds):
    scores = evaluate(ds, "stability", "CG", "SVM-RBF", seed=0)
    for fold in scores.folds:
        for part in (fold.train, fold.val, fold.test):
            assert ds.success[part].all()
    x, y, rows = task_data(ds, "stability", "CG")
    assert x.shape[0] == y.size == rows.size == ds.success.sum()


def test_same_seed_same_scores(ds):
    a = evaluate(ds, "success", "SL", "FFNN", seed=7, training=FAST)
    b = evaluate(ds, "success", "SL", "FFNN", seed=7, training=FAST)
    assert a.scores == b.scores
    for fa, fb in zip(a.folds, b.folds, strict=True):
        np.testing.assert_array_equal(fa.y_pred, fb.y_pred)


def test_channels_restrict_the_input(ds):
    scores = evaluate(ds, "success", "SL", "SVM-linear", 0, "pressure")
    assert scores.channels == group_channels(ds.channels, "pressure")


def test_unknown_names(ds):
    with pytest.raises(UnknownNameError, match="target 'grip'"):
        evaluate(ds, "grip", "SL", "SVM-linear")
    with pytest.raises(UnknownNameError, match="phase 'XX'"):
        evaluate(ds, "success", "XX", "SVM-linear")
    with pytest.raises(UnknownNameError, match="model 'SVM'"):
        evaluate(ds, "success", "SL", "SVM")


def test_learning_curve_grows_the_training_set(ds):
    curve = learning_curve(ds, "success", "SL", "SVM-linear", 0, fractions=(0.25, 0.5, 1.0))
    assert curve.n_train[0] < curve.n_train[1] < curve.n_train[2]
    full = evaluate(ds, "success", "SL", "SVM-linear", 0)
    assert curve.points[-1].scores == full.scores
    for small, big in zip(curve.points[0].folds, curve.points[-1].folds, strict=True):
        assert set(small.train) < set(big.train)  # nested
        np.testing.assert_array_equal(small.test, big.test)  # same test halves
    assert set(curve.to_json()) == {"fractions", "n_train", "mean", "std"}
    with pytest.raises(InvalidValueError, match="fractions"):
        learning_curve(ds, "success", "SL", "SVM-linear", 0, fractions=(0.5, 0.2))


def test_sensor_ablation_trains_one_group_at_a_time(ds):
    groups = sensor_ablation(ds, "success", "SL", "SVM-linear", 0)
    assert list(groups) == list(SENSOR_GROUPS)
    for group, scores in groups.items():
        assert scores.channels == group_channels(ds.channels, group)
    assert groups["accelerometer"].mean > groups["magnetometer"].mean  # the signal is in acc


def test_location_study_confusion_matrix():
    located = make_synthetic(100, seed=1, n_locations=5, signal=3.0)
    result = location_study(located, seed=0)
    assert result.confusion.shape == (5, 5) and result.classes == (0, 1, 2, 3, 4)
    # 20 grasps per class, 4 (20 %) tested in each of the 10 splits
    np.testing.assert_array_equal(result.confusion.sum(axis=1), [40] * 5)
    assert len(result.accuracies) == 10 and result.mean > 0.5  # chance: 0.2
    assert result.mean == pytest.approx(np.trace(result.confusion) / 200)
    np.testing.assert_allclose(result.confusion_fraction.sum(axis=1), 1.0)
    with pytest.raises(InvalidValueError, match="location"):
        location_study(make_synthetic(20), seed=0)


def test_location_study_with_a_network():
    located = make_synthetic(50, seed=1, n_locations=5, signal=3.0)
    result = location_study(located, seed=0, model_name="FFNN", n_splits=2, training=FAST)
    np.testing.assert_array_equal(result.confusion.sum(axis=1), [4] * 5)


def test_novel_objects_are_never_trained_on(ds):
    result = novel_objects(ds, ["grape", "peg"], "success", "SL", "SVM-linear", 0)
    assert set(result.objects.tolist()) == {"grape", "peg"}
    assert set(ds.objects[result.test].tolist()) == {"grape", "peg"}
    assert result.n_train == ds.n_grasps - result.test.size  # an SVM needs no validation
    assert result.accuracy > 0.8 and set(result.to_json()["per_object"]) == {"grape", "peg"}
    net = novel_objects(ds, ["grape", "peg"], "success", "SL", "FFNN", 0, training=FAST)
    assert net.n_train < ds.n_grasps - net.test.size  # validation grasps carved out
    with pytest.raises(UnknownNameError, match="object 'mug'"):
        novel_objects(ds, ["mug"])


def test_per_object_accuracy(ds):
    scores = evaluate(ds, "success", "SL", "SVM-linear", 0)
    table = scores.per_object(ds.objects)
    assert set(table) == set(ds.objects.tolist())
    assert sum(int(row["n"]) for row in table.values()) == sum(f.test.size for f in scores.folds)
