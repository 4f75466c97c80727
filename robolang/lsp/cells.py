"""Which cell a program is for: a comment naming it, the workspace's setting, and what the cell offers.

A file names its cell with a comment of its own in its first :data:`HEAD_LINES` lines:
``{ cell: tornillo }`` in AL, ``-- cell: rs1`` in AML. The name is a shipped cell or a cell
file (``.toml``, relative to the program's folder). Otherwise the workspace's cell is used
(``robolang lsp --cell C`` or the client's ``initializationOptions.cell``), and without one a
file is checked as ``robolang check`` checks it: no frames predeclared, AML for the RS-1.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from robolang.source import Span

#: How far down a file its cell comment may stand.
HEAD_LINES = 20
_AL_CELL = re.compile(r"\{\s*cell\s*:\s*([^\s}]+)\s*\}", re.IGNORECASE)
_AML_CELL = re.compile(r"--\s*cell\s*:\s*(\S+)\s*$", re.IGNORECASE)


@dataclass(frozen=True)
class CellInfo:
    """What a program may use from its cell: frames, devices, the first arm's robot, where it came from."""

    name: str
    frames: tuple[str, ...] = ()
    devices: dict[str, str] = field(default_factory=dict)  # name → "arm of <robot>" / "hand of <arm>"
    robot: str | None = None
    path: Path | None = None
    frame_lines: dict[str, int] = field(default_factory=dict)  # frame (lower case) → its line in the file


@dataclass(frozen=True)
class CellChoice:
    """The cell a file names (its name and the comment's span) or None, and any error loading it."""

    name: str | None
    span: Span | None
    info: CellInfo | None
    error: str | None = None


def named_cell(text: str, dialect: str, file: str) -> tuple[str, Span] | None:
    """The cell a comment in the first lines names, with the span of the name."""
    pattern = _AL_CELL if dialect == "al" else _AML_CELL
    for number, line in enumerate(text.split("\n")[:HEAD_LINES], start=1):
        m = pattern.search(line)
        if m is not None:
            return m.group(1), Span(file, number, m.start(1) + 1, number, m.end(1) + 1)
    return None


def load_info(name: str, base: Path | None) -> CellInfo:
    """The frames, devices and robot of the cell ``name``; raises CellError or OSError."""
    from robolang.workcell.cell import load_cell, load_cell_file

    if name.lower().endswith(".toml"):
        given = Path(name) if base is None or Path(name).is_absolute() else base / name
        cell = load_cell_file(given)
        path: Path | None = given
    else:
        cell = load_cell(name)
        path = Path(cell.source) if cell.source else None
    devices: dict[str, str] = {}
    robot = None
    for arm_name, spec in cell.arms.items():
        robot = robot or spec.robot.name
        devices[arm_name] = f"arm ({spec.robot.name}); its value is its hand frame"
        devices[spec.hand] = f"hand of {arm_name}; its value is the finger opening"
    return CellInfo(cell.name, tuple(cell.frames), devices, robot, path, _frame_lines(path))


def _frame_lines(path: Path | None) -> dict[str, int]:
    """Each frame's line in the cell file's ``[frames]`` table (for go to definition)."""
    if path is None or not path.is_file():
        return {}
    out: dict[str, int] = {}
    inside = False
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        stripped = line.strip()
        if stripped.startswith("["):
            inside = stripped == "[frames]"
            continue
        m = re.match(r"([A-Za-z_]\w*)\s*=", stripped)
        if inside and m is not None:
            out[m.group(1).lower()] = number
    return out


class CellCache:
    """Cells loaded once per server (a cell file is read again when it changes on disk)."""

    def __init__(self) -> None:
        self._cells: dict[tuple[str, str], tuple[float, CellInfo]] = {}

    def choose(
        self, text: str, dialect: str, file: str, path: Path | None, default: str | None
    ) -> CellChoice:
        """The cell for a program: its comment's, else ``default``; an unloadable cell is an error."""
        named = named_cell(text, dialect, file)
        name, span = named if named is not None else (default, None)
        if name is None:
            return CellChoice(None, None, None)
        base = path.parent if path is not None else None
        try:
            return CellChoice(name, span, self._load(name, base))
        except (ValueError, OSError) as exc:  # CellError is a ValueError
            return CellChoice(name, span, None, str(exc))

    def _load(self, name: str, base: Path | None) -> CellInfo:
        key = (name, str(base))
        stamp = _stamp(name, base)
        cached = self._cells.get(key)
        if cached is not None and cached[0] == stamp:
            return cached[1]
        info = load_info(name, base)
        self._cells[key] = (stamp, info)
        return info


def _stamp(name: str, base: Path | None) -> float:
    """The cell file's modification time (0 for a shipped cell by name, which does not change)."""
    if not name.lower().endswith(".toml"):
        return 0.0
    path = Path(name) if base is None or Path(name).is_absolute() else base / name
    try:
        return path.stat().st_mtime
    except OSError:
        return -1.0
