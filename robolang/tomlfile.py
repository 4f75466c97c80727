"""Reading the project's TOML files (robot models, workcells): lines, places and checked values.

A leaf (it imports nothing from robolang): :func:`read_toml` reads a file with its lines
(unreadable files, invalid UTF-8 and invalid TOML located), :class:`Place` finds the line a key
or a table is written on, and :func:`checked`, :func:`text_value`, :func:`number_list` and
:func:`unknown_keys` check values with the messages both loaders use. Each loader passes its
own exception type (``RobotModelError``, ``CellError``), so its callers and tests see only it.
"""

from __future__ import annotations

import difflib
import math
import re
import tomllib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class Range:
    """The values a number of a model or cell file may take, in SI (after the file's unit).

    ``low`` … ``high``, ``low`` itself excluded when ``open_low`` (a positive quantity); NaN and
    ±inf never pass. ``text`` is how messages say it ("a size from 0.1 mm to 1 km").
    """

    low: float
    high: float
    text: str
    open_low: bool = False

    def admits(self, value: float) -> bool:
        """True when ``value`` (SI) is finite and within the range."""
        if not math.isfinite(value):
            return False
        return (value > self.low if self.open_low else value >= self.low) and value <= self.high


#: Lengths and angles of model and cell files (SI). Positions of a workcell lie within 1 km of
#: the station origin, sizes from 0.1 mm to 1 km, angles within ten turns either way.
MAX_COORDINATE = 1000.0
MIN_SIZE = 1e-4
MAX_ANGLE = 20 * math.pi
COORDINATE = Range(-MAX_COORDINATE, MAX_COORDINATE, "a finite coordinate within ±1000 m")
SIZE = Range(MIN_SIZE, MAX_COORDINATE, "a size from 0.1 mm to 1000 m")
ANGLE = Range(-MAX_ANGLE, MAX_ANGLE, "a finite angle within ±3600°")

_HEADER = re.compile(r"^[ \t]*\[\[?[ \t]*[A-Za-z0-9_.\"' -]+?[ \t]*\]\]?[ \t]*(#.*)?$")


@dataclass(frozen=True)
class Place:
    """A table of a TOML file, for messages: ``file:line: label: …`` with the key's own line.

    ``line`` is the table's header line (0: the file's top level); :meth:`at` finds the line
    where a key of the table is written, so a message points at the offending value.
    """

    file: str
    lines: tuple[str, ...] = ()
    line: int = 0
    label: str = ""
    by_key: bool = True  # False: every message names the table's line (a robot's [[joint]])

    def key_line(self, key: str | None) -> int:
        """The line of ``key = …`` inside this table (the table's own line when not found)."""
        if key and self.by_key:
            first = re.escape(key.split(".")[0])
            pattern = re.compile(rf"^[ \t]*(?:{first}|\"{first}\"|'{first}')[ \t]*[=.]")
            for n in range(self.line + 1, len(self.lines) + 1):
                text = self.lines[n - 1]
                if _HEADER.match(text):  # the next table: the key is not written here
                    break
                if pattern.match(text):
                    return n
            if self.line == 0:  # a key of the top level may be a table of its own: [key], [[key]]
                table = re.compile(rf"^[ \t]*\[\[?[ \t]*{first}[ \t]*[\].]")
                return next((n for n, text in enumerate(self.lines, 1) if table.match(text)), 0)
        return self.line

    def at(self, key: str | None = None) -> str:
        """``file:line[: label]`` for a key of the table (or the table itself)."""
        n = self.key_line(key)
        head = f"{self.file}:{n}" if n else self.file
        return f"{head}: {self.label}" if self.label else head

    def table(self, line: int, label: str = "", by_key: bool = True) -> Place:
        """Another table of the same file."""
        return Place(self.file, self.lines, line, label, by_key)

    def __str__(self) -> str:
        return self.at()


def table_lines(text: str, header: str) -> list[int]:
    """The lines of the ``[[header]]`` tables of a TOML text, in order."""
    pattern = re.compile(rf"^[ \t]*\[\[[ \t]*{re.escape(header)}[ \t]*\]\]", re.MULTILINE)
    return [text.count("\n", 0, m.start()) + 1 for m in pattern.finditer(text)]


def header_line(place: Place, name: str) -> int:
    """The line of the ``[name]`` table header (0 when the file has none)."""
    pattern = re.compile(rf"^[ \t]*\[[ \t]*{re.escape(name)}[ \t]*\][ \t]*(#.*)?$")
    return next((n for n, text in enumerate(place.lines, 1) if pattern.match(text)), 0)


def checked(value: object, where: str, what: str, rng: Range, scale: float = 1.0, unit: str = "", *,
            error: type[ValueError]) -> float:
    """``value`` × ``scale`` (SI) when it is a number within ``rng``; else ``error``.

    The message names the value as written, in the file's unit: ``f.toml:7: head.diameter
    must be a size from 0.1 mm to 1000 m, got -1 in``.
    """
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise error(f"{where}: {what} must be a number, got {value!r}")
    try:
        si = float(value) * scale
    except OverflowError:  # an integer too large for a float
        si = math.inf
    if not rng.admits(si):
        shown = repr(value)
        if len(shown) > 24:  # a 400-digit integer
            shown = f"{shown[:8]}…({len(shown)} digits)"
        raise error(f"{where}: {what} must be {rng.text}, got {shown}{' ' + unit if unit else ''}")
    return si


def number_list(value: object, counts: int | tuple[int, ...], message: str, *,
                error: type[ValueError]) -> list[Any]:
    """``value`` when it is a list of one of ``counts`` items; else ``error(f"{message}, got …")``.

    The items are checked by the caller (:func:`checked`), each with its own range.
    """
    allowed = (counts,) if isinstance(counts, int) else counts
    if not isinstance(value, list) or len(value) not in allowed:
        raise error(f"{message}, got {value!r}")
    return value


def text_value(value: object, where: str, what: str, pattern: str | None = None, shape: str = "", *,
               error: type[ValueError]) -> str:
    """A string value of a file (optionally matching ``pattern``, described by ``shape``)."""
    if not isinstance(value, str):
        raise error(f"{where}: {what} must be a string, got {value!r}")
    if pattern is not None and not re.fullmatch(pattern, value):
        raise error(f"{where}: {what} {value!r} is not {shape}")
    return value


def unknown_keys(table: Mapping[str, Any], known: Iterable[str], place: Place, what: str, *,
                 error: type[ValueError]) -> None:
    """Refuse a key the table does not have (a typo would otherwise be ignored)."""
    allowed = list(known)
    for key in table:
        if key not in allowed:
            close = difflib.get_close_matches(str(key), allowed, n=1, cutoff=0.6)
            hint = f" (did you mean {close[0]!r}?)" if close else f" (known: {', '.join(allowed)})"
            raise error(f"{place.at(str(key))}: {what} has no key {key!r}{hint}")


def read_toml(path: Path, what: str, error: type[ValueError]) -> tuple[str, dict[str, Any]]:
    """The text and data of a TOML file; any failure is ``error`` (``what`` names the file's kind).

    Unreadable files, invalid UTF-8 (its line) and invalid TOML (its line) are refused.
    """
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise error(f"{path}: no such {what}") from None
    except IsADirectoryError:
        raise error(f"{path}: cannot read the {what}: it is a folder") from None
    except OSError as exc:
        raise error(f"{path}: cannot read the {what}: {exc.strerror or exc}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        bad = raw.count(b"\n", 0, exc.start) + 1
        reason = f"{exc.reason} at byte {exc.start}"
        raise error(f"{path}:{bad}: the {what} is not UTF-8 text ({reason})") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        line = getattr(exc, "lineno", None)
        where = f"{path}:{line}" if line else str(path)
        raise error(f"{where}: invalid TOML: {getattr(exc, 'msg', exc)}") from None
    return text, data
