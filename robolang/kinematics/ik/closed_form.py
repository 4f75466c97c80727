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
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import partial

import numpy as np

from robolang.kinematics.dh import DHRow, fk_batch
from robolang.kinematics.ik.types import Arm, ArmConfig, Elbow, Wrist
from robolang.kinematics.ik.wrap import PRINCIPAL, TIE_BIAS as TIE_BIAS, JointWrap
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
    """The lengths the PUMA solution uses (m): shoulder offset d2, upper arm a2, forearm.

    The derived constants (``forearm``, ``gamma`` and the squares and products the solvers
    use) are computed once here, by the same operations the solvers once did per pose.
    """

    d1: float
    d2: float
    a2: float
    a3: float
    d4: float
    d6: float
    #: L = √(a3² + d4²), elbow to wrist centre.
    forearm: float = field(init=False)
    #: γ = atan2(d4, a3): θ3 = φ + γ, φ the elbow angle of the planar 2-link problem.
    gamma: float = field(init=False)
    d2sq: float = field(init=False, repr=False)  # d2·d2
    a2sq: float = field(init=False, repr=False)  # a2·a2
    lsq: float = field(init=False, repr=False)  # L·L
    two_a2l: float = field(init=False, repr=False)  # 2·a2·L

    def __post_init__(self) -> None:
        big_l = math.hypot(self.a3, self.d4)
        for name, value in (("forearm", big_l), ("gamma", math.atan2(self.d4, self.a3)),
                            ("d2sq", self.d2 * self.d2),
                            ("a2sq", self.a2 * self.a2), ("lsq", big_l * big_l),
                            ("two_a2l", 2 * self.a2 * big_l)):
            object.__setattr__(self, name, value)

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


def puma_batch(g: PumaGeometry, tf: FloatArray) -> Candidates:
    """All 8 PUMA branches (RIGHTY/LEFTY × ABOVE/BELOW × NOFLIP/FLIP) for poses (N, 4, 4).

    Principal angles, in [−π, π) (:func:`puma_branches` without a joint range).
    """
    q, _, exists = puma_branches(g, tf, (PRINCIPAL,) * 6, (0.0,) * 6)
    return Candidates(q, np.repeat(exists[:, None], 8, axis=1), PUMA_CONFIGS)


#: From this many poses on, a pass that may have nothing to do is first tested for it (the
#: test is dearer than the pass on fewer).
SKIP_FROM = 2048


def _principal(x: FloatArray, below: bool = True) -> FloatArray:
    """:func:`_wrap_pi`, skipping the passes no value needs (``below=False``: x ≥ −π known).

    (A masked ufunc, ``where=``, is ten times slower than these.)
    """
    big = x.size >= SKIP_FROM
    high = x >= np.pi
    if not big or high.any():
        x = np.where(high, x - 2 * np.pi, x)
    if below:
        low = x < -np.pi
        if not big or low.any():
            x = np.where(low, x + 2 * np.pi, x)
    return x


#: The signs that make the branches' arrays in one operation each: ARM (RIGHTY, LEFTY) along
#: the first axis of a (2, 2, N) array, ELBOW (ABOVE, BELOW) along the second.
_ARM = np.array([1.0, -1.0])[:, None]  # (2, 1)
_UP_DOWN = np.array([-1.0, 1.0])[:, None]  # e_up = rx − wy, e_dn = rx + wy
_DOWN_UP = np.array([1.0, -1.0])[:, None]  # f_up = wx + ry, f_dn = wx − ry
_ARM_2 = np.array([-1.0, 1.0])[:, None, None]  # c23 = ∓ea − fd, s23 = fa ∓ ed (RIGHTY: −)
_BETA = np.array([[1.0, -1.0], [-1.0, 1.0]])[:, :, None]  # θ2 = plane ± β (sgn = −ARM·ELBOW)
_T3 = np.array([[0, 1], [1, 0]])  # θ3: γ − φ for RIGHTY,ABOVE and LEFTY,BELOW, else γ + φ


# Written out in full on purpose: one pass of array arithmetic for all branches at once is
# what reaches the batched IK target (≥ 300k poses/s); helpers would copy the arrays around.
def puma_branches(g: PumaGeometry, tf: FloatArray, wraps: Sequence[JointWrap],  # noqa: PLR0915
                  ref: Sequence[float], q: FloatArray | None = None,
                  inside: np.ndarray | None = None) -> tuple[FloatArray, np.ndarray, np.ndarray]:
    """The 8 PUMA branches of poses (N, 4, 4), wrapped into range nearest ``ref``.

    Returns q (N, 8, 6) in the order of ``PUMA_CONFIGS``, whether each branch exists and is
    within the joint ranges (N, 8), and whether each pose is reachable (N,); ``q`` and
    ``inside``, when given, are filled and returned. The equations of
    :func:`puma_fast.puma_solve`, the same operations in the same order on arrays (2, N) per
    ARM, (2, 2, N) per ARM and ELBOW and (2, 2, 2, N) per branch, wrapped by the same rules:
    ³R₆ and every decision on it are bit for bit the single-pose ones, and the angles differ at
    most by the last bit of numpy's arctan2 against libm's. The wrist needs only six entries of
    ³R₆ per branch, so they are computed alone; the four more that the near-singular wrist
    needs, for those poses only.
    """
    n = tf.shape[0]
    rows = np.ascontiguousarray(tf.reshape(n, 16)[:, :12].T)  # the 12 entries, one row each
    (r00, r01, r02, m03), (r10, r11, r12, m13), (r20, r21, r22, m23) = rows[:4], rows[4:8], rows[8:]
    d2, a2, a3, d4, big_l = g.d2, g.a2, g.a3, g.d4, g.forearm
    px = m03 - g.d6 * r02
    py = m13 - g.d6 * r12
    pz = m23 - g.d6 * r22
    pz -= g.d1
    rho2 = px * px
    rho2 += py * py
    rho2 -= g.d2sq
    rmag = np.sqrt(np.maximum(rho2, 0.0))
    w = np.negative(pz, out=pz)
    q2 = rmag * rmag
    q2 += w * w
    cos_phi = q2 - g.a2sq
    cos_phi -= g.lsq
    cos_phi /= g.two_a2l
    exists = (rho2 >= -REACH_EPS) & (np.abs(cos_phi) <= 1 + REACH_EPS)
    c = np.clip(cos_phi, -1.0, 1.0, out=cos_phi)
    phi_mag = np.arccos(c)
    s_mag = np.sqrt((1.0 - c) * (1.0 + c))
    beta = np.arctan2(big_l * s_mag, a2 + big_l * c)
    x_el, y_el = big_l + a2 * c, a2 * s_mag  # e(θ23): see puma_fast.puma_solve
    q2b2 = x_el * x_el
    q2b2 += y_el * y_el
    q2b2 = np.multiply(q2, q2b2, out=q2b2)
    flat = ~(q2b2 > 0)
    if flat.any():  # the wrist centre on the shoulder (unreachable): any finite value
        q2b2[flat] = 1.0
    inv = np.sqrt(q2b2, out=q2b2)
    inv *= big_l
    inv = np.divide(1.0, inv, out=inv)
    ka, kd = a3 * inv, d4 * inv
    e_el = rmag * x_el + _UP_DOWN * (w * y_el)  # (2, N): ABOVE, BELOW
    f_el = w * x_el + _DOWN_UP * (rmag * y_el)
    ea, ed, fa, fd = e_el * ka, e_el * kd, f_el * ka, f_el * kd
    c23 = _ARM_2 * ea - fd  # (2, 2, N): ARM, ELBOW
    s23 = fa + _ARM_2 * ed
    den1 = rmag * rmag
    den1 += g.d2sq
    no_offset = ~(den1 > 0)
    if no_offset.any():  # no shoulder offset and the wrist on z0 (θ1 arbitrary)
        den1[no_offset] = 1.0
    inv1 = np.divide(1.0, den1, out=den1)
    r = -_ARM * rmag  # (2, N): RIGHTY, LEFTY
    t1 = np.arctan2(py, px) - np.arctan2(d2, r)
    c1 = (py * d2 - _ARM * (px * rmag)) * inv1
    s1 = (-_ARM * (py * rmag) - px * d2) * inv1
    if no_offset.any():
        c1 = np.where(no_offset, np.cos(t1), c1)
        s1 = np.where(no_offset, np.sin(t1), s1)
    u00, u01, u02 = c1 * r00 + s1 * r10, c1 * r01 + s1 * r11, c1 * r02 + s1 * r12
    u12 = c1 * r12 - s1 * r02
    plane = np.arctan2(w, r)
    wr1, wr2, wr3, wr4, wr5, wr6 = wraps
    ref1, ref2, ref3, ref4, ref5, ref6 = (float(v) for v in ref)
    w1, ok1 = wr1.wrap_batch(_principal(t1), ref1)
    t3 = np.stack([g.gamma - phi_mag, g.gamma + phi_mag])  # two values over the four branches
    w3, ok3 = wr3.wrap_batch(_principal(t3), ref3)
    w2, ok2 = wr2.wrap_batch(_principal(plane[:, None] + _BETA * beta), ref2)
    u00, u01, u02, u12 = u00[:, None], u01[:, None], u02[:, None], u12[:, None]
    v02 = c23 * u02 - s23 * r22
    v22 = s23 * u02 + c23 * r22
    s5 = v02 * v02
    s5 += u12 * u12
    s5 = np.sqrt(s5, out=s5)
    t5 = np.arctan2(s5, v22)
    t4 = np.arctan2(np.broadcast_to(u12, v02.shape), v02)
    t6 = np.arctan2(s23 * u01 + c23 * r21, -(s23 * u00 + c23 * r20))
    odd = np.flatnonzero(s5 <= WRIST_SPLIT)
    if odd.size:  # near the wrist singularity: θ6 from the well-conditioned θ4 ± θ6
        ai, ei, pi = np.unravel_index(odd, s5.shape)
        ck, sk = c23[ai, ei, pi], s23[ai, ei, pi]
        v00 = ck * u00[ai, 0, pi] - sk * r20[pi]
        v01 = ck * u01[ai, 0, pi] - sk * r21[pi]
        c1k, s1k = c1[ai, pi], s1[ai, pi]
        v10 = c1k * r10[pi] - s1k * r00[pi]
        v11 = c1k * r11[pi] - s1k * r01[pi]
        t4k = np.where(s5[ai, ei, pi] > WRIST_EPS, t4[ai, ei, pi], 0.0)
        t6k = np.where(v22[ai, ei, pi] > 0, np.arctan2(v10 - v01, v00 + v11) - t4k,
                       t4k + np.arctan2(v01 + v10, v11 - v00))
        t4[ai, ei, pi] = t4k
        t6[ai, ei, pi] = _wrap_pi(t6k)
    # (2, 2, 2, N): NOFLIP, and FLIP with θ4 and θ6 turned by π (wrapped) and θ5 → −θ5
    a4 = np.stack([t4, _principal(t4 + np.pi, False)], axis=2)
    a5 = np.stack([t5, -t5], axis=2)
    a6 = np.stack([t6, _principal(t6 + np.pi, False)], axis=2)
    w4, ok4 = wr4.wrap_batch(a4, ref4)
    w5, ok5 = wr5.wrap_batch(a5, ref5)
    w6, ok6 = wr6.wrap_batch(a6, ref6)
    ok123 = ok2 & ok3[_T3]
    ok123 &= ok1[:, None]
    ok123 &= exists
    ok4 &= ok5
    ok4 &= ok6
    ok4 &= ok123[:, :, None]
    q = np.empty((n, 8, 6)) if q is None else q
    inside = np.empty((n, 8), dtype=bool) if inside is None else inside
    if not q.flags.c_contiguous:
        raise ValueError("puma_branches fills a C-contiguous q")
    by_branch = q.reshape(n, 2, 2, 2, 6)  # a view (q is contiguous): filling it fills q
    by_branch[..., 0] = w1.T[:, :, None, None]
    by_branch[..., 1] = w2.transpose(2, 0, 1)[..., None]
    by_branch[..., 2] = w3[_T3].transpose(2, 0, 1)[..., None]
    q[:, :, 3] = w4.reshape(8, n).T
    q[:, :, 4] = w5.reshape(8, n).T
    q[:, :, 5] = w6.reshape(8, n).T
    inside[...] = ok4.reshape(8, n).T
    return q, inside, exists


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
