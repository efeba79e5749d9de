"""Depth camera, height map and grasp candidates of seed 004's planner (sec. IV, Fig. 3)."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from graspkit.errors import InvalidValueError
from graspkit.perception import (
    GraspCandidate,
    HeightMap,
    accepts,
    draw_candidates,
    height_map,
    pattern_points,
    sample_candidates,
)
from graspkit.sensors import DepthCamera
from graspkit.world.camera import depth_points

TRAY_Z = 0.02  # top of the tray box
# (name, centre x, centre y, top height above the tray) of each object in SCENE
OBJECTS = (("box", -0.06, 0.0, 0.05), ("cyl", 0.05, 0.03, 0.04), ("ball", 0.06, -0.04, 0.03))
SCENE = """
<mujoco>
  <worldbody>
    <body name="tray" pos="0 0 0.01"><geom type="box" size="0.2 0.15 0.01"/></body>
    <body name="box" pos="-0.06 0 0.045"><geom type="box" size="0.02 0.02 0.025"/></body>
    <body name="cyl" pos="0.05 0.03 0.04"><geom type="cylinder" size="0.015 0.02"/></body>
    <body name="ball" pos="0.06 -0.04 0.035"><geom type="sphere" size="0.015"/></body>
    <body name="arm" pos="0 0 0.3"><geom type="box" size="0.5 0.5 0.005"/></body>
  </worldbody>
</mujoco>
"""
OPENING, FINGER, THRESHOLD = 0.06, 0.02, 0.01  # [m]


@pytest.fixture(scope="module")
def scene() -> tuple[mujoco.MjModel, mujoco.MjData]:
    model = mujoco.MjModel.from_xml_string(SCENE)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


@pytest.fixture(scope="module")
def camera() -> DepthCamera:
    return DepthCamera(position_m=(0.0, 0.0, TRAY_Z + 0.6), look_at_m=(0.0, 0.0, TRAY_Z))


@pytest.fixture(scope="module")
def hmap(scene, camera: DepthCamera) -> HeightMap:
    model, data = scene
    arm = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "arm")
    points = depth_points(camera, model, data, np.random.default_rng(0), exclude_body=arm)
    return height_map(points, (0.0, 0.0), TRAY_Z)


def _patch(hmap: HeightMap, x: float, y: float, half: float = 0.006) -> np.ndarray:
    xs, ys = hmap.cell_centers()
    cells = np.ix_(np.abs(ys - y) <= half, np.abs(xs - x) <= half)
    return hmap.heights_m[cells][hmap.observed[cells]]  # measured cells only, not the filled


def test_camera_rays_cover_the_field_of_view(camera: DepthCamera) -> None:
    rays = camera.ray_directions
    assert rays.shape == (424 * 240, 3)
    np.testing.assert_allclose(np.linalg.norm(rays, axis=1), 1.0)
    half_v = math.degrees(math.atan(np.abs(rays[:, 1] / rays[:, 2]).max()))
    assert half_v == pytest.approx(29.0, abs=0.2)  # half of the 58 deg vertical field


def test_points_lie_on_the_surfaces(scene, camera: DepthCamera) -> None:
    model, data = scene
    arm = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "arm")
    points = depth_points(camera, model, data, np.random.default_rng(1), exclude_body=arm)
    assert 0 < len(points) < 424 * 240  # rays past the tray miss and are dropped
    on_tray = (np.abs(points[:, 0]) < 0.02) & (np.abs(points[:, 1]) < 0.02)
    std = float(camera.depth_std_m(0.6))
    assert np.abs(points[on_tray, 2] - TRAY_Z).max() < 5 * std + 0.001
    blocked = depth_points(camera, model, data, np.random.default_rng(1))  # the arm in the way
    assert np.abs(blocked[:, 2] - 0.305).max() < 0.01


def test_height_map_reads_objects_and_empty_tray(hmap: HeightMap, camera: DepthCamera) -> None:
    assert hmap.shape == (200, 400)
    assert hmap.cell_m == pytest.approx((0.15 / 200, 0.30 / 400))
    std = float(camera.depth_std_m(0.6))
    for _, x, y, top in OBJECTS:
        patch = _patch(hmap, x, y, half=0.004)
        assert patch.size > 3
        assert abs(np.median(patch) - top) < std + 0.001  # noise and the 1 mm depth unit
        assert abs(float(hmap.at(x, y)) - top) < 5 * std + 0.005
    empty = _patch(hmap, 0.0, -0.05, half=0.02)
    assert abs(np.median(empty)) < 0.001
    assert np.abs(empty).max() < 5 * std + 0.001
    assert np.isnan(hmap.at(0.2, 0.0))


def test_height_map_fill_and_crop() -> None:
    """Per cell the highest point; points off the crop ignored; empty cells from the nearest."""
    points = [[0.001, 0.001, 0.03], [0.001, 0.001, 0.05], [0.095, 0.045, 0.02], [0.12, 0.0, 0.09]]
    hmap = height_map(points, (0.0, 0.0), 0.0, size_m=(0.1, 0.2), shape=(10, 20))
    assert hmap.observed.sum() == 2  # x = 0.12 lies off the 0.2 m wide crop
    assert hmap.heights_m[5, 10] == pytest.approx(0.05)
    assert hmap.heights_m[9, 19] == pytest.approx(0.02)
    assert hmap.heights_m[0, 0] == pytest.approx(0.05) and hmap.heights_m[8, 18] == 0.02
    assert set(np.unique(hmap.heights_m)) == {0.02, 0.05}
    empty = height_map(np.empty((0, 3)), (0.0, 0.0), 0.0)
    assert np.all(empty.heights_m == 0.0) and not empty.observed.any()


def test_bilinear_lookup() -> None:
    hmap = HeightMap(np.array([[0.0, 1.0], [2.0, 3.0]]), (0.0, 0.0), (1.0, 1.0), np.ones((2, 2)))
    assert float(hmap.at(1.0, 1.0)) == pytest.approx(1.5)
    assert float(hmap.at(0.5, 1.5)) == pytest.approx(2.0)
    assert float(hmap.at(0.1, 0.1)) == pytest.approx(0.0)  # clamped within half a cell
    image = hmap.to_image()
    assert image.dtype == np.uint8 and image[0, 1] == 255  # +y up


def _isolated_box() -> HeightMap:
    return HeightMap.flat().with_box((0.0, 0.0), (0.04, 0.04), 0.03)


def test_candidate_on_an_isolated_box_is_accepted() -> None:
    hmap = _isolated_box()
    for yaw in (0.0, math.pi / 2, 0.3):
        assert accepts(hmap, GraspCandidate(0.0, 0.0, yaw), OPENING, FINGER, THRESHOLD)
    assert not accepts(hmap, GraspCandidate(0.08, 0.03, 0.0), OPENING, FINGER, THRESHOLD)  # tray
    too_big = HeightMap.flat().with_box((0.0, 0.0), (0.08, 0.08), 0.03)  # the fingertips land on it
    assert not accepts(too_big, GraspCandidate(0.0, 0.0, 0.0), OPENING, FINGER, THRESHOLD)


def test_candidate_next_to_a_tall_neighbour_is_rejected() -> None:
    hmap = _isolated_box().with_box((0.035, 0.0), (0.01, 0.04), 0.08)
    assert not accepts(hmap, GraspCandidate(0.0, 0.0, 0.0), OPENING, FINGER, THRESHOLD)
    # turned a quarter, the fingers come down clear of the neighbour
    assert accepts(hmap, GraspCandidate(0.0, 0.0, math.pi / 2), OPENING, FINGER, THRESHOLD)


def test_pattern_points_follow_fig3() -> None:
    green, red = pattern_points(GraspCandidate(0.1, 0.2, 0.0), OPENING, FINGER)
    np.testing.assert_allclose(green, [[0.094, 0.2], [0.106, 0.2]])
    np.testing.assert_allclose(red, [[0.07, 0.19], [0.07, 0.21], [0.13, 0.19], [0.13, 0.21]])


def test_sample_candidates(tmp_path) -> None:
    hmap = _isolated_box()
    picks = sample_candidates(hmap, np.random.default_rng(2), 5, OPENING, FINGER, THRESHOLD)
    assert len(picks) == 5
    for c in picks:
        assert accepts(hmap, c, OPENING, FINGER, THRESHOLD)
        assert abs(c.x_m) < 0.02 and abs(c.y_m) < 0.02 and 0.0 <= c.yaw_rad < math.pi
    again = sample_candidates(hmap, np.random.default_rng(2), 5, OPENING, FINGER, THRESHOLD)
    assert again == picks
    flat = HeightMap.flat()
    assert sample_candidates(flat, np.random.default_rng(3), 5, OPENING, FINGER, THRESHOLD) == []
    png = draw_candidates(hmap, picks, tmp_path / "fig3b.png", OPENING, FINGER, THRESHOLD)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_candidates_in_the_simulated_scene(hmap: HeightMap) -> None:
    picks = sample_candidates(hmap, np.random.default_rng(4), 20, OPENING, FINGER, THRESHOLD)
    assert len(picks) > 0

    def on(c: GraspCandidate, obj: tuple[str, float, float, float]) -> bool:
        return abs(c.x_m - obj[1]) < 0.03 and abs(c.y_m - obj[2]) < 0.03

    # every pick centres on an object (or its occlusion shadow, filled from the object's top),
    # none on the empty tray, and each of the three objects is found
    assert all(any(on(c, obj) for obj in OBJECTS) for c in picks)
    assert all(any(on(c, obj) for c in picks) for obj in OBJECTS)


@pytest.mark.parametrize(
    ("make", "field"),
    [
        (lambda: DepthCamera(vfov_deg=0.0), "camera.vfov_deg"),
        (lambda: DepthCamera(width_px=0), "camera.width_px"),
        (lambda: DepthCamera(look_at_m=(0.0, 0.0, 0.6)), "camera.look_at_m"),
        (lambda: DepthCamera(up=(0.0, 0.0, 1.0)), "camera.up"),
        (lambda: DepthCamera(min_range_m=5.0), "camera.min_range_m"),
        (lambda: height_map(np.zeros((4, 2)), (0.0, 0.0), 0.0), "points"),
        (lambda: height_map(np.zeros((4, 3)), (0.0, 0.0), 0.0, shape=(0, 4)), "shape"),
        (lambda: HeightMap(np.zeros(3), (0.0, 0.0), (1.0, 1.0), np.ones(3)), "heightmap.heights_m"),
        (
            lambda: sample_candidates(HeightMap.flat(), np.random.default_rng(), 1, -0.1, 0.0, 0.0),
            "opening_m",
        ),
        (
            lambda: sample_candidates(HeightMap.flat(), np.random.default_rng(), -1, 0.1, 0.0, 0.0),
            "n",
        ),
    ],
)
def test_bad_parameters_name_the_field(make, field: str) -> None:
    with pytest.raises(InvalidValueError) as info:
        make()
    assert info.value.field == field
