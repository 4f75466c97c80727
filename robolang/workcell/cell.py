"""Workcell files (TOML): arms placed in the station frame, their tools and hands, scripted surfaces.

A cell names the arms a program can move (AL's ``barm``/``yarm`` with their hands
``bhand``/``yhand``) and places each robot model of the DH library in the station frame. The
kinematic backend also reads ``[[surface]]`` tables: horizontal planes with a stiffness that
produce the scripted force a force monitor can feel without a physics engine. Numbers are
written in the file's ``length_unit`` / ``angle_unit``; field names carry other units
(``stiffness_N_per_mm``). The PyBullet workcell extends this format with bodies.

This module reads the file's top level, its arms, surfaces and frames; the ``[[body]]`` tables
are read by :mod:`robolang.workcell.bodies`, each table's values checked by
:mod:`robolang.workcell.table`, into the records of :mod:`robolang.workcell.parts`.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from robolang import units
from robolang.kinematics.robot import RobotModelError, file_units, placement, robot
from robolang.reserved import predeclared
from robolang.resources import cells_dir
from robolang.spatial.types import FloatArray
from robolang.tomlfile import Place, header_line, read_toml, table_lines, unknown_keys
from robolang.workcell.bodies import read_body
from robolang.workcell.parts import (
    SENSOR_FORCE_RATING,
    SENSOR_TORQUE_RATING,
    ArmSpec as ArmSpec,
    Body as Body,
    CellError as CellError,
    Surface as Surface,
)
from robolang.workcell.table import NAME, NUMBERS as NUMBERS, CellTable, inside_folder, table_places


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
    table_contact: tuple[float, float] = (2.0e5, 100.0)  # its contact stiffness N/m, damping N·s/m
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


#: The keys of each table (a key the table does not have is an error, not ignored).
CELL_KEYS = ("name", "title", "length_unit", "angle_unit", "table_height", "table_stiffness_N_per_mm",
             "table_damping_N_s_per_mm", "arm", "surface", "body", "frames")
ARM_KEYS = ("name", "hand", "robot", "base", "tool", "start", "park", "hand_opening", "finger_speed",
            "sensor_force_N", "sensor_torque_N_m")
SURFACE_KEYS = ("name", "height", "stiffness_N_per_mm", "region", "holes")

def load_cell_file(path: Path) -> Cell:
    """Read and validate a cell file; every error names the file, the line and the value."""
    text, data = read_toml(path, "cell file", CellError)
    return cell_from_data(path, text, data)


def cell_from_data(path: Path, text: str, data: dict[str, Any]) -> Cell:
    """The cell a cell file's ``data`` describes, maybe edited first (a sweep's variation).

    ``text`` is the file's text: messages name ``path`` and the lines where the keys are written.
    """
    place = Place(str(path), tuple(text.splitlines()))
    return _cell(data, path, place, table_lines(text, "arm"), table_lines(text, "surface"),
                 table_lines(text, "body"))


def _cell(data: dict[str, Any], path: Path, place: Place, arm_lines: list[int], surface_lines: list[int],
          body_lines: list[int]) -> Cell:
    file = str(path)
    if not data.get("arm"):
        raise CellError(f"{file}: a cell needs at least one [[arm]] table")
    unknown_keys(data, CELL_KEYS, place, "a cell file", error=CellError)
    length, angle = file_units(data, place, CellError)
    top = CellTable("cell", data, place, length, angle)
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
    contact = (top.number("table_stiffness_N_per_mm", 200.0), top.number("table_damping_N_s_per_mm", 0.1))
    if table is not None:
        names["table"] = "the table (table_height)"
    arms: dict[str, ArmSpec] = {}
    arm_places = table_places(data, "arm", place, arm_lines, "")
    for a, where in zip(data["arm"], arm_places, strict=True):
        arm = _arm(CellTable("arm", a, where, length, angle), path.parent)
        claim(arm.name, "the arm", where, "name")
        claim(arm.hand, "the hand", where, "hand" if "hand" in a else "name")
        arms[arm.name] = arm
    surfaces: list[Surface] = []
    for s, where in zip(data.get("surface", []), table_places(data, "surface", place, surface_lines, ""),
                        strict=True):
        surface = _surface(CellTable("surface", s, where, length, angle))
        if any(o.name == surface.name for o in surfaces):
            raise CellError(f"{where.at('name')}: a second surface called {surface.name!r}")
        surfaces.append(surface)
    bodies: list[Body] = []
    for b, where in zip(data.get("body", []), table_places(data, "body", place, body_lines, ""), strict=True):
        body = read_body(CellTable("body", b, where, length, angle), path.parent)
        claim(body.name, "the body", where, "name")
        bodies.append(body)
    frames: dict[str, FloatArray] = {}
    raw_frames = data.get("frames", {})
    if not isinstance(raw_frames, dict):
        raise CellError(f"{place.at('frames')}: [frames] is a table of name = {{ xyz = …, rotations = … }}")
    frame_place = place.table(header_line(place, "frames")) if header_line(place, "frames") else place
    reserved = predeclared()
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


def _arm(t: CellTable, folder: Path) -> ArmSpec:
    for key in ("name", "robot"):
        if not t.has(key):
            raise CellError(f"{t.where()}: [[arm]] needs {key!r}")
    unknown_keys(t.data, ARM_KEYS, t.place, "an [[arm]]", error=CellError)
    name = t.text("name", pattern=NAME, shape="a program name (a letter, then letters, digits, _)").lower()
    t.place = t.place.table(t.place.line, f"arm {name}")
    model_name = t.text("robot")
    if model_name.lower().endswith(".toml"):  # a model file: next to the cell, like its meshes
        model_name = str(inside_folder(t, "robot", folder, "robot model"))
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
    rating = (t.number("sensor_force_N", SENSOR_FORCE_RATING),
              t.number("sensor_torque_N_m", SENSOR_TORQUE_RATING))
    return ArmSpec(name, hand, model, t.text("start", "park"), t.text("park", "park"), (lo, hi), speed,
                   rating)


def _surface(t: CellTable) -> Surface:
    if not t.has("height") or not t.has("stiffness_N_per_mm"):
        raise CellError(f"{t.where()}: [[surface]] needs height and stiffness_N_per_mm")
    unknown_keys(t.data, SURFACE_KEYS, t.place, "a [[surface]]", error=CellError)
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


def station_point(t: FloatArray) -> tuple[float, float, float]:
    """The origin of a 4x4 frame as a tuple."""
    return float(t[0, 3]), float(t[1, 3]), float(t[2, 3])
