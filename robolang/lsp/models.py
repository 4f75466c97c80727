"""Task (.task) and GDP (.gdp) files: their diagnostics, and their symbols for the outline.

Both are read by their own front ends (:mod:`robolang.task.language`, :mod:`robolang.gdp.gdp`),
which stop at the first mistake; the server shows that one (and the task file's warnings). The
outline lists a task file's WORLD, FEATUREs and states, and a GDP file's procedures and solids.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from robolang.diagnostics import Diagnostic, RobolangError
from robolang.source import SourceFile, Span


@dataclass(frozen=True)
class ModelSymbol:
    """One entry of a task or GDP file's outline."""

    name: str
    kind: str  # world, feature, state, procedure, solid
    span: Span


def check_task(source: SourceFile) -> tuple[tuple[Diagnostic, ...], list[ModelSymbol]]:
    """A task file's diagnostics and outline."""
    from robolang.task.language import parse

    try:
        task = parse(source)
    except RobolangError as exc:
        return exc.diagnostics, []
    symbols = []
    if task.world is not None:
        symbols.append(ModelSymbol(task.world.text, "world", task.world.span))
    for alias_key in task.features:
        span = _find_word(source, alias_key, r"FEATURE\s+")
        if span is not None:
            symbols.append(
                ModelSymbol(source.text[_offset(source, span) :][: len(alias_key)], "feature", span)
            )
    for state in task.states.values():
        symbols.append(ModelSymbol(state.name.text, "state", state.name.span))
    return task.warnings, symbols


def check_gdp(source: SourceFile) -> tuple[tuple[Diagnostic, ...], list[ModelSymbol]]:
    """A GDP file's diagnostics (it is built, as ``robolang model`` builds it) and outline."""
    from robolang.gdp.gdp import build

    symbols = []
    for m in re.finditer(
        r"^\s*([A-Za-z_]\w*)\s*:\s*PROCEDURE\b", source.text, re.MULTILINE | re.IGNORECASE
    ):
        symbols.append(ModelSymbol(m.group(1), "procedure", _span_at(source, m.start(1), len(m.group(1)))))
    seen: set[str] = set()
    for m in re.finditer(r"<<\s*([A-Za-z_]\w*)\s*>>", source.text):
        if m.group(1).lower() not in seen:
            seen.add(m.group(1).lower())
            symbols.append(ModelSymbol(m.group(1), "solid", _span_at(source, m.start(1), len(m.group(1)))))
    try:
        build(source)
    except RobolangError as exc:
        return exc.diagnostics, symbols
    return (), symbols


def _span_at(source: SourceFile, offset: int, length: int) -> Span:
    line = source.text.count("\n", 0, offset) + 1
    column = offset - (source.text.rfind("\n", 0, offset) + 1) + 1
    return Span(source.name, line, column, line, column + length)


def _offset(source: SourceFile, span: Span) -> int:
    lines = source.text.split("\n")
    return sum(len(x) + 1 for x in lines[: span.line - 1]) + span.column - 1


def _find_word(source: SourceFile, key: str, before: str) -> Span | None:
    m = re.search(before + r"(" + re.escape(key) + r")\b", source.text, re.IGNORECASE)
    return _span_at(source, m.start(1), len(key)) if m else None
