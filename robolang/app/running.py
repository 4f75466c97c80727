"""``run`` and ``replay`` as work: check-then-run, synthesise-then-run, the report on every path."""

from __future__ import annotations

import contextlib
import math
import signal
import tempfile
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

from robolang.app.errors import (
    EXIT_INTERNAL,
    EXIT_OK,
    EXIT_OUTPUT,
    EXIT_PROGRAM_ERROR,
    EXIT_RUN_FAILED,
    EXIT_USAGE,
    BadInput,
    OutputFailure,
)
from robolang.app.outputs import check_output, check_outputs, strict_json, write_output
from robolang.app.programs import DEFAULT_CELLS, check_for_run, with_robot
from robolang.diagnostics import Diagnostic
from robolang.runtime.executor import RunEvent, RunOptions, RunResult
from robolang.source import SourceFile

if TYPE_CHECKING:
    from robolang.ir import nodes as ir
    from robolang.task.synth import Synthesis
    from robolang.workcell.cell import Cell


class RunView(Protocol):
    """What the caller shows of a run: the CLI prints, a test may collect."""

    def diagnostics(self, diagnostics: Sequence[Diagnostic], sources: Mapping[str, SourceFile],
                    separate: bool = True) -> None:
        """Show diagnostics; ``separate``: set them apart from what follows (a check's, before a run)."""

    def event(self, event: RunEvent) -> None:
        """Show an event of the running program (PRINT, PROMPT, trace, monitor)."""

    def line(self, text: str) -> None:
        """Show a status line (the closing summary, a task's relations)."""


@dataclass(frozen=True)
class RunRequest:
    """What ``robolang run`` was asked to do (paths as given; ``camera`` yaw°, pitch°, distance m)."""

    file: str
    dialect: str | None = None
    cell: str | None = None
    robot: str | None = None
    backend: str = "bullet"
    without: tuple[str, ...] = ()
    options: RunOptions = field(default_factory=RunOptions)
    gui: bool = False
    report: str | None = None
    save: str | None = None
    snapshot: str | None = None
    video: str | None = None
    fps: float = 10.0
    trajectory: str | None = None
    camera: tuple[float, float, float] | None = None
    title: str | None = None  # how the closing line names the program (a task's synthesised AL)
    #: a cell already built (a sweep's varied cell): used instead of loading ``cell``, which then
    #: only names it in the report; ``robot`` and ``without`` still apply
    loaded_cell: Cell | None = None
    #: applied to the checked program before it runs (a sweep's ``--set`` of program constants)
    edit: Callable[[ir.Program], ir.Program] | None = None

    def outputs(self) -> dict[str, str | None]:
        """The output options and their files."""
        return {"snapshot": self.snapshot, "video": self.video, "save": self.save, "report": self.report,
                "trajectory": self.trajectory}


class ReportSink:
    """``--report``: written once on every path, a failure before the run included."""

    def __init__(self, path: str | None, program: str, backend: str, cell_name: str | None) -> None:
        self.path = path
        self.program = program
        self.backend = backend
        self.cell_name = cell_name
        self.written = False

    def write(self, doc: dict[str, object]) -> None:
        """Write ``doc`` (an OutputFailure if the file cannot be written)."""
        if self.path is None or self.written:
            return
        self.written = True
        write_output(self.path, strict_json(doc), "--report")

    def failed(self, status: str, message: str, code: int, diagnostics: Sequence[Diagnostic] = ()) -> None:
        """The report of a run that did not take place, or was cut short before it had a result."""
        from robolang.runtime.report import not_run_report

        with contextlib.suppress(OutputFailure):  # the failure itself is what the user must see
            self.write(not_run_report(self.program, self.backend, self.cell_name, status, message, code,
                                      [d.to_json() for d in diagnostics]))


def run_program(request: RunRequest, view: RunView,
                on_result: Callable[[RunResult], None] | None = None) -> int:
    """Check and run a program (or synthesise and run a task) and return the exit code.

    The report is written on every path. Raises BadInput / OutputFailure for the user's
    mistakes; a signal's KeyboardInterrupt ends the run with 130 or 143.
    """
    from robolang.runtime.errors import Interrupted

    dialect = request.dialect or Path(request.file).suffix.lower().lstrip(".")
    sink = ReportSink(request.report, request.title or request.file, request.backend,
                      request.cell or DEFAULT_CELLS.get(dialect))
    try:
        if request.report:
            check_output("report", request.report)  # first: every failure after it is reported
        if dialect == "task":
            return _run_task(request, view, sink, on_result)
        return _check_and_run(request, dialect, view, sink, on_result)
    except BadInput as exc:
        if not str(exc).startswith("--report"):
            sink.failed("error", str(exc), EXIT_USAGE)
        raise
    except KeyboardInterrupt as exc:  # SIGINT, or SIGTERM through the caller's handler, before a result
        signum = exc.signum if isinstance(exc, Interrupted) else signal.SIGINT
        name = signal.Signals(signum).name
        sink.failed("interrupted", f"interrupted by {name}", 128 + signum)
        view.line(f"{request.file}: interrupted by {name}")
        return 128 + signum
    except OutputFailure:
        raise
    except Exception:
        sink.failed("error", "internal error", EXIT_INTERNAL)
        raise


def _validate(request: RunRequest, dialect: str) -> None:
    if Path(request.file).is_dir():
        raise BadInput(f"cannot read {request.file}: it is a folder")
    if dialect not in ("al", "aml"):
        raise BadInput(
            f"{request.file}: cannot tell the language from the extension; use .al or .aml, or --dialect")
    if (request.snapshot or request.video) and request.backend != "bullet":
        raise BadInput("--snapshot and --video render the PyBullet scene: use --backend bullet")
    check_outputs(request.outputs())
    camera = request.camera
    if camera is not None and not (camera[2] > 0 and all(math.isfinite(v) for v in camera)):
        raise BadInput("--camera YAW PITCH DISTANCE: the distance (mm) must be positive")
    if request.options.max_sim_time <= 0:
        raise BadInput("--max-sim-time must be positive")
    if request.backend == "bullet":
        _check_physics_tick(request.options.tick_hz)
    elif not 1 <= request.options.tick_hz <= 10000:
        raise BadInput("--tick-hz must be between 1 and 10000")


def physics_hz() -> int:
    """The PyBullet backend's physics rate (steps per simulated second); imports PyBullet."""
    from robolang.backends import bullet

    return bullet.PHYSICS_HZ


def tick_divisors(rate: int) -> list[int]:
    """The control tick rates a physics rate of ``rate`` Hz is a whole number of steps of."""
    return [h for h in range(1, rate + 1) if rate % h == 0]


def _check_physics_tick(tick_hz: float) -> None:
    """On PyBullet a control tick is a whole number of physics steps: ``tick_hz`` divides the rate."""
    rate = physics_hz()
    accepted = tick_divisors(rate)
    if tick_hz not in accepted:  # 480.0, 7.0 and 2.5 are out; 120.0 == 120 is in
        raise BadInput(f"--tick-hz {tick_hz:g} does not divide the physics rate of {rate} Hz "
                       f"(--backend bullet): use one of {', '.join(map(str, accepted))}")


def load_run_cell(name: str | None, dialect: str, robot: str | None, without: Sequence[str] = (),
                  loaded: Cell | None = None) -> Cell:
    """The cell a run uses, by name or file (or the dialect's default); a bad cell is BadInput.

    ``loaded``: a cell already built, used instead of reading ``name``. ``robot`` replaces its
    first arm's model; ``without`` leaves bodies or holes out.
    """
    from robolang.kinematics.robot import RobotModelError, robot as robot_model
    from robolang.workcell.cell import CellError, load_cell

    try:
        if robot is not None:
            robot_model(robot)
        cell = loaded if loaded is not None else load_cell(name or DEFAULT_CELLS[dialect])
        if robot is not None:
            cell = with_robot(cell, robot)
        for body in without:
            known = {b.name for b in cell.bodies} | {f"{b.name}.hole" for b in cell.bodies if b.hole}
            if body.lower() not in known:
                raise BadInput(f"--without {body}: the cell '{cell.name}' has no such body or hole "
                               f"(it has: {', '.join(sorted(known)) or 'none'})")
            cell = cell.without(body.lower())
    except (CellError, RobotModelError) as exc:
        raise BadInput(str(exc)) from None
    return cell


def _check(request: RunRequest, dialect: str, cell: Cell) -> tuple[object, tuple[Diagnostic, ...],
                                                                     dict[str, SourceFile]]:
    try:
        return check_for_run(Path(request.file), dialect, request.robot, cell)
    except FileNotFoundError:
        raise BadInput(f"cannot read {request.file}: no such file") from None
    except UnicodeDecodeError as exc:
        raise BadInput(
            f"cannot read {request.file}: it is not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    except OSError as exc:
        raise BadInput(f"cannot read {request.file}: {exc.strerror or exc}") from None


def _check_and_run(request: RunRequest, dialect: str, view: RunView, sink: ReportSink,
                   on_result: Callable[[RunResult], None] | None) -> int:
    from robolang.ir import nodes as ir
    from robolang.runtime.report import report

    _validate(request, dialect)
    cell = load_run_cell(request.cell, dialect, request.robot, request.without, request.loaded_cell)
    sink.cell_name = cell.name
    program, diagnostics, sources = _check(request, dialect, cell)
    if diagnostics:
        view.diagnostics(diagnostics, sources)
    errors = [d for d in diagnostics if d.is_error]
    if errors or not isinstance(program, ir.Program):
        sink.failed("error", f"{len(errors)} error(s) before running", EXIT_PROGRAM_ERROR, diagnostics)
        view.line(f"{request.file}: {len(errors)} error{'s' if len(errors) != 1 else ''}; not run")
        return EXIT_PROGRAM_ERROR
    if request.edit is not None:
        program = request.edit(program)
    result = _execute(request, program, cell, view, sources, diagnostics, sink)
    report_failure: OutputFailure | None = None
    try:
        sink.write(report(result, sink.program, request.backend, cell.name))
    except OutputFailure as exc:
        report_failure = exc
    if on_result is not None:
        on_result(result)
    if result.diagnostics:
        view.diagnostics(result.diagnostics, sources, separate=False)
    view.line(closing_line(request.title or request.file, result))
    if report_failure is not None:
        raise report_failure
    return result.exit_code


def _execute(request: RunRequest, program: object, cell: Cell, view: RunView, sources: dict[str, SourceFile],
             diagnostics: tuple[Diagnostic, ...], sink: ReportSink) -> RunResult:
    from robolang.ir import nodes as ir
    from robolang.runtime.run import execute
    from robolang.workcell.cell import CellError

    assert isinstance(program, ir.Program)

    def path(value: str | None) -> Path | None:
        return Path(value) if value else None

    try:
        return execute(program, cell, request.backend, request.options, view.event, sources, gui=request.gui,
                       save=path(request.save), snapshot=path(request.snapshot), video=path(request.video),
                       fps=request.fps, trajectory=path(request.trajectory), camera=request.camera,
                       check_diagnostics=diagnostics)
    except CellError as exc:
        raise BadInput(str(exc)) from None
    except OSError as exc:  # a recording, picture or joint log that could not be written
        where = f" {exc.filename}" if exc.filename else ""
        message = f"cannot write{where}: {exc.strerror or exc}"
        sink.failed("error", message, EXIT_OUTPUT)
        raise OutputFailure(message) from None


def closing_line(title: str, result: RunResult) -> str:
    """The line that ends a run: how it ended, the simulated time and the statements executed."""
    summary = f"{result.sim_time:.3f} s simulated, {result.statements} statements"
    if result.status == "aborted":
        # the ABORT's own event: the arms' ``stop`` events (they brake to rest) come after it
        event = next((e for e in reversed(result.events) if e.kind == "abort"), None)
        where = f" at {event.file}:{event.line}" if event else ""
        return f"{title}: aborted{where}: {result.message} ({summary})"
    if result.status == "error":
        return f"{title}: run-time error ({summary})"
    if result.status == "interrupted":
        return f"{title}: {result.message} ({summary})"
    return f"{title}: ok ({summary})"


# ---- task files ------------------------------------------------------------------------------

def synthesize_file(path_text: str, cell_name: str | Cell | None, view: RunView) -> Synthesis | None:
    """Parse and synthesise a task file; its diagnostics go to ``view``; None if it has errors.

    ``cell_name``: a cell name or file, or a cell already built (None: the task's WORLD says).
    """
    from robolang.diagnostics import RobolangError
    from robolang.task.language import parse
    from robolang.task.synth import synthesize
    from robolang.workcell.cell import CellError, load_cell

    path = Path(path_text)
    try:
        source = SourceFile.read(path, path_text)
    except FileNotFoundError:
        raise BadInput(f"cannot read {path_text}: no such file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise BadInput(f"cannot read {path_text}: {getattr(exc, 'strerror', None) or exc}") from None
    try:
        if isinstance(cell_name, str):
            cell = load_cell(cell_name) if cell_name else None
        else:
            cell = cell_name  # a cell already built (a sweep's), or None: the task's WORLD
    except CellError as exc:
        raise BadInput(str(exc)) from None
    try:
        result = synthesize(parse(source), cell, path.parent)
    except RobolangError as exc:
        view.diagnostics(exc.diagnostics, {source.name: source}, separate=False)
        view.line(f"{path_text}: {len(exc.diagnostics)} error(s); nothing synthesised")
        return None
    if result.warnings:
        view.diagnostics(result.warnings, {source.name: source}, separate=False)
    return result


def _run_task(request: RunRequest, view: RunView, sink: ReportSink,
              on_result: Callable[[RunResult], None] | None = None) -> int:
    """A task file: synthesise, run the AL (its result to ``on_result``), check the goal relations."""
    from robolang.task.synth import verify

    synthesis = synthesize_file(request.file, request.loaded_cell or request.cell, view)
    if synthesis is None:
        sink.failed("error", "the task could not be synthesised", EXIT_PROGRAM_ERROR)
        return EXIT_PROGRAM_ERROR
    assert synthesis.cell is not None  # synthesis always settles on a cell
    sink.cell_name = synthesis.cell.name
    captured: list[RunResult] = []
    with tempfile.TemporaryDirectory(prefix="robolang-task-") as folder:
        program = Path(folder) / (Path(request.file).stem + ".al")
        program.write_text(synthesis.program, encoding="utf-8")
        inner = replace(request, file=str(program), cell=str(synthesis.cell.source), dialect="al",
                        title=f"{request.file} (its synthesised AL)",
                        loaded_cell=synthesis.cell if request.loaded_cell is not None else None)
        def keep(result: RunResult) -> None:
            captured.append(result)
            if on_result is not None:
                on_result(result)

        code = _check_and_run(inner, "al", view, sink, keep)
    if not captured or captured[0].status != "ok":
        return code
    checks = verify(synthesis, dict(captured[0].objects))
    bad = [(what, why) for what, why in checks if why is not None]
    view.line(f"{request.file}: {len(checks) - len(bad)} of {len(checks)} task relations hold at the end")
    for what, why in bad:
        view.line(f"  {what} does not: {why}")
    return EXIT_RUN_FAILED if bad else code


# ---- replay ----------------------------------------------------------------------------------

@dataclass(frozen=True)
class ReplayRequest:
    """What ``robolang replay`` was asked to do."""

    file: str
    cell: str = "default"
    backend: str = "bullet"
    save: str | None = None
    trajectory: str | None = None
    report: str | None = None


def replay_log(request: ReplayRequest, view: RunView) -> int:
    """Play a joint log back on the cell's arms; the report is written on every path."""
    from robolang.recording.trajectory_csv import TrajectoryError, read_trajectory
    from robolang.workcell.cell import CellError, load_cell

    sink = ReportSink(request.report, request.file, request.backend, request.cell)
    if request.report:
        check_output("report", request.report)
    try:
        check_outputs({"save": request.save, "trajectory": request.trajectory})
        try:
            cell = load_cell(request.cell)
        except CellError as exc:
            raise BadInput(str(exc)) from None
        sink.cell_name = cell.name
        log = read_trajectory(Path(request.file), cell)
    except TrajectoryError as exc:
        sink.failed("error", str(exc), EXIT_USAGE)
        raise BadInput(str(exc)) from None
    except BadInput as exc:
        sink.failed("error", str(exc), EXIT_USAGE)
        raise
    result = _replay(request, cell, log, sink)
    sink.write(_replay_report(result, request, cell.name))
    view.line(f"{request.file}: {result.events[0].text} ({result.sim_time:.3f} s simulated)")
    return EXIT_OK


def _replay(request: ReplayRequest, cell: Cell, log: object, sink: ReportSink) -> RunResult:
    from robolang.recording.pictures import Recorders
    from robolang.recording.protocol import Recorder
    from robolang.recording.trajectory_csv import CsvRecorder, JointLog, TrajectoryError
    from robolang.runtime.replay import replay
    from robolang.runtime.run import make_backend

    assert isinstance(log, JointLog)
    backend = make_backend(cell, request.backend)
    recorders: list[Recorder] = []
    try:
        if request.save:
            from robolang.recording.rerun_recorder import RerunRecorder

            recorders.append(RerunRecorder(Path(request.save), cell, Path(request.file).stem))
        if request.trajectory:
            recorders.append(CsvRecorder(Path(request.trajectory), cell))
        try:
            return replay(log, cell, backend, Path(request.file),
                          recorder=Recorders(*recorders) if recorders else None)
        except TrajectoryError as exc:
            sink.failed("error", str(exc), EXIT_USAGE)
            raise BadInput(str(exc)) from None
    finally:
        for r in recorders:
            r.close()
        backend.close()


def _replay_report(result: RunResult, request: ReplayRequest, cell_name: str) -> dict[str, object]:
    from robolang.runtime.report import report

    return report(result, request.file, request.backend, cell_name)
