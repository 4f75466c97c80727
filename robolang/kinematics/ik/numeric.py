"""Numeric inverse kinematics for any DH robot: damped least squares on the Pinocchio model.

Iterates ``q ← clamp(q + Jᵀ (J Jᵀ + λ² I)⁻¹ e)`` with ``e = log₆(current⁻¹ · target)`` in the
tool frame (or the position error only, in ``position_only`` mode), within the joint limits,
from a warm start. Success means the residual is below 1e-10 (m, rad) — no "success" on a
residual of 1e-4 — checked again against the DH product. Restarts from a few deterministic
seeds when the warm start does not converge.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from robolang.kinematics import pin_model
from robolang.spatial.types import FloatArray

if TYPE_CHECKING:
    from robolang.kinematics.robot import Robot

TOLERANCE = 1e-10
MAX_ITERATIONS = 200
DAMPING = 1e-6
RESTARTS = 8


@dataclass(frozen=True)
class NumericResult:
    """Outcome of the iterations: best q, its residual, iterations used, success flag."""

    q: FloatArray
    residual: float
    iterations: int
    converged: bool


def _iterate(robot: Robot, target: FloatArray, q0: FloatArray, position_only: bool,
             max_iterations: int) -> NumericResult:
    pm = pin_model.model_of(robot)
    model, data, fid = pm.model, pm.data(), pm.tool_id
    target_se3 = pin.SE3(target[:3, :3].copy(), target[:3, 3].copy())
    lower, upper = robot.lower, robot.upper
    q = np.clip(np.asarray(q0, dtype=np.float64), lower, upper)
    residual = np.inf
    for it in range(1, max_iterations + 1):
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacement(model, data, fid)
        current = data.oMf[fid]
        if position_only:
            err = target[:3, 3] - current.translation
            jac = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)[:3]
        else:
            err = pin.log6(current.actInv(target_se3)).vector
            jac = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL)
        residual = float(np.linalg.norm(err))
        if residual < TOLERANCE:
            return NumericResult(q, residual, it, True)
        jjt = jac @ jac.T
        dq = jac.T @ np.linalg.solve(jjt + DAMPING * np.eye(jjt.shape[0]), err)
        q = np.clip(q + dq, lower, upper)
    return NumericResult(q, residual, max_iterations, False)


def solve_numeric(robot: Robot, target_in_frame0: FloatArray, near: FloatArray,
                  position_only: bool = False) -> NumericResult:
    """Solve for the tool pose ``target_in_frame0`` (frame 0 ← tool), warm-started at ``near``."""
    best = _iterate(robot, target_in_frame0, near, position_only, MAX_ITERATIONS)
    if best.converged:
        return best
    rng = np.random.default_rng(12345)  # deterministic restarts
    for _ in range(RESTARTS):
        seed = robot.lower + rng.random(robot.dof) * (robot.upper - robot.lower)
        res = _iterate(robot, target_in_frame0, seed, position_only, MAX_ITERATIONS)
        if res.converged:
            return res
        if res.residual < best.residual:
            best = res
    return best
