"""A study (what the user asked for) checked into a plan: every name resolved, every value checked, the cases.

The grid is the product of the grid variables' values (the first variable changes slowest);
with ``--samples N`` every point of the grid is run N times, sample ``s`` drawing every
distribution's ``s``-th value (seeded by ``--seed`` and the variable's place, so the same sweep
draws the same values). Cases are numbered in that order; the table keeps it.
"""

from __future__ import annotations

import hashlib
import itertools
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from robolang import units
from robolang.app.errors import BadInput
from robolang.ir.types import dim_text
from robolang.sweep.case import Case
from robolang.sweep.cellpath import CellFile, Target, build, resolve
from robolang.sweep.constants import Constant, ConstantError, resolve_constant
from robolang.sweep.measure import Measure, Requirement, parse_measure, parse_requirement
from robolang.sweep.spec import MAX_RUNS, Spec, SpecError, draw, parse_spec, parse_value

DIALECTS = {".al": "al", ".aml": "aml", ".task": "task"}
#: Report fields the table always has (a --measure of one adds nothing).
ALWAYS = ("sim_time_s", "statements_executed")
_WORLD = re.compile(r'^\s*WORLD\s+"([^"]+)"', re.MULTILINE | re.IGNORECASE)


@dataclass(frozen=True)
class Entry:
    """One ``NAME=SPEC`` as given, and where (``--vary NAME=SPEC`` or ``file:line: vary NAME``)."""

    name: str
    spec: str
    where: str


@dataclass(frozen=True)
class Study:
    """What the user asked for, before anything is checked (paths as given)."""

    programs: tuple[str, ...]
    many: bool = False  # --programs: a column names each run's program
    cell: str | None = None
    backend: str = "bullet"
    vary: tuple[Entry, ...] = ()
    sets: tuple[Entry, ...] = ()
    samples: int | None = None
    seed: int = 0
    measures: tuple[str, ...] = ()
    requires: tuple[str, ...] = ()
    dialect: str | None = None
    max_sim_time: float = 3600.0
    source: str = ""  # the sweep file, if one says the study


@dataclass(frozen=True)
class Variable:
    """A varied name: its spec and what it writes (a cell target or a program constant).

    ``nominal``: the value as the cell or the program has it, in the spec's unit (0 for an
    offset; None when the program computes it).
    """

    spec: Spec
    target: Target | None = None
    constant: Constant | None = None
    nominal: float | None = None


@dataclass(frozen=True)
class Plan:
    """A checked study: its variables, its cases and its identity (what --resume compares)."""

    study: Study
    cell: CellFile | None
    variables: tuple[Variable, ...]
    fixed: tuple[Variable, ...]
    cases: tuple[Case, ...]
    measures: tuple[Measure, ...]
    identity: dict[str, Any] = field(default_factory=dict)

    @property
    def grid(self) -> tuple[Variable, ...]:
        """The grid variables."""
        return tuple(v for v in self.variables if not v.spec.sampled)

    @property
    def sampled(self) -> tuple[Variable, ...]:
        """The sampled variables."""
        return tuple(v for v in self.variables if v.spec.sampled)


def _is_constant(name: str) -> bool:
    """A name without a dot is a program constant (``table_height`` is the cell's)."""
    return "." not in name and name.lower() != "table_height"


def _dialect(path: str, given: str | None) -> str:
    suffix = Path(path).suffix.lower()
    if suffix == ".task":
        return "task"
    if given:
        return given
    if suffix not in DIALECTS:
        raise BadInput(
            f"{path}: cannot tell the language from the extension; use .al, .aml or .task, or --dialect"
        )
    return DIALECTS[suffix]


def _program_file(path: str) -> Path:
    p = Path(path)
    if p.is_dir():
        raise BadInput(f"cannot read {path}: it is a folder")
    if not p.is_file():
        raise BadInput(f"cannot read {path}: no such file")
    return p.resolve()


def _cell_name(study: Study, first: Path, dialect: str) -> str:
    from robolang.app.programs import DEFAULT_CELLS

    if study.cell:
        return study.cell
    if dialect == "task":
        m = _WORLD.search(first.read_text(encoding="utf-8", errors="replace"))
        if m is None:
            raise BadInput(f"{first}: the task names no WORLD; give --cell")
        return m.group(1)
    return DEFAULT_CELLS[dialect]


def _fits(spec: Spec, dim: units.Dim, where: str, what: str) -> None:
    if spec.dim == dim:
        return
    if spec.dim == units.DIMENSIONLESS and not spec.unit:
        shown = units.DISPLAY_UNITS.get(dim)
        example = f" (e.g. {shown.name})" if shown is not None else ""
        raise SpecError(f"{where}: {what} is a {dim_text(dim)}: give the values a unit{example}")
    raise SpecError(
        f"{where}: {what} is a {dim_text(dim)}, the values are a {dim_text(spec.dim)} ({spec.unit})"
    )


def _check_program(path: Path, dialect: str, cell: Any) -> Any:
    from robolang.app.programs import check_for_run

    try:
        program, diagnostics, _ = check_for_run(path, dialect, None, cell)
    except (OSError, UnicodeDecodeError) as exc:
        raise BadInput(f"cannot read {path}: {getattr(exc, 'strerror', None) or exc}") from None
    errors = [d for d in diagnostics if d.is_error]
    if errors:
        first = errors[0]
        raise BadInput(
            f"{path}:{first.span.line}: {first.message} ({len(errors)} error(s)): a program "
            "constant needs a program without errors (see robolang check)"
        )
    if program is None:
        raise BadInput(f"{path}: the program could not be checked")
    return program


def _variable(entry: Entry, spec: Spec, cell: CellFile | None, program: Any, first: Path) -> Variable:
    if not _is_constant(entry.name):
        if cell is None:
            raise SpecError(f"{entry.where}: no cell to vary")
        target = resolve(entry.name, cell, entry.where)
        _fits(spec, target.dim, entry.where, entry.name)
        return Variable(
            spec, target=target, nominal=0.0 if target.kind != "value" else spec.shown(target.nominal)
        )
    if program is None:  # --programs: each program's constant is checked in its own run
        return Variable(spec, constant=Constant(entry.name, spec.dim, None))
    constant = resolve_constant(program, entry.name, spec.dim, entry.where, str(first))
    _fits(spec, constant.dim, entry.where, entry.name)
    nominal = None if constant.nominal is None else spec.shown(constant.nominal)
    return Variable(spec, constant=constant, nominal=nominal)


def _validate_cell(
    variables: list[Variable],
    fixed: list[Variable],
    cell: CellFile | None,
    sampled: dict[int, tuple[float, ...]],
) -> None:
    """Every cell variable's lowest and highest value give a cell that can be built."""
    from robolang.workcell.cell import CellError

    if cell is None:
        return
    base = [(v.target, v.spec.values[0]) for v in fixed if v.target is not None]
    for i, v in enumerate(variables):
        if v.target is None:
            continue
        values = sampled.get(i) or v.spec.values
        for si in sorted({min(values), max(values)}):
            try:
                build(cell, [*base, (v.target, si)])
            except CellError as exc:
                raise SpecError(
                    f"{_where(v)}: the value {v.spec.shown(si):g}{v.spec.unit} gives an impossible "
                    f"cell: {exc}"
                ) from None


def _where(v: Variable) -> str:
    return f"--vary {v.spec.name}={v.spec.text}"


def plan(study: Study) -> Plan:
    """Check the study and list its cases; a mistake is a BadInput (exit 2) with one line."""
    if not study.programs:
        raise BadInput("sweep: give a program (.al, .aml, .task), a sweep file (.toml) or --programs GLOB")
    files = [_program_file(p) for p in study.programs]
    dialects = [_dialect(p, study.dialect) for p in study.programs]
    if "task" in dialects and any(_is_constant(e.name) for e in (*study.vary, *study.sets)):
        raise BadInput("a task file has no program constants (its AL is synthesised): vary its cell instead")
    cell = CellFile.of(_cell_name(study, files[0], dialects[0]))
    try:
        nominal_cell = build(cell, ())
    except Exception as exc:  # a CellError of the cell file itself
        raise BadInput(str(exc)) from None
    needs_program = any(_is_constant(e.name) for e in (*study.vary, *study.sets))
    program = None
    if needs_program and not study.many:
        program = _check_program(files[0], dialects[0], nominal_cell)
    seen: set[str] = set()
    variables: list[Variable] = []
    fixed: list[Variable] = []
    for entry, is_set in [(e, False) for e in study.vary] + [(e, True) for e in study.sets]:
        if entry.name.lower() in seen:
            raise SpecError(f"{entry.where}: {entry.name} is given twice")
        seen.add(entry.name.lower())
        spec = (
            parse_value(entry.name, entry.spec, entry.where)
            if is_set
            else parse_spec(entry.name, entry.spec, entry.where)
        )
        (fixed if is_set else variables).append(_variable(entry, spec, cell, program, files[0]))
    sampled = _draws(study, variables)
    _validate_cell(variables, fixed, cell, sampled)
    bodies = [b.name for b in nominal_cell.bodies]
    arms = list(nominal_cell.arms)
    measures = tuple(parse_measure(m, bodies, arms) for m in study.measures if m not in ALWAYS)
    if len({m.field for m in measures}) != len(measures):
        raise BadInput("--measure: a field is measured twice")
    requirements = tuple(parse_requirement(r, bodies, arms) for r in study.requires)
    cases = _cases(study, files, dialects, cell, variables, fixed, sampled, measures, requirements)
    identity = _identity(study, files, cell, variables, fixed)
    return Plan(study, cell, tuple(variables), tuple(fixed), cases, measures, identity)


def _draws(study: Study, variables: list[Variable]) -> dict[int, tuple[float, ...]]:
    has_draws = any(v.spec.sampled for v in variables)
    if study.samples is not None:
        if study.samples < 1 or study.samples > MAX_RUNS:
            raise BadInput(f"--samples must be from 1 to {MAX_RUNS}, not {study.samples}")
        if not has_draws:
            raise BadInput("--samples draws from normal(…) or uniform(…): no --vary is a distribution")
    elif has_draws:
        name = next(v.spec.name for v in variables if v.spec.sampled)
        raise BadInput(f"--vary {name} is a distribution: say how many runs with --samples N")
    if study.seed < 0:
        raise BadInput(f"--seed must be 0 or more, not {study.seed}")
    return {
        i: draw(v.spec, study.samples or 0, study.seed, i) for i, v in enumerate(variables) if v.spec.sampled
    }


def _cases(
    study: Study,
    files: list[Path],
    dialects: list[str],
    cell: CellFile,
    variables: list[Variable],
    fixed: list[Variable],
    sampled: dict[int, tuple[float, ...]],
    measures: tuple[Measure, ...],
    requirements: tuple[Requirement, ...],
) -> tuple[Case, ...]:
    grid = [(i, v) for i, v in enumerate(variables) if not v.spec.sampled]
    points = list(itertools.product(*[v.spec.values for _, v in grid]))
    samples = study.samples or 1
    total = len(files) * len(points) * samples
    if total > MAX_RUNS:
        raise BadInput(f"the sweep has {total} runs; at most {MAX_RUNS}")
    cases: list[Case] = []
    for (path, given, dialect), point, s in itertools.product(
        zip(files, study.programs, dialects, strict=True), points, range(samples)
    ):
        values: dict[int, float] = {i: x for (i, _), x in zip(grid, point, strict=True)}
        values.update({i: draws[s] for i, draws in sampled.items()})
        chosen = [(variables[i], values[i]) for i in range(len(variables))] + [
            (v, v.spec.values[0]) for v in fixed
        ]
        shown = tuple((v.spec.column, v.spec.shown(x)) for v, x in chosen if v in variables)
        cell_values = tuple((v.target, x) for v, x in chosen if v.target is not None)
        constants = tuple((v.constant.name, x, v.constant.dim) for v, x in chosen if v.constant is not None)
        cases.append(
            Case(
                len(cases),
                str(path),
                given,
                None if dialect == "task" else dialect,
                cell,
                study.backend,
                study.max_sim_time,
                shown,
                cell_values,
                constants,
                measures,
                requirements,
                study.many,
            )
        )
    return tuple(cases)


def _digest(path: str | Path) -> str:
    try:
        return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]
    except OSError:
        return ""


def _identity(
    study: Study, files: list[Path], cell: CellFile, variables: list[Variable], fixed: list[Variable]
) -> dict[str, Any]:
    """What makes two sweeps the same one: the files (by content), the values, the options."""
    from robolang import __version__

    return {
        "robolang": __version__,
        "programs": [[given, _digest(p)] for given, p in zip(study.programs, files, strict=True)],
        "cell": [cell.name, _digest(cell.path)],
        "backend": study.backend,
        "vary": [v.spec.describe() for v in variables],
        "set": [v.spec.describe() for v in fixed],
        "samples": study.samples,
        "seed": study.seed if study.samples else None,
        "measure": list(study.measures),
        "require": list(study.requires),
        "max_sim_time": study.max_sim_time,
    }


__all__ = ["ConstantError", "Entry", "Plan", "Study", "Variable", "plan"]
