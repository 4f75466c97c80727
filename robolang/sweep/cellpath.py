"""Cell paths (``bloque.at.x``, ``tornillo.mass``, ``barm.base.z``): what they name, and values written there.

A value is written into the cell file's data before the cell is built.

Coordinates are offsets from the cell's own value (0 is the cell as written): the ``x``, ``y``,
``z`` (length) and ``rx``, ``ry``, ``rz`` (angle: a turn about the placed frame's own axis, after
its rotations) of a body's ``at``, an arm's ``base`` and ``tool``, a frame of ``[frames]``
(``frames.NAME.x``), a hole's ``at`` (``bloque.hole.at.x``), ``table_height`` and a surface's
``height`` (``surface.table.height``). Every other number is the value itself: a body's
``mass``, ``friction``, ``density``, ``stiffness_N_per_mm``, ``damping_N_s_per_mm``, a component
of its ``size`` (``size.x``, ``size.y``, ``size.z`` or ``size.0`` …), its hole's or head's
``diameter``, ``depth``, ``length``; an arm's ``finger_speed``, ``sensor_force_N``,
``sensor_torque_N_m``; a surface's ``stiffness_N_per_mm``.
"""

from __future__ import annotations

import copy
import difflib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from robolang import units
from robolang.app.errors import BadInput
from robolang.resources import cells_dir
from robolang.tomlfile import read_toml, table_lines
from robolang.workcell.cell import Cell, CellError, cell_from_data
from robolang.workcell.table import NUMBERS

AXES = ("x", "y", "z")
TURNS = ("rx", "ry", "rz")
_INDEX = {"x": 0, "y": 1, "z": 2, "0": 0, "1": 1, "2": 2}
#: The dimension of each unit of the cell's NUMBERS table.
_UNIT_DIMS: dict[str, units.Dim] = {
    "length": units.LENGTH,
    "kg": units.MASS,
    "": units.DIMENSIONLESS,
    "N/mm": units.STIFFNESS,
    "N·s/mm": units.FORCE * units.TIME / units.LENGTH,
    "kg/m³": units.MASS / units.LENGTH**3,
    "length/s": units.VELOCITY,
}
_BODY_VALUES = ("mass", "friction", "density", "stiffness_N_per_mm", "damping_N_s_per_mm")
_BODY_PARTS = {"hole": ("diameter", "depth"), "head": ("diameter", "length")}
_ARM_VALUES: dict[str, units.Dim] = {
    "finger_speed": units.VELOCITY,
    "sensor_force_N": units.FORCE,
    "sensor_torque_N_m": units.TORQUE,
}
#: Defaults the cell loader uses when a key is left out (the nominal value of a sweep).
_DEFAULTS = {"friction": 0.8, "mass": 0.0}


class CellPathError(BadInput):
    """A cell path that names nothing in the cell: one line, exit 2."""


@dataclass(frozen=True)
class CellFile:
    """The cell a sweep varies: its name as given and its file."""

    name: str
    path: str

    @staticmethod
    def of(name: str) -> CellFile:
        """A shipped cell by name, or a cell file (``.toml``); an unknown name is a BadInput."""
        if name.lower().endswith(".toml"):
            return CellFile(name, str(Path(name).resolve()))
        shipped = cells_dir() / f"{name.lower()}.toml"
        if not shipped.is_file():
            known = ", ".join(sorted(p.stem for p in cells_dir().glob("*.toml")))
            raise BadInput(f"unknown cell {name!r} (known: {known}; or give a .toml file)")
        return CellFile(name, str(shipped))


_READ: dict[tuple[str, float], tuple[str, dict[str, Any]]] = {}


def read_cell(path: str) -> tuple[str, dict[str, Any]]:
    """The text and data of a cell file (read once per process and modification time)."""
    try:
        stamp = Path(path).stat().st_mtime
    except OSError:
        stamp = 0.0
    key = (path, stamp)
    if key not in _READ:
        _READ[key] = read_toml(Path(path), "cell file", CellError)
    return _READ[key]


@dataclass(frozen=True)
class Target:
    """Where a cell path writes: its table, the keys inside it, and how.

    ``table`` is ``body``/``arm``/``surface`` and its index, ``frames`` and the frame's key, or ``top``.

    ``kind`` is ``offset`` (added to the coordinate; ``turn`` for an angle) or ``value``
    (replaces it). ``scale``: SI per unit of the file; ``nominal``: the SI value as the cell
    writes it (0 for an offset).
    """

    path: str
    table: tuple[str, int | str]
    keys: tuple[str | int, ...]
    kind: str
    dim: units.Dim
    scale: float
    nominal: float


def resolve(path: str, cell: CellFile, where: str | None = None) -> Target:
    """The target of ``path`` in ``cell``; a path that names nothing is a CellPathError saying why.

    ``where`` begins the message (default ``--vary PATH``; a sweep file's ``file:line: vary PATH``).
    """
    try:
        return _resolve(path, cell)
    except CellPathError as exc:
        if where is None:
            raise
        raise CellPathError(str(exc).replace(f"--vary {path}", where, 1)) from None


def _resolve(path: str, cell: CellFile) -> Target:
    text, data = read_cell(cell.path)
    length, angle = _file_units(data)
    parts = path.split(".")
    owner = parts[0].lower()
    where = f"--vary {path}"
    if owner == "table_height" and len(parts) == 1:
        if "table_height" not in data:
            raise CellPathError(f"{where}: the cell {cell.name!r} ({cell.path}) has no table_height")
        return Target(path, ("top", 0), ("table_height",), "offset", units.LENGTH, length, 0.0)
    if owner == "frames":
        return _frame(path, parts, data, cell, length, angle)
    if owner == "surface":
        return _surface(path, parts, data, cell, length)
    for kind in ("body", "arm"):
        for i, table in enumerate(data.get(kind, [])):
            if isinstance(table, dict) and str(table.get("name", "")).lower() == owner:
                line = _line(text, kind, i)
                label = f"{kind} {owner!r} ({cell.path}:{line})"
                if kind == "body":
                    return _body(path, parts[1:], table, i, label, length, angle)
                return _arm(path, parts[1:], table, i, label, length, angle)
    raise CellPathError(
        f"{where}: the cell {cell.name!r} ({cell.path}) has no body, arm, frame or surface "
        f"{parts[0]!r}{_suggest(parts[0], _owners(data))}"
    )


def _file_units(data: Mapping[str, Any]) -> tuple[float, float]:
    """SI per unit of the file's length and angle (the loader has already checked them)."""
    try:
        length = units.unit(str(data.get("length_unit", "m"))).scale
        angle = units.unit(str(data.get("angle_unit", "rad"))).scale
    except ValueError:
        return 1.0, 1.0
    return length, angle


def _line(text: str, kind: str, index: int) -> int:
    lines = table_lines(text, kind)
    return lines[index] if index < len(lines) else 0


def _owners(data: Mapping[str, Any]) -> list[str]:
    names = [
        str(t.get("name", "")) for kind in ("body", "arm") for t in data.get(kind, []) if isinstance(t, dict)
    ]
    frames = data.get("frames", {})
    names += [f"frames.{f}" for f in (frames if isinstance(frames, dict) else {})]
    names += [f"surface.{s.get('name', 'surface')}" for s in data.get("surface", []) if isinstance(s, dict)]
    return names + (["table_height"] if "table_height" in data else [])


def _suggest(word: str, known: Sequence[str]) -> str:
    close = difflib.get_close_matches(word, known, n=1, cutoff=0.6)
    hint = f"did you mean {close[0]!r}? " if close else ""
    return f" ({hint}it has: {', '.join(known) or 'nothing to vary'})"


def _placed(
    path: str, rest: list[str], table: tuple[str, int | str], key: str, length: float, angle: float
) -> Target | None:
    """``KEY.x`` … ``KEY.rz`` of a placement: an offset."""
    if len(rest) != 1:
        return None
    if rest[0] in AXES:
        return Target(path, table, (key, AXES.index(rest[0])), "offset", units.LENGTH, length, 0.0)
    if rest[0] in TURNS:
        return Target(path, table, (key, rest[0]), "turn", units.ANGLE, angle, 0.0)
    return None


def _number(table: Mapping[str, Any], keys: Sequence[str | int], default: float) -> float:
    node: Any = table
    for k in keys:
        if isinstance(k, int):
            node = node[k] if isinstance(node, list) and k < len(node) else None
        else:
            node = node.get(k) if isinstance(node, dict) else None
    return float(node) if isinstance(node, int | float) and not isinstance(node, bool) else default


def _value(
    path: str,
    table: tuple[str, int | str],
    data: Mapping[str, Any],
    keys: tuple[str | int, ...],
    spec: str,
    length: float,
) -> Target:
    _, unit = NUMBERS[spec]
    scale = 1000.0 if unit in ("N/mm", "N·s/mm") else length if unit in ("length", "length/s") else 1.0
    default = _DEFAULTS.get(str(keys[-1]), 0.0)
    return Target(path, table, keys, "value", _UNIT_DIMS[unit], scale, _number(data, keys, default) * scale)


def _body(
    path: str, rest: list[str], data: dict[str, Any], index: int, label: str, length: float, angle: float
) -> Target:
    table: tuple[str, int | str] = ("body", index)
    found: Target | None = None
    if rest and rest[0] == "at":
        found = _placed(path, rest[1:], table, "at", length, angle)
    elif (
        len(rest) == 2
        and rest[0] == "size"
        and rest[1] in _INDEX
        and isinstance(data.get("size"), list)
        and _INDEX[rest[1]] < len(data["size"])
    ):
        found = _value(path, table, data, ("size", _INDEX[rest[1]]), "body.size", length)
    elif len(rest) == 1 and rest[0] in _BODY_VALUES:
        found = _value(path, table, data, (rest[0],), f"body.{rest[0]}", length)
    elif len(rest) >= 2 and rest[0] in _BODY_PARTS and isinstance(data.get(rest[0]), dict):
        if rest[1] == "at" and len(rest) == 3 and rest[2] in ("x", "y"):
            found = Target(
                path, table, (rest[0], "at", AXES.index(rest[2])), "offset", units.LENGTH, length, 0.0
            )
        elif len(rest) == 2 and rest[1] in _BODY_PARTS[rest[0]]:
            found = _value(path, table, data, (rest[0], rest[1]), f"body.{rest[0]}.{rest[1]}", length)
    if found is None:
        name = str(data.get("name", ""))
        known = [f"at.{a}" for a in AXES + TURNS] + list(_BODY_VALUES)
        known += [f"size.{a}" for a in AXES[: len(data.get("size", []) or [])]]
        for part, keys in _BODY_PARTS.items():
            if isinstance(data.get(part), dict):
                known += [f"{part}.{k}" for k in keys] + (
                    [f"{part}.at.x", f"{part}.at.y"] if part == "hole" else []
                )
        raise CellPathError(
            f"--vary {path}: {label} has no {'.'.join(rest) or 'number'!r} to vary"
            f"{_suggest('.'.join(rest), [f'{name}.{k}' for k in known])}"
        )
    return found


def _arm(
    path: str, rest: list[str], data: dict[str, Any], index: int, label: str, length: float, angle: float
) -> Target:
    table: tuple[str, int | str] = ("arm", index)
    found: Target | None = None
    if rest and rest[0] in ("base", "tool"):
        if rest[0] == "base" and "base" not in data:
            raise CellPathError(
                f"--vary {path}: {label} has no base in the cell (the robot model's own "
                "base is used): write base = { xyz = [...] } to vary it"
            )
        found = _placed(path, rest[1:], table, rest[0], length, angle)
    elif len(rest) == 1 and rest[0] in _ARM_VALUES:
        key = rest[0]
        if key == "finger_speed":
            found = _value(path, table, data, (key,), "arm.finger_speed", length)
        else:
            from robolang.workcell.parts import SENSOR_FORCE_RATING, SENSOR_TORQUE_RATING

            default = SENSOR_FORCE_RATING if key == "sensor_force_N" else SENSOR_TORQUE_RATING
            found = Target(
                path, table, (key,), "value", _ARM_VALUES[key], 1.0, _number(data, (key,), default)
            )
    if found is None:
        name = str(data.get("name", ""))
        known = [f"{p}.{a}" for p in ("base", "tool") for a in AXES + TURNS] + list(_ARM_VALUES)
        raise CellPathError(
            f"--vary {path}: {label} has no {'.'.join(rest) or 'number'!r} to vary"
            f"{_suggest('.'.join(rest), [f'{name}.{k}' for k in known])}"
        )
    return found


def _frame(
    path: str, parts: list[str], data: dict[str, Any], cell: CellFile, length: float, angle: float
) -> Target:
    frames = data.get("frames", {})
    names = {str(k).lower(): str(k) for k in (frames if isinstance(frames, dict) else {})}
    if len(parts) < 2 or parts[1].lower() not in names:
        which = parts[1] if len(parts) > 1 else ""
        raise CellPathError(
            f"--vary {path}: the cell {cell.name!r} ({cell.path}) has no frame {which!r}"
            f"{_suggest(which, sorted(names.values()))}"
        )
    key = names[parts[1].lower()]
    found = _placed(path, parts[2:], ("frames", key), "", length, angle)
    if found is None:
        raise CellPathError(f"--vary {path}: a frame varies by frames.{key}.x, .y, .z, .rx, .ry or .rz")
    return found


def _surface(path: str, parts: list[str], data: dict[str, Any], cell: CellFile, length: float) -> Target:
    surfaces = [s for s in data.get("surface", []) if isinstance(s, dict)]
    names = [str(s.get("name", "surface")) for s in surfaces]
    which = parts[1] if len(parts) > 1 else ""
    if which.lower() not in [n.lower() for n in names]:
        raise CellPathError(
            f"--vary {path}: the cell {cell.name!r} ({cell.path}) has no surface {which!r}"
            f"{_suggest(which, names)}"
        )
    index = [n.lower() for n in names].index(which.lower())
    key = parts[2] if len(parts) == 3 else ""
    if key == "height":
        return Target(path, ("surface", index), ("height",), "offset", units.LENGTH, length, 0.0)
    if key == "stiffness_N_per_mm":
        return _value(path, ("surface", index), surfaces[index], (key,), "surface.stiffness_N_per_mm", length)
    raise CellPathError(
        f"--vary {path}: a surface varies by surface.{which}.height or surface.{which}.stiffness_N_per_mm"
    )


def _table(data: dict[str, Any], where: tuple[str, int | str]) -> dict[str, Any]:
    kind, key = where
    if kind == "top":
        return data
    if kind == "frames":
        frames: dict[str, Any] = data["frames"]
        return frames
    table: dict[str, Any] = data[kind][key]
    return table


def apply(data: dict[str, Any], values: Sequence[tuple[Target, float]]) -> dict[str, Any]:
    """A copy of a cell file's ``data`` with each target's SI value written (offsets added)."""
    out = copy.deepcopy(data)
    for target, si in values:
        table = _table(out, target.table)
        if target.kind == "value":
            _write(table, target.keys, si / target.scale)
        elif target.table[0] == "frames" or target.keys[0] in ("at", "base", "tool"):
            _offset_placement(table, target, si)
        else:  # a plain coordinate (table_height, a surface's height, a hole's at)
            _write(table, target.keys, _number(table, target.keys, 0.0) + si / target.scale)
    return out


def _write(table: dict[str, Any], keys: Sequence[str | int], value: float) -> None:
    node: Any = table
    for k in keys[:-1]:
        node = node[k]
    node[keys[-1]] = value


def _offset_placement(table: dict[str, Any], target: Target, si: float) -> None:
    """Move (or turn) a placement ``{ xyz = […], rotations = […] }`` by the offset."""
    if target.table[0] == "frames":
        key = str(target.table[1])
        frames = table
        spec = frames.get(key)
        if not isinstance(spec, dict):
            spec = frames[key] = {}
        axis = target.keys[1]
    else:
        name = str(target.keys[0])
        spec = table.get(name)
        if not isinstance(spec, dict):
            spec = table[name] = {}
        axis = target.keys[1]
    if target.kind == "turn":
        steps = list(spec.get("rotations", []))
        steps.append([str(axis)[1], si / target.scale])
        spec["rotations"] = steps
        return
    xyz = list(spec.get("xyz", [0, 0, 0]))
    assert isinstance(axis, int)
    if len(xyz) == 3 and isinstance(xyz[axis], int | float):
        xyz[axis] = float(xyz[axis]) + si / target.scale
    spec["xyz"] = xyz


def build(cell: CellFile, values: Sequence[tuple[Target, float]]) -> Cell:
    """The cell with the values written; an impossible one is a CellError with the file's line."""
    text, data = read_cell(cell.path)
    return cell_from_data(Path(cell.path), text, apply(data, values))
