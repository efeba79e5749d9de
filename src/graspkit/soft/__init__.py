"""Seed 004's own parts of the soft-skin rig: its routine and timing, its skin's assembly, its
campaign's objects and scenes, the live predictor, the campaign as a learning data set and the
paper's study.

The rig itself is :data:`graspkit.rigs.soft_skin.SOFT_SKIN`; the gripper, the sensors and the
perception it uses are shared modules (``graspkit.world.grippers.soft_sma``,
``graspkit.sensors``, ``graspkit.perception``).
"""
