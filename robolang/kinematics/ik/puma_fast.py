"""The PUMA solution of :func:`closed_form.puma_branches` for one pose, in plain floats, wrapped.

The same equations as the vectorised solver, written with ``math`` because numpy's per-call
overhead (≈1 µs a call, ~100 calls) would make a single pose cost ~100 µs. The wrapping into
the joint ranges (:mod:`robolang.kinematics.ik.wrap`, the rules the batched path applies too)
is fused in: the shoulder and elbow joints, shared by the two wrist branches (θ3 by two arms
as well), are wrapped once, and the wrist joints' common rules are written inline.

Both paths compute ³R₆ with the same sequence of +, −, ×, ÷ and √ (correctly rounded in
numpy's SIMD loops and in Python alike) from ``c1, s1, c23, s23`` found algebraically rather
than as cos/sin of the joint angles, whose numpy and libm implementations differ in the last
bit. The wrist matrix, and every decision taken on it (the wrist thresholds, the sign of
cos θ5), are therefore bit for bit the same in both paths, which is what makes the
ill-conditioned θ4 and θ6 near the wrist singularity agree (a differential test holds the two
paths to 1e-12, inside the near-singular band too).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from robolang.kinematics.ik.closed_form import (
    REACH_EPS,
    TIE_BIAS,
    WRIST_EPS,
    WRIST_SPLIT,
    PumaGeometry,
)
from robolang.kinematics.ik.wrap import AROUND, RANGE, TWO, JointWrap

_PI = math.pi
_TWO_PI = 2 * math.pi


@dataclass(frozen=True, slots=True)
class PumaKernel:
    """What :func:`puma_solve` needs of one robot, computed once (lengths, wrapping rules)."""

    geometry: PumaGeometry
    wraps: tuple[JointWrap, ...]


# Written out in full on purpose: the PUMA equations in plain floats with the wrapping fused in
# reach the single-pose IK target; every function call here costs a measurable share.
def puma_solve(k: PumaKernel, m: list[list[float]], ref: list[float],  # noqa: C901, PLR0912, PLR0915
               pick: tuple[bool, ...] | None) -> tuple[list[float], list[bool], bool, int, float]:
    """The 8 branches (order of ``PUMA_CONFIGS``) of the flange pose ``m`` (frame 0, nested lists).

    Returns the joint values of every branch, wrapped into range nearest ``ref``, one row after
    the other (48 floats); whether each branch is within the joint limits; whether the pose is
    reachable at all; and, when ``pick`` says which branches may be chosen, the index of the
    one within the limits nearest to ``ref`` (squared distance, the first of equals; −1 if
    none) and that distance (``pick`` None: −1 and inf).
    """
    sqrt, atan2 = math.sqrt, math.atan2
    g = k.geometry
    d2, a2, a3, d4, big_l, d2sq = g.d2, g.a2, g.a3, g.d4, g.forearm, g.d2sq
    (r00, r01, r02, m03), (r10, r11, r12, m13), (r20, r21, r22, m23) = m[0], m[1], m[2]
    d6 = g.d6
    px = m03 - d6 * r02
    py = m13 - d6 * r12
    pz = m23 - d6 * r22 - g.d1
    rho2 = px * px + py * py - d2sq
    rmag = sqrt(rho2) if rho2 > 0 else 0.0
    w = -pz
    q2 = rmag * rmag + w * w  # |W|², W = (r, w) the wrist centre in the arm's plane
    cos_phi = (q2 - g.a2sq - g.lsq) / g.two_a2l
    exists = rho2 >= -REACH_EPS and -1 - REACH_EPS <= cos_phi <= 1 + REACH_EPS
    c = 1.0 if cos_phi > 1.0 else (-1.0 if cos_phi < -1.0 else cos_phi)
    phi_mag = math.acos(c)
    s_mag = sqrt((1.0 - c) * (1.0 + c))  # |sin φ|, as well conditioned as the acos
    beta = atan2(big_l * s_mag, a2 + big_l * c)  # θ2 = atan2(w, r) − sgn·β, θ3 = sgn·φ + γ
    # e(θ23) = e(plane)·e(sgn·(φ − β))·e(γ) ∝ (r + i·w)·(x_el + i·sgn·y_el)·(a3 + i·d4), whose
    # modulus is L·|W|·|(x_el, y_el)|; for ARM a, ELBOW e (sgn = −a·e) this is
    # c23 = −a·E·ka − F·kd, s23 = F·ka − a·E·kd with E = rmag·x_el − e·w·y_el, F = w·x_el + e·rmag·y_el
    x_el, y_el = big_l + a2 * c, a2 * s_mag
    q2b2 = q2 * (x_el * x_el + y_el * y_el)
    if not q2b2 > 0:  # the wrist centre on the shoulder (unreachable): any finite value
        q2b2 = 1.0
    inv = 1.0 / (big_l * sqrt(q2b2))
    ka, kd = a3 * inv, d4 * inv
    rx, ry, wx, wy = rmag * x_el, rmag * y_el, w * x_el, w * y_el
    e_up, e_dn, f_up, f_dn = rx - wy, rx + wy, wx + ry, wx - ry
    ea_up, ed_up, fa_up, fd_up = e_up * ka, e_up * kd, f_up * ka, f_up * kd
    ea_dn, ed_dn, fa_dn, fd_dn = e_dn * ka, e_dn * kd, f_dn * ka, f_dn * kd
    # (c1, s1) solve p_wx = c1·r − s1·d2, p_wy = s1·r + c1·d2 (r = −a·rmag): no cos/sin
    den1 = rmag * rmag + d2sq
    inv1 = 1.0 / den1 if den1 > 0 else 0.0
    pr, pd, qr, qd = px * rmag, py * d2, py * rmag, px * d2
    base_angle = atan2(py, px)
    pi, two_pi = _PI, _TWO_PI
    wr1, wr2, wr3, wr4, wr5, wr6 = k.wraps
    ref1, ref2, ref3, ref4, ref5, ref6 = ref
    want = pick is not None
    best, best_d = -1, math.inf
    # θ3 = ∓φ + γ takes two values over the four arm/elbow branches: wrapped once each
    t3_wrapped = []
    two3, lo3, hi3, low3, high3 = wr3.kind == TWO, wr3.lo, wr3.hi, wr3.low, wr3.high
    for t3 in (g.gamma - phi_mag, g.gamma + phi_mag):
        t3 = t3 - two_pi if t3 >= pi else (t3 + two_pi if t3 < -pi else t3)
        if two3:
            w3 = t3 + high3
            if w3 > hi3:
                w3 = t3 + low3
            ok3 = lo3 <= w3 <= hi3
            if not ok3:
                w3 = t3
        else:
            w3, ok3 = wr3.wrap(t3, ref3)
        t3_wrapped.append((w3, ok3, w3 - ref3))
    minus3, plus3 = t3_wrapped
    range1, lo1, hi1 = wr1.kind == RANGE, wr1.lo, wr1.hi
    two2, lo2, hi2, low2, high2 = wr2.kind == TWO, wr2.lo, wr2.hi, wr2.low, wr2.high
    # the wrist joints (24 of the 32 wrappings): a range test each, and ±2π for joint 6
    range45 = wr4.kind == RANGE and wr5.kind == RANGE
    lo4, hi4, lo5, hi5 = wr4.lo, wr4.hi, wr5.lo, wr5.hi
    around6, lo6, hi6 = wr6.kind == AROUND, wr6.lo, wr6.hi
    rb6 = ref6 + TIE_BIAS
    down6, up6 = rb6 - pi, rb6 + pi  # AROUND: below down6 +2π is nearer, above up6 −2π
    out: list[float] = []
    inside: list[bool] = []
    idx = 0
    for arm in (1.0, -1.0):
        r = -arm * rmag
        t1 = base_angle - atan2(d2, r)
        if den1 > 0:
            c1 = (pd - arm * pr) * inv1
            s1 = (-arm * qr - qd) * inv1
        else:  # no shoulder offset and the wrist on z0: θ1 is arbitrary
            c1, s1 = math.cos(t1), math.sin(t1)
        u00, u01, u02 = c1 * r00 + s1 * r10, c1 * r01 + s1 * r11, c1 * r02 + s1 * r12
        u12 = c1 * r12 - s1 * r02
        plane = atan2(w, r)
        t1 = t1 - two_pi if t1 >= pi else (t1 + two_pi if t1 < -pi else t1)
        if range1:
            w1, ok1 = t1, lo1 <= t1 <= hi1
        else:
            w1, ok1 = wr1.wrap(t1, ref1)
        e1 = w1 - ref1
        if arm > 0:  # RIGHTY: ABOVE has sgn = −1 (θ2 = plane + β, θ3 = γ − φ), BELOW sgn = +1
            branches = ((plane + beta, minus3, -ea_up - fd_up, fa_up - ed_up),
                        (plane - beta, plus3, -ea_dn - fd_dn, fa_dn - ed_dn))
        else:
            branches = ((plane - beta, plus3, ea_up - fd_up, fa_up + ed_up),
                        (plane + beta, minus3, ea_dn - fd_dn, fa_dn + ed_dn))
        for t2, (w3, ok3, e3), c23, s23 in branches:
            v02 = c23 * u02 - s23 * r22
            v22 = s23 * u02 + c23 * r22
            s5 = sqrt(v02 * v02 + u12 * u12)
            t5 = atan2(s5, v22)
            if s5 > WRIST_SPLIT:
                t4 = atan2(u12, v02)
                t6 = atan2(s23 * u01 + c23 * r21, -(s23 * u00 + c23 * r20))
            else:  # near the wrist singularity: θ6 from the well-conditioned θ4 ± θ6
                t4 = atan2(u12, v02) if s5 > WRIST_EPS else 0.0
                u10, u11 = c1 * r10 - s1 * r00, c1 * r11 - s1 * r01
                v00 = c23 * u00 - s23 * r20
                v01 = c23 * u01 - s23 * r21
                if v22 > 0:
                    t6 = atan2(u10 - v01, v00 + u11) - t4
                else:
                    t6 = t4 + atan2(v01 + u10, u11 - v00)
                t6 = t6 - two_pi if t6 >= pi else (t6 + two_pi if t6 < -pi else t6)
            t2 = t2 - two_pi if t2 >= pi else (t2 + two_pi if t2 < -pi else t2)
            if two2:
                w2 = t2 + high2
                if w2 > hi2:
                    w2 = t2 + low2
                ok2 = lo2 <= w2 <= hi2
                if not ok2:
                    w2 = t2
            else:
                w2, ok2 = wr2.wrap(t2, ref2)
            ok123 = ok1 and ok2 and ok3
            # the FLIP branch: θ4 and θ6 turned by π (wrapped), θ5 → −θ5; NOFLIP first
            f4, f5, f6 = t4 + pi, -t5, t6 + pi
            if f4 >= pi:
                f4 -= two_pi
            if f6 >= pi:
                f6 -= two_pi
            if range45:
                ok_n = ok123 and lo4 <= t4 <= hi4 and lo5 <= t5 <= hi5
                ok_f = ok123 and lo4 <= f4 <= hi4 and lo5 <= f5 <= hi5
            else:
                t4, ok4 = wr4.wrap(t4, ref4)
                t5, ok5 = wr5.wrap(t5, ref5)
                f4, ok4_f = wr4.wrap(f4, ref4)
                f5, ok5_f = wr5.wrap(f5, ref5)
                ok_n = ok123 and ok4 and ok5
                ok_f = ok123 and ok4_f and ok5_f
            if around6:  # within π of the reference, if the range allows (always inside)
                if t6 < down6:
                    if t6 + two_pi <= hi6:
                        t6 += two_pi
                elif t6 > up6 and t6 - two_pi >= lo6:
                    t6 -= two_pi
                if f6 < down6:
                    if f6 + two_pi <= hi6:
                        f6 += two_pi
                elif f6 > up6 and f6 - two_pi >= lo6:
                    f6 -= two_pi
            else:
                t6, ok6 = wr6.wrap(t6, ref6)
                f6, ok6_f = wr6.wrap(f6, ref6)
                ok_n = ok_n and ok6
                ok_f = ok_f and ok6_f
            out += (w1, w2, w3, t4, t5, t6, w1, w2, w3, f4, f5, f6)
            inside += (ok_n, ok_f)
            if want and ok123:
                e2 = w2 - ref2
                d123 = e1 * e1 + e2 * e2 + e3 * e3
                if ok_n and pick[idx]:  # type: ignore[index]
                    e4, e5, e6 = t4 - ref4, t5 - ref5, t6 - ref6
                    d = d123 + e4 * e4 + e5 * e5 + e6 * e6
                    if d < best_d or best < 0:
                        best, best_d = idx, d
                if ok_f and pick[idx + 1]:  # type: ignore[index]
                    e4, e5, e6 = f4 - ref4, f5 - ref5, f6 - ref6
                    d = d123 + e4 * e4 + e5 * e5 + e6 * e6
                    if d < best_d or best < 0:
                        best, best_d = idx + 1, d
            idx += 2
    return out, inside, exists, best, best_d
