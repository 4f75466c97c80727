"""The parts of a workcell: its arms, scripted surfaces and bodies, and the ranges of their numbers.

The records a cell file is read into (:mod:`robolang.workcell.cell` reads the file). Each
record refuses impossible values itself (``__post_init__``), so a body built by hand cannot
reach PyBullet with a value that would crash it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from robolang.kinematics.robot import Robot
from robolang.spatial.types import FloatArray
from robolang.tomlfile import Range

#: The ranges of a cell file's numbers (SI, after the file's units; see docs/pages/simulation.md).
MASS = Range(0.0, 1e4, "a mass from 0 (static) to 10000 kg")
#: The least mass of a moving body (kg): below it PyBullet's dynamics are meaningless.
MIN_MASS = 1e-6
FRICTION = Range(0.0, 10.0, "a friction coefficient from 0 to 10")
STIFFNESS = Range(1.0, 1e9, "a stiffness from 0.001 to 1e6 N/mm")
RATING = Range(1e-3, 1e6, "a sensor rating from 0.001 to 1e6 (N or N·m)")
DAMPING = Range(0.0, 1e9, "a damping from 0 to 1e6 N·s/mm")
COLOUR = Range(0.0, 1.0, "a colour component from 0 to 1")
FINGER_SPEED = Range(1e-4, 10.0, "a speed from 0.1 mm/s to 10 m/s")
OPENING = Range(0.0, 1.0, "an opening from 0 to 1 m")
MESH_SCALE = Range(1e-9, 1e3, "a scale from 1e-9 to 1000 m per mesh unit")
DENSITY = Range(1e-3, 1e5, "a density from 0.001 to 100000 kg/m³")
TORQUE_RATE = Range(1e-6, 1e3, "a rate from 1e-6 to 1000 N·m per degree")


class CellError(ValueError):
    """A workcell file (or name) is wrong; ``str()`` is a one-line message with file:line."""


#: The default wrist sensor rating: an ATI Gamma SI-130-10 (a common six-axis sensor of this arm's
#: size): ±130 N along its x and y axes (its z is rated higher, 400 N; the lower figure is used
#: for every axis) and ±10 N·m about each axis.
SENSOR_FORCE_RATING = 130.0
SENSOR_TORQUE_RATING = 10.0


@dataclass(frozen=True)
class ArmSpec:
    """One arm of the cell: its AL names, its placed robot, its hand and its start posture."""

    name: str  # "barm"
    hand: str  # "bhand"
    robot: Robot  # with base (station ← frame 0) and tool (flange ← tool)
    start: str  # posture name the arm starts in
    park: str  # posture name of bpark / ypark
    hand_range: tuple[float, float]  # finger opening, m
    finger_speed: float  # m/s
    #: the wrist sensor's rating: the largest force (N) along, and torque (N·m) about, any of its
    #: axes; beyond it a run stops (SENSOR_FORCE_RATING, SENSOR_TORQUE_RATING by default)
    sensor_rating: tuple[float, float] = (SENSOR_FORCE_RATING, SENSOR_TORQUE_RATING)

    @property
    def park_frame(self) -> str:
        """The AL name of this arm's park frame: ``bpark`` for ``barm``, ``ypark`` for ``yarm``."""
        return (self.name[:-3] if self.name.endswith("arm") else self.name + "_") + "park"

    def __post_init__(self) -> None:
        lo, hi = self.hand_range
        speed = self.finger_speed
        if not (OPENING.admits(lo) and OPENING.admits(hi) and lo < hi and FINGER_SPEED.admits(speed)):
            raise CellError(f"arm {self.name}: hand_range {self.hand_range} or finger_speed {speed} "
                            "is not finite and in range")


@dataclass(frozen=True, slots=True)
class Surface:
    """A horizontal plane ``z = height`` that pushes up on what goes below it (kinematic backend).

    ``region`` (xmin, xmax, ymin, ymax) limits it; ``holes`` are discs (x, y, radius) where it is
    absent. Metres and N/m.
    """

    name: str
    height: float
    stiffness: float
    region: tuple[float, float, float, float] | None = None
    holes: tuple[tuple[float, float, float], ...] = ()

    def contains(self, x: float, y: float) -> bool:
        """True when (x, y) lies on the surface (inside its region, outside its holes)."""
        if self.region is not None:
            x0, x1, y0, y1 = self.region
            if not (x0 <= x <= x1 and y0 <= y <= y1):
                return False
        return all((x - hx) ** 2 + (y - hy) ** 2 > r * r for hx, hy, r in self.holes)


#: Body shapes a cell can declare.
SHAPES = ("box", "cylinder", "sphere", "block_with_hole", "mesh", "gdp")


@dataclass(frozen=True)
class Body:
    """A body of the cell (PyBullet backend): its shape, where it is, and how it behaves.

    ``pose`` is station ← the body's centre (a cylinder's axis is its z). ``size`` is
    (x, y, z) for boxes and blocks, (diameter, diameter, length) for cylinders, (d, d, d) for
    spheres; a ``mesh`` is an .obj file whose coordinates, in the cell's length unit, are
    scaled by ``scale`` (``size[0]`` holds the factor to metres); a cylinder with a ``head``
    (diameter, length) on its top end is a bolt or a peg with a collar. ``hole`` (diameter,
    depth, x, y) is a vertical hole drilled from the top face of a ``block_with_hole`` at
    (x, y) of its centre. ``mass`` 0 makes it static. SI units.
    """

    name: str
    shape: str
    size: tuple[float, float, float]
    pose: FloatArray
    mass: float = 0.0
    friction: float = 0.8
    stiffness: float | None = None  # contact stiffness N/m (None: PyBullet's rigid default)
    damping: float | None = None
    hole: tuple[float, float, float, float] | None = None
    head: tuple[float, float] | None = None  # a cylinder's head (diameter, length) on its top: a bolt
    mesh: str | None = None  # a mesh body's .obj file (its coordinates × size[0] are metres)
    concave: bool = False  # a static mesh collides as its triangles (True) or its convex hull
    color: tuple[float, float, float, float] = (0.6, 0.6, 0.65, 1.0)
    line: int = 0
    #: a ``gdp`` body: its solid (robolang.gdp.solids.Solid; ``pose`` places the solid's own
    #: frame), its centre of mass in that frame and its inertia about it (diagonal, kg·m²)
    solid: Any = field(default=None, compare=False, repr=False)
    com: tuple[float, float, float] = (0.0, 0.0, 0.0)
    inertia: tuple[float, float, float] | None = None
    model: str = ""  # "file.gdp:Solid"
    #: a threaded hole (x, y in the body's frame, entrance height above the body's origin,
    #: radius, m; rate N·m per degree past seating): see robolang.workcell.thread
    thread: tuple[float, float, float, float, float] | None = None

    def __post_init__(self) -> None:
        # the last line of defence before PyBullet, which crashes (not raises) on some values:
        # whoever builds a Body, its geometry and physics are finite and in range
        problem = body_problem(self)
        if problem is not None:
            raise CellError(f"body {self.name}{f' (line {self.line})' if self.line else ''}: {problem}")


def _finite(values: object) -> bool:
    return bool(np.all(np.isfinite(np.asarray(values, dtype=np.float64))))


def body_problem(body: Body) -> str | None:
    """What makes ``body`` impossible to simulate (non-finite, negative, wrong-length values), or None."""
    if body.shape not in SHAPES:
        return f"shape {body.shape!r} is not one of {', '.join(SHAPES)}"
    checks: list[tuple[str, object, bool]] = [
        ("size", body.size, len(body.size) == 3 and _finite(body.size) and min(body.size) > 0),
        ("pose", body.pose, np.shape(body.pose) == (4, 4) and _finite(body.pose)),
        ("mass", body.mass, MASS.admits(body.mass)),
        ("friction", body.friction, FRICTION.admits(body.friction)),
        ("stiffness", body.stiffness, body.stiffness is None or STIFFNESS.admits(body.stiffness)),
        ("damping", body.damping, body.damping is None or DAMPING.admits(body.damping)),
        ("color", body.color, len(body.color) == 4 and all(COLOUR.admits(c) for c in body.color)),
        ("com", body.com, len(body.com) == 3 and _finite(body.com)),
        ("inertia", body.inertia, body.inertia is None or (len(body.inertia) == 3 and _finite(body.inertia)
                                                           and min(body.inertia) >= 0)),
        ("hole", body.hole, body.hole is None or (len(body.hole) == 4 and _finite(body.hole)
                                                  and min(body.hole[:2]) > 0)),
        ("head", body.head, body.head is None or (len(body.head) == 2 and _finite(body.head)
                                                  and min(body.head) > 0)),
        ("thread", body.thread, body.thread is None or (len(body.thread) == 5 and _finite(body.thread)
                                                        and min(body.thread[3:]) > 0)),
    ]
    bad = next(((what, value) for what, value, ok in checks if not ok), None)
    return None if bad is None else f"{bad[0]} {bad[1]!r} is not finite, positive or of the right length"
