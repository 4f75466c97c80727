"""Compliance: force-controlled MOVEs and CENTER's sideways yielding, each a set-point per tick."""

from __future__ import annotations

import math
from collections.abc import Callable, Generator
from typing import TYPE_CHECKING, Any

import numpy as np

from robolang.ir import nodes as ir
from robolang.kinematics.ik.types import IKStatus
from robolang.kinematics.robot import Robot
from robolang.motion.trajectory import Trajectory
from robolang.runtime.errors import RuntimeFailure
from robolang.runtime.executor.arms import arm_pose, default_arm, wrench_of
from robolang.runtime.executor.evaluation import evg
from robolang.runtime.executor.operands import finite, finite_array
from robolang.runtime.executor.planning import GUARDED_SPEED
from robolang.runtime.executor.state import Env, ForceControl, Gen, Motion, Wait
from robolang.spatial import rot_axis
from robolang.spatial.homogeneous import homogeneous
from robolang.spatial.types import FloatArray

if TYPE_CHECKING:
    from robolang.runtime.executor.core import Executor

#: Force control: admittance (m/s per N) and speed cap; angular (rad/s per N·m) and cap. In free
#: space (the force along the axis under half its target, or under CONTACT_FORCE for a target
#: of 0) the arm approaches at FORCE_ADMITTANCE per newton of error, at most at the guarded speed
#: (planning.GUARDED_SPEED: a solid contact met faster spikes far above the target); in
#: contact the gain drops so that one tick corrects a tenth of the
#: error on a contact of the backend's ``contact_stiffness`` (PyBullet's solid contacts:
#: 8 × 10⁵ N/m; the kinematic backend's stiffest surface): k·A·dt = 0.1. A faster gain makes
#: the loop ring on solid contacts.
FORCE_ADMITTANCE = 0.004
CONTACT_GAIN = 0.1
CONTACT_FORCE = 0.5  # N
FORCE_MAX_SPEED = 0.025
TORQUE_ADMITTANCE = 0.05
TORQUE_MAX_SPEED = math.radians(20)
#: CENTER: the arm moves along the fingers' axis at (left − right pinch) × this (m/s per N), capped.
CENTER_ADMITTANCE = 0.01
CENTER_MAX_SPEED = 0.05
CENTER_GAIN = 10.0  # 1/s: with both fingers touching, the offset closes with a 0.1 s time constant
CENTER_TOUCH = 0.5  # N: a finger touches
CENTER_TIMEOUT = 3.0  # s: CENTER gives up centring (and ends) this long after it began


def force_control(
    ex: Executor, mv: ir.Move, robot: Robot, nominal: Trajectory, env: Env
) -> Generator[Wait | Gen, Any, ForceControl]:
    """Force control for a MOVE with FORCE or STIFFNESS: its axes, targets and gains, evaluated."""
    frame = np.eye(4)
    if mv.force_frame is not None:
        frame = finite_array((yield from evg(ex, mv.force_frame, env)), mv.force_frame.span,
                              "FORCE_FRAME")
    in_hand = mv.force_frame_mode == "hand"
    axes: list[tuple[str, Callable[[], FloatArray], float]] = []
    for spec in mv.forces:
        axis = finite_array((yield from evg(ex, spec.axis, env)), spec.axis.span, "a force axis")
        norm = float(np.linalg.norm(axis))
        if norm < 1e-12:
            raise RuntimeFailure("E705", "a force axis cannot be the zero vector", spec.axis.span)
        value = finite((yield from evg(ex, spec.value, env)), spec.value.span, "a force or torque")
        local = frame[:3, :3] @ (axis / norm)
        arm = env.arm or default_arm(ex)
        axes.append((spec.kind, _axis_fn(ex, local, arm if in_hand else None), value))
    stiffness = []
    for s in mv.stiffness:
        stiffness.append(finite((yield from evg(ex, s, env)), s.span, "a STIFFNESS"))
    q0 = nominal.start
    control = ForceControl(
        robot, nominal, robot.fk(q0), axes, tuple(stiffness), [0.0] * len(axes), q0.copy()
    )
    return control


def _axis_fn(ex: Executor, local: FloatArray, arm: str | None) -> Callable[[], FloatArray]:
    """The world direction of a force axis: fixed (IN WORLD) or turning with the hand (IN HAND)."""
    if arm is None:
        return lambda: local
    return lambda: arm_pose(ex, arm)[:3, :3] @ local


def force_step(ex: Executor, m: Motion) -> FloatArray:
    """The set-point of a force-controlled motion on this tick (E704 where the arm cannot go)."""
    fc = m.force
    assert fc is not None
    tau = ex.t - m.t0
    q_nom = fc.nominal.position(tau)
    pose = fc.robot.fk(q_nom)
    w = wrench_of(ex, m.arm)
    p = pose[:3, 3].copy()
    r = pose[:3, :3].copy()
    for i, (kind, axis_fn, target) in enumerate(fc.axes):
        a = axis_fn()
        if kind == "force":
            along = float(np.dot(w[:3], a))
            touching = abs(along) >= (0.5 * abs(target) if target else CONTACT_FORCE)
            if touching:
                gain = min(FORCE_ADMITTANCE, CONTACT_GAIN / (ex.backend.contact_stiffness * ex.dt))
                cap = FORCE_MAX_SPEED
            else:  # in free space: approach no faster than a guarded move meets a surface
                gain, cap = FORCE_ADMITTANCE, GUARDED_SPEED
            rate = (target + along) * gain
            fc.offsets[i] += ex.dt * max(-cap, min(cap, rate))
            # the force axis is not position-controlled: replace the nominal motion along it
            p = p - a * float(np.dot(p - fc.start_pose[:3, 3], a)) + a * fc.offsets[i]
        else:
            rate = (target + float(np.dot(w[3:], a))) * TORQUE_ADMITTANCE
            fc.offsets[i] += ex.dt * max(-TORQUE_MAX_SPEED, min(TORQUE_MAX_SPEED, rate))
            r = rot_axis(a, fc.offsets[i]) @ r
    for i, k in enumerate(fc.stiffness[:3]):
        if k > 0:
            p[i] += w[i] / k
    try:
        result = fc.robot.ik(homogeneous(r, p), near=fc.q)  # nearest: continuous
    except ValueError as exc:
        raise RuntimeFailure("E704", f"force control: {exc}", m.span) from None
    if result.status is not IKStatus.OK or result.q is None:
        raise RuntimeFailure(
            "E704", f"force control took the arm where it cannot go: {result.message}", m.span
        )
    fc.q = result.q
    return result.q


def center_step(ex: Executor, m: Motion) -> FloatArray:
    """The set-point of a centring arm on this tick: it yields to the fingers' pinch forces."""
    c = m.centering
    assert c is not None
    left, right = ex.backend.pinch(m.arm)
    if left > CENTER_TOUCH and right > CENTER_TOUCH:
        # both fingers on the body: bring the hand's centre line to the body's, which lies
        # half the fingers' difference away (the left finger is on the hand's +y side)
        fl, fr = ex.backend.finger_positions(m.arm)
        rate = (fl - fr) / 2 * CENTER_GAIN
        c.settled = abs(fl - fr) < 2e-4
    else:
        # one finger touching: yield to it, the body is on its side
        rate = (left - right) * CENTER_ADMITTANCE
        c.settled = False
    rate = max(-CENTER_MAX_SPEED, min(CENTER_MAX_SPEED, rate))
    c.offset += rate * ex.dt
    pose = c.pose.copy()
    pose[:3, 3] += c.pose[:3, 1] * c.offset
    result = c.robot.ik(pose, near=c.q)
    if result.status is IKStatus.OK and result.q is not None:
        c.q = result.q
    return c.q
