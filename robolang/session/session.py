"""A live interactive session: one workcell, one executor, inputs run as they are typed.

This is the REPL without its terminal: ``Session.submit`` checks and runs one input against
the live simulation, and the other methods are the REPL's meta commands (where, variables,
save, record, reset, dialect) and its teaching (HERE, jog, teach-and-replay). Everything is
SI; the REPL formats. Nothing here prints.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from robolang.al import source_text as al_src
from robolang.aml import source_text as aml_src
from robolang.app.programs import DEFAULT_CELLS
from robolang.backends.protocol import Backend
from robolang.checking.source_text import number
from robolang.diagnostics import Diagnostic
from robolang.ir import nodes as ir, types as t
from robolang.recording.protocol import Recorder
from robolang.runtime.errors import RuntimeFailure
from robolang.runtime.executor import Executor, RunEvent, RunOptions
from robolang.runtime.run import make_backend
from robolang.session.incremental import IncrementalFrontEnd, SessionVariable
from robolang.source import SourceFile
from robolang.spatial.types import FloatArray
from robolang.workcell.cell import Cell, load_cell

#: ``HERE name`` (VAL's teach command), with or without a closing semicolon.
_HERE = re.compile(r"^\s*HERE\s+([A-Za-z_][A-Za-z_0-9]*)\s*;?\s*$", re.IGNORECASE)
#: ``name ← INPUT(arm)`` (POINTY's form): the assignment teaches a point too.
_INPUT = re.compile(r"([A-Za-z_][A-Za-z_0-9]*)\s*(?:←|:=|<-)\s*INPUT\s*\(\s*([A-Za-z_]+)\s*\)", re.IGNORECASE)


class SessionError(Exception):
    """A meta command that cannot be done (a bad jog, an unwritable file): the message says why."""


@dataclass(frozen=True)
class Outcome:
    """What one input did: its status and exit code (as ``robolang run`` would), diagnostics, events."""

    status: str  # "ok" | "error" (check) | "aborted" | "failed" (run time) | "interrupted"
    message: str
    exit_code: int
    diagnostics: tuple[Diagnostic, ...] = ()
    events: tuple[RunEvent, ...] = ()


@dataclass(frozen=True)
class TaughtPoint:
    """A point recorded by HERE / INPUT / a jog: its name, arm, tool frame and joints (SI)."""

    name: str
    arm: str
    frame: FloatArray
    joints: FloatArray


@dataclass(frozen=True)
class ArmWhere:
    """Where an arm is: joints (SI), tool frame (station ← tool), gripper opening (m)."""

    arm: str
    robot: Any
    joints: FloatArray
    frame: FloatArray
    gripper: float


@dataclass
class JogState:
    """The jog mode's settings: frame (joint, station, hand), selected axis, step, speed."""

    mode: str = "joint"  # "joint" | "station" | "hand"
    axis: str = "1"  # a joint number, or x y z (translation) / rx ry rz (rotation)
    step_mm: float = 10.0
    step_deg: float = 5.0
    speed: float = 0.25  # fraction of the joint limits' speeds
    joints: tuple[int, ...] = ()  # GUIDE: only these joints may move (1-based; () = all)


#: The step sizes the jog mode cycles through.
STEPS_MM = (0.1, 1.0, 5.0, 10.0, 50.0)
STEPS_DEG = (0.1, 1.0, 5.0, 10.0, 30.0)
JOG_AXES = ("x", "y", "z", "rx", "ry", "rz")


@dataclass
class _Live:
    """What a live session runs on: the backend, the executor, the incremental front end."""

    backend: Backend
    executor: Executor
    front: IncrementalFrontEnd
    recorder: Recorder | None = None
    record_path: Path | None = None


class Session:
    """The REPL's engine (see the module doc); close it when done."""

    def __init__(
        self,
        dialect: str = "al",
        cell: str | Cell | None = None,
        backend: str = "kinematic",
        gui: bool = False,
        options: RunOptions | None = None,
        on_event: Callable[[RunEvent], None] | None = None,
    ) -> None:
        if dialect not in ("al", "aml"):
            raise SessionError(f"unknown dialect {dialect!r} (available: al, aml)")
        self.dialect = dialect
        self.cell = cell if isinstance(cell, Cell) else load_cell(cell or DEFAULT_CELLS[dialect])
        self.backend_name = backend
        self.gui = gui
        self.options = options or RunOptions()
        self.on_event = on_event
        self.sources: dict[str, SourceFile] = {}
        self.taught: list[TaughtPoint] = []
        self.jog = JogState()
        self.arm = next(iter(self.cell.arms))
        self._live = self._build(make_backend(self.cell, backend, gui))

    # ---- set-up ------------------------------------------------------------------------
    def _build(self, backend: Backend) -> _Live:
        robot = self.cell.arms[self.arm].robot.name
        front = IncrementalFrontEnd(self.dialect, robot, tuple(self.cell.frames))
        program = ir.Program(self.dialect, (), (), ("<repl>",))
        executor = Executor(program, backend, self.cell, self.options, self.on_event, self.sources)
        executor.open_session()
        return _Live(backend, executor, front)

    @property
    def executor(self) -> Executor:
        """The executor that runs this session's inputs."""
        return self._live.executor

    @property
    def front_end(self) -> IncrementalFrontEnd:
        """The incremental checker of this session's dialect."""
        return self._live.front

    @property
    def time(self) -> float:
        """Simulated time so far (s)."""
        return self._live.executor.t

    def close(self) -> None:
        """Close the recording (if any) and the simulation."""
        try:
            self.record_off()
        finally:
            self._live.backend.close()

    def reset(self) -> None:
        """Start again: a fresh simulation, no variables, no taught points (a recording goes on)."""
        recorder, path = self._live.recorder, self._live.record_path
        self._live.backend.close()
        self.taught.clear()
        self.sources.clear()
        self.jog = JogState()
        self._live = self._build(make_backend(self.cell, self.backend_name, self.gui))
        self._live.recorder, self._live.record_path = recorder, path
        self._live.executor.recorder = recorder

    def switch_cell(self, name: str) -> None:
        """Work in another cell (a shipped name or a .toml file): a fresh simulation, as :meth:`reset`."""
        from robolang.workcell.cell import CellError

        try:
            cell = load_cell(name)
        except CellError as exc:
            raise SessionError(str(exc)) from None
        self.cell = cell
        self.arm = next(iter(cell.arms))
        self.reset()

    def switch_dialect(self, dialect: str) -> None:
        """Read the next inputs as ``dialect``; the arms stay where they are, variables are dropped."""
        if dialect not in ("al", "aml"):
            raise SessionError(f"unknown dialect {dialect!r} (available: al, aml)")
        if dialect == self.dialect:
            return
        old = self._live
        self.dialect = dialect
        live = self._build(old.backend)
        live.executor.t, live.executor.ticks = old.executor.t, old.executor.ticks
        live.recorder, live.record_path = old.recorder, old.record_path
        live.executor.recorder = old.recorder
        self._live = live

    # ---- running input -----------------------------------------------------------------
    def needs_more(self, text: str) -> bool:
        """True when ``text`` is an unfinished statement (the REPL reads another line)."""
        if _HERE.match(text):
            return False
        return self._live.front.needs_more(text)

    def submit(self, text: str, name: str | None = None) -> Outcome:
        """Check and run one input. Never raises for the user's mistakes."""
        here = _HERE.match(text)
        if here:
            return self.here(here.group(1))
        live = self._live
        inc = live.front.check(text, name)
        self.sources.update(inc.sources)
        if not inc.ok:
            errors = [d for d in inc.diagnostics if d.is_error]
            return Outcome("error", f"{len(errors)} error(s); not run", 1, inc.diagnostics)
        step = live.executor.run_increment(inc.body, inc.procedures)
        status = {"error": "failed"}.get(step.status, step.status)
        if step.status == "ok":
            for m in _INPUT.finditer(text):
                self._teach_from_variable(m.group(1), m.group(2))
        return Outcome(status, step.message, step.exit_code, inc.diagnostics + step.diagnostics, step.events)

    def load(self, path: Path) -> Outcome:
        """Run a program file into the session (its declarations stay); raises OSError if unreadable."""
        source = SourceFile.read(path)
        return self.submit(source.text, str(path))

    # ---- looking -----------------------------------------------------------------------
    def where(self) -> list[ArmWhere]:
        """Every arm's joints, tool frame and gripper opening now."""
        backend = self._live.backend
        out = []
        for name, spec in self.cell.arms.items():
            q = backend.joint_positions(name)
            out.append(ArmWhere(name, spec.robot, q, spec.robot.fk(q), backend.gripper(name)[0]))
        return out

    def variables(self) -> list[tuple[SessionVariable, object]]:
        """The session's variables with their values now (None: no value yet)."""
        out = []
        for var in self._live.front.variables():
            value = self.value_of(var)
            if var.from_cell and value is None:
                continue
            out.append((var, value))
        return out

    def value_of(self, var: SessionVariable) -> object:
        """A variable's value now (a frame through its affixments), None before it has one."""
        try:
            return self._live.executor.read_global(var.uid, var.name)
        except RuntimeFailure:
            return None

    def procedures(self) -> list[str]:
        """The procedures (SUBRs) defined so far."""
        return self._live.front.procedures()

    def words(self) -> list[str]:
        """Names to complete: keywords, built-ins, units, devices, the session's names."""
        return self._live.front.words()

    # ---- saving ------------------------------------------------------------------------
    def session_source(self) -> str:
        """The session's variables (and AL affixments) as source a program can REQUIRE."""
        if self.dialect == "aml":
            return self._aml_source()
        lines = ["{ robolang REPL session: variables and affixments; REQUIRE this file to use them }"]
        decls: dict[str, list[str]] = {}
        assigns: list[str] = []
        skipped: list[str] = []
        for var, value in self.variables():
            cell_frame = self.cell.frames.get(var.name.lower()) if var.from_cell else None
            if cell_frame is not None and np.allclose(np.asarray(value), cell_frame, atol=1e-12):
                continue  # still the cell's own frame
            word = al_src.al_type(var.type)
            text = al_src.al_value(value, var.type) if value is not None else None
            if word is None or (value is not None and text is None):
                skipped.append(var.name)
                continue
            if not var.from_cell:
                decls.setdefault(word, []).append(var.name)
            if text is not None:
                assigns.append(f"{var.name} ← {text};")
        for word, names in decls.items():
            lines.append(f"{word} {', '.join(names)};")
        lines.extend(assigns)
        for link in self._live.executor.tree.links.values():
            rel = al_src.al_pose(link.relation, "TRANS")
            mode = "RIGIDLY" if link.rigid else "NONRIGIDLY"
            lines.append(f"AFFIX {link.child.label} TO {link.parent_label} AT {rel} {mode};")
        if skipped:
            lines.append("{ not written (AL has no literal for them): " + ", ".join(skipped) + " }")
        return "\n".join(lines) + "\n"

    def _aml_source(self) -> str:
        lines = ["-- robolang REPL session: the session's variables as AML statements"]
        for var, value in self.variables():
            if var.from_cell or value is None:
                continue
            text = aml_src.aml_value(value)
            if text is None:
                lines.append(f"-- {var.name}: not written (no AML literal for it)")
            else:
                lines.append(f"{var.name}: NEW {text};")
        return "\n".join(lines) + "\n"

    def save(self, path: Path) -> None:
        """Write :meth:`session_source` to ``path`` (a file of the session's dialect)."""
        if path.suffix.lower() != f".{self.dialect}":
            raise SessionError(f"{path}: the session is {self.dialect.upper()}: save it to a "
                               f".{self.dialect} file")
        _write(path, self.session_source())

    # ---- recording ---------------------------------------------------------------------
    def record(self, path: Path) -> None:
        """Record the session from now on to a rerun file (closing any earlier recording)."""
        from robolang.recording.rerun_recorder import RerunRecorder

        if path.suffix.lower() != ".rrd":
            raise SessionError(f"cannot record to {path}: a recording is a .rrd file")
        if path.parent and not path.parent.is_dir():
            raise SessionError(f"cannot record to {path}: the folder {path.parent} does not exist")
        self.record_off()
        try:
            recorder = RerunRecorder(path, self.cell, "repl")
        except OSError as exc:
            raise SessionError(f"cannot record to {path}: {exc.strerror or exc}") from None
        self._live.recorder, self._live.record_path = recorder, path
        self._live.executor.recorder = recorder
        self._live.executor._record()  # the state the recording starts from

    def record_off(self) -> Path | None:
        """Close the recording (if any); returns its file."""
        recorder, path = self._live.recorder, self._live.record_path
        self._live.recorder = self._live.record_path = None
        self._live.executor.recorder = None
        if recorder is not None:
            recorder.close()
        return path

    @property
    def recording(self) -> Path | None:
        """The file being recorded to, if any."""
        return self._live.record_path

    # ---- teaching ----------------------------------------------------------------------
    def here(self, name: str) -> Outcome:
        """``HERE name``: a variable holding the arm's pose now, and a taught point."""
        if self.dialect == "al":
            text = f"FRAME {name}; {name} ← INPUT({self.arm});"
        else:
            text = f"{name}: NEW WHERE();"
        outcome = self.submit(text, f"<HERE {name}>")  # (no motion: the arm is where it was)
        if outcome.exit_code == 0:
            self._teach_from_variable(name, self.arm)
        return outcome

    def _teach_from_variable(self, name: str, arm: str) -> None:
        """Add a taught point ``name``: where ``arm`` is now."""
        if arm.lower() not in self.cell.arms:
            return
        spec = self.cell.arms[arm.lower()]
        q = self._live.backend.joint_positions(arm.lower())
        self._add_point(TaughtPoint(name, arm.lower(), spec.robot.fk(q), q.copy()))

    def _add_point(self, point: TaughtPoint) -> None:
        self.taught = [p for p in self.taught if p.name.lower() != point.name.lower()] + [point]

    def forget(self, name: str | None = None) -> None:
        """Drop one taught point (or all)."""
        if name is None:
            self.taught.clear()
            return
        kept = [p for p in self.taught if p.name.lower() != name.lower()]
        if len(kept) == len(self.taught):
            raise SessionError(f"no taught point '{name}' (taught: {self._taught_names()})")
        self.taught = kept

    def _taught_names(self) -> str:
        return ", ".join(p.name for p in self.taught) or "none"

    def teach_program(self, dialect: str | None = None, speed: float = 1.0) -> str:
        """The taught points as a program that moves through them in order at ``speed`` (0, 1]."""
        if not self.taught:
            raise SessionError("nothing taught yet: HERE name records the arm's pose")
        if not 0 < speed <= 1:
            raise SessionError(f"the replay speed is a fraction of full speed in (0, 1], not {speed:g}")
        lang = dialect or self.dialect
        if lang == "al":
            lines = ["{ taught in the robolang REPL: the points in the order they were taught }"]
            for p in self.taught:
                lines.append(f"FRAME {p.name};  {p.name} ← {al_src.al_pose(p.frame)};")
            if speed < 1:
                lines.append(f"SPEED_FACTOR ← {number(1 / speed)};")
            for p in self.taught:
                lines.append(f"MOVE {p.arm} TO {p.name};")
            return "\n".join(lines) + "\n"
        if lang != "aml":
            raise SessionError(f"unknown dialect {lang!r} (available: al, aml)")
        lines = ["-- taught in the robolang REPL: the points in the order they were taught"]
        for p in self.taught:
            robot = self.cell.arms[p.arm].robot
            prismatic = [not r for r in robot.revolute]
            lines.append(f"{p.name}: NEW {aml_src.aml_joints(list(p.joints), prismatic)};")
        if speed < 1:
            lines.append(f"SPEED({number(speed)});")
        dof = self.cell.arms[self.taught[0].arm].robot.dof
        joints = "<" + ", ".join(str(i + 1) for i in range(dof)) + ">"
        for p in self.taught:
            lines.append(f"MOVE({joints}, {p.name});")
        return "\n".join(lines) + "\n"

    def teach_save(self, path: Path, speed: float = 1.0) -> str:
        """Write the taught program; the dialect follows the file's extension. Returns the dialect."""
        lang = path.suffix.lower().lstrip(".")
        if lang not in ("al", "aml"):
            raise SessionError(f"{path}: the extension says the language: use .al or .aml")
        _write(path, self.teach_program(lang, speed))
        return lang

    def replay(self, speed: float = 1.0) -> Outcome:
        """Move through the taught points in order at ``speed`` (the taught program, run here)."""
        program = self.teach_program(self.dialect, speed)
        moves = [line for line in program.splitlines() if line.upper().startswith(("MOVE", "SPEED"))]
        restore = ("SPEED_FACTOR ← 1;" if self.dialect == "al" else "SPEED(1);") if speed < 1 else ""
        outcome = self.submit("\n".join(moves) + "\n", "<replay>")
        if restore:
            self.submit(restore, "<replay>")
        return outcome

    # ---- jogging -----------------------------------------------------------------------
    def jog_target(self, axis: str, amount: float, mode: str | None = None) -> FloatArray:
        """The joints a jog would reach (SI): ``axis`` a joint number or x/y/z/rx/ry/rz.

        ``amount`` is in the seed's units: degrees, millimetres (a prismatic joint's too).
        Raises SessionError, naming the joint and its range, when a limit would be passed or
        the pose cannot be reached.
        """
        spec = self.cell.arms[self.arm]
        robot = spec.robot
        q = self._live.backend.joint_positions(self.arm)
        how = mode or self.jog.mode
        if axis.isdigit():
            j = int(axis)
            if not 1 <= j <= robot.dof:
                raise SessionError(f"{robot.name} has joints 1 to {robot.dof}, not {j}")
            if self.jog.joints and j not in self.jog.joints:
                raise SessionError(f"GUIDE lets joints {', '.join(map(str, self.jog.joints))} move, not {j}")
            target = q.copy()
            joint = robot.joints[j - 1]
            target[j - 1] += amount / joint.display_scale
            self._check_limits(robot, target)
            return target
        if axis not in JOG_AXES:
            raise SessionError(f"jog axis {axis!r}: use a joint number or one of {', '.join(JOG_AXES)}")
        if self.jog.joints:
            raise SessionError("GUIDE moves joints: jog a joint number")
        if how not in ("station", "hand"):
            raise SessionError(f"jog in the station or hand frame, not {how!r}")
        pose = robot.fk(q)
        delta = np.eye(4)
        k = "xyz".index(axis[-1])
        if axis.startswith("r"):
            from robolang.spatial.rotation import rot_axis

            delta[:3, :3] = rot_axis(np.eye(3)[k], math.radians(amount))
        else:
            delta[k, 3] = amount / 1000.0
        if how == "station":  # translate along / rotate about station axes, about the tool point
            goal = pose.copy()
            goal[:3, 3] = pose[:3, 3] + delta[:3, 3]
            goal[:3, :3] = delta[:3, :3] @ pose[:3, :3]
        else:
            goal = pose @ delta
        result = robot.ik(goal, near=q)
        if result.q is None or not result.success:
            raise SessionError(f"cannot jog there: {result.message}")
        self._check_limits(robot, result.q)
        return np.asarray(result.q, dtype=float)

    def _check_limits(self, robot: Any, target: FloatArray) -> None:
        for v in robot.limit_violations(target):
            j = robot.joints[v.index]
            scale, unit = j.display_scale, ("°" if j.unit == "deg" else " mm")
            raise SessionError(
                f"joint {v.index + 1} would reach {v.value * scale:.1f}{unit}, its range is "
                f"{j.lower * scale:.1f}{unit} to {j.upper * scale:.1f}{unit}")

    def jog_by(self, axis: str, amount: float, mode: str | None = None) -> FloatArray:
        """Jog the arm (see :meth:`jog_target`) and wait until it is there; returns the joints."""
        target = self.jog_target(axis, amount, mode)
        try:
            self._live.executor.command_arm(self.arm, target, self.jog.speed)
        except RuntimeFailure as exc:
            self._live.executor.reset_arm_state()
            raise SessionError(exc.message) from None
        return self._live.backend.joint_positions(self.arm)

    def guide_joints(self, joints: tuple[int, ...]) -> None:
        """Restrict jogging to ``joints`` (AML GUIDE), or lift the restriction with ()."""
        self.jog = replace(self.jog, joints=joints,
                           mode="joint" if joints else self.jog.mode,
                           axis=str(joints[0]) if joints else self.jog.axis)


def _write(path: Path, text: str) -> None:
    """Write a file the REPL makes; an existing file only if the REPL wrote it too (its header)."""
    if path.is_dir():
        raise SessionError(f"cannot write {path}: it is a folder")
    if path.exists():
        try:
            with path.open("rb") as f:
                head = f.read(200).decode("utf-8", "replace")
        except OSError as exc:
            raise SessionError(f"cannot write {path}: {exc.strerror or exc}") from None
        if "robolang REPL" not in head.split("\n", 1)[0]:
            raise SessionError(f"{path} exists and was not written by the REPL: remove it first, "
                               "or choose another name")
    try:
        path.write_text(text, encoding="utf-8")
    except OSError as exc:
        raise SessionError(f"cannot write {path}: {exc.strerror or exc}") from None


def type_word(ty: t.Type) -> str:
    """How ``:vars`` names a type."""
    return al_src.al_type(ty) or str(ty)
