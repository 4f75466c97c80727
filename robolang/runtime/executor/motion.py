"""Motions under way: set-points per tick, starting, braking at the stop deceleration, finishing; STOP.

Braking (STOP, a tripped monitor or guard, and through :func:`stop_all` an ABORT, a run-time
error or Ctrl-C) follows :func:`robolang.motion.trajectory.brake` with the arm's *stop*
limits (the model's ``stop_acceleration`` and ``stop_jerk``), the world stepping meanwhile. On
a dynamic backend (PyBullet) the motion ends only when the arm is at rest (no joint faster than
:data:`REST_SPEED`), at most :data:`SETTLE_TIME` after the brake's set-points end. Then a
``stop`` event reports the tool point's stop distance and the peak wrist force:
``barm stopped in 1.8 mm (peak force 12.3 N)``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from robolang.ir import nodes as ir
from robolang.motion import trajectory as traj_mod
from robolang.motion.trajectory import TrajectoryError
from robolang.runtime.executor.arms import arm_pose, find_arm, wrench_of
from robolang.runtime.executor.compliance import center_step, force_step
from robolang.runtime.executor.dispatch import handles
from robolang.runtime.executor.state import Braking, Env, Gen, Motion
from robolang.spatial.types import FloatArray

if TYPE_CHECKING:
    from robolang.runtime.executor.core import Executor

#: A braked arm on a dynamic backend is at rest when no joint moves faster than this (rad/s, m/s).
REST_SPEED = 2e-3
#: The longest wait (s) for a braked arm to come to rest after its brake's set-points end.
SETTLE_TIME = 1.0


def setpoint(ex: Executor, m: Motion) -> FloatArray:
    """Where motion ``m`` commands its arm on this tick."""
    if m.braking is not None:
        _watch(ex, m, m.braking)
    if m.centering is not None:
        return center_step(ex, m)
    if m.force is None:
        return m.traj.position(ex.t - m.t0)
    return force_step(ex, m)


def start(ex: Executor, m: Motion) -> None:
    """Set a planned motion going on its arm (one that is already there ends at once)."""
    ex.arms[m.arm].motion = m
    ex.motions.append(m)
    if m.traj.duration <= 0 and m.force is None:
        finish(ex, m)


def stop(ex: Executor, m: Motion) -> None:
    """STOP or a tripped guard: brake ``m`` to rest at its arm's stop deceleration."""
    if m.stopped or m.done:
        return
    if m.centering is not None:
        m.traj = traj_mod.stationary(m.centering.q)
        m.centering = None
    q, qd, qdd = (
        m.traj.sample(ex.t - m.t0)
        if m.force is None
        else (m.force.q, np.zeros_like(m.force.q), np.zeros_like(m.force.q))
    )
    try:
        m.traj = traj_mod.brake(q, qd, qdd, traj_mod.stop_limits_of(ex.arms[m.arm].spec.robot))
    except TrajectoryError:
        m.traj = traj_mod.stationary(q)  # cannot happen within finite limits: stop at once
    m.t0 = ex.t
    m.force = None
    m.guards = []
    m.stopped = True
    m.braking = Braking(arm_pose(ex, m.arm)[:3, 3].copy(), ex.t, _force(ex, m.arm),
                        settle_until=m.end + SETTLE_TIME)
    if m.traj.duration <= 0:
        finish(ex, m)


def stop_all(ex: Executor) -> None:
    """Brake every moving arm at its stop deceleration (an ABORT, a run-time error, Ctrl-C).

    The caller steps the world until :attr:`Executor.motions` is empty (the arms at rest).
    """
    for m in list(ex.motions):
        stop(ex, m)


def _force(ex: Executor, arm: str) -> float:
    """The wrist force's magnitude (N) on this tick."""
    return float(np.linalg.norm(wrench_of(ex, arm)[:3]))


def _watch(ex: Executor, m: Motion, b: Braking) -> None:
    """Before a tick of a braking motion: the force so far, and (dynamic backends) the joints."""
    b.peak_force = max(b.peak_force, _force(ex, m.arm))
    if not ex.backend.exact:
        b.last_q = ex.backend.joint_positions(m.arm)
        b.last_tick = ex.ticks


def _at_rest(ex: Executor, m: Motion, b: Braking) -> bool:
    """True once a braked arm has stopped: at once on an exact backend, else when its joints do."""
    if ex.backend.exact or ex.t >= b.settle_until - 1e-9:
        return True
    if b.last_q is None or b.last_tick != ex.ticks:
        return False  # no tick measured since the brake's set-points ended
    moved = traj_mod.max_abs(ex.backend.joint_positions(m.arm) - b.last_q)
    return moved < REST_SPEED * ex.dt


def _report(ex: Executor, m: Motion, b: Braking) -> None:
    """The stop event: the tool point's distance from where the brake began, the peak force."""
    peak = max(b.peak_force, _force(ex, m.arm))
    distance = float(np.linalg.norm(arm_pose(ex, m.arm)[:3, 3] - b.start))
    ex.emit(m.span, "stop", f"{m.arm} stopped in {distance * 1000:.1f} mm (peak force {peak:.1f} N)")


def finish(ex: Executor, m: Motion) -> None:
    """End ``m``: its monitors are disarmed and its arm holds the last set-point.

    A braked motion on a dynamic backend goes on (holding the brake's last set-point) until
    its arm is at rest; its end is reported as a ``stop`` event.
    """
    b = m.braking
    if b is not None:
        if not _at_rest(ex, m, b):
            return
        m.braking = None
        _report(ex, m, b)
    m.done = True
    if m in ex.motions:
        ex.motions.remove(m)
    for mon in m.monitors:
        if mon in ex.monitors:
            ex.monitors.remove(mon)
    state = ex.arms[m.arm]
    if state.motion is m:
        state.motion = None
    ex.backend.command(m.arm, m.traj.end if m.force is None else m.force.q)


def brake_all(ex: Executor) -> None:
    """Arms in motion stop where they are, at once (a second Ctrl-C; the REPL after a failed jog)."""
    for m in ex.motions:
        m.done = True
        if ex.arms[m.arm].motion is m:
            ex.arms[m.arm].motion = None
    ex.motions.clear()


@handles(ir.Stop)
def _stop_statement(ex: Executor, s: ir.Stop, env: Env) -> Gen:
    if s.arm is not None:
        state = find_arm(ex, s.arm.name, s.arm.span)
        if state.motion is not None:
            stop(ex, state.motion)
    elif env.motion is not None:
        stop(ex, env.motion)
    else:
        for m in list(ex.motions):
            stop(ex, m)
    return None
    yield
