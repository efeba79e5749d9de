"""First-order Takagi–Sugeno (ANFIS) model: Gaussian premises, linear consequents (seed 003).

Rule ``i`` reads ``IF x_1 is g(x_1; sigma_i1, c_i1) AND ... THEN y_i = sum_j a_ij x_j + b_i``;
its firing strength is the product of its memberships, ``w_i = prod_j g(x_j; sigma_ij, c_ij)``,
and the model output is the weighted mean of seed 003, eq. 2:
``y = sum_i |w_i| y_i / sum_i |w_i|``.

Far from every rule all ``w_i`` underflow to 0 and eq. 2 becomes 0/0. Since eq. 2 is unchanged
when every ``w_i`` is multiplied by the same factor, the model then rescales the weights by
``exp(min_i d_i)``, with ``d_i = sum_j (x_j - c_ij)^2 / (2 sigma_ij^2)`` the normalised squared
distance to rule ``i`` (so ``w_i = exp(-d_i)``). The result is still eq. 2, evaluated without
underflow; it never divides by zero and, far out, tends to the consequent of the rule nearest in
normalised distance (the linear consequents keep extrapolating, so clamp the inputs upstream if
the training range matters).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
import numpy.typing as npt

from graspkit.errors import InvalidValueError

__all__ = ["AnfisModel", "AnfisRule", "RuleArrays"]

FloatArray = npt.NDArray[np.float64]

# Below this sum of raw firing strengths the fast path hands over to the rescaled evaluation;
# above it every weight that matters is a normal float and the direct quotient is exact to
# rounding.
_TINY_WEIGHT_SUM = 1e-280


class RuleArrays(NamedTuple):
    """All rule parameters of a model as arrays (``R`` rules, ``K`` inputs).

    Attributes:
        sigma: ``(R, K)`` premise standard deviations, in input units.
        c: ``(R, K)`` premise centres, in input units.
        coefficients: ``(R, K)`` consequent slopes, in output units per input unit.
        constant: ``(R,)`` consequent constants, in output units.
    """

    sigma: FloatArray
    c: FloatArray
    coefficients: FloatArray
    constant: FloatArray


@dataclass(frozen=True)
class AnfisRule:
    """``IF x_j is g(x_j; sigma_j, c_j) for all j THEN y = sum_j a_j x_j + b`` (seed 003, sec. 2.4).

    Attributes:
        sigma: Premise standard deviation per input, in input units; finite and > 0.
        c: Premise centre (the cluster centre) per input, in input units; finite.
        coefficients: Consequent slope ``a_j`` per input, in output units per input unit.
        constant: Consequent constant ``b``, in output units.
    """

    sigma: tuple[float, ...]
    c: tuple[float, ...]
    coefficients: tuple[float, ...]
    constant: float

    def __post_init__(self) -> None:
        n = None
        for name in ("sigma", "c", "coefficients"):
            values = _float_tuple(f"rule.{name}", getattr(self, name))
            if n is None:
                n = len(values)
                if n == 0:
                    raise InvalidValueError(f"rule.{name}", values, "at least one input")
            elif len(values) != n:
                raise InvalidValueError(
                    f"rule.{name}", values, f"{n} values, one per input (as rule.sigma)"
                )
            object.__setattr__(self, name, values)
        for j, s in enumerate(self.sigma):
            if not s > 0:
                raise InvalidValueError(f"rule.sigma[{j}]", s, "a finite number > 0")
        object.__setattr__(self, "constant", _finite("rule.constant", self.constant))

    @property
    def n_inputs(self) -> int:
        """Number of inputs of the rule."""
        return len(self.sigma)

    def firing_strength(self, *inputs: float) -> float:
        """``w = prod_j g(x_j; sigma_j, c_j)`` in [0, 1], inputs in input units."""
        self._check_count(inputs)
        d = sum(((x - c) / s) ** 2 for x, c, s in zip(inputs, self.c, self.sigma, strict=True))
        return math.exp(-0.5 * d)

    def output(self, *inputs: float) -> float:
        """Linear consequent ``y = sum_j a_j x_j + b``, in output units."""
        self._check_count(inputs)
        return self.constant + sum(a * x for a, x in zip(self.coefficients, inputs, strict=True))

    def _check_count(self, inputs: tuple[float, ...]) -> None:
        if len(inputs) != self.n_inputs:
            raise InvalidValueError("inputs", inputs, f"{self.n_inputs} values, one per input")


@dataclass(frozen=True)
class AnfisModel:
    """A first-order Takagi–Sugeno model evaluated by seed 003, eq. 2.

    Attributes:
        input_names: One distinct, non-empty name per input, e.g. ``("F", "dwt")``; the
            order is the argument order of :meth:`predict` and the column order of
            :meth:`predict_batch`.
        rules: At least one rule, each with ``len(input_names)`` inputs.
        output_name: Name of the output, e.g. ``"delta_d"``.
    """

    input_names: tuple[str, ...]
    rules: tuple[AnfisRule, ...]
    output_name: str = "y"
    _fast: tuple[tuple[float, ...], ...] = field(init=False, repr=False, compare=False)
    _arrays: RuleArrays = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        given: object = self.input_names  # may be any object at run time
        names = tuple(given) if isinstance(given, Sequence) and not isinstance(given, str) else ()
        if not names or any(not isinstance(n, str) or not n for n in names):
            raise InvalidValueError(
                "input_names", self.input_names, "a non-empty sequence of non-empty strings"
            )
        if len(set(names)) != len(names):
            raise InvalidValueError("input_names", self.input_names, "distinct names")
        if not isinstance(self.output_name, str) or not self.output_name:
            raise InvalidValueError("output_name", self.output_name, "a non-empty string")
        rules = tuple(self.rules)
        if not rules:
            raise InvalidValueError("rules", self.rules, "at least one rule")
        for i, rule in enumerate(rules):
            if not isinstance(rule, AnfisRule):
                raise InvalidValueError(f"rules[{i}]", rule, "an AnfisRule")
            if rule.n_inputs != len(names):
                raise InvalidValueError(
                    f"rules[{i}].sigma",
                    rule.sigma,
                    f"{len(names)} values, one per input ({', '.join(names)})",
                )
        object.__setattr__(self, "input_names", names)
        object.__setattr__(self, "rules", rules)
        # Precomputed per rule for predict(): centres, 1 / (2 sigma^2), slopes, constant.
        fast = []
        for r in rules:
            gains = tuple(1.0 / (2.0 * s * s) for s in r.sigma)
            fast.append((*r.c, *gains, *r.coefficients, r.constant))
        object.__setattr__(self, "_fast", tuple(fast))
        arrays = RuleArrays(
            np.array([r.sigma for r in rules], dtype=np.float64),
            np.array([r.c for r in rules], dtype=np.float64),
            np.array([r.coefficients for r in rules], dtype=np.float64),
            np.array([r.constant for r in rules], dtype=np.float64),
        )
        for a in arrays:
            a.setflags(write=False)
        object.__setattr__(self, "_arrays", arrays)

    @classmethod
    def from_arrays(
        cls,
        input_names: Sequence[str],
        sigma: npt.ArrayLike,
        c: npt.ArrayLike,
        coefficients: npt.ArrayLike,
        constant: npt.ArrayLike,
        output_name: str = "y",
    ) -> AnfisModel:
        """Build a model from ``(R, K)`` premise and slope arrays and an ``(R,)`` constant array.

        Args:
            input_names: ``K`` input names.
            sigma: ``(R, K)`` standard deviations, in input units.
            c: ``(R, K)`` centres, in input units.
            coefficients: ``(R, K)`` consequent slopes, in output units per input unit.
            constant: ``(R,)`` consequent constants, in output units.
            output_name: Name of the output.

        Raises:
            InvalidValueError: Shapes disagree or a value is out of range; the field names the
                rule, e.g. ``rules[2].sigma[0]``.
        """
        k = len(input_names)
        parts = {
            "sigma": np.asarray(sigma, dtype=np.float64),
            "c": np.asarray(c, dtype=np.float64),
            "coefficients": np.asarray(coefficients, dtype=np.float64),
        }
        n_rules = parts["sigma"].shape[0] if parts["sigma"].ndim == 2 else -1
        for name, a in parts.items():
            if a.ndim != 2 or a.shape != (n_rules, k):
                raise InvalidValueError(name, a.shape, f"shape (n_rules, {k})")
        b = np.asarray(constant, dtype=np.float64)
        if b.shape != (n_rules,):
            raise InvalidValueError("constant", b.shape, f"shape ({n_rules},)")
        rules = []
        for i in range(n_rules):
            try:
                rules.append(
                    AnfisRule(
                        tuple(parts["sigma"][i].tolist()),
                        tuple(parts["c"][i].tolist()),
                        tuple(parts["coefficients"][i].tolist()),
                        float(b[i]),
                    )
                )
            except InvalidValueError as err:
                raise InvalidValueError(
                    f"rules[{i}].{err.field.removeprefix('rule.')}", err.value, err.expected
                ) from None
        return cls(tuple(input_names), tuple(rules), output_name)

    @property
    def n_inputs(self) -> int:
        """Number of inputs ``K``."""
        return len(self.input_names)

    @property
    def n_rules(self) -> int:
        """Number of rules ``R``."""
        return len(self.rules)

    def as_arrays(self) -> RuleArrays:
        """The rule parameters as read-only arrays (see :class:`RuleArrays`)."""
        return self._arrays

    def predict(self, *inputs: float) -> float:
        """Seed 003, eq. 2 at one input point; plain-Python fast path for control loops.

        Two-input models (such as seed 003's) take an unrolled loop of about a microsecond for
        four rules; other input counts, and points where every firing strength underflows,
        take the general rescaled loop (see the module docstring).

        Args:
            *inputs: One value per input, in the order (and units) of ``input_names``, e.g.
                ``model.predict(F_n, dwt)``.

        Returns:
            The model output, in output units.

        Raises:
            InvalidValueError: Wrong number of inputs, or inputs that are not finite (or so
                large that every squared distance overflows).
        """
        if len(inputs) != len(self.input_names):
            raise InvalidValueError(
                "inputs", inputs, f"{len(self.input_names)} values ({', '.join(self.input_names)})"
            )
        exp = math.exp
        num = den = 0.0
        if len(inputs) == 2:
            x0, x1 = inputs
            for c0, c1, k0, k1, a0, a1, b in self._fast:
                d0 = x0 - c0
                d1 = x1 - c1
                w = exp(-(k0 * d0 * d0 + k1 * d1 * d1))  # seed 003, eq. 2: w_i = F_i dwt_i
                num += w * (a0 * x0 + a1 * x1 + b)
                den += w
            if den > _TINY_WEIGHT_SUM:
                return num / den
        return self._predict_rescaled(inputs)

    def _predict_rescaled(self, inputs: tuple[float, ...]) -> float:
        """Eq. 2 with every weight multiplied by ``exp(min_i d_i)`` (see the module docstring)."""
        k = len(inputs)
        dists = []
        outs = []
        for row in self._fast:
            d = 0.0
            y = row[3 * k]
            for j, x in enumerate(inputs):
                dx = x - row[j]
                d += row[k + j] * dx * dx
                y += row[2 * k + j] * x
            dists.append(d)
            outs.append(y)
        d_min = min(dists)
        num = den = 0.0
        for d, y in zip(dists, outs, strict=True):
            w = math.exp(d_min - d)
            num += w * y
            den += w
        result = num / den if den > 0 else math.nan
        if not math.isfinite(result):
            raise InvalidValueError(
                "inputs", inputs, "finite numbers of moderate size (the output overflowed)"
            )
        return result

    def firing_strengths(self, *inputs: float) -> tuple[float, ...]:
        """Raw firing strengths ``w_i`` in [0, 1] (seed 003, eq. 2: ``F_i dwt_i``)."""
        return tuple(r.firing_strength(*inputs) for r in self.rules)

    def predict_batch(self, x: npt.ArrayLike) -> FloatArray:
        """Seed 003, eq. 2 for many points at once.

        Args:
            x: ``(N, K)`` array, one row per point, columns in the order (and units) of
                ``input_names``.

        Returns:
            ``(N,)`` outputs, in output units; equal to :meth:`predict` row by row up to
            rounding.

        Raises:
            InvalidValueError: Wrong shape or non-finite values.
        """
        pts = np.asarray(x, dtype=np.float64)
        if pts.ndim != 2 or pts.shape[1] != self.n_inputs:
            raise InvalidValueError(
                "x", pts.shape, f"shape (N, {self.n_inputs}) with columns {self.input_names}"
            )
        if not np.all(np.isfinite(pts)):
            raise InvalidValueError("x", "non-finite values", "finite numbers")
        sigma, c, a, b = self._arrays
        z = (pts[:, None, :] - c[None, :, :]) / sigma[None, :, :]
        dist = 0.5 * np.sum(z * z, axis=2)  # (N, R), w = exp(-dist)
        w = np.exp(dist.min(axis=1, keepdims=True) - dist)  # rescaled, max weight 1
        y_rules = pts @ a.T + b[None, :]
        out: FloatArray = np.sum(w * y_rules, axis=1) / np.sum(w, axis=1)
        if not np.all(np.isfinite(out)):
            raise InvalidValueError(
                "x", "values too large", "finite numbers of moderate size (output overflowed)"
            )
        return out


def _float_tuple(name: str, values: object) -> tuple[float, ...]:
    if isinstance(values, str | bytes) or not isinstance(values, Sequence | np.ndarray):
        raise InvalidValueError(name, values, "a sequence of finite numbers")
    return tuple(_finite(f"{name}[{j}]", v) for j, v in enumerate(values))


def _finite(name: str, value: object) -> float:
    if isinstance(value, bool | np.bool_) or not isinstance(
        value, int | float | np.integer | np.floating
    ):
        raise InvalidValueError(name, value, "a finite number")
    v = float(value)
    if not math.isfinite(v):
        raise InvalidValueError(name, value, "a finite number")
    return v
