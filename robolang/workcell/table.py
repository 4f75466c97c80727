"""One table of a cell file being read: its values checked against their ranges, in SI.

:class:`CellTable` holds a table's data, its place in the file and the file's units; every
number goes through :data:`NUMBERS` (its range and unit, by table and key), so a value out of
range is a :class:`~robolang.workcell.parts.CellError` naming the file, the line and the value.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from robolang import units
from robolang.kinematics.robot import placement
from robolang.spatial.types import FloatArray
from robolang.tomlfile import COORDINATE, SIZE, Place, Range, checked, number_list, text_value, unknown_keys
from robolang.workcell.parts import (
    COLOUR,
    DAMPING,
    DENSITY,
    FINGER_SPEED,
    FRICTION,
    MASS,
    MESH_SCALE,
    OPENING,
    RATING,
    STIFFNESS,
    TORQUE_RATE,
    CellError,
)

#: Every number a cell file can hold, by table and key: its range and its unit ("length": the
#: file's length_unit, "length/s" per second of it; "N/mm", "N·s/mm" are converted to N/m, N·s/m).
NUMBERS: dict[str, tuple[Range, str]] = {
    "cell.table_height": (COORDINATE, "length"),
    "cell.table_stiffness_N_per_mm": (STIFFNESS, "N/mm"),
    "cell.table_damping_N_s_per_mm": (DAMPING, "N·s/mm"),
    "arm.hand_opening": (OPENING, "length"),
    "arm.finger_speed": (FINGER_SPEED, "length/s"),
    "arm.sensor_force_N": (RATING, ""),
    "arm.sensor_torque_N_m": (RATING, ""),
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

#: A name of the cell (arm, hand, body, frame): a program name.
NAME = r"[A-Za-z][A-Za-z0-9_]*"


class CellTable:
    """One table of the cell file being read: its values, its place, the file's units."""

    def __init__(self, kind: str, data: object, place: Place, length: units.Unit, angle: units.Unit,
                 prefix: str = "") -> None:
        if not isinstance(data, dict):
            raise CellError(f"{place.at()}: {prefix.rstrip('.') or kind} must be a table, got {data!r}")
        self.kind, self.data, self.place, self.length, self.angle = kind, data, place, length, angle
        self.prefix = prefix

    def where(self, key: str | None = None) -> str:
        """``file:line: label`` of ``key`` in this table (of the table when None)."""
        return self.place.at(key)

    def has(self, key: str) -> bool:
        """True when the table writes ``key``."""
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
        return checked(raw, self.where(key), what or f"{self.prefix}{key}", rng, scale, shown,
                       error=CellError)

    def numbers(self, key: str, count: int | tuple[int, ...], shape: str, default: object = None,
                spec: str | None = None) -> list[float]:
        """A list of ``count`` numbers (``shape`` says how it is written), each checked."""
        message = f"{self.where(key)}: {self.prefix}{key} is {shape}"
        raw = number_list(self.data.get(key, default), count, message, error=CellError)
        return [self.number(key, spec=spec, value=v) for v in raw]

    def text(self, key: str, default: str | None = None, pattern: str | None = None,
             shape: str = "") -> str:
        """A string of the table (matching ``pattern``, which ``shape`` describes, when given)."""
        raw = self.data.get(key, default)
        if raw is None:
            raise CellError(f"{self.where()}: {self.prefix}{key} is missing")
        return text_value(raw, self.where(key), f"{self.prefix}{key}", pattern, shape, error=CellError)

    def flag(self, key: str, default: bool) -> bool:
        """A true/false value of the table."""
        raw = self.data.get(key, default)
        if not isinstance(raw, bool):
            raise CellError(f"{self.where(key)}: {self.prefix}{key} must be true or false, got {raw!r}")
        return raw

    def placed(self, key: str) -> FloatArray:
        """The placement ``key`` writes (xyz and rotations; the identity when left out)."""
        return placement(self.data.get(key), self.length, self.angle, self.where(key), key, CellError)

    def sub(self, key: str, keys: tuple[str, ...], required: tuple[str, ...], shape: str) -> CellTable:
        """An inline table of this one (``hole = { … }``): its keys checked, its messages at its line."""
        raw = self.data[key]
        line = self.place.key_line(key)
        place = self.place.table(line, self.place.label, by_key=False)
        if not isinstance(raw, dict) or not set(required) <= set(raw):
            raise CellError(f"{place.at()}: {key} = {shape}, got {raw!r}")
        unknown_keys(raw, keys, place, key, error=CellError)
        return CellTable(f"{self.kind}.{key}", raw, place, self.length, self.angle, f"{key}.")


def table_places(data: dict[str, Any], key: str, place: Place, lines: list[int], label: str) -> list[Place]:
    """The places of the ``[[key]]`` tables (``data[key]`` must be a list of tables)."""
    raw = data.get(key, [])
    if not isinstance(raw, list) or not all(isinstance(t, dict) for t in raw):
        raise CellError(f"{place.at(key)}: {key} must be [[{key}]] tables, got {raw!r}")
    return [place.table(lines[i] if i < len(lines) else 0, label) for i in range(len(raw))]


def inside_folder(t: CellTable, key: str, folder: Path, kind: str) -> Path:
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
