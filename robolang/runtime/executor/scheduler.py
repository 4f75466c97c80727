"""The clock and the tasks: resuming what can go on, control ticks, pacing, deadlock, recording."""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from typing import TYPE_CHECKING

from robolang.ir import nodes as ir
from robolang.motion import trajectory as traj_mod
from robolang.recording.protocol import ArmSample
from robolang.runtime.errors import RuntimeFailure
from robolang.runtime.executor.arms import wrench_of
from robolang.runtime.executor.compliance import CENTER_TIMEOUT
from robolang.runtime.executor.evaluation import ev, read_slot, write_raw
from robolang.runtime.executor.limits import check_sim_time
from robolang.runtime.executor.monitors import check_guards, check_monitors, sensor
from robolang.runtime.executor.motion import finish, setpoint
from robolang.runtime.executor.state import EventWait, HandDone, MotionDone, Until, Wait
from robolang.source import NO_SPAN, Span

if TYPE_CHECKING:
    from robolang.runtime.executor.core import Executor


class Pacing:
    """Simulated time as fast as it goes: ticks on which nothing is watched may be skipped."""

    def __init__(self, may_skip: bool = True) -> None:
        self.may_skip = may_skip

    def wait(self, t: float, dt: float) -> None:
        """Called on every tick at simulated time ``t``: nothing to wait for."""


class WallClock(Pacing):
    """``pace`` simulated seconds per wall-clock second (the REPL's 1): each tick waits its turn."""

    def __init__(self, pace: float) -> None:
        super().__init__(may_skip=False)
        self.pace = pace
        self.origin: tuple[float, float] | None = None
        self.last = 0.0

    def wait(self, t: float, dt: float) -> None:
        """Wait until the wall clock catches up with simulated time ``t``."""
        now = time.monotonic()
        if self.origin is None or now - self.last > 0.25:  # a new start after idling
            self.origin = (now - dt / self.pace, t - dt)
        self.last = now
        wall0, sim0 = self.origin
        delay = wall0 + (t - sim0) / self.pace - now
        if delay > 0:
            time.sleep(delay)
            self.last = time.monotonic()


def pacing_for(pace: float) -> Pacing:
    """The pacing of RunOptions.pace: the wall clock when positive, else none."""
    return WallClock(pace) if pace > 0 else Pacing(may_skip=pace <= 0)


def run_ready(ex: Executor) -> None:
    """Resume every task that can go on, until all of them wait (or have ended)."""
    progress = True
    while progress:
        progress = False
        for task in list(ex.tasks):
            if task.done or (task.wait is not None and not satisfied(ex, task.wait)):
                continue
            try:
                task.wait = task.resume()
            except StopIteration:
                task.done = True
                task.wait = None
            progress = True
        if any(tk.done for tk in ex.tasks):
            ex.tasks = [tk for tk in ex.tasks if not tk.done]


def satisfied(ex: Executor, wait: Wait) -> bool:
    """True if a task waiting for ``wait`` can go on (a signalled event is taken)."""
    if isinstance(wait, Until):
        return ex.t >= wait.time - 1e-9
    if isinstance(wait, MotionDone):
        return wait.motion.done
    if isinstance(wait, EventWait):
        count = read_slot(ex, wait.slot, NO_SPAN)
        if count > 0:
            write_raw(ex, wait.slot, count - 1)
            return True
        return False
    if isinstance(wait, HandDone):
        return wait.arm not in ex.hands_moving
    return all(tk.done for tk in wait.tasks)


def watching(ex: Executor) -> bool:
    """True if something must be evaluated on every tick: a monitor, a guard, force control, CENTER."""
    if any(m.enabled for m in ex.monitors):
        return True
    if any(m.guards or m.force is not None or m.centering is not None for m in ex.motions):
        return True
    return any(h.guards for h in ex.hands_moving.values())


def advance(ex: Executor) -> None:
    """Every task waits: advance the world by a control tick (on an exact backend, maybe several)."""
    waits = [tk.wait for tk in ex.tasks if not tk.done]
    timers = [w.time for w in waits if isinstance(w, Until)]
    if not ex.motions and not ex.hands_moving and not timers:
        deadlock(ex, waits)
    steps = _steps(ex, timers)
    span = current_span(ex)
    tick(ex, steps)
    if ex.options.progress is not None and ex.ticks // ex.ticks_per_s != ex.progress_mark:
        ex.progress_mark = ex.ticks // ex.ticks_per_s
        ex.options.progress(ex.t, current_span(ex))
    if not ex.backend.exact:
        watch_physics(ex, span)
    # monitors first: one that trips on a motion's last tick still stops it there
    check_guards(ex)
    check_monitors(ex)
    _end_what_ended(ex)
    check_sim_time(ex, span)


def watch_physics(ex: Executor, span: Span) -> None:
    """The physics' events reach the report; an impossible state or a crash ends the run.

    An arm link other than the hand touching the cell is always a collision. The hand and its
    fingers may touch the cell only during a move that expects it: one with a monitor (ON …
    conditions, an AML guard, an enabled monitor of the program), force control or CENTER, or
    braking after a stop. During any other move a hand that moves into something (faster than
    CRASH_SPEED) or presses on it harder than CRASH_FORCE has crashed; one that leaves a
    contact (lifting off a part it has just let go of) has not.
    """
    events = ex.backend.events()  # a crash is the cause of what the physics then reports
    for c in ex.backend.arm_contacts():
        arm = c.link.split(".", 1)[0]
        crashing = c.approach > CRASH_SPEED or c.force > CRASH_FORCE
        if c.hand and not (crashing and _moving_unguarded(ex, arm)):
            continue
        what = "collision" if not c.hand else "crash"
        raise RuntimeFailure(
            "E716", f"{what}: {c.link} hits {c.other} at {c.speed * 1000:.0f} mm/s with {c.force:.1f} N, "
            f"at t = {ex.t:.3f} s" + ("" if not c.hand else ", during a move with no force monitor"),
            span, hint="move around it (a via point, an approach from above)" if not c.hand else
            "a move that should touch needs an ON FORCE monitor or force control (WITH FORCE)")
    for e in events:
        if e.code is not None:
            raise RuntimeFailure(e.code, f"{e.text}, at t = {ex.t:.3f} s", span,
                                 hint=PHYSICS_HINTS.get(e.kind))
        ex.emit(span, e.kind, e.text)


#: A hand touching the cell during an unguarded move crashes when it moves into the contact
#: faster than this (m/s) or presses harder than this (N).
CRASH_SPEED = 0.002
CRASH_FORCE = 10.0

#: What to do about each kind of physics error.
PHYSICS_HINTS = {
    "penetration": "the bodies were pushed together harder than solids allow: a slower or guarded move",
    "overload": "guard the move with ON FORCE … DO STOP, or move more slowly into the contact",
}


def _moving_unguarded(ex: Executor, arm: str) -> bool:
    state = ex.arms.get(arm)
    m = state.motion if state is not None else None
    if m is None or m.done:
        return False
    if m.monitors or m.guards or m.force is not None or m.centering is not None or m.stopped:
        return False
    return not any(mon.enabled for mon in ex.monitors)


def _steps(ex: Executor, timers: list[float]) -> int:
    """How many ticks to advance: one, or on an exact backend with nothing watched up to the next event."""
    steps = 1
    if (ex.backend.exact and not ex.hands_moving and not watching(ex) and ex.recorder is None
            and ex.pacing.may_skip):
        goal = min([m.end for m in ex.motions] + timers + [ex.time_limit + ex.dt])
        steps = max(1, math.ceil((goal - ex.t) / ex.dt - 1e-6))
    limit = ex.time_limit
    if ex.t + steps * ex.dt > limit:  # do not jump far past the runaway limit
        steps = max(1, math.floor((limit - ex.t) / ex.dt + 1e-9) + 1)
    return steps


def _end_what_ended(ex: Executor) -> None:
    """Finish the motions at their end, the hands at rest, and CENTER once centred (or given up)."""
    for m in list(ex.motions):
        if m.centering is None and ex.t >= m.end - 1e-9:
            finish(ex, m)
    for arm in list(ex.hands_moving):
        if not ex.backend.gripper(arm)[1]:
            del ex.hands_moving[arm]
    for m in list(ex.motions):
        if (m.centering is not None and m.arm not in ex.hands_moving
                and (m.centering.settled or ex.t - m.centering.started > CENTER_TIMEOUT)):
            m.traj = traj_mod.stationary(m.centering.q)  # stay where CENTER brought the arm
            m.centering = None
            finish(ex, m)


def advance_idle(ex: Executor) -> None:
    """One control tick with no statement running: the motions go on, monitors are not checked."""
    tick(ex, 1)
    for m in list(ex.motions):
        if ex.t >= m.end - 1e-9:
            finish(ex, m)


def tick(ex: Executor, steps: int) -> None:
    """Advance the clock by ``steps`` ticks: command every motion's setpoint, step, record."""
    ex.ticks += steps
    ex.t = ex.ticks * ex.dt
    ex.pacing.wait(ex.t, ex.dt)
    for m in ex.motions:
        q = setpoint(ex, m)
        ex.commanded[m.arm] = q
        ex.backend.command(m.arm, q)
    ex.backend.step(steps * ex.dt)
    ex.wrenches.clear()
    if ex.recorder is not None and ex.ticks % ex.decimation == 0:
        record(ex)


def record(ex: Executor) -> None:
    """Hand the recorder a sample of every arm and body."""
    assert ex.recorder is not None
    arms = {}
    for arm in ex.arms:
        q = ex.backend.joint_positions(arm)
        arms[arm] = ArmSample(q, ex.commanded.get(arm, q), wrench_of(ex, arm),
                              ex.backend.gripper(arm)[0])
    ex.recorder.sample(ex.t, ex.ticks, arms, ex.backend.object_poses())
    watched: dict[str, tuple[float, ...]] = {}
    for mon in ex.monitors:
        cond = mon.node.condition
        if mon.enabled and isinstance(cond, ir.Apply) and cond.fn in ("gt", "lt", "ge", "le"):
            env = mon.env.copy()
            env.monitor_origin = mon.armed_at
            try:
                value, limit = (float(ev(ex, a, env)) for a in cond.args)
            except (RuntimeFailure, TypeError, ValueError):
                continue
            watched[mon.node.label or f"line{mon.node.span.line}"] = (value, limit)
    for m in ex.motions:
        for g in m.guards:
            for name in g.sensors:
                watched[name] = (sensor(ex, m.arm, name), g.low, g.high)
    if watched:
        ex.recorder.monitors(ex.t, watched)


def current_span(ex: Executor) -> Span:
    """The statement the run is busy with: a moving arm's MOVE, else the last one started."""
    for m in ex.motions:
        return m.span
    return ex.last_span


def deadlock(ex: Executor, waits: Sequence[Wait | None]) -> None:
    """E709: every task waits and nothing moves, so nothing can wake them."""
    names = sorted({w.name for w in waits if isinstance(w, EventWait)})
    raise RuntimeFailure(
        "E709",
        "deadlock: every task is waiting"
        + (f" for {', '.join(repr(n) for n in names)}, which nobody will SIGNAL" if names else ""),
        ex.last_span,
    )
