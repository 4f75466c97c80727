"""Programs and their cells: check a file as a run would, the default cells, run a file (SI)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from robolang.diagnostics import Diagnostic
from robolang.ir import nodes as ir
from robolang.runtime.executor import RunOptions, RunResult
from robolang.runtime.run import execute
from robolang.source import SourceFile
from robolang.workcell.cell import Cell, load_cell

#: The cell each dialect runs in when none is given.
DEFAULT_CELLS = {"al": "default", "aml": "rs1"}


class ProgramErrors(ValueError):
    """The program has errors; ``diagnostics`` and ``sources`` say which (render them)."""

    def __init__(self, diagnostics: tuple[Diagnostic, ...], sources: dict[str, SourceFile]) -> None:
        errors = [d for d in diagnostics if d.is_error]
        super().__init__(f"{len(errors)} error(s), first: {errors[0].span}: {errors[0].message}")
        self.diagnostics = diagnostics
        self.sources = sources


def with_robot(cell: Cell, model: str) -> Cell:
    """The cell with its first arm's robot model replaced (its base and tool kept)."""
    from robolang.kinematics.robot import robot

    name, spec = next(iter(cell.arms.items()))
    placed = robot(model).with_base(spec.robot.base).with_tool(spec.robot.tool)
    start = spec.start if spec.start in placed.postures else "zero"
    park = spec.park if spec.park in placed.postures else "zero"
    arms = dict(cell.arms)
    arms[name] = replace(spec, robot=placed, start=start, park=park)
    return replace(cell, arms=arms)


def check_for_run(
    path: Path, dialect: str, robot: str | None, cell: Cell | None = None
) -> tuple[ir.Program | None, tuple[Diagnostic, ...], dict[str, SourceFile]]:
    """Check a file as ``run`` does: AML against ``robot``, the cell's named frames predeclared."""
    frames = tuple(cell.frames) if cell is not None else ()
    if dialect == "aml":
        from robolang import aml

        if robot is None and cell is not None:
            robot = next(iter(cell.arms.values())).robot.name
        checked = aml.check_file(path, robot=robot or aml.DEFAULT_ROBOT, frames=frames)
        return checked.program, checked.diagnostics, checked.sources
    from robolang.al import check_file

    al_checked = check_file(path, frames=frames)
    return al_checked.program, al_checked.diagnostics, al_checked.sources


def run_file(
    path: str | Path,
    cell: str | Cell | None = None,
    backend: str = "kinematic",
    options: RunOptions | None = None,
    dialect: str | None = None,
) -> RunResult:
    """Check and run a program file (SI results); raises :class:`ProgramErrors` if it has errors.

    ``cell`` is a shipped cell name, a cell file, or a :class:`Cell` (default: ``default``
    for AL, ``rs1`` for AML).
    """
    p = Path(path)
    lang = dialect or p.suffix.lower().lstrip(".")
    if lang not in ("al", "aml"):
        raise ValueError(f"{p}: cannot tell the language from the extension; pass dialect='al' or 'aml'")
    the_cell = cell if isinstance(cell, Cell) else load_cell(cell or DEFAULT_CELLS[lang])
    program, diagnostics, sources = check_for_run(p, lang, None, the_cell)
    if program is None or any(d.is_error for d in diagnostics):
        raise ProgramErrors(diagnostics, sources)
    return execute(program, the_cell, backend, options, None, sources)
