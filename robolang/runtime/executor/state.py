"""The executor's records: what a task waits for, tasks and their environments, motions, arms, monitors."""

from __future__ import annotations

from collections.abc import Callable, Generator
from dataclasses import dataclass, field
from typing import Any

from robolang.ir import nodes as ir
from robolang.kinematics.robot import Robot
from robolang.motion.trajectory import Limits, Trajectory
from robolang.runtime.values import MonitorValue, Slot
from robolang.source import Span
from robolang.spatial.types import FloatArray
from robolang.workcell.cell import ArmSpec

Value = Any
_GENERATOR = type(x for x in ())  # type: ignore[var-annotated]

# ---- waits ---------------------------------------------------------------------------


@dataclass(slots=True)
class Until:
    """PAUSE: until the clock reaches ``time``."""

    time: float


@dataclass(slots=True)
class MotionDone:
    """A MOVE: until its motion ends."""

    motion: Motion


@dataclass(slots=True)
class EventWait:
    """WAIT: until the event is signalled."""

    slot: Slot
    name: str


@dataclass(slots=True)
class HandDone:
    """A HAND or CENTER: until the fingers stop (or a guard trips)."""

    arm: str
    guards: list[MonitorValue]


@dataclass(slots=True)
class Join:
    """A COBEGIN: until every branch ends."""

    tasks: list[Task]


Wait = Until | MotionDone | EventWait | HandDone | Join
#: A piece of running code. It yields a wait, or a generator to run on its task's stack (a
#: nested block or a procedure's body), whose return value it is sent back (see Task.resume).
Gen = Generator["Wait | Gen", Any, Any]


class ProcedureReturn(Exception):
    """RETURN: carries the value out of the procedure's body."""

    def __init__(self, value: Value) -> None:
        self.value = value


class Env:
    """Where names live for a piece of running code: activation stores by owner, ⊗, the arm."""

    __slots__ = ("arm", "block_monitors", "depth", "here", "monitor_origin", "motion", "stores")

    def __init__(self, stores: dict[int, dict[int, Value]], depth: int = 0) -> None:
        self.stores = stores
        self.here: FloatArray | None = None
        self.arm: str | None = None
        self.motion: Motion | None = None
        self.depth = depth
        self.block_monitors: list[ActiveMonitor] | None = None
        self.monitor_origin: float | None = None  # when the monitor being evaluated was armed

    def copy(self) -> Env:
        """The same names, for a nested block (which may arm monitors of its own)."""
        other = Env(self.stores, self.depth)
        other.here, other.arm, other.motion = self.here, self.arm, self.motion
        other.block_monitors = self.block_monitors
        other.monitor_origin = self.monitor_origin
        return other


@dataclass(slots=True)
class Task:
    """A task: its generators (the outermost first) and what it waits for.

    Nested blocks and procedure bodies do not run inside their parent's generator (with
    ``yield from``), which would make Python's stack grow with the program's nesting and
    recursion (a chain of generators that every resumption walks): the parent yields the
    child generator instead, and :meth:`resume` runs it on this stack, a trampoline. The
    Python stack then holds one block's statement and expression at a time, so AL and AML
    recursion reaches the executor's own limit (E708) and deeply nested statements run.
    """

    gen: Gen
    name: str
    wait: Wait | None = None
    done: bool = False
    stack: list[Gen] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.stack.append(self.gen)

    def resume(self) -> Wait:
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
class ActiveMonitor:
    """An armed monitor: its node, the names its condition sees, when it was (re-)enabled."""

    node: ir.Monitor
    env: Env
    armed_at: float
    enabled: bool


@dataclass(slots=True)
class ForceControl:
    """A MOVE under force control: the nominal motion and the offsets along the controlled axes."""

    robot: Robot
    nominal: Trajectory
    start_pose: FloatArray
    axes: list[tuple[str, Callable[[], FloatArray], float]]  # (force|torque, world axis, target)
    stiffness: tuple[float, ...]
    offsets: list[float]
    q: FloatArray


@dataclass(slots=True)
class Centering:
    """CENTER: while the fingers close the arm yields along the fingers' axis to the pinch forces."""

    robot: Robot
    pose: FloatArray  # the tool pose CENTER started at
    q: FloatArray
    offset: float = 0.0
    settled: bool = False
    started: float = 0.0


@dataclass(slots=True)
class Braking:
    """A motion braking to rest at the stop deceleration: what its stop event reports.

    ``start`` is the tool point (station, m) where the brake was commanded; ``peak_force`` the
    largest wrist force magnitude (N) read since; ``last_q`` the joints measured before the last
    tick (a dynamic backend's arm is at rest when they stop changing); ``settle_until`` the
    latest time to wait for that after the brake's trajectory ends.
    """

    start: FloatArray
    started: float
    peak_force: float = 0.0
    last_q: FloatArray | None = None
    last_tick: int = -1
    settle_until: float = 0.0


@dataclass(slots=True)
class Motion:
    """An arm's motion: its trajectory from ``t0`` and what watches or steers it."""

    arm: str
    traj: Trajectory
    t0: float
    span: Span
    monitors: list[ActiveMonitor]
    guards: list[MonitorValue]
    force: ForceControl | None = None
    centering: Centering | None = None
    stopped: bool = False
    done: bool = False
    limits: Limits | None = None
    braking: Braking | None = None

    @property
    def end(self) -> float:
        """When the trajectory ends on the run's clock."""
        return self.t0 + self.traj.duration


@dataclass
class ArmState:
    """An arm of the workcell and the motion it is in, if any."""

    spec: ArmSpec
    motion: Motion | None = None
