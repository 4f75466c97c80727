"""Solid contacts on PyBullet (not run by CI): ``python tests/benchmarks/contacts.py``.

Prints two Markdown tables:

* the penetration (mm, the deepest contact point after 1 s at rest) of each body kind of
  tests/runtime/test_contacts.py's cell under its weight of 10, 30 and 100 N: a box face down, a
  standing cylinder and a sphere on the table, a shaft standing on a drilled block's top beside
  the hole — and the same shaft on the block collided as a concave triangle mesh (as before the
  solid contacts);
* the time per physics step of the ``tornillo`` cell's scene with its arm at rest (2000
  ``stepSimulation`` calls, the best and the median of 5, the two scenes alternated): the drilled
  blocks as their exact convex pieces (the backend) against the same scene with each drilled
  block swapped for a concave triangle mesh of it (``block_with_hole_mesh``, same pose, same
  contact stiffness, damping and margin); each also without the bolt that stands in the
  feeder's hole (the drilled blocks' only contact at rest), to show where the time goes.
"""

from __future__ import annotations

import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from robolang.backends.bullet import MESH_MARGIN, SOLID_DAMPING, SOLID_STIFFNESS, BulletBackend
from robolang.backends.bullet_model import block_with_hole_mesh
from robolang.backends.quiet import quiet_stdout
from robolang.workcell.cell import load_cell, load_cell_file
from tests.runtime.test_contacts import PAIRS, deepest, write_cell

with quiet_stdout():
    import pybullet as p

LOADS = (10.0, 30.0, 100.0)  # N
STEPS = 2000
REPEATS = 5
TRIMESH = "shaft on the drilled block as a triangle mesh"
MODELS = ("convex pieces (now)", "concave triangle mesh (before)")


def as_trimesh(backend: BulletBackend) -> None:
    """Swap each drilled block of ``backend`` for a static concave triangle mesh of it, in place."""
    c = backend.client
    for body in backend.cell.bodies:
        if body.hole is None:
            continue
        uid = backend.bodies[body.name]
        pos, orn = p.getBasePositionAndOrientation(uid, physicsClientId=c)
        p.removeBody(uid, physicsClientId=c)
        verts, tris = block_with_hole_mesh(body.size, body.hole)
        col = p.createCollisionShape(p.GEOM_MESH, vertices=verts, indices=tris,
                                     flags=p.GEOM_FORCE_CONCAVE_TRIMESH, physicsClientId=c)
        new = p.createMultiBody(0, col, -1, pos, orn, physicsClientId=c)
        p.changeDynamics(new, -1, collisionMargin=MESH_MARGIN, lateralFriction=body.friction,
                         contactStiffness=SOLID_STIFFNESS, contactDamping=SOLID_DAMPING, physicsClientId=c)
        del backend.names[uid]
        backend.names[new] = body.name
        backend.bodies[body.name] = new


def settle(backend: BulletBackend, seconds: float = 1.0) -> None:
    for _ in range(round(seconds * 240)):
        backend.step(1 / 240)


def penetrations(folder: Path) -> dict[str, dict[float, float]]:
    """Deepest contact (mm) per body kind and load."""
    out: dict[str, dict[float, float]] = {kind: {} for kind in (*PAIRS, TRIMESH)}
    for load in LOADS:
        cell = load_cell_file(write_cell(folder, load / 9.81))
        for mesh in (False, True):
            backend = BulletBackend(cell)
            if mesh:
                as_trimesh(backend)
            settle(backend)
            kinds = [(TRIMESH, PAIRS["shaft on the drilled block"])] if mesh else list(PAIRS.items())
            for kind, (a, b) in kinds:
                depth, _ = deepest(backend, a, b)
                out[kind][load] = depth * 1000
            backend.close()
    return out


def step_times() -> dict[tuple[str, bool], list[float]]:
    """Seconds per physics step of the tornillo scene at rest, each repeat, per collision model.

    Keyed by (how the drilled blocks collide, whether the bolt is in the scene): the bolt stands
    in the feeder's hole, the one contact a drilled block has at rest.
    """
    cell = load_cell("tornillo")
    scenes = {(model, bolt): BulletBackend(cell) for bolt in (True, False) for model in MODELS}
    for (model, bolt), backend in scenes.items():
        if model == MODELS[1]:
            as_trimesh(backend)
        settle(backend, 0.5)
        if not bolt:
            p.removeBody(backend.bodies["tornillo"], physicsClientId=backend.client)
    times: dict[tuple[str, bool], list[float]] = {key: [] for key in scenes}
    for _ in range(REPEATS):
        for key, backend in scenes.items():
            c = backend.client
            t0 = time.perf_counter()
            for _ in range(STEPS):
                p.stepSimulation(physicsClientId=c)
            times[key].append((time.perf_counter() - t0) / STEPS)
    for backend in scenes.values():
        backend.close()
    return times


def main() -> None:
    with tempfile.TemporaryDirectory(prefix="contacts-bench-") as folder:
        depths = penetrations(Path(folder))
    lines = ["| body kind | " + " | ".join(f"{load:.0f} N" for load in LOADS) + " |",
             "|---|" + "---:|" * len(LOADS)]
    for kind, by_load in depths.items():
        lines.append(f"| {kind} | " + " | ".join(f"{by_load[load]:.3f}" for load in LOADS) + " |")
    print("Penetration (mm, deepest contact point after 1 s at rest):\n")  # noqa: T201
    print("\n".join(lines))  # noqa: T201
    times = step_times()
    print(f"\nTime per physics step, tornillo cell at rest ({STEPS} steps, {REPEATS} repeats):\n")  # noqa: T201
    print("| drilled blocks collide as | bolt in the feeder | best (ms) | median (ms) |\n"  # noqa: T201
          "|---|---|---:|---:|")
    for (model, bolt), row in times.items():
        print(f"| {model} | {'yes' if bolt else 'removed'} | {min(row) * 1000:.3f} | "  # noqa: T201
              f"{statistics.median(row) * 1000:.3f} |")


if __name__ == "__main__":
    main()
