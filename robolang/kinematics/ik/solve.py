"""Inverse-kinematics policy: candidates → 2π wrapping → joint limits → selection → reasons.

Selection policy (no indicators given): among the solutions within the joint limits, the
one nearest to the current configuration ``near``, each revolute joint taken as the
2π-equivalent angle within its range nearest to ``near`` (so a program never flips the wrist
or unwinds joint 6 by surprise). With indicators, only matching solutions are considered.
Without ``near`` the robot's ``ready`` posture stands in for the current configuration.
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass
from itertools import repeat
from typing import TYPE_CHECKING

import numpy as np

from robolang.kinematics.ik import closed_form as cf
from robolang.kinematics.ik.puma_fast import PumaKernel, puma_solve
from robolang.kinematics.ik.types import ArmConfig, IKResult, IKSolution, IKStatus
from robolang.kinematics.ik.wrap import LIMIT_EPS, TWO_PI, JointWrap, joint_wraps
from robolang.spatial.homogeneous import rigid_inverse
from robolang.spatial.types import FloatArray
from robolang.spatial.validate import require_rigid_transform

if TYPE_CHECKING:
    from robolang.kinematics.robot import Robot

SINGULAR_EPS = 1e-6
#: Batched IK works through this many poses at a time: the temporaries of a chunk stay in the
#: processor's cache, and the (N, 8, 6) result's scattered writes too (at 10⁵ poses 1.8 times
#: as fast as in one piece; 4096 and 32768 are slower).
BATCH_CHUNK = 8192
#: A closed-form solution of a robot with fewer than 6 joints must reproduce the pose to this.
POSE_TOL = 1e-9


# ------------------------------------------------------------------------------ helpers


def to_frame0_flange(robot: Robot, t: FloatArray) -> FloatArray:
    """World ← tool poses (…, 4, 4) to frame 0 ← flange, the solvers' input."""
    out = t
    base, tool = robot.base_or_none(), robot.tool_or_none()
    if base is not None:
        out = rigid_inverse(base) @ out
    if tool is not None:
        out = out @ rigid_inverse(tool)
    return out


def _wrap_one(x: float, lo: float, hi: float, ref: float) -> float | None:
    k_min = math.ceil((lo - LIMIT_EPS - x) / TWO_PI)
    k_max = math.floor((hi + LIMIT_EPS - x) / TWO_PI)
    if k_min > k_max:
        return None
    k = min(max(round((ref + cf.TIE_BIAS - x) / TWO_PI), k_min), k_max)  # a tie: ref + π
    return x + TWO_PI * k


def _wraps(robot: Robot) -> tuple[JointWrap, ...]:
    """Each joint's wrapping rule (:mod:`robolang.kinematics.ik.wrap`), computed once."""
    cached: tuple[JointWrap, ...] | None = robot._cache.get("wraps")
    if cached is None:
        cached = robot._cache["wraps"] = joint_wraps(robot.joints)
    return cached


def _wrap_all(q: tuple[float, ...] | list[float], wraps: tuple[JointWrap, ...],
              ref: list[float]) -> tuple[list[float], bool, float]:
    """Principal angles wrapped into range nearest ``ref``: (values, all inside, distance²)."""
    out = []
    inside = True
    dist = 0.0
    for x, rule, r in zip(q, wraps, ref, strict=True):
        v, ok = rule.wrap(x, r)
        inside = inside and ok
        out.append(v)
        dist += (v - r) * (v - r)
    return out, inside, dist


def _rigid_rows(t: FloatArray) -> list[list[float]] | None:
    """``t.tolist()`` when ``t`` is a rigid transform to 1e-6 (a pure-float test), else None.

    The test of ``require_rigid_transform``: finite, |RᵀR − I| ≤ 1e-6 entry by entry,
    det R > 0 (not a reflection), bottom row 0 0 0 1. None only means "not shown rigid here":
    the caller then validates properly (so huge finite entries, which make the finiteness sum
    overflow, are merely slower).
    """
    if t.shape != (4, 4):
        return None
    m = t.tolist()
    if m[3] != [0.0, 0.0, 0.0, 1.0]:
        return None
    (a, b, c, x), (d, e, f, y), (g, h, k, z) = m[0], m[1], m[2]
    if not math.isfinite(a + b + c + d + e + f + g + h + k + x + y + z):
        return None
    tol = 1e-6
    if not (-tol <= a * a + d * d + g * g - 1.0 <= tol and -tol <= b * b + e * e + h * h - 1.0 <= tol
            and -tol <= c * c + f * f + k * k - 1.0 <= tol and -tol <= a * b + d * e + g * h <= tol
            and -tol <= a * c + d * f + g * k <= tol and -tol <= b * c + e * f + h * k <= tol):
        return None
    # orthonormal to 1e-6, det R is ±1 to 1e-5: its sign tells a rotation from a reflection
    return m if c * (d * h - g * e) + f * (g * b - a * h) + k * (a * e - d * b) > 0 else None


# ------------------------------------------------------------------------------ candidates


def _closed_form(robot: Robot) -> cf.ClosedForm | None:
    """The robot's closed-form solver (built and cached once), or ``None``: numeric."""
    if "ik" not in robot._cache:
        try:
            robot._cache["ik"] = cf.closed_form_for(robot.ik_solver, robot.rows)
        except cf.StructureError:
            robot._cache["ik"] = None  # the table does not fit the closed form: numeric
    found: cf.ClosedForm | None = robot._cache["ik"]
    return found


def _solver(robot: Robot) -> str:
    """The kind of closed-form solver that applies, or ``numeric``."""
    closed = _closed_form(robot)
    return "numeric" if closed is None else closed.kind


def _puma(robot: Robot) -> cf.PumaGeometry:
    closed = _closed_form(robot)
    assert closed is not None and closed.puma is not None
    return closed.puma


def candidates_batch(robot: Robot, tf: FloatArray) -> cf.Candidates:
    """All closed-form branches for flange poses (N, 4, 4) in frame 0."""
    closed = _closed_form(robot)
    if closed is None:
        raise ValueError(f"{robot.name} has no closed-form IK; use Robot.ik (numeric)")
    return closed.batch(tf)


def config_of(robot: Robot, q: FloatArray) -> ArmConfig:
    """The configuration indicators of joint vector ``q``."""
    closed = _closed_form(robot)
    return ArmConfig() if closed is None else closed.config_of(q)


def _single_candidates(robot: Robot, tf: FloatArray) -> tuple[list[tuple[float, ...]], bool,
                                                              tuple[ArmConfig, ...]]:
    c = candidates_batch(robot, tf[None])
    return [tuple(q) for q in c.q[0].tolist()], bool(c.exists[0].any()), c.configs


# ------------------------------------------------------------------------------ messages


def _fmt_joint(robot: Robot, index: int, value: float) -> str:
    j = robot.joints[index]
    return f"{value * j.display_scale:.1f}{'°' if j.unit == 'deg' else ' mm'}"


def _fmt_range(robot: Robot, index: int) -> str:
    j = robot.joints[index]
    unit = "°" if j.unit == "deg" else " mm"
    return f"{j.lower * j.display_scale:g}…{j.upper * j.display_scale:g}{unit}"


def _unreachable_message(robot: Robot, tf: FloatArray) -> str:
    solver = _solver(robot)
    if solver == "puma560":
        g = _puma(robot)
        pw = tf[:3, 3] - g.d6 * tf[:3, 2]
        rho2 = pw[0] ** 2 + pw[1] ** 2 - g.d2**2
        if rho2 < 0:
            return (f"the wrist centre is {math.hypot(pw[0], pw[1]) * 1e3:.1f} mm from the z0 axis, "
                    f"inside the shoulder offset d2 = {g.d2 * 1e3:.2f} mm")
        dist = math.sqrt(rho2 + (pw[2] - g.d1) ** 2)
        far, near = g.a2 + g.forearm, abs(g.a2 - g.forearm)
        if dist > far:
            return (f"target is {dist * 1e3:.0f} mm from the shoulder, reach is {far * 1e3:.0f} mm "
                    "(distances of the wrist centre)")
        return (f"target is {dist * 1e3:.1f} mm from the shoulder, closer than the minimum "
                f"{near * 1e3:.1f} mm (distances of the wrist centre)")
    if solver == "stanford":
        d2 = robot.rows[1].d
        pw = tf[:3, 3] - robot.rows[5].d * tf[:3, 2]
        return (f"the wrist centre is {math.hypot(pw[0], pw[1]) * 1e3:.1f} mm from the z0 axis, "
                f"inside the shoulder offset d2 = {d2 * 1e3:.1f} mm")
    if solver == "planar2":
        l1, l2 = robot.rows[0].a, robot.rows[1].a
        dist = math.hypot(tf[0, 3], tf[1, 3])
        if dist > l1 + l2:
            return f"target is {dist * 1e3:.0f} mm from the shoulder, reach is {(l1 + l2) * 1e3:.0f} mm"
        return (f"target is {dist * 1e3:.1f} mm from the shoulder, closer than the minimum "
                f"{abs(l1 - l2) * 1e3:.1f} mm")
    return "no solution exists for this pose"


def _singularities(robot: Robot, q: FloatArray) -> list[str]:
    solver = _solver(robot)
    found = []
    if solver in ("puma560", "stanford", "cartesian") and abs(math.sin(q[4])) < SINGULAR_EPS:
        found.append("wrist (θ5 = 0: joints 4 and 6 aligned, only θ4 + θ6 is defined)")
    if solver == "puma560":
        g = _puma(robot)
        r = g.a2 * math.cos(q[1]) + g.a3 * math.cos(q[1] + q[2]) + g.d4 * math.sin(q[1] + q[2])
        if abs(r) < SINGULAR_EPS:
            found.append("shoulder (the wrist centre on the cylinder of radius d2 about z0)")
        if abs(math.sin(q[2] - g.gamma)) < SINGULAR_EPS:
            found.append("elbow (the arm fully stretched or folded)")
    if solver == "stanford" and abs(q[2] * math.sin(q[1])) < SINGULAR_EPS:
        found.append("shoulder (the boom along z0)")
    if solver == "planar2" and abs(math.sin(q[1])) < SINGULAR_EPS:
        found.append("elbow (the arm fully stretched or folded)")
    return found


# ------------------------------------------------------------------------------ solving


def _default_near(robot: Robot) -> FloatArray:
    return robot.posture("ready") if "ready" in robot.postures else robot.posture("zero")


def _check_config(robot: Robot, config: ArmConfig) -> None:
    available = config_of(robot, _default_near(robot))
    for word, have, name in ((config.arm, available.arm, "ARM (RIGHTY/LEFTY)"),
                             (config.elbow, available.elbow, "ELBOW (ABOVE/BELOW)"),
                             (config.wrist, available.wrist, "WRIST (NOFLIP/FLIP)")):
        if word is not None and have is None:
            raise ValueError(f"{robot.name} has no {name} indicator")


def _check_near(robot: Robot, near: FloatArray | None) -> FloatArray:
    """``near`` as a float array of one value per joint (default: the ready posture)."""
    ref = _default_near(robot) if near is None else np.asarray(near, dtype=np.float64)
    if ref.shape != (robot.dof,):
        raise ValueError(f"near must have {robot.dof} joint values, got shape {ref.shape}")
    return ref


def solve(robot: Robot, target: FloatArray, config: ArmConfig | None = None,
          near: FloatArray | None = None, position_only: bool = False) -> IKResult:
    """Inverse kinematics of one world ← tool pose; see the module docstring."""
    t = np.asarray(target, dtype=np.float64)
    rows = _rigid_rows(t)
    if rows is None:
        t = require_rigid_transform(t)  # raises with the reason (or passes a looser matrix)
    fast = _puma_path(robot)
    if fast is not None and not position_only:
        return _solve_puma(robot, fast, t, rows, near, config)
    ref = _check_near(robot, near)
    if config is not None:
        _check_config(robot, config)
    solver = _solver(robot)
    if solver == "numeric" or (position_only and robot.dof >= 6):
        return _solve_numeric(robot, t, ref, position_only)
    tf = to_frame0_flange(robot, t)
    if solver == "planar2" and not position_only:
        q_pose = cf.planar2_full_pose(robot.rows, tf)
        raw: list[tuple[float, ...]] = [tuple(q_pose.tolist())]
        configs: tuple[ArmConfig, ...] = (cf.planar2_config_of(q_pose),)
        exists = True
    else:
        raw, exists, configs = _single_candidates(robot, tf)
    if not exists:
        return IKResult(IKStatus.UNREACHABLE, None, None, _unreachable_message(robot, tf))
    if robot.dof < 6:
        # an arm with fewer joints reaches a pose only if it lies on its sub-manifold:
        # keep the branches that reproduce it (the solvers use the position alone)
        mismatch = [_pose_mismatch(robot, t, np.array(q), position_only) for q in raw]
        keep = [k for k, m in enumerate(mismatch) if m is None]
        if not keep:
            return IKResult(IKStatus.UNREACHABLE, None, None, str(mismatch[0]))
        raw = [raw[k] for k in keep]
        configs = tuple(configs[k] for k in keep)
    wraps = _wraps(robot)
    ref_list = ref.tolist()
    sols: list[IKSolution] = []
    wrapped_all: list[tuple[FloatArray, ArmConfig, bool, float]] = []
    for q, cfg in zip(raw, configs, strict=True):
        values, inside, dist = _wrap_all(q, wraps, ref_list)
        wq = np.array(values)
        sols.append(IKSolution(wq, cfg, inside))
        wrapped_all.append((wq, cfg, inside, dist))
    return _select(robot, tf, ref, config, sols, wrapped_all, position_only)


# ------------------------------------------------------------------------------ the PUMA's fast path


@dataclass(frozen=True, slots=True)
class _PumaPath:
    """What one PUMA pose needs besides the pose, computed once per robot."""

    kernel: PumaKernel
    ready: FloatArray  # the default ``near``
    ready_list: list[float]
    plain: bool  # no base and no tool: the pose is the solvers' frame-0 flange pose
    #: Per requested configuration, the branches (of PUMA_CONFIGS) it admits.
    picks: dict[ArmConfig | None, tuple[bool, ...]]


def _puma_path(robot: Robot) -> _PumaPath | None:
    """The robot's PUMA fast path (cached), or None when its solver is another one."""
    cache = robot._cache
    if "puma_path" in cache:
        found: _PumaPath | None = cache["puma_path"]
        return found
    closed = _closed_form(robot)
    path = None
    if closed is not None and closed.puma is not None:
        ready = _default_near(robot)
        path = _PumaPath(PumaKernel(closed.puma, _wraps(robot)), ready, ready.tolist(),
                         robot.base_or_none() is None and robot.tool_or_none() is None,
                         {None: (True,) * len(cf.PUMA_CONFIGS)})
    cache["puma_path"] = path
    return path


def _pick(path: _PumaPath, config: ArmConfig | None) -> tuple[bool, ...]:
    found = path.picks.get(config)
    if found is None:
        assert config is not None
        found = path.picks[config] = tuple(config.matches(c) for c in cf.PUMA_CONFIGS)
    return found


def _puma_pose(robot: Robot, path: _PumaPath, t: FloatArray,
               rows: list[list[float]] | None) -> tuple[FloatArray, list[list[float]]]:
    """The frame-0 flange pose of world ← tool ``t``: as an array and as nested lists.

    ``rows`` is ``t.tolist()`` if the caller has it (used when there is no base or tool).
    """
    if rows is not None and path.plain:
        return t, rows
    tf = to_frame0_flange(robot, t)
    return tf, tf.tolist()


_new_tuple = tuple.__new__
_pack48 = struct.Struct("48d").pack


def _puma_solutions(out: list[float], inside: list[bool]) -> list[IKSolution]:
    """The 8 solutions as records, their q rows of one (8, 6) array."""
    # packed and wrapped: half the time of np.array(out) (which inspects every element)
    q = np.frombuffer(bytearray(_pack48(*out))).reshape(8, 6)
    # tuple.__new__ straight: a NamedTuple's own __new__ is a Python-level function
    return list(map(_new_tuple, repeat(IKSolution, 8), zip(q, cf.PUMA_CONFIGS, inside, strict=True)))


def _solve_puma(robot: Robot, path: _PumaPath, t: FloatArray, rows: list[list[float]] | None,
                near: FloatArray | None, config: ArmConfig | None) -> IKResult:
    """:func:`solve` for a PUMA (no ``position_only``): one fused kernel, records made once."""
    if near is None:
        ref, ref_list = path.ready, path.ready_list
    else:
        ref = _check_near(robot, near)
        ref_list = ref.tolist()
    tf, m = _puma_pose(robot, path, t, rows)
    out, inside, exists, best, best_d = puma_solve(path.kernel, m, ref_list, _pick(path, config))
    if not exists:
        return IKResult(IKStatus.UNREACHABLE, None, None, _unreachable_message(robot, tf))
    if best < 0 or not math.isfinite(best_d):  # (a non-finite near makes every distance so)
        if not all(map(math.isfinite, ref_list)):
            raise ValueError(f"near must be finite joint values, not {', '.join(f'{v:g}' for v in ref)}")
        if best < 0:
            sols = _puma_solutions(out, inside)
            wrapped = [(s.q, s.config, s.within_limits, _distance(s.q, ref_list)) for s in sols]
            return _select(robot, tf, ref, config, sols, wrapped, False)
        raise ValueError(f"near ({', '.join(f'{v:g}' for v in ref)}) is too far from the joint "
                         "ranges to tell which solution is nearest")
    row = out[6 * best:6 * best + 6]
    cfg = cf.PUMA_CONFIGS[best]
    g = path.kernel.geometry
    t2, t3, t5 = row[1], row[2], row[4]
    if (abs(math.sin(t5)) < SINGULAR_EPS
            or abs(g.a2 * math.cos(t2) + g.a3 * math.cos(t2 + t3) + g.d4 * math.sin(t2 + t3)) < SINGULAR_EPS
            or abs(math.sin(t3 - g.gamma)) < SINGULAR_EPS):  # names the singularity
        return _finish(robot, tf, np.array(row), cfg, ref, tuple(_puma_solutions(out, inside)), False)
    return IKResult.deferred(IKStatus.OK, np.array(row), cfg, "",
                             lambda: tuple(_puma_solutions(out, inside)))


def _distance(q: FloatArray, ref: list[float]) -> float:
    return sum((float(v) - r) * (float(v) - r) for v, r in zip(q, ref, strict=True))


def solve_all(robot: Robot, target: FloatArray) -> list[IKSolution]:
    """Every closed-form solution of one pose, wrapped toward the ready posture (ik_all)."""
    t = np.asarray(target, dtype=np.float64)
    path = _puma_path(robot)
    if path is None:
        return list(solve(robot, t).solutions)
    rows = _rigid_rows(t)
    if rows is None:
        t = require_rigid_transform(t)
    _, m = _puma_pose(robot, path, t, rows)
    out, inside, exists, _, _ = puma_solve(path.kernel, m, path.ready_list, None)
    if not exists:
        return []
    return _puma_solutions(out, inside)


def _select(robot: Robot, tf: FloatArray, ref: FloatArray, config: ArmConfig | None,
            sols: list[IKSolution], wrapped_all: list[tuple[FloatArray, ArmConfig, bool, float]],
            position_only: bool) -> IKResult:
    """The solution the policy picks (see the module doc), or why there is none.

    Raises ValueError if ``ref`` (``near``) has a non-finite value, or values so large that
    the distances to it overflow: no solution is then nearer than another.
    """
    if not np.isfinite(ref).all():
        raise ValueError(f"near must be finite joint values, not {', '.join(f'{v:g}' for v in ref)}")
    wanted = [w for w in wrapped_all if config is None or config.matches(w[1])]
    ok = [w for w in wanted if w[2]]
    if not ok:
        return IKResult(IKStatus.JOINT_LIMIT, None, None,
                        _limit_message(robot, wanted, config, len(wrapped_all)), tuple(sols))
    if not all(math.isfinite(w[3]) for w in ok):
        raise ValueError(f"near ({', '.join(f'{v:g}' for v in ref)}) is too far from the joint "
                         "ranges to tell which solution is nearest")
    q_best, cfg_best, _, _ = min(ok, key=lambda w: w[3])
    return _finish(robot, tf, q_best, cfg_best, ref, tuple(sols), position_only)


def _pose_mismatch(robot: Robot, t: FloatArray, q: FloatArray, position_only: bool) -> str | None:
    got = robot.fk(q)
    perr = float(np.linalg.norm(got[:3, 3] - t[:3, 3]))
    if perr > POSE_TOL:
        return (f"the position cannot be reached: the closest point of this {robot.joint_types} "
                f"arm is {perr * 1e3:.1f} mm away (it moves in a plane)")
    rerr = float(np.max(np.abs(got[:3, :3] - t[:3, :3])))
    if not position_only and rerr > POSE_TOL:
        return (f"the orientation cannot be reached: a {robot.dof}-joint {robot.joint_types} arm "
                "fixes the tool's orientation by its position (ask for the position only)")
    return None


def _limit_message(robot: Robot, wanted: list[tuple[FloatArray, ArmConfig, bool, float]],
                   config: ArmConfig | None, total: int) -> str:
    if not wanted:
        return f"no solution has the configuration {config}"
    def violations(w: tuple[FloatArray, ArmConfig, bool, float]) -> int:
        return len(_joint_problems(robot, w[0]))

    first = min(wanted, key=lambda w: (violations(w), w[3]))
    problems = _joint_problems(robot, first[0])
    which = f"{config} " if config is not None and str(config) != "(none)" else ""
    others = len(wanted) - 1
    tail = f"; {others} other matching solution{'s' if others != 1 else ''} also rejected" \
        if others else ""
    if len(wanted) < total:
        tail += f" ({total - len(wanted)} solutions of other configurations not considered)"
    label = str(first[1]) if str(first[1]) != "(none)" else "the solution"
    return f"no {which}solution within the joint limits: {label}: " + "; ".join(problems) + tail


def _joint_problems(robot: Robot, q: FloatArray) -> list[str]:
    problems = []
    for i, j in enumerate(robot.joints):
        v = float(q[i])
        if robot.revolute[i]:
            if _wrap_one(v, j.lower, j.upper, 0.0) is None:
                problems.append(f"joint {i + 1} would reach {_fmt_joint(robot, i, v)}, "
                                f"range is {_fmt_range(robot, i)}")
        elif not (j.lower - LIMIT_EPS <= v <= j.upper + LIMIT_EPS):
            problems.append(f"joint {i + 1} would reach {_fmt_joint(robot, i, v)}, "
                            f"range is {_fmt_range(robot, i)}")
    return problems


def _finish(robot: Robot, tf: FloatArray, q: FloatArray, cfg: ArmConfig, ref: FloatArray,
            sols: tuple[IKSolution, ...], position_only: bool) -> IKResult:
    q = q.copy()
    found = _singularities(robot, q)
    solver = _solver(robot)
    if solver == "planar2" and position_only and np.hypot(tf[0, 3], tf[1, 3]) < SINGULAR_EPS:
        q[0] = ref[0]  # any θ1: keep the current one
        return IKResult(IKStatus.DEGENERATE, q, cfg,
                        "the target is the shoulder itself (θ2 = 180°); every θ1 "
                        "reaches it, the current θ1 is kept", sols)
    if found and found[0].startswith("wrist") and abs(math.sin(q[4])) < cf.WRIST_EPS:
        # only θ4 + θ6 (θ5 = 0) matters: keep θ4 where it is and give the rest to θ6
        total = q[3] + q[5] if math.cos(q[4]) > 0 else q[5] - q[3]
        q[3] = ref[3]
        q6 = total - q[3] if math.cos(q[4]) > 0 else total + q[3]
        j6 = robot.joints[5]
        wrapped = _wrap_one(q6, j6.lower, j6.upper, float(ref[5]))
        q[5] = q6 if wrapped is None else wrapped
    if found:
        return IKResult(IKStatus.SINGULAR, q, cfg, "at a singularity: " + "; ".join(found), sols)
    return IKResult(IKStatus.OK, q, cfg, "", sols)


def _solve_numeric(robot: Robot, t: FloatArray, ref: FloatArray, position_only: bool) -> IKResult:
    # imported here: the numeric solver brings Pinocchio (~0.1 s), which closed forms never need
    from robolang.kinematics.ik.numeric import MAX_ITERATIONS, RESTARTS, solve_numeric

    base = robot.base_or_none()
    target0 = t if base is None else rigid_inverse(base) @ t
    res = solve_numeric(robot, target0, ref, position_only)
    if not res.converged:
        return IKResult(IKStatus.NOT_CONVERGED, None, None,
                        f"the numeric solver did not converge: residual {res.residual:.2e} after "
                        f"{MAX_ITERATIONS} iterations and {RESTARTS} restarts (tolerance 1e-10)",
                        residual=res.residual, iterations=res.iterations)
    cfg = config_of(robot, res.q)
    sol = IKSolution(res.q, cfg, True)
    return IKResult(IKStatus.OK, res.q, cfg, "", (sol,), res.residual, res.iterations)


def wrap_principal_batch(q: FloatArray, robot: Robot, ref: FloatArray) -> tuple[FloatArray, np.ndarray]:
    """Each joint of the solvers' principal values → its value within range nearest ``ref``.

    ``q`` (…, n) is changed in place; returns it and a mask (…) of the rows whose every joint is
    within its range. The rules of :mod:`robolang.kinematics.ik.wrap`, those of the
    single-pose paths (a tie π from ``ref`` goes to ``ref + π``); rows outside keep their
    principal values, as the single-pose path does.
    """
    inside = np.ones(q.shape[:-1], dtype=bool)
    for j, rule in enumerate(_wraps(robot)):
        x = np.ascontiguousarray(q[..., j])  # strided columns make every operation 3x slower
        v, ok = rule.wrap_batch(x, float(ref[j]))
        inside &= ok
        q[..., j] = v
    return q, inside


def solve_all_batch(robot: Robot, targets: FloatArray,
                    near: FloatArray | None = None) -> tuple[FloatArray, np.ndarray]:
    """Every closed-form solution of N poses: q (N, S, n) and valid (N, S) (exists, in limits)."""
    ts = np.asarray(targets, dtype=np.float64)
    tf = to_frame0_flange(robot, ts)
    ref = _default_near(robot) if near is None else np.asarray(near, dtype=np.float64)
    path = _puma_path(robot)
    if path is not None:  # the wrapping fused in: the shared joints wrapped once
        n = tf.shape[0]
        q, valid = np.empty((n, 8, 6)), np.empty((n, 8), dtype=bool)
        g, wraps, ref_list = path.kernel.geometry, path.kernel.wraps, ref.tolist()
        for start in range(0, n, BATCH_CHUNK):
            end = start + BATCH_CHUNK
            cf.puma_branches(g, tf[start:end], wraps, ref_list, q[start:end], valid[start:end])
        return q, valid
    c = candidates_batch(robot, tf)
    q, inside = wrap_principal_batch(c.q, robot, ref)  # c.q is this call's own array
    return q, c.exists & inside
