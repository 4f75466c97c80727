"""Joint trajectories: limits are respected, via points are passed without stopping, durations hold."""

from __future__ import annotations

import re

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from robolang.kinematics.robot import robot
from robolang.motion.trajectory import TrajectoryError, brake, limits_of, plan, sampled_extremes

PUMA = robot("puma560")
LIMITS = limits_of(PUMA)
DT = 1 / 1000


def joint_points(k: int) -> st.SearchStrategy[np.ndarray]:
    # well inside the ranges so that pass-through velocities cannot push a joint out
    one = st.tuples(*(st.floats(j.lower * 0.5 + j.upper * 0.5 - 0.6, j.lower * 0.5 + j.upper * 0.5 + 0.6)
                      for j in PUMA.joints))
    return st.lists(one, min_size=k, max_size=k).map(lambda rows: np.array(rows, dtype=float))


@settings(max_examples=40)
@given(joint_points(4))
def test_sampled_velocity_and_acceleration_never_exceed_the_limits(points: np.ndarray) -> None:
    traj = plan(points, LIMITS)
    vmax, amax = sampled_extremes(traj, DT)
    assert np.all(vmax <= LIMITS.velocity * (1 + 1e-6) + 1e-9)
    assert np.all(amax <= LIMITS.acceleration * (1 + 1e-6) + 1e-9)
    np.testing.assert_allclose(traj.sample(0.0)[0], points[0], atol=1e-12)
    np.testing.assert_allclose(traj.sample(traj.duration)[0], points[-1], atol=1e-12)


@settings(max_examples=40)
@given(joint_points(3), st.floats(1.0, 4.0))
def test_a_requested_duration_is_met_to_a_millisecond(points: np.ndarray, stretch: float) -> None:
    fastest = plan(points, LIMITS)
    want = fastest.duration * stretch
    traj = plan(points, LIMITS, want, "exactly")
    assert abs(traj.duration - want) < 1e-3
    vmax, _ = sampled_extremes(traj, DT)
    assert np.all(vmax <= LIMITS.velocity * (1 + 1e-6) + 1e-9)


@settings(max_examples=40)
@given(joint_points(2))
def test_waypoints_are_reached_in_order(points: np.ndarray) -> None:
    mid = (points[0] + points[1]) / 2 + 0.1
    pts = np.array([points[0], mid, points[1]])
    traj = plan(pts, LIMITS)
    t_via = traj.waypoint_times[0]
    np.testing.assert_allclose(traj.sample(t_via)[0], mid, atol=1e-9)


def test_the_arm_does_not_stop_at_a_via_point_on_a_straight_run() -> None:
    q0 = PUMA.posture("ready")
    q1 = q0 + np.array([0.5, 0.3, -0.2, 0.0, 0.1, 0.4])
    q2 = q0 + np.array([1.0, 0.6, -0.4, 0.0, 0.2, 0.8])
    traj = plan(np.array([q0, q1, q2]), LIMITS)
    _, v_via, _ = traj.sample(traj.waypoint_times[0])
    assert np.linalg.norm(v_via) > 0.3  # moving through, not stopping
    stop_go = plan(np.array([q0, q1, q2]), LIMITS, stop_at_waypoints=True)
    assert np.linalg.norm(stop_go.sample(stop_go.waypoint_times[0])[1]) < 1e-9
    assert traj.duration < stop_go.duration - 0.1


def test_a_too_short_duration_is_refused_with_the_feasible_one() -> None:
    q0 = PUMA.posture("ready")
    q1 = q0 + np.array([1.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    fastest = plan(np.array([q0, q1]), LIMITS)
    with pytest.raises(TrajectoryError, match=re.escape(f"takes {fastest.duration:.3f} s")):
        plan(np.array([q0, q1]), LIMITS, fastest.duration / 2, "exactly")
    with pytest.raises(TrajectoryError, match="longer than DURATION"):
        plan(np.array([q0, q1]), LIMITS, fastest.duration / 2, "at_most")
    assert plan(np.array([q0, q1]), LIMITS, fastest.duration * 2, "at_most").duration == fastest.duration
    assert plan(np.array([q0, q1]), LIMITS, fastest.duration * 2, "at_least").duration == pytest.approx(
        fastest.duration * 2, abs=1e-6)
    assert plan(np.array([q0, q1]), LIMITS, fastest.duration / 2, "at_least").duration == fastest.duration


def test_segment_durations_are_honoured() -> None:
    q0 = PUMA.posture("ready")
    q1 = q0 + 0.3
    q2 = q0 + 0.6
    traj = plan(np.array([q0, q1, q2]), LIMITS, segment_durations=[2.0, None])
    assert traj.waypoint_times[0] == pytest.approx(2.0, abs=1e-6)
    with pytest.raises(TrajectoryError, match=r"cannot take 0\.010 s") as err:
        plan(np.array([q0, q1, q2]), LIMITS, segment_durations=[0.01, None])
    assert err.value.segment == 0


def test_a_fixed_via_velocity_is_used_and_checked() -> None:
    q0 = PUMA.posture("ready")
    q1, q2 = q0 + 0.3, q0 + 0.6
    v = np.full(6, 0.2)
    traj = plan(np.array([q0, q1, q2]), LIMITS, via_velocities={1: v})
    np.testing.assert_allclose(traj.sample(traj.waypoint_times[0])[1], v, atol=1e-9)
    with pytest.raises(TrajectoryError, match="above its limit"):
        plan(np.array([q0, q1, q2]), LIMITS, via_velocities={1: np.full(6, 100.0)})


def test_braking_stops_within_the_limits() -> None:
    q = PUMA.posture("ready")
    qd = LIMITS.velocity * 0.9
    b = brake(q, qd, np.zeros(6), LIMITS)
    _, v_end, _ = b.sample(b.duration)
    assert np.allclose(v_end, 0)
    _, amax = sampled_extremes(b, DT)
    assert np.all(amax <= LIMITS.acceleration * (1 + 1e-6))
    # time-optimal braking with a jerk limit: v/a at full deceleration plus one ramp a/j
    expected = np.max(qd / LIMITS.acceleration + LIMITS.acceleration / LIMITS.jerk)
    assert b.duration == pytest.approx(float(expected), abs=1e-6)
