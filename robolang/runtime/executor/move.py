"""The MOVE statement: its operands evaluated (pre-flight), planned, then set going with its monitors."""

from __future__ import annotations

import math
from collections.abc import Generator
from typing import TYPE_CHECKING, Any

import numpy as np

from robolang.ir import nodes as ir
from robolang.kinematics.ik.types import ArmConfig
from robolang.kinematics.robot import Robot
from robolang.motion import trajectory as traj_mod
from robolang.motion.trajectory import Limits
from robolang.runtime.errors import RuntimeFailure
from robolang.runtime.executor.arms import find_arm
from robolang.runtime.executor.compliance import force_control
from robolang.runtime.executor.dispatch import handles
from robolang.runtime.executor.evaluation import evg, slot_of
from robolang.runtime.executor.monitors import arm_monitor, evaluate_guards
from robolang.runtime.executor.motion import start
from robolang.runtime.executor.operands import DEG, finite, finite_array, finite_pose
from robolang.runtime.executor.planning import (
    GUARDED_SPEED,
    SENSOR_FILTER_TIME,
    STOP_WARNING_DISTANCE,
    MovePoint,
    MoveRequest,
    checked_duration,
    plan,
    stop_distance,
)
from robolang.runtime.executor.state import Env, Gen, Motion, MotionDone, Wait
from robolang.source import NO_SPAN, Span
from robolang.spatial import rigid_inverse
from robolang.spatial.homogeneous import homogeneous
from robolang.spatial.types import FloatArray
from robolang.units import INCH

if TYPE_CHECKING:
    from robolang.runtime.executor.core import Executor


#: A direction-only APPROACH / DEPARTURE moves this far (AL's documented default).
DEPROACH_DISTANCE = 3 * INCH


@handles(ir.MoveStmt)
def _move(ex: Executor, s: ir.MoveStmt, env: Env) -> Gen:
    motion = yield from plan_move(ex, s.move, env, s.span)
    yield MotionDone(motion)


def plan_move(ex: Executor, mv: ir.Move, env: Env, span: Span) -> Generator[Wait | Gen, Any, Motion]:
    """Plan ``mv`` completely (any problem is a run-time error at the MOVE), then set it going."""
    request, menv = yield from evaluate_move(ex, mv, env, span)
    traj = plan(request, ex.options.max_sim_time)
    if guarded(mv):
        _warn_stop_distance(ex, request.robot, traj, span)
    motion = Motion(request.arm, traj, ex.t, span, [], [], limits=request.limits)
    menv.motion = motion
    if mv.forces or mv.stiffness:
        motion.force = yield from force_control(ex, mv, request.robot, traj, menv)
    motion.guards = yield from evaluate_guards(ex, mv.guards, menv)
    for node in mv.monitors:
        motion.monitors.append(arm_monitor(ex, node, menv, None))
    start(ex, motion)
    return motion


def evaluate_move(
    ex: Executor, mv: ir.Move, env: Env, span: Span
) -> Generator[Wait | Gen, Any, tuple[MoveRequest, Env]]:
    """Evaluate ``mv``'s operands; returns them and the names its clauses see (with ⊗)."""
    arm_name, rel, _ = yield from _subject(ex, mv.subject, env, span)
    state = ex.arms[arm_name]
    if state.motion is not None and not state.motion.done:
        other = state.motion.span
        raise RuntimeFailure(
            "E710",
            f"{arm_name} is already moving (the MOVE at line {other.line}); "
            "two tasks cannot command one arm at once",
            span,
        )
    robot = state.spec.robot
    q0 = ex.backend.joint_positions(arm_name)
    menv = env.copy()
    menv.here = robot.fk(q0) @ rel
    menv.arm = arm_name
    speed = ex.aml_speed if ex.program.dialect == "aml" else 1.0
    limits = traj_mod.limits_of(robot, speed)
    if mv.profile is not None:
        limits = yield from _profile_limits(ex, mv, robot, limits, menv)
    config = ArmConfig.parse(",".join(mv.config)) if mv.config else None
    k_span = mv.speed_factor.span if mv.speed_factor is not None else span
    k = yield from _speed_factor_of(ex, mv, menv, k_span)
    goal: FloatArray | None = None
    points: tuple[MovePoint, ...] = ()
    park: str | None = None
    if isinstance(mv.target, ir.JointTarget):
        goal = yield from _joint_goal(ex, mv.target, robot, q0, menv, span)
    else:
        points = yield from _points(ex, mv, k, rigid_inverse(rel), menv, span)
        if (isinstance(mv.target.pose, ir.Global) and isinstance(mv.subject, ir.Device)
                and mv.target.pose.name.lower() == state.spec.park_frame):
            park = state.spec.park  # MOVE barm TO bpark: its park posture, joint by joint
    duration, duration_span, relation = None, None, "exactly"
    if mv.duration is not None:
        duration = yield from evg(ex, mv.duration.value, menv)
        duration_span, relation = mv.duration.span, mv.duration.relation
    cap = GUARDED_SPEED if guarded(mv) and not speed_given(mv) else None
    request = MoveRequest(arm_name, robot, q0, limits, span, k, k_span, config, goal, points, park,
                          duration, duration_span, relation, cap)
    return request, menv


def guarded(mv: ir.Move) -> bool:
    """A guarded MOVE: an ON FORCE / ON TORQUE monitor of its own (AL) or a guard (AML MONITOR)."""
    return bool(mv.guards) or any(_reads_wrench(m.condition) for m in mv.monitors)


def speed_given(mv: ir.Move) -> bool:
    """The MOVE says how fast: DURATION, SPEED_FACTOR, a WHERE DURATION, AML's speed profile."""
    return (mv.duration is not None or mv.speed_factor is not None or mv.profile is not None
            or any(v.duration is not None for v in mv.via))


def _reads_wrench(e: ir.Expr) -> bool:
    """True if the expression reads the wrist sensor (FORCE(axis), TORQUE(axis))."""
    if isinstance(e, ir.Apply):
        return e.fn in ("force", "torque") or any(_reads_wrench(a) for a in e.args)
    if isinstance(e, ir.Conditional):
        return any(_reads_wrench(x) for x in (e.condition, e.then, e.else_))
    if isinstance(e, ir.Aggregate):
        return any(_reads_wrench(x) for x in e.items)
    return False


def _warn_stop_distance(ex: Executor, robot: Robot, traj: traj_mod.Trajectory, span: Span) -> None:
    """W303 (once per MOVE) when a guarded motion could not stop within 3 mm of a contact."""
    speed, distance = stop_distance(robot, traj, ex.dt + SENSOR_FILTER_TIME)
    if distance <= STOP_WARNING_DISTANCE:
        return
    ex.warn(
        "W303",
        f"this guarded MOVE reaches {speed * 1000:.0f} mm/s: after a contact its tool would travel "
        f"{distance * 1000:.1f} mm before it stops (more than {STOP_WARNING_DISTANCE * 1000:g} mm)",
        span,
        hint=f"leave out its speed clauses for the guarded speed ({GUARDED_SPEED * 1000:g} mm/s), "
             + ("or lower SPEED" if ex.program.dialect == "aml" else "or give it a longer DURATION"),
    )


def _subject(
    ex: Executor, subject: ir.Expr, env: Env, span: Span
) -> Generator[Wait | Gen, Any, tuple[str, FloatArray, str]]:
    """The arm that moves, the subject's frame relative to its tool frame, and the subject's name."""
    if isinstance(subject, ir.Device):
        state = find_arm(ex, subject.name, subject.span)
        return state.spec.name, np.eye(4), subject.name
    slot = yield from slot_of(ex, subject, env)
    root, chain = ex.tree.root(slot)
    if not isinstance(root, str):
        raise RuntimeFailure(
            "E714",
            f"{slot.label} is not affixed to an arm, so no arm can move it",
            subject.span,
            hint=f"AFFIX {slot.label} TO barm RIGIDLY first (after grasping it)",
        )
    total = np.eye(4)
    for link in chain:
        total = total @ link.relation
    return root, total, slot.label


def _speed_factor_of(ex: Executor, mv: ir.Move, env: Env, where: Span) -> Generator[Wait | Gen, Any, float]:
    """The MOVE's SPEED_FACTOR (its clause, else the variable); E703 unless positive and finite."""
    if mv.speed_factor is not None:
        k = float((yield from evg(ex, mv.speed_factor, env)))
    else:
        k = float(_speed_factor(ex))
    if not k > 0 or not math.isfinite(k):
        raise RuntimeFailure("E703", f"SPEED_FACTOR must be a positive number, not {k:g}", where)
    return k


def _speed_factor(ex: Executor) -> float:
    """The SPEED_FACTOR variable (1 until the program assigns it)."""
    if not ex.speed_factor_known:
        ex.speed_factor_uid = _find_var_uid(ex.program, "SPEED_FACTOR")
        ex.speed_factor_known = True
    value = None if ex.speed_factor_uid is None else ex.globals.get(ex.speed_factor_uid)
    return 1.0 if value is None else float(value)


def _joint_goal(
    ex: Executor, target: ir.JointTarget, robot: Robot, q0: FloatArray, env: Env, span: Span
) -> Generator[Wait | Gen, Any, FloatArray]:
    """A joint target's joints (E701 outside their ranges)."""
    goal = q0.copy()
    for j, e in zip(target.joints, target.values, strict=True):
        v = finite((yield from evg(ex, e, env)), e.span, "a joint target")
        if not 1 <= j <= robot.dof:
            raise RuntimeFailure("E701", f"{robot.name} has joints 1 to {robot.dof}, not {j}", e.span)
        goal[j - 1] = goal[j - 1] + v if target.relative else v
    problems = robot.limit_violations(goal)
    if problems:
        p = problems[0]
        jt = robot.joints[p.index]
        raise RuntimeFailure(
            "E701",
            f"joint {p.index + 1} would reach {_fmt(jt, p.value)}, range is "
            f"{_fmt(jt, p.lower, False)}…{_fmt(jt, p.upper)}",
            target.span if target.span != NO_SPAN else span,
        )
    return goal


def _points(
    ex: Executor, mv: ir.Move, k: float, inv_rel: FloatArray, env: Env, span: Span
) -> Generator[Wait | Gen, Any, tuple[MovePoint, ...]]:
    """A Cartesian MOVE's points in order: departure, via points, approach, the target."""
    assert not isinstance(mv.target, ir.JointTarget) and env.here is not None
    dest = yield from evg(ex, mv.target.pose, env)
    dest = finite_pose(dest, mv.target.span if mv.target.span != NO_SPAN else span, "the target")
    # force-controlled motion is Cartesian by nature: its nominal path is a straight line
    straight_all = mv.path == "straight" or bool(mv.forces)
    points: list[MovePoint] = []
    if mv.departure is not None and not mv.directly:
        dep = yield from _deproach(ex, mv.departure, env.here, env)
        if dep is not None:
            points.append(MovePoint(dep @ inv_rel, True, mv.departure.span))
    for via in mv.via:
        pose = finite_pose((yield from evg(ex, via.pose, env)), via.span, "a via point")
        d = None
        if via.duration is not None:
            d = checked_duration(ex.options.max_sim_time, (yield from evg(ex, via.duration, env)), k,
                          via.duration.span, "WHERE DURATION", exact=True)
        velocity, velocity_span = None, None
        if via.velocity is not None and not straight_all:
            velocity, velocity_span = (yield from evg(ex, via.velocity, env)), via.velocity.span
        points.append(MovePoint(pose @ inv_rel, straight_all, via.span, d, velocity, velocity_span))
    final_straight = straight_all
    if mv.approach is not None and not mv.directly:
        app = yield from _deproach(ex, mv.approach, dest, env)
        if app is not None:
            points.append(MovePoint(app @ inv_rel, straight_all, mv.approach.span))
            final_straight = True
    points.append(MovePoint(dest @ inv_rel, final_straight, mv.target.span))
    return tuple(points)


def _profile_limits(
    ex: Executor, mv: ir.Move, robot: Robot, limits: Limits, env: Env
) -> Generator[Wait | Gen, Any, Limits]:
    """AML's <speed, acceleration, deceleration> for the joints a joint MOVE names (E703 above a limit)."""
    assert mv.profile is not None and isinstance(mv.target, ir.JointTarget)
    speed = float((yield from evg(ex, mv.profile.speed, env)))
    acc = float((yield from evg(ex, mv.profile.acceleration, env)))
    dec = float((yield from evg(ex, mv.profile.deceleration, env)))
    if not min(speed, acc, dec) > 0 or not math.isfinite(speed + acc + dec):
        raise RuntimeFailure(
            "E715", "speed, acceleration and deceleration must be positive numbers", mv.profile.span
        )
    v, a = limits.velocity.copy(), limits.acceleration.copy()
    for j in mv.target.joints:
        i = j - 1
        unit = DEG if robot.rows[i].is_revolute else INCH
        name = "°" if robot.rows[i].is_revolute else " in"
        if speed * unit > v[i] * (1 + 1e-9):
            raise RuntimeFailure(
                "E703",
                f"speed {speed:g}{name}/s is above joint {j}'s limit {v[i] / unit:g}{name}/s",
                mv.profile.span,
            )
        v[i] = speed * unit
        a[i] = min(acc, dec) * unit if min(acc, dec) * unit < a[i] else a[i]
    return Limits(v, a, limits.jerk, limits.lower, limits.upper)


def _deproach(
    ex: Executor, d: ir.Deproach, base: FloatArray, env: Env
) -> Generator[Wait | Gen, Any, FloatArray | None]:
    """The frame an APPROACH or DEPARTURE passes through near ``base`` (None for a zero offset)."""
    value = yield from evg(ex, d.value, env)
    arr = finite_array(value, d.span, "an APPROACH or DEPARTURE")
    if d.kind == "frame" or arr.shape == (4, 4):
        return arr
    norm = float(np.linalg.norm(arr))
    if norm < 1e-12:
        return None
    offset = arr / norm * DEPROACH_DISTANCE if d.kind == "direction" else arr
    return homogeneous(base[:3, :3], base[:3, 3] + offset)


def _fmt(joint: Any, value: float, unit: bool = True) -> str:
    shown = value * joint.display_scale
    suffix = ("°" if joint.unit == "deg" else " mm") if unit else ""
    return f"{shown:.1f}{suffix}" if unit else f"{shown:g}"


def _find_var_uid(program: ir.Program, name: str) -> int | None:
    """The uid of the program-level variable ``name`` if the program assigns it."""
    stack: list[Any] = list(program.body)
    while stack:
        s = stack.pop()
        if isinstance(s, ir.Assign) and isinstance(s.target, ir.Var) and s.target.name.upper() == name:
            return s.target.uid
        for attr in ("body", "then", "else_"):
            stack.extend(getattr(s, attr, ()) or ())
        if isinstance(s, ir.Cobegin):
            for b in s.branches:
                stack.extend(b)
        if isinstance(s, ir.Case):
            for a in s.arms:
                stack.extend(a.body)
    for p in program.procedures:
        stack.extend(p.body)
    return None
