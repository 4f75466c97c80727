import math

import numpy as np
import pytest
from hypothesis import given, strategies as st

from robolang.spatial import (
    Axes,
    compose_rotations,
    is_rotation,
    require_rotation,
    rot_axis,
    rot_x,
    rot_y,
    rot_z,
    rotate_about_fixed,
    rotate_about_moving,
)
from tests.helpers import angles


def test_basic_rotations_match_the_seed_matrices() -> None:
    a = 0.3
    c, s = math.cos(a), math.sin(a)
    assert np.allclose(rot_x(a), [[1, 0, 0], [0, c, -s], [0, s, c]], atol=0)
    assert np.allclose(rot_y(a), [[c, 0, s], [0, 1, 0], [-s, 0, c]], atol=0)
    assert np.allclose(rot_z(a), [[c, -s, 0], [s, c, 0], [0, 0, 1]], atol=0)


def test_rotation_maps_axes_as_expected() -> None:
    # R_z(90°) takes x to y; R_x(90°) takes y to z; R_y(90°) takes z to x
    assert np.allclose(rot_z(math.pi / 2) @ [1, 0, 0], [0, 1, 0])
    assert np.allclose(rot_x(math.pi / 2) @ [0, 1, 0], [0, 0, 1])
    assert np.allclose(rot_y(math.pi / 2) @ [0, 0, 1], [1, 0, 0])


@given(angles, angles, angles)
def test_basic_rotations_are_orthonormal(a: float, b: float, c: float) -> None:
    r = rot_x(a) @ rot_y(b) @ rot_z(c)
    assert np.allclose(r.T @ r, np.eye(3), atol=1e-12)
    assert math.isclose(np.linalg.det(r), 1.0, abs_tol=1e-12)
    assert is_rotation(r)


@given(angles)
def test_inverse_is_transpose(a: float) -> None:
    # the seed: Q = R^-1 = R^T
    for r in (rot_x(a), rot_y(a), rot_z(a)):
        assert np.allclose(np.linalg.inv(r), r.T, atol=1e-12)


@given(angles, st.sampled_from([(1, 0, 0), (0, 1, 0), (0, 0, 1)]))
def test_rot_axis_agrees_with_basic_rotations(a: float, axis: tuple[int, int, int]) -> None:
    basic = {(1, 0, 0): rot_x, (0, 1, 0): rot_y, (0, 0, 1): rot_z}[axis]
    assert np.allclose(rot_axis(axis, a), basic(a), atol=1e-12)


def test_rot_axis_rejects_zero_axis() -> None:
    with pytest.raises(ValueError, match="zero vector"):
        rot_axis((0, 0, 0), 1.0)


def test_fixed_premultiplies_moving_postmultiplies() -> None:
    r = rot_x(0.4)
    step = rot_z(0.7)
    assert np.allclose(rotate_about_fixed(r, step), step @ r)
    assert np.allclose(rotate_about_moving(r, step), r @ step)
    assert not np.allclose(step @ r, r @ step)


def test_seed_composite_rotation_example() -> None:
    """φ about OY, then θ about OW (moving), then α about OU (moving): R = R_y,φ R_w,θ R_u,α.

    The seed prints R_w,θ and R_u,α transposed and writes cφ + cθ for cφ·cθ (and −sφ + cθ
    for −sφ·cθ); its other entries are right. This is the corrected result.
    """
    phi, theta, alpha = 0.3, 0.5, 0.7
    cf, sf, ct, st_, ca, sa = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta),
                               math.cos(alpha), math.sin(alpha))
    expected = np.array([
        [cf * ct, sf * sa - cf * st_ * ca, cf * st_ * sa + sf * ca],
        [st_, ct * ca, -ct * sa],
        [-sf * ct, sf * st_ * ca + cf * sa, cf * ca - sf * st_ * sa],
    ])
    r = compose_rotations([(Axes.FIXED, rot_y(phi)), (Axes.MOVING, rot_z(theta)),
                           (Axes.MOVING, rot_x(alpha))])
    assert np.allclose(r, expected, atol=1e-15)
    # the seed's matrices as printed (transposed R_w, R_u) give a different product
    printed = rot_y(phi) @ rot_z(theta).T @ rot_x(alpha).T
    assert not np.allclose(printed, expected)
    # and its "cφ + cθ" entry is not the true (0, 0) entry
    assert not math.isclose(cf + ct, expected[0, 0])


def test_require_rotation_explains() -> None:
    with pytest.raises(ValueError, match="reflection"):
        require_rotation(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match="orthonormal"):
        require_rotation(np.eye(3) * 2)
    with pytest.raises(ValueError, match="3x3"):
        require_rotation(np.eye(4))


@given(st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1))
       .filter(lambda v: sum(x * x for x in v) > 1e-3), st.floats(-math.pi, math.pi))
def test_quaternion_xyzw_round_trips(axis: tuple[float, float, float], angle: float) -> None:
    from robolang.spatial import quaternion_xyzw

    r = rot_axis(axis, angle)
    x, y, z, w = quaternion_xyzw(r)
    assert abs(x * x + y * y + z * z + w * w - 1) < 1e-12 and w >= 0
    back = np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])
    np.testing.assert_allclose(back, r, atol=1e-12)
