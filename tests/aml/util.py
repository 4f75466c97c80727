"""Helpers for the AML front-end tests: parse one rule, check a snippet for a robot, read the IR.

Generic IR walking (``walk``) is shared with the AL tests (tests/al/util.py).
"""

from __future__ import annotations

from typing import Any

import pytest

from robolang import aml
from robolang.al import Checked
from robolang.aml.parser import parse_tree
from robolang.aml.transform import to_program
from robolang.diagnostics import Diagnostic, RobolangError, render_all
from robolang.ir import nodes as ir
from robolang.source import SourceFile, Span
from tests.al.fast_path import same_as_tree
from tests.al.util import walk

INCH = 0.0254
DEG = 3.141592653589793 / 180


def parse(text: str, start: str = "start") -> Any:
    """The AML node for ``text`` parsed from rule ``start`` (fails the test on a syntax error)."""
    source = SourceFile("<t>", text)
    try:
        tree = parse_tree(source, start)
    except RobolangError as exc:
        pytest.fail(f"{text!r} did not parse: {render_all(exc.diagnostics, {'<t>': source})}")
    assert same_as_tree("aml", source, start) is None, same_as_tree("aml", source, start)
    return to_program(tree, source)


def parse_expr(text: str) -> Any:
    return parse(text, "expr")


def parse_stmt(text: str) -> Any:
    return parse(text, "stmt")


def syntax_error(text: str, start: str = "start") -> Diagnostic:
    """The one diagnostic a syntax error in ``text`` produces."""
    source = SourceFile("<t>", text)
    with pytest.raises(RobolangError) as info:
        to_program(parse_tree(source, start), source)
    assert len(info.value.diagnostics) == 1
    assert same_as_tree("aml", source, start) is None, same_as_tree("aml", source, start)
    return info.value.diagnostics[0]


def check(text: str, robot: str = "rs1", strict: bool = False) -> Checked:
    return aml.check_text(text, robot=robot, strict=strict)


def codes(checked: Checked) -> list[str]:
    return [d.code for d in checked.diagnostics]


def report(checked: Checked) -> str:
    return render_all(checked.diagnostics, checked.sources)


def check_ok(text: str, robot: str = "rs1", strict: bool = False) -> ir.Program:
    """The IR of a snippet that must check without errors or warnings."""
    checked = check(text, robot, strict)
    assert checked.ok and not checked.diagnostics, report(checked)
    assert checked.program is not None
    return checked.program


def diagnostics_of(text: str, robot: str = "rs1", strict: bool = False) -> list[Diagnostic]:
    """Every diagnostic of a snippet that must fail to check."""
    checked = check(text, robot, strict)
    assert not checked.ok, f"{text!r} checked clean"
    assert checked.program is None
    return list(checked.diagnostics)


def where(span: Span) -> tuple[int, int, int, int]:
    """(line, column, end_line, end_column) of a span."""
    return (span.line, span.column, span.end_line, span.end_column)


def col(text: str, fragment: str, occurrence: int = 0) -> int:
    """The 1-based column of the ``occurrence``-th ``fragment`` in one-line ``text``."""
    start = -1
    for _ in range(occurrence + 1):
        start = text.index(fragment, start + 1)
    return start + 1


def value_of(expr: str, setup: str = "", robot: str = "rs1") -> ir.Expr:
    """The checked IR of ``expr`` assigned to a fresh implicit variable after ``setup``."""
    program = check_ok(f"{setup}\nresult__ = {expr};", robot)
    found = [
        s
        for s in walk(program)
        if isinstance(s, ir.Assign) and isinstance(s.target, ir.Var) and s.target.name == "result__"
    ]
    assert len(found) == 1
    return found[0].value


def moves(program: ir.Program) -> list[ir.Move]:
    return [m for m in walk(program) if isinstance(m, ir.Move)]


def the_move(text: str, robot: str = "rs1") -> ir.Move:
    found = moves(check_ok(text, robot))
    assert len(found) == 1
    return found[0]


def hands(program: ir.Program) -> list[ir.Hand]:
    return [h for h in walk(program) if isinstance(h, ir.Hand)]


def const(value: float | str, label: str = "") -> ir.Const:
    """A dimensionless (or string) constant as the AML checker writes it."""
    from robolang.ir import types as t

    return ir.Const(value, t.STRING if isinstance(value, str) else t.TRUTH, label)
