"""A cell file's ``[[body]]`` tables: boxes, cylinders and bolts, blocks with a hole, meshes, GDP solids."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from robolang.tomlfile import MAX_COORDINATE, unknown_keys
from robolang.workcell.parts import MASS, MIN_MASS, SHAPES, Body, CellError
from robolang.workcell.table import NAME, CellTable, inside_folder

if TYPE_CHECKING:
    from robolang.gdp.mass import MassProperties
    from robolang.gdp.solids import Solid

_BODY = ("name", "shape", "at", "color", "mass", "friction", "stiffness_N_per_mm", "damping_N_s_per_mm")
BODY_KEYS: dict[str, tuple[str, ...]] = {
    "box": (*_BODY, "size"),
    "sphere": (*_BODY, "size"),
    "cylinder": (*_BODY, "size", "head"),
    "block_with_hole": (*_BODY, "size", "hole"),
    "mesh": (*_BODY, "file", "scale", "concave"),
    "gdp": (*_BODY, "file", "solid", "density", "thread"),
}

def read_body(t: CellTable, folder: Path) -> Body:
    """The body a ``[[body]]`` table describes (``folder``: the cell file's, for its files)."""
    for key in ("name", "shape"):
        if not t.has(key):
            raise CellError(f"{t.where()}: [[body]] needs {key!r}")
    name = t.text("name", pattern=NAME, shape="a program name (a letter, then letters, digits, _)").lower()
    t.place = t.place.table(t.place.line, f"body {name}")
    shape = t.text("shape")
    if shape not in SHAPES:
        raise CellError(f"{t.where('shape')}: shape must be one of {', '.join(SHAPES)}, not {shape!r}")
    unknown_keys(t.data, BODY_KEYS[shape], t.place, f"a {shape} body", error=CellError)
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


def _mass(t: CellTable) -> float:
    """A body's mass: 0 (static, the default) or from :data:`MIN_MASS` to 10 t."""
    mass = t.number("mass", 0.0)
    if 0 < mass < MIN_MASS:
        raise CellError(f"{t.where('mass')}: mass must be 0 (static) or at least {MIN_MASS * 1e6:g} mg, "
                        f"got {t.data['mass']!r}")
    return mass


def _soft(t: CellTable, key: str) -> float | None:
    """A body's contact stiffness or damping (N/m, N·s/m), None when the file leaves it out."""
    return t.number(key) if t.has(key) else None


def _colour(t: CellTable) -> tuple[float, float, float, float]:
    """A body's ``color`` (RGBA, alpha 1 when left out)."""
    c = t.numbers("color", (3, 4), "[r, g, b] or [r, g, b, a] in 0…1", [0.6, 0.6, 0.65, 1.0])
    return c[0], c[1], c[2], c[3] if len(c) == 4 else 1.0


def _mesh_body(t: CellTable, name: str, folder: Path) -> Body:
    if not t.has("file"):
        raise CellError(f"{t.where()}: a mesh body needs file = \"part.obj\" (relative to the cell file)")
    mesh = inside_folder(t, "file", folder, "mesh")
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


def _gdp_body(t: CellTable, name: str, folder: Path) -> Body:
    """A body modelled in GDP.

    ``file`` (next to the cell), ``solid`` (its name there), and its ``mass`` (kg) or
    ``density`` (kg/m³; neither: static).
    """
    for key in ("file", "solid"):
        if not t.has(key):
            raise CellError(f"{t.where()}: a gdp body needs file = \"model.gdp\" and solid = \"Name\"")
    path = inside_folder(t, "file", folder, "GDP")
    model = _gdp_file(t, path)
    solid_name = t.text("solid")
    try:
        solid = model.solid(solid_name)
    except KeyError as exc:
        raise CellError(f"{t.where('solid')}: {exc.args[0]}") from None
    props = _gdp_mass(t, solid, solid_name)
    lo, hi = solid.bounds()
    size = tuple(float(v) for v in hi - lo)
    com = (0.0, 0.0, 0.0) if props is None else tuple(float(v) for v in props.centre)
    inertia = None if props is None else tuple(float(v) for v in props.inertia.diagonal())
    thread = _thread(t) if t.has("thread") else None
    return Body(name, "gdp", (size[0], size[1], size[2]), t.placed("at"),
                mass=0.0 if props is None else props.mass,
                friction=t.number("friction", 0.8),
                stiffness=_soft(t, "stiffness_N_per_mm"), damping=_soft(t, "damping_N_s_per_mm"),
                color=_colour(t), concave=props is None, line=t.place.line, solid=solid,
                com=(com[0], com[1], com[2]),
                inertia=None if inertia is None else (inertia[0], inertia[1], inertia[2]),
                model=f"{path.name}:{solid_name}", thread=thread)


def _gdp_file(t: CellTable, path: Path) -> Any:
    """The model the body's GDP file builds; a file that cannot be read or built is a CellError."""
    from robolang.diagnostics import RobolangError

    shown = t.data["file"]
    try:
        return _gdp_models(path)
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


def _gdp_mass(t: CellTable, solid: Solid, solid_name: str) -> MassProperties | None:
    """The solid's mass properties from the body's ``mass`` or ``density`` (None: a static body)."""
    from robolang.gdp.mass import mass_properties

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
    if props is None:
        return None
    if not (math.isfinite(props.mass) and np.all(np.isfinite(props.centre))
            and np.all(np.isfinite(props.inertia))):
        raise CellError(f"{t.where('solid')}: <<{solid_name}>> has no finite mass properties")
    if not (MASS.admits(props.mass) and props.mass >= MIN_MASS):
        raise CellError(f"{t.where('density')}: <<{solid_name}>> would weigh {props.mass:.6g} kg: a moving "
                        f"body's mass is from {MIN_MASS * 1e6:g} mg to {MASS.high:g} kg")
    return props


def _thread(t: CellTable) -> tuple[float, float, float, float, float]:
    """A GDP body's threaded hole: (x, y, entrance height, radius, torque rate)."""
    th = t.sub("thread", ("at", "top", "diameter", "torque_N_m_per_deg"), ("top", "diameter",
               "torque_N_m_per_deg"), "{ at = [x, y], top = …, diameter = …, torque_N_m_per_deg = … }")
    tx, ty = th.numbers("at", 2, "[x, y] (the hole's axis in the body's frame)", [0, 0])
    return tx, ty, th.number("top"), th.number("diameter") / 2, th.number("torque_N_m_per_deg")


_GDP_CACHE: dict[tuple[Path, float], Any] = {}


def _gdp_models(path: Path) -> Any:
    """The model a GDP file builds (read once per process and modification time)."""
    from robolang.gdp.gdp import build_file

    key = (path, path.stat().st_mtime)
    if key not in _GDP_CACHE:
        _GDP_CACHE[key] = build_file(path)
    return _GDP_CACHE[key]
