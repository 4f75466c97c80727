"""Workcell files (TOML): arms placed in the station frame, their tools and hands, scripted surfaces.

A cell names the arms a program can move (AL's ``barm``/``yarm`` with their hands
``bhand``/``yhand``) and places each robot model of the DH library in the station frame. The
kinematic backend also reads ``[[surface]]`` tables: horizontal planes with a stiffness that
produce the scripted force a force monitor can feel without a physics engine. Numbers are
written in the file's ``length_unit`` / ``angle_unit``; field names carry other units
(``stiffness_N_per_mm``). The PyBullet workcell extends this format with bodies.
"""

from __future__ import annotations

import re
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from robolang import units
from robolang.kinematics.robot import Robot, RobotModelError, placement, robot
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


def _lines(text: str, header: str) -> list[int]:
    pattern = re.compile(rf"^[ \t]*\[\[[ \t]*{re.escape(header)}[ \t]*\]\]", re.MULTILINE)
    return [text.count("\n", 0, m.start()) + 1 for m in pattern.finditer(text)]


def _number(value: object, where: str, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise CellError(f"{where}: {what} must be a number, got {value!r}")
    return float(value)


def load_cell_file(path: Path) -> Cell:
    """Read and validate a cell file; every error names the file and line."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise CellError(f"{path}: no such cell file") from None
    except OSError as exc:
        raise CellError(f"{path}: cannot read the cell file: {exc.strerror}") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        line = getattr(exc, "lineno", None)
        where = f"{path}:{line}" if line else str(path)
        raise CellError(f"{where}: invalid TOML: {getattr(exc, 'msg', exc)}") from None
    return _cell(data, path, _lines(text, "arm"), _lines(text, "surface"), _lines(text, "body"))


def _cell(data: dict[str, Any], path: Path, arm_lines: list[int], surface_lines: list[int],
          body_lines: list[int]) -> Cell:
    file = str(path)
    try:
        length = units.unit(str(data.get("length_unit", "m")))
        angle = units.unit(str(data.get("angle_unit", "rad")))
    except ValueError as exc:
        raise CellError(f"{file}: {exc}") from None
    if length.dim != units.LENGTH or angle.dim != units.ANGLE:
        raise CellError(f"{file}: length_unit/angle_unit have the wrong dimension")
    arms: dict[str, ArmSpec] = {}
    arm_tables = data.get("arm", [])
    if not isinstance(arm_tables, list) or not arm_tables:
        raise CellError(f"{file}: a cell needs at least one [[arm]] table")
    for i, a in enumerate(arm_tables):
        where = f"{file}:{arm_lines[i]}" if i < len(arm_lines) else file
        arm = _arm(a, where, length, angle)
        if arm.name in arms:
            raise CellError(f"{where}: a second arm called {arm.name!r}")
        arms[arm.name] = arm
    surfaces = []
    for i, s in enumerate(data.get("surface", [])):
        where = f"{file}:{surface_lines[i]}" if i < len(surface_lines) else file
        surfaces.append(_surface(s, where, length))
    bodies: list[Body] = []
    for i, b in enumerate(data.get("body", [])):
        where = f"{file}:{body_lines[i]}" if i < len(body_lines) else file
        body = _body(b, where, length, angle, body_lines[i] if i < len(body_lines) else 0, path.parent)
        if any(o.name == body.name for o in bodies):
            raise CellError(f"{where}: a second body called {body.name!r}")
        bodies.append(body)
    table = data.get("table_height")
    contact = (
        _number(data.get("table_stiffness_N_per_mm", 2.5), file, "table_stiffness_N_per_mm") * 1000.0,
        _number(data.get("table_damping_N_s_per_mm", 0.025), file, "table_damping_N_s_per_mm") * 1000.0,
    )
    frames: dict[str, FloatArray] = {}
    raw_frames = data.get("frames", {})
    if not isinstance(raw_frames, dict):
        raise CellError(f"{file}: [frames] is a table of name = {{ xyz = …, rotations = … }}")
    for fname, spec in raw_frames.items():
        if not re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", fname):
            raise CellError(f"{file}: frame name {fname!r} is not a program name")
        try:
            frames[fname.lower()] = placement(spec, length, angle, file, f"frames.{fname}")
        except RobotModelError as exc:
            raise CellError(str(exc)) from None
    return Cell(str(data.get("name", path.stem)), str(data.get("title", path.stem)), arms,
                tuple(surfaces), file, tuple(bodies),
                None if table is None else _number(table, file, "table_height") * length.scale, contact,
                frames)


def _body(b: dict[str, Any], where: str, length: units.Unit, angle: units.Unit, line: int,
          folder: Path) -> Body:
    for key in ("name", "shape"):
        if key not in b:
            raise CellError(f"{where}: [[body]] needs {key!r}")
    shape = str(b["shape"])
    if shape not in SHAPES:
        raise CellError(f"{where}: shape must be one of {', '.join(SHAPES)}, not {shape!r}")
    if shape == "mesh":
        return _mesh_body(b, where, length, angle, line, folder)
    if shape == "gdp":
        return _gdp_body(b, where, length, angle, line, folder)
    if "size" not in b:
        raise CellError(f"{where}: [[body]] needs 'size'")
    size = b["size"]
    want = 3 if shape in ("box", "block_with_hole") else 2 if shape == "cylinder" else 1
    if not isinstance(size, list) or len(size) != want:
        what = {3: "[x, y, z]", 2: "[diameter, length]", 1: "[diameter]"}[want]
        raise CellError(f"{where}: size of a {shape} is {what}")
    s = [_number(v, where, "size") * length.scale for v in size]
    if min(s) <= 0:
        raise CellError(f"{where}: sizes must be positive")
    full = (s[0], s[1], s[2]) if want == 3 else (s[0], s[0], s[1]) if want == 2 else (s[0],) * 3
    try:
        pose = placement(b.get("at"), length, angle, where, "at")
    except RobotModelError as exc:
        raise CellError(str(exc)) from None
    hole = None
    if shape == "block_with_hole":
        h = b.get("hole")
        if not isinstance(h, dict) or "diameter" not in h or "depth" not in h:
            raise CellError(f"{where}: a block_with_hole needs hole = {{ diameter = …, depth = … }}")
        hd = _number(h["diameter"], where, "hole.diameter") * length.scale
        depth = _number(h["depth"], where, "hole.depth") * length.scale
        hx, hy = (_number(v, where, "hole.at") * length.scale for v in h.get("at", [0, 0]))
        if not (0 < hd < min(full[0], full[1]) and 0 < depth <= full[2]):
            raise CellError(f"{where}: the hole must fit inside the block")
        hole = (hd, depth, hx, hy)
    head = None
    if "head" in b:
        hd_ = b["head"]
        if shape != "cylinder" or not isinstance(hd_, dict) or "diameter" not in hd_ or "length" not in hd_:
            raise CellError(f"{where}: a head (diameter, length) goes on a cylinder")
        head = (_number(hd_["diameter"], where, "head.diameter") * length.scale,
                _number(hd_["length"], where, "head.length") * length.scale)
    color = b.get("color", [0.6, 0.6, 0.65, 1.0])
    if not isinstance(color, list) or len(color) not in (3, 4):
        raise CellError(f"{where}: color is [r, g, b] or [r, g, b, a] in 0…1")
    rgba = (*(float(c) for c in color), *((1.0,) if len(color) == 3 else ()))
    stiffness = b.get("stiffness_N_per_mm")
    damping = b.get("damping_N_s_per_mm")
    return Body(
        str(b["name"]).lower(), shape, full, pose,
        mass=_number(b.get("mass", 0.0), where, "mass"),
        friction=_number(b.get("friction", 0.8), where, "friction"),
        stiffness=None if stiffness is None else _number(stiffness, where, "stiffness_N_per_mm") * 1000.0,
        damping=None if damping is None else _number(damping, where, "damping_N_s_per_mm") * 1000.0,
        hole=hole, head=head, color=rgba,
        line=line,
    )


def _arm(a: dict[str, Any], where: str, length: units.Unit, angle: units.Unit) -> ArmSpec:
    for key in ("name", "robot"):
        if key not in a:
            raise CellError(f"{where}: [[arm]] needs {key!r}")
    name = str(a["name"]).lower()
    try:
        model = robot(str(a["robot"]))
        if "base" in a:  # the cell places the arm; otherwise the model's own base stays
            model = model.with_base(placement(a["base"], length, angle, where, "base"))
        if "tool" in a:
            model = model.with_tool(model.tool @ placement(a["tool"], length, angle, where, "tool"))
    except RobotModelError as exc:
        raise CellError(f"{where}: {exc}") from None
    for key in ("start", "park"):
        posture = str(a.get(key, "park"))
        if posture not in model.postures:
            raise CellError(
                f"{where}: {model.name} has no posture {posture!r} "
                f"(known: {', '.join(sorted(model.postures))})"
            )
    rng = a.get("hand_opening", [0, 4 * units.INCH / length.scale])
    if not isinstance(rng, list) or len(rng) != 2:
        raise CellError(f"{where}: hand_opening is [closed, open]")
    lo, hi = (_number(v, where, "hand_opening") * length.scale for v in rng)
    if not 0 <= lo < hi:
        raise CellError(f"{where}: hand_opening must be [closed, open] with 0 ≤ closed < open")
    speed = _number(a.get("finger_speed", 0.1 / length.scale), where, "finger_speed") * length.scale
    if speed <= 0:
        raise CellError(f"{where}: finger_speed must be positive")
    hand = str(a.get("hand", name[0] + "hand" if name.endswith("arm") else name + "_hand")).lower()
    return ArmSpec(
        name, hand, model, str(a.get("start", "park")), str(a.get("park", "park")), (lo, hi), speed
    )


def _surface(s: dict[str, Any], where: str, length: units.Unit) -> Surface:
    if "height" not in s or "stiffness_N_per_mm" not in s:
        raise CellError(f"{where}: [[surface]] needs height and stiffness_N_per_mm")
    k = _number(s["stiffness_N_per_mm"], where, "stiffness_N_per_mm") * 1000.0
    if k <= 0:
        raise CellError(f"{where}: stiffness_N_per_mm must be positive")
    region = s.get("region")
    reg: tuple[float, float, float, float] | None = None
    if region is not None:
        if not isinstance(region, list) or len(region) != 4:
            raise CellError(f"{where}: region is [xmin, xmax, ymin, ymax]")
        x0, x1, y0, y1 = (_number(v, where, "region") * length.scale for v in region)
        reg = (x0, x1, y0, y1)
    holes = []
    for h in s.get("holes", []):
        if not isinstance(h, list) or len(h) != 3:
            raise CellError(f"{where}: each hole is [x, y, radius]")
        hx, hy, hr = (_number(v, where, "hole") * length.scale for v in h)
        holes.append((hx, hy, hr))
    return Surface(
        str(s.get("name", "surface")),
        _number(s["height"], where, "height") * length.scale,
        k,
        reg,
        tuple(holes),
    )


def _placed_colour(b: dict[str, Any], where: str, length: units.Unit,
                   angle: units.Unit) -> tuple[FloatArray, tuple[float, float, float, float]]:
    """A body's ``at`` (station ← body) and its ``color`` (RGBA, alpha 1 when left out)."""
    try:
        pose = placement(b.get("at"), length, angle, where, "at")
    except RobotModelError as exc:
        raise CellError(str(exc)) from None
    color = b.get("color", [0.6, 0.6, 0.65, 1.0])
    if not isinstance(color, list) or len(color) not in (3, 4):
        raise CellError(f"{where}: color is [r, g, b] or [r, g, b, a] in 0…1")
    c = [float(v) for v in color]
    return pose, (c[0], c[1], c[2], c[3] if len(c) == 4 else 1.0)


def _mesh_body(b: dict[str, Any], where: str, length: units.Unit, angle: units.Unit, line: int,
               folder: Path) -> Body:
    if "file" not in b:
        raise CellError(f"{where}: a mesh body needs file = \"part.obj\" (relative to the cell file)")
    mesh = (folder / str(b["file"])).resolve()
    if mesh.suffix.lower() != ".obj" or not mesh.is_file():
        raise CellError(f"{where}: mesh file {b['file']!r} is not an .obj file next to the cell ({mesh})")
    scale = _number(b.get("scale", 1.0), where, "scale") * length.scale
    if scale <= 0:
        raise CellError(f"{where}: scale must be positive")
    pose, rgba = _placed_colour(b, where, length, angle)
    return Body(str(b["name"]).lower(), "mesh", (scale, scale, scale), pose,
                mass=_number(b.get("mass", 0.0), where, "mass"),
                friction=_number(b.get("friction", 0.8), where, "friction"),
                color=rgba, mesh=str(mesh), concave=bool(b.get("concave", False)), line=line)


def _gdp_body(b: dict[str, Any], where: str, length: units.Unit, angle: units.Unit, line: int,
              folder: Path) -> Body:
    """A body modelled in GDP.

    ``file`` (next to the cell), ``solid`` (its name there), and its ``mass`` (kg) or
    ``density`` (kg/m³; neither: static).
    """
    from robolang.diagnostics import RobolangError
    from robolang.world.mass import mass_properties

    for key in ("file", "solid"):
        if key not in b:
            raise CellError(f"{where}: a gdp body needs file = \"model.gdp\" and solid = \"Name\"")
    path = (folder / str(b["file"])).resolve()
    try:
        model = _gdp_models(path)
    except FileNotFoundError:
        raise CellError(f"{where}: the GDP file {b['file']!r} does not exist ({path})") from None
    except RobolangError as exc:
        d = exc.diagnostics[0]
        raise CellError(f"{where}: {d.span.file}:{d.span.line}:{d.span.column}: {d.message}") from None
    try:
        solid = model.solid(str(b["solid"]))
    except KeyError as exc:
        raise CellError(f"{where}: {exc.args[0]}") from None
    if "mass" in b and "density" in b:
        raise CellError(f"{where}: give the mass or the density, not both")
    mass = _number(b.get("mass", 0.0), where, "mass")
    props = None
    if "density" in b:
        props = mass_properties(solid, density=_number(b["density"], where, "density"))
    elif mass > 0:
        props = mass_properties(solid, mass=mass)
    pose, rgba = _placed_colour(b, where, length, angle)
    lo, hi = solid.bounds()
    size = tuple(float(v) for v in hi - lo)
    com = (0.0, 0.0, 0.0) if props is None else tuple(float(v) for v in props.centre)
    inertia = None if props is None else tuple(float(v) for v in props.inertia.diagonal())
    stiffness = b.get("stiffness_N_per_mm")
    damping = b.get("damping_N_s_per_mm")
    thread = None
    if "thread" in b:
        t = b["thread"]
        if not isinstance(t, dict) or not {"diameter", "top", "torque_N_m_per_deg"} <= set(t):
            raise CellError(f"{where}: thread = {{ at = [x, y], top = …, diameter = …, "
                            "torque_N_m_per_deg = … }")
        tx, ty = (_number(v, where, "thread.at") * length.scale for v in t.get("at", [0, 0]))
        thread = (tx, ty, _number(t["top"], where, "thread.top") * length.scale,
                  _number(t["diameter"], where, "thread.diameter") * length.scale / 2,
                  _number(t["torque_N_m_per_deg"], where, "thread.torque_N_m_per_deg"))
        if thread[3] <= 0 or thread[4] <= 0:
            raise CellError(f"{where}: the thread's diameter and torque rate must be positive")
    return Body(str(b["name"]).lower(), "gdp", (size[0], size[1], size[2]), pose,
                mass=0.0 if props is None else props.mass,
                friction=_number(b.get("friction", 0.8), where, "friction"),
                stiffness=None if stiffness is None else _number(stiffness, where, "stiffness") * 1e3,
                damping=None if damping is None else _number(damping, where, "damping") * 1e3,
                color=rgba, concave=props is None, line=line, solid=solid,
                com=(com[0], com[1], com[2]),
                inertia=None if inertia is None else (inertia[0], inertia[1], inertia[2]),
                model=f"{path.name}:{b['solid']}", thread=thread)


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
