import math

import numpy as np
import pytest
from hypothesis import given

from robolang.kinematics.dh import DHRow, JointType, link_transform
from robolang.spatial import (
    apply,
    global_scaling,
    homogeneous,
    is_rigid_transform,
    local_scaling,
    perspective,
    require_rigid_transform,
    rigid_inverse,
    rot_x,
    rot_y,
    rot_z,
    t_rot_x,
    t_rot_z,
    translation,
)
from tests.helpers import angles


def _rigid(a: float, b: float, c: float) -> np.ndarray:
    return homogeneous(rot_z(a) @ rot_y(b) @ rot_x(c), [a, 2 * b, -3 * c])


@given(angles, angles, angles)
def test_rigid_inverse_is_the_inverse(a: float, b: float, c: float) -> None:
    t = _rigid(a, b, c)
    inv = rigid_inverse(t)
    assert np.allclose(inv @ t, np.eye(4), atol=1e-12)
    assert np.allclose(inv, np.linalg.inv(t), atol=1e-12)


def test_rigid_inverse_matches_the_seed_formula() -> None:
    t = _rigid(0.3, -0.4, 1.1)
    n, s, a, p = t[:3, 0], t[:3, 1], t[:3, 2], t[:3, 3]
    inv = rigid_inverse(t)
    assert np.allclose(inv[:3, :3], t[:3, :3].T)
    assert np.allclose(inv[:3, 3], [-p @ n, -p @ s, -p @ a])
    assert inv[3].tolist() == [0, 0, 0, 1]


def test_rigid_inverse_batched() -> None:
    ts = np.stack([_rigid(0.1 * k, 0.2, -0.1 * k) for k in range(5)])
    invs = rigid_inverse(ts)
    for t, inv in zip(ts, invs, strict=True):
        assert np.allclose(inv @ t, np.eye(4), atol=1e-12)


def test_translation_and_scaling_as_the_seed_prints_them() -> None:
    assert np.allclose(apply(translation(1, 2, 3), np.array([1.0, 1.0, 1.0])), [2, 3, 4])
    assert np.allclose(apply(local_scaling(2, 3, 4), np.array([1.0, 1.0, 1.0])), [2, 3, 4])
    # global scaling: (x, y, z, 1) -> (x, y, z, s), i.e. the point divided by s
    hom = global_scaling(4.0) @ np.array([4.0, 8.0, 12.0, 1.0])
    assert hom.tolist() == [4.0, 8.0, 12.0, 4.0]
    assert np.allclose(apply(global_scaling(4.0), np.array([4.0, 8.0, 12.0])), [1, 2, 3])


def test_perspective_row() -> None:
    t = perspective([0.0, 0.0, 0.5])
    assert t[3].tolist() == [0.0, 0.0, 0.5, 1.0]
    # a point at z = 2 is divided by w = 1 + 0.5 * 2
    assert np.allclose(apply(t, np.array([2.0, 4.0, 2.0])), [1, 2, 1])
    with pytest.raises(ValueError, match="infinity"):
        apply(perspective([0.0, 0.0, -1.0]), np.array([0.0, 0.0, 1.0]))
    assert not is_rigid_transform(t)


def test_seed_composite_transform_example() -> None:
    """T = T_z,θ · T_z,d · T_x,a · T_x,α, the DH link matrix.

    Rotation α about OX, translation a along OX, translation d along OZ, then rotation θ
    about OZ, all about the fixed axes, so each pre-multiplies.
    """
    theta, d, a, alpha = 0.6, 0.2, 0.35, -1.1
    t = t_rot_z(theta) @ translation(0, 0, d) @ translation(a, 0, 0) @ t_rot_x(alpha)
    # built step by step with the pre-multiplication rule
    step = np.eye(4)
    for m in (t_rot_x(alpha), translation(a, 0, 0), translation(0, 0, d), t_rot_z(theta)):
        step = m @ step
    assert np.allclose(t, step)
    row = DHRow(JointType.REVOLUTE, 0.0, d, a, alpha)
    assert np.allclose(t, link_transform(row, theta), atol=1e-15)
    ct, st, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha), math.sin(alpha)
    assert np.allclose(t, [[ct, -ca * st, sa * st, a * ct], [st, ca * ct, -sa * ct, a * st],
                           [0, sa, ca, d], [0, 0, 0, 1]], atol=1e-15)


def test_require_rigid_transform_explains() -> None:
    bad = np.eye(4)
    bad[3, 3] = 2.0
    with pytest.raises(ValueError, match="bottom row"):
        require_rigid_transform(bad)
    with pytest.raises(ValueError, match="4x4"):
        require_rigid_transform(np.eye(3))
