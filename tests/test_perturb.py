"""Trajectory perturbation: fixed endpoints, the drawn jitter, timing and the curvature filter."""

from __future__ import annotations

import math

import numpy as np
import pytest

from agent.perturb import perturb, perturb_trajectory

DT_S = 0.2


def _straight(speed_mps: float, n: int = 21) -> tuple[np.ndarray, np.ndarray]:
    """Heading north-east at constant speed, n poses at 0.2 s."""
    heading = math.pi / 4
    s = speed_mps * DT_S * np.arange(n)
    xy = np.stack([s * math.cos(heading), s * math.sin(heading)], 1) + np.array([100.0, -50.0])
    return xy, np.full(n, heading)


def _arc(radius_m: float, speed_mps: float, n: int = 21) -> tuple[np.ndarray, np.ndarray]:
    """Counter-clockwise circle about the origin, starting at (radius, 0) heading north."""
    angle = speed_mps * DT_S * np.arange(n) / radius_m
    xy = radius_m * np.stack([np.cos(angle), np.sin(angle)], 1)
    return xy, angle + math.pi / 2


def test_endpoints_kept_and_midpoint_moved_by_the_drawn_offset() -> None:
    xy, heading = _straight(10.0)
    rng = np.random.default_rng(3)
    for _ in range(20):
        p = perturb(xy, heading, rng)
        assert p.current_index == 10
        np.testing.assert_array_equal(p.xy_m[0], xy[0])
        np.testing.assert_array_equal(p.xy_m[-1], xy[-1])
        np.testing.assert_allclose(p.xy_m[10], xy[10] + p.offset_m, atol=1e-12)
        assert p.heading_rad[10] == pytest.approx(heading[10] + p.dheading_rad)
        assert np.all(np.abs(p.offset_m) <= 0.5) and abs(p.dheading_rad) <= math.pi / 3
        assert p.xy_m.shape == xy.shape and p.heading_rad.shape == heading.shape


def test_jitter_is_seeded_and_spans_the_paper_ranges() -> None:
    xy, heading = _straight(10.0)
    a = [perturb(xy, heading, np.random.default_rng(7)) for _ in range(2)]
    np.testing.assert_array_equal(a[0].xy_m, a[1].xy_m)
    rng = np.random.default_rng(0)
    draws = [perturb(xy, heading, rng) for _ in range(400)]
    offsets = np.array([d.offset_m for d in draws])
    dheadings = np.array([d.dheading_rad for d in draws])
    assert offsets.min() < -0.45 and offsets.max() > 0.45
    assert dheadings.min() < -0.9 * math.pi / 3 and dheadings.max() > 0.9 * math.pi / 3


def test_zero_jitter_reproduces_the_log() -> None:
    xy, heading = _straight(8.0)
    p = perturb_trajectory(xy, heading, np.zeros(2), 0.0)
    np.testing.assert_allclose(p.xy_m, xy, atol=1e-9)
    np.testing.assert_allclose(p.speed_mps, 8.0, rtol=1e-6)
    assert p.max_curvature_1pm < 1e-9 and p.accepted
    # A logged 30 m-radius arc: the Hermite halves follow the knot headings and stay on it.
    xy, heading = _arc(30.0, 8.0)
    p = perturb_trajectory(xy, heading, np.zeros(2), 0.0)
    np.testing.assert_allclose(p.xy_m, xy, atol=0.02)
    assert p.max_curvature_1pm == pytest.approx(1 / 30.0, rel=0.1)


def test_gentle_perturbation_accepted_sharp_one_rejected() -> None:
    xy, heading = _straight(10.0)
    gentle = perturb_trajectory(xy, heading, np.array([0.3, -0.2]), 0.1)
    assert gentle.accepted and gentle.max_curvature_1pm < 0.2
    slow_xy, slow_heading = _straight(2.0)
    sharp = perturb_trajectory(slow_xy, slow_heading, np.array([0.5, -0.5]), math.pi / 3)
    assert not sharp.accepted and sharp.max_curvature_1pm > 0.2
    # The same jitter passes a looser threshold: the filter is the threshold, nothing else.
    loose = perturb_trajectory(
        slow_xy,
        slow_heading,
        np.array([0.5, -0.5]),
        math.pi / 3,
        max_curvature_1pm=sharp.max_curvature_1pm + 1.0,
    )
    assert loose.accepted


def test_timing_and_headings_follow_the_new_curve() -> None:
    xy, heading = _straight(10.0)
    p = perturb_trajectory(xy, heading, np.array([0.0, 0.5]), 0.15)
    # Speed profile kept up to the small change in path length.
    np.testing.assert_allclose(p.speed_mps, 10.0, rtol=0.03)
    # Headings point along the motion between samples.
    step = np.diff(p.xy_m, axis=0)
    motion = np.arctan2(step[:, 1], step[:, 0])
    mid = 0.5 * (p.heading_rad[:-1] + p.heading_rad[1:])
    assert np.max(np.abs(motion - mid)) < 0.05


def test_current_index_must_be_inside_the_span() -> None:
    xy, heading = _straight(10.0)
    p = perturb_trajectory(xy, heading, np.array([0.2, 0.0]), 0.0, current_index=5)
    np.testing.assert_allclose(p.xy_m[5], xy[5] + [0.2, 0.0], atol=1e-12)
    with pytest.raises(ValueError):
        perturb_trajectory(xy, heading, np.zeros(2), 0.0, current_index=0)
