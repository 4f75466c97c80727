"""Planning a MOVE from values: every point solved by IK, one jerk-limited trajectory (no backend)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from robolang.kinematics.ik.types import ArmConfig, IKStatus
from robolang.kinematics.robot import Robot
from robolang.motion import trajectory as traj_mod
from robolang.motion.cartesian import PathError, straight_line
from robolang.motion.trajectory import Limits, Trajectory, TrajectoryError
from robolang.runtime.errors import RuntimeFailure
from robolang.runtime.executor.limits import within_time
from robolang.runtime.executor.operands import finite, finite_array
from robolang.runtime.executor.state import Value
from robolang.source import NO_SPAN, Span
from robolang.spatial.homogeneous import homogeneous
from robolang.spatial.types import FloatArray

#: A guarded MOVE (an ON FORCE / ON TORQUE monitor, or an AML guard) with no speed or duration
#: clause moves its tool point no faster than this (m/s). Two limits set it:
#:
#: * the force the contact reaches before the arm stops. On PyBullet's solid contacts the arm is
#:   stiff and the contact too (~8 × 10⁵ N/m over the fingertips' points): measured on the
#:   tornillo cell's table, the peak while braking is 35 N at 6 mm/s, 87 N at 13 mm/s and beyond
#:   the wrist sensor's 130 N rating (E719) at 19 mm/s. At 5 mm/s it is about 30 N.
#: * the distance from contact to rest, at most 1 mm. The tool travels
#:     v·(t_tick + t_filter)   the contact is seen one control tick (1/240 s = 4.2 ms) late, and
#:                             the wrist sensor's 10 ms low-pass filter lags a ramp by 10 ms:
#:                             0.005 m/s × 14.2 ms = 0.07 mm;
#:     v²/(2·a_stop)           braking at the slowest shipped stop deceleration, the RS-1's axes'
#:                             50 in/s² = 1.27 m/s²: 0.005² / 2.54 = 0.01 mm;
#:     ≈ v·t_jerk/2            the 10 ms in which the stop deceleration builds up: 0.03 mm,
#:   0.11 mm in all.
#:
#: The seed's own force test (1 in in 6 s) meets the table at about 6 mm/s.
GUARDED_SPEED = 0.005
#: The wrist sensor's low-pass filter time constant (s), as the PyBullet backend's: a force is
#: seen about this late (the kinematic backend has no filter; the estimate stays conservative).
SENSOR_FILTER_TIME = 0.010
#: A guarded MOVE whose tool would travel more than this (m) from contact to rest gets W303.
STOP_WARNING_DISTANCE = 0.003
#: A motion's tool speed is sampled this often (s), at most MAX_SPEED_SAMPLES times, for its peak.
SPEED_SAMPLE_TIME = 0.002
MAX_SPEED_SAMPLES = 20_000


class _TooLong(Exception):
    """SPEED_FACTOR × the fastest motion is longer than a motion can be (seconds)."""

    def __init__(self, seconds: float) -> None:
        self.seconds = seconds


@dataclass(frozen=True, slots=True)
class MovePoint:
    """A point of a Cartesian MOVE: the arm's tool frame to reach there, and how to get to it."""

    pose: FloatArray  # the tool frame (the subject's frame, less its affixment to the arm)
    straight: bool
    span: Span
    duration: float | None = None  # WHERE DURATION × SPEED_FACTOR, checked
    velocity: Value = None  # WHERE VELOCITY as evaluated, checked when it is planned
    velocity_span: Span | None = None  # None: no WHERE VELOCITY


@dataclass(frozen=True, slots=True)
class MoveRequest:
    """A MOVE's operands as values: what :func:`plan` needs, with nothing left to evaluate."""

    arm: str
    robot: Robot
    q0: FloatArray  # where the arm is
    limits: Limits
    span: Span  # the MOVE statement
    speed_factor: float
    speed_factor_span: Span
    config: ArmConfig | None = None
    joint_goal: FloatArray | None = None  # a joint target, checked against the joint ranges
    points: tuple[MovePoint, ...] = ()  # else the Cartesian points, the target last
    park: str | None = None  # the target is this park posture of the arm (MOVE barm TO bpark)
    duration: Value = None  # DURATION as evaluated, checked when it is planned
    duration_span: Span | None = None  # None: no DURATION
    relation: str = "exactly"  # "exactly" | "at_least" | "at_most"
    max_tool_speed: float | None = None  # a guarded MOVE's cap on its tool point's speed (m/s)


def plan(request: MoveRequest, max_sim_time: float) -> Trajectory:
    """Plan a MOVE from its operands: solve every point, then one jerk-limited trajectory through all.

    Needs no backend and evaluates nothing; any problem is a RuntimeFailure at the MOVE or
    at the clause it comes from.
    """
    pieces = [_Piece("joint", [request.q0])]
    if request.joint_goal is not None:
        pieces[-1].add(request.joint_goal, None)
    else:
        _solve_points(request, pieces)
    k = request.speed_factor
    duration = None
    relation = "exactly"
    if request.duration_span is not None:
        relation = request.relation
        duration = checked_duration(max_sim_time, request.duration, k, request.duration_span, "DURATION",
                             exact=relation != "at_most")
    elif abs(k - 1.0) > 1e-12:
        duration = -k  # marks "k × the fastest" for _plan_pieces
    traj = _trajectory(request, pieces, duration, relation, max_sim_time)
    if request.max_tool_speed is not None:
        traj = _capped(request, pieces, traj, request.max_tool_speed, max_sim_time)
    within_time(max_sim_time, traj.duration, request.span, "the MOVE")
    return traj


def _capped(request: MoveRequest, pieces: list[_Piece], traj: Trajectory, cap: float,
            max_sim_time: float) -> Trajectory:
    """``traj`` slowed down (stretched in time) until its tool point's peak speed is ``cap``.

    The fastest profile peaks at about twice its mean speed, a stretched one moves nearly
    evenly, so the duration is found by rounds of ``T ← T · peak / cap`` (the peak falls about
    as 1/T), keeping the quickest plan within 1 % of the cap; a motion already slower is kept.
    """
    best: Trajectory | None = None
    for rounds in range(8):
        peak, _ = peak_tool_speed(request.robot, traj)
        if peak <= cap * 1.01:
            if rounds == 0:
                return traj  # slow enough as it is
            if best is None or traj.duration < best.duration:
                best = traj
            if peak >= cap * 0.98:
                break
        longer = traj.duration * peak / cap
        within_time(max_sim_time, longer, request.span, "the MOVE")
        traj = _trajectory(request, pieces, longer, "exactly", max_sim_time)
    return best if best is not None else traj


def peak_tool_speed(robot: Robot, traj: Trajectory) -> tuple[float, float]:
    """The tool point's largest speed (m/s) along ``traj``, and when (s from its start)."""
    if traj.duration <= 0:
        return 0.0, 0.0
    n = min(MAX_SPEED_SAMPLES, max(2, math.ceil(traj.duration / SPEED_SAMPLE_TIME) + 1))
    times = np.linspace(0.0, traj.duration, n)
    q = traj.positions(times)
    points = robot.fk(q)[:, :3, 3]
    speeds = np.linalg.norm(np.diff(points, axis=0), axis=1) / np.diff(times)
    i = int(np.argmax(speeds))
    return float(speeds[i]), float((times[i] + times[i + 1]) / 2)


def stop_distance(robot: Robot, traj: Trajectory, latency: float) -> tuple[float, float]:
    """A guarded motion's contact speed and stop distance (m/s, m), at its peak tool speed.

    The distance is what the tool point travels from contact to rest: ``latency`` (the tick
    and the sensor filter) at the contact speed, then the brake at the arm's stop limits from
    the motion's state at that moment.
    """
    speed, t = peak_tool_speed(robot, traj)
    if speed <= 0:
        return 0.0, 0.0
    q, qd, qdd = traj.sample(t)
    try:
        braked = traj_mod.brake(q, qd, qdd, traj_mod.stop_limits_of(robot))
    except TrajectoryError:
        return speed, math.inf
    ends = robot.fk(np.stack([q, braked.end]))[:, :3, 3]
    return speed, speed * latency + float(np.linalg.norm(ends[1] - ends[0]))


def _solve_points(request: MoveRequest, pieces: list[_Piece]) -> None:
    """Solve the Cartesian points in order into ``pieces``: straight paths and joint moves."""
    robot = request.robot
    q_prev = request.q0
    for n, point in enumerate(request.points):
        last = n == len(request.points) - 1
        where = point.span if point.span != NO_SPAN else request.span
        if last and request.park is not None:
            q_prev = robot.posture(request.park)
            _joint_piece(pieces).add(q_prev, None)
            continue
        if point.straight:
            if point.duration is not None:
                raise RuntimeFailure("E703", "WHERE DURATION on a straight segment is not supported", where)
            try:
                path = straight_line(robot, q_prev, point.pose)
            except PathError as exc:
                raise RuntimeFailure("E704", str(exc), where) from None
            pieces.append(_Piece("path", list(path.joints)))
            q_prev = path.joints[-1]
            continue
        q_prev = solve(robot, point.pose, request.config, q_prev, where)
        piece = _joint_piece(pieces)
        piece.add(q_prev, point.duration, where)
        if point.velocity_span is not None and not last:
            tool_v = finite_array(point.velocity, point.velocity_span, "WHERE VELOCITY")
            velocity = _joint_velocity(robot, point.pose, q_prev, tool_v, where)
            piece.velocities[len(piece.points) - 1] = velocity


def _trajectory(request: MoveRequest, pieces: list[_Piece], duration: float | None, relation: str,
                max_sim_time: float) -> Trajectory:
    """The pieces planned and joined; the planner's refusals become E703 where they belong."""
    try:
        return _plan_pieces([pc for pc in pieces if len(pc.points) > 1] or pieces[:1], request.limits,
                            duration, relation)
    except _TooLong as exc:
        within_time(max_sim_time, exc.seconds, request.speed_factor_span, "the MOVE")
        raise RuntimeFailure(
            "E703", f"the MOVE would take {exc.seconds:.6g} s; a motion lasts at most "
            f"{traj_mod.MAX_DURATION:g} s", request.speed_factor_span) from None
    except TrajectoryError as exc:
        fixed = getattr(exc, "via_span", None)
        if fixed is not None:
            raise RuntimeFailure("E703", f"the segment to this via point {exc}", fixed) from None
        k = request.speed_factor
        if duration is not None and duration < 0:
            msg = (
                f"SPEED_FACTOR = {k:g} asks for a motion faster than the joint limits allow"
                if k < 1
                else str(exc)
            )
            raise RuntimeFailure("E703", msg, request.speed_factor_span) from None
        where = request.duration_span if request.duration_span is not None else request.span
        raise RuntimeFailure("E703", str(exc), where) from None


def checked_duration(
    max_sim_time: float, value: Value, k: float, span: Span, what: str, exact: bool
) -> float:
    """A MOVE's requested duration × SPEED_FACTOR, checked.

    It must be finite and positive and, when the motion takes at least this long
    (``exact``), within the remaining simulated time and the planner's longest motion.
    """
    d = finite(value, span, what)
    if not d > 0:
        raise RuntimeFailure("E705", f"{what} must be positive, not {d:g} s", span)
    d *= k
    if exact:
        within_time(max_sim_time, d, span, "the MOVE")
        if d > traj_mod.MAX_DURATION:
            raise RuntimeFailure(
                "E703", f"{what} = {d:g} s is longer than the longest motion the planner "
                f"makes ({traj_mod.MAX_DURATION:g} s)", span)
    return d


def solve(
    robot: Robot, pose: FloatArray, config: ArmConfig | None, near: FloatArray, span: Span
) -> FloatArray:
    """The joints that put the tool at ``pose``, nearest ``near`` (E701 unreachable, E702 singular)."""
    try:
        result = robot.ik(pose, config=config, near=near)
    except ValueError as exc:
        raise RuntimeFailure("E701", str(exc), span) from None
    if result.status is IKStatus.OK and result.q is not None:
        return result.q
    if (result.status is IKStatus.SINGULAR and result.q is not None
            and _only_wrist_singular(result.message) and not robot.limit_violations(result.q)):
        # joints 4 and 6 aligned: a joint move can go there (θ4 stays where it is, θ6
        # takes the rest); only Cartesian motion *through* it is refused (E704)
        return result.q
    if result.status in (IKStatus.SINGULAR, IKStatus.DEGENERATE) and result.q is not None:
        raise RuntimeFailure(
            "E702",
            f"the target is at a singularity: {result.message}",
            span,
            hint="tilt the target a little, or approach it along another direction",
        )
    p = pose[:3, 3] * 1000
    hint = None
    if pose[2, 2] > 0.5:
        flipped = pose.copy()
        flipped[:3, :3] = pose[:3, :3] @ np.diag([1.0, -1.0, -1.0])
        if robot.ik(flipped, near=near).success:
            hint = (
                "the target's z axis points up, so the hand would point up; the hand's z axis "
                "runs along the fingers, so a grasp from above is FRAME(ROT(X, 180*deg), …) "
                "(this target turned so is reachable)"
            )
    raise RuntimeFailure(
        "E701", f"cannot reach ({p[0]:.1f}, {p[1]:.1f}, {p[2]:.1f}) mm: {result.message}", span, hint=hint
    )


def _joint_velocity(
    robot: Robot, pose: FloatArray, q: FloatArray, v: FloatArray, span: Span
) -> FloatArray:
    """Joint velocity for a Cartesian tool velocity ``v`` at ``pose`` (central differences of IK)."""
    h = 1e-3
    ahead = homogeneous(pose[:3, :3], pose[:3, 3] + v * h)
    behind = homogeneous(pose[:3, :3], pose[:3, 3] - v * h)
    qa = solve(robot, ahead, robot.config_of(q), q, span)
    qb = solve(robot, behind, robot.config_of(q), q, span)
    return (qa - qb) / (2 * h)


@dataclass
class _Piece:
    """Part of a MOVE: joint-interpolated points (via points do not stop the arm) or a path."""

    kind: str  # "joint" | "path"
    points: list[FloatArray]
    durations: list[float | None] = field(default_factory=list)  # per segment (WHERE DURATION)
    spans: dict[int, Span] = field(default_factory=dict)  # segment → via point, for messages
    velocities: dict[int, FloatArray] = field(default_factory=dict)  # point → WHERE VELOCITY

    def add(self, q: FloatArray, duration: float | None, span: Span | None = None) -> None:
        self.points.append(q)
        self.durations.append(duration)
        if duration is not None and span is not None:
            self.spans[len(self.durations) - 1] = span

    def fixed(self) -> float:
        return sum(d for d in self.durations if d is not None)

    def plan(self, limits: Limits, duration: float | None) -> Trajectory:
        pts = np.array(self.points)
        if self.kind == "path":
            return traj_mod.plan_path(pts, limits, duration, "exactly")
        fixed = self.durations if any(d is not None for d in self.durations) else None
        try:
            return traj_mod.plan(pts, limits, duration, "exactly", fixed,
                                 via_velocities=self.velocities or None)
        except TrajectoryError as exc:
            if exc.segment is not None and exc.segment in self.spans:
                exc.via_span = self.spans[exc.segment]  # type: ignore[attr-defined]
            raise


def _joint_piece(pieces: list[_Piece]) -> _Piece:
    """The joint piece to add a point to (a new one after a straight path)."""
    if pieces[-1].kind != "joint":
        pieces.append(_Piece("joint", [pieces[-1].points[-1]]))
    return pieces[-1]


def _plan_pieces(pieces: list[_Piece], limits: Limits, duration: float | None,
                 relation: str) -> Trajectory:
    """Plan every piece and join them; a total duration stretches the free time of all of them.

    ``duration < 0`` means SPEED_FACTOR × the fastest motion (−duration is the factor).
    """
    fastest = [pc.plan(limits, None) for pc in pieces]
    total = sum(t.duration for t in fastest)
    if duration is not None and duration < 0:
        duration, relation = -duration * total, "exactly"
        if duration > traj_mod.MAX_DURATION:
            raise _TooLong(duration)
    if duration is None:
        return traj_mod.concatenate(fastest)
    if relation == "at_most":
        if total > duration + traj_mod.DURATION_TOLERANCE:
            raise TrajectoryError(
                f"the fastest motion within the joint limits takes {total:.3f} s, longer than "
                f"DURATION ≤ {duration:.3f} s")
        return traj_mod.concatenate(fastest)
    if total >= duration - traj_mod.DURATION_TOLERANCE:
        if relation == "exactly" and total > duration + traj_mod.DURATION_TOLERANCE:
            raise TrajectoryError(
                f"DURATION = {duration:.3f} s is too short: the fastest motion within the joint "
                f"limits takes {total:.3f} s")
        return traj_mod.concatenate(fastest)
    fixed = sum(pc.fixed() for pc in pieces)
    free = total - fixed
    if total <= traj_mod.DURATION_TOLERANCE:  # already there: hold still for the duration
        return traj_mod.plan(np.array([pieces[0].points[0]]), limits, duration, "exactly")
    if free <= traj_mod.DURATION_TOLERANCE:
        raise TrajectoryError(
            f"every segment has its own DURATION (total {fixed:.3f} s); the motion cannot also "
            f"take {duration:.3f} s")
    factor = (duration - fixed) / free
    planned = [pc.plan(limits, pc.fixed() + (t.duration - pc.fixed()) * factor)
               for pc, t in zip(pieces, fastest, strict=True)]
    return traj_mod.concatenate(planned)


def _only_wrist_singular(message: str) -> bool:
    """True for the IK message of a wrist-only singularity (θ5 = 0, nothing else singular)."""
    return "wrist (" in message and "shoulder" not in message and "elbow" not in message
