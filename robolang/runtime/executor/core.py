"""The Executor: the shared context of a run, and its entry points for a program and for the REPL."""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

import robolang.runtime.executor as package
from robolang.backends.protocol import Backend
from robolang.diagnostics import Diagnostic, warning
from robolang.ir import nodes as ir
from robolang.motion import trajectory as traj_mod
from robolang.recording.protocol import SAMPLE_RATE, Recorder
from robolang.runtime.errors import ProgramAborted, RuntimeFailure

# the statement handlers register themselves in dispatch.HANDLERS when they are imported
from robolang.runtime.executor import hands, monitors, move, statements  # noqa: F401
from robolang.runtime.executor.dispatch import block, statement
from robolang.runtime.executor.evaluation import read_slot
from robolang.runtime.executor.motion import brake_all, finish, stop_all
from robolang.runtime.executor.options import RunEvent, RunOptions, RunResult, StepResult
from robolang.runtime.executor.scheduler import (
    advance,
    advance_idle,
    current_span,
    pacing_for,
    record,
    run_ready,
)
from robolang.runtime.executor.state import ActiveMonitor, ArmState, Env, Gen, HandDone, Motion, Task, Value
from robolang.runtime.frames import FrameTree
from robolang.runtime.values import Slot
from robolang.source import NO_SPAN, Span
from robolang.spatial.types import FloatArray
from robolang.workcell.cell import Cell


class Executor:
    """Runs one checked program on one backend (see the package docstring).

    It is the context every part of the executor is given: the program, the backend and
    the workcell, the clock, the tasks, the motions and monitors under way, the storage.
    """

    def __init__(
        self,
        program: ir.Program,
        backend: Backend,
        cell: Cell,
        options: RunOptions | None = None,
        on_event: Callable[[RunEvent], None] | None = None,
        sources: dict[str, Any] | None = None,
        recorder: Recorder | None = None,
    ) -> None:
        self.program = program
        self.backend = backend
        self.cell = cell
        self.options = options or RunOptions()
        self.on_event = on_event
        self.sources = sources or {}
        self.dt = 1.0 / self.options.tick_hz
        self.ticks = 0
        self.t = 0.0
        self.statements = 0
        self.events: list[RunEvent] = []
        self.warnings: list[Diagnostic] = []  # run-time warnings (W303), one per statement
        self.procs = {p.uid: p for p in program.procedures}
        self.proc_by_name = {p.name.lower(): p for p in program.procedures}
        self.globals: dict[int, Value] = {}
        self.tree = FrameTree()
        self.tasks: list[Task] = []
        self.monitors: list[ActiveMonitor] = []
        self.monitor_enabled: dict[int, bool] = {}
        self.motions: list[Motion] = []
        self.hands_moving: dict[str, HandDone] = {}
        self.arms = {name: ArmState(spec) for name, spec in cell.arms.items()}
        self.aml_speed = 1.0
        self.answers = list(self.options.answers)
        self.call_cache: dict[int, bool] = {}
        self.wrenches: dict[str, FloatArray] = {}
        self.speed_factor_uid: int | None = None
        self.speed_factor_known = False
        self.recorder = recorder
        self.decimation = max(1, round(self.options.tick_hz / SAMPLE_RATE))
        self.commanded: dict[str, FloatArray] = {}
        self.ticks_per_s = max(1, round(self.options.tick_hz))
        self.progress_mark = 0
        self.last_span: Span = NO_SPAN  # the statement started last
        # runaway limits: for a program its whole run, for a REPL session each input
        self.time_limit = self.options.max_sim_time
        self.statement_limit = self.options.max_statements
        self.pacing = pacing_for(self.options.pace)
        self._session_env: Env | None = None

    # ------------------------------------------------------------------ running
    def run(self) -> RunResult:
        """Run the program to its end, an ABORT or a run-time error; never raises for those."""
        status, message, code = "ok", "", 0
        diagnostics: list[Diagnostic] = []
        env = Env({0: self.globals})
        try:
            main = Task(block(self, self.program.body, env), "main")
            self.tasks.append(main)
            status, message, code, diagnostics = self._drive(main)
        except KeyboardInterrupt as exc:  # SIGINT, or SIGTERM through the CLI's handler
            signum = getattr(exc, "signum", 2)
            status, message, code = "interrupted", f"interrupted by signal {signum}", 128 + signum
            self.emit(current_span(self), "error", message)
            self._decelerate()
        if self.recorder is not None:
            for d in diagnostics:
                self.recorder.event(RunEvent(round(self.t, 6), d.span.file, d.span.line, "error",
                                             f"{d.code}: {d.message}"))
            self._record()  # the final state
        return RunResult(status, message, code, self.t, self.statements, self.events,
                         [*self.warnings, *diagnostics], self._arms_now(), dict(self.backend.object_poses()))

    def _arms_now(self) -> dict[str, dict[str, Any]]:
        """Where every arm and its gripper are, for the result."""
        arms = {}
        for name, state in self.arms.items():
            robot = state.spec.robot
            q = self.backend.joint_positions(name)
            opening, _ = self.backend.gripper(name)
            arms[name] = {
                "joints": q,
                "robot": robot,
                "tool_frame": robot.fk(q),
                "gripper": opening,
                "peak_wrench": self.backend.peak_wrench(name),
            }
        return arms

    def _drive(self, main: Task) -> tuple[str, str, int, list[Diagnostic]]:
        """Run the tasks until ``main`` ends; an ABORT or a run-time error brakes the arms and is returned."""
        limit = sys.getrecursionlimit()
        # the tasks' trampoline keeps nesting and recursion off Python's stack, but one
        # expression is evaluated recursively: follow as deep as the front end did (read from
        # the package, where a test may lower it)
        sys.setrecursionlimit(max(limit, package.RECURSION_LIMIT))
        try:
            try:
                # an overflow gives inf and 0/0 nan, as in Python; where they matter (motion,
                # the clock, an index) they are errors with the statement's position
                with np.errstate(all="ignore"):
                    while True:
                        run_ready(self)
                        if main.done:
                            return "ok", "", 0, []
                        advance(self)
            except RecursionError:
                raise RuntimeFailure(
                    "E717", "this statement nests expressions more deeply than the executor can follow",
                    self.last_span, hint="compute the expression in steps, with variables",
                ) from None
        except ProgramAborted as exc:
            self.emit(exc.span, "abort", exc.message)
            self._decelerate()
            return "aborted", exc.message, 3, []
        except RuntimeFailure as exc:
            self.emit(exc.span, "error", f"error[{exc.code}]: {exc.message}")
            self._decelerate()
            return "error", exc.message, 3, [exc.diagnostic()]
        finally:
            sys.setrecursionlimit(limit)

    # ------------------------------------------------------------------ events
    def emit(self, span: Span, kind: str, text: str) -> None:
        """Report an event: kept in the result (a trace line only with tracing), passed on, recorded."""
        ev = RunEvent(round(self.t, 6), span.file, span.line, kind, text)
        if kind != "trace" or self.options.trace:
            self.events.append(ev)
        if self.on_event is not None:
            self.on_event(ev)
        if self.recorder is not None:
            self.recorder.event(ev)

    def warn(self, code: str, message: str, span: Span, hint: str | None = None) -> None:
        """A run-time warning: a ``warning`` event, and a diagnostic of the result (once per place)."""
        key = (span.file, span.line, span.column)
        if any((d.span.file, d.span.line, d.span.column) == key and d.code == code for d in self.warnings):
            return
        self.warnings.append(warning(code, message, span, hint))
        self.emit(span, "warning", f"warning[{code}]: {message}")

    def _record(self) -> None:
        """Hand the recorder a sample of every arm and body now (a REPL recording starts with one)."""
        record(self)

    # ------------------------------------------------------------------ sessions
    def open_session(self) -> None:
        """Start a REPL session: inputs run one after another on this executor's world.

        Variables, frames, affixments and monitors armed at the top level of an input persist
        into the next inputs; tasks an input started (COBEGIN branches, monitor actions) end
        with it, as they end with a program.
        """
        env = Env({0: self.globals})
        env.block_monitors = []
        self._session_env = env

    def run_increment(
        self, body: Sequence[ir.Stmt], procedures: Sequence[ir.Procedure] = ()
    ) -> StepResult:
        """Run one checked REPL input to its end; never raises for run-time errors.

        A run-time error, ABORT or Ctrl-C (KeyboardInterrupt) brakes every moving arm to rest
        at its stop deceleration (see :meth:`_decelerate`), and is returned.
        """
        env = self._session_env
        assert env is not None, "open_session() first"
        self.program = ir.Program(self.program.dialect, self.program.body + tuple(body),
                                  self.program.procedures + tuple(procedures), self.program.files,
                                  self.program.span)
        for proc in procedures:
            self.procs[proc.uid] = proc
            self.proc_by_name[proc.name.lower()] = proc
        self.speed_factor_known = False
        self.call_cache.clear()
        self.time_limit = self.t + self.options.max_sim_time
        self.statement_limit = self.statements + self.options.max_statements
        first_event = len(self.events)
        first_warning = len(self.warnings)
        main = Task(self._session_body(body, env), "main")
        self.tasks.append(main)
        try:
            status, message, code, diagnostics = self._drive(main)
        except KeyboardInterrupt as exc:
            self._decelerate()
            if getattr(exc, "signum", 2) != 2:
                raise  # SIGTERM ends the session (the REPL closes its recording)
            status, message, code = "interrupted", "interrupted: the arms decelerated to rest", 130
            diagnostics = []
        finally:
            for task in self.tasks:
                task.close()
            self.tasks.clear()
        return StepResult(status, message, code, (*self.warnings[first_warning:], *diagnostics),
                          tuple(self.events[first_event:]))

    def _session_body(self, body: Sequence[ir.Stmt], env: Env) -> Gen:
        for stmt in body:
            yield from statement(self, stmt, env)

    def _decelerate(self) -> None:
        """Brake every moving arm to rest at its stop deceleration, the world stepping meanwhile.

        What an ABORT, a run-time error and Ctrl-C (SIGINT, SIGTERM) do before the run or the
        REPL input ends: no task runs, the motions brake (on PyBullet the physics goes on until
        each arm is at rest) and each reports its ``stop`` event. A second Ctrl-C, or an error
        while braking, stops the arms at once.
        """
        try:
            stop_all(self)
            deadline = self.t + 10.0
            while self.motions and self.t < deadline:  # idle ticks: no task runs meanwhile
                advance_idle(self)
        except (KeyboardInterrupt, RuntimeFailure):
            pass
        brake_all(self)
        self.hands_moving.clear()

    def step_idle(self, seconds: float) -> None:
        """Let simulated time pass with nothing running (the REPL's jog moves use this)."""
        for _ in range(max(1, round(seconds / self.dt))):
            advance_idle(self)

    def command_arm(self, arm: str, q: FloatArray, speed: float = 1.0) -> None:
        """Move ``arm`` to joints ``q`` along a smooth joint path at ``speed`` × its limits (a jog step)."""
        robot = self.arms[arm].spec.robot
        start = self.backend.joint_positions(arm)
        traj = traj_mod.plan(np.stack([start, np.asarray(q, dtype=float)]), traj_mod.limits_of(robot, speed))
        motion = Motion(arm, traj, self.t, NO_SPAN, [], [])
        self.motions.append(motion)
        self.arms[arm].motion = motion
        deadline = self.t + traj.duration + 1.0
        while not motion.done and self.t < deadline:
            advance_idle(self)
        if not motion.done:
            finish(self, motion)

    def read_global(self, uid: int, name: str) -> Value:
        """A program-level variable's value now (through the affixments); RuntimeFailure if it has none."""
        return read_slot(self, Slot(self.globals, uid, name, (), id(self.globals)), NO_SPAN)

    def reset_arm_state(self) -> None:
        """Forget a failed input's motions (the REPL calls this after a jog fails)."""
        brake_all(self)
