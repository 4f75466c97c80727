"""Reads an AL file and the files it REQUIREs into one node tree (includes resolved, cycles caught).

``REQUIRE "file"`` names a file relative to the including file. It may not reach outside the
folder of the main file unless the caller allows it (``robolang check --allow-outside``). A
file required twice is included once.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from robolang.al import nodes as n
from robolang.al.parser import parse_program
from robolang.diagnostics import Diagnostic, RobolangError, error
from robolang.source import SourceFile


@dataclass
class Loaded:
    """The spliced program, every source file read (by display name), and diagnostics so far."""

    program: n.Program | None
    sources: dict[str, SourceFile] = field(default_factory=dict)
    diagnostics: list[Diagnostic] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        """True when nothing so far is an error."""
        return self.program is not None and not any(d.is_error for d in self.diagnostics)


def parse_source(source: SourceFile) -> tuple[n.Program, list[Diagnostic]]:
    """Parse one file (no includes); raises RobolangError on a syntax error."""
    return parse_program(source)


#: How a file is parsed: its program and its warnings (a syntax error raises RobolangError).
Parse = Callable[[SourceFile], tuple[n.Program, list[Diagnostic]]]


class _Loader:
    def __init__(self, root: Path, allow_outside: bool, main: SourceFile | None = None,
                 parse_main: Parse = parse_source) -> None:
        self.root = root.resolve()
        self.allow_outside = allow_outside
        self.result = Loaded(None)
        self.seen: set[Path] = set()
        self.stack: list[Path] = []
        self.may_require = True
        self.main = main
        self.parse_main = parse_main

    def load(self, source: SourceFile) -> n.Program | None:
        self.result.sources[source.name] = source
        parse = self.parse_main if source is self.main else parse_source
        try:
            program, warnings = parse(source)
        except RobolangError as exc:
            self.result.diagnostics.extend(exc.diagnostics)
            return None
        self.result.diagnostics.extend(warnings)
        if source.path is not None:
            self.stack.append(source.path.resolve())
        base = source.path.parent if source.path is not None else Path.cwd()
        # Looking for misplaced REQUIREs walks the whole tree; a file that never says REQUIRE
        # has none (this saved a quarter of the time on long programs).
        outer = self.may_require
        self.may_require = "require" in source.text.lower()
        body = self._splice(program.body, base, level=0)
        self.may_require = outer
        if source.path is not None:
            self.stack.pop()
        return n.Program(program.file, body, program.span)

    def _splice(self, body: tuple[n.Stmt, ...], base: Path, level: int) -> tuple[n.Stmt, ...]:
        """Replace REQUIREs at ``level`` 0 (the file) or 1 (its outermost block) by the files."""
        out: list[n.Stmt] = []
        for stmt in body:
            if isinstance(stmt, n.Require):
                included = self._include(stmt, base)
                if included is not None:
                    out.append(included)
            elif isinstance(stmt, n.Block) and level == 0:
                inner = self._splice(stmt.body, base, level=1)
                out.append(n.Block(inner, stmt.name, stmt.end_name, stmt.span, stmt.end_span))
            else:
                if self.may_require:
                    self._reject_nested(stmt)
                out.append(stmt)
        return tuple(out)

    def _reject_nested(self, node: object) -> None:
        """Report every REQUIRE inside ``node`` (IF, loops, procedures, inner blocks …)."""
        if isinstance(node, n.Require):
            self.result.diagnostics.append(error("E502", _NOT_TOP_LEVEL, node.span))
            return
        if isinstance(node, tuple):
            for item in node:
                self._reject_nested(item)
        elif dataclasses.is_dataclass(node) and not isinstance(node, type):
            for f in dataclasses.fields(node):
                if f.name != "span":
                    self._reject_nested(getattr(node, f.name))

    def _include(self, stmt: n.Require, base: Path) -> n.Included | None:
        if any(ord(c) < 32 for c in stmt.path) or not stmt.path.strip():
            self.result.diagnostics.append(
                error("E504", f"REQUIRE {stmt.path!r}: a file name cannot be empty or hold control "
                      "characters", stmt.span)
            )
            return None
        target = (base / stmt.path).resolve()
        if not self.allow_outside and not target.is_relative_to(self.root):
            self.result.diagnostics.append(
                error(
                    "E501",
                    f"REQUIRE {stmt.path!r} reaches outside the program's folder {self.root}",
                    stmt.span,
                    hint="move the file under the program's folder, or pass --allow-outside",
                )
            )
            return None
        if target in self.stack:
            self.result.diagnostics.append(
                error(
                    "E503",
                    f"REQUIRE {stmt.path!r} includes itself (directly or through other files)",
                    stmt.span,
                )
            )
            return None
        if target in self.seen:
            return n.Included(stmt.path, (), stmt.span)
        self.seen.add(target)
        try:
            source = SourceFile.read(target, _display_name(target))
        except FileNotFoundError:
            self.result.diagnostics.append(
                error(
                    "E504", f"cannot find the REQUIRE'd file {stmt.path!r} (looked for {target})", stmt.span
                )
            )
            return None
        except UnicodeDecodeError as exc:
            self.result.diagnostics.append(
                error(
                    "E505",
                    f"cannot read the REQUIRE'd file {stmt.path!r}: it is not UTF-8 text "
                    f"({exc.reason} at byte {exc.start})",
                    stmt.span,
                )
            )
            return None
        except OSError as exc:
            self.result.diagnostics.append(
                error(
                    "E505", f"cannot read the REQUIRE'd file {stmt.path!r}: {exc.strerror or exc}", stmt.span
                )
            )
            return None
        program = self.load(source)
        if program is None:
            return None
        return n.Included(source.name, program.body, stmt.span)


_NOT_TOP_LEVEL = "REQUIRE must be at the top level of a file or of its outermost block"


def _display_name(path: Path) -> str:
    try:
        return str(path.relative_to(Path.cwd()))
    except ValueError:
        return str(path)


def load(source: SourceFile, allow_outside: bool = False, parse_main: Parse = parse_source) -> Loaded:
    """Parse ``source`` and everything it REQUIREs; syntax errors become diagnostics.

    ``parse_main`` parses ``source`` itself (the language server's incremental parse); the
    files it REQUIREs are always parsed whole.
    """
    root = source.path.parent if source.path is not None else Path.cwd()
    loader = _Loader(root, allow_outside, source, parse_main)
    if source.path is not None:
        loader.seen.add(source.path.resolve())
    loader.result.program = loader.load(source)
    return loader.result
