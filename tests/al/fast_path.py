"""The fast parser (robolang.checking.lalr) against Lark's tree path, for the front-end tests.

``same_as_tree`` parses a text both ways and names the first difference: nodes with their spans
(node equality ignores spans), tokens with every position, Lark trees, syntactic warnings.
"""

from __future__ import annotations

import dataclasses
from typing import Any

from lark import Token, Tree

from robolang.checking.lalr import FastPathFailed
from robolang.diagnostics import RobolangError
from robolang.source import SourceFile


def difference(a: Any, b: Any, path: str = "") -> str | None:
    """Where ``a`` and ``b`` first differ, spans and token positions included; None if nowhere."""
    if type(a) is not type(b):
        return f"{path}: {type(a).__name__} vs {type(b).__name__}"
    if isinstance(a, Token):
        fields = ("type", "value", "start_pos", "end_pos", "line", "column", "end_line", "end_column")
        ka, kb = ([getattr(t, f) for f in fields] for t in (a, b))
        return None if ka == kb else f"{path}: token {ka} vs {kb}"
    if isinstance(a, Tree):
        if a.data != b.data:
            return f"{path}: tree {a.data} vs {b.data}"
        return difference(a.children, b.children, f"{path}/{a.data}")
    if dataclasses.is_dataclass(a) and not isinstance(a, type):
        for f in dataclasses.fields(a):
            found = difference(getattr(a, f.name), getattr(b, f.name), f"{path}.{f.name}")
            if found:
                return found
        return None
    if isinstance(a, list | tuple):
        if len(a) != len(b):
            return f"{path}: {len(a)} vs {len(b)} items"
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            found = difference(x, y, f"{path}[{i}]")
            if found:
                return found
        return None
    return None if a == b else f"{path}: {a!r} vs {b!r}"


def _reference(dialect: str, source: SourceFile, start: str) -> Any:
    if dialect == "al":
        from robolang.al.parser import parse_tree
        from robolang.al.transform import to_program

        return to_program(parse_tree(source, start), source)
    from robolang.aml.parser import parse_tree as aml_tree
    from robolang.aml.transform import to_program as aml_program

    return aml_program(aml_tree(source, start), source)


def _fast(dialect: str, source: SourceFile, start: str) -> Any:
    if dialect == "al":
        from robolang.al.parser import fast_parser
        from robolang.al.transform import FastAlTransformer

        transformer = FastAlTransformer(source)
        return fast_parser().parse(source.text, source.name, transformer, start), transformer.diagnostics
    from robolang.aml.parser import fast_parser as aml_fast
    from robolang.aml.transform import FastAmlTransformer

    return aml_fast().parse(source.text, source.name, FastAmlTransformer(source), start)


def same_as_tree(dialect: str, source: SourceFile, start: str = "start") -> str | None:
    """None when the fast path gives exactly Lark's result, or gives way where Lark fails."""
    try:
        reference = _reference(dialect, source, start)
    except (RobolangError, RecursionError):
        reference = None
    try:
        fast = _fast(dialect, source, start)
    except FastPathFailed:
        return None if reference is None else "the fast path gave way, but Lark's tree path succeeds"
    if reference is None:
        return "the fast path succeeded, but Lark's tree path fails"
    return difference(fast, reference)
