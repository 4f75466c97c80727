"""The seed's AL and AML frame definitions compute the same frames; EULERROT against AL's ROT.

The seed writes AL's ``ROT(X, 180*grad)`` as AML's ``EULERROT(<180, 0, 0>)`` and ``ROT(Z, 90*grad)``
as ``EULERROT(<0, 0, 90>)``: EULERROT(<a, b, c>) = Rz(c)·Ry(b)·Rx(a) (a about x first, fixed axes).
The expected matrices here are written out by hand, not computed with robolang.spatial.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, strategies as st

from robolang import aml
from robolang.al import check_file as check_al_file, check_text as check_al_text
from robolang.runtime.evaluate import assignments
from tests.aml.util import INCH
from tests.conftest import REPO

AL_SEED = Path("programs/al/seed/01_posicion_y_lugar_de_trabajo.al")
AML_SEED = Path("programs/aml/seed/01_posicion_y_lugar_de_trabajo.aml")
NAMES = {"base", "bloque", "alimentador", "T6", "E", "punta_tornillo", "cabeza_tornillo", "taladro_bloque"}


def rx(deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def ry(deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rz(deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def pose(rot: np.ndarray, inches: tuple[float, float, float]) -> np.ndarray:
    out = np.eye(4)
    out[:3, :3] = rot
    out[:3, 3] = np.array(inches) * INCH
    return out


@pytest.fixture(scope="module")
def frames() -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    al = check_al_file(REPO / AL_SEED)
    am = aml.check_file(REPO / AML_SEED)
    assert al.ok and am.ok
    assert al.program is not None and am.program is not None
    return assignments(al.program), assignments(am.program)


def test_both_seeds_define_the_same_names(frames: tuple[dict, dict]) -> None:
    al, am = frames
    assert set(al) == set(am) == NAMES


@pytest.mark.parametrize("name", sorted(NAMES))
def test_the_frames_are_equal_name_by_name(frames: tuple[dict, dict], name: str) -> None:
    al, am = frames
    assert al[name].shape == am[name].shape == (4, 4)
    np.testing.assert_allclose(am[name], al[name], rtol=0, atol=1e-12)


@pytest.mark.parametrize(
    ("name", "expected"),
    [
        ("base", pose(np.eye(3), (20, 0, 15))),
        ("bloque", pose(np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]]), (20, 15, 0))),
        ("alimentador", pose(np.eye(3), (25, 20, 0))),
        # T6 = base · (Rx(180°), 15 in along x): the tool points down
        ("T6", pose(np.diag([1.0, -1.0, -1.0]), (35, 0, 15))),
        # E = T6 · 5 in along T6's z, which points down the world's z
        ("E", pose(np.diag([1.0, -1.0, -1.0]), (35, 0, 10))),
        ("punta_tornillo", pose(np.eye(3), (25, 20, 0))),
        ("cabeza_tornillo", pose(np.eye(3), (25, 20, 1))),
        # bloque turned 90° about z takes (0, 2, 3) to (-2, 0, 3)
        ("taladro_bloque", pose(np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]]), (18, 15, 3))),
    ],
)
def test_the_frames_against_hand_computed_matrices(
    frames: tuple[dict, dict], name: str, expected: np.ndarray
) -> None:
    al, am = frames
    np.testing.assert_allclose(am[name], expected, rtol=0, atol=1e-12)
    np.testing.assert_allclose(al[name], expected, rtol=0, atol=1e-12)


def test_every_frame_is_rigid(frames: tuple[dict, dict]) -> None:
    _, am = frames
    for name, m in am.items():
        r = m[:3, :3]
        np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-12, err_msg=name)
        assert np.linalg.det(r) == pytest.approx(1.0, abs=1e-12), name
        np.testing.assert_array_equal(m[3], [0, 0, 0, 1])


# ---- EULERROT as a property ---------------------------------------------------------------

angles = st.floats(-720, 720, allow_nan=False).map(lambda v: round(v, 6))


def _text(v: float) -> str:
    return f"{v:.6f}"


def aml_value(expr: str) -> np.ndarray:
    checked = aml.check_text(f"r = {expr};")
    assert checked.ok and checked.program is not None, checked.diagnostics
    return np.asarray(assignments(checked.program)["r"])


def al_value(expr: str) -> np.ndarray:
    checked = check_al_text(f"r ← {expr}")
    assert checked.ok and checked.program is not None, checked.diagnostics
    return np.asarray(assignments(checked.program)["r"])


@given(angles)
def test_eulerrot_first_angle_is_al_rot_about_x(a: float) -> None:
    np.testing.assert_allclose(
        aml_value(f"EULERROT(<{_text(a)}, 0, 0>)"), al_value(f"ROT(X, {_text(a)}*deg)"), atol=1e-12
    )
    np.testing.assert_allclose(aml_value(f"EULERROT(<{_text(a)}, 0, 0>)"), rx(a), atol=1e-12)


@given(angles)
def test_eulerrot_second_angle_is_al_rot_about_y(b: float) -> None:
    np.testing.assert_allclose(
        aml_value(f"EULERROT(<0, {_text(b)}, 0>)"), al_value(f"ROT(Y, {_text(b)}*deg)"), atol=1e-12
    )


@given(angles)
def test_eulerrot_third_angle_is_al_rot_about_z(c: float) -> None:
    np.testing.assert_allclose(
        aml_value(f"EULERROT(<0, 0, {_text(c)}>)"), al_value(f"ROT(Z, {_text(c)}*deg)"), atol=1e-12
    )
    np.testing.assert_allclose(aml_value(f"EULERROT(<0, 0, {_text(c)}>)"), rz(c), atol=1e-12)


@given(angles, angles, angles)
def test_eulerrot_is_rz_ry_rx(a: float, b: float, c: float) -> None:
    got = aml_value(f"EULERROT(<{_text(a)}, {_text(b)}, {_text(c)}>)")
    np.testing.assert_allclose(got, rz(c) @ ry(b) @ rx(a), atol=1e-12)
    al = al_value(f"ROT(Z, {_text(c)}*deg) * ROT(Y, {_text(b)}*deg) * ROT(X, {_text(a)}*deg)")
    np.testing.assert_allclose(got, al, atol=1e-12)


def test_eulerrot_is_not_the_other_order() -> None:
    got = aml_value("EULERROT(<90, 90, 0>)")
    np.testing.assert_allclose(got, ry(90) @ rx(90), atol=1e-12)
    assert not np.allclose(got, rx(90) @ ry(90), atol=1e-6)


@given(angles, angles, angles, st.tuples(*(st.integers(-50, 50) for _ in range(3))))
def test_a_frame_literal_matches_al_frame(a: float, b: float, c: float, p: tuple[int, int, int]) -> None:
    x, y, z = p
    got = aml_value(f"<<{x}, {y}, {z}>, EULERROT(<{_text(a)}, {_text(b)}, {_text(c)}>)>")
    al = al_value(
        f"FRAME(ROT(Z, {_text(c)}*deg) * ROT(Y, {_text(b)}*deg) * ROT(X, {_text(a)}*deg), "
        f"VECTOR({x}, {y}, {z})*inches)"
    )
    np.testing.assert_allclose(got, al, atol=1e-12)
    np.testing.assert_allclose(got, pose(rz(c) @ ry(b) @ rx(a), (x, y, z)), atol=1e-12)
