"""Mass properties of a solid from its exact mesh: volume, centre of mass, inertia (trimesh).

trimesh integrates over the closed triangle mesh (the divergence theorem), exactly for the
polyhedron; it is a well-kept library, so this module only converts units and conventions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robolang.gdp.solids import Solid
from robolang.spatial.types import FloatArray


@dataclass(frozen=True)
class MassProperties:
    """Of a homogeneous solid: mass (kg), centre of mass (m, solid frame), inertia about it (kg·m²)."""

    volume: float
    mass: float
    centre: FloatArray
    inertia: FloatArray  # 3x3, about the centre of mass, axes of the solid frame

    @property
    def principal_moments(self) -> FloatArray:
        """The eigenvalues of the inertia tensor, ascending."""
        moments: FloatArray = np.asarray(np.linalg.eigvalsh(self.inertia), dtype=np.float64)
        return moments


def mass_properties(solid: Solid, density: float | None = None, mass: float | None = None) -> MassProperties:
    """For a given ``density`` (kg/m³) or total ``mass`` (kg); one of the two."""
    import trimesh

    if (density is None) == (mass is None):
        raise ValueError("give the density or the mass of the solid (one of the two)")
    verts, tris, _, _ = solid.mesh()
    mesh = trimesh.Trimesh(vertices=verts, faces=tris, process=False)
    volume = float(mesh.volume)
    if not (volume > 0 and math.isfinite(volume)):
        raise ValueError("the solid has no volume")
    rho = float(density) if density is not None else float(mass) / volume  # type: ignore[arg-type]
    if not (rho > 0 and math.isfinite(rho)):
        raise ValueError(f"the density must be positive and finite, not {rho:g} kg/m³")
    mesh.density = rho
    props = mesh.mass_properties
    centre: FloatArray = np.asarray(props["center_mass"], dtype=np.float64)
    inertia: FloatArray = np.asarray(props["inertia"], dtype=np.float64)
    if not (np.all(np.isfinite(centre)) and np.all(np.isfinite(inertia))):
        raise ValueError("the solid's mass properties are not finite (its mesh is degenerate)")
    return MassProperties(volume, volume * rho, centre, inertia)
