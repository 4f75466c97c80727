"""The boundary representation of a solid: faces, edges and vertices, with stable face names.

The seed's second representation: a graph of the object's faces, edges and vertices, the
vertices stored as Cartesian coordinates and the edges as pairs of vertices. Here it is
derived from the solid's exact mesh (:mod:`robolang.gdp.solids`):

* a **face** is the set of triangles that came from one primitive face, named after it
  (``Bloque1_cara3``); pieces of different primitives' faces that end up in one plane and
  touch are merged into one planar face, named after the earliest of them;
* an **edge** is where two faces meet, a straight run of the mesh's edges between the same two
  faces (collinear pieces joined), stored as a pair of vertex indices;
* a **vertex** is where edges end.

Queries: a face's normal, centroid, area and plane; the faces adjacent to a face; the face
nearest a point. Nothing here knows of robots or languages.
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass, field

import numpy as np

from robolang.gdp.solids import Solid
from robolang.spatial.types import FloatArray

#: Two triangles are coplanar when their normals agree to this and their planes to PLANE_TOL (m).
NORMAL_TOL = 1e-9
PLANE_TOL = 1e-9


@dataclass(frozen=True)
class Face:
    """A planar face of the solid (or a facet of a curved one)."""

    name: str
    normal: FloatArray  # unit, outward
    centroid: FloatArray  # area-weighted, m
    area: float  # m²
    triangles: tuple[int, ...]  # indices into BRep.triangles
    merged: tuple[str, ...] = ()  # the other primitive faces merged into this one

    @property
    def offset(self) -> float:
        """D of the face's plane n · x = d (m)."""
        return float(self.normal @ self.centroid)


@dataclass(frozen=True)
class Edge:
    """Where two faces meet: the indices of its two vertices, and the faces' names."""

    vertices: tuple[int, int]
    faces: tuple[str, str]


@dataclass(frozen=True)
class BRep:
    """Faces by name, edges, vertices (m): see the module doc."""

    solid_name: str
    vertices: FloatArray
    edges: tuple[Edge, ...]
    faces: dict[str, Face]
    mesh_vertices: FloatArray = field(repr=False)
    triangles: np.ndarray = field(repr=False)

    def face(self, name: str) -> Face:
        """The face called ``name`` (case-insensitive); KeyError naming the faces there are."""
        for key, face in self.faces.items():
            if key.lower() == name.lower() or name.lower() in (m.lower() for m in face.merged):
                return face
        raise KeyError(f"{self.solid_name} has no face {name!r} (its faces: {', '.join(self.faces)})")

    def adjacent(self, name: str) -> list[str]:
        """The faces that share an edge with face ``name``, by name."""
        face = self.face(name).name
        out = {b if a == face else a for a, b in (e.faces for e in self.edges) if face in (a, b)}
        return sorted(out, key=list(self.faces).index)

    def nearest_face(self, point: FloatArray) -> str:
        """The face whose plane patch is nearest ``point`` (by centroid distance on ties)."""
        p = np.asarray(point, dtype=np.float64)
        return min(self.faces.values(),
                   key=lambda f: (abs(float(f.normal @ p) - f.offset),
                                  float(np.linalg.norm(p - f.centroid)))).name

    def euler_characteristic(self) -> int:
        """V − E + F of the graph (2 for a solid without holes, when every face is one polygon)."""
        return len(self.vertices) - len(self.edges) + len(self.faces)


def brep(solid: Solid, name: str) -> BRep:
    """The boundary representation of ``solid`` (whose result is called ``name``)."""
    verts, tris, prims, fnums = solid.mesh()
    a, b, c = verts[tris[:, 0]], verts[tris[:, 1]], verts[tris[:, 2]]
    cross = np.cross(b - a, c - a)
    areas = np.linalg.norm(cross, axis=1) / 2
    normals = cross / np.maximum(2 * areas, 1e-300)[:, None]
    order = sorted(solid.primitives)  # creation order of the primitives: stable names
    labels = [f"{solid.primitives[int(p)].name}_cara{int(f)}" if int(p) in solid.primitives
              else f"face{int(f)}" for p, f in zip(prims, fnums, strict=True)]
    rank = {f"{solid.primitives[p].name}_cara{k}": (i, k) for i, p in enumerate(order)
            for k in range(1, solid.primitives[p].faces + 1)}
    edge_tris: dict[tuple[int, int], list[int]] = defaultdict(list)
    for t, (i, j, k) in enumerate(tris.tolist()):
        for u, v in ((i, j), (j, k), (k, i)):
            edge_tris[(min(u, v), max(u, v))].append(t)
    root = _merged_labels(labels, rank, edge_tris, normals, a)
    faces = _faces(labels, root, rank, areas, normals, (a, b, c))
    face_of = [root[lab] for lab in labels]
    # ---- edges: mesh edges between different faces, collinear runs joined ------------
    runs: dict[tuple[str, str], list[tuple[int, int]]] = defaultdict(list)
    for (u, v), ts in edge_tris.items():
        if len(ts) == 2 and face_of[ts[0]] != face_of[ts[1]]:
            pair = tuple(sorted((face_of[ts[0]], face_of[ts[1]]), key=list(faces).index))
            runs[(pair[0], pair[1])].append((u, v))
    edges: list[Edge] = []
    used: dict[int, int] = {}
    out_vertices: list[FloatArray] = []

    def vid(i: int) -> int:
        if i not in used:
            used[i] = len(out_vertices)
            out_vertices.append(verts[i])
        return used[i]

    for pair, segs in runs.items():
        for p, q in _straight_runs(segs, verts):
            edges.append(Edge((vid(p), vid(q)), pair))
    return BRep(name, np.array(out_vertices).reshape(-1, 3), tuple(edges), faces, verts, tris)


def _merged_labels(labels: list[str], rank: dict[str, tuple[int, int]],
                   edge_tris: dict[tuple[int, int], list[int]], normals: FloatArray,
                   a: FloatArray) -> dict[str, str]:
    """Each triangle label → the face it belongs to: labels merged across coplanar neighbours.

    Of two merged labels the face keeps the one of the earlier primitive (``rank``).
    """
    parent = {lab: lab for lab in set(labels)}

    def find(x: str) -> str:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for (_u, _v), ts in edge_tris.items():
        if len(ts) != 2:
            continue
        t0, t1 = ts
        l0, l1 = find(labels[t0]), find(labels[t1])
        if l0 == l1:
            continue
        n0, n1 = normals[t0], normals[t1]
        if np.max(np.abs(n0 - n1)) < NORMAL_TOL and abs(float(n0 @ a[t0]) - float(n1 @ a[t1])) < PLANE_TOL:
            keep, drop = sorted((l0, l1), key=lambda s: rank.get(s, (1 << 30, 0)))
            parent[drop] = keep
    return {lab: find(lab) for lab in parent}


def _faces(labels: list[str], root: dict[str, str], rank: dict[str, tuple[int, int]], areas: FloatArray,
           normals: FloatArray, corners: tuple[FloatArray, FloatArray, FloatArray]) -> dict[str, Face]:
    """The faces (in primitive order): their triangles, area-weighted normal and centre, merged names."""
    a, b, c = corners
    groups: dict[str, list[int]] = defaultdict(list)
    for t, lab in enumerate(labels):
        groups[root[lab]].append(t)
    members: dict[str, set[str]] = defaultdict(set)
    for lab in set(labels):
        members[root[lab]].add(lab)
    faces: dict[str, Face] = {}
    for lab in sorted(groups, key=lambda s: rank.get(s, (1 << 30, 0))):
        ts = groups[lab]
        w = areas[ts]
        total = float(w.sum())
        if total > 0:
            centre = ((a[ts] + b[ts] + c[ts]) / 3 * w[:, None]).sum(axis=0) / total
        else:  # only degenerate triangles (no area): their vertices' mean, never 0/0
            centre = ((a[ts] + b[ts] + c[ts]) / 3).mean(axis=0)
        n = (normals[ts] * w[:, None]).sum(axis=0)
        length = float(np.linalg.norm(n))
        n = n / length if length > 0 else n
        faces[lab] = Face(lab, n, centre, total, tuple(ts), tuple(sorted(members[lab] - {lab})))
    return faces


def _straight_runs(segs: list[tuple[int, int]], verts: FloatArray) -> list[tuple[int, int]]:
    """Join mesh edges that continue one another in a straight line into single edges."""
    nbrs: dict[int, list[int]] = defaultdict(list)
    for u, v in segs:
        nbrs[u].append(v)
        nbrs[v].append(u)

    def straight_through(m: int) -> bool:
        if len(nbrs[m]) != 2:
            return False
        p, q = nbrs[m]
        d1, d2 = verts[m] - verts[p], verts[q] - verts[m]
        scale = float(np.linalg.norm(d1) * np.linalg.norm(d2))
        return float(np.linalg.norm(np.cross(d1, d2))) < 1e-9 * scale and float(d1 @ d2) > 0

    seen: set[tuple[int, int]] = set()
    out: list[tuple[int, int]] = []
    for u, v in segs:
        if (min(u, v), max(u, v)) in seen:
            continue
        chain = [u, v]
        seen.add((min(u, v), max(u, v)))
        for end in (0, 1):  # extend from both ends through straight-through vertices
            while True:
                tip = chain[-1] if end else chain[0]
                prev = chain[-2] if end else chain[1]
                if not straight_through(tip):
                    break
                nxt = next(x for x in nbrs[tip] if x != prev)
                key = (min(tip, nxt), max(tip, nxt))
                if key in seen:
                    break
                seen.add(key)
                if end:
                    chain.append(nxt)
                else:
                    chain.insert(0, nxt)
        out.append((chain[0], chain[-1]))
    return out
