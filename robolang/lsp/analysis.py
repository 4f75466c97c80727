"""One check of an AL or AML document, as ``robolang check`` does it, keeping what the editor needs.

The diagnostics are the checker's own (same codes, messages, hints, order). Besides them an
:class:`Analysis` keeps the syntax tree (for names and their uses, see :mod:`.index`) and the
symbols the checker declared, by the position of their declaration, with their final types
(a plain ``SCALAR`` gets its dimension from its first assignment): hover shows those. The
checkers are subclassed only to remember the scopes they open; they check exactly as usual.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

from robolang.al import nodes as n
from robolang.al.check import Checker
from robolang.al.check.symbols import AlScope
from robolang.al.loader import load
from robolang.aml.check.checker import AmlChecker
from robolang.checking import Scope, VarSym
from robolang.diagnostics import Diagnostic, RobolangError
from robolang.frontend import TooDeep, by_position, front_end_pass, too_deep
from robolang.lsp.incremental import StatementCache
from robolang.source import SourceFile, Span

#: A declaration's position: file, line, column.
Key = tuple[str, int, int]


def key_of(span: Span) -> Key:
    """The key of a declaration at ``span``."""
    return (span.file, span.line, span.column)


@dataclass(frozen=True)
class Analysis:
    """A checked document: diagnostics, every file read, the syntax tree, the declared symbols."""

    dialect: str
    main: str
    diagnostics: tuple[Diagnostic, ...]
    sources: dict[str, SourceFile]
    program: Any = None  # the AL (REQUIREs spliced in) or AML syntax tree; None after a syntax error
    symbols: dict[Key, Any] = field(default_factory=dict)
    frames: tuple[str, ...] = ()

    def requires(self) -> dict[str, Span]:
        """Each REQUIREd file's name → the REQUIRE line of the main file that brought it in."""
        out: dict[str, Span] = {}
        if self.program is None or self.dialect != "al":
            return out

        def walk(body: Sequence[Any], top: Span | None) -> None:
            for stmt in body:
                if isinstance(stmt, n.Included):
                    here = top or stmt.span
                    out.setdefault(stmt.path, here)
                    walk(stmt.body, here)
                elif isinstance(stmt, n.Block) and top is None:
                    walk(stmt.body, None)

        walk(self.program.body, None)
        return out


class _AlRecorder(Checker):
    """AL's checker, remembering every scope it opened (their symbols outlive the check)."""

    def __init__(self, predeclared: Sequence[str]) -> None:
        super().__init__(False, predeclared)
        self.opened: list[AlScope] = []

    @contextlib.contextmanager
    def scope(self, kind: str) -> Iterator[AlScope]:
        with super().scope(kind) as opened:
            self.opened.append(opened)
            yield opened


class _AmlRecorder(AmlChecker):
    """AML's checker, remembering each SUBR's scope."""

    opened: list[Scope[VarSym]]

    def body(self, stmts: Sequence[Any]) -> Any:
        if not hasattr(self, "opened"):
            self.opened = []
        out = super().body(stmts)
        if self.locals and self.locals[-1] not in self.opened:
            self.opened.append(self.locals[-1])
        return out


def analyse_al(
    source: SourceFile, frames: tuple[str, ...], cache: StatementCache | None = None
) -> Analysis:
    """Check an AL document as :func:`robolang.al.check_source` does (REQUIREs followed)."""
    cache = cache or StatementCache()
    try:
        with front_end_pass():
            loaded = load(source, parse_main=cache.parse)
            if loaded.program is None or any(d.is_error for d in loaded.diagnostics):
                return Analysis(
                    "al",
                    source.name,
                    by_position(loaded.diagnostics),
                    loaded.sources,
                    loaded.program,
                    {},
                    frames,
                )
            checker = _AlRecorder(frames)
            checker.diagnostics.extend(loaded.diagnostics)
            result = checker.check(loaded.program, tuple(loaded.sources))
            symbols = _al_symbols(checker)
            return Analysis(
                "al",
                source.name,
                by_position(result.diagnostics),
                loaded.sources,
                loaded.program,
                symbols,
                frames,
            )
    except TooDeep:
        return Analysis("al", source.name, (too_deep(source),), {source.name: source}, None, {}, frames)


def _al_symbols(checker: _AlRecorder) -> dict[Key, Any]:
    out: dict[Key, Any] = {}
    for scope in checker.opened:
        for sym in scope.names.values():
            span = getattr(sym, "span", None)
            if isinstance(span, Span) and span.line > 0:
                out.setdefault(key_of(span), sym)
    return out


def analyse_aml(source: SourceFile, robot: str, frames: tuple[str, ...]) -> Analysis:
    """Check an AML document as :func:`robolang.aml.check_source` does, for ``robot``."""
    from robolang.aml.check.symbols import JointInfo
    from robolang.aml.parser import parse_tree
    from robolang.aml.transform import to_program

    sources = {source.name: source}
    try:
        with front_end_pass():
            try:
                program = to_program(parse_tree(source), source)
            except RobolangError as exc:
                return Analysis("aml", source.name, exc.diagnostics, sources, None, {}, frames)
            checker = _AmlRecorder(JointInfo.of(robot), False, frames)
            result = checker.check(program, (source.name,))
            symbols: dict[Key, Any] = {}
            scopes = [checker.globals, *getattr(checker, "opened", [])]
            for scope in scopes:
                for sym in scope.names.values():
                    if sym.span.line > 0:
                        symbols.setdefault(key_of(sym.span), sym)
            for subr in checker.subrs.values():
                symbols.setdefault(key_of(subr.span), subr)
            return Analysis(
                "aml", source.name, by_position(result.diagnostics), sources, program, symbols, frames
            )
    except TooDeep:
        return Analysis("aml", source.name, (too_deep(source),), sources, None, {}, frames)
