"""Straight-line Cartesian paths: poses interpolated linearly (position) and by slerp (rotation).

:func:`straight_line` samples the path densely, solves inverse kinematics at every sample
starting from the current joints (each solution nearest the previous one, in the start's
configuration) and checks the whole path *before* the arm moves: every sample reachable,
within the joint limits, away from singularities, in one configuration, and without joint
jumps between samples. The joint samples are then time-parameterised along the path by
:func:`robolang.motion.trajectory.plan`, which passes through them without stopping.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robolang.kinematics.ik.types import IKStatus
from robolang.kinematics.robot import Robot
from robolang.spatial import slerp
from robolang.spatial.homogeneous import homogeneous
from robolang.spatial.rotation import axis_angle
from robolang.spatial.types import FloatArray

#: Sample spacing along the path: 5 mm of travel or 2° of rotation, whichever is finer.
STEP_LENGTH = 0.005
STEP_ANGLE = math.radians(2.0)
#: Between two samples no joint may move more than this (else the path crosses a singularity).
MAX_JOINT_STEP = math.radians(15.0)
#: A longer straight line (metres) is refused at once: no arm reaches that far, and sampling it
#: would take forever (a fuzzed DEPARTURE of 1e308 inches).
MAX_LENGTH = 1000.0


class PathError(ValueError):
    """The straight line cannot be followed; ``fraction`` is how far along the problem is."""

    def __init__(self, message: str, fraction: float) -> None:
        super().__init__(message)
        self.fraction = fraction


@dataclass(frozen=True, slots=True)
class CartesianPath:
    """Joint samples along a straight line and the pose fraction of each."""

    joints: FloatArray  # (K, n)
    fractions: FloatArray  # (K,)


def interpolate(start: FloatArray, end: FloatArray, s: float) -> FloatArray:
    """The pose a fraction ``s`` along the straight line from ``start`` to ``end``."""
    p = (1.0 - s) * start[:3, 3] + s * end[:3, 3]
    return homogeneous(slerp(start[:3, :3], end[:3, :3], s), p)


def sample_count(start: FloatArray, end: FloatArray) -> int:
    """How many segments the path is cut into (at least 2)."""
    length = float(np.linalg.norm(end[:3, 3] - start[:3, 3]))
    _, angle = axis_angle(start[:3, :3].T @ end[:3, :3])
    return max(2, math.ceil(length / STEP_LENGTH), math.ceil(angle / STEP_ANGLE))


def straight_line(robot: Robot, q_start: FloatArray, end: FloatArray) -> CartesianPath:
    """Joint samples that move the tool from ``fk(q_start)`` to ``end`` in a straight line.

    Each sample takes the solution nearest the previous one. Passing *through* the wrist
    singularity with the other joints still (θ5 changing sign, the FLIP indicator with it) is
    smooth and allowed; what is refused is a sample out of reach or range, another
    singularity, or a jump of any joint (a change of arm or elbow configuration, or spinning
    the wrist near its singularity). Raises :class:`PathError` naming the first problem and
    where along the path it is.
    """
    start = robot.fk(q_start)
    if not np.isfinite(end).all():
        raise PathError("the straight line ends at an infinite or undefined (nan) pose", 0.0)
    if float(np.max(np.abs(end[:3, 3] - start[:3, 3]))) > MAX_LENGTH:
        raise PathError(f"the straight line ends more than {MAX_LENGTH:g} m away, far out of reach", 1.0)
    k = sample_count(start, end)
    config = robot.config_of(q_start)
    q_prev = np.asarray(q_start, dtype=np.float64)
    out = [q_prev]
    for i in range(1, k + 1):
        s = i / k
        result = robot.ik(interpolate(start, end, s), near=q_prev)
        where = f"{100 * s:.0f} % along the straight line"
        if result.q is None or result.status in (IKStatus.UNREACHABLE, IKStatus.JOINT_LIMIT,
                                                  IKStatus.NOT_CONVERGED):
            raise PathError(f"{where}: {result.message}", s)
        wrist_only = result.status is IKStatus.SINGULAR and "wrist (" in result.message and \
            "shoulder" not in result.message and "elbow" not in result.message
        if result.status is not IKStatus.OK and not wrist_only:
            raise PathError(f"{where} the arm would pass a singularity: {result.message}", s)
        step = float(np.max(np.abs(result.q - q_prev)))
        if step > MAX_JOINT_STEP:
            now = result.config
            if now is not None and (now.arm != config.arm or now.elbow != config.elbow):
                raise PathError(
                    f"{where} the arm would have to change configuration from {config} to {now}", s)
            raise PathError(
                f"{where} a joint would jump {math.degrees(step):.0f}° between samples "
                f"{1e3 * STEP_LENGTH:g} mm apart: the line passes too close to a singularity", s)
        q_prev = result.q
        if result.config is not None:
            config = result.config
        out.append(q_prev)
    return CartesianPath(np.array(out), np.linspace(0.0, 1.0, k + 1))
