"""Runaway limits: statements executed, simulated time and the depth of calls (E708, E711)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from robolang.ir import nodes as ir
from robolang.runtime.errors import RuntimeFailure
from robolang.source import Span

if TYPE_CHECKING:
    from robolang.runtime.executor.core import Executor
    from robolang.runtime.executor.state import Env


def count_statement(ex: Executor, span: Span) -> None:
    """Count one statement (or one turn of a loop); E711 past ``--max-statements``."""
    ex.statements += 1
    if ex.statements > ex.statement_limit:
        raise RuntimeFailure(
            "E711",
            f"the program executed more than {ex.options.max_statements} statements",
            span,
            hint="an endless loop?",
        )


def check_sim_time(ex: Executor, span: Span) -> None:
    """E711 once the clock has passed the simulated-time limit."""
    if ex.t > ex.time_limit:
        raise RuntimeFailure(
            "E711",
            f"the program ran for more than {ex.options.max_sim_time:g} s of simulated time",
            span,
            hint="an endless loop? raise the limit with --max-sim-time",
        )


def within_time(max_sim_time: float, seconds: float, span: Span, what: str) -> None:
    """E711 at once if a wait of ``seconds`` is longer than the whole --max-sim-time.

    A shorter wait that ends past the limit runs until the clock passes it (E711 then,
    as for an endless loop): a monitor or another task may still end the program first.
    """
    if seconds > max_sim_time:
        raise RuntimeFailure(
            "E711",
            f"{what} would take {seconds:.6g} s, longer than the limit of "
            f"{max_sim_time:g} s of simulated time",
            span, hint="raise the limit with --max-sim-time",
        )


def check_depth(ex: Executor, proc: ir.Procedure, env: Env, span: Span) -> None:
    """E708 when a call of ``proc`` would nest deeper than ``--max-depth``."""
    if env.depth >= ex.options.max_depth:
        raise RuntimeFailure(
            "E708",
            f"calls of {proc.name} nested more than {ex.options.max_depth} deep",
            span,
            hint="a recursion without an end?",
        )
