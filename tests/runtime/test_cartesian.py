"""Straight-line paths: the tool stays on the line, joints within limits, problems found before moving."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st

from robolang.motion.cartesian import PathError, interpolate, straight_line
from robolang.motion.trajectory import limits_of, plan_path, sampled_extremes
from robolang.spatial import rot_x, rot_z
from robolang.spatial.homogeneous import homogeneous
from robolang.workcell.cell import load_cell

ARM = load_cell("default").arms["barm"].robot
LIMITS = limits_of(ARM)
IN = 0.0254


def down(x: float, y: float, z: float, turn: float = 0.0) -> np.ndarray:
    return homogeneous(rot_z(turn) @ rot_x(np.pi), np.array([x, y, z]) * IN)


coords = st.tuples(st.floats(16, 30), st.floats(14, 26), st.floats(1, 8))


@settings(max_examples=25)
@given(coords, coords, st.floats(-1.0, 1.0))
def test_the_tool_follows_the_line_within_the_limits(a: tuple[float, float, float],
                                                   b: tuple[float, float, float], turn: float) -> None:
    start = down(*a)
    first = ARM.ik(start, near=ARM.posture("ready"))
    assume(first.success)
    end = down(*b, turn)
    try:
        path = straight_line(ARM, first.q, end)
    except PathError:
        assume(False)
        return
    traj = plan_path(path.joints, LIMITS)
    times = np.linspace(0.0, traj.duration, 300)
    poses = ARM.fk(np.array([traj.position(t) for t in times]))
    p0, p1 = start[:3, 3], end[:3, 3]
    seg = p1 - p0
    for pose in poses:
        p = pose[:3, 3]
        s = float(np.clip(np.dot(p - p0, seg) / max(np.dot(seg, seg), 1e-12), 0, 1))
        assert np.linalg.norm(p - (p0 + s * seg)) < 0.5e-3  # within half a millimetre of the line
    # 1e-7: not the IK (it reproduces a pose to ~1e-15, near the wrist singularity too, see
    # tests/kinematics) but the last sample's target interpolate(start, end, 1), whose slerp
    # (axis_angle's acos of the trace) loses a turn below ~1.5e-8 rad: off by up to ~2e-8
    np.testing.assert_allclose(poses[-1], end, atol=1e-7)
    vmax, _ = sampled_extremes(traj, 1e-3)
    assert np.all(vmax <= LIMITS.velocity * (1 + 1e-6))


def test_samples_lie_exactly_on_the_line() -> None:
    start, end = down(20, 18, 6), down(26, 22, 2, 0.5)
    q0 = ARM.ik(start, near=ARM.posture("ready")).q
    path = straight_line(ARM, q0, end)
    for q, s in zip(path.joints, path.fractions, strict=True):
        np.testing.assert_allclose(ARM.fk(q), interpolate(start, end, s), atol=1e-9)


def test_passing_through_the_wrist_singularity_is_smooth_and_allowed() -> None:
    # hand down straight in front of the base: θ5 changes sign on the way down (FLIP ↔ NOFLIP)
    start, end = down(20, 15, 3), down(20, 15, 1)
    q0 = ARM.ik(start, near=ARM.posture("ready")).q
    path = straight_line(ARM, q0, end)
    assert np.sign(path.joints[0][4]) != np.sign(path.joints[-1][4])
    assert np.max(np.abs(np.diff(path.joints, axis=0))) < np.radians(2)


def test_a_line_out_of_reach_says_where() -> None:
    q0 = ARM.ik(down(25, 20, 3), near=ARM.posture("ready")).q
    reason = r"% along the straight line: target is \d+ mm from the shoulder"
    with pytest.raises(PathError, match=reason) as err:
        straight_line(ARM, q0, down(70, 20, 3))
    assert 0 < err.value.fraction < 1


def test_duration_of_a_path_is_exact_or_refused() -> None:
    q0 = ARM.ik(down(25, 20, 5), near=ARM.posture("ready")).q
    path = straight_line(ARM, q0, down(25, 20, 1))
    fastest = plan_path(path.joints, LIMITS)
    assert plan_path(path.joints, LIMITS, 2.0).duration == pytest.approx(2.0, abs=1e-6)
    with pytest.raises(ValueError, match="too short"):
        plan_path(path.joints, LIMITS, fastest.duration / 2)
