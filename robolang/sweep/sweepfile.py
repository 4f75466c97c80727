"""Sweep files (TOML): a repeatable study, the same content as the command line.

```toml
program = "../al/tornillo.al"      # or programs = "students/*.al"; relative to this file
cell = "tornillo"                  # a shipped cell or a .toml file (relative to this file)
backend = "bullet"                 # or "kinematic"
measure = ["objects.tornillo.position_mm.z"]
samples = 100                      # with distributions; seed = 0
max_sim_time = 120                 # s per run

[vary]                             # NAME = "SPEC" (a dotted NAME is a cell path)
bloque.at.x = "-3mm:3mm:1mm"
bloque.at.y = "-3mm:3mm:1mm"

[set]                              # program constants fixed for every run
empuje = "10oz"

[require]                          # an ok run outside these is "unmet"
"objects.tornillo.position_mm.z" = "62mm:65mm"
```

Every mistake names the file and the line (as the cell files' messages do).
"""

from __future__ import annotations

import glob
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from robolang.app.errors import BadInput
from robolang.sweep.plan import Entry, Study
from robolang.tomlfile import Place, header_line, read_toml, unknown_keys

KEYS = (
    "program",
    "programs",
    "cell",
    "backend",
    "dialect",
    "measure",
    "samples",
    "seed",
    "max_sim_time",
    "vary",
    "set",
    "require",
)
BACKENDS = ("kinematic", "bullet")


class SweepFileError(BadInput, ValueError):
    """A sweep file that cannot be used: ``file:line: …`` (exit 2)."""


@dataclass(frozen=True)
class SweepFile:
    """A sweep file read: the study it says (paths resolved against the file's folder)."""

    path: str
    study: Study


def _flatten(table: dict[str, Any], prefix: str = "") -> list[tuple[str, Any]]:
    """``{bloque = {at = {x = …}}}`` → ``[("bloque.at.x", …)]`` (TOML's dotted keys back as paths)."""
    out: list[tuple[str, Any]] = []
    for key, value in table.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            out += _flatten(value, f"{name}.")
        else:
            out.append((name, value))
    return out


def _key_line(place: Place, table: str, dotted: str) -> int:
    """The line where ``dotted`` is written in ``[table]`` (the table's header when not found)."""
    start = header_line(place, table)
    if not start:
        return 0
    for n in range(start + 1, len(place.lines) + 1):
        text = place.lines[n - 1]
        if re.match(r"^\s*\[", text):
            break
        key = text.split("=", 1)[0]
        if "=" in text and re.sub(r"[\s\"']", "", key) == dotted:
            return n
    return start


def _text(value: Any) -> str | None:
    """A spec as text: a string, a number, or a list of them (``[0.3, 0.6]`` → ``0.3,0.6``)."""
    if isinstance(value, bool):
        return None
    if isinstance(value, int | float):
        return repr(value)
    if isinstance(value, str):
        return value
    if (
        isinstance(value, list)
        and value
        and all(_text(v) is not None and not isinstance(v, list) for v in value)
    ):
        return ",".join(str(_text(v)) for v in value)
    return None


def _entries(data: dict[str, Any], table: str, place: Place) -> tuple[Entry, ...]:
    raw = data.get(table, {})
    if not isinstance(raw, dict):
        raise SweepFileError(
            f'{place.at(table)}: {table} must be a table: [{table}] with NAME = "SPEC" lines'
        )
    out = []
    for name, value in _flatten(raw):
        line = _key_line(place, table, name)
        where = f"{place.file}:{line}: {table} {name}" if line else f"{place.file}: {table} {name}"
        text = _text(value)
        if text is None:
            raise SweepFileError(f'{where}: write the values as a string, e.g. {name} = "-3mm:3mm:1mm"')
        out.append(Entry(name, text, where))
    return tuple(out)


def _number(data: dict[str, Any], key: str, place: Place, kind: type, default: Any) -> Any:
    value = data.get(key, default)
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, kind if kind is int else (int, float)):
        what = "a whole number" if kind is int else "a number"
        raise SweepFileError(f"{place.at(key)}: {key} must be {what}, got {value!r}")
    return value


def _string(data: dict[str, Any], key: str, place: Place, choices: tuple[str, ...] = ()) -> str | None:
    value = data.get(key)
    if value is None:
        return None
    if not isinstance(value, str) or (choices and value not in choices):
        shape = f"one of {', '.join(choices)}" if choices else "a string"
        raise SweepFileError(f"{place.at(key)}: {key} must be {shape}, got {value!r}")
    return value


def read_sweep_file(path: str) -> SweepFile:
    """Read a sweep file into its study; every mistake is a SweepFileError with file:line."""
    text, data = read_toml(Path(path), "sweep file", SweepFileError)
    place = Place(path, tuple(text.splitlines()))
    unknown_keys(data, KEYS, place, "a sweep file", error=SweepFileError)
    folder = Path(path).resolve().parent
    if ("program" in data) == ("programs" in data):
        raise SweepFileError(f'{path}: a sweep file names its program = "…" or its programs = "GLOB" (one)')
    programs, many = _programs(data, place, folder)
    cell = _string(data, "cell", place)
    if cell is not None and cell.lower().endswith(".toml"):
        cell = str(folder / cell)
    measures = data.get("measure", [])
    if not isinstance(measures, list) or not all(isinstance(m, str) for m in measures):
        raise SweepFileError(f"{place.at('measure')}: measure is a list of report fields, got {measures!r}")
    max_sim = _number(data, "max_sim_time", place, float, 3600.0)
    if max_sim <= 0:
        raise SweepFileError(f"{place.at('max_sim_time')}: max_sim_time must be positive")
    study = Study(
        programs=programs,
        many=many,
        cell=cell,
        backend=_string(data, "backend", place, BACKENDS) or "bullet",
        vary=_entries(data, "vary", place),
        sets=_entries(data, "set", place),
        samples=_number(data, "samples", place, int, None),
        seed=_number(data, "seed", place, int, 0),
        measures=tuple(measures),
        requires=tuple(f"{e.name}={e.spec}" for e in _entries(data, "require", place)),
        dialect=_string(data, "dialect", place, ("al", "aml")),
        max_sim_time=float(max_sim),
        source=path,
    )
    return SweepFile(path, study)


def _programs(data: dict[str, Any], place: Place, folder: Path) -> tuple[tuple[str, ...], bool]:
    if "program" in data:
        one = _string(data, "program", place)
        assert one is not None
        return (str(_relative(folder / one)),), False
    pattern = _string(data, "programs", place)
    assert pattern is not None
    found = expand_glob(str(folder / pattern))
    if not found:
        raise SweepFileError(f"{place.at('programs')}: no program matches {pattern!r} (in {folder})")
    return tuple(found), True


def _relative(path: Path) -> Path:
    """``path`` relative to the working folder when it is below it (as the table shows it)."""
    try:
        return path.resolve().relative_to(Path.cwd())
    except ValueError:
        return path.resolve()


def expand_glob(pattern: str) -> list[str]:
    """The program files a ``--programs`` GLOB matches, sorted (``**`` reaches into folders)."""
    suffixes = (".al", ".aml", ".task")
    return sorted(
        str(_relative(Path(p)))
        for p in glob.glob(pattern, recursive=True)
        if p.lower().endswith(suffixes) and Path(p).is_file()
    )
