"""Closed-form inverse kinematics of the shipped arms, vectorised over poses with numpy.

Every solver takes flange poses in DH frame 0, ``Tf`` of shape (N, 4, 4), and returns a
:class:`Candidates`: joint values (N, S, n) of every solution branch (principal angles), a
mask (N, S) of the branches that exist geometrically, and the indicators of each branch.
Joint limits and 2π wrapping are applied afterwards (:mod:`robolang.kinematics.ik.solve`).
:func:`closed_form_for` checks a table's structure once and binds the solver to it; the
``*_batch`` functions assume that check has passed.

Derivations (in the seed's notation) are in docs/pages/inverse-kinematics.md. For a spherical
wrist whose rows have α = (−90°, 90°, 0), ``³R₆ = R_z,θ4 · R_y,θ5 · R_z,θ6``: joints 4–6 are
the Euler ZYZ angles of ``³R₆ = ⁰R₃ᵀ · ⁰R₆`` and come in two branches, NOFLIP (θ5 ≥ 0) and
FLIP (θ5 → −θ5, θ4 and θ6 turned by π). At θ5 = 0 only θ4 + θ6 is defined; the solvers
return θ4 = 0 there and the solve step moves θ4 to the current value (a singular pose).
Near it θ6 is taken from the well-conditioned θ4 ± θ6 (see :func:`wrist_zyz`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial

import numpy as np

from robolang.kinematics.dh import DHRow, fk_batch
from robolang.kinematics.ik.types import Arm, ArmConfig, Elbow, Wrist
from robolang.spatial.types import FloatArray

DEG = math.pi / 180
#: Tolerance on the geometric existence tests (cos of the elbow angle, squared radii).
REACH_EPS = 1e-10
#: At or below this |sin θ5| (the computed √(r13² + r23²) of ³R₆) the wrist is taken as singular:
#: θ4 = 0 is returned (``solve`` then keeps the current θ4) and θ6 takes θ4 ± θ6. The pose
#: then misses by at most 2·WRIST_EPS (the θ4 dropped moves the tool by ~|sin θ5|·|Δθ4|), and
#: an exactly singular pose's rounding noise (~1e-15) stays well below it.
WRIST_EPS = 1e-13
#: Below this |sin θ5| θ6 is taken from the well-conditioned θ4 + θ6 (cos θ5 > 0) or θ6 − θ4
#: (cos θ5 < 0) minus/plus θ4, not from r31, r32, whose size is sin θ5 (see :func:`wrist_zyz`).
WRIST_SPLIT = 0.1
#: Wrapping into a joint's range picks the 2π-equivalent nearest to the reference plus this:
#: of two equivalents exactly π either side of the reference (a tie, which rounding would break
#: either way) the one above it, reference + π, is taken, the same in every path (the decision
#: boundary moves to reference + π + TIE_BIAS, a value no natural pose lands on).
TIE_BIAS = 3e-10


class StructureError(ValueError):
    """The robot's DH table does not have the structure a closed-form solver assumes."""


@dataclass(frozen=True)
class Candidates:
    """All solution branches for N poses: ``q`` (N, S, n), ``exists`` (N, S)."""

    q: FloatArray
    exists: np.ndarray
    configs: tuple[ArmConfig, ...]


def _wrap_pi(x: FloatArray) -> FloatArray:
    """Angles in (−3π, 3π) into [−π, π) (as ``(x + π) mod 2π − π``, without the slow float mod)."""
    x = np.asarray(x, dtype=np.float64)
    y = np.where(x >= np.pi, x - 2 * np.pi, x)
    return np.where(y < -np.pi, y + 2 * np.pi, y)


def _require(cond: bool, what: str) -> None:
    if not cond:
        raise StructureError(what)


def _close(x: float, y: float) -> bool:
    return abs(x - y) < 1e-9


def spherical_wrist_rows(rows: tuple[DHRow, ...]) -> bool:
    """True if rows 4–6 form the spherical wrist the ZYZ solution assumes.

    (d4 may be non-zero: it places the wrist centre o4 = o5 along z3, the PUMA's forearm.)
    """
    r4, r5, r6 = rows[3], rows[4], rows[5]
    return (
        all(r.is_revolute and _close(r.offset, 0) and _close(r.a, 0) for r in (r4, r5, r6))
        and _close(r4.alpha, -90 * DEG) and _close(r5.alpha, 90 * DEG) and _close(r6.alpha, 0)
        and _close(r5.d, 0)
    )


def wrist_zyz(r36: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Both wrist branches of ``³R₆`` (…, 3, 3): arrays (…, 2, 3) of (θ4, θ5, θ6).

    ``θ5 = atan2(√(r13² + r23²), r33)`` and ``θ4 = atan2(r23, r13)``. Away from the singularity
    ``θ6 = atan2(r32, −r31)``; with |sin θ5| ≤ WRIST_SPLIT those entries are of size sin θ5
    and carry the rounding of ³R₆ divided by it, so θ6 comes from the 2×2 block instead:
    ``r21 − r12 = (1 + c5)·sin(θ4 + θ6)``, ``r11 + r22 = (1 + c5)·cos(θ4 + θ6)`` (cos θ5 > 0),
    ``r12 + r21 = (1 − c5)·sin(θ6 − θ4)``, ``r22 − r11 = (1 − c5)·cos(θ6 − θ4)`` (cos θ5 < 0).
    θ4's own error (rounding / sin θ5) is then compensated by θ6 and moves the tool by the
    rounding only. At |sin θ5| ≤ WRIST_EPS θ4 = 0 (only θ4 ± θ6 is defined).
    """
    v02, v12, v22 = r36[..., 0, 2], r36[..., 1, 2], r36[..., 2, 2]
    v00, v01, v10, v11 = r36[..., 0, 0], r36[..., 0, 1], r36[..., 1, 0], r36[..., 1, 1]
    s5 = np.sqrt(v02 * v02 + v12 * v12)
    t5 = np.arctan2(s5, v22)
    t4 = np.where(s5 > WRIST_EPS, np.arctan2(v12, v02), 0.0)
    t6_split = _wrap_pi(np.where(v22 > 0, np.arctan2(v10 - v01, v00 + v11) - t4,
                                 t4 + np.arctan2(v01 + v10, v11 - v00)))
    t6 = np.where(s5 > WRIST_SPLIT, np.arctan2(r36[..., 2, 1], -r36[..., 2, 0]), t6_split)
    noflip = np.stack([t4, t5, t6], axis=-1)
    flip = np.stack([_wrap_pi(t4 + np.pi), -t5, _wrap_pi(t6 + np.pi)], axis=-1)
    # at θ5 = 0 both branches are the same pose; keep them distinct in θ4/θ6 only
    return noflip, flip


# ------------------------------------------------------------------------------ PUMA


@dataclass(frozen=True)
class PumaGeometry:
    """The lengths the PUMA solution uses (m): shoulder offset d2, upper arm a2, forearm."""

    d1: float
    d2: float
    a2: float
    a3: float
    d4: float
    d6: float

    @property
    def forearm(self) -> float:
        """L = √(a3² + d4²), elbow to wrist centre."""
        return math.hypot(self.a3, self.d4)

    @property
    def gamma(self) -> float:
        """γ = atan2(d4, a3): θ3 = φ + γ, φ the elbow angle of the planar 2-link problem."""
        return math.atan2(self.d4, self.a3)

    @staticmethod
    def of(rows: tuple[DHRow, ...]) -> PumaGeometry:
        """Check the table has the PUMA's structure and read its lengths."""
        _require(len(rows) == 6 and all(r.is_revolute for r in rows), "6 revolute joints")
        _require(all(_close(r.offset, 0) for r in rows), "zero joint offsets")
        alphas = (-90, 0, 90, -90, 90, 0)
        _require(all(_close(r.alpha, a * DEG) for r, a in zip(rows, alphas, strict=True)),
                 "α = (−90, 0, 90, −90, 90, 0)°")
        _require(_close(rows[0].a, 0) and _close(rows[2].d, 0), "a1 = 0 and d3 = 0")
        _require(spherical_wrist_rows(rows), "a spherical wrist")
        return PumaGeometry(rows[0].d, rows[1].d, rows[1].a, rows[2].a, rows[3].d, rows[5].d)


PUMA_CONFIGS = tuple(
    ArmConfig(arm, elbow, wrist)
    for arm in (Arm.RIGHTY, Arm.LEFTY)
    for elbow in (Elbow.ABOVE, Elbow.BELOW)
    for wrist in (Wrist.NOFLIP, Wrist.FLIP)
)


# Written out in full on purpose: one pass of array arithmetic per branch is what reaches the
# batched IK target (≥ 300k poses/s); helper functions would copy the (N,) arrays between them.
def puma_batch(g: PumaGeometry, tf: FloatArray) -> Candidates:  # noqa: PLR0915
    """All 8 PUMA branches (RIGHTY/LEFTY × ABOVE/BELOW × NOFLIP/FLIP) for poses (N, 4, 4).

    The equations of :func:`puma_fast.puma_wrapped`, one (N,) array per scalar and the same
    operations in the same order (so ³R₆ is bit for bit the single-pose one): the wrist needs
    only six entries of ³R₆ per branch, so they are computed alone (building the (N, 2, 2, 3, 3)
    matrices and reading them back cost three quarters of the time); the four more that the
    near-singular wrist needs are computed for those poses only.
    """
    n = tf.shape[0]
    r0 = [np.ascontiguousarray(tf[:, 0, j]) for j in range(3)]
    r1 = [np.ascontiguousarray(tf[:, 1, j]) for j in range(3)]
    r2 = [np.ascontiguousarray(tf[:, 2, j]) for j in range(3)]
    d2, a2, a3, d4, big_l = g.d2, g.a2, g.a3, g.d4, g.forearm
    px = tf[:, 0, 3] - g.d6 * r0[2]
    py = tf[:, 1, 3] - g.d6 * r1[2]
    pz = tf[:, 2, 3] - g.d6 * r2[2] - g.d1
    rho2 = px * px + py * py - d2 * d2
    rmag = np.sqrt(np.maximum(rho2, 0.0))
    w = -pz
    q2 = rmag * rmag + w * w
    cos_phi = (q2 - a2 * a2 - big_l * big_l) / (2 * a2 * big_l)
    exists = (rho2 >= -REACH_EPS) & (np.abs(cos_phi) <= 1 + REACH_EPS)
    c = np.clip(cos_phi, -1.0, 1.0)
    phi_mag = np.arccos(c)
    s_mag = np.sqrt((1.0 - c) * (1.0 + c))
    beta = np.arctan2(big_l * s_mag, a2 + big_l * c)
    x_el, y_el = big_l + a2 * c, a2 * s_mag  # e(θ23): see puma_fast.puma_wrapped
    q2b2 = q2 * (x_el * x_el + y_el * y_el)
    flat = ~(q2b2 > 0)
    if flat.any():  # the wrist centre on the shoulder (unreachable): any finite value
        q2b2 = np.where(flat, 1.0, q2b2)
    inv = 1.0 / (big_l * np.sqrt(q2b2))
    ka, kd = a3 * inv, d4 * inv
    rx, ry, wx, wy = rmag * x_el, rmag * y_el, w * x_el, w * y_el
    e_up, e_dn, f_up, f_dn = rx - wy, rx + wy, wx + ry, wx - ry
    above = (e_up * ka, e_up * kd, f_up * ka, f_up * kd)
    below = (e_dn * ka, e_dn * kd, f_dn * ka, f_dn * kd)
    den1 = rmag * rmag + d2 * d2
    no_offset = ~(den1 > 0)
    if no_offset.any():  # no shoulder offset and the wrist on z0 (θ1 arbitrary)
        den1 = np.where(no_offset, 1.0, den1)
    inv1 = 1.0 / den1
    pr, pd, qr, qd = px * rmag, py * d2, py * rmag, px * d2
    base_angle = np.arctan2(py, px)
    q = np.empty((n, 2, 2, 2, 6))
    for ai, arm in enumerate((1.0, -1.0)):  # RIGHTY, LEFTY
        r = -arm * rmag
        t1 = base_angle - np.arctan2(d2, r)
        c1 = (pd - arm * pr) * inv1
        s1 = (-arm * qr - qd) * inv1
        if no_offset.any():
            c1 = np.where(no_offset, np.cos(t1), c1)
            s1 = np.where(no_offset, np.sin(t1), s1)
        u0 = [c1 * r0[j] + s1 * r1[j] for j in range(3)]
        u12 = c1 * r1[2] - s1 * r0[2]
        plane = np.arctan2(w, r)
        t1w = _wrap_pi(t1)
        for ei, (sgn, (ea, ed, fa, fd)) in enumerate(((-arm, above), (arm, below))):  # ABOVE, BELOW
            t3 = sgn * phi_mag + g.gamma
            t2 = plane - sgn * beta
            c23 = -arm * ea - fd
            s23 = fa - arm * ed
            v02 = c23 * u0[2] - s23 * r2[2]
            v12 = u12
            v22 = s23 * u0[2] + c23 * r2[2]
            s5 = np.sqrt(v02 * v02 + v12 * v12)
            t5 = np.arctan2(s5, v22)
            t4 = np.arctan2(v12, v02)
            t6 = np.arctan2(s23 * u0[1] + c23 * r2[1], -(s23 * u0[0] + c23 * r2[0]))
            odd = np.flatnonzero(s5 <= WRIST_SPLIT)
            if odd.size:  # near the wrist singularity: θ6 from the well-conditioned θ4 ± θ6
                ck, sk = c23[odd], s23[odd]
                v00 = ck * u0[0][odd] - sk * r2[0][odd]
                v01 = ck * u0[1][odd] - sk * r2[1][odd]
                c1k, s1k = c1[odd], s1[odd]
                v10 = c1k * r1[0][odd] - s1k * r0[0][odd]
                v11 = c1k * r1[1][odd] - s1k * r0[1][odd]
                t4k = np.where(s5[odd] > WRIST_EPS, t4[odd], 0.0)
                t6k = np.where(v22[odd] > 0, np.arctan2(v10 - v01, v00 + v11) - t4k,
                               t4k + np.arctan2(v01 + v10, v11 - v00))
                t4[odd] = t4k
                t6[odd] = _wrap_pi(t6k)
            out = q[:, ai, ei]
            out[:, :, 0] = t1w[:, None]
            out[:, :, 1] = _wrap_pi(t2)[:, None]
            out[:, :, 2] = _wrap_pi(t3)[:, None]
            out[:, 0, 3], out[:, 0, 4], out[:, 0, 5] = t4, t5, t6
            out[:, 1, 3], out[:, 1, 4], out[:, 1, 5] = _wrap_pi(t4 + np.pi), -t5, _wrap_pi(t6 + np.pi)
    return Candidates(q.reshape(n, 8, 6), np.repeat(exists[:, None], 8, axis=1), PUMA_CONFIGS)


def puma_config_of(g: PumaGeometry, q: FloatArray) -> ArmConfig:
    """The indicators of a PUMA joint vector (see :mod:`robolang.kinematics.ik.types`)."""
    t2, t3, t5 = float(q[1]), float(q[2]), float(q[4])
    r = g.a2 * math.cos(t2) + g.a3 * math.cos(t2 + t3) + g.d4 * math.sin(t2 + t3)
    arm = Arm.RIGHTY if r < 0 else Arm.LEFTY
    sign_arm = 1.0 if arm is Arm.RIGHTY else -1.0
    above = sign_arm * (g.d4 * math.cos(t3) - g.a3 * math.sin(t3)) > 0
    return ArmConfig(arm, Elbow.ABOVE if above else Elbow.BELOW,
                     Wrist.NOFLIP if math.sin(t5) >= 0 else Wrist.FLIP)


# ------------------------------------------------------------------------------ Stanford


STANFORD_CONFIGS = tuple(
    ArmConfig(arm, None, wrist) for arm in (Arm.RIGHTY, Arm.LEFTY)
    for wrist in (Wrist.NOFLIP, Wrist.FLIP)
)


def _check_stanford(rows: tuple[DHRow, ...]) -> None:
    _require(len(rows) == 6 and rows[2].joint_type.value == "prismatic"
             and rows[0].is_revolute and rows[1].is_revolute, "joints R R P + wrist")
    _require(_close(rows[0].alpha, -90 * DEG) and _close(rows[1].alpha, 90 * DEG)
             and _close(rows[2].alpha, 0), "α = (−90, 90, 0, …)°")
    _require(all(_close(r.a, 0) for r in rows[:3]), "a1 = a2 = a3 = 0")
    _require(_close(rows[0].offset, 0) and _close(rows[1].offset, 0), "zero offsets")
    _require(_close(rows[2].offset, 0), "d3 = q3")
    _require(spherical_wrist_rows(rows) and _close(rows[3].d, 0), "a spherical wrist, d4 = 0")


def stanford_batch(rows: tuple[DHRow, ...], tf: FloatArray) -> Candidates:
    """All 4 Stanford-arm branches (RIGHTY/LEFTY × NOFLIP/FLIP); d3 > 0 always."""
    n = tf.shape[0]
    d1, d2, d6 = rows[0].d, rows[1].d, rows[5].d
    pw = tf[:, :3, 3] - d6 * tf[:, :3, 2]
    px, py, pz = pw[:, 0], pw[:, 1], pw[:, 2] - d1
    rho2 = px * px + py * py - d2 * d2
    rmag = np.sqrt(np.maximum(rho2, 0.0))
    arm = np.array([1.0, -1.0])
    r = -arm[None, :] * rmag[:, None]  # r = d3·s2; RIGHTY: r < 0, as for the PUMA
    t1 = np.arctan2(py, px)[:, None] - np.arctan2(d2, r)
    t2 = np.arctan2(r, pz[:, None])
    d3 = np.broadcast_to(np.hypot(rmag, pz)[:, None], t1.shape)
    q3 = np.stack([t1, t2, d3], axis=-1)  # (N, 2, 3)
    r03 = fk_batch(rows[:3], q3.reshape(-1, 3))[:, :3, :3].reshape(n, 2, 3, 3)
    r36 = np.swapaxes(r03, -1, -2) @ tf[:, None, :3, :3]
    noflip, flip = wrist_zyz(r36)
    q = np.empty((n, 2, 2, 6))
    for k, wrist in enumerate((noflip, flip)):
        q[:, :, k, :3] = q3
        q[:, :, k, 3:] = wrist
    q[..., :2] = _wrap_pi(q[..., :2])
    exists = np.repeat((rho2 >= -REACH_EPS)[:, None], 4, axis=1)
    return Candidates(q.reshape(n, 4, 6), exists, STANFORD_CONFIGS)


def stanford_config_of(rows: tuple[DHRow, ...], q: FloatArray) -> ArmConfig:
    """RIGHTY when r = d3·sin θ2 < 0 (a positive θ2 then raises the wrist); wrist by θ5."""
    r = float(q[2]) * math.sin(float(q[1]))
    return ArmConfig(Arm.RIGHTY if r < 0 else Arm.LEFTY, None,
                     Wrist.NOFLIP if math.sin(float(q[4])) >= 0 else Wrist.FLIP)


# ------------------------------------------------------------------------------ Cartesian


CARTESIAN_CONFIGS = (ArmConfig(None, None, Wrist.NOFLIP), ArmConfig(None, None, Wrist.FLIP))


def _check_cartesian(rows: tuple[DHRow, ...]) -> None:
    _require(len(rows) == 6 and all(r.joint_type.value == "prismatic" for r in rows[:3]),
             "joints P P P + wrist")
    _require(spherical_wrist_rows(rows) and _close(rows[3].d, 0), "a spherical wrist, d4 = 0")


@dataclass(frozen=True)
class CartesianGeometry:
    """Constants of a PPP arm: o3(q) = o3(0) + [z0 z1 z2]·q, and the constant ⁰R₃."""

    inverse_axes: FloatArray  # [z0 z1 z2]⁻¹
    origin: FloatArray  # o3 at q = 0
    r03: FloatArray
    d6: float

    @staticmethod
    def of(rows: tuple[DHRow, ...]) -> CartesianGeometry:
        """Evaluate the prismatic part once (its axes do not move)."""
        zero = fk_batch(rows[:3], np.zeros((1, 3)), all_frames=True)[0]
        axes = np.column_stack([zero[0][:3, 2], zero[1][:3, 2], zero[2][:3, 2]])
        return CartesianGeometry(np.linalg.inv(axes), zero[3][:3, 3], zero[3][:3, :3], rows[5].d)


def cartesian_batch(g: CartesianGeometry, tf: FloatArray) -> Candidates:
    """Three prismatic axes (a linear system) + spherical wrist: 2 branches."""
    n = tf.shape[0]
    pw = tf[:, :3, 3] - g.d6 * tf[:, :3, 2]
    lin = (pw - g.origin) @ g.inverse_axes.T  # (N, 3)
    r36 = g.r03.T @ tf[:, :3, :3]
    noflip, flip = wrist_zyz(r36)
    q = np.empty((n, 2, 6))
    q[:, :, :3] = lin[:, None, :]
    q[:, 0, 3:] = noflip
    q[:, 1, 3:] = flip
    return Candidates(q, np.ones((n, 2), dtype=bool), CARTESIAN_CONFIGS)


def wrist_config_of(q: FloatArray) -> ArmConfig:
    """Only the wrist indicator (Cartesian arm)."""
    return ArmConfig(None, None, Wrist.NOFLIP if math.sin(float(q[4])) >= 0 else Wrist.FLIP)


# ------------------------------------------------------------------------------ cylindrical


def _check_cylindrical(rows: tuple[DHRow, ...]) -> None:
    _require(len(rows) == 3 and rows[0].is_revolute and not rows[1].is_revolute
             and not rows[2].is_revolute, "joints R P P")
    _require(_close(rows[0].alpha, 0) and _close(rows[1].alpha, -90 * DEG)
             and _close(rows[2].alpha, 0) and all(_close(r.a, 0) for r in rows)
             and _close(rows[1].theta, 0) and _close(rows[2].theta, 0)
             and _close(rows[0].offset, 0), "the cylindrical table (α = 0, −90°, 0)")


def cylindrical_batch(rows: tuple[DHRow, ...], tf: FloatArray) -> Candidates:
    """R P P: waist angle, lift, reach from the position alone (1 branch)."""
    p = tf[:, :3, 3]
    # o3 = (−s1·q3, c1·q3, d1 + q2 + offset2), q3 = reach + offset3 (see robots.md)
    t1 = np.arctan2(-p[:, 0], p[:, 1])
    q = np.stack([t1, p[:, 2] - rows[0].d - rows[1].offset,
                  np.hypot(p[:, 0], p[:, 1]) - rows[2].offset], axis=-1)
    return Candidates(q[:, None, :], np.ones((q.shape[0], 1), dtype=bool), (ArmConfig(),))


# ------------------------------------------------------------------------------ planar


PLANAR_CONFIGS = (ArmConfig(None, Elbow.ABOVE, None), ArmConfig(None, Elbow.BELOW, None))


def _check_planar2(rows: tuple[DHRow, ...]) -> None:
    _require(len(rows) == 2 and all(r.is_revolute and _close(r.alpha, 0) and _close(r.d, 0)
                                    and _close(r.offset, 0) for r in rows), "joints R R, α = 0")


def planar2_batch(rows: tuple[DHRow, ...], tf: FloatArray) -> Candidates:
    """Two-link planar arm: both elbow branches (θ2 < 0 is ABOVE, θ2 > 0 BELOW)."""
    l1, l2 = rows[0].a, rows[1].a
    x, y = tf[:, 0, 3], tf[:, 1, 3]
    c2 = (x * x + y * y - l1 * l1 - l2 * l2) / (2 * l1 * l2)
    exists = np.abs(c2) <= 1 + REACH_EPS
    t2_mag = np.arccos(np.clip(c2, -1.0, 1.0))
    t2 = np.stack([-t2_mag, t2_mag], axis=1)  # ABOVE, BELOW
    t1 = np.arctan2(y, x)[:, None] - np.arctan2(l2 * np.sin(t2), l1 + l2 * np.cos(t2))
    q = np.stack([_wrap_pi(t1), t2], axis=-1)
    return Candidates(q, np.repeat(exists[:, None], 2, axis=1), PLANAR_CONFIGS)


def planar2_full_pose(rows: tuple[DHRow, ...], tf: FloatArray) -> FloatArray:
    """The one planar2 solution of a full pose: ψ = θ1 + θ2 from the orientation.

    ``(x, y) = l1·(c1, s1) + l2·(cψ, sψ)`` gives θ1 directly, well conditioned even with the
    arm stretched (where arccos of the elbow cosine loses half the digits) and at the
    origin (where the position alone is degenerate). The caller checks the pose.
    """
    l2 = rows[1].a  # |(x, y) − l2·(cψ, sψ)| = l1 is what the caller's pose check verifies
    psi = math.atan2(tf[1, 0], tf[0, 0])
    t1 = math.atan2(tf[1, 3] - l2 * math.sin(psi), tf[0, 3] - l2 * math.cos(psi))
    t2 = (psi - t1 + math.pi) % (2 * math.pi) - math.pi
    return np.array([t1, t2])


def planar2_config_of(q: FloatArray) -> ArmConfig:
    """ABOVE when sin θ2 < 0 (the elbow on the +y side of a target on +x), else BELOW."""
    return ArmConfig(None, Elbow.ABOVE if math.sin(float(q[1])) < 0 else Elbow.BELOW, None)


# ------------------------------------------------------------------------------ registry


@dataclass(frozen=True)
class ClosedForm:
    """A robot's closed-form solver, bound to its (checked) table."""

    kind: str  # the model file's ``ik`` key: puma560, stanford, cartesian, cylindrical, planar2
    batch: Callable[[FloatArray], Candidates]
    config_of: Callable[[FloatArray], ArmConfig]
    puma: PumaGeometry | None = None  # the PUMA's lengths (its float-only path uses them)


def _no_indicators(q: FloatArray) -> ArmConfig:
    return ArmConfig()


def closed_form_for(kind: str, rows: tuple[DHRow, ...]) -> ClosedForm | None:
    """The closed form a model's ``ik`` key names, or ``None`` for ``numeric``/unknown keys.

    Raises :class:`StructureError` when the table does not have the structure it assumes.
    """
    if kind == "puma560":
        g = PumaGeometry.of(rows)
        return ClosedForm(kind, partial(puma_batch, g), partial(puma_config_of, g), g)
    if kind == "stanford":
        _check_stanford(rows)
        return ClosedForm(kind, partial(stanford_batch, rows), partial(stanford_config_of, rows))
    if kind == "cartesian":
        _check_cartesian(rows)
        return ClosedForm(kind, partial(cartesian_batch, CartesianGeometry.of(rows)),
                          wrist_config_of)
    if kind == "cylindrical":
        _check_cylindrical(rows)
        return ClosedForm(kind, partial(cylindrical_batch, rows), _no_indicators)
    if kind == "planar2":
        _check_planar2(rows)
        return ClosedForm(kind, partial(planar2_batch, rows), planar2_config_of)
    return None
