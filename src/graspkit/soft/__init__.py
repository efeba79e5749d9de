"""Seed 004's system: a shape-memory soft gripper with a sensing skin, on a small arm.

The gripper (:mod:`~graspkit.soft.gripper`), its MuJoCo scene (:mod:`~graspkit.soft.scene`), the
skin's 28 channels through their transduction chains (:mod:`~graspkit.soft.skin`), grasp
candidates from a simulated depth camera (:mod:`~graspkit.soft.heightmap`), the grasp routine
(:mod:`~graspkit.soft.runner`) and the resumable campaign that writes one trace per grasp
(:mod:`~graspkit.soft.campaign`), read back as a ``graspkit.learn.GraspDataset``.
"""

from graspkit.soft.campaign import (
    STUDIES,
    CampaignSummary,
    plan_grasp,
    run_campaign,
    run_grasp,
    summarize,
)
from graspkit.soft.dataset import grasp_folders, load_campaign
from graspkit.soft.gripper import SmaSpec, SoftGripperSpec
from graspkit.soft.placement import CAMPAIGN_WEIGHTS, campaign_objects
from graspkit.soft.runner import SoftConfig, SoftGrasp, SoftPhase, Target, run_soft_grasp
from graspkit.soft.skin import Skin

__all__ = [
    "CAMPAIGN_WEIGHTS",
    "STUDIES",
    "CampaignSummary",
    "Skin",
    "SmaSpec",
    "SoftConfig",
    "SoftGrasp",
    "SoftGripperSpec",
    "SoftPhase",
    "Target",
    "campaign_objects",
    "grasp_folders",
    "load_campaign",
    "plan_grasp",
    "run_campaign",
    "run_grasp",
    "run_soft_grasp",
    "summarize",
]
