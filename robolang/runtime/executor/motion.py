"""Motions under way: set-points per tick, starting, braking within the limits, finishing; STOP."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from robolang.ir import nodes as ir
from robolang.motion import trajectory as traj_mod
from robolang.motion.trajectory import TrajectoryError
from robolang.runtime.executor.arms import find_arm
from robolang.runtime.executor.compliance import center_step, force_step
from robolang.runtime.executor.dispatch import handles
from robolang.runtime.executor.state import Env, Gen, Motion
from robolang.spatial.types import FloatArray

if TYPE_CHECKING:
    from robolang.runtime.executor.core import Executor


def setpoint(ex: Executor, m: Motion) -> FloatArray:
    """Where motion ``m`` commands its arm on this tick."""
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
    """STOP or a tripped guard: brake ``m`` to rest within its arm's limits."""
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
    limits = m.limits or traj_mod.limits_of(ex.arms[m.arm].spec.robot, 1.0)
    try:
        m.traj = traj_mod.brake(q, qd, qdd, limits)
    except TrajectoryError:
        m.traj = traj_mod.stationary(q)  # cannot happen within finite limits: stop at once
    m.t0 = ex.t
    m.force = None
    m.guards = []
    m.stopped = True
    if m.traj.duration <= 0:
        finish(ex, m)


def finish(ex: Executor, m: Motion) -> None:
    """End ``m``: its monitors are disarmed and its arm holds the last set-point."""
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
    """After an abort or error, arms in motion stop where they are (kinematic: at once)."""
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
