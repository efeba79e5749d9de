"""Campaigns: many episodes of one rig, one trace per grasp, resumable, on every core."""

from graspkit.campaign.runner import CAMPAIGN_FORMAT, CampaignRig, run_campaign, run_grasp
from graspkit.campaign.summary import GRASPS_DIR, CampaignSummary, grasp_folders, summarize

__all__ = [
    "CAMPAIGN_FORMAT",
    "GRASPS_DIR",
    "CampaignRig",
    "CampaignSummary",
    "grasp_folders",
    "run_campaign",
    "run_grasp",
    "summarize",
]
