"""The fast IK paths: the wrapping rules, the PUMA's in-kernel choice, deferred records, validation."""

import copy
import dataclasses
import math
import pickle

import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st

import robolang
from robolang.kinematics.ik import ArmConfig, IKResult, IKSolution, IKStatus
from robolang.kinematics.ik.closed_form import PUMA_CONFIGS, TIE_BIAS
from robolang.kinematics.ik.solve import solve_all_batch
from robolang.kinematics.ik.wrap import ANY, AROUND, LIMIT_EPS, ONE, RANGE, TWO, JointWrap
from robolang.spatial.homogeneous import homogeneous, t_rot_x, translation
from tests.helpers import assert_pose_close, joint_vectors

PUMA = robolang.robot("puma560")
MARGIN = 1e-3
#: Requested configurations: none, all eight, and some partial ones.
configs = st.sampled_from([None, ArmConfig(), *PUMA_CONFIGS, ArmConfig.parse("LEFTY"),
                           ArmConfig.parse("FLIP"), ArmConfig.parse("RIGHTY,BELOW")])


# ------------------------------------------------------------------------------ wrapping rules


def brute_force(x: float, lower: float, upper: float, ref: float) -> tuple[float, bool] | None:
    """The 2π-equivalent of ``x`` within range nearest ``ref + TIE_BIAS``, or None on a near tie."""
    lo, hi = lower - LIMIT_EPS, upper + LIMIT_EPS
    cands = sorted((abs(x + k * 2 * math.pi - (ref + TIE_BIAS)), x + k * 2 * math.pi)
                   for k in range(-2, 3) if lo <= x + k * 2 * math.pi <= hi)
    if not cands:
        return x, False
    if len(cands) > 1 and cands[1][0] - cands[0][0] < 1e-9:
        return None  # within rounding of a tie: either answer is right
    return cands[0][1], True


ranges = st.tuples(st.floats(-3 * math.pi, 3 * math.pi), st.floats(0.01, 6 * math.pi)).map(
    lambda t: (t[0], min(t[0] + t[1], 5 * math.pi)))


@given(rng=ranges, x=st.floats(-math.pi, math.pi, exclude_max=True), ref=st.floats(-10.0, 10.0))
def test_a_joint_wrap_takes_the_nearest_equivalent_in_range(rng: tuple[float, float], x: float,
                                                            ref: float) -> None:
    lower, upper = rng
    rule = JointWrap.of(lower, upper, revolute=True)
    expected = brute_force(x, lower, upper, ref)
    assume(expected is not None)
    assert rule.wrap(x, ref) == expected


@given(rng=ranges, xs=st.lists(st.floats(-math.pi, math.pi, exclude_max=True), min_size=1, max_size=50),
       ref=st.floats(-10.0, 10.0))
def test_the_batched_joint_wrap_is_the_single_one_bit_for_bit(rng: tuple[float, float], xs: list[float],
                                                               ref: float) -> None:
    rule = JointWrap.of(*rng, revolute=True)
    values, inside = rule.wrap_batch(np.array(xs), ref)
    for x, v, ok in zip(xs, values.tolist(), inside.tolist(), strict=True):
        assert (v, ok) == rule.wrap(x, ref)


@pytest.mark.parametrize(("lower_deg", "upper_deg", "kind"), [
    (-160, 160, RANGE), (-225, 45, TWO), (-45, 225, TWO), (-266, 266, AROUND), (200, 300, ONE),
    (-500, 500, AROUND), (-600, 600, ANY), (800, 810, ONE), (1000, 1010, RANGE),
])
def test_joint_wrap_kinds(lower_deg: float, upper_deg: float, kind: int) -> None:
    rule = JointWrap.of(math.radians(lower_deg), math.radians(upper_deg), revolute=True)
    assert rule.kind == kind
    if lower_deg == 1000:  # no equivalent of any principal angle fits
        assert rule.wrap(0.5, 0.0) == (0.5, False)


def test_a_prismatic_joint_is_a_range_test() -> None:
    rule = JointWrap.of(0.1, 0.5, revolute=False)
    assert rule.wrap(0.3, 7.0) == (0.3, True)
    assert rule.wrap(0.6, 0.0) == (0.6, False)


# ------------------------------------------------------------------------------ the PUMA's choice


def batched_choice(t: np.ndarray, config: ArmConfig | None, near: np.ndarray) -> int | None:
    """The branch the policy picks, from the batched path: nearest valid matching ``config``."""
    q, valid = solve_all_batch(PUMA, t[None], near)
    best = None
    for k, cfg in enumerate(PUMA_CONFIGS):
        if valid[0, k] and (config is None or config.matches(cfg)):
            d = float(np.sum((q[0, k] - near) ** 2))
            if best is None or d < best[0]:
                best = (d, k)
    return None if best is None else best[1]


@settings(max_examples=80)
@given(q=joint_vectors(PUMA, MARGIN), near=joint_vectors(PUMA, 0.0), config=configs)
def test_puma_single_pose_choice_equals_the_batched_path(q: np.ndarray, near: np.ndarray,
                                                          config: ArmConfig | None) -> None:
    """ik(T, config, near) (distances and choice inside the fused kernel) = the batched path's."""
    t = PUMA.fk(q)
    res = PUMA.ik(t, config, near=near)
    k = batched_choice(t, config, near)
    if k is None:
        assert res.status is IKStatus.JOINT_LIMIT and res.q is None, res.message
        return
    assert res.q is not None and res.config is not None, res.message
    assert_pose_close(PUMA.fk(res.q), t, 1e-9)
    if res.status is IKStatus.OK:  # (a singular pose's q is then moved: θ4 kept, say)
        q_all, _ = solve_all_batch(PUMA, t[None], near)
        d_res = float(np.sum((res.q - near) ** 2))
        d_best = float(np.sum((q_all[0, k] - near) ** 2))
        assert res.config == PUMA_CONFIGS[k] or abs(d_res - d_best) < 1e-9  # (a tie, to rounding)
        np.testing.assert_allclose(res.q, q_all[0, PUMA_CONFIGS.index(res.config)], rtol=0, atol=1e-12)


@settings(max_examples=40)
@given(q=joint_vectors(PUMA, MARGIN), near=joint_vectors(PUMA, 0.0))
def test_puma_with_a_tool_and_a_base_single_equals_batched(q: np.ndarray, near: np.ndarray) -> None:
    arm = PUMA.with_tool(translation(0.0, 0.0, 0.1) @ t_rot_x(0.3)).with_base(translation(0.5, -0.2, 0.3))
    t = arm.fk(q)
    single = arm.ik_all(t)
    qb, valid = arm.ik_all(t[None])
    np.testing.assert_allclose(np.array([s.q for s in single]), qb[0], rtol=0, atol=1e-12)
    assert [s.within_limits for s in single] == valid[0].tolist()
    res = arm.ik(t, near=near)
    assert res.q is not None, res.message
    assert_pose_close(arm.fk(res.q), t, 1e-9)


def test_puma_batched_in_chunks_equals_one_pass() -> None:
    rng = np.random.default_rng(7)
    qs = PUMA.lower + rng.random((9000, 6)) * (PUMA.upper - PUMA.lower)  # more than one chunk
    ts = PUMA.fk(qs)
    q_all, valid = PUMA.ik_all(ts)
    for i in (0, 4095, 4096, 8191, 8192, 8999):
        q_one, valid_one = PUMA.ik_all(ts[i:i + 1])
        np.testing.assert_array_equal(q_all[i], q_one[0])
        np.testing.assert_array_equal(valid[i], valid_one[0])


# ------------------------------------------------------------------------------ records


def test_the_solutions_of_an_ik_result_are_built_on_first_access() -> None:
    q = np.array([0.3, -0.8, 2.5, 0.4, 0.5, 0.2])
    t = PUMA.fk(q)
    res = PUMA.ik(t)  # near = the ready posture, as ik_all's wrapping
    assert res.status is IKStatus.OK
    sols = res.solutions
    assert isinstance(sols, tuple) and len(sols) == 8
    assert all(isinstance(s, IKSolution) for s in sols)
    assert res.solutions is sols  # built once
    for s, a in zip(sols, PUMA.ik_all(t), strict=True):
        assert s.config == a.config and s.within_limits == a.within_limits
        np.testing.assert_array_equal(s.q, a.q)
    later = PUMA.ik(t)
    assert copy.copy(later).solutions[3].config == sols[3].config
    assert dataclasses.replace(PUMA.ik(t), message="x").solutions[0].config == sols[0].config
    back = pickle.loads(pickle.dumps(PUMA.ik(t)))
    assert back.status is IKStatus.OK and len(back.solutions) == 8
    assert "solutions=(IKSolution(" in repr(PUMA.ik(t))
    with pytest.raises(AttributeError, match="no attribute 'solution'"):
        getattr(res, "solution")  # noqa: B009 (the name is the point)
    assert IKResult(IKStatus.OK, None, None, "").solutions == ()


def test_ik_all_records_are_independent_arrays_of_float64() -> None:
    sols = PUMA.ik_all(PUMA.fk(PUMA.posture("ready")))
    assert all(s.q.dtype == np.float64 and s.q.shape == (6,) and s.q.flags.writeable for s in sols)
    before = sols[1].q.copy()
    sols[0].q[:] = 0.0
    np.testing.assert_array_equal(sols[1].q, before)


# ------------------------------------------------------------------------------ validation


def test_a_reflection_is_refused_not_solved() -> None:
    # an orthonormal matrix with det −1 whose z[2] = (x × y)[2] = 0: it used to pass as a pose
    t = homogeneous(np.array([[1.0, 0, 0], [0, 0, 1], [0, 1, 0]]), [0.3, 0.1, 0.2])
    for solve in (PUMA.ik, PUMA.ik_all):
        with pytest.raises(ValueError, match="reflection"):
            solve(t)


@pytest.mark.parametrize(("bad", "text"), [
    (np.eye(3), "4x4"),
    (np.diag([1.0, 1.0, 1.0, 2.0]), "bottom row"),
    (np.diag([1.0, 2.0, 1.0, 1.0]), "orthonormal"),
    (np.full((4, 4), np.nan), "finite"),
])
def test_malformed_targets_are_refused_with_the_reason(bad: np.ndarray, text: str) -> None:
    with pytest.raises(ValueError, match=text):
        PUMA.ik(bad)


def test_a_near_of_the_wrong_length_is_refused() -> None:
    with pytest.raises(ValueError, match="near must have 6 joint values"):
        PUMA.ik(PUMA.fk(PUMA.posture("ready")), near=[0.0, 1.0])
