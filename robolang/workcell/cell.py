"""Workcell files (TOML): arms placed in the station frame, their tools and hands, scripted surfaces.

A cell names the arms a program can move (AL's ``barm``/``yarm`` with their hands
``bhand``/``yhand``) and places each robot model of the DH library in the station frame. The
kinematic backend also reads ``[[surface]]`` tables: horizontal planes with a stiffness that
produce the scripted force a force monitor can feel without a physics engine. Numbers are
written in the file's ``length_unit`` / ``angle_unit``; field names carry other units
(``stiffness_N_per_mm``). The PyBullet workcell extends this format with bodies.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from robolang import units
from robolang.kinematics.robot import (
    COORDINATE,
    MAX_COORDINATE,
    SIZE,
    Place,
    Range,
    Robot,
    RobotModelError,
    checked,
    file_units,
    header_line,
    placement,
    read_toml,
    robot,
    table_lines,
    text_value,
    unknown_keys,
)
from robolang.resources import cells_dir
from robolang.spatial.types import FloatArray


class CellError(ValueError):
    """A workcell file (or name) is wrong; ``str()`` is a one-line message with file:line."""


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
    #: a ``gdp`` body: its solid (robolang.world.solids.Solid; ``pose`` places the solid's own
    #: frame), its centre of mass in that frame and its inertia about it (diagonal, kg·m²)
    solid: Any = field(default=None, compare=False, repr=False)
    com: tuple[float, float, float] = (0.0, 0.0, 0.0)
    inertia: tuple[float, float, float] | None = None
    model: str = ""  # "file.gdp:Solid"
    #: a threaded hole (x, y in the body's frame, entrance height above the body's origin,
    #: radius, m; rate N·m per degree past seating): see robolang.backends.thread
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


@dataclass(frozen=True)
class Cell:
    """A workcell: arms by name, surfaces, bodies, and where it was read from."""

    name: str
    title: str
    arms: Mapping[str, ArmSpec]
    surfaces: tuple[Surface, ...]
    source: str
    bodies: tuple[Body, ...] = ()
    table_height: float | None = None  # a static table top at this z (PyBullet backend)
    table_contact: tuple[float, float] = (2.5e3, 25.0)  # its contact stiffness N/m, damping N·s/m
    frames: Mapping[str, FloatArray] = field(default_factory=dict)  # named frames → predeclared FRAMEs

    def without(self, body: str) -> Cell:
        """The same cell without one body (or, for a block, without its hole)."""
        from dataclasses import replace

        out = []
        for b in self.bodies:
            if b.name == body:
                continue
            if f"{b.name}.hole" == body:
                b = replace(b, shape="box", hole=None)
            out.append(b)
        return replace(self, bodies=tuple(out))

    def arm_of_hand(self, hand: str) -> ArmSpec | None:
        """The arm whose hand is called ``hand``."""
        return next((a for a in self.arms.values() if a.hand == hand), None)


def available_cells() -> list[str]:
    """Names of the shipped cells."""
    return sorted(p.stem for p in cells_dir().glob("*.toml"))


def load_cell(name: str) -> Cell:
    """A shipped cell by name, or a cell file path ending in ``.toml``."""
    if name.endswith(".toml"):
        return load_cell_file(Path(name))
    known = available_cells()
    if name.lower() not in known:
        raise CellError(f"unknown cell {name!r} (known: {', '.join(known)}; or give a .toml file)")
    return load_cell_file(cells_dir() / f"{name.lower()}.toml")


#: The ranges of a cell file's numbers (SI, after the file's units; see docs/pages/simulation.md).
MASS = Range(0.0, 1e4, "a mass from 0 (static) to 10000 kg")
#: The least mass of a moving body (kg): below it PyBullet's dynamics are meaningless.
MIN_MASS = 1e-6
FRICTION = Range(0.0, 10.0, "a friction coefficient from 0 to 10")
STIFFNESS = Range(1.0, 1e9, "a stiffness from 0.001 to 1e6 N/mm")
DAMPING = Range(0.0, 1e9, "a damping from 0 to 1e6 N·s/mm")
COLOUR = Range(0.0, 1.0, "a colour component from 0 to 1")
FINGER_SPEED = Range(1e-4, 10.0, "a speed from 0.1 mm/s to 10 m/s")
OPENING = Range(0.0, 1.0, "an opening from 0 to 1 m")
MESH_SCALE = Range(1e-9, 1e3, "a scale from 1e-9 to 1000 m per mesh unit")
DENSITY = Range(1e-3, 1e5, "a density from 0.001 to 100000 kg/m³")
TORQUE_RATE = Range(1e-6, 1e3, "a rate from 1e-6 to 1000 N·m per degree")

#: Every number a cell file can hold, by table and key: its range and its unit ("length": the
#: file's length_unit, "length/s" per second of it; "N/mm", "N·s/mm" are converted to N/m, N·s/m).
NUMBERS: dict[str, tuple[Range, str]] = {
    "cell.table_height": (COORDINATE, "length"),
    "cell.table_stiffness_N_per_mm": (STIFFNESS, "N/mm"),
    "cell.table_damping_N_s_per_mm": (DAMPING, "N·s/mm"),
    "arm.hand_opening": (OPENING, "length"),
    "arm.finger_speed": (FINGER_SPEED, "length/s"),
    "surface.height": (COORDINATE, "length"),
    "surface.stiffness_N_per_mm": (STIFFNESS, "N/mm"),
    "surface.region": (COORDINATE, "length"),
    "surface.holes": (COORDINATE, "length"),  # x, y (the radius is a size)
    "surface.holes.radius": (SIZE, "length"),
    "body.size": (SIZE, "length"),
    "body.mass": (MASS, "kg"),
    "body.friction": (FRICTION, ""),
    "body.stiffness_N_per_mm": (STIFFNESS, "N/mm"),
    "body.damping_N_s_per_mm": (DAMPING, "N·s/mm"),
    "body.color": (COLOUR, ""),
    "body.scale": (MESH_SCALE, "scale"),
    "body.density": (DENSITY, "kg/m³"),
    "body.hole.diameter": (SIZE, "length"),
    "body.hole.depth": (SIZE, "length"),
    "body.hole.at": (COORDINATE, "length"),
    "body.head.diameter": (SIZE, "length"),
    "body.head.length": (SIZE, "length"),
    "body.thread.at": (COORDINATE, "length"),
    "body.thread.top": (COORDINATE, "length"),
    "body.thread.diameter": (SIZE, "length"),
    "body.thread.torque_N_m_per_deg": (TORQUE_RATE, "N·m/deg"),
}

#: The keys of each table (a key the table does not have is an error, not ignored).
CELL_KEYS = ("name", "title", "length_unit", "angle_unit", "table_height", "table_stiffness_N_per_mm",
             "table_damping_N_s_per_mm", "arm", "surface", "body", "frames")
ARM_KEYS = ("name", "hand", "robot", "base", "tool", "start", "park", "hand_opening", "finger_speed")
SURFACE_KEYS = ("name", "height", "stiffness_N_per_mm", "region", "holes")
_BODY = ("name", "shape", "at", "color", "mass", "friction", "stiffness_N_per_mm", "damping_N_s_per_mm")
BODY_KEYS: dict[str, tuple[str, ...]] = {
    "box": (*_BODY, "size"),
    "sphere": (*_BODY, "size"),
    "cylinder": (*_BODY, "size", "head"),
    "block_with_hole": (*_BODY, "size", "hole"),
    "mesh": (*_BODY, "file", "scale", "concave"),
    "gdp": (*_BODY, "file", "solid", "density", "thread"),
}
#: A name of the cell (arm, hand, body, frame): a program name.
NAME = r"[A-Za-z][A-Za-z0-9_]*"


class _Table:
    """One table of the cell file being read: its values, its place, the file's units."""

    def __init__(self, kind: str, data: object, place: Place, length: units.Unit, angle: units.Unit,
                 prefix: str = "") -> None:
        if not isinstance(data, dict):
            raise CellError(f"{place.at()}: {prefix.rstrip('.') or kind} must be a table, got {data!r}")
        self.kind, self.data, self.place, self.length, self.angle = kind, data, place, length, angle
        self.prefix = prefix

    def where(self, key: str | None = None) -> str:
        return self.place.at(key)

    def has(self, key: str) -> bool:
        return key in self.data

    def _scale_unit(self, unit: str) -> tuple[float, str]:
        if unit in ("length", "scale"):
            return self.length.scale, self.length.name if unit == "length" else f"(× {self.length.name})"
        if unit == "length/s":
            return self.length.scale, f"{self.length.name}/s"
        if unit in ("N/mm", "N·s/mm"):
            return 1000.0, unit
        return 1.0, unit

    def number(self, key: str, default: object = None, spec: str | None = None, value: object = None,
               what: str | None = None) -> float:
        """The SI value of a number of the table, checked against its range in NUMBERS."""
        rng, unit = NUMBERS[f"{self.kind}.{spec or key}"]
        scale, shown = self._scale_unit(unit)
        raw = self.data.get(key, default) if value is None else value
        if raw is None:
            raise CellError(f"{self.where()}: {self.prefix}{key} is missing")
        return checked(raw, self.where(key), what or f"{self.prefix}{key}", rng, scale, shown, CellError)

    def numbers(self, key: str, count: int | tuple[int, ...], shape: str, default: object = None,
                spec: str | None = None) -> list[float]:
        """A list of ``count`` numbers (``shape`` says how it is written), each checked."""
        raw = self.data.get(key, default)
        counts = (count,) if isinstance(count, int) else count
        if not isinstance(raw, list) or len(raw) not in counts:
            raise CellError(f"{self.where(key)}: {self.prefix}{key} is {shape}, got {raw!r}")
        return [self.number(key, spec=spec, value=v) for v in raw]

    def text(self, key: str, default: str | None = None, pattern: str | None = None,
             shape: str = "") -> str:
        raw = self.data.get(key, default)
        if raw is None:
            raise CellError(f"{self.where()}: {self.prefix}{key} is missing")
        return text_value(raw, self.where(key), f"{self.prefix}{key}", CellError, pattern, shape)

    def flag(self, key: str, default: bool) -> bool:
        raw = self.data.get(key, default)
        if not isinstance(raw, bool):
            raise CellError(f"{self.where(key)}: {self.prefix}{key} must be true or false, got {raw!r}")
        return raw

    def placed(self, key: str) -> FloatArray:
        return placement(self.data.get(key), self.length, self.angle, self.where(key), key, CellError)

    def sub(self, key: str, keys: tuple[str, ...], required: tuple[str, ...], shape: str) -> _Table:
        """An inline table of this one (``hole = { … }``): its keys checked, its messages at its line."""
        raw = self.data[key]
        line = self.place.key_line(key)
        place = self.place.table(line, self.place.label, by_key=False)
        if not isinstance(raw, dict) or not set(required) <= set(raw):
            raise CellError(f"{place.at()}: {key} = {shape}, got {raw!r}")
        unknown_keys(raw, keys, place, key, CellError)
        return _Table(f"{self.kind}.{key}", raw, place, self.length, self.angle, f"{key}.")


def load_cell_file(path: Path) -> Cell:
    """Read and validate a cell file; every error names the file, the line and the value."""
    text, data = read_toml(path, "cell file", CellError)
    place = Place(str(path), tuple(text.splitlines()))
    return _cell(data, path, place, table_lines(text, "arm"), table_lines(text, "surface"),
                 table_lines(text, "body"))


def _tables(data: dict[str, Any], key: str, place: Place, lines: list[int], label: str) -> list[Place]:
    """The places of the ``[[key]]`` tables (``data[key]`` must be a list of tables)."""
    raw = data.get(key, [])
    if not isinstance(raw, list) or not all(isinstance(t, dict) for t in raw):
        raise CellError(f"{place.at(key)}: {key} must be [[{key}]] tables, got {raw!r}")
    return [place.table(lines[i] if i < len(lines) else 0, label) for i in range(len(raw))]


def _cell(data: dict[str, Any], path: Path, place: Place, arm_lines: list[int], surface_lines: list[int],
          body_lines: list[int]) -> Cell:
    file = str(path)
    if not data.get("arm"):
        raise CellError(f"{file}: a cell needs at least one [[arm]] table")
    unknown_keys(data, CELL_KEYS, place, "a cell file", CellError)
    length, angle = file_units(data, place, CellError)
    top = _Table("cell", data, place, length, angle)
    names: dict[str, str] = {}  # every name of the cell (lower case) → what it names, for repeats

    def claim(name: str, what: str, where: Place, key: str) -> None:
        low = name.lower()
        # a frame may be named after a body or the table (the seed's frame of the block,
        # ``bloque``): objects are not program names; every other repeat is a mistake
        if low in names and not (what == "the frame" and names[low].startswith(("the body", "the table"))):
            raise CellError(f"{where.at(key)}: {what} {name!r} has the name of {names[low]}: arms, hands, "
                            "bodies and frames need names of their own")
        names[low] = f"{what} {name!r} (line {where.key_line(key)})"

    table = None if "table_height" not in data else top.number("table_height")
    contact = (top.number("table_stiffness_N_per_mm", 2.5), top.number("table_damping_N_s_per_mm", 0.025))
    if table is not None:
        names["table"] = "the table (table_height)"
    arms: dict[str, ArmSpec] = {}
    arm_places = _tables(data, "arm", place, arm_lines, "")
    for a, where in zip(data["arm"], arm_places, strict=True):
        arm = _arm(_Table("arm", a, where, length, angle), path.parent)
        claim(arm.name, "the arm", where, "name")
        claim(arm.hand, "the hand", where, "hand" if "hand" in a else "name")
        arms[arm.name] = arm
    surfaces: list[Surface] = []
    for s, where in zip(data.get("surface", []), _tables(data, "surface", place, surface_lines, ""),
                        strict=True):
        surface = _surface(_Table("surface", s, where, length, angle))
        if any(o.name == surface.name for o in surfaces):
            raise CellError(f"{where.at('name')}: a second surface called {surface.name!r}")
        surfaces.append(surface)
    bodies: list[Body] = []
    for b, where in zip(data.get("body", []), _tables(data, "body", place, body_lines, ""), strict=True):
        body = _body(_Table("body", b, where, length, angle), path.parent)
        claim(body.name, "the body", where, "name")
        bodies.append(body)
    frames: dict[str, FloatArray] = {}
    raw_frames = data.get("frames", {})
    if not isinstance(raw_frames, dict):
        raise CellError(f"{place.at('frames')}: [frames] is a table of name = {{ xyz = …, rotations = … }}")
    frame_place = place.table(header_line(place, "frames")) if header_line(place, "frames") else place
    reserved = _program_names()
    for fname, spec in raw_frames.items():
        at = frame_place.at(fname)
        if not re.fullmatch(NAME, fname):
            raise CellError(f"{at}: frame name {fname!r} is not a program name")
        if fname.lower() in reserved:
            raise CellError(f"{at}: frame name {fname!r} is a predeclared name of AL or AML "
                            f"({reserved[fname.lower()]}); choose another")
        claim(fname, "the frame", frame_place, fname)
        frames[fname.lower()] = placement(spec, length, angle, at, f"frames.{fname}", CellError)
    return Cell(top.text("name", path.stem), top.text("title", path.stem), arms, tuple(surfaces), file,
                tuple(bodies), table, contact, frames)


def _program_names() -> dict[str, str]:
    """Names a cell's frame cannot take: AL's and AML's reserved words and predeclared names."""
    from robolang.al import prelude
    from robolang.al.keywords import KEYWORDS
    from robolang.aml.parser import KEYWORDS as AML_KEYWORDS

    out: dict[str, str] = {}
    for words, what in ((prelude.UNIT_NAMES, "a unit"), (prelude.DIMENSION_WORDS, "a dimension"),
                        (prelude.VARIABLES, "a variable"), (prelude.CONSTANTS, "a constant"),
                        (prelude.DEVICES, "a device"), (prelude.FUNCTIONS, "a function"),
                        (KEYWORDS, "a reserved word"), (AML_KEYWORDS, "a reserved word of AML")):
        out.update((str(w).lower(), what) for w in words)
    return out


def _body(t: _Table, folder: Path) -> Body:
    for key in ("name", "shape"):
        if not t.has(key):
            raise CellError(f"{t.where()}: [[body]] needs {key!r}")
    name = t.text("name", pattern=NAME, shape="a program name (a letter, then letters, digits, _)").lower()
    t.place = t.place.table(t.place.line, f"body {name}")
    shape = t.text("shape")
    if shape not in SHAPES:
        raise CellError(f"{t.where('shape')}: shape must be one of {', '.join(SHAPES)}, not {shape!r}")
    unknown_keys(t.data, BODY_KEYS[shape], t.place, f"a {shape} body", CellError)
    if t.has("damping_N_s_per_mm") and not t.has("stiffness_N_per_mm"):
        raise CellError(f"{t.where('damping_N_s_per_mm')}: damping_N_s_per_mm goes with stiffness_N_per_mm "
                        "(a soft contact); alone it does nothing")
    if shape == "mesh":
        return _mesh_body(t, name, folder)
    if shape == "gdp":
        return _gdp_body(t, name, folder)
    if not t.has("size"):
        raise CellError(f"{t.where()}: [[body]] needs 'size'")
    want = 3 if shape in ("box", "block_with_hole") else 2 if shape == "cylinder" else 1
    what = {3: "[x, y, z]", 2: "[diameter, length]", 1: "[diameter]"}[want]
    s = t.numbers("size", want, f"{what} for a {shape}")
    full = (s[0], s[1], s[2]) if want == 3 else (s[0], s[0], s[1]) if want == 2 else (s[0],) * 3
    hole = None
    if shape == "block_with_hole":
        if not t.has("hole"):
            raise CellError(f"{t.where()}: a block_with_hole needs hole = {{ diameter = …, depth = … }}")
        h = t.sub("hole", ("diameter", "depth", "at"), ("diameter", "depth"),
                  "{ diameter = …, depth = …, at = [x, y] }")
        hd, depth = h.number("diameter"), h.number("depth")
        hx, hy = h.numbers("at", 2, "[x, y] (the hole's centre on the top face)", [0, 0])
        if not (hd < min(full[0], full[1]) and depth <= full[2]):
            raise CellError(f"{h.where()}: the hole must fit inside the block (a diameter below its "
                            "width, a depth at most its height)")
        r = hd / 2
        if abs(hx) + r >= full[0] / 2 or abs(hy) + r >= full[1] / 2:
            raise CellError(f"{h.where()}: the hole must fit inside the block (its edge inside the top face)")
        if t.has("mass") and t.number("mass") > 0:
            raise CellError(f"{t.where('mass')}: a block_with_hole is static: leave its mass out (or 0)")
        hole = (hd, depth, hx, hy)
    head = None
    if t.has("head"):
        hd_ = t.sub("head", ("diameter", "length"), ("diameter", "length"), "{ diameter = …, length = … }")
        head = (hd_.number("diameter"), hd_.number("length"))
    return Body(
        name, shape, full, t.placed("at"), mass=_mass(t), friction=t.number("friction", 0.8),
        stiffness=_soft(t, "stiffness_N_per_mm"), damping=_soft(t, "damping_N_s_per_mm"),
        hole=hole, head=head, color=_colour(t), line=t.place.line,
    )


def _mass(t: _Table) -> float:
    """A body's mass: 0 (static, the default) or from :data:`MIN_MASS` to 10 t."""
    mass = t.number("mass", 0.0)
    if 0 < mass < MIN_MASS:
        raise CellError(f"{t.where('mass')}: mass must be 0 (static) or at least {MIN_MASS * 1e6:g} mg, "
                        f"got {t.data['mass']!r}")
    return mass


def _soft(t: _Table, key: str) -> float | None:
    """A body's contact stiffness or damping (N/m, N·s/m), None when the file leaves it out."""
    return t.number(key) if t.has(key) else None


def _colour(t: _Table) -> tuple[float, float, float, float]:
    """A body's ``color`` (RGBA, alpha 1 when left out)."""
    c = t.numbers("color", (3, 4), "[r, g, b] or [r, g, b, a] in 0…1", [0.6, 0.6, 0.65, 1.0])
    return c[0], c[1], c[2], c[3] if len(c) == 4 else 1.0


def _arm(t: _Table, folder: Path) -> ArmSpec:
    for key in ("name", "robot"):
        if not t.has(key):
            raise CellError(f"{t.where()}: [[arm]] needs {key!r}")
    unknown_keys(t.data, ARM_KEYS, t.place, "an [[arm]]", CellError)
    name = t.text("name", pattern=NAME, shape="a program name (a letter, then letters, digits, _)").lower()
    t.place = t.place.table(t.place.line, f"arm {name}")
    model_name = t.text("robot")
    if model_name.lower().endswith(".toml"):  # a model file: next to the cell, like its meshes
        model_name = str(_inside(t, "robot", folder, "robot model"))
    try:
        model = robot(model_name)
    except RobotModelError as exc:  # the model's own mistake, or its name: at the [[arm]]'s line
        raise CellError(f"{t.where()}: {exc}") from None
    if t.has("base"):  # the cell places the arm; otherwise the model's own base stays
        model = model.with_base(t.placed("base"))
    if t.has("tool"):
        model = model.with_tool(model.tool @ t.placed("tool"))
    for key in ("start", "park"):
        posture = t.text(key, "park")
        if posture not in model.postures:
            raise CellError(
                f"{t.where(key)}: {model.name} has no posture {posture!r} "
                f"(known: {', '.join(sorted(model.postures))})"
            )
    lo, hi = t.numbers("hand_opening", 2, "[closed, open]", [0, 4 * units.INCH / t.length.scale])
    if not lo < hi:
        raise CellError(f"{t.where('hand_opening')}: hand_opening must be [closed, open] with "
                        "0 ≤ closed < open")
    speed = t.number("finger_speed", 0.1 / t.length.scale)
    default_hand = name[0] + "hand" if name.endswith("arm") else name + "_hand"
    hand = t.text("hand", default_hand, NAME, "a program name (a letter, then letters, digits, _)").lower()
    return ArmSpec(name, hand, model, t.text("start", "park"), t.text("park", "park"), (lo, hi), speed)


def _surface(t: _Table) -> Surface:
    if not t.has("height") or not t.has("stiffness_N_per_mm"):
        raise CellError(f"{t.where()}: [[surface]] needs height and stiffness_N_per_mm")
    unknown_keys(t.data, SURFACE_KEYS, t.place, "a [[surface]]", CellError)
    name = t.text("name", "surface")
    t.place = t.place.table(t.place.line, f"surface {name}")
    k = t.number("stiffness_N_per_mm")
    reg: tuple[float, float, float, float] | None = None
    if t.has("region"):
        x0, x1, y0, y1 = t.numbers("region", 4, "[xmin, xmax, ymin, ymax]")
        if not (x0 < x1 and y0 < y1):
            raise CellError(f"{t.where('region')}: region is [xmin, xmax, ymin, ymax] with xmin < xmax "
                            "and ymin < ymax")
        reg = (x0, x1, y0, y1)
    holes = []
    raw_holes = t.data.get("holes", [])
    if not isinstance(raw_holes, list):
        raise CellError(f"{t.where('holes')}: holes is a list of [x, y, radius], got {raw_holes!r}")
    for h in raw_holes:
        if not isinstance(h, list) or len(h) != 3:
            raise CellError(f"{t.where('holes')}: each hole is [x, y, radius], got {h!r}")
        hx, hy = (t.number("holes", value=v) for v in h[:2])
        holes.append((hx, hy, t.number("holes", spec="holes.radius", value=h[2], what="a hole's radius")))
    return Surface(name, t.number("height"), k, reg, tuple(holes))


def _inside(t: _Table, key: str, folder: Path, kind: str) -> Path:
    """The file ``key`` names, resolved: it must lie in the cell's folder (or below it)."""
    raw = t.text(key)
    if not raw or "\x00" in raw:
        raise CellError(f"{t.where(key)}: {key} {raw!r} is not a file name")
    given = Path(raw)
    base = folder.resolve()
    resolved = (base / given).resolve()  # symbolic links followed: a link must stay inside too
    if given.is_absolute() or not resolved.is_relative_to(base):
        raise CellError(f"{t.where(key)}: the {kind} file {raw!r} is outside the cell's folder: give a path "
                        "relative to the cell file, in its folder or below")
    return resolved


def _mesh_body(t: _Table, name: str, folder: Path) -> Body:
    if not t.has("file"):
        raise CellError(f"{t.where()}: a mesh body needs file = \"part.obj\" (relative to the cell file)")
    mesh = _inside(t, "file", folder, "mesh")
    if mesh.suffix.lower() != ".obj" or not mesh.is_file():
        raise CellError(f"{t.where('file')}: mesh file {t.data['file']!r} is not an .obj file next to the "
                        f"cell ({mesh})")
    scale = t.number("scale", 1.0)
    _check_obj(mesh, scale, t.where("file"))
    mass = _mass(t)
    concave = t.flag("concave", False)
    if concave and mass > 0:
        raise CellError(f"{t.where('concave')}: concave = true is for a static mesh (a moving one collides "
                        "as its convex hull): leave the mass out or set concave = false")
    return Body(name, "mesh", (scale, scale, scale), t.placed("at"), mass=mass,
                friction=t.number("friction", 0.8), stiffness=_soft(t, "stiffness_N_per_mm"),
                damping=_soft(t, "damping_N_s_per_mm"), color=_colour(t), mesh=str(mesh), concave=concave,
                line=t.place.line)


def _check_obj(mesh: Path, scale: float, where: str) -> None:
    """Every vertex of an .obj file is finite and, scaled to metres, within the cell's bounds."""
    try:
        lines = mesh.read_bytes().decode("utf-8", errors="replace").splitlines()
    except OSError as exc:
        raise CellError(f"{where}: cannot read the mesh file {mesh.name}: {exc.strerror or exc}") from None
    for n, text in enumerate(lines, 1):
        if not text.startswith("v "):
            continue
        parts = text.split()[1:4]
        try:
            xyz = [float(v) for v in parts]
        except ValueError:
            xyz = []
        if len(xyz) != 3 or not all(math.isfinite(v) and abs(v * scale) <= MAX_COORDINATE for v in xyz):
            raise CellError(f"{where}: {mesh.name}:{n}: a vertex must be 3 finite numbers within "
                            f"±{MAX_COORDINATE:g} m once scaled, got {text.strip()[:60]!r}")


def _gdp_body(t: _Table, name: str, folder: Path) -> Body:
    """A body modelled in GDP.

    ``file`` (next to the cell), ``solid`` (its name there), and its ``mass`` (kg) or
    ``density`` (kg/m³; neither: static).
    """
    from robolang.diagnostics import RobolangError
    from robolang.world.mass import mass_properties

    for key in ("file", "solid"):
        if not t.has(key):
            raise CellError(f"{t.where()}: a gdp body needs file = \"model.gdp\" and solid = \"Name\"")
    path = _inside(t, "file", folder, "GDP")
    shown = t.data["file"]
    try:
        model = _gdp_models(path)
    except FileNotFoundError:
        raise CellError(f"{t.where('file')}: the GDP file {shown!r} does not exist ({path})") from None
    except IsADirectoryError:
        raise CellError(f"{t.where('file')}: the GDP file {shown!r} is a folder ({path})") from None
    except UnicodeDecodeError as exc:
        raise CellError(f"{t.where('file')}: the GDP file {shown!r} is not UTF-8 text "
                        f"({exc.reason} at byte {exc.start})") from None
    except OSError as exc:
        reason = exc.strerror or exc
        raise CellError(f"{t.where('file')}: cannot read the GDP file {shown!r}: {reason}") from None
    except RobolangError as exc:
        d = exc.diagnostics[0]
        at = f"{d.span.file}:{d.span.line}:{d.span.column}"
        raise CellError(f"{t.where('file')}: {at}: {d.message}") from None
    solid_name = t.text("solid")
    try:
        solid = model.solid(solid_name)
    except KeyError as exc:
        raise CellError(f"{t.where('solid')}: {exc.args[0]}") from None
    if t.has("mass") and t.has("density"):
        raise CellError(f"{t.where('density')}: give the mass or the density, not both")
    mass = _mass(t)
    props = None
    density = t.number("density") if t.has("density") else None
    try:
        if density is not None:
            props = mass_properties(solid, density=density)
        elif mass > 0:
            props = mass_properties(solid, mass=mass)
    except ValueError as exc:
        raise CellError(f"{t.where('solid')}: <<{solid_name}>>: {exc}") from None
    if props is not None and not (math.isfinite(props.mass) and np.all(np.isfinite(props.centre))
                                  and np.all(np.isfinite(props.inertia))):
        raise CellError(f"{t.where('solid')}: <<{solid_name}>> has no finite mass properties")
    if props is not None and not (MASS.admits(props.mass) and props.mass >= MIN_MASS):
        raise CellError(f"{t.where('density')}: <<{solid_name}>> would weigh {props.mass:.6g} kg: a moving "
                        f"body's mass is from {MIN_MASS * 1e6:g} mg to {MASS.high:g} kg")
    lo, hi = solid.bounds()
    size = tuple(float(v) for v in hi - lo)
    com = (0.0, 0.0, 0.0) if props is None else tuple(float(v) for v in props.centre)
    inertia = None if props is None else tuple(float(v) for v in props.inertia.diagonal())
    thread = None
    if t.has("thread"):
        th = t.sub("thread", ("at", "top", "diameter", "torque_N_m_per_deg"), ("top", "diameter",
                   "torque_N_m_per_deg"), "{ at = [x, y], top = …, diameter = …, torque_N_m_per_deg = … }")
        tx, ty = th.numbers("at", 2, "[x, y] (the hole's axis in the body's frame)", [0, 0])
        thread = (tx, ty, th.number("top"), th.number("diameter") / 2, th.number("torque_N_m_per_deg"))
    return Body(name, "gdp", (size[0], size[1], size[2]), t.placed("at"),
                mass=0.0 if props is None else props.mass,
                friction=t.number("friction", 0.8),
                stiffness=_soft(t, "stiffness_N_per_mm"), damping=_soft(t, "damping_N_s_per_mm"),
                color=_colour(t), concave=props is None, line=t.place.line, solid=solid,
                com=(com[0], com[1], com[2]),
                inertia=None if inertia is None else (inertia[0], inertia[1], inertia[2]),
                model=f"{path.name}:{solid_name}", thread=thread)


_GDP_CACHE: dict[tuple[Path, float], Any] = {}


def _gdp_models(path: Path) -> Any:
    """The model a GDP file builds (read once per process and modification time)."""
    from robolang.world.gdp import build_file

    key = (path, path.stat().st_mtime)
    if key not in _GDP_CACHE:
        _GDP_CACHE[key] = build_file(path)
    return _GDP_CACHE[key]


def station_point(t: FloatArray) -> tuple[float, float, float]:
    """The origin of a 4x4 frame as a tuple."""
    return float(t[0, 3]), float(t[1, 3]), float(t[2, 3])
