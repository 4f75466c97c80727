"""Solid contacts on PyBullet: the drilled block's convex pieces, penetration per body kind, E718."""

from __future__ import annotations

import math
import re
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from manifold3d import Manifold

from robolang.backends.bullet import PENETRATION_LIMIT, BulletBackend
from robolang.backends.bullet_model import BLIND_MIN, HOLE_SIDES, check_drilled_block, drilled_block_pieces
from robolang.backends.quiet import quiet_stdout
from robolang.spatial.types import FloatArray
from robolang.units import INCH
from robolang.workcell.cell import load_cell_file

with quiet_stdout():
    import pybullet as p

# ---- the drilled block's convex decomposition -------------------------------------------------

#: Sides with a flat facing each axis (a multiple of 4): the polygon then reaches exactly d/2 along
#: x and y, so check_drilled_block's rule (the circle inside the top face) keeps it inside the box.
SIDES = st.sampled_from(sorted({8, 12, HOLE_SIDES, 24, 32}))


Case = tuple[tuple[float, float, float], tuple[float, float, float, float], int]


@st.composite
def drilled_blocks(draw: st.DrawFn) -> Case:
    """A block size (m), a hole (diameter, depth, x, y) that check_drilled_block accepts, and sides."""
    size = tuple(draw(st.floats(0.005, 0.5)) for _ in range(3))
    sx, sy, sz = size
    d = draw(st.floats(0.02, 0.98)) * min(sx, sy)
    room = st.floats(-0.999, 0.999)
    hx = draw(room) * (sx - d) / 2
    hy = draw(room) * (sy - d) / 2
    depth = draw(st.floats(0.01, 1.0)) * sz
    hole = (d, depth, hx, hy)
    check_drilled_block((sx, sy, sz), hole)  # the rule the generator follows: raises if not
    return (sx, sy, sz), hole, draw(SIDES)


def planes(hull: Manifold) -> tuple[FloatArray, FloatArray]:
    """The hull's face planes: unit outward normals n and offsets c (inside: n·x ≤ c)."""
    mesh = hull.to_mesh64()
    v = np.asarray(mesh.vert_properties, dtype=float)[:, :3]
    t = np.asarray(mesh.tri_verts, dtype=int)
    n = np.cross(v[t[:, 1]] - v[t[:, 0]], v[t[:, 2]] - v[t[:, 0]])
    length = np.linalg.norm(n, axis=1)
    keep = length > 1e-12 * max(1.0, float(np.abs(v).max())) ** 2
    n = n[keep] / length[keep, None]
    return n, np.einsum("ij,ij->i", n, v[t[keep, 0]])


def outside(faces: tuple[FloatArray, FloatArray], q: FloatArray) -> float:
    """How far ``q`` is beyond the farthest of a convex hull's face planes (≤ 0: inside or on it)."""
    n, c = faces
    return float(np.max(n @ q - c))


@settings(max_examples=100)  # ~50 ms each (17-33 hulls and their union): the file stays under 30 s
@given(drilled_blocks())
def test_the_drilled_block_pieces_are_an_exact_convex_decomposition(case: Case) -> None:
    size, hole, sides = case
    sx, sy, sz = (v / 2 for v in size)
    d, depth, hx, hy = hole
    pieces = drilled_block_pieces(size, hole, sides)
    blind = depth < size[2] - BLIND_MIN
    assert len(pieces) == sides + (1 if blind else 0)
    if not blind:
        depth = size[2]  # a floor under a micrometre from the bottom: a through hole
    scale = max(size)
    tol = 1e-9 * scale
    hulls = [Manifold.hull_points(np.asarray(pc, dtype=float)) for pc in pieces]
    big = 2 * math.pi / sides
    polygon = sides * (d / 2 / math.cos(math.pi / sides)) ** 2 * math.sin(big) / 2
    want = size[0] * size[1] * size[2] - polygon * depth
    box_volume = size[0] * size[1] * size[2]
    assert sum(h.volume() for h in hulls) == pytest.approx(want, abs=1e-9 * box_volume)
    union = Manifold()
    for h in hulls:
        union = union + h
    assert union.volume() == pytest.approx(want, abs=1e-7 * box_volume)  # no two pieces overlap
    faces = [planes(h) for h in hulls if not h.is_empty()]
    for pc, h in zip(pieces, hulls, strict=True):
        pts = np.asarray(pc, dtype=float)
        assert np.all(np.abs(pts) <= np.array([sx, sy, sz]) + tol)  # inside the box
        if h.volume() > 1e-9 * box_volume:  # a sliver (a hole almost at the side) has no faces to speak of
            n, c = planes(h)
            # convex: every corner the piece lists is on its hull's surface, none inside it
            reach = np.max(pts @ n.T - c, axis=1)
            assert np.all(np.abs(reach) <= 1e-7 * scale)
    # the shaft fits at the hole's true radius: the polygon's inradius is d/2, along every flat's
    # normal (a flat faces each axis), half-way down the hole
    z = sz - depth / 2
    hair = 1e-6 * d
    for i in range(sides):
        a = big * i
        normal = np.array([math.cos(a), math.sin(a), 0.0])
        centre = np.array([hx, hy, z])
        short = centre + (d / 2 - hair) * normal
        assert all(outside(f, short) > 0 for f in faces)
        long = centre + (d / 2 + hair) * normal
        assert any(outside(f, long) <= 1e-12 * scale for f in faces)


def test_a_seed_block_has_sixteen_wedges_and_a_floor_prism() -> None:
    """The seed's block (3 × 4 × 3 in, a 0.6 in hole 1.5 in deep): the pieces' volume, worked out by hand."""
    size = (3 * INCH, 4 * INCH, 3 * INCH)
    pieces = drilled_block_pieces(size, (0.6 * INCH, 1.5 * INCH, 0.0, 0.0))
    assert len(pieces) == HOLE_SIDES + 1
    r = 0.3 * INCH / math.cos(math.pi / 16)
    hole = 16 * r * r * math.sin(math.pi / 8) / 2 * 1.5 * INCH
    total = sum(Manifold.hull_points(np.asarray(pc)).volume() for pc in pieces)
    assert total == pytest.approx(size[0] * size[1] * size[2] - hole, rel=1e-9)
    floor = Manifold.hull_points(np.asarray(pieces[-1]))  # the prism under the floor, 1.5 in high
    assert floor.volume() == pytest.approx(16 * r * r * math.sin(math.pi / 8) / 2 * 1.5 * INCH, rel=1e-9)


# ---- penetration per body kind under 30 N -----------------------------------------------------

#: 30 N of weight (kg).
MASS_30N = 30.0 / 9.81
#: The issue's target: a 30 N load sinks at most this far into what it rests on (m).
TARGET = 0.5e-3

#: The arm of tornillo.toml (its base at (20, 0, 15) in, reaching towards +x); the bodies stand
#: on the table 30-40 in away from it, on the other side.
CELL = """
name = "contacts"
length_unit = "in"
angle_unit = "deg"
table_height = 0

[[arm]]
name = "barm"
hand = "bhand"
robot = "puma560"
base = {{ xyz = [20, 0, 15] }}
tool = {{ xyz = [0, 0, 5] }}
start = "ready"
park = "park"
hand_opening = [0, 2]
finger_speed = 2

[[body]]
name = "caja"
shape = "box"
size = [2, 2, 1]
at = {{ xyz = [-20, -10, 0.5] }}
mass = {mass}

[[body]]
name = "cilindro"
shape = "cylinder"
size = [1, 2]
at = {{ xyz = [-20, 0, 1] }}
mass = {mass}

[[body]]
name = "bola"
shape = "sphere"
size = [2]
at = {{ xyz = [-20, 10, 1] }}
mass = {mass}

[[body]]
name = "bloque"
shape = "block_with_hole"
size = [3, 4, 3]
at = {{ xyz = [-10, 0, 1.5] }}
hole = {{ diameter = 0.6, depth = 1.5, at = [0, 0] }}

[[body]]                # a shaft standing on the block's top, beside the hole
name = "eje"
shape = "cylinder"
size = [0.5, 1]
at = {{ xyz = [-10, 1, 3.5] }}
mass = {mass}

[[body]]                # a light box, on the table until the watch's test pushes it into the block
name = "intruso"
shape = "box"
size = [1, 1, 0.5]
at = {{ xyz = [-10, -10, 0.25] }}
mass = 0.1
"""

#: (body, what it rests on) for each body kind.
PAIRS = {"box": ("caja", "table"), "standing cylinder": ("cilindro", "table"), "sphere": ("bola", "table"),
         "shaft on the drilled block": ("eje", "bloque")}


def write_cell(folder: Path, mass: float = MASS_30N) -> Path:
    path = folder / "contacts.toml"
    path.write_text(CELL.format(mass=f"{mass:.6g}"), encoding="utf-8")
    return path


def deepest(backend: BulletBackend, a: str, b: str) -> tuple[float, float]:
    """The deepest contact (m) between bodies ``a`` and ``b``, and their total normal force (N)."""
    cps = p.getContactPoints(backend.bodies[a], backend.bodies[b], physicsClientId=backend.client)
    assert cps, f"{a} does not touch {b}"
    return max(-cp[8] for cp in cps), sum(cp[9] for cp in cps)


@pytest.fixture
def backend(tmp_path: Path) -> Iterator[BulletBackend]:
    b = BulletBackend(load_cell_file(write_cell(tmp_path)))
    yield b
    b.close()


@pytest.fixture(scope="module")
def settled(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[BulletBackend, list[str | None]]]:
    """The cell after 1 s of physics, and the codes of the events of that second."""
    b = BulletBackend(load_cell_file(write_cell(tmp_path_factory.mktemp("contacts"))))
    codes: list[str | None] = []
    for _ in range(240):
        b.step(1 / 240)
        codes += [e.code for e in b.events()]
    yield b, codes
    b.close()


@pytest.mark.parametrize("kind", list(PAIRS))
def test_thirty_newtons_sink_at_most_half_a_millimetre(
        settled: tuple[BulletBackend, list[str | None]], kind: str) -> None:
    backend, _ = settled
    depth, force = deepest(backend, *PAIRS[kind])
    assert force == pytest.approx(30.0, rel=0.02)  # at rest: the contacts carry the weight
    assert 0.0 < depth <= TARGET


def test_bodies_at_rest_raise_no_penetration_error(settled: tuple[BulletBackend, list[str | None]]) -> None:
    backend, codes = settled
    assert "E718" not in codes
    assert deepest(backend, "intruso", "table")[0] < PENETRATION_LIMIT


def test_a_body_pushed_into_another_is_a_penetration_error(backend: BulletBackend) -> None:
    backend.events()
    top = 3 * INCH
    at = np.eye(4)
    at[:3, 3] = [-10 * INCH, -1.3 * INCH, top + 0.25 * INCH - 0.005]  # its bottom 5 mm inside the block
    backend.place_body("intruso", at)
    backend.step(1 / 240)
    errors = [e for e in backend.events() if e.code == "E718"]
    assert len(errors) == 1
    text = errors[0].text
    assert "intruso" in text and "bloque" in text
    found = re.search(r"is (\d+\.\d) mm inside", text)
    assert found is not None, text
    assert float(found.group(1)) == pytest.approx(5.0, abs=0.5)  # as far as it was put in
    assert errors[0].kind == "penetration"


def test_closed_fingertips_half_a_millimetre_below_the_table_top_press_with_more_than_30_n(
        backend: BulletBackend) -> None:
    """The arm is a stiff position servo: the tips end where commanded, and 0.5 mm in costs > 30 N."""
    arm = backend.arms["barm"]
    backend.command_gripper("barm", 0.0)
    for _ in range(300):
        backend.step(1 / 240)
    assert backend.gripper("barm")[0] < 1e-4

    def down(z: float) -> FloatArray:
        t = np.eye(4)
        t[:3, :3] = np.diag([1.0, -1.0, -1.0])  # the tool's z axis pointing down
        t[:3, 3] = [1.0, 0.15, z]
        return t

    q = backend.joint_positions("barm")
    for z in (0.1, 0.01, -0.0005):
        result = arm.robot.ik(down(z), near=q)
        assert result.q is not None, result.message
        q = result.q
        backend.command("barm", q)
        for _ in range(240):
            backend.step(1 / 240)
    tip = p.getLinkState(arm.uid, arm.tool_link, physicsClientId=backend.client)[4]
    assert tip[2] == pytest.approx(-0.0005, abs=5e-5)
    cps = p.getContactPoints(arm.uid, backend.bodies["table"], physicsClientId=backend.client)
    assert {cp[3] for cp in cps} == set(arm.fingers)  # both fingertips, nothing else of the arm
    depth = max(-cp[8] for cp in cps)
    force = sum(cp[9] for cp in cps)
    assert depth <= TARGET + 5e-5
    assert force > 30.0
    assert not [e for e in backend.events() if e.code == "E718"]
