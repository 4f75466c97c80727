"""Time-parameterised joint trajectories: jerk-limited segments through waypoints (ruckig).

A motion through waypoints ``q0 → q1 → … → qK`` is a chain of ruckig segments; each ends in
the next waypoint with a *pass-through* velocity (zero only at the ends and where a joint
reverses), so the arm does not stop at via points, and position, velocity and acceleration
are continuous across segments. Every segment respects each joint's velocity, acceleration
and jerk limits (ruckig's guarantee). Ruckig's community edition plans multi-waypoint motions
only through a cloud service, so the waypoint velocities are chosen here (the heuristic in
:func:`_via_velocities`) and each segment is planned offline.

Durations: ``relation="exactly"`` stretches the motion to the requested total (every segment's
time scaled by one factor, via velocities scaled down by it) and fails with
:class:`TrajectoryError` when the request is shorter than the fastest feasible motion;
``at_least`` stretches only when needed; ``at_most`` fails when the fastest motion is longer.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
import ruckig

from robolang.spatial.types import FloatArray

#: A requested duration must be met this closely (seconds).
DURATION_TOLERANCE = 1e-6
#: Rounds of refining the pass-through velocities (see :func:`plan`).
REFINE_ROUNDS = 12
#: The longest motion (seconds) ruckig plans: longer ones fail there ("ErrorTrajectoryDuration").
MAX_DURATION = 7600.0


class TrajectoryError(ValueError):
    """No trajectory satisfies the request; ``str()`` says why in the user's terms.

    ``segment`` is the index of the segment at fault (None when it is the whole motion).
    """

    def __init__(self, message: str, segment: int | None = None) -> None:
        super().__init__(message)
        self.segment = segment


@dataclass(frozen=True, slots=True)
class Limits:
    """Per-joint kinematic limits (SI): velocity, acceleration, jerk, each shape (n,)."""

    velocity: FloatArray
    acceleration: FloatArray
    jerk: FloatArray
    lower: FloatArray | None = None  # position range; ruckig keeps every segment inside it
    upper: FloatArray | None = None

    @property
    def dof(self) -> int:
        """Number of joints."""
        return len(self.velocity)


def _calculate(inp: ruckig.InputParameter, traj: ruckig.Trajectory, dof: int, what: str) -> Any:
    """Run ruckig on ``inp``; a rejected or unplannable request is a :class:`TrajectoryError`.

    Non-finite inputs are refused first. Ruckig raises ``RuckigError`` on inputs it cannot
    take (limits so small that no time can be computed) and, through its Python binding, a
    ``ValueError`` for results the binding does not name (-101: longer than ~7600 s).
    """
    values = [*inp.current_position, *inp.current_velocity, *inp.current_acceleration,
              *inp.max_velocity, *inp.max_acceleration, *inp.max_jerk]
    if inp.control_interface == ruckig.ControlInterface.Position:
        values += [*inp.target_position, *inp.target_velocity]
    if not all(math.isfinite(x) for x in values):
        raise TrajectoryError(f"the {what} has an infinite or undefined (nan) position, speed or limit")
    if inp.minimum_duration is not None and not 0 <= inp.minimum_duration <= MAX_DURATION:
        raise TrajectoryError(
            f"the {what} would take {inp.minimum_duration:.6g} s; a motion lasts at most {MAX_DURATION:g} s")
    try:
        return ruckig.Ruckig(dof).calculate(inp, traj)
    except ValueError:  # a result code the binding does not know: ErrorTrajectoryDuration
        raise TrajectoryError(
            f"the {what} would take longer than the longest motion the trajectory generator plans "
            f"({MAX_DURATION:g} s): are the speed limits (SPEED) very small?") from None
    except (RuntimeError, ruckig.RuckigError):
        raise TrajectoryError(
            f"the trajectory generator cannot plan the {what} within these limits "
            "(are the speed limits (SPEED) very small?)") from None


def limits_of(robot: Any, scale: float = 1.0) -> Limits:
    """A robot's joint limits (a :class:`~robolang.kinematics.robot.Robot`), speeds scaled by ``scale``."""
    return Limits(
        np.array([j.max_velocity for j in robot.joints]) * scale,
        np.array([j.max_acceleration for j in robot.joints]) * scale,
        np.array([j.max_jerk for j in robot.joints]) * scale,
        robot.lower,
        robot.upper,
    )


def stop_limits_of(robot: Any) -> Limits:
    """A robot's braking limits: its joints' velocity limits, stop decelerations and stop jerks.

    Braking (:func:`brake`) with these stops harder than any planned motion (the model's
    ``stop_acceleration`` ≥ ``max_acceleration``); no position range (a brake has no target).
    """
    return Limits(
        np.array([j.max_velocity for j in robot.joints]),
        np.array([j.stop_acceleration for j in robot.joints]),
        np.array([j.stop_jerk for j in robot.joints]),
    )


class Segment(Protocol):
    """A piece of a trajectory: ``ruckig.Trajectory`` or :class:`PathProfile`."""

    @property
    def duration(self) -> float:
        """Length in seconds."""
        ...

    def at_time(self, t: float) -> Any:
        """(positions, velocities, accelerations) at time t of the piece."""
        ...


class PathProfile:
    """A rest-to-rest motion along densely sampled joint positions (a Cartesian straight line).

    The path parameter s runs over the samples (one unit per interval; the joints are
    interpolated linearly between samples, which lie a few millimetres apart); s(t) is one
    jerk-limited ruckig profile whose limits keep every joint within its own: speed
    ``min_j v_j / |q_j'|``, and acceleration and jerk with half the joints' limits left for the
    path's curvature. Duck-types ``ruckig.Trajectory`` (``duration``, ``at_time``).
    """

    def __init__(self, samples: FloatArray, limits: Limits, minimum_duration: float | None) -> None:
        self.samples = np.asarray(samples, dtype=np.float64)
        self.deltas = np.diff(self.samples, axis=0)
        n = len(self.deltas)
        d = np.abs(self.deltas)
        curvature = np.zeros_like(d)
        if n > 1:
            curvature[1:] = np.abs(np.diff(self.deltas, axis=0))

        def bound(limit: FloatArray, per: FloatArray) -> float:
            moving = per > 1e-15
            ratios = (np.broadcast_to(limit, per.shape)[moving] / per[moving])
            return float(np.min(ratios)) if ratios.size else math.inf

        v = bound(limits.velocity, d)
        bend = bound(0.5 * limits.acceleration, curvature)
        v = min(v, math.sqrt(bend)) if math.isfinite(bend) else v
        a = bound(0.5 * limits.acceleration, d)
        j = bound(0.5 * limits.jerk, d)
        if not all(math.isfinite(x) and x > 0 for x in (v, a, j)):  # no joint moves
            v, a, j = 1.0, 1.0, 1.0
        inp = ruckig.InputParameter(1)
        inp.current_position = [0.0]
        inp.target_position = [float(n)]
        inp.max_velocity = [v]
        inp.max_acceleration = [a]
        inp.max_jerk = [j]
        if minimum_duration is not None and minimum_duration > 0:
            inp.minimum_duration = float(minimum_duration)
        self._profile = ruckig.Trajectory(1)
        result = _calculate(inp, self._profile, 1, "straight line")
        if result not in (ruckig.Result.Working, ruckig.Result.Finished):
            raise TrajectoryError(f"the trajectory generator failed on the path ({result.name})")
        self.duration = float(self._profile.duration)

    def at_time(self, t: float) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Joint positions, velocities, accelerations at time t of the profile."""
        (s,), (sd,), (sdd,) = self._profile.at_time(min(max(t, 0.0), self.duration))
        n = len(self.deltas)
        i = min(max(int(s), 0), n - 1)
        frac = s - i
        q = self.samples[i] + frac * self.deltas[i]
        return q, self.deltas[i] * sd, self.deltas[i] * sdd


def plan_path(
    samples: FloatArray, limits: Limits, duration: float | None = None, relation: str = "exactly"
) -> Trajectory:
    """A trajectory along densely sampled joint positions, rest to rest (see :class:`PathProfile`)."""
    pts = np.asarray(samples, dtype=np.float64)
    _check_duration(duration)
    _check_points(pts)
    if len(pts) < 2 or float(np.max(np.abs(np.diff(pts, axis=0)))) < 1e-12:
        still = stationary(pts[0])
        if duration is not None and duration > 0 and relation != "at_most":
            return plan(pts[:1], limits, duration, "exactly")
        return still
    fastest = PathProfile(pts, limits, None)
    profile = fastest
    if duration is not None and relation == "at_most":
        if fastest.duration > duration + DURATION_TOLERANCE:
            raise TrajectoryError(
                f"the fastest motion within the joint limits takes {fastest.duration:.3f} s, "
                f"longer than DURATION ≤ {duration:.3f} s")
    elif duration is not None and fastest.duration > duration + DURATION_TOLERANCE:
        if relation == "exactly":
            raise TrajectoryError(
                f"DURATION = {duration:.3f} s is too short: the fastest motion within the joint "
                f"limits takes {fastest.duration:.3f} s")
    elif duration is not None:
        profile = PathProfile(pts, limits, duration)
    return Trajectory((profile,), (0.0,), profile.duration, pts[0].copy(), pts[-1].copy())


def concatenate(pieces: Sequence[Trajectory]) -> Trajectory:
    """One trajectory that runs ``pieces`` one after the other (each starts where the last ends)."""
    segments: list[Segment] = []
    starts: list[float] = []
    t = 0.0
    for piece in pieces:
        for seg, s0 in zip(piece.segments, piece.starts, strict=True):
            segments.append(seg)
            starts.append(t + s0)
        t += piece.duration
    return Trajectory(tuple(segments), tuple(starts), t, pieces[0].start.copy(), pieces[-1].end.copy())


@dataclass(frozen=True, slots=True)
class Trajectory:
    """A chain of ruckig segments; ``sample(t)`` gives positions, velocities, accelerations."""

    segments: tuple[Segment, ...]
    starts: tuple[float, ...]
    duration: float
    start: FloatArray
    end: FloatArray

    @property
    def waypoint_times(self) -> tuple[float, ...]:
        """The time at which each waypoint after the first is reached."""
        return tuple(s + seg.duration for s, seg in zip(self.starts, self.segments, strict=True))

    def sample(self, t: float) -> tuple[FloatArray, FloatArray, FloatArray]:
        """State at time ``t`` (clamped to [0, duration])."""
        if not self.segments:
            zero = np.zeros_like(self.start)
            return self.start.copy(), zero, zero.copy()
        if t >= self.duration:
            zero = np.zeros_like(self.end)
            return self.end.copy(), zero, zero.copy()
        t = max(t, 0.0)
        k = len(self.starts) - 1
        while k > 0 and self.starts[k] > t:
            k -= 1
        p, v, a = self.segments[k].at_time(t - self.starts[k])
        return np.asarray(p), np.asarray(v), np.asarray(a)

    def position(self, t: float) -> FloatArray:
        """Positions at time ``t``."""
        return self.sample(t)[0]

    def positions(self, times: FloatArray) -> FloatArray:
        """Positions at each of the ascending ``times``, shape (N, n).

        The same values as :meth:`sample` gives, gathered without its per-call conversions (a
        planner samples a motion every 2 ms to find its peak tool speed).
        """
        out = np.empty((len(times), len(self.start)))
        k, last = 0, len(self.starts) - 1
        for i, t in enumerate(times.tolist()):
            if not self.segments or t >= self.duration:
                out[i] = self.end if self.segments else self.start
                continue
            t = max(t, 0.0)
            while k < last and self.starts[k + 1] <= t:
                k += 1
            out[i] = self.segments[k].at_time(t - self.starts[k])[0]
        return out


def stationary(q: FloatArray) -> Trajectory:
    """A trajectory that stays at ``q`` (zero duration)."""
    q = np.asarray(q, dtype=np.float64)
    return Trajectory((), (), 0.0, q.copy(), q.copy())


def _segment(
    limits: Limits,
    q0: FloatArray,
    v0: FloatArray,
    a0: FloatArray,
    q1: FloatArray,
    v1: FloatArray,
    minimum_duration: float | None,
) -> ruckig.Trajectory:
    n = limits.dof
    inp = ruckig.InputParameter(n)
    inp.current_position = [float(x) for x in q0]
    inp.current_velocity = [float(x) for x in v0]
    inp.current_acceleration = [float(x) for x in a0]
    inp.target_position = [float(x) for x in q1]
    inp.target_velocity = [float(x) for x in v1]
    inp.target_acceleration = [0.0] * n
    inp.max_velocity = [float(x) for x in limits.velocity]
    inp.max_acceleration = [float(x) for x in limits.acceleration]
    inp.max_jerk = [float(x) for x in limits.jerk]
    if limits.lower is not None and limits.upper is not None:
        inp.min_position = [float(x) for x in limits.lower]
        inp.max_position = [float(x) for x in limits.upper]
    if minimum_duration is not None and minimum_duration > 0:
        inp.minimum_duration = float(minimum_duration)
    traj = ruckig.Trajectory(n)
    result = _calculate(inp, traj, n, "motion")
    if result == ruckig.Result.ErrorPositionalLimits:
        raise TrajectoryError("the motion through these points would overshoot a joint's range")
    if result not in (ruckig.Result.Working, ruckig.Result.Finished):
        raise TrajectoryError(f"the trajectory generator failed ({result.name})")
    return traj


def _via_velocities(points: FloatArray, times: Sequence[float], limits: Limits) -> FloatArray:
    """Pass-through velocities at every waypoint (zero at both ends).

    At an inner waypoint a joint keeps moving with the smaller of its mean speeds on the two
    adjacent segments when it moves the same way on both, and stops where it reverses (the
    usual heuristic; the harmonic choice never overshoots a waypoint by much). Clipped to
    80 % of the velocity limit so the segment can still adjust.
    """
    k = len(points)
    v = np.zeros_like(points)
    for i in range(1, k - 1):
        t_in, t_out = max(times[i - 1], 1e-9), max(times[i], 1e-9)
        s_in = (points[i] - points[i - 1]) / t_in
        s_out = (points[i + 1] - points[i]) / t_out
        same = np.sign(s_in) * np.sign(s_out) > 0
        speed = np.minimum(np.abs(s_in), np.abs(s_out))
        v[i] = np.where(same, np.sign(s_in) * np.minimum(speed, 0.8 * limits.velocity), 0.0)
    return v


def _chain(
    points: FloatArray,
    vias: FloatArray,
    limits: Limits,
    minimums: Sequence[float | None],
) -> Trajectory:
    segments: list[ruckig.Trajectory] = []
    starts: list[float] = []
    t = 0.0
    a = np.zeros(limits.dof)
    for i in range(len(points) - 1):
        seg = _segment(limits, points[i], vias[i], a, points[i + 1], vias[i + 1], minimums[i])
        segments.append(seg)
        starts.append(t)
        t += seg.duration
    return Trajectory(tuple(segments), tuple(starts), t, points[0].copy(), points[-1].copy())


def _dedupe(points: FloatArray) -> FloatArray:
    keep = [points[0]]
    for p in points[1:]:
        if np.max(np.abs(p - keep[-1])) > 1e-12:
            keep.append(p)
    return np.array(keep)


def plan(
    waypoints: FloatArray | Sequence[Sequence[float]],
    limits: Limits,
    duration: float | None = None,
    relation: str = "exactly",
    segment_durations: Sequence[float | None] | None = None,
    stop_at_waypoints: bool = False,
    via_velocities: dict[int, FloatArray] | None = None,
) -> Trajectory:
    """A trajectory from ``waypoints[0]`` through every waypoint to the last.

    ``segment_durations[i]`` (optional) is the exact time of segment i (ending at waypoint
    i + 1); ``via_velocities[i]`` fixes the velocity through inner waypoint i; ``duration``
    with ``relation`` constrains the total (see the module docstring).
    Raises :class:`TrajectoryError` when the request cannot be met.
    """
    pts, fixed = _request(waypoints, limits, duration, segment_durations, via_velocities)
    if len(pts) == 1:
        if duration is not None and relation in ("exactly", "at_least") and duration > 0:
            return _hold(pts[0], limits, duration)
        return stationary(pts[0])
    # 1. time-optimal segments, stopping at every waypoint: segment time estimates
    zero = np.zeros_like(pts)
    rest = _chain(pts, zero, limits, fixed)
    if stop_at_waypoints:
        fastest = rest
        vias = zero
    else:
        vias = _passing_vias(pts, limits, fixed, rest, via_velocities or {})
        fastest = _chain(pts, vias, limits, fixed)
    _check_fixed(fastest, fixed)
    if duration is None:
        return fastest
    if relation == "at_most":
        if fastest.duration > duration + DURATION_TOLERANCE:
            raise TrajectoryError(
                f"the fastest motion within the joint limits takes {fastest.duration:.3f} s, "
                f"longer than DURATION ≤ {duration:.3f} s"
            )
        return fastest
    if fastest.duration >= duration - DURATION_TOLERANCE:
        if relation == "exactly" and fastest.duration > duration + DURATION_TOLERANCE:
            raise TrajectoryError(
                f"DURATION = {duration:.3f} s is too short: the fastest motion within the joint "
                f"limits takes {fastest.duration:.3f} s"
            )
        return fastest
    return _stretch(pts, vias, limits, fixed, fastest, duration)


def _request(
    waypoints: FloatArray | Sequence[Sequence[float]],
    limits: Limits,
    duration: float | None,
    segment_durations: Sequence[float | None] | None,
    via_velocities: dict[int, FloatArray] | None,
) -> tuple[FloatArray, list[float | None]]:
    """The checked waypoints (repeats dropped when nothing refers to them by index), segment times."""
    pts = np.asarray(waypoints, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != limits.dof or len(pts) < 1:
        raise ValueError(f"waypoints must have shape (K, {limits.dof})")
    _check_duration(duration)
    _check_points(pts)
    for d in segment_durations or ():
        _check_duration(d)
    if segment_durations is not None and len(segment_durations) != len(pts) - 1:
        raise ValueError("one segment duration (or None) per segment")
    if segment_durations is None and not via_velocities:
        pts = _dedupe(pts)
    if segment_durations is None:
        return pts, [None] * (len(pts) - 1)
    return pts, list(segment_durations)


def _passing_vias(pts: FloatArray, limits: Limits, fixed: Sequence[float | None], rest: Trajectory,
                  via_velocities: dict[int, FloatArray]) -> FloatArray:
    """The velocities through the waypoints, from the stop-at-every-waypoint times ``rest``."""
    vias = _via_velocities(pts, [s.duration for s in rest.segments], limits)
    # refine: the pass-through speeds make the segments shorter, so the mean speeds (and
    # with them the pass-through speeds) rise; a few rounds converge (densely sampled
    # straight lines need them, a handful of via points hardly change)
    best = _chain(pts, vias, limits, fixed)
    for _ in range(REFINE_ROUNDS if len(pts) > 2 else 0):
        better_vias = _via_velocities(pts, [s.duration for s in best.segments], limits)
        better = _chain(pts, better_vias, limits, fixed)
        if better.duration >= best.duration * (1 - 1e-3):
            break
        vias, best = better_vias, better
    for i, v in via_velocities.items():
        if not 0 < i < len(pts) - 1:
            raise ValueError("a fixed velocity belongs to an inner waypoint")
        over = np.abs(v) > limits.velocity + 1e-12
        if over.any():
            j = int(np.argmax(over))
            raise TrajectoryError(
                f"the velocity through via point {i} needs joint {j + 1} to move at "
                f"{abs(v[j]):.3g}, above its limit {limits.velocity[j]:.3g} (SI units)"
            )
        vias[i] = v
    return vias


def _check_points(pts: FloatArray) -> None:
    if not np.isfinite(pts).all():
        raise TrajectoryError("a waypoint has an infinite or undefined (nan) joint value")


def _check_duration(duration: float | None) -> None:
    if duration is not None and not (math.isfinite(duration) and abs(duration) <= MAX_DURATION):
        raise TrajectoryError(
            f"a duration of {duration:g} s is not possible: a motion lasts at most {MAX_DURATION:g} s")


def _check_fixed(traj: Trajectory, fixed: Sequence[float | None]) -> None:
    for i, (seg, want) in enumerate(zip(traj.segments, fixed, strict=True)):
        if want is not None and seg.duration > want + DURATION_TOLERANCE:
            raise TrajectoryError(
                f"cannot take {want:.3f} s: the fastest motion within the joint limits takes "
                f"{seg.duration:.3f} s",
                segment=i,
            )


def _stretch(
    pts: FloatArray,
    vias: FloatArray,
    limits: Limits,
    fixed: Sequence[float | None],
    fastest: Trajectory,
    duration: float,
) -> Trajectory:
    """Stretch ``fastest`` to exactly ``duration``: free segments slow down by one factor."""
    fixed_total = sum(f for f in fixed if f is not None)
    free_fast = sum(s.duration for s, f in zip(fastest.segments, fixed, strict=True) if f is None)
    if free_fast <= 0:
        raise TrajectoryError(
            f"every segment has its own DURATION (total {fixed_total:.3f} s); the motion cannot "
            f"also take {duration:.3f} s"
        )
    factor = (duration - fixed_total) / free_fast
    if factor <= 0:
        raise TrajectoryError(
            f"the via segments' durations add up to {fixed_total:.3f} s, more than {duration:.3f} s"
        )
    free_vias = vias.copy()
    # a via velocity next to a stretched segment slows down with it
    for i in range(1, len(pts) - 1):
        if fixed[i - 1] is None or fixed[i] is None:
            free_vias[i] = vias[i] / max(factor, 1.0)
    for attempt_vias in (free_vias, np.zeros_like(vias)):
        minimums: list[float | None] = [
            f if f is not None else s.duration * factor for s, f in zip(fastest.segments, fixed, strict=True)
        ]
        # the last free segment absorbs what the others could not hit exactly
        traj = _chain_exact(pts, attempt_vias, limits, minimums, duration)
        if traj is not None:
            return traj
    raise TrajectoryError(
        f"no trajectory through the via points takes exactly {duration:.3f} s within the joint "
        "limits (the fastest takes {fastest.duration:.3f} s)"
    )


def _chain_exact(
    pts: FloatArray,
    vias: FloatArray,
    limits: Limits,
    minimums: list[float | None],
    duration: float,
) -> Trajectory | None:
    segments: list[ruckig.Trajectory] = []
    starts: list[float] = []
    t = 0.0
    a = np.zeros(limits.dof)
    last = len(pts) - 2
    for i in range(len(pts) - 1):
        want = minimums[i]
        if i == last:
            want = duration - t
            if want <= 0:
                return None
        seg = _segment(limits, pts[i], vias[i], a, pts[i + 1], vias[i + 1], want)
        segments.append(seg)
        starts.append(t)
        t += seg.duration
    if abs(t - duration) > DURATION_TOLERANCE:
        return None
    return Trajectory(tuple(segments), tuple(starts), t, pts[0].copy(), pts[-1].copy())


def _hold(q: FloatArray, limits: Limits, duration: float) -> Trajectory:
    seg = _segment(limits, q, np.zeros_like(q), np.zeros_like(q), q, np.zeros_like(q), duration)
    return Trajectory((seg,), (0.0,), seg.duration, q.copy(), q.copy())


def brake(q: FloatArray, qd: FloatArray, qdd: FloatArray, limits: Limits) -> Trajectory:
    """The quickest stop from the state (q, qd, qdd) within the limits (no target position).

    Give it :func:`stop_limits_of` for a controller's stop. The joints reach rest together
    (ruckig's time synchronisation), so the arm keeps its direction in joint space; each
    joint's distance is about ``v²/(2·a)`` plus ``v·a/(2·j)`` for the jerk ramp.
    """
    n = limits.dof
    inp = ruckig.InputParameter(n)
    inp.control_interface = ruckig.ControlInterface.Velocity
    inp.current_position = [float(x) for x in q]
    inp.current_velocity = [float(x) for x in qd]
    inp.current_acceleration = [float(x) for x in qdd]
    inp.target_velocity = [0.0] * n
    inp.target_acceleration = [0.0] * n
    inp.max_velocity = [float(x) for x in limits.velocity]
    inp.max_acceleration = [float(x) for x in limits.acceleration]
    inp.max_jerk = [float(x) for x in limits.jerk]
    traj = ruckig.Trajectory(n)
    result = _calculate(inp, traj, n, "braking")
    if result not in (ruckig.Result.Working, ruckig.Result.Finished):
        raise TrajectoryError(f"the arm cannot brake ({result.name})")
    end, _, _ = traj.at_time(traj.duration)
    return Trajectory((traj,), (0.0,), traj.duration, np.asarray(q, float).copy(), np.asarray(end))


def max_abs(values: FloatArray) -> float:
    """Largest absolute entry (0 for an empty array)."""
    return float(np.max(np.abs(values))) if np.size(values) else 0.0


def sampled_extremes(traj: Trajectory, dt: float) -> tuple[FloatArray, FloatArray]:
    """Largest |velocity| and |acceleration| per joint over samples every ``dt`` seconds."""
    steps = max(1, math.ceil(traj.duration / dt))
    vmax = np.zeros_like(traj.start)
    amax = np.zeros_like(traj.start)
    for i in range(steps + 1):
        _, v, a = traj.sample(min(i * dt, traj.duration))
        vmax = np.maximum(vmax, np.abs(v))
        amax = np.maximum(amax, np.abs(a))
    return vmax, amax
