"""Truth channels agree with MuJoCo's own contact forces."""

from __future__ import annotations

import mujoco
import numpy as np

from graspkit.control.command import JAW, DriveMode, GripCommand
from graspkit.episode import EpisodeSetup
from graspkit.world.backend import MujocoWorld


def test_contact_sensor_equals_summed_contact_forces(catalog, rig):
    obj = catalog["wooden_block"]  # a box: several contacts per pad
    episode = rig.build(EpisodeSetup(rig, obj, rig.controller("open-loop", 3.0)))
    world = MujocoWorld(episode.scene)
    m, d = world.model, world.data
    grasp_z = obj.half_height_m + rig.gripper.wrist_to_pad_m + 0.003
    start_z = float(m.body("mount").pos[2])
    d.ctrl[world.drives["mount"].control_index("z")] = grasp_z - start_z
    world.drives[JAW].command(GripCommand(DriveMode.FORCE, 3.0))
    for _ in range(1500):
        world.step()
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
