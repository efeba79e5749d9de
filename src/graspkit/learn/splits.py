"""Seeded, stratified index splits: the 5-fold protocol of seed 004, sec. VI, and hold-outs."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from graspkit.errors import InvalidValueError

__all__ = [
    "FoldSplit",
    "cross_validation_splits",
    "derive_seed",
    "stratified_holdout",
    "stratified_order",
]


@dataclass(frozen=True, eq=False)
class FoldSplit:
    """Disjoint, sorted int64 positions of one fold.

    Attributes:
        train: The other ``n_folds - 1`` folds.
        val: Half of the held-out fold (early stopping of the networks).
        test: The other half (the reported accuracy).
    """

    train: np.ndarray
    val: np.ndarray
    test: np.ndarray


def derive_seed(seed: int, *keys: int) -> int:
    """An independent 32-bit seed for a sub-task ``keys`` of a run seeded with ``seed >= 0``."""
    if seed < 0 or any(key < 0 for key in keys):
        raise InvalidValueError("seed", (seed, *keys), "integers >= 0")
    return int(np.random.SeedSequence([seed, *keys]).generate_state(1)[0])


def cross_validation_splits(y: npt.ArrayLike, n_folds: int = 5, seed: int = 0) -> list[FoldSplit]:
    """Stratified k-fold cross validation with the held-out fold halved (seed 004, sec. VI).

    "4 folds were used for training, while the last fold was split in half to create the
    validation and test data". Every class is spread over the folds (sizes differ by at most
    one per class), and each held-out fold is halved per class as well.

    Args:
        y: Labels, one per grasp.
        n_folds: Folds (5 in seed 004).
        seed: Seed of the shuffles; the same ``(y, n_folds, seed)`` gives the same splits.

    Raises:
        InvalidValueError: Fewer than two folds, or fewer than ``2 * n_folds`` grasps.
    """
    labels = np.asarray(y)
    if n_folds < 2:
        raise InvalidValueError("n_folds", n_folds, "an integer >= 2")
    if labels.ndim != 1 or labels.size < 2 * n_folds:
        raise InvalidValueError("grasps", labels.shape, f">= {2 * n_folds} (2 per fold)")
    rng = np.random.default_rng(derive_seed(seed, 0))
    fold_of = _deal(labels, n_folds, rng)
    splits = []
    for fold in range(n_folds):
        held_out = np.flatnonzero(fold_of == fold)
        half = _deal(labels[held_out], 2, rng)
        splits.append(
            FoldSplit(
                train=np.flatnonzero(fold_of != fold),
                val=np.sort(held_out[half == 0]),
                test=np.sort(held_out[half == 1]),
            )
        )
    return splits


def stratified_holdout(
    y: npt.ArrayLike, fraction: float, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray]:
    """Positions ``(kept, held_out)``: ``round(fraction * n_c)`` of every class ``c`` held out.

    Every class with at least two members keeps at least one and holds out at least one.
    """
    labels = np.asarray(y)
    if not 0.0 < fraction < 1.0:
        raise InvalidValueError("fraction", fraction, "a fraction in (0, 1)")
    held: list[np.ndarray] = []
    for label in np.unique(labels):
        members = rng.permutation(np.flatnonzero(labels == label))
        n_out = round(fraction * members.size)
        if members.size >= 2:
            n_out = min(max(n_out, 1), members.size - 1)
        held.append(members[:n_out])
    out = np.sort(np.concatenate(held)) if held else np.zeros(0, dtype=np.int64)
    kept = np.setdiff1d(np.arange(labels.size), out)
    return kept, out


def stratified_order(y: npt.ArrayLike, rng: np.random.Generator) -> np.ndarray:
    """A permutation whose every prefix is close to stratified (for learning curves).

    The first ``K`` positions hold one grasp of each of the ``K`` classes; after that the
    ``j``-th member of class ``c`` comes at relative rank ``j / n_c``.
    """
    labels = np.asarray(y)
    rank = np.zeros(labels.size)
    for label in np.unique(labels):
        members = rng.permutation(np.flatnonzero(labels == label))
        rank[members] = np.arange(members.size) / members.size
    order: np.ndarray = np.lexsort((rng.random(labels.size), rank))
    return order


def _deal(labels: np.ndarray, k: int, rng: np.random.Generator) -> np.ndarray:
    """Group 0..k-1 of each label, dealt class by class like cards after a shuffle."""
    group = np.empty(labels.size, dtype=np.int64)
    dealt = int(rng.integers(k))
    for label in np.unique(labels):
        members = rng.permutation(np.flatnonzero(labels == label))
        group[members] = (dealt + np.arange(members.size)) % k
        dealt += members.size
    return group
