"""The PyBullet robustness table: ``python tests/benchmarks/robustness.py --out DIR [--workers 2] [--quick]``.

Runs the real CLI (``robolang run … --backend bullet --report FILE``, one subprocess per run, on
``--workers`` at a time) on variants of the shipped cells and programs written into a temporary
folder, and classifies each run from its report:

* ``tornillo.al`` in the ``tornillo`` cell with the block ``bloque`` moved (only the body's ``at``
  in the cell: the program computes ``taladro_bloque`` from its own ``bloque`` frame, so it still
  believes the shipped place) by −3 … +3 mm in x and in y in 0.5 mm steps and along the four
  diagonals at ±0.7 and ±1.0 mm; the bolt's and the block's friction; the block soft (as shipped)
  or rigid; the push ``WITH FORCE(Z) = -10*onzas`` at −1 … −100 oz;
* ``peg_in_hole.aml`` in the ``peg_in_hole`` cell with its block (the hole) moved the same way;
* the crashes of ``programs/al/crash/`` (fingers into the table, into the block, the hand swept
  through the block), which a trustworthy simulation ends with exit 3;
* the wrist sensor of the empty hand at rest at a few orientations (FORCE(X), (Y), (Z) after 1 s).

A part counts as **seated** when the run is ok and the part ends within the hole's clearance
(plus 0.5 mm: it may lean on the wall) of the hole's axis in x, y and within 1.5 mm of its
seated height (the bolt's head on the block: its shaft's centre
half the shaft's length below the block's top; the peg on the hole's bottom). The other classes
are ``aborted: <message>`` (exit 3, ABORT), ``error Exxx line N`` (exit 3, a run-time error) and
``ok but NOT seated`` — the forbidden outcome: a program that says it worked while the part is
elsewhere. Writes DIR/robustness.md (the Markdown tables) and DIR/robustness.json, prints the
summary and the tables, and exits 1 when a run is ``ok but NOT seated``, 2 when a run did not give
a result (a report missing, an exit code other than 0 and 3), 0 otherwise. ``--quick`` runs a
small subset (each PyBullet run takes about 5 s).

The runs use a copy of ``robolang/``, ``grammars/`` and ``programs/cells/`` taken at the start, so
that edits made to the working tree while the table is being built (it takes minutes) do not mix
two versions of the code in one table; ``--code REV`` takes that copy from a git revision instead
(``--code HEAD``: the last commit, without the working tree's changes), ``--live`` runs the
working tree itself. The shipped cells and programs that are varied come from the same copy (the
crash programs from the working tree when the revision has none).
"""

from __future__ import annotations

import argparse
import concurrent.futures
import datetime
import importlib.util
import itertools
import json
import math
import re
import shutil
import subprocess
import sys
import tempfile
import time
import tomllib
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[2]
PROGRAMS = REPO / "programs"
#: The shipped files the variants start from (relative to the repository or to a copy of the code).
TORNILLO_AL = "programs/al/tornillo.al"
TORNILLO_CELL = "programs/cells/tornillo.toml"
PEG_AML = "programs/aml/peg_in_hole.aml"
PEG_CELL = "programs/cells/peg_in_hole.toml"
CRASHES = ("mesa", "bloque", "barrido")
#: A block made soft when the shipped one is rigid (the values the seed's cell had).
SOFT = {"stiffness_N_per_mm": 10.0, "damping_N_s_per_mm": 0.1}
#: Millimetres per cell length unit.
UNIT_MM = {"mm": 1.0, "cm": 10.0, "m": 1000.0, "in": 25.4}
SEAT_RADIUS_MM = 1.0
#: A part in a hole may lean on its wall: it counts as seated within the hole's clearance plus this
#: (the collision polygon's corners lie 2 % outside the circle, and a solid contact is a few
#: tenths of a millimetre deep).
SEAT_MARGIN_MM = 0.5
SEAT_HEIGHT_MM = 1.5
#: The insertion's push in tornillo.al, replaced by the force variants.
PUSH = "WITH FORCE(Z) = -10*onzas"
OFFSETS_MM = tuple(k * 0.5 for k in range(-6, 7) if k)
DIAGONALS_MM = tuple((sx * d, sy * d) for d in (0.7, 1.0) for sx in (1, -1) for sy in (1, -1))
FRICTIONS = (0.1, 0.3, 0.6, 1.0, 1.5)
PUSHES_OZ = (1, 3, 10, 30, 100)
RUN_TIMEOUT_S = 900.0

# the outcome classes (Outcome.kind)
SEATED = "seated"
NOT_SEATED = "ok but NOT seated"
OK = "ok"
ABORTED = "aborted"
ERROR = "error"
FAILED = "no result"


# ---- classification ----------------------------------------------------------------------------

@dataclass(frozen=True)
class Seat:
    """Where a part counts as seated: its body's final position (mm, as in the report) near this."""

    body: str
    x_mm: float
    y_mm: float
    z_mm: float
    radius_mm: float = SEAT_RADIUS_MM
    height_mm: float = SEAT_HEIGHT_MM
    clearance_mm: float | None = None  # the hole's radius less the part's: how far off it can sit in it


@dataclass(frozen=True)
class Outcome:
    """A run's class (``kind``), its table text (``label``), and where the part ended."""

    kind: str
    label: str
    detail: str = ""
    off_axis_mm: float | None = None
    height_error_mm: float | None = None


def _part_error(report: Mapping[str, Any], seat: Seat | None) -> tuple[float | None, float | None]:
    """The part's distance from the hole's axis and its height above the seated one (mm)."""
    if seat is None:
        return None, None
    objects = report.get("objects")
    body = objects.get(seat.body) if isinstance(objects, Mapping) else None
    position = body.get("position_mm") if isinstance(body, Mapping) else None
    if not isinstance(position, Sequence) or len(position) != 3 or None in position:
        return None, None
    x, y, z = (float(v) for v in position)
    return math.hypot(x - seat.x_mm, y - seat.y_mm), z - seat.z_mm


def _error_label(report: Mapping[str, Any]) -> tuple[str, str]:
    """``error Exxx line N`` and the message, from the report's first error diagnostic or event."""
    for d in report.get("diagnostics") or ():
        if isinstance(d, Mapping) and d.get("severity") == "error" and d.get("code"):
            return f"error {d['code']} line {d.get('line', '?')}", str(d.get("message", ""))
    for e in reversed(report.get("events") or ()):
        if isinstance(e, Mapping) and e.get("kind") == "error":
            m = re.search(r"\b(E\d{3})\b", str(e.get("text", "")))
            return f"error {m.group(1) if m else '?'} line {e.get('line', '?')}", str(e.get("text", ""))
    return "error ? line ?", str(report.get("message", ""))


def classify(report: Mapping[str, Any] | None, seat: Seat | None, exit_code: int) -> Outcome:
    """The class of one run from its report (None: none was written) and the process's exit code.

    ``seat`` None: a run with no part to seat (a crash, the sensor), whose success is just ``ok``.
    """
    if report is None:
        return Outcome(FAILED, f"no report (exit {exit_code})")
    status = report.get("status")
    code = report.get("exit_code", exit_code)
    message = str(report.get("message") or "")
    off_axis, height = _part_error(report, seat)
    if status == "ok" and code == 0:
        if seat is None:
            return Outcome(OK, "ok")
        if off_axis is None or height is None:
            return Outcome(NOT_SEATED, NOT_SEATED, f"{seat.body} is not in the report's objects")
        radius = seat.radius_mm if seat.clearance_mm is None else seat.clearance_mm + SEAT_MARGIN_MM
        if off_axis <= radius and abs(height) <= seat.height_mm:
            return Outcome(SEATED, SEATED, "", off_axis, height)
        where = f"{seat.body} {off_axis:.2f} mm from the axis, {height:+.2f} mm from seated"
        return Outcome(NOT_SEATED, NOT_SEATED, where, off_axis, height)
    if status == "aborted" and code == 3:
        return Outcome(ABORTED, f"aborted: {message}", "", off_axis, height)
    if status == "error" and code == 3:
        label, why = _error_label(report)
        return Outcome(ERROR, label, why, off_axis, height)
    return Outcome(FAILED, f"exit {code} ({status})", message, off_axis, height)


# ---- variants of cells and programs ------------------------------------------------------------

_HEADER = re.compile(r"^\s*\[", re.MULTILINE)


def _body_section(text: str, body: str) -> tuple[int, int]:
    """The [start, end) offsets of the ``[[body]]`` table named ``body`` in a cell's text."""
    starts = [m.start() for m in _HEADER.finditer(text)] + [len(text)]
    for start, end in itertools.pairwise(starts):
        section = text[start:end]
        if section.lstrip().startswith("[[body]]") and re.search(
                rf'^\s*name\s*=\s*"{re.escape(body)}"', section, re.MULTILINE):
            return start, end
    raise ValueError(f"the cell has no [[body]] named {body}")


def _edit_body(text: str, body: str, edit: Callable[[str], str]) -> str:
    start, end = _body_section(text, body)
    return text[:start] + edit(text[start:end]) + text[end:]


def shift_body(text: str, body: str, dx: float, dy: float) -> str:
    """The cell with ``body``'s ``at`` moved by (dx, dy) in the cell's length unit."""
    def edit(section: str) -> str:
        pattern = re.compile(r"^(\s*at\s*=\s*\{\s*xyz\s*=\s*\[)([^\]]*)(\])", re.MULTILINE)
        m = pattern.search(section)
        if m is None:
            raise ValueError(f"body {body} has no 'at = {{ xyz = [...] …}}' line")
        x, y, z = (float(v) for v in m.group(2).split(","))
        xyz = f"{x + dx!r}, {y + dy!r}, {z!r}"  # repr: the float itself, not a rounding of it
        return section[:m.start()] + m.group(1) + xyz + m.group(3) + section[m.end():]
    return _edit_body(text, body, edit)


def set_body_number(text: str, body: str, key: str, value: float) -> str:
    """The cell with ``body``'s ``key = value`` (replaced, or added after its name)."""
    def edit(section: str) -> str:
        line = re.compile(rf"^(\s*){re.escape(key)}\s*=\s*[-+0-9.eE]+", re.MULTILINE)
        if line.search(section):
            return line.sub(lambda m: f"{m.group(1)}{key} = {value:g}", section, count=1)
        name = re.search(r'^\s*name\s*=\s*"[^"]*"[^\n]*\n', section, re.MULTILINE)
        assert name is not None
        return section[:name.end()] + f"{key} = {value:g}\n" + section[name.end():]
    return _edit_body(text, body, edit)


def remove_body_keys(text: str, body: str, keys: Sequence[str]) -> str:
    """The cell without ``body``'s lines for ``keys``."""
    def edit(section: str) -> str:
        for key in keys:
            section = re.sub(rf"^\s*{re.escape(key)}\s*=[^\n]*\n", "", section, flags=re.MULTILINE)
        return section
    return _edit_body(text, body, edit)


def _cell_body(cell: Mapping[str, Any], name: str) -> Mapping[str, Any]:
    for body in cell.get("body", ()):
        if body.get("name") == name:
            return dict(body)
    raise ValueError(f"the cell has no body {name}")


def _hole_axis(block: Mapping[str, Any]) -> tuple[float, float]:
    """The x, y of a block's hole axis (cell units): its ``at`` and the hole's ``at`` turned about z."""
    at = block["at"]
    x, y, _ = at["xyz"]
    hx, hy = block.get("hole", {}).get("at", [0.0, 0.0])
    turn = 0.0
    for axis, angle in at.get("rotations", ()):
        if axis.lower() != "z" and angle:
            raise ValueError("a block turned about an axis other than z")
        turn += math.radians(angle)
    return x + hx * math.cos(turn) - hy * math.sin(turn), y + hx * math.sin(turn) + hy * math.cos(turn)


def seat_of(cell_text: str, part: str, block: str = "bloque", to_bottom: bool = False) -> Seat:
    """Where ``part`` is seated in ``block``'s hole in this cell (mm).

    ``to_bottom`` False: the part hangs by its head on the block's top (the bolt: its shaft's
    centre half the shaft below the top); True: it rests on the hole's bottom (the peg).
    """
    cell = tomllib.loads(cell_text)
    unit = UNIT_MM[cell.get("length_unit", "m")]
    b, p = _cell_body(cell, block), _cell_body(cell, part)
    x, y = _hole_axis(b)
    top = b["at"]["xyz"][2] + b["size"][2] / 2
    length = p["size"][1]
    z = top - b["hole"]["depth"] + length / 2 if to_bottom else top - length / 2
    clearance = (b["hole"]["diameter"] - p["size"][0]) / 2
    return Seat(part, x * unit, y * unit, z * unit, clearance_mm=clearance * unit)


# ---- the runs ----------------------------------------------------------------------------------

@dataclass(frozen=True)
class Case:
    """One run: its table (``family``), its row (``variant``), the files it runs."""

    family: str
    variant: str
    program_name: str
    program_text: str
    cell_text: str
    seat: Seat | None = None
    offset_mm: tuple[float, float] | None = None


@dataclass(frozen=True)
class Result:
    """A finished run: the process's exit code, its report (None if it wrote none), its time."""

    case: Case
    exit_code: int
    report: Mapping[str, Any] | None
    wall_s: float
    stderr_tail: str = ""
    outcome: Outcome = field(default_factory=lambda: Outcome(FAILED, "not run"))


def shipped(rel: str, root: Path = REPO) -> str:
    """A shipped file's text from the code copy ``root`` (the working tree's when that copy lacks it)."""
    path = root / rel
    return (path if path.is_file() else REPO / rel).read_text(encoding="utf-8")


def _mm(v: float) -> str:
    return f"{v:+.1f}" if v else "0"


def tornillo_cases(quick: bool, root: Path = REPO) -> list[Case]:
    """The bolt: the block moved, frictions, the block rigid (or soft, if it ships rigid), the push."""
    program, cell = shipped(TORNILLO_AL, root), shipped(TORNILLO_CELL, root)
    unit = UNIT_MM[tomllib.loads(cell).get("length_unit", "m")]
    if PUSH not in program:
        raise ValueError(f"tornillo.al has no '{PUSH}' to vary")

    def case(family: str, variant: str, cell_text: str, text: str = program,
             offset: tuple[float, float] | None = None) -> Case:
        return Case(family, variant, "tornillo.al", text, cell_text, seat_of(cell_text, "tornillo"), offset)

    offsets = [(0.0, 0.0), *[(d, 0.0) for d in OFFSETS_MM], *[(0.0, d) for d in OFFSETS_MM], *DIAGONALS_MM]
    if quick:
        offsets = [(0.0, 0.0), (1.5, 0.0)]
    out = [case("tornillo offset", f"dx {_mm(dx)}, dy {_mm(dy)} mm",
                shift_body(cell, "bloque", dx / unit, dy / unit), offset=(dx, dy)) for dx, dy in offsets]
    frictions = (0.1,) if quick else FRICTIONS
    out += [case("tornillo variant", f"bolt friction {f:g}", set_body_number(cell, "tornillo", "friction", f))
            for f in frictions]
    out += [case("tornillo variant", f"block friction {f:g}", set_body_number(cell, "bloque", "friction", f))
            for f in frictions]
    if not quick and "stiffness_N_per_mm" in _cell_body(tomllib.loads(cell), "bloque"):
        rigid = remove_body_keys(cell, "bloque", tuple(SOFT))
        out.append(case("tornillo variant", "block rigid (no stiffness, damping)", rigid))
    elif not quick:
        soft = cell
        for key, value in SOFT.items():
            soft = set_body_number(soft, "bloque", key, value)
        out.append(case("tornillo variant", "block soft (stiffness 10 N/mm, damping 0.1 N·s/mm)", soft))
    for oz in (30,) if quick else PUSHES_OZ:
        text = program.replace(PUSH, f"WITH FORCE(Z) = -{oz}*onzas")
        out.append(case("tornillo variant", f"push FORCE(Z) = -{oz} oz", cell, text))
    return out


def peg_cases(quick: bool, root: Path = REPO) -> list[Case]:
    """The AML peg with its block (and so its hole) moved."""
    program, cell = shipped(PEG_AML, root), shipped(PEG_CELL, root)
    unit = UNIT_MM[tomllib.loads(cell).get("length_unit", "m")]
    offsets = [(0.0, 0.0), *[(d, 0.0) for d in OFFSETS_MM], *[(0.0, d) for d in OFFSETS_MM], *DIAGONALS_MM]
    if quick:
        offsets = [(0.0, 0.0), (0.0, -1.5)]
    out = []
    for dx, dy in offsets:
        moved = shift_body(cell, "bloque", dx / unit, dy / unit)
        out.append(Case("peg offset", f"dx {_mm(dx)}, dy {_mm(dy)} mm", "peg_in_hole.aml", program, moved,
                        seat_of(moved, "peg", to_bottom=True), (dx, dy)))
    return out


def crash_cases(quick: bool, root: Path = REPO) -> list[Case]:
    """The crash programs, each in the tornillo cell."""
    cell = shipped(TORNILLO_CELL, root)
    names = CRASHES[:1] if quick else CRASHES
    return [Case("crash", f"crash/{n}.al", f"{n}.al", shipped(f"programs/al/crash/{n}.al", root), cell)
            for n in names]


#: The empty hand at rest: where barm goes before the sensor is read (AL destinations).
POSTURES = {
    "bpark": "bpark",
    "hand pointing down": "FRAME(ROT(X, 180*grad), VECTOR(20, 22, 10)*pulgadas)",
    "hand horizontal along +x": "FRAME(ROT(Y, 90*grad), VECTOR(20, 22, 10)*pulgadas)",
    "hand horizontal along +y": "FRAME(ROT(X, -90*grad), VECTOR(20, 22, 10)*pulgadas)",
    "hand tilted 45° (down and -y)": "FRAME(ROT(X, 135*grad), VECTOR(20, 22, 10)*pulgadas)",
}
SENSOR_PROGRAM = """BEGIN "sensor"
  {{ the wrist sensor of the empty hand at rest (tests/benchmarks/robustness.py) }}
  MOVE barm TO {target} WITH DURATION = 3*segundos;
  PAUSE 1*segundos;
  PRINT("fuerza: ", FORCE(X), " ", FORCE(Y), " ", FORCE(Z));
END "sensor"
"""


def sensor_cases(quick: bool, root: Path = REPO) -> list[Case]:
    """The wrist sensor at rest, one run per posture, in the tornillo cell."""
    cell = shipped(TORNILLO_CELL, root)
    postures = list(POSTURES.items())[1:2] if quick else list(POSTURES.items())
    return [Case("sensor", name, "sensor.al", SENSOR_PROGRAM.format(target=target), cell)
            for name, target in postures]


def all_cases(quick: bool, root: Path = REPO) -> list[Case]:
    """Every run of the table (``quick``: a few of each family), from the shipped files in ``root``."""
    return [*tornillo_cases(quick, root), *peg_cases(quick, root), *crash_cases(quick, root),
            *sensor_cases(quick, root)]


def robolang_command() -> list[str]:
    """How to start the CLI: this interpreter, or the project's virtualenv when this one lacks PyBullet."""
    venv = REPO / ".venv" / "bin" / "python"
    if importlib.util.find_spec("pybullet") is None and venv.is_file():
        return [str(venv), "-m", "robolang"]
    return [sys.executable, "-m", "robolang"]


CODE_PATHS = ("robolang", "grammars", "programs/cells", TORNILLO_AL, PEG_AML)


def snapshot_code(root: Path, revision: str | None = None) -> Path:
    """A copy of the code the runs use (the package, its grammars, the shipped cells) under ``root``.

    ``revision``: from that git revision (``git archive``, which reads the repository only).
    """
    src = root / "src"
    if revision is not None:
        src.mkdir(parents=True)
        archive = subprocess.run(["git", "archive", "--format=tar", revision, *CODE_PATHS], cwd=REPO,
                                 capture_output=True, timeout=120, check=True).stdout
        subprocess.run(["tar", "-x", "-C", str(src)], input=archive, check=True, timeout=120)
        return src
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    shutil.copytree(REPO / "robolang", src / "robolang", ignore=ignore)
    shutil.copytree(REPO / "grammars", src / "grammars", ignore=ignore)
    shutil.copytree(PROGRAMS / "cells", src / "programs" / "cells", ignore=ignore)
    for rel in (TORNILLO_AL, PEG_AML, *(f"programs/al/crash/{n}.al" for n in CRASHES)):
        (src / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(REPO / rel, src / rel)
    return src


def code_version(revision: str | None = None) -> str:
    """The commit and whether robolang/ has changes beside it (read only: no index refresh)."""
    def git(*args: str) -> str:
        try:
            return subprocess.run(["git", "--no-optional-locks", *args], cwd=REPO, capture_output=True,
                                  text=True, timeout=30).stdout.strip()
        except (OSError, subprocess.SubprocessError):
            return ""
    head = git("rev-parse", "--short", revision or "HEAD") or "unknown"
    if revision is not None:
        return f"the code of commit {head}" + (f" ({revision})" if revision != head else "")
    changed = len(git("status", "--porcelain", "--", "robolang").splitlines())
    return f"commit {head}" + (f" with {changed} changed file(s) in robolang/" if changed else "")


def run_case(case: Case, folder: Path, command: Sequence[str], code_dir: Path = REPO) -> Result:
    """Write the case's files into ``folder``, run the CLI (the package in ``code_dir``), read the report."""
    folder.mkdir(parents=True, exist_ok=True)
    program = folder / case.program_name
    program.write_text(case.program_text, encoding="utf-8")
    cell = folder / "cell.toml"
    cell.write_text(case.cell_text, encoding="utf-8")
    report_path = folder / "report.json"
    argv = [*command, "run", str(program), "--backend", "bullet", "--cell", str(cell),
            "--report", str(report_path), "--quiet"]
    started = time.monotonic()
    try:
        proc = subprocess.run(argv, cwd=code_dir, capture_output=True, text=True, timeout=RUN_TIMEOUT_S,
                              stdin=subprocess.DEVNULL)
        code, stderr = proc.returncode, proc.stderr
    except subprocess.TimeoutExpired:
        code, stderr = -1, f"timed out after {RUN_TIMEOUT_S:.0f} s"
    wall = time.monotonic() - started
    report: Mapping[str, Any] | None = None
    try:
        loaded = json.loads(report_path.read_text(encoding="utf-8"))
        report = loaded if isinstance(loaded, dict) else None
    except (OSError, ValueError):
        report = None
    tail = "\n".join(stderr.strip().splitlines()[-3:])
    return Result(case, code, report, wall, tail, classify(report, case.seat, code))


# ---- the table ---------------------------------------------------------------------------------

FORCE_NUMBER = re.compile(r"(-?\d+(?:\.\d+)?(?:e[-+]?\d+)?)\s*N\b")


def sensor_forces(report: Mapping[str, Any] | None) -> tuple[float, float, float] | None:
    """FORCE(X), (Y), (Z) in N from the sensor program's PRINT."""
    if report is None:
        return None
    for e in report.get("events") or ():
        text = str(e.get("text", "")) if isinstance(e, Mapping) and e.get("kind") == "print" else ""
        if text.startswith("fuerza"):
            values = [float(v) for v in FORCE_NUMBER.findall(text)]
            if len(values) == 3:
                return values[0], values[1], values[2]
    return None


def _num(v: float | None, digits: int = 2) -> str:
    return "—" if v is None else f"{v:.{digits}f}"


def _outcome_cell(result: Result) -> str:
    o = result.outcome
    if o.kind == NOT_SEATED:
        return f"**{NOT_SEATED}** ⚠"
    if result.case.family == "crash" and o.kind == OK:
        return "**ok: crash NOT detected** ⚠"
    return o.label.replace("|", "\\|")


def _sim_time(result: Result) -> str:
    t = result.report.get("sim_time_s") if result.report else None
    return _num(t if isinstance(t, (int, float)) else None, 1)


def _part_table(results: Sequence[Result], head: str) -> list[str]:
    lines = [f"| {head} | outcome | off the hole axis (mm) | height − seated (mm) | simulated (s) |",
             "| --- | --- | --- | --- | --- |"]
    for r in results:
        o = r.outcome
        lines.append(f"| {r.case.variant} | {_outcome_cell(r)} | {_num(o.off_axis_mm)} | "
                     f"{_num(o.height_error_mm)} | {_sim_time(r)} |")
    return lines


def _offset_grid(results: Sequence[Result]) -> list[str]:
    """The offsets along one axis side by side: a compact view of the x and y sweeps."""
    by_offset = {r.case.offset_mm: r for r in results if r.case.offset_mm is not None}
    steps = sorted({0.0, *OFFSETS_MM})
    if not all((d, 0.0) in by_offset and (0.0, d) in by_offset for d in steps):
        return []
    short = {SEATED: "seated", NOT_SEATED: "**NOT seated** ⚠", ABORTED: "abort", ERROR: "error", OK: "ok",
             FAILED: "no result"}

    def cell(r: Result) -> str:
        if r.outcome.kind == ERROR:
            return r.outcome.label.split(" line ")[0].replace("error ", "")
        return short[r.outcome.kind]

    lines = ["| offset (mm) | " + " | ".join(f"{d:+.1f}" for d in steps) + " |",
             "| --- |" + " --- |" * len(steps)]
    for axis, key in (("x", lambda d: (d, 0.0)), ("y", lambda d: (0.0, d))):
        lines.append(f"| {axis} | " + " | ".join(cell(by_offset[key(d)]) for d in steps) + " |")
    return lines


def summary(results: Sequence[Result]) -> dict[str, int]:
    """How many runs fell in each class."""
    counts: dict[str, int] = {}
    for r in results:
        kind = r.outcome.kind
        if r.case.family == "crash" and kind == OK:
            kind = "crash not detected"
        counts[kind] = counts.get(kind, 0) + 1
    return counts


def markdown(results: Sequence[Result], wall_s: float, options: str, version: str = "") -> str:
    """The robustness tables as Markdown (``options``: the script's, as it was run)."""
    counts = summary(results)
    forbidden = [r for r in results if r.outcome.kind == NOT_SEATED]
    when = datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC")
    when += f", {version}" if version else ""
    out = ["# Robustness of the PyBullet simulation", "",
           f"`python tests/benchmarks/robustness.py {options}`: "
           f"{len(results)} runs in {wall_s:.0f} s of wall time ({when}). A part is *seated* when the run "
           f"is ok and the part ends within the hole's radial clearance (plus {SEAT_MARGIN_MM} mm: it "
           f"may lean on the wall) of the hole's axis and within "
           f"{SEAT_HEIGHT_MM} mm of its seated height; **ok but NOT seated** — the program says it "
           "worked, the part is elsewhere — is forbidden.", "",
           "| outcome | runs |", "| --- | --- |"]
    out += [f"| {k} | {v} |" for k, v in sorted(counts.items())]
    if forbidden:
        which = "; ".join(f"{r.case.family} {r.case.variant} ({r.outcome.detail})" for r in forbidden)
        out += ["", f"**{len(forbidden)} run(s) ok but NOT seated:** {which}."]
    sections = [
        ("tornillo offset", "## tornillo.al: the block moved (the program believes the shipped place)",
         "block offset"),
        ("tornillo variant", "## tornillo.al: friction, stiffness and push force", "variant"),
        ("peg offset", "## peg_in_hole.aml: the hole's block moved", "block offset"),
    ]
    for family, title, head in sections:
        rows = [r for r in results if r.case.family == family]
        if not rows:
            continue
        out += ["", title, ""]
        grid = _offset_grid(rows) if family.endswith("offset") else []
        if grid:
            out += [*grid, ""]
        out += _part_table(rows, head)
    crashes = [r for r in results if r.case.family == "crash"]
    if crashes:
        out += ["", "## Crashes (each should end with exit 3)", "", "| program | outcome | message |",
                "| --- | --- | --- |"]
        for r in crashes:
            why = r.outcome.detail or (r.report or {}).get("message", "")
            out.append(f"| {r.case.variant} | {_outcome_cell(r)} | {str(why).replace('|', '/')} |")
    sensors = [r for r in results if r.case.family == "sensor"]
    if sensors:
        out += ["", "## Wrist sensor, the empty hand at rest (1 s after the move)", "",
                "| posture | FORCE(X) (N) | FORCE(Y) (N) | FORCE(Z) (N) | magnitude (N) | outcome |",
                "| --- | --- | --- | --- | --- | --- |"]
        for r in sensors:
            f = sensor_forces(r.report)
            cols = [_num(v, 4) for v in f] + [_num(math.hypot(*f), 4)] if f else ["—"] * 4
            out.append(f"| {r.case.variant} | " + " | ".join(cols) + f" | {_outcome_cell(r)} |")
    return "\n".join(out) + "\n"


def to_json(results: Sequence[Result], wall_s: float, workers: int, quick: bool) -> dict[str, Any]:
    """Every run's case, outcome and the numbers of the table."""
    runs = []
    for r in results:
        o = r.outcome
        report = r.report or {}
        runs.append({
            "family": r.case.family, "variant": r.case.variant, "offset_mm": r.case.offset_mm,
            "exit_code": r.exit_code, "status": report.get("status"), "message": report.get("message"),
            "outcome": o.kind, "label": o.label, "detail": o.detail, "off_axis_mm": o.off_axis_mm,
            "height_error_mm": o.height_error_mm, "sim_time_s": report.get("sim_time_s"),
            "wall_s": round(r.wall_s, 2), "forces_N": sensor_forces(r.report),
            "seat_mm": None if (seat := r.case.seat) is None else [seat.x_mm, seat.y_mm, seat.z_mm],
            "stderr_tail": r.stderr_tail if o.kind == FAILED else "",
        })
    return {"wall_s": round(wall_s, 1), "workers": workers, "quick": quick, "summary": summary(results),
            "runs": runs}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True, help="where robustness.md and .json go")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--quick", action="store_true", help="a small subset (a few runs of each kind)")
    parser.add_argument("--code", metavar="REV", help="run the code of this git revision (e.g. HEAD)")
    parser.add_argument("--live", action="store_true",
                        help="run the working tree's code, not a copy taken at the start")
    args = parser.parse_args(argv)
    if args.workers < 1:
        parser.error("--workers must be at least 1")
    if args.live and args.code:
        parser.error("--live and --code exclude each other")
    args.out.mkdir(parents=True, exist_ok=True)
    command = robolang_command()
    started = time.monotonic()
    version = "the working tree" if args.live else code_version(args.code)
    with tempfile.TemporaryDirectory(prefix="robolang-robustness-") as root, \
            concurrent.futures.ThreadPoolExecutor(args.workers) as pool:
        code_dir = REPO if args.live else snapshot_code(Path(root), args.code)
        cases = all_cases(args.quick, code_dir)
        results: list[Result | None] = [None] * len(cases)
        sys.stderr.write(f"{len(cases)} runs on {args.workers} worker(s), {version}: {' '.join(command)}\n")
        futures = {pool.submit(run_case, c, Path(root) / f"run{i:03d}", command, code_dir): i
                   for i, c in enumerate(cases)}
        for done, future in enumerate(concurrent.futures.as_completed(futures), 1):
            i = futures[future]
            r = results[i] = future.result()
            sys.stderr.write(f"[{done}/{len(cases)}] {r.case.family}: {r.case.variant}: {r.outcome.label}"
                             f"{' — ' + r.outcome.detail if r.outcome.detail else ''} ({r.wall_s:.1f} s)\n")
    wall = time.monotonic() - started
    finished = [r for r in results if r is not None]
    shown = list(sys.argv[1:] if argv is None else argv)
    if "--out" in shown:  # where the files went is no part of the table
        del shown[shown.index("--out"):shown.index("--out") + 2]
    text = markdown(finished, wall, " ".join(shown), version)
    (args.out / "robustness.md").write_text(text, encoding="utf-8")
    doc = {"code": version, **to_json(finished, wall, args.workers, args.quick)}
    (args.out / "robustness.json").write_text(json.dumps(doc, indent=2) + "\n", encoding="utf-8")
    sys.stdout.write(text)
    counts = summary(finished)
    sys.stdout.write(f"\n{len(finished)} runs in {wall:.0f} s: "
                     + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())) + "\n")
    forbidden = counts.get(NOT_SEATED, 0)
    if forbidden:
        sys.stdout.write(f"!!! {forbidden} run(s) ended ok with the part NOT seated: the forbidden outcome\n")
        return 1
    if counts.get(FAILED, 0):
        sys.stdout.write(f"!!! {counts[FAILED]} run(s) gave no result (see robustness.json)\n")
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
