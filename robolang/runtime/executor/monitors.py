"""Monitors and events: arming, ENABLE/DISABLE, SIGNAL/WAIT, AML guards, and the checks on every tick."""

from __future__ import annotations

from collections.abc import Generator, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from robolang.ir import nodes as ir
from robolang.runtime.errors import RuntimeFailure
from robolang.runtime.executor.arms import arm_pose, wrench_of
from robolang.runtime.executor.dispatch import block, handles
from robolang.runtime.executor.evaluation import ev, evg, read_slot, slot_of, write_raw
from robolang.runtime.executor.motion import stop
from robolang.runtime.executor.state import ActiveMonitor, Env, EventWait, Gen, Task, Wait
from robolang.runtime.values import MonitorValue
from robolang.units import INCH, OUNCE_FORCE

if TYPE_CHECKING:
    from robolang.runtime.executor.core import Executor


def arm_monitor(ex: Executor, node: ir.Monitor, env: Env, owner: list[ActiveMonitor] | None) -> ActiveMonitor:
    """Arm the monitor ``node`` (enabled unless DEFERRED); ``owner`` disarms it when its block ends."""
    enabled = not node.deferred
    ex.monitor_enabled[node.uid] = enabled
    mon = ActiveMonitor(node, env, ex.t, enabled)
    ex.monitors.append(mon)
    if owner is not None:
        owner.append(mon)
    return mon


def evaluate_guards(
    ex: Executor, exprs: Sequence[ir.Expr], env: Env
) -> Generator[Wait | Gen, Any, list[MonitorValue]]:
    """Evaluate AML guards (MONITOR values) for a MOVE or a HAND, untripped."""
    out = []
    for g in exprs:
        m = yield from evg(ex, g, env)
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


def sensor(ex: Executor, arm: str, name: str) -> float:
    """An AML sensor's reading: a pinch (ounces) or the wrist wrench in the hand's axes (oz, oz·in)."""
    if name in ("SLP", "SLR"):
        left, right = ex.backend.pinch(arm)
        return (left if name == "SLP" else right) / OUNCE_FORCE
    w = wrench_of(ex, arm)
    r = arm_pose(ex, arm)[:3, :3]
    local = np.concatenate([r.T @ w[:3], r.T @ w[3:]])
    index = ("FX", "FY", "FZ", "TX", "TY", "TZ").index(name)
    return float(local[index]) / (OUNCE_FORCE if index < 3 else OUNCE_FORCE * INCH)


def check_guards(ex: Executor) -> None:
    """Stop the motions and hands whose guard trips on this tick."""
    for m in list(ex.motions):
        if m.guards and not m.stopped:
            for g in m.guards:
                if any(g.trips(sensor(ex, m.arm, s)) for s in g.sensors):
                    g.tripped = True
                    ex.emit(m.span, "monitor", f"monitor <{', '.join(g.sensors)}> tripped")
                    stop(ex, m)
                    break
    for arm, wait in list(ex.hands_moving.items()):
        for g in wait.guards:
            if any(g.trips(sensor(ex, arm, s)) for s in g.sensors):
                g.tripped = True
                opening, _ = ex.backend.gripper(arm)
                ex.backend.command_gripper(arm, opening)
                del ex.hands_moving[arm]
                break


def check_monitors(ex: Executor) -> None:
    """Fire every enabled monitor whose condition holds: its action starts as a new task."""
    for mon in list(ex.monitors):
        if not mon.enabled:
            continue
        env = mon.env
        cond_env = env.copy()
        cond_env.monitor_origin = mon.armed_at
        if ev(ex, mon.node.condition, cond_env):
            mon.enabled = False
            label = f"{mon.node.label}: " if mon.node.label else ""
            ex.emit(mon.node.span, "monitor", f"{label}monitor at line {mon.node.span.line} fired")
            ex.tasks.append(
                Task(block(ex, mon.node.action, env), f"monitor at line {mon.node.span.line}")
            )


@handles(ir.ArmMonitor)
def _arm_monitor_statement(ex: Executor, s: ir.ArmMonitor, env: Env) -> Gen:
    arm_monitor(ex, s.monitor, env, env.block_monitors)
    return None
    yield


@handles(ir.Enable, ir.Disable)
def _enable(ex: Executor, s: ir.Enable | ir.Disable, env: Env) -> Gen:
    on = isinstance(s, ir.Enable)
    ex.monitor_enabled[s.monitor] = on
    for mon in ex.monitors:
        if mon.node.uid == s.monitor:
            mon.enabled = on
            if on:
                mon.armed_at = ex.t
    return None
    yield


@handles(ir.Signal)
def _signal(ex: Executor, s: ir.Signal, env: Env) -> Gen:
    slot = yield from slot_of(ex, s.event, env)
    write_raw(ex, slot, read_slot(ex, slot, s.span) + 1)


@handles(ir.Wait)
def _wait(ex: Executor, s: ir.Wait, env: Env) -> Gen:
    slot = yield from slot_of(ex, s.event, env)
    count = read_slot(ex, slot, s.span)
    if count > 0:
        write_raw(ex, slot, count - 1)
        return
    yield EventWait(slot, slot.label)
