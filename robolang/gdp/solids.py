"""Solids for world modelling: GDP's primitives, motions and combinations on exact meshes.

Every primitive is a closed triangle mesh whose triangles carry the number of the primitive
face they belong to; the combinations are manifold3d's robust mesh booleans, which keep that
number and the primitive's identity on every triangle of the result. So the faces of any
combined solid keep stable names — the primitive's name and face number, ``Bloque1_cara3`` —
from which :mod:`robolang.gdp.brep` builds the boundary representation.

Conventions (the seed gives none): lengths in metres here (GDP source is in millimetres),
every primitive stands on the xy plane, centred on the z axis. Face numbers: a box's are
1 bottom (−z), 2 front (−y), 3 top (+z), 4 back (+y), 5 left (−x), 6 right (+x) — going round
the x axis first, so that the seed's ``(Bloque1_cara3 AGAINST Bloque2_cara1)`` puts block 2
on top of block 1. A prism or cylinder's are 1 bottom, 2 top, then the sides counter-clockwise
from +x; a cone's 1 bottom, (2 top if truncated), then the sides; a sphere has one face; a
wedge's 1 bottom, 2 the slope, 3 the vertical back (−x), 4 front (−y), 5 back (+y).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import manifold3d as mf
import numpy as np

from robolang.spatial.types import FloatArray

#: The primitive kinds and the words GDP accepts for them (English and Spanish).
KINDS = {
    "CUBOID": "cuboid", "CUBE": "cuboid", "BOX": "cuboid", "CUBO": "cuboid", "PARALELEPIPEDO": "cuboid",
    "CYLIND": "cylinder", "CYLINDER": "cylinder", "CILINDRO": "cylinder",
    "CONE": "cone", "CONO": "cone",
    "SPHERE": "sphere", "ESFERA": "sphere",
    "WEDGE": "wedge", "CUNA": "wedge", "CUÑA": "wedge",
}
#: Facets of a curved primitive when the program does not say.
DEFAULT_FACETS = 24
#: The largest dimension of a primitive (m): GDP's world reaches 1 km from the origin.
MAX_LENGTH = 1e3


class SolidError(ValueError):
    """A solid that cannot be made (bad dimensions, an empty result): the message says why."""


@dataclass(frozen=True)
class Primitive:
    """Where a face of a solid came from: the primitive's name and its number of faces."""

    name: str
    kind: str
    faces: int


@dataclass(frozen=True)
class Solid:
    """A closed solid: its manifold and the primitives its faces come from (by manifold id)."""

    manifold: mf.Manifold
    primitives: dict[int, Primitive] = field(default_factory=dict)
    #: convex pieces whose union is the solid, when it is made of primitives by unions and
    #: motions only (every primitive is convex); None after an intersection or a difference
    pieces: tuple[mf.Manifold, ...] | None = None

    @property
    def volume(self) -> float:
        """m³."""
        return float(self.manifold.volume())

    @property
    def surface_area(self) -> float:
        """m²."""
        return float(self.manifold.surface_area())

    @property
    def is_empty(self) -> bool:
        """True when the solid has no volume (a boolean removed everything)."""
        return bool(self.manifold.is_empty())

    def mesh(self) -> tuple[FloatArray, np.ndarray, np.ndarray, np.ndarray]:
        """Vertices (n, 3) m, triangles (m, 3); per triangle its primitive id and face number (from 1)."""
        g = self.manifold.to_mesh64()
        verts = np.asarray(g.vert_properties, dtype=np.float64)[:, :3]
        tris = np.asarray(g.tri_verts, dtype=np.int64).reshape(-1, 3)
        run_index = np.asarray(g.run_index, dtype=np.int64)
        run_ids = np.asarray(g.run_original_id, dtype=np.int64)
        per_tri = (np.repeat(run_ids, np.diff(run_index) // 3) if len(run_ids)
                   else np.zeros(len(tris), np.int64))
        faces = np.asarray(g.face_id, dtype=np.int64) + 1
        return verts, tris, per_tri, faces

    def bounds(self) -> tuple[FloatArray, FloatArray]:
        """The axis-aligned bounding box (min, max), m."""
        b = self.manifold.bounding_box()
        return np.array(b[:3]), np.array(b[3:])

    # ---- motions -------------------------------------------------------------------
    def _moved(self, how: Callable[[mf.Manifold], mf.Manifold]) -> Solid:
        pieces = None if self.pieces is None else tuple(how(p) for p in self.pieces)
        return Solid(how(self.manifold), self.primitives, pieces)

    def translated(self, d: Sequence[float]) -> Solid:
        """Moved by ``d`` (m, finite)."""
        if len(d) != 3 or not all(math.isfinite(v) for v in d):
            raise SolidError(f"a displacement is 3 finite numbers, not {', '.join(f'{v:g}' for v in d)}")
        return self._moved(lambda m: m.translate(list(map(float, d))))

    def rotated(self, axis: str, degrees: float) -> Solid:
        """Turned about the x, y or z axis through the origin."""
        if not math.isfinite(degrees):
            raise SolidError(f"an angle must be finite, not {degrees:g}")
        angles = [0.0, 0.0, 0.0]
        angles["xyz".index(axis.lower())] = float(degrees)
        return self._moved(lambda m: m.rotate(angles))

    def scaled(self, s: Sequence[float]) -> Solid:
        """Scaled about the origin by (sx, sy, sz) (all positive)."""
        if any(not (v > 0 and math.isfinite(v)) for v in s):
            raise SolidError(f"scale factors must be positive, not {', '.join(f'{v:g}' for v in s)}")
        return self._moved(lambda m: m.scale(list(map(float, s))))

    def transformed(self, m: FloatArray) -> Solid:
        """Moved by a rigid 4x4 transform."""
        a = np.asarray(m, dtype=np.float64)[:3, :4]
        return self._moved(lambda x: x.transform(a.tolist()))

    def convex_pieces(self) -> list[FloatArray] | None:
        """Vertex arrays of convex pieces that make up the solid exactly, or None if unknown.

        A convex solid is one piece; a union of primitives is its primitives (overlapping
        pieces collide as their union). After an intersection or difference the pieces are not
        known (a convex decomposition must be computed).
        """
        if abs(self.manifold.hull().volume() - self.volume) <= 1e-9 * max(self.volume, 1e-12):
            return [self.mesh()[0]]
        if self.pieces is None:
            return None
        return [np.asarray(p.to_mesh64().vert_properties, dtype=np.float64)[:, :3] for p in self.pieces]

    # ---- combinations --------------------------------------------------------------
    def combined(self, other: Solid, op: str) -> Solid:
        """``union``, ``intersection`` or ``difference`` (self − other)."""
        pieces = None
        if op == "union":
            out = self.manifold + other.manifold
            if self.pieces is not None and other.pieces is not None:
                pieces = self.pieces + other.pieces
        elif op == "intersection":
            out = self.manifold ^ other.manifold
        elif op == "difference":
            out = self.manifold - other.manifold
        else:
            raise SolidError(f"unknown combination {op!r}")
        return Solid(out, {**self.primitives, **other.primitives}, pieces)


def obj_text(verts: FloatArray, tris: np.ndarray, comment: str | None = None) -> str:
    """A triangle mesh as Wavefront .obj text (vertices to 9 significant digits, faces 1-based)."""
    lines = [f"# {comment}"] if comment else []
    lines += [f"v {x:.9g} {y:.9g} {z:.9g}" for x, y, z in np.asarray(verts)]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in np.asarray(tris)]
    return "\n".join(lines) + "\n"


# ---- primitives ------------------------------------------------------------------------
def _solid(name: str, kind: str, verts: FloatArray, tris: list[tuple[int, int, int]],
           face_of: list[int]) -> Solid:
    ident = int(mf.Manifold.reserve_ids(1))  # this primitive's id, carried by its triangles
    mesh = mf.Mesh64(np.ascontiguousarray(verts, dtype=np.float64),
                     np.ascontiguousarray(np.array(tris, dtype=np.uint32)),
                     run_index=np.array([0, 3 * len(tris)], dtype=np.uint32),
                     run_original_id=np.array([ident], dtype=np.uint32),
                     face_id=np.array([f - 1 for f in face_of], dtype=np.uint32))
    manifold = mf.Manifold(mesh)
    if manifold.status() != mf.Error.NoError:  # a bug in the mesh builders below
        raise SolidError(f"{name}: the {kind} mesh is not closed ({manifold.status()})")
    return Solid(manifold, {ident: Primitive(name, kind, max(face_of))}, (manifold,))


def _positive(name: str, kind: str, **dims: float) -> None:
    for what, v in dims.items():
        if not v > 0 or not math.isfinite(v):
            raise SolidError(f"{name}: the {kind}'s {what} must be positive, not {v * 1000:g} mm")
        if v > MAX_LENGTH:
            raise SolidError(f"{name}: the {kind}'s {what} must be at most {MAX_LENGTH * 1000:g} mm, "
                             f"not {v * 1000:g} mm")


def cuboid(name: str, dx: float, dy: float, dz: float) -> Solid:
    """A box dx × dy × dz standing on the xy plane, centred on the z axis."""
    _positive(name, "cuboid", length=dx, width=dy, height=dz)
    x, y = dx / 2, dy / 2
    v = np.array([[-x, -y, 0], [x, -y, 0], [x, y, 0], [-x, y, 0],
                  [-x, -y, dz], [x, -y, dz], [x, y, dz], [-x, y, dz]], dtype=np.float64)
    quads = [((0, 3, 2, 1), 1), ((0, 1, 5, 4), 2), ((4, 5, 6, 7), 3), ((3, 7, 6, 2), 4),
             ((0, 4, 7, 3), 5), ((1, 2, 6, 5), 6)]
    tris: list[tuple[int, int, int]] = []
    faces: list[int] = []
    for (a, b, c, d), f in quads:
        tris += [(a, b, c), (a, c, d)]
        faces += [f, f]
    return _solid(name, "cuboid", v, tris, faces)


def _frustum(name: str, kind: str, length: float, r0: float, r1: float, n: int) -> Solid:
    """A prism / truncated pyramid with n sides (r1 = 0: a pyramid), the first side at +x."""
    if n < 3:
        raise SolidError(f"{name}: a {kind} needs at least 3 facets, not {n}")
    if n > 4096:  # the mesh would have millions of triangles
        raise SolidError(f"{name}: a {kind} has at most 4096 facets, not {n}")
    angles = [2 * math.pi * (k - 0.5) / n for k in range(n)]  # side k faces angle 2πk/n
    bottom = [(r0 * math.cos(a), r0 * math.sin(a), 0.0) for a in angles]
    verts = list(bottom)
    tris: list[tuple[int, int, int]] = []
    faces: list[int] = []
    for k in range(1, n - 1):  # bottom cap, seen from below: clockwise from above
        tris.append((0, k + 1, k))
        faces.append(1)
    if r1 > 0:
        top0 = len(verts)
        verts += [(r1 * math.cos(a), r1 * math.sin(a), length) for a in angles]
        for k in range(1, n - 1):
            tris.append((top0, top0 + k, top0 + k + 1))
            faces.append(2)
        for k in range(n):
            a, b = k, (k + 1) % n
            tris += [(a, b, top0 + b), (a, top0 + b, top0 + a)]
            faces += [3 + k, 3 + k]
    else:
        apex = len(verts)
        verts.append((0.0, 0.0, length))
        for k in range(n):
            tris.append((k, (k + 1) % n, apex))
            faces.append(2 + k)
    return _solid(name, kind, np.array(verts), tris, faces)


def cylinder(name: str, length: float, radius: float, facets: int = DEFAULT_FACETS) -> Solid:
    """A prism of ``facets`` sides approximating a cylinder (the seed's "cilindro con dodecaedros")."""
    _positive(name, "cylinder", length=length, radius=radius)
    return _frustum(name, "cylinder", length, radius, radius, facets)


def cone(name: str, length: float, radius: float, top_radius: float = 0.0,
         facets: int = DEFAULT_FACETS) -> Solid:
    """A cone (or, with ``top_radius`` > 0, a truncated cone) of ``facets`` sides."""
    _positive(name, "cone", length=length, radius=radius)
    if not 0 <= top_radius <= MAX_LENGTH:
        raise SolidError(f"{name}: the cone's top radius must be from 0 to {MAX_LENGTH * 1000:g} mm, "
                         f"not {top_radius * 1000:g} mm")
    return _frustum(name, "cone", length, radius, top_radius, facets)


def sphere(name: str, radius: float, facets: int = DEFAULT_FACETS) -> Solid:
    """A sphere of ``facets`` segments round, resting on the xy plane (centre at z = radius)."""
    _positive(name, "sphere", radius=radius)
    if not 4 <= facets <= 4096:
        raise SolidError(f"{name}: a sphere needs 4 to 4096 facets, not {facets}")
    rings = max(2, facets // 2)
    verts = [(0.0, 0.0, -radius)]
    for i in range(1, rings):
        phi = math.pi * i / rings - math.pi / 2
        for k in range(facets):
            a = 2 * math.pi * k / facets
            verts.append((radius * math.cos(phi) * math.cos(a), radius * math.cos(phi) * math.sin(a),
                          radius * math.sin(phi)))
    verts.append((0.0, 0.0, radius))
    top = len(verts) - 1
    tris: list[tuple[int, int, int]] = []

    def ring(i: int, k: int) -> int:
        return 1 + (i - 1) * facets + k % facets

    for k in range(facets):
        tris.append((0, ring(1, k + 1), ring(1, k)))
        tris.append((top, ring(rings - 1, k), ring(rings - 1, k + 1)))
    for i in range(1, rings - 1):
        for k in range(facets):
            a, b, c, d = ring(i, k), ring(i, k + 1), ring(i + 1, k + 1), ring(i + 1, k)
            tris += [(a, b, c), (a, c, d)]
    solid = _solid(name, "sphere", np.array(verts), tris, [1] * len(tris))
    return solid.translated((0.0, 0.0, radius))


def wedge(name: str, dx: float, dy: float, dz: float) -> Solid:
    """A right triangular prism: base dx × dy, height dz at x = −dx/2 falling to 0 at x = +dx/2."""
    _positive(name, "wedge", length=dx, width=dy, height=dz)
    x, y = dx / 2, dy / 2
    v = np.array([[-x, -y, 0], [x, -y, 0], [x, y, 0], [-x, y, 0], [-x, -y, dz], [-x, y, dz]],
                 dtype=np.float64)
    tris = [(0, 3, 2), (0, 2, 1), (1, 2, 5), (1, 5, 4), (0, 4, 5), (0, 5, 3), (0, 1, 4), (3, 5, 2)]
    faces = [1, 1, 2, 2, 3, 3, 4, 5]
    return _solid(name, "wedge", v, tris, faces)
