"""Perception: height maps from point clouds and grasp candidates on them (seed 004)."""

from graspkit.perception.candidates import (
    GREEN_FRACTION,
    GraspCandidate,
    accepts,
    draw_candidates,
    pattern_points,
    sample_candidates,
)
from graspkit.perception.heightmap import CROP_SHAPE, CROP_SIZE_M, HeightMap, height_map

__all__ = [
    "CROP_SHAPE",
    "CROP_SIZE_M",
    "GREEN_FRACTION",
    "GraspCandidate",
    "HeightMap",
    "accepts",
    "draw_candidates",
    "height_map",
    "pattern_points",
    "sample_candidates",
]
