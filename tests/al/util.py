"""Helpers for the AL front-end tests: parse one rule, check a snippet, walk the IR."""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from typing import Any

import pytest

from robolang.al import Checked, check_text, nodes as n
from robolang.al.parser import parse_tree
from robolang.al.transform import to_program
from robolang.diagnostics import Diagnostic, RobolangError, render_all
from robolang.ir import nodes as ir, types as t
from robolang.source import SourceFile
from tests.al.fast_path import same_as_tree


def parse(text: str, start: str = "start") -> Any:
    """The node for ``text`` parsed from rule ``start`` (fails the test on a syntax error)."""
    source = SourceFile("<t>", text)
    try:
        tree = parse_tree(source, start)
    except RobolangError as exc:
        pytest.fail(f"{text!r} did not parse: {render_all(exc.diagnostics, {'<t>': source})}")
    node, _ = to_program(tree, source)
    assert same_as_tree("al", source, start) is None, same_as_tree("al", source, start)
    return node


def parse_expr(text: str) -> n.Expr:
    return parse(text, "expr")


def parse_stmt(text: str) -> n.Stmt:
    return parse(text, "stmt")


def parse_warnings(text: str, start: str = "start") -> list[Diagnostic]:
    source = SourceFile("<t>", text)
    _, warnings = to_program(parse_tree(source, start), source)
    return warnings


def syntax_error(text: str, start: str = "start") -> Diagnostic:
    """The one diagnostic a syntax error in ``text`` produces, from the parser or the tree builder."""
    source = SourceFile("<t>", text)
    with pytest.raises(RobolangError) as info:
        to_program(parse_tree(source, start), source)
    assert len(info.value.diagnostics) == 1
    assert same_as_tree("al", source, start) is None, same_as_tree("al", source, start)
    return info.value.diagnostics[0]


def codes(checked: Checked) -> list[str]:
    return [d.code for d in checked.diagnostics]


def report(checked: Checked) -> str:
    return render_all(checked.diagnostics, checked.sources)


def check_ok(text: str, strict: bool = False) -> ir.Program:
    """The IR of a snippet that must check without errors or warnings."""
    checked = check_text(text, strict=strict)
    assert checked.ok and not checked.diagnostics, report(checked)
    assert checked.program is not None
    return checked.program


def errors_of(text: str, strict: bool = False) -> list[Diagnostic]:
    """The error diagnostics of a snippet that must fail to check."""
    checked = check_text(text, strict=strict)
    assert not checked.ok, f"{text!r} checked clean"
    assert checked.program is None
    return [d for d in checked.diagnostics if d.is_error]


def assigns(program: ir.Program) -> list[ir.Assign]:
    return [s for s in walk(program) if isinstance(s, ir.Assign)]


def value_of(expr: str, setup: str = "") -> ir.Expr:
    """The checked IR of ``expr`` (assigned to a fresh implicit variable after ``setup``)."""
    program = check_ok(f"{setup}\nresult__ ← {expr}")
    found = [a for a in assigns(program) if isinstance(a.target, ir.Var) and a.target.name == "result__"]
    assert len(found) == 1
    return found[0].value


def type_of(expr: str, setup: str = "") -> t.Type:
    return value_of(expr, setup).type


def walk(node: Any) -> Iterator[Any]:
    """Every IR node under ``node`` (itself included), depth first, in field order."""
    if isinstance(node, tuple | list):
        for item in node:
            yield from walk(item)
        return
    if not dataclasses.is_dataclass(node) or isinstance(node, type):
        return
    if type(node).__module__ != ir.__name__:
        return  # types and spans are not IR nodes
    yield node
    for f in dataclasses.fields(node):
        yield from walk(getattr(node, f.name))


def ir_classes() -> set[type]:
    """Every dataclass defined in robolang.ir.nodes."""
    return {
        obj
        for obj in vars(ir).values()
        if isinstance(obj, type) and dataclasses.is_dataclass(obj) and obj.__module__ == ir.__name__
    }


def moves(program: ir.Program) -> list[ir.Move]:
    return [m for m in walk(program) if isinstance(m, ir.Move)]


def the_move(text: str, setup: str = "") -> ir.Move:
    found = moves(check_ok(f"{setup}\n{text}" if setup else text))
    assert len(found) == 1
    return found[0]
