"""Command-line interface: ``robolang check | robots | fk | ik | urdf …``; the only module that prints.

Numbers on the command line are the seed's convention: degrees and millimetres in and out
(prismatic joints in millimetres). Exit codes: 0 success, 1 the program has errors
(``check``), 2 bad arguments or an unreadable file (one-line message, never a traceback),
3 no IK solution or a run-time error, 70 internal error, 74 an output file that could not be
written, 130/143 SIGINT/SIGTERM.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import os
import sys
import time
import traceback
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, NoReturn

from robolang import __version__

if TYPE_CHECKING:
    from robolang.kinematics.robot import Robot
    from robolang.spatial.types import FloatArray

EXIT_OK = 0
EXIT_PROGRAM_ERROR = 1
EXIT_USAGE = 2
EXIT_NO_SOLUTION = 3
EXIT_INTERNAL = 70
EXIT_OUTPUT = 74  # sysexits' EX_IOERR: an output file could not be written (disk full, permissions)


class UsageError(Exception):
    """A bad argument or input file; the message is printed as one line, exit 2."""


class OutputError(Exception):
    """An output file could not be written (disk full, no permission); one line, exit 74."""


def write_output(path: str, text: str, option: str | None = None) -> None:
    """Write a text output file; a failure removes what was half written and is an OutputError."""
    from pathlib import Path

    target = Path(path)
    try:
        target.write_text(text, encoding="utf-8")
    except OSError as exc:
        with contextlib.suppress(OSError):
            if target.is_file():
                target.unlink()
        what = f"{option} {path}" if option else path
        raise OutputError(f"cannot write {what}: {exc.strerror or exc}") from None


def strict_json(doc: object) -> str:
    """``doc`` as strict JSON (RFC 8259: no NaN or Infinity, which strict readers reject)."""
    return json.dumps(doc, indent=2, ensure_ascii=False, allow_nan=False) + "\n"


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        raise UsageError(f"{message} (see '{self.prog} --help')")


def _number(text: str, what: str) -> float:
    try:
        value = float(text.replace("−", "-"))
    except ValueError:
        raise UsageError(f"{what}: {text!r} is not a number") from None
    if not math.isfinite(value):
        raise UsageError(f"{what}: {text!r} is not a finite number")
    return value


def _positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value) or value <= 0:
        raise argparse.ArgumentTypeError(f"must be a positive number, not {text}")
    return value


def _load_robot(name: str) -> Robot:
    from robolang.kinematics.robot import RobotModelError, robot

    try:
        return robot(name)
    except RobotModelError as exc:
        raise UsageError(str(exc)) from None


def _fmt_value(v: float, unit: str) -> str:
    return f"{v:g} {unit}"


def _joint_values(robot: Robot, texts: Sequence[str], allow_out_of_range: bool) -> FloatArray:
    if len(texts) != robot.dof:
        raise UsageError(
            f"{robot.name} has {robot.dof} joints ({robot.joint_types}), got {len(texts)} value"
            f"{'' if len(texts) == 1 else 's'}"
        )
    shown = [_number(t, f"Q{i + 1}") for i, t in enumerate(texts)]
    q = robot.from_display(shown)
    for v in robot.limit_violations(q):
        joint = robot.joints[v.index]
        scale, unit = joint.display_scale, joint.unit
        message = (
            f"joint {v.index + 1} ({joint.name}) = {_fmt_value(shown[v.index], unit)} is outside "
            f"its range {v.lower * scale:g} … {v.upper * scale:g} {unit}"
        )
        if not allow_out_of_range:
            raise UsageError(message + " (use --allow-out-of-range to compute anyway)")
        _warn(message)
    return q


def _warn(message: str) -> None:
    print(f"robolang: warning: {message}", file=sys.stderr)


def _clean(x: float, digits: int = 9) -> float:
    r = round(float(x), digits)
    return 0.0 if r == 0 else r


def _matrix_mm(t: FloatArray) -> list[list[float]]:
    import numpy as np

    out = np.array(t, dtype=float)
    out[:3, 3] *= 1000.0
    return [[_clean(v) for v in row] for row in out]


def _matrix_text(t: FloatArray) -> str:
    m = _matrix_mm(t)
    return "\n".join(
        f"  [{row[0]:10.6f} {row[1]:10.6f} {row[2]:10.6f} {row[3]:12.4f} ]" for row in m
    )


# ------------------------------------------------------------------------------ commands


def _cmd_robots(args: argparse.Namespace) -> int:
    from robolang.kinematics.robot import available_robots, robot

    models = [robot(n) for n in available_robots()]
    if args.json:
        print(json.dumps([
            {"name": r.name, "title": r.title, "dof": r.dof, "joint_types": r.joint_types,
             "postures": sorted(r.postures), "ik": r.ik_solver}
            for r in models
        ], indent=2))
        return EXIT_OK
    print(f"{'name':<12} {'dof':>3}  {'joints':<7} description")
    for r in models:
        print(f"{r.name:<12} {r.dof:>3}  {r.joint_types:<7} {r.title}")
    return EXIT_OK


def _cmd_fk(args: argparse.Namespace) -> int:
    robot = _load_robot(args.robot)
    q = _joint_values(robot, args.q, args.allow_out_of_range)
    shown = robot.to_display(q)
    if args.frames:
        frames = robot.fk_all(q)
        labelled = [(f"0T{i}", t) for i, t in enumerate(frames[1 : robot.dof + 1], start=1)]
        if robot.tool_or_none() is not None:
            labelled.append(("0Ttool", frames[-1]))
    else:
        labelled = [(f"0T{robot.dof}", robot.fk(q))]
    if args.json:
        doc: dict[str, object] = {
            "robot": robot.name,
            "q": [_clean(v) for v in shown],
            "joint_units": [j.unit for j in robot.joints],
            "T": _matrix_mm(labelled[-1][1] if not args.frames else robot.fk(q)),
            "length_unit": "mm",
        }
        if args.frames:
            doc["frames"] = {label: _matrix_mm(t) for label, t in labelled}
        print(json.dumps(doc, indent=2))
        return EXIT_OK
    values = " ".join(f"{v:g}" for v in shown)
    print(f"{robot.name}  q = ({values})  [{', '.join(j.unit for j in robot.joints)}]")
    for label, t in labelled:
        print(f"{label}  (n s a p; p in mm)")
        print(_matrix_text(t))
    return EXIT_OK


def _cmd_urdf(args: argparse.Namespace) -> int:
    robot = _load_robot(args.robot)
    text = robot.urdf()
    if args.output is None:
        sys.stdout.write(text)
        return EXIT_OK
    write_output(args.output, text, "--output")
    print(f"wrote {args.output}", file=sys.stderr)
    return EXIT_OK


def _target_from_args(args: argparse.Namespace) -> FloatArray:
    import numpy as np

    from robolang.spatial.homogeneous import homogeneous
    from robolang.spatial.representations import euler_zyz_to_rot, rpy_to_rot
    from robolang.spatial.validate import require_rigid_transform

    if args.matrix is not None:
        values = [_number(t, f"--matrix value {i + 1}") for i, t in enumerate(args.matrix)]
        t = np.array(values).reshape(4, 4)
        t[:3, 3] /= 1000.0
        _bounded_position(t[:3, 3], "--matrix")
        try:
            return require_rigid_transform(t)
        except ValueError as exc:
            raise UsageError(f"--matrix: {exc}") from None
    spec = args.pose if args.pose is not None else args.euler
    flag = "--pose" if args.pose is not None else "--euler"
    x, y, z, a, b, c = (_number(t, f"{flag} value {i + 1}") for i, t in enumerate(spec))
    angles = (math.radians(a), math.radians(b), math.radians(c))
    rot = rpy_to_rot(*angles) if args.pose is not None else euler_zyz_to_rot(*angles)
    _bounded_position((x / 1000.0, y / 1000.0, z / 1000.0), flag)
    if max(abs(a), abs(b), abs(c)) > _MAX_ANGLE_DEG:
        raise UsageError(f"{flag}: angles must be within ±{_MAX_ANGLE_DEG:g} deg")
    return homogeneous(rot, (x / 1000.0, y / 1000.0, z / 1000.0))


#: The farthest target position ``ik`` takes (m): far beyond any arm, well inside float range.
_MAX_POSITION_M = 1e6
#: The largest angle ``ik --pose/--euler`` takes (deg); beyond it a double cannot hold a fraction of a degree.
_MAX_ANGLE_DEG = 1e9


def _bounded_position(p: Sequence[float] | FloatArray, flag: str) -> None:
    if max(abs(float(v)) for v in p) > _MAX_POSITION_M:
        raise UsageError(f"{flag}: the position must be within ±{_MAX_POSITION_M * 1000:g} mm")


def _config_json(cfg: object) -> dict[str, str | None]:
    return {
        key: (None if getattr(cfg, key) is None else getattr(cfg, key).value)
        for key in ("arm", "elbow", "wrist")
    }


def _cmd_ik(args: argparse.Namespace) -> int:
    import numpy as np

    from robolang.kinematics.ik import ArmConfig, IKStatus

    robot = _load_robot(args.robot)
    target = _target_from_args(args)
    config = None
    if args.config is not None:
        try:
            config = ArmConfig.parse(args.config)
        except ValueError as exc:
            raise UsageError(f"--config: {exc}") from None
    near = None
    if args.near is not None:
        near = _joint_values(robot, args.near, allow_out_of_range=True)
    try:
        result = robot.ik(target, config=config, near=near, position_only=args.position_only)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    chosen = result.q
    listed: list[tuple[FloatArray, object, bool]] = []
    if args.all:
        listed = [(s.q, s.config, s.within_limits) for s in result.solutions]
    elif chosen is not None:
        listed = [(chosen, result.config, True)]
    has_solution = chosen is not None
    if args.json:
        doc = {
            "robot": robot.name,
            "status": result.status.value,
            "message": result.message,
            "solutions": [
                {"q": [_clean(v) for v in robot.to_display(q)], "config": _config_json(cfg),
                 "within_limits": bool(inside),
                 "chosen": chosen is not None and bool(np.allclose(q, chosen))}
                for q, cfg, inside in listed
            ],
            "joint_units": [j.unit for j in robot.joints],
            "angle_unit": "deg",
            "length_unit": "mm",
        }
        print(json.dumps(doc, indent=2))
    else:
        status = result.status.value + (f": {result.message}" if result.message else "")
        print(f"{robot.name}  {status}")
        units = ", ".join(j.unit for j in robot.joints)
        for q, cfg, inside in listed:
            mark = "*" if chosen is not None and np.allclose(q, chosen) else " "
            values = " ".join(f"{v:9.4f}" for v in robot.to_display(q))
            limits = "" if inside else "  (outside the joint limits)"
            print(f" {mark} q = ({values})  [{units}]  {cfg}{limits}")
    if result.status is IKStatus.NOT_CONVERGED or not has_solution:
        return EXIT_NO_SOLUTION
    return EXIT_OK


# ------------------------------------------------------------------------------ check


def _cmd_check(args: argparse.Namespace) -> int:
    from pathlib import Path

    from robolang.diagnostics import render_all

    worst = EXIT_OK
    everything: list[dict[str, object]] = []
    if args.robot is not None:
        _load_robot(args.robot)  # an unknown model is a usage error before any file is read

    def unusable(message: str) -> None:
        nonlocal worst
        print(f"robolang: error: {message}", file=sys.stderr)
        worst = EXIT_USAGE

    for name in args.files:
        path = Path(name)
        dialect = args.dialect or path.suffix.lower().lstrip(".")
        if path.is_dir():
            unusable(f"cannot read {name}: it is a folder")
            continue
        if dialect not in ("al", "aml"):
            unusable(f"{name}: cannot tell the language from the extension; use .al or .aml, or --dialect")
            continue
        try:
            if dialect == "aml":
                from robolang import aml

                checked = aml.check_file(path, robot=args.robot or aml.DEFAULT_ROBOT, strict=args.strict)
            else:
                from robolang.al import check_file

                checked = check_file(path, strict=args.strict, allow_outside=args.allow_outside)
        except FileNotFoundError:
            unusable(f"cannot read {name}: no such file")
            continue
        except UnicodeDecodeError as exc:
            unusable(f"cannot read {name}: it is not UTF-8 text ({exc.reason} at byte {exc.start})")
            continue
        except OSError as exc:
            unusable(f"cannot read {name}: {exc.strerror or exc}")
            continue
        errors = sum(d.is_error for d in checked.diagnostics)
        warnings = len(checked.diagnostics) - errors
        if args.json:
            everything.extend(d.to_json() for d in checked.diagnostics)
        elif checked.diagnostics:
            print(render_all(checked.diagnostics, checked.sources), file=sys.stderr)
            print(file=sys.stderr)
        if args.ir and checked.program is not None and not args.json:
            from robolang.ir.format import format_program

            print(format_program(checked.program), end="", flush=True)
        if not args.json:
            status = "ok" if not errors else f"{errors} error{'s' if errors != 1 else ''}"
            extra = f", {warnings} warning{'s' if warnings != 1 else ''}" if warnings else ""
            print(f"{name}: {status}{extra}", file=sys.stderr)
        if errors and worst == EXIT_OK:
            worst = EXIT_PROGRAM_ERROR
    if args.json:
        print(json.dumps(everything, indent=2, ensure_ascii=False))
    return worst


# ------------------------------------------------------------------------------ run


_OUTPUTS = (("snapshot", ".png"), ("video", ".gif"), ("save", ".rrd"), ("report", ".json"),
            ("trajectory", ".csv"))


def _check_outputs(args: argparse.Namespace) -> None:
    """Every output file option names a file of its kind that can be written (tried at once)."""
    from pathlib import Path

    for name, suffix in _OUTPUTS:
        value = getattr(args, name, None)
        if not value:
            continue
        option = f"--{name}"
        if not value.lower().endswith(suffix):
            raise UsageError(f"{option} writes a {suffix} file, not {value}")
        target = Path(value)
        folder = target.resolve().parent
        if not folder.is_dir():
            raise UsageError(f"{option} {value}: the folder {folder} does not exist")
        if target.is_dir():
            raise UsageError(f"{option} {value}: it is a folder")
        existed = target.exists()
        try:
            with target.open("ab"):
                pass
        except OSError as exc:
            raise UsageError(f"{option} {value}: cannot write there ({exc.strerror or exc})") from None
        if not existed:
            with contextlib.suppress(OSError):
                target.unlink()


def _operator_line(_prompt: str) -> str:
    """The operator's answer to a PROMPT, read from the terminal (empty at end of input)."""
    try:
        return input()
    except EOFError:
        return ""


def _gui_wanted(args: argparse.Namespace) -> bool:
    """--gui with the PyBullet backend where there is a display (else a note, and headless)."""
    if not args.gui:
        return False
    if os.environ.get("DISPLAY") or sys.platform in ("darwin", "win32"):
        return bool(args.backend == "bullet")
    print("robolang: no display here; running headless", file=sys.stderr)
    return False


class _RunReport:
    """``run --report``: written once on every path, a failure before the run included."""

    def __init__(self, args: argparse.Namespace, cell_name: str | None) -> None:
        self.path: str | None = args.report
        self.program: str = getattr(args, "shown_as", None) or args.file
        self.backend: str = args.backend
        self.cell_name = cell_name
        self.written = False

    def write(self, doc: dict[str, object]) -> None:
        """Write ``doc`` (an OutputError if the file cannot be written)."""
        if self.path is None or self.written:
            return
        self.written = True
        write_output(self.path, strict_json(doc), "--report")

    def failed(self, status: str, message: str, code: int,
               diagnostics: Sequence[dict[str, object]] = ()) -> None:
        """The report of a run that did not take place (or was cut short before it had a result)."""
        from robolang.runtime.report import not_run_report

        with contextlib.suppress(OutputError):  # the failure itself is what the user must see
            self.write(not_run_report(self.program, self.backend, self.cell_name, status, message, code,
                                      list(diagnostics)))


def _cmd_run(args: argparse.Namespace, on_result: Any = None) -> int:
    """``robolang run``: check, run, report — the report is written however the command ends."""
    import signal

    from robolang.runtime.errors import Interrupted
    from robolang.runtime.run import DEFAULT_CELLS

    dialect = args.dialect or os.path.splitext(args.file)[1].lower().lstrip(".")
    sink = _RunReport(args, args.cell or DEFAULT_CELLS.get(dialect))

    def terminate(signum: int, _frame: object) -> None:
        raise Interrupted(signum)

    previous = signal.signal(signal.SIGTERM, terminate)
    try:
        return _run_program(args, dialect, sink, on_result)
    except UsageError as exc:
        if not str(exc).startswith("--report"):
            sink.failed("error", str(exc), EXIT_USAGE)
        raise
    except KeyboardInterrupt as exc:  # SIGINT, or SIGTERM through the handler above, before a result
        signum = exc.signum if isinstance(exc, Interrupted) else signal.SIGINT
        sink.failed("interrupted", f"interrupted by {signal.Signals(signum).name}", 128 + signum)
        print(f"{args.file}: interrupted by {signal.Signals(signum).name}", file=sys.stderr)
        return 128 + signum
    except OutputError:
        raise
    except Exception:
        sink.failed("error", "internal error", EXIT_INTERNAL)
        raise
    finally:
        signal.signal(signal.SIGTERM, previous)


def _run_program(args: argparse.Namespace, dialect: str, sink: _RunReport, on_result: Any) -> int:
    from pathlib import Path

    from robolang.diagnostics import render_all
    from robolang.runtime.executor import RunEvent, RunOptions, RunResult
    from robolang.runtime.report import report
    from robolang.runtime.run import DEFAULT_CELLS, check_for_run, execute, with_robot
    from robolang.source import Span
    from robolang.workcell.cell import CellError, load_cell

    path = Path(args.file)
    if args.report:
        _check_outputs(argparse.Namespace(report=args.report))  # first: every failure after it is reported
    if path.is_dir():
        raise UsageError(f"cannot read {args.file}: it is a folder")
    if dialect == "task" and not getattr(args, "shown_as", None):
        return _run_task(args, sink)
    if dialect not in ("al", "aml"):
        raise UsageError(
            f"{args.file}: cannot tell the language from the extension; use .al or .aml, or --dialect")
    if (args.snapshot or args.video) and args.backend != "bullet":
        raise UsageError("--snapshot and --video render the PyBullet scene: use --backend bullet")
    _check_outputs(args)
    if args.camera is not None and not (args.camera[2] > 0 and all(math.isfinite(v) for v in args.camera)):
        raise UsageError("--camera YAW PITCH DISTANCE: the distance (mm) must be positive")
    if args.max_sim_time <= 0:
        raise UsageError("--max-sim-time must be positive")
    if not 1 <= args.tick_hz <= 10000:
        raise UsageError("--tick-hz must be between 1 and 10000")
    if args.robot is not None:
        _load_robot(args.robot)
    try:
        cell = load_cell(args.cell or DEFAULT_CELLS[dialect])
        if args.robot is not None:
            cell = with_robot(cell, args.robot)
        for name in args.without or ():
            known = {b.name for b in cell.bodies} | {f"{b.name}.hole" for b in cell.bodies if b.hole}
            if name.lower() not in known:
                raise UsageError(f"--without {name}: the cell '{cell.name}' has no such body or hole "
                                 f"(it has: {', '.join(sorted(known)) or 'none'})")
            cell = cell.without(name.lower())
    except CellError as exc:
        raise UsageError(str(exc)) from None
    sink.cell_name = cell.name
    try:
        program, diagnostics, sources = check_for_run(path, dialect, args.robot, cell)
    except FileNotFoundError:
        raise UsageError(f"cannot read {args.file}: no such file") from None
    except UnicodeDecodeError as exc:
        raise UsageError(
            f"cannot read {args.file}: it is not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    except OSError as exc:
        raise UsageError(f"cannot read {args.file}: {exc.strerror or exc}") from None
    if diagnostics:
        print(render_all(diagnostics, sources), file=sys.stderr)
        print(file=sys.stderr)
    errors = [d for d in diagnostics if d.is_error]
    if errors or program is None:
        sink.failed("error", f"{len(errors)} error(s) before running", EXIT_PROGRAM_ERROR,
                    [d.to_json() for d in diagnostics])
        print(f"{args.file}: {len(errors)} error{'s' if len(errors) != 1 else ''}; not run", file=sys.stderr)
        return EXIT_PROGRAM_ERROR

    def show(event: RunEvent) -> None:
        if event.kind == "print":
            print(event.text, flush=True)
        elif event.kind == "prompt":
            print(event.text, flush=True)
        elif event.kind == "trace" and args.trace:
            print(f"{event.t_s:9.3f} s  {event.file}:{event.line}  {event.text}", flush=True)
        elif event.kind == "monitor" and args.trace:
            print(f"{event.t_s:9.3f} s  {event.file}:{event.line}  ** {event.text}", flush=True)

    # PROMPT reads the operator's line when a terminal is attached and no --answer was given
    interactive = sys.stdin.isatty() and not args.answer
    started = time.monotonic()
    shown = [False]

    def progress(t: float, span: Span) -> None:
        wall = time.monotonic() - started
        if wall < 2.0:
            return
        line = f"  {t:8.1f} s  {span.file}:{span.line}  ({t / wall:.0f}x real time)"
        print("\r" + line[:100].ljust(100), end="", file=sys.stderr, flush=True)
        shown[0] = True

    # the progress line: long runs on a terminal only, never with --quiet or --trace
    live = sys.stderr.isatty() and not args.quiet and not args.trace
    options = RunOptions(tick_hz=args.tick_hz, max_sim_time=args.max_sim_time, trace=args.trace,
                         answers=tuple(args.answer or ()), read_line=_operator_line if interactive else None,
                         progress=progress if live else None)
    gui = _gui_wanted(args)
    try:
        save = Path(args.save) if args.save else None
        result: RunResult = execute(
            program, cell, args.backend, options, show, sources, gui=gui, save=save,
            snapshot=Path(args.snapshot) if args.snapshot else None,
            video=Path(args.video) if args.video else None, fps=args.fps,
            trajectory=Path(args.trajectory) if args.trajectory else None,
            camera=(args.camera[0], args.camera[1], args.camera[2] / 1000) if args.camera else None,
            check_diagnostics=tuple(diagnostics))
    except CellError as exc:
        raise UsageError(str(exc)) from None
    except OSError as exc:  # a recording, picture or joint log that could not be written
        where = f" {exc.filename}" if exc.filename else ""
        message = f"cannot write{where}: {exc.strerror or exc}"
        sink.failed("error", message, EXIT_OUTPUT)
        raise OutputError(message) from None
    if shown[0]:
        print("\r" + " " * 100 + "\r", end="", file=sys.stderr, flush=True)
    report_failure: OutputError | None = None
    try:
        sink.write(report(result, sink.program, args.backend, cell.name))
    except OutputError as exc:
        report_failure = exc
    if on_result is not None:
        on_result(result)
    if result.diagnostics:
        print(render_all(result.diagnostics, sources), file=sys.stderr)
    summary = f"{result.sim_time:.3f} s simulated, {result.statements} statements"
    title = getattr(args, "shown_as", None) or args.file  # a task's synthesised program: the task
    if result.status == "aborted":
        event = result.events[-1] if result.events else None
        where = f" at {event.file}:{event.line}" if event else ""
        print(f"{title}: aborted{where}: {result.message} ({summary})", file=sys.stderr)
    elif result.status == "error":
        print(f"{title}: run-time error ({summary})", file=sys.stderr)
    elif result.status == "interrupted":
        print(f"{title}: {result.message} ({summary})", file=sys.stderr)
    else:
        print(f"{title}: ok ({summary})", file=sys.stderr)
    if report_failure is not None:
        raise report_failure
    return result.exit_code


def _cmd_repl(args: argparse.Namespace) -> int:
    import signal
    from pathlib import Path

    from robolang.repl.app import is_terminal, jog_mode, run_interactive, run_piped, stdin_lines
    from robolang.repl.core import Repl
    from robolang.runtime.errors import Interrupted
    from robolang.runtime.executor import RunOptions
    from robolang.runtime.run import DEFAULT_CELLS, with_robot
    from robolang.session.session import Session, SessionError
    from robolang.workcell.cell import CellError, load_cell

    interactive = is_terminal(sys.stdin) and not args.script
    if args.pace is not None and args.pace < 0:
        raise UsageError("--pace must be 0 (as fast as possible) or positive")
    pace = args.pace if args.pace is not None else (1.0 if interactive else 0.0)
    if args.robot is not None:
        _load_robot(args.robot)
    try:
        cell = load_cell(args.cell or DEFAULT_CELLS[args.dialect])
        if args.robot is not None:
            cell = with_robot(cell, args.robot)
    except CellError as exc:
        raise UsageError(str(exc)) from None
    gui = _gui_wanted(args)

    def write(text: str) -> None:
        print(text, flush=True)

    holder: list[Repl] = []

    def guide(arm: str, joints: tuple[int, ...]) -> None:  # AML GUIDE: jog those joints, Enter confirms
        session = holder[0].session
        previous = session.arm
        session.arm = arm
        session.guide_joints(joints)
        try:
            jog_mode(session)
        finally:
            session.guide_joints(())
            session.arm = previous

    options = RunOptions(pace=pace, answers=tuple(args.answer or ()), max_sim_time=args.max_sim_time,
                         read_line=_operator_line if interactive and not args.answer else None,
                         guide=guide if interactive else None)
    try:
        session = Session(args.dialect, cell, args.backend, gui, options,
                          on_event=lambda ev: holder[0].on_event(ev))
    except SessionError as exc:
        raise UsageError(str(exc)) from None
    repl = Repl(session, write, jog_mode if interactive else None)
    holder.append(repl)

    def terminate(signum: int, _frame: object) -> None:
        raise Interrupted(signum)

    previous = signal.signal(signal.SIGTERM, terminate)
    try:
        if args.record:
            try:
                session.record(Path(args.record))
            except SessionError as exc:
                raise UsageError(str(exc)) from None
        if args.script:
            path = Path(args.script)
            try:
                text = path.read_text(encoding="utf-8-sig")
            except (OSError, UnicodeDecodeError) as exc:
                why = getattr(exc, "strerror", None) or exc
                raise UsageError(f"cannot read {args.script}: {why}") from None
            return run_piped(repl, text.splitlines(keepends=True), args.script, args.keep_going)
        if interactive:
            write(f"robolang {__version__} REPL: {args.dialect.upper()} in the cell '{cell.name}' "
                  f"({args.backend}); :help for help, Ctrl-D to leave")
            return run_interactive(repl)
        return run_piped(repl, stdin_lines(), keep_going=args.keep_going)
    except Interrupted as exc:
        return 128 + exc.signum
    finally:
        signal.signal(signal.SIGTERM, previous)
        session.close()


def _cmd_model(args: argparse.Namespace) -> int:
    from pathlib import Path

    from robolang.diagnostics import RobolangError, render_all
    from robolang.source import SourceFile
    from robolang.world.brep import brep
    from robolang.world.gdp import build
    from robolang.world.solids import obj_text

    path = Path(args.file)
    if path.is_dir():
        raise UsageError(f"cannot read {args.file}: it is a folder")
    try:
        source = SourceFile.read(path, args.file)
    except FileNotFoundError:
        raise UsageError(f"cannot read {args.file}: no such file") from None
    except UnicodeDecodeError as exc:
        raise UsageError(f"cannot read {args.file}: it is not UTF-8 text ({exc.reason})") from None
    except OSError as exc:
        raise UsageError(f"cannot read {args.file}: {exc.strerror or exc}") from None
    if args.obj is not None and not Path(args.obj).is_dir():
        raise UsageError(f"--obj {args.obj}: no such folder")
    try:
        model = build(source)
    except RobolangError as exc:
        print(render_all(exc.diagnostics, {source.name: source}), file=sys.stderr)
        print(f"{args.file}: {len(exc.diagnostics)} error; no model", file=sys.stderr)
        return EXIT_PROGRAM_ERROR
    doc: dict[str, Any] = {"file": args.file, "length_unit": "mm", "solids": []}
    lines = []
    for name, solid in model.solids.items():
        rep = brep(solid, name)
        lo, hi = (v * 1000 for v in solid.bounds())
        entry: dict[str, Any] = {
            "name": name, "volume_mm3": round(solid.volume * 1e9, 4),
            "surface_area_mm2": round(solid.surface_area * 1e6, 4),
            "bounds_mm": [[round(float(v), 4) for v in lo], [round(float(v), 4) for v in hi]],
            "faces": len(rep.faces), "edges": len(rep.edges), "vertices": len(rep.vertices),
        }
        lines.append(f"<<{name}>>  volume {solid.volume * 1e9:.1f} mm³, "
                     f"area {solid.surface_area * 1e6:.1f} mm², "
                     f"{len(rep.faces)} faces, {len(rep.edges)} edges, {len(rep.vertices)} vertices; "
                     f"x {lo[0]:.1f}…{hi[0]:.1f} y {lo[1]:.1f}…{hi[1]:.1f} z {lo[2]:.1f}…{hi[2]:.1f} mm")
        if args.faces:
            entry["face_list"] = []
            def num(v: float, digits: int) -> str:
                text = f"{v:.{digits}f}"
                return text[1:] if text.startswith("-") and float(text) == 0 else text

            for face in rep.faces.values():
                n, c = face.normal, face.centroid * 1000
                merged = f" (with {', '.join(face.merged)})" if face.merged else ""
                lines.append(f"  {face.name:<16} normal ({', '.join(num(v, 3) for v in n)})  "
                             f"centroid ({', '.join(num(v, 2) for v in c)}) mm  "
                             f"area {face.area * 1e6:.2f} mm²"
                             f"{merged}")
                entry["face_list"].append({
                    "name": face.name, "normal": [round(float(v), 6) for v in n],
                    "centroid_mm": [round(float(v), 4) for v in c], "area_mm2": round(face.area * 1e6, 4),
                    "adjacent": rep.adjacent(face.name), "merged": list(face.merged)})
        if args.obj is not None:
            out = Path(args.obj) / f"{name}.obj"
            verts, tris, _, _ = solid.mesh()
            comment = f"{name} from {args.file} (robolang model), millimetres"
            write_output(str(out), obj_text(verts * 1000, tris, comment), "--obj")
            entry["obj"] = str(out)
        doc["solids"].append(entry)
    if args.json:
        print(json.dumps(doc, indent=2, ensure_ascii=False))
    else:
        procs = f"; procedures: {', '.join(model.procedures)}" if model.procedures else ""
        count = len(model.solids)
        print(f"{args.file}: {count} solid{'' if count == 1 else 's'}{procs}")
        for line in lines:
            print(line)
    return EXIT_OK


def _synthesize(path_text: str, cell_name: str | None) -> tuple[Any, int]:
    """Parse and synthesise a task file: (Synthesis, exit code); prints its diagnostics."""
    from pathlib import Path

    from robolang.diagnostics import RobolangError, render_all
    from robolang.source import SourceFile
    from robolang.task.language import parse
    from robolang.task.synth import synthesize
    from robolang.workcell.cell import CellError, load_cell

    path = Path(path_text)
    if path.is_dir():
        raise UsageError(f"cannot read {path_text}: it is a folder")
    try:
        source = SourceFile.read(path, path_text)
    except FileNotFoundError:
        raise UsageError(f"cannot read {path_text}: no such file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise UsageError(f"cannot read {path_text}: {getattr(exc, 'strerror', None) or exc}") from None
    try:
        cell = load_cell(cell_name) if cell_name else None
    except CellError as exc:
        raise UsageError(str(exc)) from None
    try:
        task = parse(source)
        result = synthesize(task, cell, path.parent)
    except RobolangError as exc:
        print(render_all(exc.diagnostics, {source.name: source}), file=sys.stderr)
        print(f"{path_text}: {len(exc.diagnostics)} error(s); nothing synthesised", file=sys.stderr)
        return None, EXIT_PROGRAM_ERROR
    if result.warnings:
        print(render_all(result.warnings, {source.name: source}), file=sys.stderr)
    return result, EXIT_OK


def _cmd_synth(args: argparse.Namespace) -> int:
    result, code = _synthesize(args.file, args.cell)
    if result is None:
        return code
    for line in result.decisions:
        print(f"  {line}", file=sys.stderr)
    print(f"{args.file}: synthesised for the cell '{result.cell.name}'", file=sys.stderr)
    if args.output:
        write_output(args.output, result.program, "--output")
    else:
        print(result.program, end="")
    return EXIT_OK


def _run_task(args: argparse.Namespace, sink: _RunReport) -> int:
    """``robolang run FILE.task``: synthesise, run the AL, check the goal relations at the end."""
    import tempfile
    from pathlib import Path

    from robolang.task.synth import verify

    result, code = _synthesize(args.file, args.cell)
    if result is None:
        sink.failed("error", "the task could not be synthesised", code)
        return code
    sink.cell_name = result.cell.name
    with tempfile.TemporaryDirectory(prefix="robolang-task-") as folder:
        program = Path(folder) / (Path(args.file).stem + ".al")
        program.write_text(result.program, encoding="utf-8")
        inner = argparse.Namespace(**vars(args))
        inner.file, inner.cell, inner.dialect = str(program), str(result.cell.source), "al"
        inner.shown_as = f"{args.file} (its synthesised AL)"
        captured: dict[str, Any] = {}
        code = _run_program(inner, "al", sink, lambda r: captured.setdefault("result", r))
    run = captured.get("result")
    if run is None or run.status != "ok":
        return code
    checks = verify(result, dict(run.objects))
    bad = [(what, why) for what, why in checks if why is not None]
    print(f"{args.file}: {len(checks) - len(bad)} of {len(checks)} task relations hold at the end",
          file=sys.stderr)
    for what, why in bad:
        print(f"  {what} does not: {why}", file=sys.stderr)
    return EXIT_NO_SOLUTION if bad else code


def _cmd_replay(args: argparse.Namespace) -> int:
    from pathlib import Path

    from robolang.recording.trajectory_csv import TrajectoryError, read_trajectory
    from robolang.runtime.replay import replay
    from robolang.runtime.report import report
    from robolang.runtime.run import make_backend
    from robolang.workcell.cell import CellError, load_cell

    sink = _RunReport(args, args.cell)
    if args.report:
        _check_outputs(argparse.Namespace(report=args.report))
    try:
        _check_outputs(args)
        try:
            cell = load_cell(args.cell)
        except CellError as exc:
            raise UsageError(str(exc)) from None
        sink.cell_name = cell.name
        path = Path(args.file)
        try:
            log = read_trajectory(path, cell)
        except TrajectoryError as exc:
            raise UsageError(str(exc)) from None
    except UsageError as exc:
        sink.failed("error", str(exc), EXIT_USAGE)
        raise
    world = make_backend(cell, args.backend)
    recorders: list[Any] = []
    try:
        if args.save:
            from robolang.recording.rerun_recorder import RerunRecorder

            recorders.append(RerunRecorder(Path(args.save), cell, path.stem))
        if args.trajectory:
            from robolang.recording.trajectory_csv import CsvRecorder

            recorders.append(CsvRecorder(Path(args.trajectory), cell))
        from robolang.recording.pictures import Recorders

        try:
            result = replay(log, cell, world, path, recorder=Recorders(*recorders) if recorders else None)
        except TrajectoryError as exc:
            sink.failed("error", str(exc), EXIT_USAGE)
            raise UsageError(str(exc)) from None
    finally:
        for r in recorders:
            r.close()
        world.close()
    sink.write(report(result, args.file, args.backend, cell.name))
    print(f"{args.file}: {result.events[0].text} ({result.sim_time:.3f} s simulated)", file=sys.stderr)
    return EXIT_OK


# ------------------------------------------------------------------------------ parser


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``robolang`` command."""
    parser = _Parser(
        prog="robolang",
        description="AL and AML robot programming on real kinematics (degrees and mm on the CLI).",
    )
    parser.add_argument("--version", action="version", version=f"robolang {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    p = sub.add_parser("check", help="check programs: syntax, names, types and dimensions")
    p.add_argument("files", nargs="+", metavar="FILE", help=".al or .aml program files")
    p.add_argument("--strict", action="store_true",
                   help="every variable must be declared (no declaring by first assignment)")
    p.add_argument("--json", action="store_true", help="print the diagnostics as a JSON list")
    p.add_argument("--ir", action="store_true", help="print the checked intermediate representation")
    p.add_argument("--dialect", choices=("al", "aml"), help="the language (default: from the extension)")
    p.add_argument("--allow-outside", action="store_true",
                   help="let REQUIRE reach files outside the program's folder")
    p.add_argument("--robot", help="AML: the robot whose joints the program moves (default rs1)")
    p.set_defaults(func=_cmd_check)

    p = sub.add_parser("run", help="run a program on a simulated workcell")
    p.add_argument("file", metavar="FILE", help=".al or .aml program file")
    p.add_argument("--backend", choices=("kinematic", "bullet"), default="bullet",
                   help="bullet (PyBullet physics: contacts, grasping, the wrist sensor; the default) or "
                        "kinematic (exact tracking, scripted forces)")
    p.add_argument("--gui", action="store_true", help="bullet: open PyBullet's window (needs a display)")
    p.add_argument("--without", action="append", metavar="BODY",
                   help="run the cell without a body, or without a block's hole (NAME.hole)")
    p.add_argument("--cell", help="workcell name or .toml file (default: 'default' for AL, 'rs1' for AML)")
    p.add_argument("--robot", help="replace the cell's first arm by this robot model")
    p.add_argument("--dialect", choices=("al", "aml"), help="the language (default: from the extension)")
    p.add_argument("--report", metavar="OUT.json", help="write the run report (JSON, mm and degrees)")
    p.add_argument("--save", metavar="RUN.rrd",
                   help="write a rerun recording of the run (view it with: rerun RUN.rrd)")
    p.add_argument("--snapshot", metavar="OUT.png", help="bullet: a picture of the final scene")
    p.add_argument("--video", metavar="OUT.gif", help="bullet: an animated GIF of the run")
    p.add_argument("--fps", type=_positive_float, default=10.0, help="frames per simulated second of --video")
    p.add_argument("--camera", nargs=3, type=float, metavar=("YAW", "PITCH", "DISTANCE"),
                   help="the pictures' camera: yaw and pitch (deg), distance (mm) from the cell's centre")
    p.add_argument("--trajectory", metavar="OUT.csv", help="write the arms' joint log (for robolang replay)")
    p.add_argument("--trace", action="store_true", help="print each executed statement with the sim time")
    p.add_argument("--quiet", action="store_true", help="no progress line on a terminal")
    p.add_argument("--max-sim-time", type=_positive_float, default=3600.0, metavar="S",
                   help="stop a run after S seconds of simulated time (default 3600)")
    p.add_argument("--tick-hz", type=_positive_float, default=240.0, metavar="HZ",
                   help="control tick rate (default 240)")
    p.add_argument("--answer", action="append", metavar="TEXT",
                   help="the operator's answer to a PROMPT (repeat for several)")
    p.set_defaults(func=_cmd_run)

    p = sub.add_parser("repl", help="interactive AL/AML: statements run at once; jog, teach and replay")
    p.add_argument("script", metavar="SCRIPT", nargs="?",
                   help="run this file as REPL input (meta commands allowed) instead of the terminal")
    p.add_argument("--dialect", choices=("al", "aml"), default="al", help="the language (default al)")
    p.add_argument("--cell", help="workcell name or .toml file (default: 'default' for AL, 'rs1' for AML)")
    p.add_argument("--robot", help="replace the cell's first arm by this robot model")
    p.add_argument("--backend", choices=("kinematic", "bullet"), default="bullet",
                   help="bullet (PyBullet physics; the default) or kinematic (exact tracking)")
    p.add_argument("--gui", action="store_true", help="bullet: open PyBullet's window (needs a display)")
    p.add_argument("--record", metavar="FILE.rrd", help="record the session from the start (rerun)")
    p.add_argument("--keep-going", action="store_true",
                   help="a script goes on after an entry fails (exit code: the first failure's)")
    p.add_argument("--pace", type=float, metavar="X",
                   help="simulated seconds per wall second (default 1 on a terminal, 0 = as fast as "
                        "possible for piped input)")
    p.add_argument("--max-sim-time", type=_positive_float, default=3600.0, metavar="S",
                   help="stop one input after S seconds of simulated time (default 3600)")
    p.add_argument("--answer", action="append", metavar="TEXT",
                   help="the operator's answer to a PROMPT (repeat for several)")
    p.set_defaults(func=_cmd_repl)

    p = sub.add_parser("model", help="build a GDP solid model: volumes, faces, edges (mm)")
    p.add_argument("file", metavar="FILE.gdp", help="GDP file")
    p.add_argument("--faces", action="store_true", help="list every face: normal, centroid, area")
    p.add_argument("--json", action="store_true", help="JSON output (field names say their unit)")
    p.add_argument("--obj", metavar="DIR", help="write each solid's mesh to DIR/NAME.obj (mm)")
    p.set_defaults(func=_cmd_model)

    p = sub.add_parser("synth", help="synthesise the AL program of a task-level file (.task)")
    p.add_argument("file", metavar="FILE.task", help="task file: WORLD, STATEs, ACHIEVE / PLACE")
    p.add_argument("-o", "--output", metavar="OUT.al", help="write the program there (default: stdout)")
    p.add_argument("--cell", help="use this cell instead of the task's WORLD")
    p.set_defaults(func=_cmd_synth)

    p = sub.add_parser("replay", help="play a joint log (run --trajectory) back on the simulated arms")
    p.add_argument("file", metavar="FILE.csv", help="a joint log written by robolang run --trajectory")
    p.add_argument("--cell", default="default", help="the workcell it was recorded in (default: default)")
    p.add_argument("--backend", choices=("kinematic", "bullet"), default="bullet")
    p.add_argument("--save", metavar="RUN.rrd", help="write a rerun recording of the replay")
    p.add_argument("--trajectory", metavar="OUT.csv", help="write the replay's own joint log")
    p.add_argument("--report", metavar="OUT.json", help="write the report")
    p.set_defaults(func=_cmd_replay)

    p = sub.add_parser("robots", help="list the robot models")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=_cmd_robots)

    p = sub.add_parser("fk", help="forward kinematics: print 0Tn for joint values Q1..Qn")
    p.add_argument("robot", help="model name or a model .toml file")
    p.add_argument("q", nargs="*", metavar="Q", help="joint values (deg; mm for prismatic)")
    p.add_argument("--frames", action="store_true", help="print every 0Ti")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--allow-out-of-range", action="store_true",
                   help="warn instead of failing on values outside the joint ranges")
    p.set_defaults(func=_cmd_fk)

    p = sub.add_parser("ik", help="inverse kinematics: joint values for a tool pose (mm, deg)")
    p.add_argument("robot", help="model name or a model .toml file")
    target = p.add_mutually_exclusive_group(required=True)
    target.add_argument("--matrix", nargs=16, metavar="M",
                        help="the 4x4 tool pose, row-major, translation in mm")
    target.add_argument("--pose", nargs=6, metavar=("X", "Y", "Z", "ROLL", "PITCH", "YAW"),
                        help="position (mm) and roll-pitch-yaw (deg; roll about z, as the course)")
    target.add_argument("--euler", nargs=6, metavar=("X", "Y", "Z", "PHI", "THETA", "PSI"),
                        help="position (mm) and Euler ZYZ angles (deg)")
    p.add_argument("--config", help="indicators, e.g. LEFTY,ABOVE,NOFLIP (any subset)")
    p.add_argument("--near", nargs="+", metavar="Q",
                   help="the current joint values (deg; mm for prismatic): pick the nearest")
    p.add_argument("--all", action="store_true", help="list every solution")
    p.add_argument("--position-only", action="store_true", help="ignore the orientation")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=_cmd_ik)

    p = sub.add_parser("urdf", help="print the URDF generated from the DH table")
    p.add_argument("robot", help="model name or a model .toml file")
    p.add_argument("-o", "--output", help="write to this file instead of stdout")
    p.set_defaults(func=_cmd_urdf)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI with ``argv`` (default ``sys.argv[1:]``) and return the exit code."""
    with _pipe_safe_output():
        return _main(argv)


def _main(argv: Sequence[str] | None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        if getattr(args, "func", None) is None:
            parser.print_help()
            return EXIT_USAGE
        return int(args.func(args))
    except UsageError as exc:
        print(f"robolang: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except OutputError as exc:
        print(f"robolang: error: {exc}", file=sys.stderr)
        return EXIT_OUTPUT
    except KeyboardInterrupt:
        print("robolang: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # an interpreter bug, never a user mistake
        print(f"robolang: internal error, please report: {type(exc).__name__}: {exc}",
              file=sys.stderr)
        if os.environ.get("ROBOLANG_DEBUG"):
            traceback.print_exc()
        else:
            print("  (set ROBOLANG_DEBUG=1 for the traceback)", file=sys.stderr)
        return EXIT_INTERNAL


class _PipeSafe:
    """A text stream whose reader may go away (``robolang check f.al | head -1``).

    After the first BrokenPipeError the stream's descriptor is pointed at /dev/null and later
    output is dropped, so the command finishes and keeps its own exit code (a check with errors
    is still 1), instead of ending at the first write.
    """

    def __init__(self, stream: Any) -> None:
        self._stream = stream
        self._broken = False

    def write(self, text: str) -> int:
        if not self._broken:
            try:
                return int(self._stream.write(text))
            except BrokenPipeError:
                self._break()
        return len(text)

    def flush(self) -> None:
        if not self._broken:
            try:
                self._stream.flush()
            except BrokenPipeError:
                self._break()

    def _break(self) -> None:
        self._broken = True
        with contextlib.suppress(OSError, ValueError, AttributeError):
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, self._stream.fileno())  # so that the interpreter's last flush succeeds
            os.close(devnull)

    def __getattr__(self, name: str) -> Any:
        return getattr(self._stream, name)


@contextlib.contextmanager
def _pipe_safe_output() -> Any:
    """Guard the process's real stdout and stderr (not a test's captured streams) for the call."""
    saved = sys.stdout, sys.stderr
    if sys.stdout is sys.__stdout__ and sys.stdout is not None:
        sys.stdout = _PipeSafe(sys.stdout)
    if sys.stderr is sys.__stderr__ and sys.stderr is not None:
        sys.stderr = _PipeSafe(sys.stderr)
    try:
        yield
    finally:
        sys.stdout, sys.stderr = saved
