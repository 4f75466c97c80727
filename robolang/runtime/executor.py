"""The interpreter: runs checked IR on a backend, with tasks on the simulation clock, motion and monitors.

Execution model (docs/pages/execution.md):

* Every statement list runs in a *task*, a Python generator that yields when it must wait:
  for a motion to end, for simulated time (PAUSE), for an event (WAIT), for the fingers,
  or for the branches of a COBEGIN. The scheduler resumes every task that can go on, and when
  all are waiting it advances the world by one control tick: it commands every active
  motion's set-point, steps the backend, reads the sensors and evaluates every active monitor.
  On an exact backend (the kinematic one) ticks on which nothing is watched are skipped.
* A MOVE is planned completely before the arm moves (pre-flight): every point is solved by
  inverse kinematics, straight segments are checked along their whole length, and one
  jerk-limited trajectory through all points is built; any problem is a run-time error at the
  MOVE with the reason.
* A monitor whose condition becomes true fires once (it is then disabled until ENABLEd): its
  action runs as a new task at that tick. STOP brakes the arm within its limits and ends the
  MOVE; ABORT ends the program.
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable, Generator, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from robolang.backends.protocol import Backend
from robolang.diagnostics import Diagnostic
from robolang.frontend import RECURSION_LIMIT
from robolang.ir import nodes as ir, types as t
from robolang.kinematics.ik.types import ArmConfig, IKStatus
from robolang.kinematics.robot import Robot
from robolang.motion import trajectory as traj_mod
from robolang.motion.cartesian import PathError, straight_line
from robolang.motion.trajectory import Limits, Trajectory, TrajectoryError
from robolang.recording.protocol import SAMPLE_RATE, ArmSample, Recorder
from robolang.runtime.errors import ProgramAborted, RuntimeFailure
from robolang.runtime.evaluate import FUNCTIONS, GLOBALS, EvaluationError, aggregate, replaced
from robolang.runtime.frames import FrameTree, Link
from robolang.runtime.values import (
    ArrayValue,
    MonitorValue,
    Ref,
    Slot,
    copy_value,
    format_value,
    initial_value,
)
from robolang.source import NO_SPAN, Span
from robolang.spatial import rigid_inverse, rot_axis
from robolang.spatial.homogeneous import homogeneous
from robolang.spatial.types import FloatArray
from robolang.units import INCH, OUNCE_FORCE
from robolang.workcell.cell import ArmSpec, Cell

Value = Any
_MISSING = object()
_GENERATOR = type(x for x in ())  # type: ignore[var-annotated]
#: A direction-only APPROACH / DEPARTURE moves this far (AL's documented default).
DEPROACH_DISTANCE = 3 * INCH
#: Force control: admittance (m/s per N) and speed cap; angular (rad/s per N·m) and cap.
FORCE_ADMITTANCE = 0.004
FORCE_MAX_SPEED = 0.025
TORQUE_ADMITTANCE = 0.05
TORQUE_MAX_SPEED = math.radians(20)
#: CENTER: the arm moves along the fingers' axis at (left − right pinch) × this (m/s per N), capped.
CENTER_ADMITTANCE = 0.01
CENTER_MAX_SPEED = 0.05
CENTER_GAIN = 10.0  # 1/s: with both fingers touching, the offset closes with a 0.1 s time constant
CENTER_TOUCH = 0.5  # N: a finger touches
CENTER_TIMEOUT = 3.0  # s: CENTER gives up centring (and ends) this long after it began
_DEG = math.pi / 180


@dataclass(frozen=True)
class RunOptions:
    """How a run goes: control tick, runaway limits, operator answers, tracing."""

    tick_hz: float = 240.0
    max_sim_time: float = 3600.0
    max_statements: int = 2_000_000
    max_depth: int = 200
    answers: tuple[str, ...] = ()
    read_line: Callable[[str], str] | None = None
    trace: bool = False
    #: called about once per simulated second with (sim time, the statement being run)
    progress: Callable[[float, Span], None] | None = None
    #: pace the simulation: simulated seconds per wall-clock second (0: as fast as it goes).
    #: The REPL runs at 1, so that Ctrl-C can stop a motion half-way and a GUI shows it live.
    pace: float = 0.0
    #: AML GUIDE(joints): the operator jogs (arm, 1-based joints; () = all) and confirms
    guide: Callable[[str, tuple[int, ...]], None] | None = None


@dataclass(frozen=True, slots=True)
class RunEvent:
    """Something the run reports: a PRINT, a PROMPT, a monitor trip, a trace line, the end."""

    t_s: float
    file: str
    line: int
    kind: str  # "print" | "prompt" | "monitor" | "trace" | "abort" | "error"
    text: str


@dataclass
class RunResult:
    """What happened: status, message, exit code, clock, and where everything ended up."""

    status: str  # "ok" | "aborted" | "error"
    message: str
    exit_code: int
    sim_time: float
    statements: int
    events: list[RunEvent]
    diagnostics: list[Diagnostic]
    arms: dict[str, dict[str, Any]] = field(default_factory=dict)
    objects: dict[str, FloatArray] = field(default_factory=dict)


@dataclass(frozen=True)
class StepResult:
    """What one REPL input did: status as for a run, and the events it produced."""

    status: str  # "ok" | "aborted" | "error" | "interrupted"
    message: str
    exit_code: int
    diagnostics: tuple[Diagnostic, ...]
    events: tuple[RunEvent, ...]


# ---- waits ---------------------------------------------------------------------------


@dataclass(slots=True)
class _Until:
    time: float


@dataclass(slots=True)
class _MotionDone:
    motion: _Motion


@dataclass(slots=True)
class _EventWait:
    slot: Slot
    name: str


@dataclass(slots=True)
class _HandDone:
    arm: str
    guards: list[MonitorValue]


@dataclass(slots=True)
class _Join:
    tasks: list[_Task]


_Wait = _Until | _MotionDone | _EventWait | _HandDone | _Join
#: A piece of running code. It yields a wait, or a generator to run on its task's stack (a
#: nested block or a procedure's body), whose return value it is sent back (see _Task.resume).
_Gen = Generator["_Wait | _Gen", Any, Any]


class _Return(Exception):
    def __init__(self, value: Value) -> None:
        self.value = value


class _TooLong(Exception):
    """SPEED_FACTOR × the fastest motion is longer than a motion can be (seconds)."""

    def __init__(self, seconds: float) -> None:
        self.seconds = seconds




class _Env:
    """Where names live for a piece of running code: activation stores by owner, ⊗, the arm."""

    __slots__ = ("arm", "block_monitors", "depth", "here", "monitor_origin", "motion", "stores")

    def __init__(self, stores: dict[int, dict[int, Value]], depth: int = 0) -> None:
        self.stores = stores
        self.here: FloatArray | None = None
        self.arm: str | None = None
        self.motion: _Motion | None = None
        self.depth = depth
        self.block_monitors: list[_ActiveMonitor] | None = None
        self.monitor_origin: float | None = None  # when the monitor being evaluated was armed

    def copy(self) -> _Env:
        other = _Env(self.stores, self.depth)
        other.here, other.arm, other.motion = self.here, self.arm, self.motion
        other.block_monitors = self.block_monitors
        other.monitor_origin = self.monitor_origin
        return other


@dataclass(slots=True)
class _Task:
    """A task: its generators (the outermost first) and what it waits for.

    Nested blocks and procedure bodies do not run inside their parent's generator (with
    ``yield from``), which would make Python's stack grow with the program's nesting and
    recursion (a chain of generators that every resumption walks): the parent yields the
    child generator instead, and :meth:`resume` runs it on this stack, a trampoline. The
    Python stack then holds one block's statement and expression at a time, so AL and AML
    recursion reaches the executor's own limit (E708) and deeply nested statements run.
    """

    gen: _Gen
    name: str
    wait: _Wait | None = None
    done: bool = False
    stack: list[_Gen] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.stack.append(self.gen)

    def resume(self) -> _Wait:
        """Run until the task waits; raises StopIteration when it ends, or what it raised."""
        stack = self.stack
        value: Any = None
        error: BaseException | None = None
        while True:
            gen = stack[-1]
            try:
                if error is None:
                    out = gen.send(value)
                else:
                    thrown, error = error, None
                    out = gen.throw(thrown)
            except StopIteration as stop:
                stack.pop()
                if not stack:
                    raise
                value = stop.value
                continue
            except BaseException as exc:  # the parent sees it where it yielded the child
                stack.pop()
                if not stack:
                    raise
                value, error = None, exc
                continue
            if type(out) is _GENERATOR:
                stack.append(out)
                value = None
                continue
            return out  # type: ignore[return-value]

    def close(self) -> None:
        """End the task where it is (its ``finally`` clauses run, innermost first)."""
        while self.stack:
            self.stack.pop().close()


@dataclass(slots=True)
class _ActiveMonitor:
    node: ir.Monitor
    env: _Env
    armed_at: float
    enabled: bool


@dataclass(slots=True)
class _ForceControl:
    robot: Robot
    nominal: Trajectory
    start_pose: FloatArray
    axes: list[tuple[str, Callable[[], FloatArray], float]]  # (force|torque, world axis, target)
    stiffness: tuple[float, ...]
    offsets: list[float]
    q: FloatArray


@dataclass(slots=True)
class _Centering:
    """CENTER: while the fingers close the arm yields along the fingers' axis to the pinch forces."""

    robot: Robot
    pose: FloatArray  # the tool pose CENTER started at
    q: FloatArray
    offset: float = 0.0
    settled: bool = False
    started: float = 0.0


@dataclass(slots=True)
class _Motion:
    arm: str
    traj: Trajectory
    t0: float
    span: Span
    monitors: list[_ActiveMonitor]
    guards: list[MonitorValue]
    force: _ForceControl | None = None
    centering: _Centering | None = None
    stopped: bool = False
    done: bool = False
    limits: Limits | None = None

    @property
    def end(self) -> float:
        return self.t0 + self.traj.duration


@dataclass
class _ArmState:
    spec: ArmSpec
    motion: _Motion | None = None


# ---- the executor --------------------------------------------------------------------


class Executor:
    """Runs one checked program on one backend (see the module docstring)."""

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
        self.procs = {p.uid: p for p in program.procedures}
        self.proc_by_name = {p.name.lower(): p for p in program.procedures}
        self.globals: dict[int, Value] = {}
        self.tree = FrameTree()
        self.tasks: list[_Task] = []
        self.monitors: list[_ActiveMonitor] = []
        self.monitor_enabled: dict[int, bool] = {}
        self.motions: list[_Motion] = []
        self.hands_moving: dict[str, _HandDone] = {}
        self.arms = {name: _ArmState(spec) for name, spec in cell.arms.items()}
        self.aml_speed = 1.0
        self._answers = list(self.options.answers)
        self._call_cache: dict[int, bool] = {}
        self._wrench: dict[str, FloatArray] = {}
        self._sf_uid: int | None = None
        self._sf_known = False
        self.recorder = recorder
        self._decimation = max(1, round(self.options.tick_hz / SAMPLE_RATE))
        self._commanded: dict[str, FloatArray] = {}
        self._ticks_per_s = max(1, round(self.options.tick_hz))
        self._progress_mark = 0
        # runaway limits: for a program its whole run, for a REPL session each input
        self._time_limit = self.options.max_sim_time
        self._statement_limit = self.options.max_statements
        self._session_env: _Env | None = None
        self._pace_origin: tuple[float, float] | None = None
        self._pace_last = 0.0

    # ------------------------------------------------------------------ running
    def run(self) -> RunResult:
        """Run the program to its end, an ABORT or a run-time error; never raises for those."""
        status, message, code = "ok", "", 0
        diagnostics: list[Diagnostic] = []
        env = _Env({0: self.globals})
        try:
            main = _Task(self._block(self.program.body, env, top=True), "main")
            self.tasks.append(main)
            status, message, code, diagnostics = self._drive(main)
        except KeyboardInterrupt as exc:  # SIGINT, or SIGTERM through the CLI's handler
            signum = getattr(exc, "signum", 2)
            status, message, code = "interrupted", f"interrupted by signal {signum}", 128 + signum
            self._event(self._current_span(), "error", message)
            self._brake_all()
        if self.recorder is not None:
            for d in diagnostics:
                self.recorder.event(RunEvent(round(self.t, 6), d.span.file, d.span.line, "error",
                                             f"{d.code}: {d.message}"))
            self._record()  # the final state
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
            }
        return RunResult(
            status,
            message,
            code,
            self.t,
            self.statements,
            self.events,
            diagnostics,
            arms,
            dict(self.backend.object_poses()),
        )

    def _drive(self, main: _Task) -> tuple[str, str, int, list[Diagnostic]]:
        """Run the tasks until ``main`` ends; an ABORT or a run-time error stops the arms and is returned."""
        limit = sys.getrecursionlimit()
        # the tasks' trampoline keeps nesting and recursion off Python's stack, but one
        # expression is evaluated recursively: follow as deep as the front end did
        sys.setrecursionlimit(max(limit, RECURSION_LIMIT))
        try:
            try:
                # an overflow gives inf and 0/0 nan, as in Python; where they matter (motion,
                # the clock, an index) they are errors with the statement's position
                with np.errstate(all="ignore"):
                    while True:
                        self._run_ready()
                        if main.done:
                            return "ok", "", 0, []
                        self._advance()
            except RecursionError:
                raise RuntimeFailure(
                    "E717", "this statement nests expressions more deeply than the executor can follow",
                    self._last_span, hint="compute the expression in steps, with variables",
                ) from None
        except ProgramAborted as exc:
            self._event(exc.span, "abort", exc.message)
            self._brake_all()
            return "aborted", exc.message, 3, []
        except RuntimeFailure as exc:
            self._event(exc.span, "error", f"error[{exc.code}]: {exc.message}")
            self._brake_all()
            return "error", exc.message, 3, [exc.diagnostic()]
        finally:
            sys.setrecursionlimit(limit)

    def _brake_all(self) -> None:
        """After an abort or error, arms in motion stop where they are (kinematic: at once)."""
        for m in self.motions:
            m.done = True
            if self.arms[m.arm].motion is m:
                self.arms[m.arm].motion = None
        self.motions.clear()

    # ------------------------------------------------------------------ sessions
    def open_session(self) -> None:
        """Start a REPL session: inputs run one after another on this executor's world.

        Variables, frames, affixments and monitors armed at the top level of an input persist
        into the next inputs; tasks an input started (COBEGIN branches, monitor actions) end
        with it, as they end with a program.
        """
        env = _Env({0: self.globals})
        env.block_monitors = []
        self._session_env = env

    def run_increment(
        self, body: Sequence[ir.Stmt], procedures: Sequence[ir.Procedure] = ()
    ) -> StepResult:
        """Run one checked REPL input to its end; never raises for run-time errors.

        A run-time error or ABORT stops the arms where they are and is returned; Ctrl-C
        (KeyboardInterrupt) decelerates every moving arm to rest within its limits first.
        """
        env = self._session_env
        assert env is not None, "open_session() first"
        self.program = ir.Program(self.program.dialect, self.program.body + tuple(body),
                                  self.program.procedures + tuple(procedures), self.program.files,
                                  self.program.span)
        for proc in procedures:
            self.procs[proc.uid] = proc
            self.proc_by_name[proc.name.lower()] = proc
        self._sf_known = False
        self._call_cache.clear()
        self._time_limit = self.t + self.options.max_sim_time
        self._statement_limit = self.statements + self.options.max_statements
        first_event = len(self.events)
        main = _Task(self._session_body(body, env), "main")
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
        return StepResult(status, message, code, tuple(diagnostics), tuple(self.events[first_event:]))

    def _session_body(self, body: Sequence[ir.Stmt], env: _Env) -> _Gen:
        for stmt in body:
            yield from self._stmt(stmt, env)

    def _decelerate(self) -> None:
        """Bring every moving arm to rest within its limits (Ctrl-C at the REPL).

        A second Ctrl-C stops the arms at once.
        """
        try:
            for m in list(self.motions):
                self._stop(m)
            deadline = self.t + 10.0
            while self.motions and self.t < deadline:  # idle ticks: no task runs meanwhile
                self._advance_idle()
        except (KeyboardInterrupt, RuntimeFailure):
            pass
        self._brake_all()
        self.hands_moving.clear()

    def _pace(self) -> None:
        """Wait until the wall clock catches up with simulated time (see RunOptions.pace)."""
        now = time.monotonic()
        if self._pace_origin is None or now - self._pace_last > 0.25:  # a new start after idling
            self._pace_origin = (now - self.dt / self.options.pace, self.t - self.dt)
        self._pace_last = now
        wall0, sim0 = self._pace_origin
        delay = wall0 + (self.t - sim0) / self.options.pace - now
        if delay > 0:
            time.sleep(delay)
            self._pace_last = time.monotonic()

    def _tick(self, steps: int) -> None:
        """Advance the clock by ``steps`` ticks: command every motion's setpoint, step, record."""
        self.ticks += steps
        self.t = self.ticks * self.dt
        if self.options.pace > 0:
            self._pace()
        for m in self.motions:
            q = self._setpoint(m)
            self._commanded[m.arm] = q
            self.backend.command(m.arm, q)
        self.backend.step(steps * self.dt)
        self._wrench.clear()
        if self.recorder is not None and self.ticks % self._decimation == 0:
            self._record()

    def _advance_idle(self) -> None:
        """One control tick with no statement running: the motions go on, monitors are not checked."""
        self._tick(1)
        for m in list(self.motions):
            if self.t >= m.end - 1e-9:
                self._finish(m)

    def step_idle(self, seconds: float) -> None:
        """Let simulated time pass with nothing running (the REPL's jog moves use this)."""
        for _ in range(max(1, round(seconds / self.dt))):
            self._advance_idle()

    def command_arm(self, arm: str, q: FloatArray, speed: float = 1.0) -> None:
        """Move ``arm`` to joints ``q`` along a smooth joint path at ``speed`` × its limits (a jog step)."""
        robot = self.arms[arm].spec.robot
        start = self.backend.joint_positions(arm)
        traj = traj_mod.plan(np.stack([start, np.asarray(q, dtype=float)]), self._limits(robot, speed))
        motion = _Motion(arm, traj, self.t, NO_SPAN, [], [])
        self.motions.append(motion)
        self.arms[arm].motion = motion
        deadline = self.t + traj.duration + 1.0
        while not motion.done and self.t < deadline:
            self._advance_idle()
        if not motion.done:
            self._finish(motion)

    def read_global(self, uid: int, name: str) -> Value:
        """A program-level variable's value now (through the affixments); RuntimeFailure if it has none."""
        return self._read_slot(Slot(self.globals, uid, name, (), id(self.globals)), NO_SPAN)

    def reset_arm_state(self) -> None:
        """Forget a failed input's motions (the REPL calls this after a jog fails)."""
        self._brake_all()

    def _run_ready(self) -> None:
        progress = True
        while progress:
            progress = False
            for task in list(self.tasks):
                if task.done or (task.wait is not None and not self._satisfied(task.wait)):
                    continue
                try:
                    task.wait = task.resume()
                except StopIteration:
                    task.done = True
                    task.wait = None
                progress = True
            if any(tk.done for tk in self.tasks):
                self.tasks = [tk for tk in self.tasks if not tk.done]

    def _satisfied(self, wait: _Wait) -> bool:
        if isinstance(wait, _Until):
            return self.t >= wait.time - 1e-9
        if isinstance(wait, _MotionDone):
            return wait.motion.done
        if isinstance(wait, _EventWait):
            count = self._read_slot(wait.slot, NO_SPAN)
            if count > 0:
                self._write_raw(wait.slot, count - 1)
                return True
            return False
        if isinstance(wait, _HandDone):
            return wait.arm not in self.hands_moving
        return all(tk.done for tk in wait.tasks)

    def _watching(self) -> bool:
        if any(m.enabled for m in self.monitors):
            return True
        if any(m.guards or m.force is not None or m.centering is not None for m in self.motions):
            return True
        return any(h.guards for h in self.hands_moving.values())

    def _advance(self) -> None:
        waits = [tk.wait for tk in self.tasks if not tk.done]
        timers = [w.time for w in waits if isinstance(w, _Until)]
        if not self.motions and not self.hands_moving and not timers:
            self._deadlock(waits)
        steps = 1
        if (self.backend.exact and not self.hands_moving and not self._watching() and self.recorder is None
                and self.options.pace <= 0):
            goal = min([m.end for m in self.motions] + timers + [self._time_limit + self.dt])
            steps = max(1, math.ceil((goal - self.t) / self.dt - 1e-6))
        limit = self._time_limit
        if self.t + steps * self.dt > limit:  # do not jump far past the runaway limit
            steps = max(1, math.floor((limit - self.t) / self.dt + 1e-9) + 1)
        span = self._current_span()
        self._tick(steps)
        if self.options.progress is not None and self.ticks // self._ticks_per_s != self._progress_mark:
            self._progress_mark = self.ticks // self._ticks_per_s
            self.options.progress(self.t, self._current_span())
        if not self.backend.exact:
            hits = self.backend.collisions()
            if hits:
                link, other = hits[0]
                raise RuntimeFailure(
                    "E716", f"unexpected collision: {link} touches {other}", span,
                    hint="move around it: add a via point or an approach from above")
        # monitors first: one that trips on a motion's last tick still stops it there
        self._check_guards()
        self._check_monitors()
        for m in list(self.motions):
            if m.centering is None and self.t >= m.end - 1e-9:
                self._finish(m)
        for arm in list(self.hands_moving):
            if not self.backend.gripper(arm)[1]:
                del self.hands_moving[arm]
        for m in list(self.motions):
            if (m.centering is not None and m.arm not in self.hands_moving
                    and (m.centering.settled or self.t - m.centering.started > CENTER_TIMEOUT)):
                m.traj = traj_mod.stationary(m.centering.q)  # stay where CENTER brought the arm
                m.centering = None
                self._finish(m)
        if self.t > self._time_limit:
            raise RuntimeFailure(
                "E711",
                f"the program ran for more than {self.options.max_sim_time:g} s of simulated time",
                span,
                hint="an endless loop? raise the limit with --max-sim-time",
            )

    def _record(self) -> None:
        """Hand the recorder a sample of every arm and body."""
        assert self.recorder is not None
        arms = {}
        for name in self.arms:
            q = self.backend.joint_positions(name)
            arms[name] = ArmSample(q, self._commanded.get(name, q), self._wrench_of(name),
                                   self.backend.gripper(name)[0])
        self.recorder.sample(self.t, self.ticks, arms, self.backend.object_poses())
        watched: dict[str, tuple[float, ...]] = {}
        for mon in self.monitors:
            cond = mon.node.condition
            if mon.enabled and isinstance(cond, ir.Apply) and cond.fn in ("gt", "lt", "ge", "le"):
                env = mon.env.copy()
                env.monitor_origin = mon.armed_at
                try:
                    value, limit = (float(self._ev(a, env)) for a in cond.args)
                except (RuntimeFailure, TypeError, ValueError):
                    continue
                watched[mon.node.label or f"line{mon.node.span.line}"] = (value, limit)
        for m in self.motions:
            for g in m.guards:
                for sensor in g.sensors:
                    watched[sensor] = (self._sensor(m.arm, sensor), g.low, g.high)
        if watched:
            self.recorder.monitors(self.t, watched)

    def _current_span(self) -> Span:
        """The statement the run is busy with: a moving arm's MOVE, else the last one started."""
        for m in self.motions:
            return m.span
        return self._last_span

    def _deadlock(self, waits: Sequence[_Wait | None]) -> None:
        names = sorted({w.name for w in waits if isinstance(w, _EventWait)})
        raise RuntimeFailure(
            "E709",
            "deadlock: every task is waiting"
            + (f" for {', '.join(repr(n) for n in names)}, which nobody will SIGNAL" if names else ""),
            self._last_span,
        )

    _last_span: Span = NO_SPAN

    # ------------------------------------------------------------------ events
    def _event(self, span: Span, kind: str, text: str) -> None:
        ev = RunEvent(round(self.t, 6), span.file, span.line, kind, text)
        if kind != "trace" or self.options.trace:
            self.events.append(ev)
        if self.on_event is not None:
            self.on_event(ev)
        if self.recorder is not None:
            self.recorder.event(ev)

    # ------------------------------------------------------------------ statements
    def _block(self, body: Sequence[ir.Stmt], env: _Env, top: bool = False) -> _Gen:
        benv = env.copy()
        benv.block_monitors = []
        try:
            for stmt in body:
                yield from self._stmt(stmt, benv)
        finally:
            for mon in benv.block_monitors:
                if mon in self.monitors:
                    self.monitors.remove(mon)

    def _stmt(self, stmt: ir.Stmt, env: _Env) -> _Gen:
        self.statements += 1
        self._last_span = stmt.span
        if self.statements > self._statement_limit:
            raise RuntimeFailure(
                "E711",
                f"the program executed more than {self.options.max_statements} statements",
                stmt.span,
                hint="an endless loop?",
            )
        if (self.options.trace or self.recorder is not None) and not isinstance(stmt, ir.Block | ir.Declare):
            self._event(stmt.span, "trace", self._source_text(stmt.span))
        handler = _HANDLERS[type(stmt)]
        yield from handler(self, stmt, env)

    def _source_text(self, span: Span) -> str:
        src = self.sources.get(span.file)
        if src is None or span.line <= 0:
            return ""
        line: str = src.line(span.line)
        return line.strip()[:100]

    def _s_declare(self, s: ir.Declare, env: _Env) -> _Gen:
        store = self._store(s.var, env)
        if s.bounds:
            bounds = []
            for lo_e, hi_e in s.bounds:
                lo = yield from self._evg(lo_e, env)
                hi = yield from self._evg(hi_e, env)
                bounds.append((_index(lo, lo_e.span), _index(hi, hi_e.span)))
            elem = s.var.type.element if isinstance(s.var.type, t.ArrayType) else s.var.type
            store[s.var.uid] = ArrayValue(s.var.name, tuple(bounds), initial_value(elem))
        else:
            store[s.var.uid] = initial_value(s.var.type)
        self.tree.unfix(Slot(store, s.var.uid, s.var.name, (), id(store)))
        return None

    def _s_assign(self, s: ir.Assign, env: _Env) -> _Gen:
        value = yield from self._evg(s.value, env)
        slot = yield from self._slot(s.target, env)
        self._assign(slot, copy_value(value), s.span)

    def _s_block(self, s: ir.Block, env: _Env) -> _Gen:
        yield self._block(s.body, env)

    def _s_if(self, s: ir.If, env: _Env) -> _Gen:
        cond = yield from self._evg(s.condition, env)
        yield self._block(s.then if cond else s.else_, env)

    def _s_while(self, s: ir.While, env: _Env) -> _Gen:
        while (yield from self._evg(s.condition, env)):
            yield self._block(s.body, env)
            self._count(s.span)

    def _s_do_until(self, s: ir.DoUntil, env: _Env) -> _Gen:
        while True:
            yield self._block(s.body, env)
            self._count(s.span)
            if (yield from self._evg(s.condition, env)):
                break

    def _count(self, span: Span) -> None:
        self.statements += 1
        if self.statements > self._statement_limit:
            raise RuntimeFailure(
                "E711",
                f"the program executed more than {self.options.max_statements} statements",
                span,
                hint="an endless loop?",
            )

    def _s_for(self, s: ir.For, env: _Env) -> _Gen:
        start = _finite((yield from self._evg(s.start, env)), s.start.span, "a FOR loop's start")
        step = _finite((yield from self._evg(s.step, env)), s.step.span, "a FOR loop's STEP")
        until = _finite((yield from self._evg(s.until, env)), s.until.span, "a FOR loop's UNTIL")
        if step == 0:
            raise RuntimeFailure("E705", "a FOR loop with STEP 0 never ends", s.step.span)
        slot = yield from self._slot(s.var, env)
        v = start
        while (v <= until + 1e-12) if step > 0 else (v >= until - 1e-12):
            self._assign(slot, v, s.span)
            yield self._block(s.body, env)
            self._count(s.span)
            v = self._read_slot(slot, s.span) + step

    def _s_case(self, s: ir.Case, env: _Env) -> _Gen:
        sel = yield from self._evg(s.selector, env)
        k = _index(sel, s.selector.span, "a CASE selector")
        for arm in s.arms:
            if k in arm.labels:
                yield self._block(arm.body, env)
                return
        labels = sorted(x for a in s.arms for x in a.labels)
        raise RuntimeFailure("E707", f"no CASE arm for {sel:g} (the arms are {labels})", s.selector.span)

    def _s_cobegin(self, s: ir.Cobegin, env: _Env) -> _Gen:
        children = []
        for i, branch in enumerate(s.branches):
            task = _Task(self._block(branch, env), f"branch {i + 1} of the COBEGIN at line {s.span.line}")
            children.append(task)
            self.tasks.append(task)
        yield _Join(children)

    def _s_move(self, s: ir.MoveStmt, env: _Env) -> _Gen:
        motion = yield from self._plan_move(s.move, env, s.span)
        if motion is None:
            return
        yield _MotionDone(motion)

    def _s_hand(self, s: ir.Hand, env: _Env) -> _Gen:
        arm = self._arm_of_hand(s.hand.name, s.hand.span)
        lo, hi = arm.spec.hand_range
        current, _ = self.backend.gripper(arm.spec.name)
        if s.width is None:
            goal = hi if s.op == "open" else lo
        else:
            width = yield from self._evg(s.width, env)
            goal = float(width) + (current if s.op == "move_by" else 0.0)
            if not lo - 1e-9 <= goal <= hi + 1e-9:
                raise RuntimeFailure(
                    "E701",
                    f"{s.hand.name} opens from {lo * 1e3:g} to {hi * 1e3:g} mm; "
                    f"{goal * 1e3:.1f} mm is outside",
                    s.width.span,
                )
        guards = yield from self._guards(s.guards, env)
        self.backend.command_gripper(arm.spec.name, goal)
        wait = _HandDone(arm.spec.name, guards)
        if not self.backend.gripper(arm.spec.name)[1]:
            return  # already there
        self.hands_moving[arm.spec.name] = wait
        yield wait

    def _s_center(self, s: ir.Center, env: _Env) -> _Gen:
        # close the hand; on a physical backend the arm yields along the fingers' axis meanwhile
        # (see _center_step); on the exact kinematic one there is nothing to centre on
        spec = (
            self._arm(s.arm.name, s.arm.span).spec
            if s.arm.kind == "arm"
            else self._arm_of_hand(s.arm.name, s.arm.span).spec
        )
        self.backend.command_gripper(spec.name, spec.hand_range[0])
        wait = _HandDone(spec.name, [])
        self.hands_moving[spec.name] = wait
        state = self.arms[spec.name]
        if not self.backend.exact and state.motion is None:
            # the arm complies sideways while the fingers close, so both end up touching
            q = self.backend.joint_positions(spec.name)
            robot = spec.robot
            hold = traj_mod.stationary(q)
            centring = _Centering(robot, robot.fk(q), q, started=self.t)
            motion = _Motion(spec.name, hold, self.t, s.span, [], [], centering=centring)
            motion.limits = self._limits(robot, 1.0)
            state.motion = motion
            self.motions.append(motion)
            yield wait
            yield _MotionDone(motion)  # the arm may still be centring after the fingers stop
            return
        yield wait

    def _s_stop(self, s: ir.Stop, env: _Env) -> _Gen:
        if s.arm is not None:
            state = self._arm(s.arm.name, s.arm.span)
            if state.motion is not None:
                self._stop(state.motion)
        elif env.motion is not None:
            self._stop(env.motion)
        else:
            for m in list(self.motions):
                self._stop(m)
        return None
        yield

    def _s_affix(self, s: ir.Affix, env: _Env) -> _Gen:
        child = yield from self._slot(s.child, env)
        if isinstance(s.parent, ir.Device):
            self._arm(s.parent.name, s.parent.span)
            parent: Slot | str = s.parent.name
        else:
            parent = yield from self._slot(s.parent, env)
            if parent.key == child.key or self.tree.would_cycle(child, parent):
                raise RuntimeFailure(
                    "E714", f"affixing {child.label} to {parent.label} would make it follow itself", s.span
                )
        parent_world = self._world_of_parent(parent, s.span)
        if s.at is not None:
            rel = yield from self._evg(s.at, env)
        else:
            rel = rigid_inverse(parent_world) @ self._read_slot(child, s.child.span)
        self.tree.affix(Link(child, parent, np.array(rel, dtype=float), s.rigid))
        root, chain = self.tree.root(child)
        if isinstance(root, str):
            total = np.eye(4)
            for link in chain:
                total = total @ link.relation
            self.backend.attach(root, child.label, total)

    def _s_unfix(self, s: ir.Unfix, env: _Env) -> _Gen:
        child = yield from self._slot(s.child, env)
        link = self.tree.link_of(child)
        if isinstance(s.parent, ir.Device):
            parent_label = s.parent.name
        else:
            parent_slot = yield from self._slot(s.parent, env)
            parent_label = parent_slot.label
        if link is None or link.parent_label.lower() != parent_label.lower():
            raise RuntimeFailure("E714", f"{child.label} is not affixed to {parent_label}", s.span)
        world = self._read_slot(child, s.span)
        self.tree.unfix(child)
        self._write_raw(child, world)
        self.backend.detach(child.label)

    def _s_arm_monitor(self, s: ir.ArmMonitor, env: _Env) -> _Gen:
        self._arm_monitor(s.monitor, env, env.block_monitors)
        return None
        yield

    def _arm_monitor(self, node: ir.Monitor, env: _Env, owner: list[_ActiveMonitor] | None) -> _ActiveMonitor:
        enabled = not node.deferred
        self.monitor_enabled[node.uid] = enabled
        mon = _ActiveMonitor(node, env, self.t, enabled)
        self.monitors.append(mon)
        if owner is not None:
            owner.append(mon)
        return mon

    def _s_enable(self, s: ir.Enable | ir.Disable, env: _Env) -> _Gen:
        on = isinstance(s, ir.Enable)
        self.monitor_enabled[s.monitor] = on
        for mon in self.monitors:
            if mon.node.uid == s.monitor:
                mon.enabled = on
                if on:
                    mon.armed_at = self.t
        return None
        yield

    def _s_signal(self, s: ir.Signal, env: _Env) -> _Gen:
        slot = yield from self._slot(s.event, env)
        self._write_raw(slot, self._read_slot(slot, s.span) + 1)

    def _s_wait(self, s: ir.Wait, env: _Env) -> _Gen:
        slot = yield from self._slot(s.event, env)
        count = self._read_slot(slot, s.span)
        if count > 0:
            self._write_raw(slot, count - 1)
            return
        yield _EventWait(slot, slot.label)

    def _s_pause(self, s: ir.Pause, env: _Env) -> _Gen:
        d = _finite((yield from self._evg(s.duration, env)), s.duration.span, "a PAUSE's time")
        if d < 0:
            raise RuntimeFailure("E705", f"PAUSE for a negative time ({d:g} s)", s.duration.span)
        self._within_time(d, s.duration.span, "PAUSE")
        if d > 0:
            yield _Until(self.t + d)

    def _text(self, items: Sequence[ir.Expr], env: _Env) -> Generator[_Wait | _Gen, Any, str]:
        parts = []
        for item in items:
            v = yield from self._evg(item, env)
            parts.append(format_value(v, item.type))
        return "".join(parts)

    def _s_abort(self, s: ir.Abort, env: _Env) -> _Gen:
        text = yield from self._text(s.items, env)
        raise ProgramAborted(text or "ABORT", s.span)

    def _s_print(self, s: ir.Print, env: _Env) -> _Gen:
        text = yield from self._text(s.items, env)
        self._event(s.span, "print", text)

    def _s_prompt(self, s: ir.Prompt, env: _Env) -> _Gen:
        text = yield from self._text(s.items, env)
        self._event(s.span, "prompt", text)
        if self.options.read_line is not None:
            self.options.read_line(text)
        elif self._answers:
            self._answers.pop(0)
        else:
            raise RuntimeFailure(
                "E712",
                "PROMPT waits for the operator, and this run is headless",
                s.span,
                hint="give the answers with --answer TEXT (once per PROMPT)",
            )

    def _s_call(self, s: ir.CallProc, env: _Env) -> _Gen:
        yield from self._call(s.proc, s.args, env, s.span)

    def _s_effect(self, s: ir.Effect, env: _Env) -> _Gen:
        if s.fn == "speed":
            f = yield from self._evg(s.args[0], env)
            if not isinstance(f, int | float) or not 0 < f <= 1:
                raise RuntimeFailure(
                    "E715", f"SPEED takes a fraction of the maximum speed in (0, 1], not {f}", s.args[0].span
                )
            self.aml_speed = float(f)
            return
        if self.options.guide is not None:
            joints = tuple(int(v) for v in (self._ev(a, env) for a in s.args) if isinstance(v, int | float))
            self.options.guide(self._default_arm(), joints)
            return
        raise RuntimeFailure(
            "E712",
            "GUIDE moves the arm by hand from a teach pendant; a headless run has no operator",
            s.span,
            hint="teach positions in the REPL instead",
        )

    def _s_return(self, s: ir.Return, env: _Env) -> _Gen:
        value = None
        if s.value is not None:
            value = yield from self._evg(s.value, env)
        raise _Return(value)

    # ------------------------------------------------------------------ procedures
    def _call(self, uid: int, args: Sequence[ir.Expr], env: _Env, span: Span) -> _Gen:
        proc = self.procs[uid]
        self._check_depth(proc, env, span)
        store: dict[int, Value] = {}
        for param, arg in zip(proc.params, args, strict=False):
            if param.by_reference and isinstance(arg, ir.Var | ir.Element):
                slot = yield from self._slot(arg, env)
                store[param.var.uid] = Ref(slot)
            else:
                v = yield from self._evg(arg, env)
                store[param.var.uid] = copy_value(v)
        return (yield self._enter(proc, store, env, span))

    def _check_depth(self, proc: ir.Procedure, env: _Env, span: Span) -> None:
        if env.depth >= self.options.max_depth:
            raise RuntimeFailure(
                "E708",
                f"calls of {proc.name} nested more than {self.options.max_depth} deep",
                span,
                hint="a recursion without an end?",
            )

    def _enter(self, proc: ir.Procedure, store: dict[int, Value], env: _Env, span: Span) -> _Gen:
        """Run ``proc``'s body in a new activation holding ``store`` (its parameters)."""
        callee = _Env({**env.stores, proc.uid: store}, env.depth + 1)
        callee.arm = env.arm
        try:
            yield self._block(proc.body, callee)
        except _Return as r:
            return r.value
        if proc.result is not None and self.program.dialect == "al":
            raise RuntimeFailure("E705", f"{proc.name} ended without RETURN(value)", span)
        return None

    # ------------------------------------------------------------------ storage
    def _store(self, var: ir.Var, env: _Env) -> dict[int, Value]:
        store = env.stores.get(var.owner)
        return store if store is not None else self.globals

    def _slot(self, target: ir.Expr, env: _Env) -> Generator[_Wait | _Gen, Any, Slot]:
        if isinstance(target, ir.Var):
            store = self._store(target, env)
            v = store.get(target.uid)
            if isinstance(v, Ref):
                return v.slot
            return Slot(store, target.uid, target.name, (), id(store))
        if isinstance(target, ir.Element):
            base = yield from self._slot(target.array, env)
            idx = []
            for i in target.indices:
                k = yield from self._evg(i, env)
                idx.append(_index(k, i.span))
            return Slot(base.store, base.uid, base.name, tuple(idx), base.store_id)
        raise RuntimeFailure("E714", "this is not a variable", target.span)

    def _read_slot(self, slot: Slot, span: Span) -> Value:
        if self.tree:
            link = self.tree.link_of(slot)
            if link is not None:
                return self._world_of_parent(link.parent, span) @ link.relation
        v = slot.store.get(slot.uid, _MISSING)
        if slot.index:
            if isinstance(v, ArrayValue):
                try:
                    return v.get(slot.index)
                except IndexError as exc:
                    raise RuntimeFailure("E705", str(exc), span) from None
                except KeyError as exc:
                    raise RuntimeFailure("E706", str(exc.args[0]), span) from None
            if isinstance(v, tuple):
                try:
                    return FUNCTIONS["aml.item"](v, *slot.index)
                except EvaluationError as exc:
                    raise RuntimeFailure("E705", str(exc), span) from None
            raise RuntimeFailure("E705", f"{slot.name} is not an array", span)
        if v is _MISSING or v is None:
            if slot.name.upper() == "SPEED_FACTOR":
                return 1.0
            if slot.store is self.globals and slot.name.lower() in self.cell.frames:
                frame = self.cell.frames[slot.name.lower()].copy()  # a named frame of the cell
                slot.store[slot.uid] = frame
                return frame
            raise RuntimeFailure(
                "E706", f"'{slot.name}' has no value yet", span, hint=f"assign it first: {slot.name} ← …"
            )
        return v

    def _write_raw(self, slot: Slot, value: Value) -> None:
        if slot.index:
            arr = slot.store.get(slot.uid)
            if isinstance(arr, ArrayValue):
                try:
                    arr.set(slot.index, value)
                except IndexError as exc:
                    raise RuntimeFailure("E705", str(exc), self._last_span) from None
                return
            try:
                slot.store[slot.uid] = replaced(arr, list(slot.index), value)
            except EvaluationError as exc:
                raise RuntimeFailure("E705", str(exc), self._last_span) from None
            return
        slot.store[slot.uid] = value

    def _assign(self, slot: Slot, value: Value, span: Span) -> None:
        link = self.tree.link_of(slot)
        if link is None:
            self._write_raw(slot, value)
            return
        parent_world = self._world_of_parent(link.parent, span)
        if not link.rigid:
            self.tree.affix(Link(slot, link.parent, rigid_inverse(parent_world) @ value, False))
            return
        if isinstance(link.parent, str):
            raise RuntimeFailure(
                "E714",
                f"{slot.label} is rigidly affixed to {link.parent}: it moves with the arm",
                span,
                hint=f"MOVE {slot.label} TO … moves the arm so that it gets there",
            )
        self._assign(link.parent, value @ rigid_inverse(link.relation), span)

    def _world_of_parent(self, parent: Slot | str, span: Span) -> FloatArray:
        if isinstance(parent, str):
            return self._arm_pose(parent)
        return np.asarray(self._read_slot(parent, span), dtype=float)

    # ------------------------------------------------------------------ arms and sensors
    def _arm(self, name: str, span: Span) -> _ArmState:
        state = self.arms.get(name.lower())
        if state is None:
            raise RuntimeFailure(
                "E713",
                f"the workcell '{self.cell.name}' has no arm {name}",
                span,
                hint=f"its arms: {', '.join(self.arms)}",
            )
        return state

    def _arm_of_hand(self, name: str, span: Span) -> _ArmState:
        spec = self.cell.arm_of_hand(name.lower())
        if spec is None:
            raise RuntimeFailure(
                "E713",
                f"the workcell '{self.cell.name}' has no hand {name}",
                span,
                hint=f"its hands: {', '.join(a.hand for a in self.cell.arms.values())}",
            )
        return self.arms[spec.name]

    def _default_arm(self) -> str:
        return next(iter(self.arms))

    def _arm_pose(self, arm: str) -> FloatArray:
        robot = self.arms[arm].spec.robot
        return robot.fk(self.backend.joint_positions(arm))

    def _wrench_of(self, arm: str) -> FloatArray:
        w = self._wrench.get(arm)
        if w is None:
            w = self._wrench[arm] = self.backend.wrench(arm)
        return w

    # ------------------------------------------------------------------ expressions
    def _has_call(self, e: ir.Expr) -> bool:
        key = id(e)
        known = self._call_cache.get(key)
        if known is None:
            if isinstance(e, ir.CallValue):
                known = True
            elif isinstance(e, ir.Apply):
                known = e.fn == "aml.apply" or any(self._has_call(a) for a in e.args)
            elif isinstance(e, ir.Aggregate):
                known = any(self._has_call(a) for a in e.items)
            elif isinstance(e, ir.Conditional):
                known = any(self._has_call(a) for a in (e.condition, e.then, e.else_))
            elif isinstance(e, ir.Element):
                known = any(self._has_call(a) for a in e.indices)
            else:
                known = False
            self._call_cache[key] = known
        return known

    def _evg(self, e: ir.Expr, env: _Env) -> _Gen:
        """Evaluate ``e``; a generator because a procedure called in it may move the arm."""
        if not self._has_call(e):
            return self._ev(e, env)
        if isinstance(e, ir.CallValue):
            return (yield from self._call(e.proc, e.args, env, e.span))
        if isinstance(e, ir.Conditional):
            c = yield from self._evg(e.condition, env)
            return (yield from self._evg(e.then if c else e.else_, env))
        if isinstance(e, ir.Aggregate):
            items = []
            for i in e.items:
                v = yield from self._evg(i, env)
                items.append(v)
            return self._aggregate(tuple(items), e)
        if isinstance(e, ir.Element):
            slot = yield from self._slot(e, env)
            return self._read_slot(slot, e.span)
        assert isinstance(e, ir.Apply)
        args = []
        for a in e.args:
            v = yield from self._evg(a, env)
            args.append(v)
        if e.fn == "aml.apply":
            name, arguments = args
            proc = self.proc_by_name.get(str(name).lower())
            if proc is not None:
                return (yield from self._call_values(proc, list(arguments), env, e.span))
            return self._apply_builtin(e, "aml." + str(name).lower(), list(arguments), env)
        return self._apply(e, args, env)

    def _call_values(self, proc: ir.Procedure, values: list[Value], env: _Env, span: Span) -> _Gen:
        """Call an AML SUBR through APPLY: its arguments are values already (by value)."""
        if len(values) != len(proc.params):
            raise RuntimeFailure(
                "E715", f"{proc.name} takes {len(proc.params)} arguments, got {len(values)}", span
            )
        self._check_depth(proc, env, span)
        store = {p.var.uid: copy_value(v) for p, v in zip(proc.params, values, strict=True)}
        return (yield self._enter(proc, store, env, span))

    def _ev(self, e: ir.Expr, env: _Env) -> Value:
        tp = type(e)
        if tp is ir.Const:
            return e.value  # type: ignore[union-attr]
        if tp is ir.Var:
            var: ir.Var = e  # type: ignore[assignment]
            store = env.stores.get(var.owner)
            if store is None:
                store = self.globals
            v = store.get(var.uid, _MISSING)
            if self.tree or isinstance(v, Ref) or v is _MISSING or v is None:
                slot = v.slot if isinstance(v, Ref) else Slot(store, var.uid, var.name, (), id(store))
                return self._read_slot(slot, var.span)
            return v
        if tp is ir.Apply:
            a: ir.Apply = e  # type: ignore[assignment]
            return self._apply(a, [self._ev(x, env) for x in a.args], env)
        if tp is ir.Element:
            el: ir.Element = e  # type: ignore[assignment]
            store = self._store(el.array, env)
            base = store.get(el.array.uid)
            slot = (
                base.slot
                if isinstance(base, Ref)
                else Slot(store, el.array.uid, el.array.name, (), id(store))
            )
            idx = tuple(_index(self._ev(i, env), i.span) for i in el.indices)
            return self._read_slot(Slot(slot.store, slot.uid, slot.name, idx, slot.store_id), el.span)
        if tp is ir.Global:
            g: ir.Global = e  # type: ignore[assignment]
            return self._global(g)
        if tp is ir.Device:
            d: ir.Device = e  # type: ignore[assignment]
            if d.kind == "arm":
                self._arm(d.name, d.span)
                return self._arm_pose(d.name.lower())
            state = self._arm_of_hand(d.name, d.span)
            return self.backend.gripper(state.spec.name)[0]
        if tp is ir.CurrentLocation:
            if env.here is None:
                raise RuntimeFailure("E705", "⊗ has a value only inside a MOVE", e.span)
            return env.here.copy()
        if tp is ir.Aggregate:
            ag: ir.Aggregate = e  # type: ignore[assignment]
            return self._aggregate(tuple([self._ev(i, env) for i in ag.items]), ag)
        if tp is ir.Conditional:
            c: ir.Conditional = e  # type: ignore[assignment]
            return self._ev(c.then if self._ev(c.condition, env) else c.else_, env)
        raise RuntimeFailure(
            "E705", "a procedure call cannot be evaluated here (in a monitor condition)", e.span
        )

    @staticmethod
    def _aggregate(items: tuple[Value, ...], e: ir.Aggregate) -> tuple[Value, ...]:
        try:
            return aggregate(items)
        except EvaluationError as exc:
            raise RuntimeFailure("E705", str(exc), e.span) from None

    def _global(self, g: ir.Global) -> Value:
        make = GLOBALS.get(g.name)
        if make is not None:
            return make()
        if g.name in ("bpark", "ypark"):
            arm = "barm" if g.name == "bpark" else "yarm"
            state = self._arm(arm, g.span)
            robot = state.spec.robot
            return robot.fk(robot.posture(state.spec.park))
        raise RuntimeFailure("E705", f"{g.name} has no value in this workcell", g.span)

    def _apply(self, e: ir.Apply, args: list[Value], env: _Env) -> Value:
        fn = FUNCTIONS.get(e.fn)
        if fn is None:
            return self._apply_builtin(e, e.fn, args, env)
        try:
            return fn(*args)
        except EvaluationError as exc:
            raise RuntimeFailure("E705", str(exc), e.span) from None
        except ZeroDivisionError:
            raise RuntimeFailure("E705", "division by zero", e.span) from None
        except (ValueError, TypeError, OverflowError, IndexError) as exc:
            raise RuntimeFailure("E705", f"{e.fn}: {exc}", e.span) from None

    def _apply_builtin(self, e: ir.Apply, fn: str, args: list[Value], env: _Env) -> Value:
        arm = env.arm or self._default_arm()
        if fn == "force" or fn == "torque":
            axis = np.asarray(args[0], dtype=float)
            w = self._wrench_of(arm)
            return float(np.dot(w[:3] if fn == "force" else w[3:], axis))
        if fn == "elapsed":
            # DURATION in a condition: since the MOVE began, or since the monitor was armed
            mon = env.monitor_origin
            origin = env.motion.t0 if env.motion is not None else (mon if mon is not None else 0.0)
            return self.t - origin
        if fn == "aml.monitor":
            sensors, kind, low, high = args
            names = tuple(sensors) if isinstance(sensors, tuple) else (str(sensors),)
            return MonitorValue(names, int(kind), float(low), float(high))
        if fn == "aml.qmonitor":
            m = args[0]
            if not isinstance(m, MonitorValue):
                raise RuntimeFailure("E715", "QMONITOR takes a monitor (made by MONITOR)", e.args[0].span)
            return 1.0 if m.tripped else 0.0
        if fn in ("aml.qposition", "aml.where"):
            state = self.arms[arm]
            robot = state.spec.robot
            q = self.backend.joint_positions(arm)
            picks = args if fn == "aml.qposition" else [float(i + 1) for i in range(robot.dof)]
            out = []
            for p in picks:
                if p == "GRIPPER":
                    out.append(self.backend.gripper(arm)[0] / INCH)
                else:
                    j = int(p) - 1
                    out.append(q[j] / (INCH if not robot.rows[j].is_revolute else _DEG))
            return out[0] if len(out) == 1 and fn == "aml.qposition" else tuple(out)
        if fn == "aml.where_frame":
            return self._arm_pose(arm)
        raise RuntimeFailure("E705", f"the operation {fn} is not available here", e.span)

    # ------------------------------------------------------------------ monitors
    def _guards(
        self, exprs: Sequence[ir.Expr], env: _Env
    ) -> Generator[_Wait | _Gen, Any, list[MonitorValue]]:
        out = []
        for g in exprs:
            m = yield from self._evg(g, env)
            if not isinstance(m, MonitorValue):
                raise RuntimeFailure(
                    "E715",
                    "a MOVE's third argument is a monitor (made by MONITOR) "
                    "or <speed, acceleration, deceleration>",
                    g.span,
                )
            m.tripped = False
            out.append(m)
        return out

    def _sensor(self, arm: str, name: str) -> float:
        if name in ("SLP", "SLR"):
            left, right = self.backend.pinch(arm)
            return (left if name == "SLP" else right) / OUNCE_FORCE
        w = self._wrench_of(arm)
        r = self._arm_pose(arm)[:3, :3]
        local = np.concatenate([r.T @ w[:3], r.T @ w[3:]])
        index = ("FX", "FY", "FZ", "TX", "TY", "TZ").index(name)
        return float(local[index]) / (OUNCE_FORCE if index < 3 else OUNCE_FORCE * INCH)

    def _check_guards(self) -> None:
        for m in list(self.motions):
            if m.guards and not m.stopped:
                for g in m.guards:
                    if any(g.trips(self._sensor(m.arm, s)) for s in g.sensors):
                        g.tripped = True
                        self._event(m.span, "monitor", f"monitor <{', '.join(g.sensors)}> tripped")
                        self._stop(m)
                        break
        for arm, wait in list(self.hands_moving.items()):
            for g in wait.guards:
                if any(g.trips(self._sensor(arm, s)) for s in g.sensors):
                    g.tripped = True
                    opening, _ = self.backend.gripper(arm)
                    self.backend.command_gripper(arm, opening)
                    del self.hands_moving[arm]
                    break

    def _check_monitors(self) -> None:
        for mon in list(self.monitors):
            if not mon.enabled:
                continue
            env = mon.env
            cond_env = env.copy()
            cond_env.monitor_origin = mon.armed_at
            if self._ev(mon.node.condition, cond_env):
                mon.enabled = False
                label = f"{mon.node.label}: " if mon.node.label else ""
                self._event(mon.node.span, "monitor", f"{label}monitor at line {mon.node.span.line} fired")
                self.tasks.append(
                    _Task(self._block(mon.node.action, env), f"monitor at line {mon.node.span.line}")
                )

    def _stop(self, m: _Motion) -> None:
        if m.stopped or m.done:
            return
        if m.centering is not None:
            m.traj = traj_mod.stationary(m.centering.q)
            m.centering = None
        q, qd, qdd = (
            m.traj.sample(self.t - m.t0)
            if m.force is None
            else (m.force.q, np.zeros_like(m.force.q), np.zeros_like(m.force.q))
        )
        limits = m.limits or self._limits(self.arms[m.arm].spec.robot, 1.0)
        try:
            m.traj = traj_mod.brake(q, qd, qdd, limits)
        except TrajectoryError:
            m.traj = traj_mod.stationary(q)  # cannot happen within finite limits: stop at once
        m.t0 = self.t
        m.force = None
        m.guards = []
        m.stopped = True
        if m.traj.duration <= 0:
            self._finish(m)

    def _finish(self, m: _Motion) -> None:
        m.done = True
        if m in self.motions:
            self.motions.remove(m)
        for mon in m.monitors:
            if mon in self.monitors:
                self.monitors.remove(mon)
        state = self.arms[m.arm]
        if state.motion is m:
            state.motion = None
        self.backend.command(m.arm, m.traj.end if m.force is None else m.force.q)

    # ------------------------------------------------------------------ motion
    def _limits(self, robot: Robot, scale: float) -> Limits:
        return traj_mod.limits_of(robot, scale)

    def _setpoint(self, m: _Motion) -> FloatArray:
        if m.centering is not None:
            return self._center_step(m)
        if m.force is None:
            return m.traj.position(self.t - m.t0)
        return self._force_step(m)

    def _center_step(self, m: _Motion) -> FloatArray:
        c = m.centering
        assert c is not None
        left, right = self.backend.pinch(m.arm)
        if left > CENTER_TOUCH and right > CENTER_TOUCH:
            # both fingers on the body: bring the hand's centre line to the body's, which lies
            # half the fingers' difference away (the left finger is on the hand's +y side)
            fl, fr = self.backend.finger_positions(m.arm)
            rate = (fl - fr) / 2 * CENTER_GAIN
            c.settled = abs(fl - fr) < 2e-4
        else:
            # one finger touching: yield to it, the body is on its side
            rate = (left - right) * CENTER_ADMITTANCE
            c.settled = False
        rate = max(-CENTER_MAX_SPEED, min(CENTER_MAX_SPEED, rate))
        c.offset += rate * self.dt
        pose = c.pose.copy()
        pose[:3, 3] += c.pose[:3, 1] * c.offset
        result = c.robot.ik(pose, near=c.q)
        if result.status is IKStatus.OK and result.q is not None:
            c.q = result.q
        return c.q

    def _subject(
        self, subject: ir.Expr, env: _Env, span: Span
    ) -> Generator[_Wait | _Gen, Any, tuple[str, FloatArray, str]]:
        if isinstance(subject, ir.Device):
            state = self._arm(subject.name, subject.span)
            return state.spec.name, np.eye(4), subject.name
        slot = yield from self._slot(subject, env)
        root, chain = self.tree.root(slot)
        if not isinstance(root, str):
            raise RuntimeFailure(
                "E714",
                f"{slot.label} is not affixed to an arm, so no arm can move it",
                subject.span,
                hint=f"AFFIX {slot.label} TO barm RIGIDLY first (after grasping it)",
            )
        total = np.eye(4)
        for link in chain:
            total = total @ link.relation
        return root, total, slot.label

    def _plan_move(self, mv: ir.Move, env: _Env, span: Span) -> Generator[_Wait | _Gen, Any, _Motion | None]:
        arm_name, rel, _ = yield from self._subject(mv.subject, env, span)
        state = self.arms[arm_name]
        if state.motion is not None and not state.motion.done:
            other = state.motion.span
            raise RuntimeFailure(
                "E710",
                f"{arm_name} is already moving (the MOVE at line {other.line}); "
                "two tasks cannot command one arm at once",
                span,
            )
        robot = state.spec.robot
        q0 = self.backend.joint_positions(arm_name)
        start_tool = robot.fk(q0)
        menv = env.copy()
        menv.here = start_tool @ rel
        menv.arm = arm_name
        inv_rel = rigid_inverse(rel)
        speed = self.aml_speed if self.program.dialect == "aml" else 1.0
        limits = self._limits(robot, speed)
        if mv.profile is not None:
            limits = yield from self._profile_limits(mv, robot, limits, menv)
        config = ArmConfig.parse(",".join(mv.config)) if mv.config else None
        pieces: list[_Piece] = [_Piece("joint", [q0])]
        k = 1.0
        if mv.speed_factor is not None:
            k = float((yield from self._evg(mv.speed_factor, menv)))
        else:
            k = float(self._speed_factor())
        if not k > 0 or not math.isfinite(k):
            raise RuntimeFailure(
                "E703",
                f"SPEED_FACTOR must be a positive number, not {k:g}",
                mv.speed_factor.span if mv.speed_factor is not None else span,
            )
        # force-controlled motion is Cartesian by nature: its nominal path is a straight line
        straight_all = mv.path == "straight" or bool(mv.forces)
        if isinstance(mv.target, ir.JointTarget):
            goal = q0.copy()
            for j, e in zip(mv.target.joints, mv.target.values, strict=True):
                v = _finite((yield from self._evg(e, menv)), e.span, "a joint target")
                if not 1 <= j <= robot.dof:
                    raise RuntimeFailure("E701", f"{robot.name} has joints 1 to {robot.dof}, not {j}", e.span)
                goal[j - 1] = goal[j - 1] + v if mv.target.relative else v
            problems = robot.limit_violations(goal)
            if problems:
                p = problems[0]
                jt = robot.joints[p.index]
                raise RuntimeFailure(
                    "E701",
                    f"joint {p.index + 1} would reach {_fmt(jt, p.value)}, range is "
                    f"{_fmt(jt, p.lower, False)}…{_fmt(jt, p.upper)}",
                    mv.target.span if mv.target.span != NO_SPAN else span,
                )
            pieces[-1].add(goal, None)
        else:
            dest = yield from self._evg(mv.target.pose, menv)
            dest = _finite_pose(dest, mv.target.span if mv.target.span != NO_SPAN else span, "the target")
            parked = (
                isinstance(mv.target.pose, ir.Global)
                and mv.target.pose.name in ("bpark", "ypark")
                and isinstance(mv.subject, ir.Device)
            )
            points: list[tuple[FloatArray, bool, Span, float | None, ir.Expr | None]] = []
            if mv.departure is not None and not mv.directly:
                dep = yield from self._deproach(mv.departure, menv.here, menv)
                if dep is not None:
                    points.append((dep @ inv_rel, True, mv.departure.span, None, None))
            for via in mv.via:
                pose = _finite_pose((yield from self._evg(via.pose, menv)), via.span, "a via point")
                d = None
                if via.duration is not None:
                    d = self._duration((yield from self._evg(via.duration, menv)), k, via.duration.span,
                                       "WHERE DURATION", exact=True)
                points.append((pose @ inv_rel, straight_all, via.span, d, via.velocity))
            final_straight = straight_all
            if mv.approach is not None and not mv.directly:
                app = yield from self._deproach(mv.approach, dest, menv)
                if app is not None:
                    points.append((app @ inv_rel, straight_all, mv.approach.span, None, None))
                    final_straight = True
            points.append((dest @ inv_rel, final_straight, mv.target.span, None, None))
            q_prev = q0
            for n, (pose, straight, pspan, d, vel) in enumerate(points):
                last = n == len(points) - 1
                where = pspan if pspan != NO_SPAN else span
                if last and parked:
                    q_prev = robot.posture(state.spec.park)
                    _joint_piece(pieces).add(q_prev, None)
                    continue
                if straight:
                    if d is not None:
                        raise RuntimeFailure(
                            "E703", "WHERE DURATION on a straight segment is not supported", where
                        )
                    try:
                        path = straight_line(robot, q_prev, pose)
                    except PathError as exc:
                        raise RuntimeFailure("E704", str(exc), where) from None
                    pieces.append(_Piece("path", list(path.joints)))
                    q_prev = path.joints[-1]
                else:
                    q_prev = self._solve(robot, pose, config, q_prev, where)
                    piece = _joint_piece(pieces)
                    piece.add(q_prev, d, where)
                    if vel is not None and not last:
                        tool_v = _finite_array((yield from self._evg(vel, menv)), vel.span, "WHERE VELOCITY")
                        piece.velocities[len(piece.points) - 1] = self._joint_velocity(
                            robot, pose, q_prev, tool_v, where
                        )
        duration = None
        relation = "exactly"
        if mv.duration is not None:
            relation = mv.duration.relation
            duration = self._duration((yield from self._evg(mv.duration.value, menv)), k,
                                      mv.duration.span, "DURATION", exact=relation != "at_most")
        elif abs(k - 1.0) > 1e-12:
            duration = -k  # marks "k × the fastest" for _plan_pieces
        try:
            traj = _plan_pieces([pc for pc in pieces if len(pc.points) > 1] or pieces[:1], limits,
                                duration, relation)
        except _TooLong as exc:
            where = mv.speed_factor.span if mv.speed_factor is not None else span
            self._within_time(exc.seconds, where, "the MOVE")
            raise RuntimeFailure(
                "E703", f"the MOVE would take {exc.seconds:.6g} s; a motion lasts at most "
                f"{traj_mod.MAX_DURATION:g} s", where) from None
        except TrajectoryError as exc:
            fixed = getattr(exc, "via_span", None)
            if fixed is not None:
                raise RuntimeFailure("E703", f"the segment to this via point {exc}", fixed) from None
            if duration is not None and duration < 0:
                msg = (
                    f"SPEED_FACTOR = {k:g} asks for a motion faster than the joint limits allow"
                    if k < 1
                    else str(exc)
                )
                raise RuntimeFailure("E703", msg, mv.speed_factor.span if mv.speed_factor else span) from None
            where = mv.duration.span if mv.duration is not None else span
            raise RuntimeFailure("E703", str(exc), where) from None
        self._within_time(traj.duration, span, "the MOVE")
        motion = _Motion(arm_name, traj, self.t, span, [], [], limits=limits)
        menv.motion = motion
        if mv.forces or mv.stiffness:
            motion.force = yield from self._force_control(mv, robot, traj, menv, rel)
        motion.guards = yield from self._guards(mv.guards, menv)
        for node in mv.monitors:
            motion.monitors.append(self._arm_monitor(node, menv, None))
        state.motion = motion
        self.motions.append(motion)
        if traj.duration <= 0 and motion.force is None:
            self._finish(motion)
        return motion

    def _within_time(self, seconds: float, span: Span, what: str) -> None:
        """E711 at once if a wait of ``seconds`` is longer than the whole --max-sim-time.

        A shorter wait that ends past the limit runs until the clock passes it (E711 then,
        as for an endless loop): a monitor or another task may still end the program first.
        """
        if seconds > self.options.max_sim_time:
            raise RuntimeFailure(
                "E711",
                f"{what} would take {seconds:.6g} s, longer than the limit of "
                f"{self.options.max_sim_time:g} s of simulated time",
                span, hint="raise the limit with --max-sim-time",
            )

    def _duration(self, value: Value, k: float, span: Span, what: str, exact: bool) -> float:
        """A MOVE's requested duration × SPEED_FACTOR, checked.

        It must be finite and positive and, when the motion takes at least this long
        (``exact``), within the remaining simulated time and the planner's longest motion.
        """
        d = _finite(value, span, what)
        if not d > 0:
            raise RuntimeFailure("E705", f"{what} must be positive, not {d:g} s", span)
        d *= k
        if exact:
            self._within_time(d, span, "the MOVE")
            if d > traj_mod.MAX_DURATION:
                raise RuntimeFailure(
                    "E703", f"{what} = {d:g} s is longer than the longest motion the planner "
                    f"makes ({traj_mod.MAX_DURATION:g} s)", span)
        return d

    def _speed_factor(self) -> float:
        """The SPEED_FACTOR variable (1 until the program assigns it)."""
        if not self._sf_known:
            self._sf_uid = _find_var_uid(self.program, "SPEED_FACTOR")
            self._sf_known = True
        value = None if self._sf_uid is None else self.globals.get(self._sf_uid)
        return 1.0 if value is None else float(value)

    def _profile_limits(
        self, mv: ir.Move, robot: Robot, limits: Limits, env: _Env
    ) -> Generator[_Wait | _Gen, Any, Limits]:
        assert mv.profile is not None and isinstance(mv.target, ir.JointTarget)
        speed = float((yield from self._evg(mv.profile.speed, env)))
        acc = float((yield from self._evg(mv.profile.acceleration, env)))
        dec = float((yield from self._evg(mv.profile.deceleration, env)))
        if not min(speed, acc, dec) > 0 or not math.isfinite(speed + acc + dec):
            raise RuntimeFailure(
                "E715", "speed, acceleration and deceleration must be positive numbers", mv.profile.span
            )
        v, a = limits.velocity.copy(), limits.acceleration.copy()
        for j in mv.target.joints:
            i = j - 1
            unit = _DEG if robot.rows[i].is_revolute else INCH
            name = "°" if robot.rows[i].is_revolute else " in"
            if speed * unit > v[i] * (1 + 1e-9):
                raise RuntimeFailure(
                    "E703",
                    f"speed {speed:g}{name}/s is above joint {j}'s limit {v[i] / unit:g}{name}/s",
                    mv.profile.span,
                )
            v[i] = speed * unit
            a[i] = min(acc, dec) * unit if min(acc, dec) * unit < a[i] else a[i]
        return Limits(v, a, limits.jerk, limits.lower, limits.upper)

    def _deproach(
        self, d: ir.Deproach, base: FloatArray, env: _Env
    ) -> Generator[_Wait | _Gen, Any, FloatArray | None]:
        value = yield from self._evg(d.value, env)
        arr = _finite_array(value, d.span, "an APPROACH or DEPARTURE")
        if d.kind == "frame" or arr.shape == (4, 4):
            return arr
        norm = float(np.linalg.norm(arr))
        if norm < 1e-12:
            return None
        offset = arr / norm * DEPROACH_DISTANCE if d.kind == "direction" else arr
        return homogeneous(base[:3, :3], base[:3, 3] + offset)

    def _solve(
        self, robot: Robot, pose: FloatArray, config: ArmConfig | None, near: FloatArray, span: Span
    ) -> FloatArray:
        try:
            result = robot.ik(pose, config=config, near=near)
        except ValueError as exc:
            raise RuntimeFailure("E701", str(exc), span) from None
        if result.status is IKStatus.OK and result.q is not None:
            return result.q
        if (result.status is IKStatus.SINGULAR and result.q is not None
                and _only_wrist_singular(result.message) and not robot.limit_violations(result.q)):
            # joints 4 and 6 aligned: a joint move can go there (θ4 stays where it is, θ6
            # takes the rest); only Cartesian motion *through* it is refused (E704)
            return result.q
        if result.status in (IKStatus.SINGULAR, IKStatus.DEGENERATE) and result.q is not None:
            raise RuntimeFailure(
                "E702",
                f"the target is at a singularity: {result.message}",
                span,
                hint="tilt the target a little, or approach it along another direction",
            )
        p = pose[:3, 3] * 1000
        hint = None
        if pose[2, 2] > 0.5:
            flipped = pose.copy()
            flipped[:3, :3] = pose[:3, :3] @ np.diag([1.0, -1.0, -1.0])
            if robot.ik(flipped, near=near).success:
                hint = (
                    "the target's z axis points up, so the hand would point up; the hand's z axis "
                    "runs along the fingers, so a grasp from above is FRAME(ROT(X, 180*deg), …) "
                    "(this target turned so is reachable)"
                )
        raise RuntimeFailure(
            "E701", f"cannot reach ({p[0]:.1f}, {p[1]:.1f}, {p[2]:.1f}) mm: {result.message}", span, hint=hint
        )

    def _joint_velocity(
        self, robot: Robot, pose: FloatArray, q: FloatArray, v: FloatArray, span: Span
    ) -> FloatArray:
        """Joint velocity for a Cartesian tool velocity ``v`` at ``pose`` (central differences of IK)."""
        h = 1e-3
        ahead = homogeneous(pose[:3, :3], pose[:3, 3] + v * h)
        behind = homogeneous(pose[:3, :3], pose[:3, 3] - v * h)
        qa = self._solve(robot, ahead, robot.config_of(q), q, span)
        qb = self._solve(robot, behind, robot.config_of(q), q, span)
        return (qa - qb) / (2 * h)

    # ------------------------------------------------------------------ force control
    def _force_control(
        self, mv: ir.Move, robot: Robot, nominal: Trajectory, env: _Env, rel: FloatArray
    ) -> Generator[_Wait | _Gen, Any, _ForceControl]:
        frame = np.eye(4)
        if mv.force_frame is not None:
            frame = _finite_array((yield from self._evg(mv.force_frame, env)), mv.force_frame.span,
                                  "FORCE_FRAME")
        in_hand = mv.force_frame_mode == "hand"
        axes: list[tuple[str, Callable[[], FloatArray], float]] = []
        for spec in mv.forces:
            axis = _finite_array((yield from self._evg(spec.axis, env)), spec.axis.span, "a force axis")
            norm = float(np.linalg.norm(axis))
            if norm < 1e-12:
                raise RuntimeFailure("E705", "a force axis cannot be the zero vector", spec.axis.span)
            value = _finite((yield from self._evg(spec.value, env)), spec.value.span, "a force or torque")
            local = frame[:3, :3] @ (axis / norm)
            arm = env.arm or self._default_arm()
            axes.append((spec.kind, self._axis_fn(local, arm if in_hand else None), value))
        stiffness = []
        for s in mv.stiffness:
            stiffness.append(_finite((yield from self._evg(s, env)), s.span, "a STIFFNESS"))
        q0 = nominal.start
        control = _ForceControl(
            robot, nominal, robot.fk(q0), axes, tuple(stiffness), [0.0] * len(axes), q0.copy()
        )
        return control

    def _axis_fn(self, local: FloatArray, arm: str | None) -> Callable[[], FloatArray]:
        """The world direction of a force axis: fixed (IN WORLD) or turning with the hand (IN HAND)."""
        if arm is None:
            return lambda: local
        return lambda: self._arm_pose(arm)[:3, :3] @ local

    def _force_step(self, m: _Motion) -> FloatArray:
        fc = m.force
        assert fc is not None
        tau = self.t - m.t0
        q_nom = fc.nominal.position(tau)
        pose = fc.robot.fk(q_nom)
        w = self._wrench_of(m.arm)
        p = pose[:3, 3].copy()
        r = pose[:3, :3].copy()
        for i, (kind, axis_fn, target) in enumerate(fc.axes):
            a = axis_fn()
            if kind == "force":
                rate = (target + float(np.dot(w[:3], a))) * FORCE_ADMITTANCE
                fc.offsets[i] += self.dt * max(-FORCE_MAX_SPEED, min(FORCE_MAX_SPEED, rate))
                # the force axis is not position-controlled: replace the nominal motion along it
                p = p - a * float(np.dot(p - fc.start_pose[:3, 3], a)) + a * fc.offsets[i]
            else:
                rate = (target + float(np.dot(w[3:], a))) * TORQUE_ADMITTANCE
                fc.offsets[i] += self.dt * max(-TORQUE_MAX_SPEED, min(TORQUE_MAX_SPEED, rate))
                r = rot_axis(a, fc.offsets[i]) @ r
        for i, k in enumerate(fc.stiffness[:3]):
            if k > 0:
                p[i] += w[i] / k
        try:
            result = fc.robot.ik(homogeneous(r, p), near=fc.q)  # nearest: continuous
        except ValueError as exc:
            raise RuntimeFailure("E704", f"force control: {exc}", m.span) from None
        if result.status is not IKStatus.OK or result.q is None:
            raise RuntimeFailure(
                "E704", f"force control took the arm where it cannot go: {result.message}", m.span
            )
        fc.q = result.q
        return result.q


@dataclass
class _Piece:
    """Part of a MOVE: joint-interpolated points (via points do not stop the arm) or a path."""

    kind: str  # "joint" | "path"
    points: list[FloatArray]
    durations: list[float | None] = field(default_factory=list)  # per segment (WHERE DURATION)
    spans: dict[int, Span] = field(default_factory=dict)  # segment → via point, for messages
    velocities: dict[int, FloatArray] = field(default_factory=dict)  # point → WHERE VELOCITY

    def add(self, q: FloatArray, duration: float | None, span: Span | None = None) -> None:
        self.points.append(q)
        self.durations.append(duration)
        if duration is not None and span is not None:
            self.spans[len(self.durations) - 1] = span

    def fixed(self) -> float:
        return sum(d for d in self.durations if d is not None)

    def plan(self, limits: Limits, duration: float | None) -> Trajectory:
        pts = np.array(self.points)
        if self.kind == "path":
            return traj_mod.plan_path(pts, limits, duration, "exactly")
        fixed = self.durations if any(d is not None for d in self.durations) else None
        try:
            return traj_mod.plan(pts, limits, duration, "exactly", fixed,
                                 via_velocities=self.velocities or None)
        except TrajectoryError as exc:
            if exc.segment is not None and exc.segment in self.spans:
                exc.via_span = self.spans[exc.segment]  # type: ignore[attr-defined]
            raise


def _joint_piece(pieces: list[_Piece]) -> _Piece:
    """The joint piece to add a point to (a new one after a straight path)."""
    if pieces[-1].kind != "joint":
        pieces.append(_Piece("joint", [pieces[-1].points[-1]]))
    return pieces[-1]


def _plan_pieces(pieces: list[_Piece], limits: Limits, duration: float | None,
                 relation: str) -> Trajectory:
    """Plan every piece and join them; a total duration stretches the free time of all of them.

    ``duration < 0`` means SPEED_FACTOR × the fastest motion (−duration is the factor).
    """
    fastest = [pc.plan(limits, None) for pc in pieces]
    total = sum(t.duration for t in fastest)
    if duration is not None and duration < 0:
        duration, relation = -duration * total, "exactly"
        if duration > traj_mod.MAX_DURATION:
            raise _TooLong(duration)
    if duration is None:
        return traj_mod.concatenate(fastest)
    if relation == "at_most":
        if total > duration + traj_mod.DURATION_TOLERANCE:
            raise TrajectoryError(
                f"the fastest motion within the joint limits takes {total:.3f} s, longer than "
                f"DURATION ≤ {duration:.3f} s")
        return traj_mod.concatenate(fastest)
    if total >= duration - traj_mod.DURATION_TOLERANCE:
        if relation == "exactly" and total > duration + traj_mod.DURATION_TOLERANCE:
            raise TrajectoryError(
                f"DURATION = {duration:.3f} s is too short: the fastest motion within the joint "
                f"limits takes {total:.3f} s")
        return traj_mod.concatenate(fastest)
    fixed = sum(pc.fixed() for pc in pieces)
    free = total - fixed
    if total <= traj_mod.DURATION_TOLERANCE:  # already there: hold still for the duration
        return traj_mod.plan(np.array([pieces[0].points[0]]), limits, duration, "exactly")
    if free <= traj_mod.DURATION_TOLERANCE:
        raise TrajectoryError(
            f"every segment has its own DURATION (total {fixed:.3f} s); the motion cannot also "
            f"take {duration:.3f} s")
    factor = (duration - fixed) / free
    planned = [pc.plan(limits, pc.fixed() + (t.duration - pc.fixed()) * factor)
               for pc, t in zip(pieces, fastest, strict=True)]
    return traj_mod.concatenate(planned)


def _finite(value: Value, span: Span, what: str) -> float:
    """``value`` as a float; E705 unless it is a finite number."""
    try:
        x = float(value)
    except (TypeError, ValueError, OverflowError):
        raise RuntimeFailure("E705", f"{what} must be a number, not {format_value(value)}", span) from None
    if not math.isfinite(x):
        raise RuntimeFailure("E705", f"{what} must be a finite number, not {x:g}", span)
    return x


def _index(value: Value, span: Span, what: str = "an index") -> int:
    """An index, array bound or CASE selector as an int (truncated); E705 unless finite."""
    return int(_finite(value, span, what))


def _finite_array(value: Value, span: Span, what: str) -> FloatArray:
    """A vector, rotation or frame as a float array; E705 if it has an infinite or nan entry."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise RuntimeFailure("E705", f"{what} must be a vector or a frame", span) from None
    if not np.isfinite(arr).all():
        raise RuntimeFailure("E705", f"{what} has an infinite or undefined (nan) coordinate", span)
    return arr


def _finite_pose(value: Value, span: Span, what: str) -> FloatArray:
    """A motion point: a frame (4×4) with finite entries."""
    arr = _finite_array(value, span, what)
    if arr.shape != (4, 4):
        raise RuntimeFailure("E705", f"{what} must be a frame", span)
    return arr


def _only_wrist_singular(message: str) -> bool:
    """True for the IK message of a wrist-only singularity (θ5 = 0, nothing else singular)."""
    return "wrist (" in message and "shoulder" not in message and "elbow" not in message


def _fmt(joint: Any, value: float, unit: bool = True) -> str:
    shown = value * joint.display_scale
    suffix = ("°" if joint.unit == "deg" else " mm") if unit else ""
    return f"{shown:.1f}{suffix}" if unit else f"{shown:g}"


def _find_var_uid(program: ir.Program, name: str) -> int | None:
    """The uid of the program-level variable ``name`` if the program assigns it."""
    stack: list[Any] = list(program.body)
    while stack:
        s = stack.pop()
        if isinstance(s, ir.Assign) and isinstance(s.target, ir.Var) and s.target.name.upper() == name:
            return s.target.uid
        for attr in ("body", "then", "else_"):
            stack.extend(getattr(s, attr, ()) or ())
        if isinstance(s, ir.Cobegin):
            for b in s.branches:
                stack.extend(b)
        if isinstance(s, ir.Case):
            for a in s.arms:
                stack.extend(a.body)
    for p in program.procedures:
        stack.extend(p.body)
    return None


_HANDLERS: dict[type, Callable[[Executor, Any, _Env], _Gen]] = {
    ir.Declare: Executor._s_declare,
    ir.Assign: Executor._s_assign,
    ir.Block: Executor._s_block,
    ir.If: Executor._s_if,
    ir.While: Executor._s_while,
    ir.DoUntil: Executor._s_do_until,
    ir.For: Executor._s_for,
    ir.Case: Executor._s_case,
    ir.Cobegin: Executor._s_cobegin,
    ir.MoveStmt: Executor._s_move,
    ir.Hand: Executor._s_hand,
    ir.Center: Executor._s_center,
    ir.Stop: Executor._s_stop,
    ir.Affix: Executor._s_affix,
    ir.Unfix: Executor._s_unfix,
    ir.ArmMonitor: Executor._s_arm_monitor,
    ir.Enable: Executor._s_enable,
    ir.Disable: Executor._s_enable,
    ir.Signal: Executor._s_signal,
    ir.Wait: Executor._s_wait,
    ir.Pause: Executor._s_pause,
    ir.Abort: Executor._s_abort,
    ir.Print: Executor._s_print,
    ir.Prompt: Executor._s_prompt,
    ir.CallProc: Executor._s_call,
    ir.Effect: Executor._s_effect,
    ir.Return: Executor._s_return,
}
