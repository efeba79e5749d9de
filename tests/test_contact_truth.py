"""Truth channels agree with MuJoCo's own contact forces."""

from __future__ import annotations

import mujoco
import numpy as np

from graspkit.episode import EpisodeSetup, Phase
from graspkit.episode.runner import simulate
from graspkit.world.backend import MujocoWorld


def test_contact_sensor_equals_summed_contact_forces(catalog, rig):
    obj = catalog["wooden_block"]  # a box: several contacts per pad
    phases = (Phase.APPROACH, Phase.CLOSE, Phase.SQUEEZE)  # ends pressing on the table
    setup = EpisodeSetup(rig, obj, rig.controller("open-loop", 3.0), phases=phases)
    worlds: list[MujocoWorld] = []
    simulate(rig.build(setup), worlds.append)
    world = worlds[0]
    m, d = world.model, world.data
    mujoco.mj_forward(m, d)
    f6 = np.zeros(6)
    pad = m.geom("pad_l").id
    total = np.zeros(3)
    count = 0
    for i in range(d.ncon):
        c = d.contact[i]
        if pad not in (c.geom1, c.geom2):
            continue
        mujoco.mj_contactForce(m, d, i, f6)
        world_force = c.frame.reshape(3, 3).T @ f6[:3]
        total += world_force if c.geom1 == pad else -world_force
        count += 1
    assert count >= 2
    np.testing.assert_allclose(world.truth("pad_l_contact_force"), total, atol=1e-6)
    # The touch sensor sums normal forces: along the squeeze axis (y) for an upright pad.
    assert abs(world.truth("pad_l_force_n")[0] - abs(total[1])) < 1e-3
