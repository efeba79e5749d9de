"""Small synthetic grasp data sets with a learnable signal, for the learn tests only.

* success: a transient in the six accelerometer channels during the small lift (a Gaussian
  bump, then ringing of random phase: a shift in the mean and in the energy), and pressure
  rising during the second half of closing;
* stability (among successes): a higher pressure level during the small lift and late closing;
* location: a class-dependent level of the accelerometer x axes during the small lift.

Every other channel is noise around a per-channel offset, so a model has to find the signal.
"""

from __future__ import annotations

import numpy as np

from graspkit.learn import CHANNELS, GraspDataset

__all__ = ["OBJECTS", "make_synthetic"]

OBJECTS = ("sphere", "cylinder", "block", "grape", "peg", "lip balm")


def make_synthetic(
    n_grasps: int = 80,
    seed: int = 0,
    t_cg: int = 16,
    t_sl: int = 12,
    *,
    signal: float = 2.5,
    n_locations: int = 0,
) -> GraspDataset:
    """A balanced data set (about half successes, 60 % of those stable).

    Args:
        n_grasps: Grasps.
        seed: Seed of every draw.
        t_cg: Close-gripper rows.
        t_sl: Small-lift rows.
        signal: Size of every signal in noise standard deviations.
        n_locations: Location classes (0: no locations); grasps are dealt to them in turn.
    """
    rng = np.random.default_rng(seed)
    n_ch = len(CHANNELS)
    offsets = rng.normal(0.0, 3.0, n_ch)
    loadings = rng.normal(0.0, 1.0, (2, n_ch))  # two smooth nuisance motions in every channel
    cg = _noise(rng, n_grasps, t_cg, loadings) + offsets
    sl = _noise(rng, n_grasps, t_sl, loadings) + offsets
    success = rng.permutation(np.arange(n_grasps) % 2 == 0)
    stable = success & (rng.random(n_grasps) < 0.6)
    acc = [i for i, name in enumerate(CHANNELS) if ".acc_" in name]
    direction = np.abs(rng.normal(1.0, 0.3, len(acc)))
    pressure = [i for i, name in enumerate(CHANNELS) if ".pressure_" in name]
    steps = np.arange(t_sl)
    for g in np.flatnonzero(success):
        centre = t_sl / 2 + rng.uniform(-1.0, 1.0)
        bump = signal * np.exp(-0.5 * ((steps - centre) / 1.5) ** 2)
        ring = signal * np.sin(2 * np.pi * steps / 3 + rng.uniform(0, 2 * np.pi))
        sl[g][:, acc] += (bump + ring * (steps >= centre))[:, None] * direction
        cg[g, t_cg // 2 :, pressure] += 0.8 * signal
    for g in np.flatnonzero(stable):
        sl[g][:, pressure] += 0.8 * signal
        cg[g, t_cg // 2 :, pressure] += 0.8 * signal
    location = None
    if n_locations:
        location = np.arange(n_grasps) % n_locations
        rng.shuffle(location)
        acc_x = [CHANNELS.index("l.acc_x"), CHANNELS.index("r.acc_x")]
        level = 0.5 * signal * (location - (n_locations - 1) / 2)
        sl[:, :, acc_x] += level[:, None, None]
    return GraspDataset(
        cg=cg,
        sl=sl,
        channels=CHANNELS,
        success=success,
        stable=stable,
        objects=np.array(OBJECTS)[np.arange(n_grasps) % len(OBJECTS)],
        location=location,
    )


def _noise(rng: np.random.Generator, n: int, steps: int, loadings: np.ndarray) -> np.ndarray:
    """White sensor noise (0.5) plus smooth nuisance motions mixed into all channels."""
    t = np.arange(steps)[None, :, None]
    phase = rng.uniform(0, 2 * np.pi, (n, 1, loadings.shape[0]))
    period = rng.uniform(steps / 2, 2 * steps, (n, 1, loadings.shape[0]))
    motions = np.sin(2 * np.pi * t / period + phase)
    return motions @ loadings + rng.normal(0.0, 0.5, (n, steps, loadings.shape[1]))
