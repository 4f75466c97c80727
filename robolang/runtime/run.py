"""Check and run a program file: pick the cell and backend, execute, return the result."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

from robolang.backends.kinematic import KinematicBackend
from robolang.backends.protocol import Backend
from robolang.diagnostics import Diagnostic
from robolang.ir import nodes as ir
from robolang.recording.protocol import Recorder
from robolang.runtime.executor import Executor, RunEvent, RunOptions, RunResult
from robolang.source import SourceFile
from robolang.workcell.cell import Cell, load_cell

#: The cell each dialect runs in when none is given.
DEFAULT_CELLS = {"al": "default", "aml": "rs1"}
BACKENDS = ("bullet", "kinematic")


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


def execute(
    program: ir.Program,
    cell: Cell,
    backend: str = "kinematic",
    options: RunOptions | None = None,
    on_event: Callable[[RunEvent], None] | None = None,
    sources: dict[str, SourceFile] | None = None,
    gui: bool = False,
    save: Path | None = None,
    snapshot: Path | None = None,
    video: Path | None = None,
    fps: float = 10.0,
    trajectory: Path | None = None,
    camera: tuple[float, float, float] | None = None,
    check_diagnostics: tuple[Diagnostic, ...] = (),
) -> RunResult:
    """Run a checked program in ``cell`` on the named backend; the backend is always closed.

    ``save`` writes a rerun recording of the run there (with ``check_diagnostics``, the check's
    warnings); ``snapshot`` a PNG of the final scene and ``video`` a GIF of the run at ``fps``
    (both need the PyBullet backend; ``camera`` is yaw, pitch in degrees and distance in m,
    aimed at the cell's centre); ``trajectory`` the joint log. All are written however the run
    ends.
    """
    if (snapshot is not None or video is not None) and backend != "bullet":
        raise ValueError("pictures (snapshot, video) need the PyBullet backend")
    world = make_backend(cell, backend, gui)
    recorder: Recorder | None = None
    parts: list[Recorder] = []
    view: Any = None
    try:
        if save is not None:
            from robolang.recording.rerun_recorder import RerunRecorder

            name = Path(program.files[0]).stem if program.files else "program"
            parts.append(RerunRecorder(save, cell, name))
        if camera is not None and (video is not None or snapshot is not None):
            default = world.default_camera()  # type: ignore[attr-defined]
            view = replace(default, yaw=camera[0], pitch=camera[1], distance=camera[2])
        if video is not None:
            from robolang.recording.pictures import VideoRecorder

            parts.append(VideoRecorder(world, video, fps, camera=view))  # type: ignore[arg-type]
        if trajectory is not None:
            from robolang.recording.trajectory_csv import CsvRecorder

            parts.append(CsvRecorder(trajectory, cell))
        if parts:
            from robolang.recording.pictures import Recorders

            recorder = parts[0] if len(parts) == 1 else Recorders(*parts)
            for d in check_diagnostics:
                recorder.event(RunEvent(0.0, d.span.file, d.span.line, d.severity.value,
                                        f"{d.code}: {d.message}"))
        return Executor(program, world, cell, options, on_event, dict(sources or {}), recorder).run()
    finally:
        try:
            if snapshot is not None:
                from robolang.recording.pictures import save_png

                save_png(snapshot, world.render(640, 480, view))  # type: ignore[attr-defined]
        finally:
            try:
                if parts:
                    from robolang.recording.pictures import Recorders

                    Recorders(*parts).close()  # every one of them, even if another fails
            finally:
                world.close()


class ProgramErrors(ValueError):
    """The program has errors; ``diagnostics`` and ``sources`` say which (render them)."""

    def __init__(self, diagnostics: tuple[Diagnostic, ...], sources: dict[str, SourceFile]) -> None:
        errors = [d for d in diagnostics if d.is_error]
        super().__init__(f"{len(errors)} error(s), first: {errors[0].span}: {errors[0].message}")
        self.diagnostics = diagnostics
        self.sources = sources


def make_backend(cell: Cell, backend: str, gui: bool = False) -> Backend:
    """A backend instance for ``cell`` by name."""
    if backend == "kinematic":
        return KinematicBackend(cell)
    if backend == "bullet":
        from robolang.backends.bullet import BulletBackend

        return BulletBackend(cell, gui=gui)
    raise ValueError(f"unknown backend {backend!r} (available: {', '.join(BACKENDS)})")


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
