"""The PUMA solution of :func:`closed_form.puma_batch` for one pose, in plain floats.

The same equations as the vectorised solver, written with ``math`` because numpy's per-call
overhead (≈1 µs a call, ~100 calls) would make a single pose cost ~100 µs; this path takes
~10 µs. A differential test holds the two to 1e-12 on random poses.
"""

from __future__ import annotations

import math

from robolang.kinematics.ik.closed_form import REACH_EPS, WRIST_EPS, PumaGeometry
from robolang.spatial.types import FloatArray

_PI = math.pi


def _wrap(x: float) -> float:
    return (x + _PI) % (2 * _PI) - _PI


def puma_single(g: PumaGeometry, tf: FloatArray) -> tuple[list[tuple[float, ...]], bool]:
    """The 8 branches (order of ``PUMA_CONFIGS``) and whether they exist geometrically."""
    m = tf.tolist()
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
    r0, r1, r2 = m[0][:3], m[1][:3], m[2][:3]
    out: list[tuple[float, ...]] = []
    for arm in (1.0, -1.0):
        r = -arm * rmag
        t1 = base_angle - math.atan2(g.d2, r)
        c1, s1 = math.cos(t1), math.sin(t1)
        u0 = [c1 * r0[j] + s1 * r1[j] for j in range(3)]
        u1 = [c1 * r1[j] - s1 * r0[j] for j in range(3)]
        plane = math.atan2(w, r)
        for elbow in (1.0, -1.0):
            phi = -elbow * arm * phi_mag
            t3 = phi + g.gamma
            t2 = plane - math.atan2(big_l * math.sin(phi), g.a2 + big_l * math.cos(phi))
            t23 = t2 + t3
            c23, s23 = math.cos(t23), math.sin(t23)
            v02 = c23 * u0[2] - s23 * r2[2]
            v12 = u1[2]
            v22 = s23 * u0[2] + c23 * r2[2]
            s5 = math.hypot(v02, v12)
            t5 = math.atan2(s5, v22)
            if s5 > WRIST_EPS:
                t4 = math.atan2(v12, v02)
                v20 = s23 * u0[0] + c23 * r2[0]
                v21 = s23 * u0[1] + c23 * r2[1]
                t6 = math.atan2(v21, -v20)
            else:
                t4 = 0.0
                v00 = c23 * u0[0] - s23 * r2[0]
                t6 = math.atan2(u1[0], v00) if v22 > 0 else math.atan2(u1[0], u1[1])
            w1, w2, w3 = _wrap(t1), _wrap(t2), _wrap(t3)
            out.append((w1, w2, w3, t4, t5, t6))
            out.append((w1, w2, w3, _wrap(t4 + _PI), -t5, _wrap(t6 + _PI)))
    return out, exists
