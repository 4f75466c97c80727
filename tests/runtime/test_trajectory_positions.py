"""Trajectory.positions (the planner's batch sampling) gives exactly what sample gives, point by point."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings, strategies as st

import robolang
from robolang.motion import trajectory as tm

PUMA = robolang.robot("puma560")
LIMITS = tm.limits_of(PUMA)


@settings(max_examples=25)
@given(seed=st.integers(0, 2**31 - 1), count=st.integers(2, 4), straight=st.booleans())
def test_positions_equal_sample(seed: int, count: int, straight: bool) -> None:
    rng = np.random.default_rng(seed)
    points = PUMA.lower * 0.5 + rng.random((count, 6)) * (PUMA.upper - PUMA.lower) * 0.5
    if straight:  # a path profile (densely sampled path) followed by a joint move
        path = np.linspace(points[0], points[1], 40)
        traj = tm.concatenate([tm.plan_path(path, LIMITS), tm.plan(points[1:], LIMITS)])
    else:
        traj = tm.plan(points, LIMITS)
    times = np.concatenate([[-0.1, 0.0], np.sort(rng.random(200) * traj.duration),
                            list(traj.waypoint_times), [traj.duration, traj.duration + 1.0]])
    times.sort()
    expected = np.array([traj.sample(float(t))[0] for t in times])
    assert np.array_equal(traj.positions(times), expected)


def test_positions_of_a_stationary_trajectory() -> None:
    still = tm.stationary(np.arange(6.0))
    assert np.array_equal(still.positions(np.array([0.0, 1.0])), np.tile(np.arange(6.0), (2, 1)))
