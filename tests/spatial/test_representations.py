import math

import numpy as np
from hypothesis import assume, given, strategies as st

from robolang.spatial import (
    cylindrical_to_position,
    euler_zyz_to_rot,
    homogeneous,
    nsa_to_transform,
    position_to_cylindrical,
    position_to_spherical,
    rot_to_euler_zyz,
    rot_to_rpy,
    rot_x,
    rot_y,
    rot_z,
    rpy_to_rot,
    spherical_to_position,
    transform_to_nsa,
    translation,
)
from tests.helpers import angles

coords = st.floats(-5, 5, allow_nan=False)


@given(angles, angles, angles)
def test_euler_round_trip_matrix(phi: float, theta: float, psi: float) -> None:
    r = euler_zyz_to_rot(phi, theta, psi)
    assert np.allclose(euler_zyz_to_rot(*rot_to_euler_zyz(r)), r, atol=1e-9)


@given(angles, st.floats(1e-3, math.pi - 1e-3), angles)
def test_euler_round_trip_angles_off_singularity(phi: float, theta: float, psi: float) -> None:
    back = rot_to_euler_zyz(euler_zyz_to_rot(phi, theta, psi))
    assert np.allclose(back, (phi, theta, psi), atol=1e-9) or math.isclose(abs(phi), math.pi)


def test_euler_gimbal_lock_is_deterministic() -> None:
    for theta in (0.0, math.pi):
        r = euler_zyz_to_rot(0.4, theta, 0.9)
        phi, th, psi = rot_to_euler_zyz(r)
        assert phi == 0.0 and th == theta
        assert np.allclose(euler_zyz_to_rot(phi, th, psi), r, atol=1e-12)


def test_euler_is_zyz_about_moving_axes() -> None:
    assert np.allclose(euler_zyz_to_rot(0.1, 0.2, 0.3), rot_z(0.1) @ rot_y(0.2) @ rot_z(0.3))


@given(angles, angles, angles)
def test_rpy_round_trip(roll: float, pitch: float, yaw: float) -> None:
    r = rpy_to_rot(roll, pitch, yaw)
    assert np.allclose(rpy_to_rot(*rot_to_rpy(r)), r, atol=1e-9)


def test_rpy_convention_roll_about_z() -> None:
    # yaw about x first, then pitch about y, then roll about z, all fixed axes
    assert np.allclose(rpy_to_rot(0.1, 0.2, 0.3), rot_z(0.1) @ rot_y(0.2) @ rot_x(0.3))
    assert np.allclose(rot_to_rpy(rot_z(0.5)), (0.5, 0.0, 0.0))


def test_rpy_singular_pitch_is_deterministic() -> None:
    for pitch in (math.pi / 2, -math.pi / 2):
        r = rpy_to_rot(0.7, pitch, 0.2)
        roll, p, yaw = rot_to_rpy(r)
        assert roll == 0.0 and math.isclose(p, pitch)
        assert np.allclose(rpy_to_rot(roll, p, yaw), r, atol=1e-12)


@given(coords, coords, coords)
def test_cylindrical_round_trip(x: float, y: float, z: float) -> None:
    p = np.array([x, y, z])
    r, alpha, d = position_to_cylindrical(p)
    assert r >= 0
    assert np.allclose(cylindrical_to_position(r, alpha, d), p, atol=1e-12)


@given(coords, coords, coords)
def test_spherical_round_trip(x: float, y: float, z: float) -> None:
    p = np.array([x, y, z])
    r, alpha, beta = position_to_spherical(p)
    assert r >= 0 and 0 <= beta <= math.pi
    assert np.allclose(spherical_to_position(r, alpha, beta), p, atol=1e-12)


def test_singular_positions_are_deterministic() -> None:
    assert position_to_cylindrical(np.array([0.0, 0.0, 2.0])) == (0.0, 0.0, 2.0)
    assert position_to_spherical(np.zeros(3)) == (0.0, 0.0, 0.0)
    assert position_to_spherical(np.array([0.0, 0.0, -2.0])) == (2.0, 0.0, math.pi)


def test_seed_cylindrical_and_spherical_formulas() -> None:
    r, a, b = 2.0, 0.3, 0.8
    assert np.allclose(cylindrical_to_position(r, a, 1.5), [r * math.cos(a), r * math.sin(a), 1.5])
    assert np.allclose(spherical_to_position(r, a, b), [r * math.cos(a) * math.sin(b),
                                                        r * math.sin(a) * math.sin(b),
                                                        r * math.cos(b)])


@given(angles, angles, angles, coords, coords, coords)
def test_nsa_round_trip_and_pos_orient_split(a: float, b: float, c: float,
                                             x: float, y: float, z: float) -> None:
    assume(True)
    t = homogeneous(euler_zyz_to_rot(a, b, c), [x, y, z])
    n, s, app, p = transform_to_nsa(t)
    assert np.allclose(nsa_to_transform(n, s, app, p), t)
    assert np.allclose(np.cross(n, s), app, atol=1e-12)  # a = n × s for a right-handed hand
    # the seed: 0T6 = T_pos · T_orient
    t_orient = homogeneous(euler_zyz_to_rot(a, b, c))
    assert np.allclose(translation(x, y, z) @ t_orient, t)


def test_signed_zeros_on_the_axis_give_alpha_zero() -> None:
    assert position_to_cylindrical(np.array([-0.0, 0.0, 1.0]))[1] == 0.0
    assert position_to_spherical(np.array([-0.0, -0.0, 1.0])) == (1.0, 0.0, 0.0)
