"""The PUMA solution of :func:`closed_form.puma_batch` for one pose, in plain floats, wrapped.

The same equations as the vectorised solver, written with ``math`` because numpy's per-call
overhead (≈1 µs a call, ~100 calls) would make a single pose cost ~100 µs. The wrapping of
``solve._wrap_fast`` is fused in: the shoulder and elbow joints, shared by the two
wrist branches, are wrapped once, and a joint whose range admits one 2π shift of a principal
angle is a bare range test. A differential test holds this path and the batched one to 1e-12
on random poses.
"""

from __future__ import annotations

import math

from robolang.kinematics.ik.closed_form import REACH_EPS, WRIST_EPS, PumaGeometry

_PI = math.pi
_TWO_PI = 2 * math.pi

#: Per joint: (lower, upper, the 2π shifts that can bring a principal angle into range);
#: shifts None for a prismatic joint (see ``solve._joint_table``).
Table = list[tuple[float, float, "tuple[float, ...] | None"]]


def _into(x: float, lo: float, hi: float, shifts: tuple[float, ...] | None, r: float) -> tuple[float, bool]:
    """``x`` moved by the allowed 2π shift into [lo, hi] nearest to ``r``; (x, False) if none."""
    if shifts is None or len(shifts) == 1:
        v = x + (shifts[0] if shifts else 0.0)
        return (v, True) if lo <= v <= hi else (x, False)
    best = x
    best_d = -1.0
    for s in shifts:
        v = x + s
        if lo <= v <= hi:
            d = v - r if v >= r else r - v
            if best_d < 0 or d < best_d:
                best, best_d = v, d
    return best, best_d >= 0


def puma_wrapped(g: PumaGeometry, m: list[list[float]], table: Table,
                 ref: list[float]) -> tuple[list[list[float]], list[bool], list[float], bool]:
    """The 8 branches (order of ``PUMA_CONFIGS``) of the flange pose ``m`` (frame 0, nested lists).

    Returns the joint values of each branch wrapped into range nearest ``ref``, whether each
    is within the joint limits, each one's squared distance to ``ref``, and whether the pose
    is reachable at all.
    """
    ax, ay, az = m[0][2], m[1][2], m[2][2]
    px = m[0][3] - g.d6 * ax
    py = m[1][3] - g.d6 * ay
    pz = m[2][3] - g.d6 * az - g.d1
    rho2 = px * px + py * py - g.d2 * g.d2
    rmag = math.sqrt(rho2) if rho2 > 0 else 0.0
    big_l = g.forearm
    w = -pz
    cos_phi = (rmag * rmag + w * w - g.a2 * g.a2 - big_l * big_l) / (2 * g.a2 * big_l)
    exists = rho2 >= -REACH_EPS and abs(cos_phi) <= 1 + REACH_EPS
    phi_mag = math.acos(min(1.0, max(-1.0, cos_phi)))
    base_angle = math.atan2(py, px)
    r00, r01, r02 = m[0][0], m[0][1], m[0][2]
    r10, r11, r12 = m[1][0], m[1][1], m[1][2]
    r20, r21, r22 = m[2][0], m[2][1], m[2][2]
    (lo1, hi1, sh1), (lo2, hi2, sh2), (lo3, hi3, sh3) = table[:3]
    (lo4, hi4, sh4), (lo5, hi5, sh5), (lo6, hi6, sh6) = table[3:]
    ref1, ref2, ref3, ref4, ref5, ref6 = ref
    one4, off4 = sh4 is None or len(sh4) == 1, sh4[0] if sh4 else 0.0
    one5, off5 = sh5 is None or len(sh5) == 1, sh5[0] if sh5 else 0.0
    one6, off6 = sh6 is None or len(sh6) == 1, sh6[0] if sh6 else 0.0
    rows: list[list[float]] = []
    inside: list[bool] = []
    dists: list[float] = []
    atan2, cos, sin = math.atan2, math.cos, math.sin
    for arm in (1.0, -1.0):
        r = -arm * rmag
        t1 = base_angle - atan2(g.d2, r)
        c1, s1 = cos(t1), sin(t1)
        u00, u01, u02 = c1 * r00 + s1 * r10, c1 * r01 + s1 * r11, c1 * r02 + s1 * r12
        u10, u11, u12 = c1 * r10 - s1 * r00, c1 * r11 - s1 * r01, c1 * r12 - s1 * r02
        plane = atan2(w, r)
        w1, ok1 = _into((t1 + _PI) % _TWO_PI - _PI, lo1, hi1, sh1, ref1)
        for elbow in (1.0, -1.0):
            phi = -elbow * arm * phi_mag
            t3 = phi + g.gamma
            t2 = plane - atan2(big_l * sin(phi), g.a2 + big_l * cos(phi))
            t23 = t2 + t3
            c23, s23 = cos(t23), sin(t23)
            v02 = c23 * u02 - s23 * r22
            v22 = s23 * u02 + c23 * r22
            s5 = math.hypot(v02, u12)
            t5 = atan2(s5, v22)
            if s5 > WRIST_EPS:
                t4 = atan2(u12, v02)
                t6 = atan2(s23 * u01 + c23 * r21, -(s23 * u00 + c23 * r20))
            else:  # θ5 = 0 or π: only θ4 ± θ6 is defined; θ4 = 0
                t4 = 0.0
                t6 = atan2(u10, c23 * u00 - s23 * r20) if v22 > 0 else atan2(u10, u11)
            w2, ok2 = _into((t2 + _PI) % _TWO_PI - _PI, lo2, hi2, sh2, ref2)
            w3, ok3 = _into((t3 + _PI) % _TWO_PI - _PI, lo3, hi3, sh3, ref3)
            ok123 = ok1 and ok2 and ok3
            d123 = (w1 - ref1) ** 2 + (w2 - ref2) ** 2 + (w3 - ref3) ** 2
            flip = ((t4 + _TWO_PI) % _TWO_PI - _PI, -t5, (t6 + _TWO_PI) % _TWO_PI - _PI)  # θ + π, wrapped
            for a4, a5, a6 in ((t4, t5, t6), flip):
                # the wrist joints, 16 of the 36 wrappings: a one-shift joint inline
                if one4:
                    w4 = a4 + off4
                    ok4 = lo4 <= w4 <= hi4
                    if not ok4:
                        w4 = a4
                else:
                    w4, ok4 = _into(a4, lo4, hi4, sh4, ref4)
                if one5:
                    w5 = a5 + off5
                    ok5 = lo5 <= w5 <= hi5
                    if not ok5:
                        w5 = a5
                else:
                    w5, ok5 = _into(a5, lo5, hi5, sh5, ref5)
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
                            d = v - ref6 if v >= ref6 else ref6 - v
                            if not ok6 or d < best_d:
                                w6, ok6, best_d = v, True, d
                rows.append([w1, w2, w3, w4, w5, w6])
                inside.append(ok123 and ok4 and ok5 and ok6)
                dists.append(d123 + (w4 - ref4) ** 2 + (w5 - ref5) ** 2 + (w6 - ref6) ** 2)
    return rows, inside, dists, exists
