"""Jang's hybrid learning of an ANFIS model, as seed 003, sec. 2.4 trains its controller.

J.-S. R. Jang, "ANFIS: adaptive-network-based fuzzy inference system", IEEE Trans. SMC 23(3),
1993. The structure comes from subtractive clustering of the joint input-output data (one rule
per centre; the output coordinate of each centre is dropped for the premises, as MATLAB
``genfis2`` does). Each epoch then has a forward pass, a linear least-squares fit of all
consequent parameters for fixed premises, and a backward pass, one gradient-descent step on the
premise centres and sigmas for fixed consequents; seed 003: "a hybrid algorithm consisting of a
gradient descent algorithm and least square algorithm".

Training works in inputs scaled to [0, 1] by their range on the training data. Firing strengths
are unchanged by that affine change of variables, so the model is the same; only the metric of
the gradient step changes, which makes one step size fit inputs of very different units (N and
detail coefficients). The result is converted back to the original units.

Step size (Jang 1993, sec. V): the premise update is ``-kappa * grad / ||grad||``, a step of
length ``kappa`` in the scaled parameter space, starting at ``step_size``. ``kappa`` grows by
10 % after 4 consecutive decreases of the training error and shrinks by 10 % after two
consecutive increase-decrease pairs (up, down, up, down); both counts restart after a change.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from graspkit.control.anfis.clustering import subtractive_clustering
from graspkit.control.anfis.membership import gaussian_log_partials
from graspkit.control.anfis.model import AnfisModel, AnfisRule
from graspkit.errors import InvalidValueError

__all__ = ["TrainingHistory", "fit_anfis"]

FloatArray = npt.NDArray[np.float64]

_STEP_UP = 1.1  # Jang 1993: +10 % after 4 consecutive error reductions
_STEP_DOWN = 0.9  # Jang 1993: -10 % after 2 consecutive (increase, reduction) pairs


@dataclass(frozen=True)
class TrainingHistory:
    """What :func:`fit_anfis` did, one entry per epoch.

    Attributes:
        train_rmse: Training RMSE in output units after each epoch's least-squares pass
            (entry 0: the clustered structure with least-squares consequents).
        val_rmse: Validation RMSE in output units per epoch; empty without validation data.
        step_size: Premise step length ``kappa`` (scaled units) used after each epoch.
        best_epoch: Epoch of the returned model: lowest validation RMSE if validation data
            were given, else lowest training RMSE.
        n_rules: Number of rules of the model.
    """

    train_rmse: tuple[float, ...]
    val_rmse: tuple[float, ...]
    step_size: tuple[float, ...]
    best_epoch: int
    n_rules: int

    @property
    def epochs(self) -> int:
        """Number of epochs run (fewer than asked when ``error_goal`` was reached)."""
        return len(self.train_rmse)


def fit_anfis(
    x: npt.ArrayLike,
    y: npt.ArrayLike,
    input_names: Sequence[str],
    *,
    output_name: str = "y",
    radius: float = 0.5,
    epochs: int = 100,
    step_size: float = 0.01,
    x_val: npt.ArrayLike | None = None,
    y_val: npt.ArrayLike | None = None,
    error_goal: float = 0.0,
    min_sigma: float = 1e-3,
    squash: float = 1.25,
    accept_ratio: float = 0.5,
    reject_ratio: float = 0.15,
    initial: AnfisModel | None = None,
) -> tuple[AnfisModel, TrainingHistory]:
    """Fit a first-order Takagi–Sugeno model by Jang's hybrid learning (deterministic).

    Args:
        x: ``(N, K)`` training inputs, columns in the order (and units) of ``input_names``.
        y: ``(N,)`` training targets, in output units.
        input_names: ``K`` input names, e.g. ``("F", "dwt")``.
        output_name: Name of the output.
        radius: Subtractive-clustering radius ``r_a``, a fraction of each column's range.
        epochs: Number of epochs (least-squares pass + gradient step), >= 1.
        step_size: Initial premise step length in range-scaled units, > 0.
        x_val: Optional ``(M, K)`` validation inputs; requires ``y_val``.
        y_val: Optional ``(M,)`` validation targets, in output units.
        error_goal: Stop once the training RMSE is at or below this, in output units.
        min_sigma: Floor on every premise sigma as a fraction of the input's range, > 0.
        squash: Clustering ``r_b / r_a``.
        accept_ratio: Clustering accept ratio.
        reject_ratio: Clustering reject ratio.
        initial: Start from this model's premises instead of clustering (fine-tuning).

    Returns:
        The best model (see :attr:`TrainingHistory.best_epoch`) and the history.

    Raises:
        InvalidValueError: Bad shapes, non-finite data, fewer than 2 points, a parameter out of
            range, or clustering failure (e.g. a constant input column).
    """
    names = tuple(input_names)
    # Check the names now, not after training: a one-rule placeholder model validates them.
    ones = (1.0,) * max(len(names), 1)
    AnfisModel(names, (AnfisRule(ones, ones, ones, 0.0),), output_name)
    xs, ys = _check_data("x", "y", x, y, len(names))
    if xs.shape[0] < 2:
        raise InvalidValueError("x", xs.shape, "at least 2 training points")
    if (x_val is None) != (y_val is None):
        missing, given = ("y_val", "x_val") if y_val is None else ("x_val", "y_val")
        raise InvalidValueError(missing, None, f"an array, given together with {given}")
    val = None if x_val is None else _check_data("x_val", "y_val", x_val, y_val, len(names))
    if isinstance(epochs, bool) or not isinstance(epochs, int) or epochs < 1:
        raise InvalidValueError("epochs", epochs, "an integer >= 1")
    for field, value in (("step_size", step_size), ("min_sigma", min_sigma)):
        if not 0.0 < value < math.inf:
            raise InvalidValueError(field, value, "a finite number > 0")
    if not 0.0 <= error_goal < math.inf:
        raise InvalidValueError("error_goal", error_goal, "a finite number >= 0")

    lo = xs.min(axis=0)
    span = xs.max(axis=0) - lo
    span = np.where(span > 0, span, 1.0)
    u = (xs - lo) / span
    if initial is None:
        joint = np.column_stack([xs, ys]) if np.ptp(ys) > 0 else xs
        clusters = subtractive_clustering(joint, radius, squash, accept_ratio, reject_ratio)
        c = (clusters.centres[:, : len(names)] - lo) / span
        s = np.tile(clusters.sigmas[: len(names)] / span, (clusters.n_clusters, 1))
    else:
        if initial.input_names != names:
            raise InvalidValueError("initial.input_names", initial.input_names, f"{names}")
        arrays = initial.as_arrays()
        c = (arrays.c - lo) / span
        s = arrays.sigma / span
    s = np.maximum(s, min_sigma)
    u_val = None if val is None else (val[0] - lo) / span

    kappa = step_size
    train: list[float] = []
    valid: list[float] = []
    steps: list[float] = []
    best_score = math.inf
    best = (0, c, s, np.zeros_like(c), np.zeros(c.shape[0]))
    downs = 0
    signs: list[int] = []
    for epoch in range(epochs):
        wn = _normalised_strengths(u, s, c)
        a, b = _least_squares(u, ys, wn)
        y_rules = u @ a.T + b
        out = np.sum(wn * y_rules, axis=1)
        err = out - ys
        rmse = float(np.sqrt(np.mean(err * err)))
        train.append(rmse)
        score = rmse
        if u_val is not None and val is not None:
            score = _rmse(u_val, val[1], s, c, a, b)
            valid.append(score)
        if epoch == 0 or score < best_score:
            best_score = score
            best = (epoch, c.copy(), s.copy(), a, b)
        if rmse <= error_goal or epoch == epochs - 1:
            steps.append(kappa)
            break
        if len(train) >= 2:  # Jang's step-size heuristics on the training error
            up = train[-1] > train[-2]
            downs = 0 if up else downs + 1
            signs.append(1 if up else -1)
            if downs >= 4:
                kappa *= _STEP_UP
                downs = 0
                signs.clear()
            elif signs[-4:] == [1, -1, 1, -1]:
                kappa *= _STEP_DOWN
                downs = 0
                signs.clear()
        steps.append(kappa)
        # Backward pass: d MSE / d ln w_r per sample, then chain through ln g (seed 003, eq. 2
        # normalises by |w|; Gaussian strengths are positive, so |w| = w).
        common = (2.0 / u.shape[0]) * err[:, None] * wn * (y_rules - out[:, None])
        dlog_c, dlog_s = gaussian_log_partials(u[:, None, :], s[None, :, :], c[None, :, :])
        grad_c = np.einsum("nr,nrk->rk", common, dlog_c)
        grad_s = np.einsum("nr,nrk->rk", common, dlog_s)
        norm = math.sqrt(float(np.sum(grad_c * grad_c) + np.sum(grad_s * grad_s)))
        if not 0 < norm < math.inf:  # at a stationary point, or the step would be garbage
            break
        c = c - kappa * grad_c / norm
        s = np.maximum(s - kappa * grad_s / norm, min_sigma)

    best_epoch, c, s, a, b = best
    model = AnfisModel.from_arrays(
        names,
        sigma=s * span,
        c=lo + c * span,
        coefficients=a / span,
        constant=b - (a / span) @ lo,
        output_name=output_name,
    )
    history = TrainingHistory(tuple(train), tuple(valid), tuple(steps), best_epoch, model.n_rules)
    return model, history


def _check_data(
    x_name: str, y_name: str, x: npt.ArrayLike, y: npt.ArrayLike | None, k: int
) -> tuple[FloatArray, FloatArray]:
    xs = np.asarray(x, dtype=np.float64)
    ys = np.asarray(y, dtype=np.float64)
    if xs.ndim != 2 or xs.shape[1] != k:
        raise InvalidValueError(x_name, xs.shape, f"shape (N, {k}), one column per input")
    if ys.shape != (xs.shape[0],):
        raise InvalidValueError(y_name, ys.shape, f"shape ({xs.shape[0]},), one per row of x")
    if not np.all(np.isfinite(xs)):
        raise InvalidValueError(x_name, "non-finite values", "finite numbers")
    if not np.all(np.isfinite(ys)):
        raise InvalidValueError(y_name, "non-finite values", "finite numbers")
    return xs, ys


def _normalised_strengths(u: FloatArray, s: FloatArray, c: FloatArray) -> FloatArray:
    """``|w_r| / sum |w|`` (seed 003, eq. 2), rescaled by the nearest rule to avoid 0/0."""
    z = (u[:, None, :] - c[None, :, :]) / s[None, :, :]
    dist = 0.5 * np.sum(z * z, axis=2)
    w = np.exp(dist.min(axis=1, keepdims=True) - dist)
    wn: FloatArray = w / np.sum(w, axis=1, keepdims=True)
    return wn


def _least_squares(u: FloatArray, y: FloatArray, wn: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Forward pass: all consequents ``(a_r, b_r)`` at once by linear least squares."""
    n, k = u.shape
    ext = np.column_stack([u, np.ones(n)])  # (N, K + 1)
    design = (wn[:, :, None] * ext[:, None, :]).reshape(n, -1)  # (N, R (K + 1))
    solution = np.linalg.lstsq(design, y, rcond=None)[0]
    theta = np.asarray(solution, dtype=np.float64).reshape(wn.shape[1], k + 1)
    return theta[:, :k].copy(), theta[:, k].copy()


def _rmse(
    u: FloatArray, y: FloatArray, s: FloatArray, c: FloatArray, a: FloatArray, b: FloatArray
) -> float:
    wn = _normalised_strengths(u, s, c)
    err = np.sum(wn * (u @ a.T + b), axis=1) - y
    return float(np.sqrt(np.mean(err * err)))
