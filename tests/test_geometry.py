import numpy as np
import pytest

from cosim.world.geometry import (
    arc_length_m,
    bounding_radius_m,
    box_corners,
    boxes_overlap,
    circles_may_overlap,
    compass_deg_from_heading_rad,
    dedupe_polyline,
    ego_from_world,
    heading_at_s,
    heading_rad_from_compass_deg,
    invert_rigid,
    point_at_s,
    project_to_polyline,
    transform_headings,
    transform_points,
    world_from_ego,
    wrap_angle,
)


def unit_box(x: float, y: float, heading: float = 0.0) -> np.ndarray:
    return box_corners(np.array([[x, y]]), np.array([heading]), np.ones(1), np.ones(1))[0]


def test_box_corners_order_and_rotation():
    c = box_corners(np.array([[10.0, 5.0]]), np.array([0.0]), np.array([4.0]), np.array([2.0]))
    np.testing.assert_allclose(c[0], [[12, 6], [8, 6], [8, 4], [12, 4]])
    c90 = box_corners(np.zeros((1, 2)), np.array([np.pi / 2]), np.array([4.0]), np.array([2.0]))
    np.testing.assert_allclose(c90[0], [[-1, 2], [-1, -2], [1, -2], [1, 2]], atol=1e-12)


def test_box_corners_vectorized_shape():
    n = 7
    c = box_corners(
        np.random.default_rng(0).normal(size=(n, 2)), np.zeros(n), np.ones(n), np.ones(n)
    )
    assert c.shape == (n, 4, 2)


def test_unit_boxes_touching_and_separated_by_1cm():
    a = unit_box(0.0, 0.0)
    others = np.stack(
        [unit_box(1.0, 0.0), unit_box(1.01, 0.0), unit_box(0.5, 0.5), unit_box(0, -1.01)]
    )
    np.testing.assert_array_equal(boxes_overlap(a, others), [True, False, True, False])


def test_rotated_45_degrees():
    a = unit_box(0.0, 0.0)
    touch = 0.5 + np.sqrt(0.5)  # the rotated box's corner meets a's right face
    b = np.stack([unit_box(touch - 0.01, 0, np.pi / 4), unit_box(touch + 0.01, 0, np.pi / 4)])
    np.testing.assert_array_equal(boxes_overlap(a, b), [True, False])
    # A diamond (edges on |x| + |y| = sqrt(0.5)) and an axis-aligned box off its corner region:
    # bounding circles and axis-aligned extents overlap, only the diagonal axis separates them.
    d = unit_box(0.0, 0.0, np.pi / 4)
    near = np.stack([unit_box(0.86, 0.86), unit_box(0.85, 0.85)])  # inner corner sums 0.72 / 0.70
    np.testing.assert_array_equal(boxes_overlap(d, near), [False, True])
    r = bounding_radius_m(1.0, 1.0)
    assert circles_may_overlap(np.zeros(2), r, np.array([[0.86, 0.86]]), np.array([r]))[0]


def test_overlap_empty_and_contained():
    a = unit_box(0.0, 0.0)
    assert boxes_overlap(a, np.zeros((0, 4, 2))).shape == (0,)
    small = box_corners(np.zeros((1, 2)), np.array([0.3]), np.array([0.1]), np.array([0.1]))
    assert boxes_overlap(a, small)[0]


def test_circle_prefilter_never_rejects_overlapping_boxes():
    rng = np.random.default_rng(1)
    n = 500
    xy = rng.uniform(-4, 4, size=(n, 2))
    h = rng.uniform(-np.pi, np.pi, n)
    ln, wd = rng.uniform(0.5, 5, n), rng.uniform(0.5, 2.5, n)
    a = box_corners(np.zeros((1, 2)), np.array([0.4]), np.array([4.5]), np.array([1.8]))[0]
    hit = boxes_overlap(a, box_corners(xy, h, ln, wd))
    maybe = circles_may_overlap(
        np.zeros(2), bounding_radius_m(4.5, 1.8), xy, bounding_radius_m(ln, wd)
    )
    assert hit.any() and (~hit).any()
    assert not (hit & ~maybe).any()


def test_wrap_and_compass():
    assert wrap_angle(3 * np.pi) == pytest.approx(-np.pi)
    np.testing.assert_allclose(wrap_angle(np.array([0.1, 2 * np.pi + 0.1, -0.1])), [0.1, 0.1, -0.1])
    # SUMO: 0 = north, 90 = east (clockwise).
    np.testing.assert_allclose(
        compass_deg_from_heading_rad(np.array([0.0, np.pi / 2, np.pi, -np.pi / 2])),
        [90, 0, 270, 180],
    )
    assert heading_rad_from_compass_deg(90.0) == pytest.approx(0.0)
    assert heading_rad_from_compass_deg(0.0) == pytest.approx(np.pi / 2)
    h = np.random.default_rng(2).uniform(-np.pi, np.pi, 50)
    np.testing.assert_allclose(
        heading_rad_from_compass_deg(compass_deg_from_heading_rad(h)), h, atol=1e-12
    )


def test_transforms_known_point_and_round_trip():
    ego_xy, ego_h = np.array([10.0, 20.0]), np.pi / 2  # ego faces north
    t = ego_from_world(ego_xy, ego_h)
    # A point 5 m north of the ego is 5 m ahead; 3 m east of it is 3 m to its right.
    np.testing.assert_allclose(
        transform_points(t, np.array([[10, 25], [13, 20]])), [[5, 0], [0, -3]], atol=1e-12
    )
    assert transform_headings(t, np.pi / 2) == pytest.approx(0.0)
    pts = np.random.default_rng(3).normal(size=(20, 2)) * 50
    back = transform_points(world_from_ego(ego_xy, ego_h), transform_points(t, pts))
    np.testing.assert_allclose(back, pts, atol=1e-9)
    np.testing.assert_allclose(invert_rigid(t) @ t, np.eye(3), atol=1e-12)


L_PATH = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])


def test_arc_length_and_interpolation():
    s = arc_length_m(L_PATH)
    np.testing.assert_allclose(s, [0, 10, 20])
    np.testing.assert_allclose(point_at_s(L_PATH, s, 15.0), [10, 5])
    np.testing.assert_allclose(point_at_s(L_PATH, s, np.array([-1.0, 25.0])), [[0, 0], [10, 10]])
    assert heading_at_s(L_PATH, s, 5.0) == pytest.approx(0.0)
    assert heading_at_s(L_PATH, s, 15.0) == pytest.approx(np.pi / 2)
    assert len(dedupe_polyline(np.array([[0, 0], [0, 0], [1, 0], [1, 1e-9]]))) == 2


@pytest.mark.parametrize(
    ("pt", "s", "lat", "seg"),
    [
        ((5.0, 2.0), 5.0, 2.0, 0),  # left of the first leg
        ((5.0, -1.5), 5.0, -1.5, 0),  # right
        ((12.0, 4.0), 14.0, -2.0, 1),  # right of the second (northbound) leg
        ((-3.0, 4.0), 0.0, 5.0, 0),  # before the start: clamped, distance to the end point
        ((10.0, 13.0), 20.0, 3.0, 1),  # beyond the end: clamped
    ],
)
def test_projection_known_points(pt, s, lat, seg):
    got = project_to_polyline(L_PATH, arc_length_m(L_PATH), np.array(pt))
    assert got[0] == pytest.approx(s)
    assert got[1] == pytest.approx(lat)
    assert got[2] == seg


def test_projection_window():
    s = arc_length_m(L_PATH)
    # Restricted to the second segment, a point near the first still projects onto the second.
    got = project_to_polyline(L_PATH, s, np.array([5.0, 1.0]), seg_lo=1, seg_hi=2)
    assert got[2] == 1 and got[0] == pytest.approx(11.0)


def test_drivable_path_rounds_a_right_angle_and_leaves_straights_alone():
    from cosim.world.geometry import drivable_path, point_at_s, polyline_curvature_1pm

    corner = np.array([[0.0, 0.0], [30.0, 0.0], [30.0, 30.0]])
    fine = point_at_s(corner, arc_length_m(corner), np.linspace(0.0, 60.0, 241))
    sigmas, radius = (1.5, 3.5, 5.0), 5.0
    path = drivable_path(fine, sigmas, radius)
    np.testing.assert_allclose(path[[0, -1]], corner[[0, -1]], atol=1e-9)  # ends stay put
    np.testing.assert_allclose(path[:40, 1], 0.0, atol=1e-9)  # 10 m of straight: untouched
    # Over 1 m chords: a radius the bicycle model can turn (2.7 / tan(0.6) = 3.95 m).
    assert 1.0 / polyline_curvature_1pm(path[::4]).max() > 4.2
    # The same corner given by its three vertices only: the same path (no spacing effect).
    sparse = drivable_path(corner, sigmas, radius)
    np.testing.assert_allclose(sparse[1], point_at_s(path, arc_length_m(fine), 30.0), atol=0.05)
