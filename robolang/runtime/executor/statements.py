"""Statements of control and data: declarations, assignment, loops, CASE, COBEGIN, calls, PAUSE, PRINT."""

from __future__ import annotations

from collections.abc import Generator, Sequence
from typing import TYPE_CHECKING, Any

from robolang.ir import nodes as ir, types as t
from robolang.runtime.errors import ProgramAborted, RuntimeFailure
from robolang.runtime.executor.arms import default_arm
from robolang.runtime.executor.dispatch import block, handles
from robolang.runtime.executor.evaluation import assign, call, ev, evg, read_slot, slot_of, store_of
from robolang.runtime.executor.limits import count_statement, within_time
from robolang.runtime.executor.operands import finite, index
from robolang.runtime.executor.state import Env, Gen, Join, ProcedureReturn, Task, Until, Wait
from robolang.runtime.values import ArrayValue, Slot, copy_value, format_value, initial_value
from robolang.source import Span

if TYPE_CHECKING:
    from robolang.runtime.executor.core import Executor


@handles(ir.Declare)
def _declare(ex: Executor, s: ir.Declare, env: Env) -> Gen:
    store = store_of(ex, s.var, env)
    if s.bounds:
        bounds = []
        for lo_e, hi_e in s.bounds:
            lo = yield from evg(ex, lo_e, env)
            hi = yield from evg(ex, hi_e, env)
            bounds.append((index(lo, lo_e.span), index(hi, hi_e.span)))
        elem = s.var.type.element if isinstance(s.var.type, t.ArrayType) else s.var.type
        store[s.var.uid] = ArrayValue(s.var.name, tuple(bounds), initial_value(elem))
    else:
        store[s.var.uid] = initial_value(s.var.type)
    ex.tree.unfix(Slot(store, s.var.uid, s.var.name, (), id(store)))
    return None


@handles(ir.Assign)
def _assign(ex: Executor, s: ir.Assign, env: Env) -> Gen:
    value = yield from evg(ex, s.value, env)
    slot = yield from slot_of(ex, s.target, env)
    assign(ex, slot, copy_value(value), s.span)


@handles(ir.Block)
def _block(ex: Executor, s: ir.Block, env: Env) -> Gen:
    yield block(ex, s.body, env)


@handles(ir.If)
def _if(ex: Executor, s: ir.If, env: Env) -> Gen:
    cond = yield from evg(ex, s.condition, env)
    yield block(ex, s.then if cond else s.else_, env)


@handles(ir.While)
def _while(ex: Executor, s: ir.While, env: Env) -> Gen:
    while (yield from evg(ex, s.condition, env)):
        yield block(ex, s.body, env)
        count_statement(ex, s.span)


@handles(ir.DoUntil)
def _do_until(ex: Executor, s: ir.DoUntil, env: Env) -> Gen:
    while True:
        yield block(ex, s.body, env)
        count_statement(ex, s.span)
        if (yield from evg(ex, s.condition, env)):
            break


@handles(ir.For)
def _for(ex: Executor, s: ir.For, env: Env) -> Gen:
    start = finite((yield from evg(ex, s.start, env)), s.start.span, "a FOR loop's start")
    step = finite((yield from evg(ex, s.step, env)), s.step.span, "a FOR loop's STEP")
    until = finite((yield from evg(ex, s.until, env)), s.until.span, "a FOR loop's UNTIL")
    if step == 0:
        raise RuntimeFailure("E705", "a FOR loop with STEP 0 never ends", s.step.span)
    slot = yield from slot_of(ex, s.var, env)
    v = start
    while (v <= until + 1e-12) if step > 0 else (v >= until - 1e-12):
        assign(ex, slot, v, s.span)
        yield block(ex, s.body, env)
        count_statement(ex, s.span)
        v = read_slot(ex, slot, s.span) + step


@handles(ir.Case)
def _case(ex: Executor, s: ir.Case, env: Env) -> Gen:
    sel = yield from evg(ex, s.selector, env)
    k = index(sel, s.selector.span, "a CASE selector")
    for arm in s.arms:
        if k in arm.labels:
            yield block(ex, arm.body, env)
            return
    labels = sorted(x for a in s.arms for x in a.labels)
    raise RuntimeFailure("E707", f"no CASE arm for {sel:g} (the arms are {labels})", s.selector.span)


@handles(ir.Cobegin)
def _cobegin(ex: Executor, s: ir.Cobegin, env: Env) -> Gen:
    children = []
    for i, branch in enumerate(s.branches):
        task = Task(block(ex, branch, env), f"branch {i + 1} of the COBEGIN at line {s.span.line}")
        children.append(task)
        ex.tasks.append(task)
    yield Join(children)


@handles(ir.Pause)
def _pause(ex: Executor, s: ir.Pause, env: Env) -> Gen:
    d = finite((yield from evg(ex, s.duration, env)), s.duration.span, "a PAUSE's time")
    if d < 0:
        raise RuntimeFailure("E705", f"PAUSE for a negative time ({d:g} s)", s.duration.span)
    within_time(ex.options.max_sim_time, d, s.duration.span, "PAUSE")
    if d > 0:
        yield Until(ex.t + d)


def _text(ex: Executor, items: Sequence[ir.Expr], env: Env) -> Generator[Wait | Gen, Any, str]:
    parts = []
    for item in items:
        v = yield from evg(ex, item, env)
        parts.append(format_value(v, item.type))
    return "".join(parts)


@handles(ir.Abort)
def _abort(ex: Executor, s: ir.Abort, env: Env) -> Gen:
    text = yield from _text(ex, s.items, env)
    raise ProgramAborted(text or "ABORT", s.span)


@handles(ir.Print)
def _print(ex: Executor, s: ir.Print, env: Env) -> Gen:
    text = yield from _text(ex, s.items, env)
    ex.emit(s.span, "print", text)


def _headless(message: str, span: Span, hint: str) -> RuntimeFailure:
    """E712: the statement needs an operator, and the run has none."""
    return RuntimeFailure("E712", message, span, hint=hint)


@handles(ir.Prompt)
def _prompt(ex: Executor, s: ir.Prompt, env: Env) -> Gen:
    text = yield from _text(ex, s.items, env)
    ex.emit(s.span, "prompt", text)
    if ex.options.read_line is not None:
        ex.options.read_line(text)
    elif ex.answers:
        ex.answers.pop(0)
    else:
        raise _headless("PROMPT waits for the operator, and this run is headless", s.span,
                        "give the answers with --answer TEXT (once per PROMPT)")


@handles(ir.CallProc)
def _call(ex: Executor, s: ir.CallProc, env: Env) -> Gen:
    yield from call(ex, s.proc, s.args, env, s.span)


@handles(ir.Effect)
def _effect(ex: Executor, s: ir.Effect, env: Env) -> Gen:
    if s.fn == "speed":
        f = yield from evg(ex, s.args[0], env)
        if not isinstance(f, int | float) or not 0 < f <= 1:
            raise RuntimeFailure(
                "E715", f"SPEED takes a fraction of the maximum speed in (0, 1], not {f}", s.args[0].span
            )
        ex.aml_speed = float(f)
        return
    if ex.options.guide is not None:
        joints = tuple(int(v) for v in (ev(ex, a, env) for a in s.args) if isinstance(v, int | float))
        ex.options.guide(default_arm(ex), joints)
        return
    raise _headless("GUIDE moves the arm by hand from a teach pendant; a headless run has no operator",
                    s.span, "teach positions in the REPL instead")


@handles(ir.Return)
def _return(ex: Executor, s: ir.Return, env: Env) -> Gen:
    value = None
    if s.value is not None:
        value = yield from evg(ex, s.value, env)
    raise ProcedureReturn(value)
