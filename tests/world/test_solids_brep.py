"""Solids, CSG and the boundary representation: volumes, face names, the graph, mass properties."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from robolang.gdp import solids as sd
from robolang.gdp.brep import brep
from robolang.gdp.mass import mass_properties

sizes = st.floats(0.01, 0.2)


def _polygon_area(r: float, n: int) -> float:
    return 0.5 * n * r * r * math.sin(2 * math.pi / n)


@given(sizes, sizes, sizes)
def test_cuboid_volume_faces_and_graph(dx: float, dy: float, dz: float) -> None:
    box = sd.cuboid("B", dx, dy, dz)
    assert box.volume == pytest.approx(dx * dy * dz, rel=1e-12)
    rep = brep(box, "B")
    assert list(rep.faces) == [f"B_cara{k}" for k in range(1, 7)]
    assert (len(rep.vertices), len(rep.edges)) == (8, 12)
    normals = {name: tuple(np.round(f.normal, 12)) for name, f in rep.faces.items()}
    assert normals["B_cara1"] == (0, 0, -1) and normals["B_cara3"] == (0, 0, 1)  # bottom, top
    assert normals["B_cara2"] == (0, -1, 0) and normals["B_cara6"] == (1, 0, 0)
    assert rep.faces["B_cara3"].centroid[2] == pytest.approx(dz)
    assert rep.faces["B_cara3"].area == pytest.approx(dx * dy, rel=1e-12)
    assert sorted(rep.adjacent("B_cara3")) == ["B_cara2", "B_cara4", "B_cara5", "B_cara6"]


@given(st.floats(0.01, 0.1), st.floats(0.005, 0.05), st.integers(3, 40))
def test_prism_volume_and_faces(length: float, radius: float, n: int) -> None:
    cyl = sd.cylinder("C", length, radius, n)
    assert cyl.volume == pytest.approx(length * _polygon_area(radius, n), rel=1e-9)
    rep = brep(cyl, "C")
    assert len(rep.faces) == n + 2 and len(rep.edges) == 3 * n and len(rep.vertices) == 2 * n
    assert rep.euler_characteristic() == 2
    side = rep.faces["C_cara3"]  # the first side faces +x
    assert side.normal == pytest.approx([1, 0, 0], abs=1e-12)


@settings(max_examples=50)
@given(st.floats(0.01, 0.1), st.floats(0.01, 0.1), st.floats(-0.08, 0.08), st.floats(-0.08, 0.08))
def test_booleans_satisfy_inclusion_exclusion(a: float, b: float, ox: float, oy: float) -> None:
    s1 = sd.cuboid("P", a, a, a)
    s2 = sd.cuboid("Q", b, b, b).translated((ox, oy, 0.0))
    union = s1.combined(s2, "union").volume
    inter = s1.combined(s2, "intersection").volume
    diff = s1.combined(s2, "difference").volume
    assert union == pytest.approx(s1.volume + s2.volume - inter, rel=1e-9, abs=1e-15)
    assert diff == pytest.approx(s1.volume - inter, rel=1e-9, abs=1e-15)
    overlap = max(0.0, min(a / 2, ox + b / 2) - max(-a / 2, ox - b / 2)) * \
        max(0.0, min(a / 2, oy + b / 2) - max(-a / 2, oy - b / 2)) * min(a, b)
    assert inter == pytest.approx(overlap, rel=1e-9, abs=1e-15)


def test_face_names_survive_the_booleans() -> None:
    block = sd.cuboid("Bloque", 0.06, 0.06, 0.04)
    hole = sd.cylinder("Taladro", 0.03, 0.0045, 12).translated((0, 0, 0.015))
    drilled = block.combined(hole, "difference")
    rep = brep(drilled, "Bloque")
    assert "Bloque_cara3" in rep.faces and "Taladro_cara1" in rep.faces  # the top, the hole's bottom
    assert "Taladro_cara2" not in rep.faces  # the cylinder's top was outside the block: gone
    assert rep.faces["Taladro_cara1"].normal == pytest.approx([0, 0, 1], abs=1e-12)  # faces up: into the hole
    assert rep.faces["Taladro_cara1"].centroid == pytest.approx([0, 0, 0.015], abs=1e-12)
    assert rep.faces["Bloque_cara3"].area == pytest.approx(0.06**2 - _polygon_area(0.0045, 12), rel=1e-9)
    assert rep.euler_characteristic() == 3  # the top face has a hole in it: V − E + F = 2 + 1


def test_coplanar_faces_of_a_union_merge_into_one() -> None:
    a = sd.cuboid("A", 0.1, 0.1, 0.1)
    b = sd.cuboid("B", 0.1, 0.1, 0.1).translated((0.1, 0, 0))
    rep = brep(a.combined(b, "union"), "A")
    assert len(rep.faces) == 6 and (len(rep.edges), len(rep.vertices)) == (12, 8)  # one 0.2 m box
    top = rep.face("A_cara3")
    assert top.merged == ("B_cara3",) and top.area == pytest.approx(0.02)
    assert rep.face("B_cara3") is top  # found by either name


def test_bolt_brep_and_nearest_face() -> None:
    shank = sd.cylinder("Punta", 0.02, 0.004, 16)
    head = sd.cylinder("Cabeza", 0.006, 0.0065, 6).translated((0, 0, 0.02))
    bolt = shank.combined(head, "union")
    expected = 0.02 * _polygon_area(0.004, 16) + 0.006 * _polygon_area(0.0065, 6)
    assert bolt.volume == pytest.approx(expected, rel=1e-9)
    rep = brep(bolt, "Punta")
    assert "Punta_cara2" not in rep.faces  # the shank's top is inside the head
    assert rep.nearest_face([0, 0, 0.026]) == "Cabeza_cara2"
    assert rep.nearest_face([0, 0, -0.001]) == "Punta_cara1"
    assert bolt.convex_pieces() is not None and len(bolt.convex_pieces() or []) == 2
    assert sd.cuboid("x", 1, 1, 1).combined(sd.cuboid("y", 0.5, 0.5, 2), "difference").convex_pieces() is None


def test_mass_properties_match_the_formulas() -> None:
    box = mass_properties(sd.cuboid("b", 0.1, 0.2, 0.3), density=1000.0)
    assert box.mass == pytest.approx(6.0)
    assert box.centre == pytest.approx([0, 0, 0.15], abs=1e-12)
    assert np.diag(box.inertia) == pytest.approx([6 / 12 * (0.2**2 + 0.3**2), 6 / 12 * (0.1**2 + 0.3**2),
                                                 6 / 12 * (0.1**2 + 0.2**2)], rel=1e-9)
    ball = mass_properties(sd.sphere("s", 0.05, 64), mass=2.0)
    assert ball.centre == pytest.approx([0, 0, 0.05], abs=1e-9)
    assert np.diag(ball.inertia) == pytest.approx([0.4 * 2.0 * 0.05**2] * 3, rel=0.01)  # 64 facets: ~1 %


@pytest.mark.parametrize(("make", "message"), [
    (lambda: sd.cuboid("b", 0.0, 1, 1), "must be positive"),
    (lambda: sd.cylinder("c", 1, 1, 2), "at least 3 facets"),
    (lambda: sd.cuboid("b", 1, 1, 1).scaled((1, -1, 1)), "positive"),
])
def test_bad_solids_say_why(make: object, message: str) -> None:
    with pytest.raises(sd.SolidError, match=message):
        make()  # type: ignore[operator]


def test_other_primitives_are_closed_with_the_right_volume() -> None:
    pyramid = sd.cone("k", 0.1, 0.02, facets=4)
    assert pyramid.volume == pytest.approx(0.1 / 3 * _polygon_area(0.02, 4), rel=1e-9)
    frustum = sd.cone("t", 0.1, 0.02, 0.01, 8)
    a0, a1 = _polygon_area(0.02, 8), _polygon_area(0.01, 8)
    assert frustum.volume == pytest.approx(0.1 / 3 * (a0 + a1 + math.sqrt(a0 * a1)), rel=1e-9)
    assert sd.wedge("w", 0.1, 0.2, 0.3).volume == pytest.approx(0.003, rel=1e-12)
    assert len(brep(sd.wedge("w", 0.1, 0.2, 0.3), "w").faces) == 5
