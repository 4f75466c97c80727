"""The PUMA solution of :func:`closed_form.puma_batch` for one pose, in plain floats, wrapped.

The same equations as the vectorised solver, written with ``math`` because numpy's per-call
overhead (≈1 µs a call, ~100 calls) would make a single pose cost ~100 µs. The wrapping of
``solve._wrap_fast`` is fused in: the shoulder and elbow joints, shared by the two
wrist branches, are wrapped once, and a joint whose range admits one 2π shift of a principal
angle is a bare range test.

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

from robolang.kinematics.ik.closed_form import (
    REACH_EPS,
    TIE_BIAS,
    WRIST_EPS,
    WRIST_SPLIT,
    PumaGeometry,
)

_PI = math.pi
_TWO_PI = 2 * math.pi

#: Per joint: (lower, upper, the 2π shifts that can bring a principal angle into range);
#: shifts None for a prismatic joint (see ``solve._joint_table``).
Table = list[tuple[float, float, "tuple[float, ...] | None"]]


def _into(x: float, lo: float, hi: float, shifts: tuple[float, ...] | None, rb: float) -> tuple[float, bool]:
    """``x`` moved by the allowed 2π shift into [lo, hi] nearest to ``rb``; (x, False) if none.

    ``rb`` is the reference plus ``TIE_BIAS`` (see ``closed_form.TIE_BIAS``).
    """
    if shifts is None or len(shifts) == 1:
        v = x + (shifts[0] if shifts else 0.0)
        return (v, True) if lo <= v <= hi else (x, False)
    best = x
    best_d = -1.0
    for s in shifts:
        v = x + s
        if lo <= v <= hi:
            d = v - rb if v >= rb else rb - v
            if best_d < 0 or d < best_d:
                best, best_d = v, d
    return best, best_d >= 0


# Written out in full on purpose: the PUMA equations in plain floats with the wrapping fused in
# reach the single-pose IK target (≤ 30 µs); every function call here costs a measurable share.
def puma_wrapped(g: PumaGeometry, m: list[list[float]], table: Table,  # noqa: C901, PLR0912, PLR0915
                 ref: list[float]) -> tuple[list[list[float]], list[bool], list[float], bool]:
    """The 8 branches (order of ``PUMA_CONFIGS``) of the flange pose ``m`` (frame 0, nested lists).

    Returns the joint values of each branch wrapped into range nearest ``ref``, whether each
    is within the joint limits, each one's squared distance to ``ref``, and whether the pose
    is reachable at all.
    """
    sqrt, atan2 = math.sqrt, math.atan2
    d2, a2, a3, d4, big_l = g.d2, g.a2, g.a3, g.d4, g.forearm
    (r00, r01, r02, m03), (r10, r11, r12, m13), (r20, r21, r22, m23) = m[0], m[1], m[2]
    px = m03 - g.d6 * r02
    py = m13 - g.d6 * r12
    pz = m23 - g.d6 * r22 - g.d1
    rho2 = px * px + py * py - d2 * d2
    rmag = sqrt(rho2) if rho2 > 0 else 0.0
    w = -pz
    q2 = rmag * rmag + w * w  # |W|², W = (r, w) the wrist centre in the arm's plane
    cos_phi = (q2 - a2 * a2 - big_l * big_l) / (2 * a2 * big_l)
    exists = rho2 >= -REACH_EPS and abs(cos_phi) <= 1 + REACH_EPS
    c = min(1.0, max(-1.0, cos_phi))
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
    above = (e_up * ka, e_up * kd, f_up * ka, f_up * kd)
    below = (e_dn * ka, e_dn * kd, f_dn * ka, f_dn * kd)
    # (c1, s1) solve p_wx = c1·r − s1·d2, p_wy = s1·r + c1·d2 (r = −a·rmag): no cos/sin
    den1 = rmag * rmag + d2 * d2
    inv1 = 1.0 / den1 if den1 > 0 else 0.0
    pr, pd, qr, qd = px * rmag, py * d2, py * rmag, px * d2
    base_angle = atan2(py, px)
    gamma = g.gamma
    (lo1, hi1, sh1), (lo2, hi2, sh2), (lo3, hi3, sh3) = table[:3]
    (lo4, hi4, sh4), (lo5, hi5, sh5), (lo6, hi6, sh6) = table[3:]
    ref1, ref2, ref3, ref4, ref5, ref6 = ref
    rb1, rb2, rb3 = ref1 + TIE_BIAS, ref2 + TIE_BIAS, ref3 + TIE_BIAS
    rb4, rb5, rb6 = ref4 + TIE_BIAS, ref5 + TIE_BIAS, ref6 + TIE_BIAS
    one4, off4 = sh4 is None or len(sh4) == 1, sh4[0] if sh4 else 0.0
    one5, off5 = sh5 is None or len(sh5) == 1, sh5[0] if sh5 else 0.0
    one6, off6 = sh6 is None or len(sh6) == 1, sh6[0] if sh6 else 0.0
    sh2 = (0.0,) if sh2 is None else sh2  # a prismatic joint (None): a range test
    sh3 = (0.0,) if sh3 is None else sh3
    rows: list[list[float]] = []
    inside: list[bool] = []
    dists: list[float] = []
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
        t1 = t1 - _TWO_PI if t1 >= _PI else (t1 + _TWO_PI if t1 < -_PI else t1)
        w1, ok1 = _into(t1, lo1, hi1, sh1, rb1)
        e1 = w1 - ref1
        for sgn, (ea, ed, fa, fd) in ((-arm, above), (arm, below)):
            t3 = sgn * phi_mag + gamma
            t2 = plane - sgn * beta
            c23 = -arm * ea - fd
            s23 = fa - arm * ed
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
                t6 = t6 - _TWO_PI if t6 >= _PI else (t6 + _TWO_PI if t6 < -_PI else t6)
            t2 = t2 - _TWO_PI if t2 >= _PI else (t2 + _TWO_PI if t2 < -_PI else t2)
            t3 = t3 - _TWO_PI if t3 >= _PI else (t3 + _TWO_PI if t3 < -_PI else t3)
            # _into, inline (the call would cost more than the test): joints 2 and 3 have two shifts
            w2, ok2, best_d = t2, False, 0.0
            for s in sh2:
                v = t2 + s
                if lo2 <= v <= hi2:
                    d = v - rb2 if v >= rb2 else rb2 - v
                    if not ok2 or d < best_d:
                        w2, ok2, best_d = v, True, d
            w3, ok3, best_d = t3, False, 0.0
            for s in sh3:
                v = t3 + s
                if lo3 <= v <= hi3:
                    d = v - rb3 if v >= rb3 else rb3 - v
                    if not ok3 or d < best_d:
                        w3, ok3, best_d = v, True, d
            ok123 = ok1 and ok2 and ok3
            e2, e3 = w2 - ref2, w3 - ref3
            d123 = e1 * e1 + e2 * e2 + e3 * e3
            f4, f6 = t4 + _PI, t6 + _PI  # the FLIP branch: θ4, θ6 turned by π, wrapped
            flip = (f4 - _TWO_PI if f4 >= _PI else f4, -t5, f6 - _TWO_PI if f6 >= _PI else f6)
            for a4, a5, a6 in ((t4, t5, t6), flip):
                # the wrist joints, 16 of the 36 wrappings: a one-shift joint inline
                if one4:
                    w4 = a4 + off4
                    ok4 = lo4 <= w4 <= hi4
                    if not ok4:
                        w4 = a4
                else:
                    w4, ok4 = _into(a4, lo4, hi4, sh4, rb4)
                if one5:
                    w5 = a5 + off5
                    ok5 = lo5 <= w5 <= hi5
                    if not ok5:
                        w5 = a5
                else:
                    w5, ok5 = _into(a5, lo5, hi5, sh5, rb5)
                if one6:
                    w6 = a6 + off6
                    ok6 = lo6 <= w6 <= hi6
                    if not ok6:
                        w6 = a6
                else:  # _into, inline: joint 6 has two or three shifts on most arms
                    w6, ok6, best_d = a6, False, 0.0
                    for s in sh6:  # type: ignore[union-attr]
                        v = a6 + s
                        if lo6 <= v <= hi6:
                            d = v - rb6 if v >= rb6 else rb6 - v
                            if not ok6 or d < best_d:
                                w6, ok6, best_d = v, True, d
                rows.append([w1, w2, w3, w4, w5, w6])
                inside.append(ok123 and ok4 and ok5 and ok6)
                e4, e5, e6 = w4 - ref4, w5 - ref5, w6 - ref6
                dists.append(d123 + e4 * e4 + e5 * e5 + e6 * e6)
    return rows, inside, dists, exists
