"""The six classifiers: registry, learning on synthetic data, ST-HMP features, determinism."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from graspkit.errors import GraspkitError, InvalidValueError, UnknownNameError
from graspkit.learn import MODEL_NAMES, MODELS, TimeStepNormalizer, Training, make_model
from graspkit.learn.models import LabelCodes, SthmpConfig, SthmpFeatures
from learn_synthetic import make_synthetic

FAST = Training(max_epochs=60, patience=10, batch_size=16, learning_rate=3e-3)


@pytest.fixture(scope="module")
def split():
    """70 training, 20 validation, 30 test grasps of the small lift, normalised."""
    ds = make_synthetic(120, seed=0, signal=3.0)
    z = TimeStepNormalizer.fit(ds.sl[:70]).transform(ds.sl)
    y = ds.success
    return z[:70], y[:70], z[70:90], y[70:90], z[90:], y[90:]


def test_registry_names_are_the_papers():
    assert MODEL_NAMES == ("LSTM", "FFNN", "SVM-RBF", "SVM-linear", "SVM-poly", "ST-HMP")
    with pytest.raises(UnknownNameError, match=r"unknown model 'CNN'.*LSTM"):
        make_model("CNN")


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_every_model_beats_chance(split, name):
    x_train, y_train, x_val, y_val, x_test, y_test = split
    model = make_model(name, seed=0, training=FAST)
    assert model.name == name
    model.fit(x_train, y_train, x_val, y_val)
    predicted = model.predict(x_test)
    assert predicted.shape == y_test.shape and predicted.dtype == np.bool_
    assert np.mean(predicted == y_test) >= 0.75  # chance: 0.5 (P < 0.01 for 30 test grasps)


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_unfitted_model_refuses_to_predict(name):
    with pytest.raises(GraspkitError, match="not fitted"):
        make_model(name).predict(np.zeros((2, 8, 3)))


@pytest.mark.parametrize("name", ["LSTM", "FFNN", "ST-HMP"])
def test_same_seed_same_predictions(split, name):
    x_train, y_train, x_val, y_val, x_test, _ = split
    runs = []
    for _ in range(2):
        model = make_model(name, seed=4, training=Training(max_epochs=5, patience=5))
        model.fit(x_train, y_train, x_val, y_val)
        runs.append(model.predict(x_test))
    np.testing.assert_array_equal(runs[0], runs[1])


def test_networks_leave_torch_state_alone(split):
    x_train, y_train, x_val, y_val, _, _ = split
    torch.manual_seed(123)
    before = torch.get_rng_state()
    threads, deterministic = torch.get_num_threads(), torch.are_deterministic_algorithms_enabled()
    make_model("LSTM", seed=1, training=Training(max_epochs=2)).fit(x_train, y_train, x_val, y_val)
    assert torch.equal(torch.get_rng_state(), before)
    assert torch.get_num_threads() == threads
    assert torch.are_deterministic_algorithms_enabled() == deterministic


def test_early_stopping_keeps_the_best_epoch(split):
    x_train, y_train, x_val, y_val, _, _ = split
    model = make_model("FFNN", seed=0, training=Training(max_epochs=300, patience=3))
    model.fit(x_train, y_train, x_val, y_val)
    log = model.log  # type: ignore[attr-defined]
    assert log.epochs - log.best_epoch == 3 and log.epochs < 300
    module = model._module  # type: ignore[attr-defined]
    module.eval()
    with torch.no_grad():
        logits = module(torch.from_numpy(x_val.reshape(len(x_val), -1).astype(np.float32)))
        loss = torch.nn.functional.cross_entropy(logits, torch.from_numpy(y_val.astype(np.int64)))
    assert float(loss) == pytest.approx(log.best_val_loss, rel=1e-5)


def test_networks_need_validation_grasps(split):
    x_train, y_train, _, _, _, _ = split
    with pytest.raises(GraspkitError, match="needs validation grasps"):
        make_model("LSTM").fit(x_train, y_train, x_train[:0], y_train[:0])


def test_multiclass_labels_come_back(split):
    x_train, _, x_val, _, x_test, _ = split
    labels = np.arange(len(x_train)) % 3 + 10
    for name in ("FFNN", "SVM-linear", "ST-HMP"):
        model = make_model(name, training=Training(max_epochs=2))
        model.fit(x_train, labels, x_val, np.arange(len(x_val)) % 3 + 10)
        assert set(model.predict(x_test).tolist()) <= {10, 11, 12}


def test_sthmp_has_750_features_with_absolute_pooling():
    ds = make_synthetic(8, t_sl=45)
    features = SthmpFeatures(SthmpConfig(split_sign=False), seed=0).fit(ds.sl)
    pooled = features.transform(ds.sl)
    assert pooled.shape == (8, 750)  # 50 atoms x (1 + 2 + 4 + 8) segments, seed 004
    assert (pooled >= 0).all()
    # coarse level first: the whole-sequence maximum bounds every finer segment's
    np.testing.assert_array_equal(pooled[:, :50], pooled[:, 50:150].reshape(8, 2, 50).max(1))
    assert SthmpConfig().n_features == 1500  # the default pools signs apart
    assert SthmpFeatures(seed=0).fit(ds.sl).transform(ds.sl).shape == (8, 1500)


def test_sthmp_needs_eight_time_steps():
    with pytest.raises(InvalidValueError, match=">= 8 time steps"):
        SthmpFeatures().fit(np.zeros((4, 7, 3)))


def test_label_codes():
    codes = LabelCodes.fit([True, False, True])
    assert codes.encode([False, True]).tolist() == [0, 1]
    with pytest.raises(InvalidValueError, match="training classes"):
        LabelCodes.fit([1, 2]).encode([3])
    with pytest.raises(InvalidValueError, match="at least two classes"):
        LabelCodes.fit([True, True])


@pytest.mark.parametrize("field", ["max_epochs", "patience", "batch_size", "threads"])
def test_training_budget_is_checked(field):
    with pytest.raises(InvalidValueError, match=field):
        Training(**{field: 0})


def test_registry_entries_are_factories():
    assert len(MODELS) == 6
    for name, factory in MODELS.items():
        assert factory(0, Training()).name == name
