"""Expressions and storage: evaluating IR expressions, slots and stores, procedure calls, robot built-ins."""

from __future__ import annotations

from collections.abc import Generator, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from robolang.ir import nodes as ir
from robolang.runtime.errors import RuntimeFailure
from robolang.runtime.evaluate import FUNCTIONS, GLOBALS, EvaluationError, aggregate, replaced
from robolang.runtime.executor.arms import arm_pose, default_arm, find_arm, find_hand_arm, park_arm, wrench_of
from robolang.runtime.executor.dispatch import block
from robolang.runtime.executor.limits import check_depth
from robolang.runtime.executor.operands import DEG, index
from robolang.runtime.executor.state import Env, Gen, ProcedureReturn, Value, Wait
from robolang.runtime.frames import Link
from robolang.runtime.values import ArrayValue, MonitorValue, Ref, Slot, copy_value
from robolang.source import Span
from robolang.spatial import rigid_inverse
from robolang.spatial.types import FloatArray
from robolang.units import INCH

if TYPE_CHECKING:
    from robolang.runtime.executor.core import Executor

_MISSING = object()


def store_of(ex: Executor, var: ir.Var, env: Env) -> dict[int, Value]:
    """The store that holds ``var`` in ``env`` (the globals unless an activation owns it)."""
    store = env.stores.get(var.owner)
    return store if store is not None else ex.globals


def slot_of(ex: Executor, target: ir.Expr, env: Env) -> Generator[Wait | Gen, Any, Slot]:
    """Where the variable or array element ``target`` is stored (through a by-reference parameter)."""
    if isinstance(target, ir.Var):
        store = store_of(ex, target, env)
        v = store.get(target.uid)
        if isinstance(v, Ref):
            return v.slot
        return Slot(store, target.uid, target.name, (), id(store))
    if isinstance(target, ir.Element):
        base = yield from slot_of(ex, target.array, env)
        idx = []
        for i in target.indices:
            k = yield from evg(ex, i, env)
            idx.append(index(k, i.span))
        return Slot(base.store, base.uid, base.name, tuple(idx), base.store_id)
    raise RuntimeFailure("E714", "this is not a variable", target.span)


def read_slot(ex: Executor, slot: Slot, span: Span) -> Value:
    """The value in ``slot`` now: through the affixments, a cell frame, or E706 if it has none."""
    if ex.tree:
        link = ex.tree.link_of(slot)
        if link is not None:
            return world_of_parent(ex, link.parent, span) @ link.relation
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
        if slot.store is ex.globals and slot.name.lower() in ex.cell.frames:
            frame = ex.cell.frames[slot.name.lower()].copy()  # a named frame of the cell
            slot.store[slot.uid] = frame
            return frame
        raise RuntimeFailure(
            "E706", f"'{slot.name}' has no value yet", span, hint=f"assign it first: {slot.name} ← …"
        )
    return v


def write_raw(ex: Executor, slot: Slot, value: Value) -> None:
    """Store ``value`` in ``slot`` as it is (no affixment is followed)."""
    if slot.index:
        arr = slot.store.get(slot.uid)
        if isinstance(arr, ArrayValue):
            try:
                arr.set(slot.index, value)
            except IndexError as exc:
                raise RuntimeFailure("E705", str(exc), ex.last_span) from None
            return
        try:
            slot.store[slot.uid] = replaced(arr, list(slot.index), value)
        except EvaluationError as exc:
            raise RuntimeFailure("E705", str(exc), ex.last_span) from None
        return
    slot.store[slot.uid] = value


def assign(ex: Executor, slot: Slot, value: Value, span: Span) -> None:
    """Assign ``value`` to ``slot``: an affixed frame moves its link, or its rigid parent (E714)."""
    link = ex.tree.link_of(slot)
    if link is None:
        write_raw(ex, slot, value)
        return
    parent_world = world_of_parent(ex, link.parent, span)
    if not link.rigid:
        ex.tree.affix(Link(slot, link.parent, rigid_inverse(parent_world) @ value, False))
        return
    if isinstance(link.parent, str):
        raise RuntimeFailure(
            "E714",
            f"{slot.label} is rigidly affixed to {link.parent}: it moves with the arm",
            span,
            hint=f"MOVE {slot.label} TO … moves the arm so that it gets there",
        )
    assign(ex, link.parent, value @ rigid_inverse(link.relation), span)


def world_of_parent(ex: Executor, parent: Slot | str, span: Span) -> FloatArray:
    """The world frame of an affixment's parent: an arm's tool frame or a frame variable."""
    if isinstance(parent, str):
        return arm_pose(ex, parent)
    return np.asarray(read_slot(ex, parent, span), dtype=float)


def has_call(ex: Executor, e: ir.Expr) -> bool:
    """True if evaluating ``e`` may call a procedure (cached by node)."""
    key = id(e)
    known = ex.call_cache.get(key)
    if known is None:
        if isinstance(e, ir.CallValue):
            known = True
        elif isinstance(e, ir.Apply):
            known = e.fn == "aml.apply" or any(has_call(ex, a) for a in e.args)
        elif isinstance(e, ir.Aggregate):
            known = any(has_call(ex, a) for a in e.items)
        elif isinstance(e, ir.Conditional):
            known = any(has_call(ex, a) for a in (e.condition, e.then, e.else_))
        elif isinstance(e, ir.Element):
            known = any(has_call(ex, a) for a in e.indices)
        else:
            known = False
        ex.call_cache[key] = known
    return known


def evg(ex: Executor, e: ir.Expr, env: Env) -> Gen:
    """Evaluate ``e``; a generator because a procedure called in it may move the arm."""
    if not has_call(ex, e):
        return ev(ex, e, env)
    if isinstance(e, ir.CallValue):
        return (yield from call(ex, e.proc, e.args, env, e.span))
    if isinstance(e, ir.Conditional):
        c = yield from evg(ex, e.condition, env)
        return (yield from evg(ex, e.then if c else e.else_, env))
    if isinstance(e, ir.Aggregate):
        items = []
        for i in e.items:
            v = yield from evg(ex, i, env)
            items.append(v)
        return _aggregate(tuple(items), e)
    if isinstance(e, ir.Element):
        slot = yield from slot_of(ex, e, env)
        return read_slot(ex, slot, e.span)
    assert isinstance(e, ir.Apply)
    args = []
    for a in e.args:
        v = yield from evg(ex, a, env)
        args.append(v)
    if e.fn == "aml.apply":
        name, arguments = args
        proc = ex.proc_by_name.get(str(name).lower())
        if proc is not None:
            return (yield from call_values(ex, proc, list(arguments), env, e.span))
        return apply_builtin(ex, e, "aml." + str(name).lower(), list(arguments), env)
    return apply(ex, e, args, env)


def call_values(ex: Executor, proc: ir.Procedure, values: list[Value], env: Env, span: Span) -> Gen:
    """Call an AML SUBR through APPLY: its arguments are values already (by value)."""
    if len(values) != len(proc.params):
        raise RuntimeFailure(
            "E715", f"{proc.name} takes {len(proc.params)} arguments, got {len(values)}", span
        )
    check_depth(ex, proc, env, span)
    store = {p.var.uid: copy_value(v) for p, v in zip(proc.params, values, strict=True)}
    return (yield enter(ex, proc, store, env, span))


def ev(ex: Executor, e: ir.Expr, env: Env) -> Value:
    """Evaluate ``e`` at once (it calls no procedure: see :func:`evg`)."""
    tp = type(e)
    if tp is ir.Const:
        return e.value  # type: ignore[union-attr]
    if tp is ir.Var:
        var: ir.Var = e  # type: ignore[assignment]
        store = env.stores.get(var.owner)
        if store is None:
            store = ex.globals
        v = store.get(var.uid, _MISSING)
        if ex.tree or isinstance(v, Ref) or v is _MISSING or v is None:
            slot = v.slot if isinstance(v, Ref) else Slot(store, var.uid, var.name, (), id(store))
            return read_slot(ex, slot, var.span)
        return v
    if tp is ir.Apply:
        a: ir.Apply = e  # type: ignore[assignment]
        return apply(ex, a, [ev(ex, x, env) for x in a.args], env)
    if tp is ir.Element:
        el: ir.Element = e  # type: ignore[assignment]
        store = store_of(ex, el.array, env)
        base = store.get(el.array.uid)
        slot = (
            base.slot
            if isinstance(base, Ref)
            else Slot(store, el.array.uid, el.array.name, (), id(store))
        )
        idx = tuple(index(ev(ex, i, env), i.span) for i in el.indices)
        return read_slot(ex, Slot(slot.store, slot.uid, slot.name, idx, slot.store_id), el.span)
    if tp is ir.Global:
        g: ir.Global = e  # type: ignore[assignment]
        return global_value(ex, g)
    if tp is ir.Device:
        d: ir.Device = e  # type: ignore[assignment]
        if d.kind == "arm":
            find_arm(ex, d.name, d.span)
            return arm_pose(ex, d.name.lower())
        state = find_hand_arm(ex, d.name, d.span)
        return ex.backend.gripper(state.spec.name)[0]
    if tp is ir.CurrentLocation:
        if env.here is None:
            raise RuntimeFailure("E705", "⊗ has a value only inside a MOVE", e.span)
        return env.here.copy()
    if tp is ir.Aggregate:
        ag: ir.Aggregate = e  # type: ignore[assignment]
        return _aggregate(tuple([ev(ex, i, env) for i in ag.items]), ag)
    if tp is ir.Conditional:
        c: ir.Conditional = e  # type: ignore[assignment]
        return ev(ex, c.then if ev(ex, c.condition, env) else c.else_, env)
    raise RuntimeFailure(
        "E705", "a procedure call cannot be evaluated here (in a monitor condition)", e.span
    )


def _aggregate(items: tuple[Value, ...], e: ir.Aggregate) -> tuple[Value, ...]:
    try:
        return aggregate(items)
    except EvaluationError as exc:
        raise RuntimeFailure("E705", str(exc), e.span) from None


def global_value(ex: Executor, g: ir.Global) -> Value:
    """A predeclared global's value (the park frames from the workcell)."""
    make = GLOBALS.get(g.name)
    if make is not None:
        return make()
    arm = park_arm(ex, g.name)
    if arm is not None:
        spec = ex.arms[arm].spec
        return spec.robot.fk(spec.robot.posture(spec.park))
    raise RuntimeFailure("E705", f"{g.name} has no value in this workcell", g.span)


def apply(ex: Executor, e: ir.Apply, args: list[Value], env: Env) -> Value:
    """Apply an operation to its evaluated arguments; a failure is E705 at the expression."""
    fn = FUNCTIONS.get(e.fn)
    if fn is None:
        return apply_builtin(ex, e, e.fn, args, env)
    try:
        return fn(*args)
    except EvaluationError as exc:
        raise RuntimeFailure("E705", str(exc), e.span) from None
    except ZeroDivisionError:
        raise RuntimeFailure("E705", "division by zero", e.span) from None
    except (ValueError, TypeError, OverflowError, IndexError) as exc:
        raise RuntimeFailure("E705", f"{e.fn}: {exc}", e.span) from None


def apply_builtin(ex: Executor, e: ir.Apply, fn: str, args: list[Value], env: Env) -> Value:
    """The operations that read the robot: FORCE, TORQUE, DURATION, AML's MONITOR, QPOSITION, WHERE."""
    arm = env.arm or default_arm(ex)
    if fn == "force" or fn == "torque":
        axis = np.asarray(args[0], dtype=float)
        w = wrench_of(ex, arm)
        return float(np.dot(w[:3] if fn == "force" else w[3:], axis))
    if fn == "elapsed":
        # DURATION in a condition: since the MOVE began, or since the monitor was armed
        mon = env.monitor_origin
        origin = env.motion.t0 if env.motion is not None else (mon if mon is not None else 0.0)
        return ex.t - origin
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
        state = ex.arms[arm]
        robot = state.spec.robot
        q = ex.backend.joint_positions(arm)
        picks = args if fn == "aml.qposition" else [float(i + 1) for i in range(robot.dof)]
        out = []
        for p in picks:
            if p == "GRIPPER":
                out.append(ex.backend.gripper(arm)[0] / INCH)
            else:
                j = int(p) - 1
                out.append(q[j] / (INCH if not robot.rows[j].is_revolute else DEG))
        return out[0] if len(out) == 1 and fn == "aml.qposition" else tuple(out)
    if fn == "aml.where_frame":
        return arm_pose(ex, arm)
    raise RuntimeFailure("E705", f"the operation {fn} is not available here", e.span)


def call(ex: Executor, uid: int, args: Sequence[ir.Expr], env: Env, span: Span) -> Gen:
    """Call procedure ``uid``: bind its arguments (by reference or by value) and run its body."""
    proc = ex.procs[uid]
    check_depth(ex, proc, env, span)
    store: dict[int, Value] = {}
    for param, arg in zip(proc.params, args, strict=False):
        if param.by_reference and isinstance(arg, ir.Var | ir.Element):
            slot = yield from slot_of(ex, arg, env)
            store[param.var.uid] = Ref(slot)
        else:
            v = yield from evg(ex, arg, env)
            store[param.var.uid] = copy_value(v)
    return (yield enter(ex, proc, store, env, span))


def enter(ex: Executor, proc: ir.Procedure, store: dict[int, Value], env: Env, span: Span) -> Gen:
    """Run ``proc``'s body in a new activation holding ``store`` (its parameters)."""
    callee = Env({**env.stores, proc.uid: store}, env.depth + 1)
    callee.arm = env.arm
    try:
        yield block(ex, proc.body, callee)
    except ProcedureReturn as r:
        return r.value
    if proc.result is not None and ex.program.dialect == "al":
        raise RuntimeFailure("E705", f"{proc.name} ended without RETURN(value)", span)
    return None
