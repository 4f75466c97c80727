"""The statement table (IR class → handler, filled by ``@handles``), blocks, per-statement bookkeeping."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

from robolang.ir import nodes as ir
from robolang.registry import Registrar
from robolang.runtime.executor.limits import count_statement
from robolang.runtime.executor.state import Env, Gen
from robolang.source import Span

if TYPE_CHECKING:
    from robolang.runtime.executor.core import Executor

#: A statement handler: a generator run on its task's stack, given the executor (the shared
#: context), the statement and the names it sees.
Handler = Callable[["Executor", Any, Env], Gen]

#: Every IR statement class and its handler (tests/runtime/test_executor_tables.py checks that
#: the keys are exactly the classes of ``ir.Stmt``).
HANDLERS: dict[type, Handler] = {}

#: ``@handles(cls, …)``: the decorated generator function is the handler of the statement classes.
handles = Registrar(HANDLERS, "handlers")


def block(ex: Executor, body: Sequence[ir.Stmt], env: Env) -> Gen:
    """Run a statement list; the monitors armed in it are disarmed when it ends."""
    benv = env.copy()
    benv.block_monitors = []
    try:
        for stmt in body:
            yield from statement(ex, stmt, benv)
    finally:
        for mon in benv.block_monitors:
            if mon in ex.monitors:
                ex.monitors.remove(mon)


def statement(ex: Executor, stmt: ir.Stmt, env: Env) -> Gen:
    """Run one statement: count it, trace it, and hand it to its handler."""
    ex.last_span = stmt.span
    count_statement(ex, stmt.span)
    if (ex.options.trace or ex.recorder is not None) and not isinstance(stmt, ir.Block | ir.Declare):
        ex.emit(stmt.span, "trace", source_text(ex, stmt.span))
    handler = HANDLERS[type(stmt)]
    yield from handler(ex, stmt, env)


def source_text(ex: Executor, span: Span) -> str:
    """The source line of ``span``, stripped and cut to 100 characters ("" if unknown)."""
    src = ex.sources.get(span.file)
    if src is None or span.line <= 0:
        return ""
    line: str = src.line(span.line)
    return line.strip()[:100]
