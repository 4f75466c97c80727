"""The task's world model: the cell's GDP objects, their faces in the world, and relations.

An object is a cell body modelled in GDP: its boundary representation (in the solid's frame)
and its pose. A *feature* is a face name (``Bloque1_cara3``) or an object's name (meaning its
top face, for AGAINST and ON). Relations are evaluated on poses, so the same code reads the
state a cell starts in and checks the state a run ends in.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from robolang.gdp.brep import BRep, Face, brep
from robolang.spatial.types import FloatArray
from robolang.workcell.cell import Cell

#: A face faces up (down) when its normal's z is above this (below minus this).
UPRIGHT = 0.999
#: Two faces touch when their planes are this close (m): soft contacts sink a little.
CONTACT_TOL = 0.004


@dataclass(frozen=True)
class Obj:
    """An object of the world: its body name, solid, B-rep (solid frame), whether it moves."""

    name: str
    solid_name: str
    rep: BRep
    movable: bool
    size: tuple[float, float, float]


@dataclass(frozen=True)
class WorldFace:
    """A face placed in the world: its object, face, world normal and centroid, xy extent."""

    obj: Obj
    face: Face
    normal: FloatArray
    centroid: FloatArray
    lo: FloatArray  # xy bounds of its triangles in the world
    hi: FloatArray
    zlo: float = 0.0  # its height range in the world
    zhi: float = 0.0


class World:
    """The objects of a cell (see the module doc) and their poses at the start."""

    def __init__(self, cell: Cell) -> None:
        self.cell = cell
        self.aliases: dict[str, str] = {}  # FEATURE names (lower case) → face names
        self.solids: dict[str, object] = {}  # body name → its Solid
        self.objects: dict[str, Obj] = {}
        self.start: dict[str, FloatArray] = {}
        for body in cell.bodies:
            if body.shape != "gdp" or body.solid is None:
                continue
            solid_name = body.model.split(":", 1)[1] if ":" in body.model else body.name
            self.objects[body.name] = Obj(body.name, solid_name, brep(body.solid, solid_name), body.mass > 0,
                                          body.size)
            self.start[body.name] = body.pose.copy()
            self.solids[body.name] = body.solid

    # ---- names -------------------------------------------------------------------------
    def obj(self, name: str) -> Obj | None:
        """The object called ``name`` (its body or solid name, any case)."""
        key = name.lower()
        for o in self.objects.values():
            if key in (o.name, o.solid_name.lower()):
                return o
        return None

    def label(self, name: str) -> str:
        """How messages name an object: its solid's name, with the body's when they differ."""
        o = self.objects[name]
        return o.solid_name if o.solid_name.lower() == o.name else f"{o.name} ({o.solid_name})"

    def face_owner(self, feature: str) -> tuple[Obj, Face] | None:
        """The object and face a face name (or a FEATURE name for one) denotes, or None."""
        feature = self.aliases.get(feature.lower(), feature)
        for o in self.objects.values():
            try:
                return o, o.rep.face(feature)
            except KeyError:
                continue
        return None

    def names(self) -> list[str]:
        """Every object and face name (for "did you mean")."""
        out: list[str] = []
        for o in self.objects.values():
            out += [o.solid_name, *o.rep.faces]
        return out + list(self.aliases)

    # ---- geometry --------------------------------------------------------------------
    def placed(self, obj: Obj, face: Face, pose: FloatArray) -> WorldFace:
        """``face`` of ``obj`` at ``pose``."""
        r, t = pose[:3, :3], pose[:3, 3]
        tris = obj.rep.triangles[list(face.triangles)]
        pts = obj.rep.mesh_vertices[tris.reshape(-1)] @ r.T + t
        return WorldFace(obj, face, r @ face.normal, r @ face.centroid + t, pts[:, :2].min(axis=0),
                         pts[:, :2].max(axis=0), float(pts[:, 2].min()), float(pts[:, 2].max()))

    def faces_facing(self, obj: Obj, pose: FloatArray, up: bool) -> list[WorldFace]:
        """The faces of ``obj`` at ``pose`` whose normal points up (or down), highest (lowest) first."""
        sign = 1.0 if up else -1.0
        faces = [self.placed(obj, f, pose) for f in obj.rep.faces.values()]
        faces = [w for w in faces if sign * w.normal[2] > UPRIGHT]
        return sorted(faces, key=lambda w: -sign * w.centroid[2])

    def bottom(self, obj: Obj, pose: FloatArray) -> WorldFace | None:
        """The lowest downward face of ``obj`` at ``pose``."""
        down = self.faces_facing(obj, pose, up=False)
        return down[0] if down else None

    def support(self, name: str, poses: Mapping[str, FloatArray]) -> tuple[str, WorldFace, WorldFace] | None:
        """What ``name`` rests on at ``poses``: (object, its upward face, the object's face on it).

        Any downward face counts, lowest first: a bolt in a hole rests on its head.
        """
        obj = self.objects[name]
        tops = [(other.name, top) for other in self.objects.values() if other.name != name
                for top in self.faces_facing(other, poses[other.name], up=True)]
        best: tuple[float, str, WorldFace, WorldFace] | None = None
        for base in self.faces_facing(obj, poses[name], up=False):
            for other_name, top in tops:
                gap = abs(top.centroid[2] - base.centroid[2])
                overlap = bool(np.all(np.minimum(base.hi, top.hi) > np.maximum(base.lo, top.lo)))
                if gap < CONTACT_TOL and overlap and (best is None or gap < best[0]):
                    best = (gap, other_name, top, base)
            if best is not None:
                break
        return None if best is None else (best[1], best[2], best[3])

    def against(self, a: WorldFace, b: WorldFace) -> str | None:
        """Why ``a`` is not flush against ``b`` (None: it is)."""
        if float(a.normal @ b.normal) > -UPRIGHT:
            return "the faces are not opposite each other"
        gap = float(b.normal @ (a.centroid - b.centroid))
        if abs(gap) > CONTACT_TOL:
            return f"they are {gap * 1000:.1f} mm apart"
        c = a.centroid[:2]
        if not (np.all(c >= b.lo - 1e-6) and np.all(c <= b.hi + 1e-6)):
            return "the first face's centre is not over the second face"
        return None

    def footprint(self, name: str, pose: FloatArray) -> tuple[FloatArray, FloatArray]:
        """The object's xy bounds at ``pose`` (m)."""
        obj = self.objects[name]
        pts = obj.rep.mesh_vertices @ pose[:3, :3].T + pose[:3, 3]
        return pts[:, :2].min(axis=0), pts[:, :2].max(axis=0)
