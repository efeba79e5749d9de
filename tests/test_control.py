"""Controllers: seed 001's incremental PID and the open loop."""

from __future__ import annotations

import numpy as np
import pytest

from graspkit.control.base import Observation
from graspkit.control.command import JAW, DriveMode
from graspkit.control.pid import IncrementalPid, PidGains, PidVariant
from graspkit.episode import PHASE_CODES, Phase
from graspkit.errors import InvalidValueError


def observe(force: float) -> Observation:
    return Observation(0.0, "hold", {}, force)


@pytest.mark.parametrize("variant", list(PidVariant))
def test_incremental_pid_equals_the_positional_sum(variant):
    """Eq. 54 summed from rest is Kp e + Ki Ts sum(e) + Kd/Ts (e - e_prev), for every variant."""
    gains = PidGains(max_speed_rad_s=1e9)
    pid = IncrementalPid(2.0, gains, variant)
    rng = np.random.default_rng(0)
    forces = rng.uniform(0.0, 4.0, 40)
    errors = 2.0 - forces
    ki = gains.ki if "I" in variant else 0.0
    kd = gains.kd if "D" in variant else 0.0
    outputs = [pid.reset(observe(forces[0]))[JAW]]
    outputs += [pid.update(observe(f))[JAW] for f in forces[1:]]
    previous = np.r_[0.0, errors[:-1]]
    positional = (
        gains.kp * errors
        + ki * gains.ts_s * np.cumsum(errors)
        + kd / gains.ts_s * (errors - previous)
    )
    np.testing.assert_allclose([c.value for c in outputs], positional, rtol=0, atol=1e-12)
    assert all(c.mode is DriveMode.MOTOR_SPEED for c in outputs)


def test_pid_output_is_clamped_to_the_motor_speed():
    pid = IncrementalPid(10.0, PidGains(max_speed_rad_s=2.0))
    values = [pid.update(observe(0.0))[JAW].value for _ in range(50)]
    assert max(values) == pytest.approx(2.0)


def test_pid_rejects_bad_settings():
    with pytest.raises(InvalidValueError, match="variant"):
        IncrementalPid(2.0, variant="PIDD")
    with pytest.raises(InvalidValueError, match="target"):
        IncrementalPid(-1.0)


@pytest.mark.parametrize("target", [2.0, 4.0])
def test_pid_holds_its_target_on_a_rigid_object(episode, target):
    """Steady state (the hold, in the air) within 5 % of the target, in truth."""
    result = episode("wooden_block", "pid", target)
    hold = np.flatnonzero(result.phase == PHASE_CODES[Phase.HOLD])
    truth = 0.5 * (result.truth_column("pad_l_force_n") + result.truth_column("pad_r_force_n"))
    assert np.mean(truth[hold]) == pytest.approx(target, rel=0.05)
    assert np.max(np.abs(truth[hold] - target)) < 0.1 * target
    assert result.labels.success


def test_open_loop_ignores_the_sensors(episode):
    result = episode("tomato", "open-loop", 3.0)
    controlled = result.phase >= PHASE_CODES[Phase.SQUEEZE]
    controlled &= result.phase != PHASE_CODES[Phase.RELEASE]
    assert np.all(result.commands[JAW].values[controlled, 0] == 3.0)
