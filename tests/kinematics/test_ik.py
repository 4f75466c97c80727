"""Inverse kinematics: closed-form round trips, selection policy, batching, reasons, numeric."""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st

import robolang
from robolang.kinematics.ik import Arm, ArmConfig, Elbow, IKStatus, Wrist
from robolang.kinematics.ik.closed_form import PUMA_CONFIGS, WRIST_EPS, PumaGeometry
from robolang.kinematics.ik.numeric import solve_numeric
from robolang.kinematics.ik.solve import solve_all_batch
from robolang.kinematics.robot import Robot
from robolang.spatial.homogeneous import t_rot_x, translation
from tests.helpers import assert_pose_close, joint_vectors

DEG = math.pi / 180
MARGIN = 1e-3
MODELS = ["puma560", "stanford", "rs1", "cylindrical", "planar2"]
PUMA = robolang.robot("puma560")
GEOM = PumaGeometry.of(PUMA.rows)


# ------------------------------------------------------------------------------ helpers


def wrapped_diff(arm: Robot, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """|a − b| per joint, revolute joints taken modulo 2π (works on (…, n) arrays)."""
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    return np.abs(np.where(arm.revolute, (d + np.pi) % (2 * np.pi) - np.pi, d))


def angle_gap(a: float, b: float) -> float:
    """|a − b| modulo 2π."""
    return abs((a - b + math.pi) % (2 * math.pi) - math.pi)


def solutions_of(arm: Robot, t: np.ndarray) -> list:
    """Every closed-form solution: ``ik_all`` for 6-joint arms, ``ik(T).solutions`` otherwise."""
    return arm.ik_all(t) if arm.dof == 6 else list(arm.ik(t).solutions)


def puma_shoulder_r(q: np.ndarray) -> float:
    """The shoulder quantity r = a2·c2 + a3·c23 + d4·s23 (0 at the shoulder singularity)."""
    return (GEOM.a2 * math.cos(q[1]) + GEOM.a3 * math.cos(q[1] + q[2])
            + GEOM.d4 * math.sin(q[1] + q[2]))


#: A magnitude in the near-singular bands, log-uniform in [1e-12, 10^-6.01], with either sign:
#: strictly inside the band of SINGULAR_EPS = 1e-6, since at its edge the value recovered from the
#: pose falls either side of it by rounding (found: sin θ5 = -1e-6 on the Stanford arm).
band = st.builds(lambda u, sign: sign * 10.0**u, st.floats(-12, -6.01), st.sampled_from([-1.0, 1.0]))


def assert_ik_all_reproduces(arm: Robot, t: np.ndarray, tol: float = 1e-12) -> None:
    """Every closed-form solution of ``t`` (and ``ik`` near each) gives back ``t`` to ``tol``."""
    sols = solutions_of(arm, t)
    assert sols
    for s in sols:
        assert_pose_close(arm.fk(s.q), t, tol)  # positions and the recomposed rotation


def regular(arm: Robot, q: np.ndarray, eps: float = 1e-3) -> bool:
    """True if ``q`` is at least ``eps`` away from every singularity of the model."""
    if arm.dof == 6 and abs(math.sin(q[4])) <= eps:
        return False  # wrist
    if arm.name == "puma560":
        return abs(puma_shoulder_r(q)) > eps and abs(math.sin(q[2] - GEOM.gamma)) > eps
    if arm.name == "stanford":
        return abs(q[2] * math.sin(q[1])) > eps  # boom along z0
    if arm.name == "planar2":
        return abs(math.sin(q[1])) > eps  # stretched or folded
    return True


def nearest_equivalent_distance(arm: Robot, q: np.ndarray, ref: np.ndarray) -> float:
    """Squared distance to ``ref`` of the 2π-equivalent of ``q`` within range nearest to it."""
    total = 0.0
    for i, j in enumerate(arm.joints):
        if arm.revolute[i]:
            cands = [q[i] + 2 * np.pi * k for k in range(-3, 4)
                     if j.lower - 1e-9 <= q[i] + 2 * np.pi * k <= j.upper + 1e-9]
        else:
            cands = [q[i]]
        total += min((c - ref[i]) ** 2 for c in cands)
    return total


# ------------------------------------------------------------------------------ 1. round trips


@pytest.mark.parametrize("name", MODELS)
@settings(max_examples=40)
@given(data=st.data())
def test_every_solution_reproduces_the_pose(name: str, data: st.DataObject) -> None:
    arm = robolang.robot(name)
    q = data.draw(joint_vectors(arm, MARGIN), label="q")
    t = arm.fk(q)
    sols = solutions_of(arm, t)
    assert sols, "a pose made by FK has at least one solution"
    for s in sols:
        assert_pose_close(arm.fk(s.q), t, 1e-9)


def test_almost_singular_stanford_shoulder_solution_reproduces_the_pose() -> None:
    # the boom 5e-10 m off the z0 axis (θ2 = 1e-9): r² = 2.5e-19 is below the rounding of
    # p_x² + p_y² − d2², so θ1, θ2 come out ~1e-8 off and the (then almost singular) wrist
    # absorbs the tilt; it used to miss the pose by 1.0e-9 (found by the CI Hypothesis profile)
    arm = robolang.robot("stanford")
    q = np.array([0.0, 1e-9, 0.5, 0.0, 0.0, 0.0])
    t = arm.fk(q)
    assert_ik_all_reproduces(arm, t)
    res = arm.ik(t, near=q)
    assert res.status is IKStatus.SINGULAR and res.q is not None
    assert_pose_close(arm.fk(res.q), t, 1e-12)
    assert res.q[2] == pytest.approx(0.5, abs=1e-12)  # d3 is well conditioned


@pytest.mark.parametrize(("name", "q"), [
    ("puma560", [0.0, 0.0, 1.0, 2.0, 1e-9, 0.3]),  # the rotation used to be off by 8.8e-8
    ("puma560", [0.0, 0.0, 1.0, 2.0, 1e-8, 0.3]),  # off by 8.1e-9
    ("puma560", [0.4, -0.7, 2.2, -1.0, -3e-12, 2.0]),
    ("stanford", [0.0, 30 * DEG, 0.3, 0.0, 1e-8, 0.0]),  # off by 3.0e-9
    ("rs1", [0.2, 0.1, 0.05, 0.5, 1e-10, -0.5]),
])
def test_almost_singular_wrist_solution_reproduces_the_pose(name: str, q: list[float]) -> None:
    arm = robolang.robot(name)
    t = arm.fk(q)
    assert_ik_all_reproduces(arm, t)
    res = arm.ik(t, near=q)
    assert res.status is IKStatus.SINGULAR, res.message  # |sin θ5| < 1e-6
    assert res.q is not None
    assert_pose_close(arm.fk(res.q), t, 1e-12)
    # the solution is unique; θ4 and θ6 alone are conditioned like 1e-16/|sin θ5|, but the other
    # joints and θ4 + θ6 (what the pose depends on at first order) are recovered to 1e-12
    np.testing.assert_allclose(res.q[[0, 1, 2, 4]], np.array(q)[[0, 1, 2, 4]], rtol=0, atol=1e-12)
    assert angle_gap(res.q[3] + res.q[5], q[3] + q[5]) < 1e-12


@pytest.mark.parametrize("theta1", [2.0, -1.5, 0.9])
def test_planar2_stretched_pose_made_by_fk_is_solved(theta1: float) -> None:
    p2 = robolang.robot("planar2")
    q = np.array([theta1, 0.0])
    t = p2.fk(q)
    res = p2.ik(t, near=q)
    assert res.status in (IKStatus.OK, IKStatus.SINGULAR), res.message
    assert res.q is not None
    assert_pose_close(p2.fk(res.q), t, 1e-9)


@pytest.mark.parametrize("name", MODELS)
@settings(max_examples=40)
@given(data=st.data())
def test_original_q_is_among_the_solutions(name: str, data: st.DataObject) -> None:
    arm = robolang.robot(name)
    q = data.draw(joint_vectors(arm, MARGIN), label="q")
    assume(regular(arm, q))
    sols = solutions_of(arm, arm.fk(q))
    gaps = [float(np.max(wrapped_diff(arm, s.q, q))) for s in sols]
    assert min(gaps) < 1e-7, f"q not among the solutions; closest differs by {min(gaps):.3g}"
    # and that solution is flagged as within the limits (q is)
    assert sols[int(np.argmin(gaps))].within_limits


@pytest.mark.parametrize("name", MODELS)
@settings(max_examples=40)
@given(data=st.data())
def test_ik_with_config_and_near_returns_q(name: str, data: st.DataObject) -> None:
    arm = robolang.robot(name)
    q = data.draw(joint_vectors(arm, MARGIN), label="q")
    assume(regular(arm, q))
    t = arm.fk(q)
    cfg = arm.config_of(q)
    res = arm.ik(t, cfg, near=q)
    assert res.status is IKStatus.OK, res.message
    assert res.success
    assert res.q is not None
    np.testing.assert_allclose(res.q, q, rtol=0, atol=1e-7)
    assert res.config == cfg
    assert arm.config_of(res.q) == cfg  # the indicators round-trip
    assert_pose_close(arm.fk(res.q), t, 1e-9)


@pytest.mark.parametrize("name", ["puma560", "stanford", "rs1", "planar2"])
@settings(max_examples=30)
@given(data=st.data())
def test_each_solution_has_the_indicators_it_is_labelled_with(name: str, data: st.DataObject) -> None:
    arm = robolang.robot(name)
    q = data.draw(joint_vectors(arm, MARGIN), label="q")
    assume(regular(arm, q))
    sols = solutions_of(arm, arm.fk(q))
    for s in sols:
        if regular(arm, s.q):
            assert arm.config_of(s.q) == s.config
    # the branches carry distinct labels
    assert len({s.config for s in sols}) == len(sols)


# ------------------------------------------------------------------------------ 2. selection


@settings(max_examples=60)
@given(q=joint_vectors(PUMA, MARGIN), near=joint_vectors(PUMA, 0.0))
def test_puma_chooses_the_solution_nearest_to_near(q: np.ndarray, near: np.ndarray) -> None:
    assume(regular(PUMA, q))
    t = PUMA.fk(q)
    res = PUMA.ik(t, near=near)
    assert res.status is IKStatus.OK, res.message
    assert res.q is not None
    assert not PUMA.limit_violations(res.q)
    assert_pose_close(PUMA.fk(res.q), t, 1e-9)
    # independent of the solver's wrapping: best 2π-equivalent within range of every branch
    best = min(nearest_equivalent_distance(PUMA, s.q, near) for s in PUMA.ik_all(t)
               if s.within_limits)
    assert float(np.sum((res.q - near) ** 2)) <= best + 1e-9


@settings(max_examples=60)
@given(q=joint_vectors(PUMA, MARGIN),
       dq=st.lists(st.floats(-0.05, 0.05), min_size=6, max_size=6))
def test_puma_near_a_perturbed_q_returns_q(q: np.ndarray, dq: list[float]) -> None:
    assume(regular(PUMA, q))
    t = PUMA.fk(q)
    # stay where q is unambiguously the nearest branch: every other branch, even in its best
    # 2π-equivalent, is farther than twice the perturbation (|dq| ≤ 0.05·√6 < 0.125)
    others = [float(np.linalg.norm(wrapped_diff(PUMA, s.q, q))) for s in PUMA.ik_all(t)]
    others.sort()
    assume(others[1] > 0.25)
    res = PUMA.ik(t, near=q + np.array(dq))
    assert res.status is IKStatus.OK, res.message
    np.testing.assert_allclose(res.q, q, rtol=0, atol=1e-7)


@pytest.mark.parametrize(("q6", "near6", "expected6"), [
    (200, 190, 200),     # not the principal −160°
    (200, -170, -160),   # the other way round: −160° is the one near −170°
    (-250, -240, -250),
    (-250, 100, 110),
    (30, 250, 30),       # 390° is out of range: the in-range equivalent nearest to 250° is 30°
])
def test_puma_joint6_is_unwound_toward_near(q6: float, near6: float, expected6: float) -> None:
    q = np.array([0.3, -0.8, 2.5, 0.4, 0.5, q6 * DEG])
    near = q.copy()
    near[5] = near6 * DEG
    # q's own branch (without it a FLIP branch may be nearer: 30°/250° picks RIGHTY,ABOVE,FLIP)
    res = PUMA.ik(PUMA.fk(q), PUMA.config_of(q), near=near)
    assert res.status is IKStatus.OK, res.message
    assert res.q is not None
    assert res.q[5] == pytest.approx(expected6 * DEG, abs=1e-9)
    np.testing.assert_allclose(res.q[:5], q[:5], rtol=0, atol=1e-9)


def test_puma_config_restricts_the_choice() -> None:
    q = np.array([0.3, -0.8, 2.5, 0.4, 0.5, 0.2])
    t = PUMA.fk(q)
    for s in PUMA.ik_all(t):
        if not s.within_limits:
            continue
        res = PUMA.ik(t, s.config, near=q)
        assert res.config == s.config
        assert PUMA.config_of(res.q) == s.config
        assert_pose_close(PUMA.fk(res.q), t, 1e-9)


# ------------------------------------------------------------------------------ 3. batched


@settings(max_examples=30)
@given(qs=st.lists(joint_vectors(PUMA, MARGIN), min_size=1, max_size=12))
def test_puma_batched_ik_all(qs: list[np.ndarray]) -> None:
    q_in = np.array(qs)
    ts = PUMA.fk(q_in)
    q, valid = PUMA.ik_all(ts)
    n = len(qs)
    assert q.shape == (n, 8, 6)
    assert valid.shape == (n, 8)
    assert valid.dtype == bool
    assert valid.any(axis=1).all()
    # every valid solution reproduces its pose and is within the limits
    got = PUMA.fk(q.reshape(-1, 6)).reshape(n, 8, 4, 4)
    err = np.max(np.abs(got - ts[:, None]), axis=(2, 3))
    assert np.max(np.where(valid, err, 0.0)) < 1e-9
    inside = (q >= PUMA.lower - 1e-9) & (q <= PUMA.upper + 1e-9)
    assert inside.all(axis=-1)[valid].all()
    # the original q (modulo 2π) is among the valid ones, regular poses only
    gap = np.max(wrapped_diff(PUMA, q, q_in[:, None, :]), axis=-1)  # (n, 8)
    found = np.any(valid & (gap < 1e-7), axis=1)
    keep = np.array([regular(PUMA, x) for x in q_in])
    assert found[keep].all()


def _batch_vs_single(ts: np.ndarray) -> None:
    """Batched ``ik_all`` equals the single-pose one (pure-Python PUMA path) pose by pose, to 1e-12.

    Every joint, θ4 and θ6 near the wrist singularity included (the two paths build ³R₆ bit for
    bit alike), and every branch: a joint exactly π from the reference the wrapping goes toward
    (a tie) comes out on the same side from both.
    """
    qb, valid = PUMA.ik_all(ts)
    for i, t in enumerate(ts):
        single = PUMA.ik_all(t)
        assert [s.config for s in single] == list(
            ArmConfig(a, e, w) for a in Arm for e in Elbow for w in Wrist)
        qs = np.array([s.q for s in single])
        ok = np.array([s.within_limits for s in single])
        np.testing.assert_array_equal(ok, valid[i])
        # same branch order (PUMA_CONFIGS), wrapped the same way (toward the ready posture)
        diff = np.abs(qs - qb[i])
        assert np.all(diff <= 1e-12), f"single − batched:\n{qs - qb[i]}"
        # and the recomposed poses agree (positions and rotations)
        assert_pose_close(PUMA.fk(qs), PUMA.fk(qb[i]), 1e-12)


@settings(max_examples=40)
@given(qs=st.lists(joint_vectors(PUMA, MARGIN), min_size=1, max_size=8))
def test_puma_batched_equals_single_pose_solver(qs: list[np.ndarray]) -> None:
    _batch_vs_single(PUMA.fk(np.array(qs)))


def test_puma_batched_equals_single_pose_solver_at_the_wrist_threshold() -> None:
    # |sin θ5| = 1e-9, the old threshold: one path used to take the singular branch (θ4 = 0) and
    # the other the regular one, 2.4e-7 apart (found by Hypothesis)
    q = np.array([-2.75, 0.0, 0.55859375, 0.0, 1e-9, 0.0])
    _batch_vs_single(PUMA.fk(q)[None])


def test_puma_batched_equals_single_pose_solver_at_a_wrapping_tie() -> None:
    # q6 = 0 with θ5 < 0: the NOFLIP branch has θ6 = 0 + π, exactly π from the ready posture's
    # θ6 = 0; it used to come out +π from one path and −π from the other (found by Hypothesis)
    ts = PUMA.fk(np.array([[0.0, -2.0, 0.0, 2.5, -1.0, 0.0]]))
    _batch_vs_single(ts)
    noflip = PUMA.ik_all(ts[0])[0]  # q is RIGHTY,ABOVE,FLIP; this is its NOFLIP twin
    assert noflip.config == ArmConfig(Arm.RIGHTY, Elbow.ABOVE, Wrist.NOFLIP)
    assert noflip.within_limits
    assert noflip.q[5] == pytest.approx(math.pi, abs=1e-12)  # a tie goes to ref + π


@pytest.mark.parametrize(("q6", "near6", "expected6"), [
    (200, 20, 200),     # 200° and −160° are both 180° from near: the one above near
    (-160, 20, 200),    # the same pose given the other way round: the same answer
    (100, -80, 100),
    (-260, -80, 100),
])
def test_puma_wrapping_tie_goes_to_the_side_above_near(q6: float, near6: float, expected6: float) -> None:
    q = np.array([0.3, -0.8, 2.5, 0.4, 0.5, q6 * DEG])
    near = q.copy()
    near[5] = near6 * DEG
    res = PUMA.ik(PUMA.fk(q), PUMA.config_of(q), near=near)
    assert res.status is IKStatus.OK, res.message
    assert res.q is not None
    assert res.q[5] == pytest.approx(expected6 * DEG, abs=1e-9)
    q_all, valid = solve_all_batch(PUMA, PUMA.fk(q)[None], near)
    k = PUMA_CONFIGS.index(PUMA.config_of(q))
    assert valid[0, k]
    assert q_all[0, k, 5] == pytest.approx(expected6 * DEG, abs=1e-9)


@pytest.mark.parametrize("q_deg", [
    [0, -45, 180, 0, 45, 0],            # ready
    [0, -135, 180, 0, 45, 0],           # park
    [90, 0, 90, 0, 0, 0],               # figure: wrist and elbow singular
    [0, 0, 0, 0, 0, 0],                 # zero: wrist singular
    [20, -60, 120, 30, 0, 40],          # wrist singular, θ5 = 0
    [20, -60, 120, 30, 1e-8, 40],       # wrist almost singular
    [20, -60, GEOM.gamma / DEG, 30, 50, 40],  # elbow singular (stretched)
])
def test_puma_batched_equals_single_pose_solver_at_special_poses(q_deg: list[float]) -> None:
    q = np.array(q_deg) * DEG
    _batch_vs_single(PUMA.fk(q)[None])


# ------------------------------------------------------------------------------ near-singular bands


@settings(max_examples=60)
@given(q=joint_vectors(PUMA, MARGIN), s5=band, upside=st.booleans(), near=joint_vectors(PUMA, 0.0))
def test_puma_inside_the_wrist_band(q: np.ndarray, s5: float, upside: bool, near: np.ndarray) -> None:
    """|sin θ5| in [1e-12, 1e-6], cos θ5 > 0 or < 0: FK(IK(T)) = T to 1e-12 and single = batched."""
    q = q.copy()
    q[4] = math.copysign(math.pi, s5) - s5 if upside else s5  # θ5 = ±π ∓ ε: FK ignores the range
    t = PUMA.fk(q)
    assert_ik_all_reproduces(PUMA, t)
    _batch_vs_single(t[None])
    for ref in (q, near):
        res = PUMA.ik(t, near=ref)
        if res.q is not None:  # θ5 ≈ ±π is outside joint 5's range: possibly no valid solution
            assert_pose_close(PUMA.fk(res.q), t, 1e-12)
    if not upside:  # q itself is valid: the nearest solution is q, θ4 + θ6 to 1e-12
        res = PUMA.ik(t, PUMA.config_of(q), near=q)
        assert res.status is IKStatus.SINGULAR, res.message
        assert res.q is not None
        np.testing.assert_allclose(res.q[[0, 1, 2, 4]], q[[0, 1, 2, 4]], rtol=0, atol=1e-9)
        assert angle_gap(res.q[3] + res.q[5], q[3] + q[5]) < 1e-9


@settings(max_examples=40)
@given(qs=st.lists(st.tuples(joint_vectors(PUMA, MARGIN), band), min_size=2, max_size=8))
def test_puma_batched_equals_single_pose_solver_inside_the_wrist_band(
        qs: list[tuple[np.ndarray, float]]) -> None:
    q = np.array([x for x, _ in qs])
    q[:, 4] = [s5 for _, s5 in qs]
    _batch_vs_single(PUMA.fk(q))


@pytest.mark.parametrize("name", ["stanford", "rs1"])
@settings(max_examples=40)
@given(data=st.data(), s5=band)
def test_inside_the_wrist_band(name: str, data: st.DataObject, s5: float) -> None:
    arm = robolang.robot(name)
    q = data.draw(joint_vectors(arm, MARGIN), label="q")
    q[4] = s5
    t = arm.fk(q)
    assert_ik_all_reproduces(arm, t)
    res = arm.ik(t, near=q)
    assert res.status is IKStatus.SINGULAR, res.message
    assert res.q is not None
    assert_pose_close(arm.fk(res.q), t, 1e-12)


@settings(max_examples=60)
@given(q=joint_vectors(robolang.robot("stanford"), MARGIN), offset=band,
       s5=st.one_of(st.none(), band))
def test_stanford_inside_the_shoulder_band(q: np.ndarray, offset: float, s5: float | None) -> None:
    """The boom within [1e-12, 1e-6] m of the z0 axis, the wrist regular or in its band too."""
    arm = robolang.robot("stanford")
    q = q.copy()
    q[1] = math.asin(offset / q[2])  # r = d3·sin θ2 = offset
    if s5 is not None:
        q[4] = s5
    t = arm.fk(q)
    assert_ik_all_reproduces(arm, t)
    res = arm.ik(t, near=q)
    assert res.status is IKStatus.SINGULAR, res.message  # the shoulder, |r| < 1e-6
    assert res.q is not None
    assert_pose_close(arm.fk(res.q), t, 1e-12)
    assert res.q[2] == pytest.approx(q[2], abs=1e-12)  # d3 is well conditioned


def test_exactly_singular_wrist_keeps_theta4_and_near_it_the_exact_one_is_returned() -> None:
    q = np.array([0.3, -0.8, 2.5, 0.4, 0.0, 0.2])
    near = q.copy()
    near[3] = 1.0
    res = PUMA.ik(PUMA.fk(q), near=near)
    assert res.q is not None
    assert res.q[3] == pytest.approx(1.0, abs=1e-12)  # θ5 = 0: θ4 kept where it is
    # |sin θ5| = 1e-11 ≫ WRIST_EPS: the one θ4 that reproduces the pose, whatever near says
    q[4] = 1e-11
    assert 1e-11 > 10 * WRIST_EPS
    res = PUMA.ik(PUMA.fk(q), near=near)
    assert res.status is IKStatus.SINGULAR and res.q is not None
    assert_pose_close(PUMA.fk(res.q), PUMA.fk(q), 1e-12)
    assert angle_gap(res.q[3], 0.4) < 1e-3  # ill-conditioned (~1e-16/1e-11)


# ------------------------------------------------------------------------------ 4. reasons


def test_puma_unreachable_far_target() -> None:
    res = PUMA.ik(translation(2.0, 0.0, 0.0))
    assert res.status is IKStatus.UNREACHABLE
    assert res.q is None
    assert not res.success
    assert "from the shoulder, reach is" in res.message
    assert f"reach is {(GEOM.a2 + GEOM.forearm) * 1e3:.0f} mm" in res.message


def test_puma_batched_unreachable_is_not_valid() -> None:
    ts = np.stack([translation(2.0, 0.0, 0.0), PUMA.fk(PUMA.posture("ready"))])
    _, valid = PUMA.ik_all(ts)
    assert not valid[0].any()
    assert valid[1].any()


def test_planar2_unreachable_beyond_reach() -> None:
    p2 = robolang.robot("planar2")
    res = p2.ik(translation(0.9, 0.0, 0.0), position_only=True)
    assert res.status is IKStatus.UNREACHABLE
    assert res.q is None
    assert "reach is 800 mm" in res.message


JOINT_LIMIT_Q = [1.0, -1.5, 0.5, 1.2, -0.7, 3.0]  # 6 of its 8 solutions are outside the limits


@pytest.mark.parametrize("q", [JOINT_LIMIT_Q, [0.0, -0.8, 3.0, 0.2, 0.6, 0.1]])
def test_joint_limit_names_the_joint_and_its_range(q: list[float]) -> None:
    t = PUMA.fk(q)
    outside = [s for s in PUMA.ik_all(t) if not s.within_limits]
    assert outside
    sol = outside[0]
    bad = [i for i, j in enumerate(PUMA.joints)
           if not any(j.lower <= sol.q[i] + 2 * np.pi * k <= j.upper for k in range(-2, 3))]
    assert bad, "the solution flagged outside the limits violates one"
    res = PUMA.ik(t, sol.config)
    assert res.status is IKStatus.JOINT_LIMIT
    assert res.q is None
    for i in bad:
        j = PUMA.joints[i]
        assert f"joint {i + 1}" in res.message
        assert f"{j.lower / DEG:g}…{j.upper / DEG:g}°" in res.message
    assert str(sol.config) in res.message


def test_joint_limit_specific_case() -> None:
    t = PUMA.fk(JOINT_LIMIT_Q)
    cfg = ArmConfig(Arm.LEFTY, Elbow.ABOVE, Wrist.NOFLIP)  # θ1 ≈ −169.5°, the rest in range
    (sol,) = [s for s in PUMA.ik_all(t) if s.config == cfg]
    assert not sol.within_limits
    res = PUMA.ik(t, cfg)
    assert res.status is IKStatus.JOINT_LIMIT
    assert "joint 1" in res.message and "-160…160°" in res.message
    assert "-169.5°" in res.message
    assert "joint 4" not in res.message  # θ4 = −81.2° is fine


def test_puma_wrist_singular() -> None:
    q = np.array([0.3, -0.8, 2.5, 0.4, 0.0, 0.2])
    t = PUMA.fk(q)
    near = q.copy()
    near[3] = 1.0  # θ4 elsewhere: only θ4 + θ6 is defined
    res = PUMA.ik(t, near=near)
    assert res.status is IKStatus.SINGULAR
    assert not res.success
    assert "wrist" in res.message
    assert res.q is not None
    assert_pose_close(PUMA.fk(res.q), t, 1e-9)
    assert res.q[3] == pytest.approx(1.0, abs=1e-12)  # θ4 kept where it is
    assert res.q[3] + res.q[5] == pytest.approx(q[3] + q[5], abs=1e-9)


def test_planar2_degenerate_at_the_origin() -> None:
    p2 = robolang.robot("planar2")
    near = np.array([0.7, 2.0])
    res = p2.ik(np.eye(4), near=near, position_only=True)
    assert res.status is IKStatus.DEGENERATE
    assert res.q is not None
    assert res.q[0] == pytest.approx(0.7, abs=1e-12)  # near's θ1 kept
    assert abs(res.q[1]) == pytest.approx(math.pi, abs=1e-9)
    np.testing.assert_allclose(p2.fk(res.q)[:3, 3], 0.0, atol=1e-12)


@pytest.mark.parametrize("theta1", [0.3, -2.0, math.pi])
def test_planar2_full_pose_at_the_origin_is_reachable(theta1: float) -> None:
    p2 = robolang.robot("planar2")
    q = np.array([theta1, math.pi])
    t = p2.fk(q)  # at the origin; orientation R_z(θ1 + π) pins θ1
    res = p2.ik(t, near=np.array([0.7, 2.0]))
    assert res.status is not IKStatus.UNREACHABLE, res.message
    assert res.q is not None
    assert_pose_close(p2.fk(res.q), t, 1e-9)


def test_cylindrical_orientation_unreachable_but_position_only_succeeds() -> None:
    cy = robolang.robot("cylindrical")
    q = np.array([0.4, 0.3, 0.5])
    t = cy.fk(q) @ t_rot_x(0.3)  # same position, an orientation the RPP arm cannot take
    res = cy.ik(t)
    assert res.status is IKStatus.UNREACHABLE
    assert res.q is None
    assert "orientation" in res.message
    res = cy.ik(t, position_only=True)
    assert res.status is IKStatus.OK, res.message
    np.testing.assert_allclose(res.q, q, rtol=0, atol=1e-12)
    np.testing.assert_allclose(cy.fk(res.q)[:3, 3], t[:3, 3], rtol=0, atol=1e-12)


# ------------------------------------------------------------------------------ 5. numeric


@settings(max_examples=20)
@given(q=joint_vectors(PUMA, MARGIN),
       noise=st.lists(st.floats(-0.1, 0.1), min_size=6, max_size=6))
def test_numeric_solver_agrees_with_closed_form(q: np.ndarray, noise: list[float]) -> None:
    assume(regular(PUMA, q, eps=0.05))
    t = PUMA.fk(q)
    res = solve_numeric(PUMA, t, q + np.array(noise))
    assert res.converged
    assert res.residual < 1e-10
    assert not PUMA.limit_violations(res.q)
    assert_pose_close(PUMA.fk(res.q), t, 1e-9)
    gaps = [float(np.max(wrapped_diff(PUMA, s.q, res.q))) for s in PUMA.ik_all(t)]
    assert min(gaps) < 1e-7


def test_numeric_solver_does_not_converge_out_of_reach() -> None:
    res = solve_numeric(PUMA, translation(2.0, 0.0, 0.0), PUMA.posture("ready"))
    assert not res.converged
    assert res.residual > 1e-3  # the target is more than a metre beyond the reach


def test_puma_position_only_out_of_reach_is_not_converged() -> None:
    res = PUMA.ik(translation(2.0, 0.0, 0.0), position_only=True)
    assert res.status is IKStatus.NOT_CONVERGED
    assert res.q is None
    assert "did not converge" in res.message


# ------------------------------------------------------------------------------ 6. indicators


def test_parse_config() -> None:
    assert ArmConfig.parse("lefty, above,NOFLIP") == ArmConfig(Arm.LEFTY, Elbow.ABOVE, Wrist.NOFLIP)
    assert ArmConfig.parse("flip") == ArmConfig(None, None, Wrist.FLIP)
    assert ArmConfig.parse("") == ArmConfig()
    assert str(ArmConfig.parse("below righty")) == "RIGHTY,BELOW"


def test_parse_config_unknown_word() -> None:
    with pytest.raises(ValueError, match="SIDEWAYS"):
        ArmConfig.parse("LEFTY,SIDEWAYS")


@pytest.mark.parametrize(("name", "config", "word"), [
    ("rs1", ArmConfig(elbow=Elbow.ABOVE), "ELBOW"),
    ("rs1", ArmConfig(arm=Arm.LEFTY), "ARM"),
    ("stanford", ArmConfig(elbow=Elbow.BELOW), "ELBOW"),
    ("planar2", ArmConfig(wrist=Wrist.FLIP), "WRIST"),
])
def test_requesting_a_missing_indicator_raises(name: str, config: ArmConfig, word: str) -> None:
    arm = robolang.robot(name)
    t = arm.fk(arm.posture("ready"))
    with pytest.raises(ValueError, match=word):
        arm.ik(t, config)
