"""Denavit–Hartenberg rows and forward kinematics as the product ⁰T_n = ⁰A₁ ¹A₂ … ⁿ⁻¹A_n.

The seed's link transform (standard, distal DH):

    ⁱ⁻¹A_i = T_z,d · T_z,θ · T_x,a · T_x,α
           = [[cθ, −cα·sθ,  sα·sθ, a·cθ],
              [sθ,  cα·cθ, −sα·cθ, a·sθ],
              [ 0,     sα,     cα,    d],
              [ 0,      0,      0,    1]]

For a revolute joint θ = q + offset (d fixed); for a prismatic joint d = q + offset
(θ fixed). Everything is SI (m, rad). Batched FK is vectorised over configurations as a
structure of arrays: each frame is kept as four (3, N) column arrays (n, s, a, p), and the
product by ⁱ⁻¹A_i is written out with the zeros of A_i removed. This is hand-written rather
than ``np.matmul`` on (N, 4, 4) because it does about a third of the arithmetic and no
(N, 4, 4) temporaries; ``tests/benchmarks`` measures it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum

import numpy as np

from robolang.spatial.types import FloatArray


class JointType(Enum):
    """How a joint moves: about z_{i−1} (θ varies) or along it (d varies)."""

    REVOLUTE = "revolute"
    PRISMATIC = "prismatic"


@dataclass(frozen=True, slots=True)
class DHRow:
    """One row of a DH table, in SI units.

    ``theta`` and ``d`` are the fixed parts: for a revolute joint θ = q + ``offset`` and
    ``theta`` is unused (kept as the table's value for display); for a prismatic joint
    d = q + ``offset`` and ``d`` is unused likewise.
    """

    joint_type: JointType
    theta: float
    d: float
    a: float
    alpha: float
    offset: float = 0.0

    @property
    def is_revolute(self) -> bool:
        """True for a revolute joint."""
        return self.joint_type is JointType.REVOLUTE

    def theta_d(self, q: float) -> tuple[float, float]:
        """The (θ, d) of this row for joint value ``q``."""
        if self.is_revolute:
            return q + self.offset, self.d
        return self.theta, q + self.offset

    def fixed_theta_d(self) -> tuple[float, float]:
        """The constant (θ, d) part that follows the joint's own motion (used by URDF)."""
        if self.is_revolute:
            return self.offset, self.d
        return self.theta, self.offset


def link_transform(row: DHRow, q: float) -> FloatArray:
    """ⁱ⁻¹A_i for joint value ``q``, exactly the seed's closed form."""
    theta, d = row.theta_d(q)
    ct, st = math.cos(theta), math.sin(theta)
    ca, sa = math.cos(row.alpha), math.sin(row.alpha)
    return np.array(
        [
            [ct, -ca * st, sa * st, row.a * ct],
            [st, ca * ct, -sa * ct, row.a * st],
            [0.0, sa, ca, d],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def fk_product(rows: tuple[DHRow, ...], q: FloatArray) -> FloatArray:
    """⁰T_n by literally multiplying the A_i (reference implementation, one configuration)."""
    t = np.eye(4)
    for row, qi in zip(rows, q, strict=True):
        t = t @ link_transform(row, float(qi))
    return t


def _columns_to_matrices(cols: list[FloatArray], n: int) -> FloatArray:
    out = np.zeros((n, 4, 4))
    for j in range(4):
        out[:, :3, j] = cols[j].T
    out[:, 3, 3] = 1.0
    return out


def fk_batch(
    rows: tuple[DHRow, ...],
    q: FloatArray,
    base: FloatArray | None = None,
    tool: FloatArray | None = None,
    all_frames: bool = False,
) -> FloatArray:
    """Vectorised FK for ``q`` of shape (N, n).

    Returns ``base · ⁰T_n · tool`` of shape (N, 4, 4), or with ``all_frames`` every
    ``base · ⁰T_i`` for i = 0 … n followed by the tool frame, shape (N, n + 2, 4, 4).
    """
    qs = np.asarray(q, dtype=float)
    count, ndof = qs.shape
    b = np.eye(4) if base is None else base
    # columns n, s, a, p of the running frame, each (3, N)
    cols = [np.repeat(b[:3, j : j + 1], count, axis=1) for j in range(4)]
    frames = [_columns_to_matrices(cols, count)] if all_frames else []
    for i in range(ndof):
        row = rows[i]
        if row.is_revolute:
            theta = qs[:, i] + row.offset
            ct, st = np.cos(theta), np.sin(theta)
            d: float | FloatArray = row.d
        else:
            ct = np.full(count, math.cos(row.theta))
            st = np.full(count, math.sin(row.theta))
            d = qs[:, i] + row.offset
        c0, c1, c2, c3 = cols
        n_new = c0 * ct + c1 * st
        u = c1 * ct - c0 * st
        ca, sa = math.cos(row.alpha), math.sin(row.alpha)
        s_new = u * ca + c2 * sa
        a_new = c2 * ca - u * sa
        p_new = c3 + c2 * d
        if row.a != 0.0:
            p_new = p_new + n_new * row.a
        cols = [n_new, s_new, a_new, p_new]
        if all_frames:
            frames.append(_columns_to_matrices(cols, count))
    if all_frames:
        last = frames[-1]
        frames.append(last if tool is None else last @ tool)
        return np.stack(frames, axis=1)
    out = _columns_to_matrices(cols, count)
    return out if tool is None else out @ tool


def fk_one(
    rows: tuple[DHRow, ...],
    q: FloatArray,
    base: FloatArray | None = None,
    tool: FloatArray | None = None,
) -> FloatArray:
    """FK of one configuration: ``base · ⁰T_n · tool`` as a new (4, 4) array.

    The same column update as :func:`fk_batch`, written out on Python floats: for one pose
    numpy's per-call overhead on (3,)-sized arrays costs more than the arithmetic, and the
    executor asks for one pose at a time on every tick that moves (tests/benchmarks/bench_fk.py
    measures it against ``fk_batch`` of one row and against Pinocchio).
    """
    if base is None:
        (nx, sx, ax, px), (ny, sy, ay, py), (nz, sz, az, pz) = (1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), \
            (0.0, 0.0, 1.0, 0.0)
    else:
        (nx, sx, ax, px), (ny, sy, ay, py), (nz, sz, az, pz) = base[:3].tolist()
    for row, value in zip(rows, q.tolist(), strict=True):
        if row.joint_type is JointType.REVOLUTE:
            theta, d = value + row.offset, row.d
        else:
            theta, d = row.theta, value + row.offset
        ct, st = math.cos(theta), math.sin(theta)
        ca, sa = math.cos(row.alpha), math.sin(row.alpha)
        r = row.a
        px, py, pz = px + ax * d, py + ay * d, pz + az * d
        nx, ny, nz, ux, uy, uz = (nx * ct + sx * st, ny * ct + sy * st, nz * ct + sz * st,
                                  sx * ct - nx * st, sy * ct - ny * st, sz * ct - nz * st)
        sx, sy, sz, ax, ay, az = (ux * ca + ax * sa, uy * ca + ay * sa, uz * ca + az * sa,
                                  ax * ca - ux * sa, ay * ca - uy * sa, az * ca - uz * sa)
        px, py, pz = px + nx * r, py + ny * r, pz + nz * r
    out = np.array([[nx, sx, ax, px], [ny, sy, ay, py], [nz, sz, az, pz], [0.0, 0.0, 0.0, 1.0]])
    return out if tool is None else out @ tool
