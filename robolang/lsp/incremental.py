"""Re-parse only the AL statements an edit touched; the rest of the syntax tree is kept.

Lark parses a 1,000-line program in about half a second, far beyond what typing allows. The
change is found by comparing the old and new texts (common prefix and suffix); in the innermost
block that holds it, the run of statements it touches — with the separators and blanks around
them, so that typing a new statement between two others is covered too — is parsed again on its
own (from the grammar's ``start`` rule, padded with blank lines so that Lark's positions are
the file's), and the spans after it move to their new lines and columns. Anything doubtful (the
edit reaches a block's BEGIN or END, a ``;`` at the run's edge went missing, a ``COMMENT``
statement, a DO/WITH/VIA at an edge whose ``;`` reads by what follows it) falls back to parsing
the whole file, so the result is always what a full parse gives.
"""

from __future__ import annotations

import dataclasses
import re
from bisect import bisect_left, bisect_right
from typing import Any, ClassVar

from robolang.al import nodes as n
from robolang.diagnostics import Diagnostic
from robolang.source import SourceFile, Span

_BLANKS = re.compile(r"(?:\s|\{[^}]*\})*")
_BLANKS_AT_END = re.compile(r"(?:\s|\{[^}]*\})*\Z")
_LEADING = re.compile(r"(?:\s|\{[^}]*\}|;)*")
_EDGE_WORD = re.compile(r"(do|with|via)(?![\w])", re.IGNORECASE)


def common_prefix(a: str, b: str) -> int:
    """The length of the common prefix of ``a`` and ``b`` (binary search over slices: C speed)."""
    lo, hi = 0, min(len(a), len(b))
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if a[lo:mid] == b[lo:mid]:
            lo = mid
        else:
            hi = mid - 1
    return lo


def common_suffix(a: str, b: str, limit: int) -> int:
    """The length of the common suffix of ``a`` and ``b``, at most ``limit``."""
    lo, hi = 0, min(len(a), len(b), limit)
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if a[len(a) - mid : len(a) - lo] == b[len(b) - mid : len(b) - lo]:
            lo = mid
        else:
            hi = mid - 1
    return lo


@dataclasses.dataclass
class _Parsed:
    text: str
    program: n.Program
    warnings: list[Diagnostic]
    starts: list[int]

    def offset(self, line: int, column: int) -> int:
        return self.starts[line - 1] + column - 1


def _line_starts(text: str) -> list[int]:
    starts = [0]
    starts.extend(m.end() for m in re.finditer("\n", text))
    return starts


class _Fallback(Exception):
    """The edit cannot be handled statement by statement."""


class StatementCache:
    """The last good parse of one AL file; :meth:`parse` reuses it where an edit allows.

    The cache owns its syntax tree: a later :meth:`parse` moves the spans of the old tree in
    place, so a caller keeps only the tree of its latest call. A text with a syntax error leaves
    the last good parse in place: the next edit is compared with that text.
    """

    def __init__(self) -> None:
        self._last: _Parsed | None = None
        self.reused = 0  # how many parses were incremental (for tests and the benchmark)

    def parse(self, source: SourceFile) -> tuple[n.Program, list[Diagnostic]]:
        """``source`` parsed as :func:`robolang.al.loader.parse_source` does; raises RobolangError."""
        from robolang.al.loader import parse_source

        quick = None
        if self._last is not None and self._last.program.file == source.name:
            try:
                quick = _Edit(self._last, source).apply()
            except _Fallback:
                quick = None
        if quick is not None:
            program, warnings = quick
            self.reused += 1
        else:
            program, warnings = parse_source(source)
        self._last = _Parsed(source.text, program, list(warnings), _line_starts(source.text))
        return program, list(warnings)


class _Edit:
    """One edit of the text: where it is, which statements it touches, and the new tree."""

    def __init__(self, last: _Parsed, source: SourceFile) -> None:
        self.last = last
        self.source = source
        old, new = last.text, source.text
        self.p = common_prefix(old, new)
        s = common_suffix(old, new, min(len(old), len(new)) - self.p)
        self.old_end = len(old) - s
        self.delta = len(new) - len(old)

    def apply(self) -> tuple[n.Program, list[Diagnostic]]:
        last = self.last
        if self.p == len(last.text) and self.delta == 0:
            return last.program, last.warnings
        if "comment" in self.source.text[self.p : self.old_end + self.delta].lower():
            raise _Fallback
        path = self._blocks()
        body = path[-1].body if path else last.program.body
        lo, hi, a, b = self._run(body, path[-1] if path else None)
        region = self.source.text[a : b + self.delta]
        if "comment" in region.lower():
            raise _Fallback
        fresh, warnings = self._parse_region(a, region, lo > 0, hi < len(body))
        mover = _Mover(last, self.old_end, self.source.text, self.old_end + self.delta)
        moved_warnings = [
            mover.diagnostic(w)
            for w in last.warnings
            if not a <= last.offset(w.span.line, w.span.column) < b
        ]
        replaced: tuple[Any, ...] = (*body[:lo], *fresh, *(mover.node(x) for x in body[hi:]))
        for depth in range(len(path) - 1, -1, -1):
            block = path[depth]
            outer = path[depth - 1].body if depth > 0 else last.program.body
            k = next(i for i, x in enumerate(outer) if x is block)
            new_block = n.Block(
                replaced, block.name, block.end_name, mover.span(block.span), mover.span(block.end_span)
            )
            replaced = (*outer[:k], new_block, *(mover.node(x) for x in outer[k + 1 :]))
        program = n.Program(last.program.file, replaced, mover.span(last.program.span))
        return program, [*moved_warnings, *warnings]

    def _extent(self, span: Span) -> tuple[int, int]:
        return self.last.offset(span.line, span.column), self.last.offset(span.end_line, span.end_column)

    def _blocks(self) -> list[n.Block]:
        """The blocks, outermost first, whose statement lists hold the whole edit."""
        path: list[n.Block] = []
        body = self.last.program.body
        while True:
            inner = None
            for stmt in body:
                if isinstance(stmt, n.Block) and stmt.body:
                    first = self._extent(stmt.body[0].span)[0]
                    end = self.last.offset(stmt.end_span.line, stmt.end_span.column)
                    if first <= self.p and self.old_end <= end:
                        inner = stmt
                        break
            if inner is None:
                return path
            path.append(inner)
            body = inner.body

    def _run(self, body: tuple[n.Stmt, ...], block: n.Block | None) -> tuple[int, int, int, int]:
        """The statements ``body[lo:hi]`` to parse again and their region ``[a, b)`` of the old text."""
        if not body:
            raise _Fallback
        extents = [self._extent(s.span) for s in body]
        ends = [e for _, e in extents]
        starts = [s for s, _ in extents]
        lo = bisect_left(ends, self.p)  # the first statement that ends at or after the edit
        hi = bisect_right(starts, self.old_end)  # one past the last that starts at or before its end
        if lo == 0:
            a = starts[0]
            if self.p < a:
                raise _Fallback  # before the first statement: a BEGIN, its name, a comment
        else:
            a = ends[lo - 1]
        if hi >= len(body):
            if block is not None:
                b = self.last.offset(block.end_span.line, block.end_span.column)
            else:
                b = len(self.last.text)
        else:
            b = starts[hi]
            if isinstance(body[hi], n.DoUntil):
                raise _Fallback  # its DO makes the ';' before it a SEMI_DO
        if self.old_end > b:
            raise _Fallback
        return lo, hi, a, b

    def _parse_region(
        self, a: int, region: str, after: bool, before: bool
    ) -> tuple[tuple[Any, ...], list[Diagnostic]]:
        """The statements of ``region`` (at offset ``a``), or :class:`_Fallback`.

        ``after``: a statement comes before the region (which then starts with its ``;``);
        ``before``: one comes after it (the region then ends with the ``;`` before it).
        """
        from robolang.al.loader import parse_source
        from robolang.diagnostics import RobolangError

        lead = _LEADING.match(region)
        if _EDGE_WORD.match(region, lead.end() if lead else 0):
            raise _Fallback  # a DO/WITH/VIA first: the ';' before it would be read otherwise
        blanks = _BLANKS.match(region)
        if after and not region.startswith(";", blanks.end() if blanks else 0):
            raise _Fallback
        tail = _BLANKS_AT_END.search(region)
        if before and not region[: tail.start() if tail else len(region)].endswith(";"):
            raise _Fallback
        line = bisect_right(self.last.starts, a)
        column = a - self.last.starts[line - 1] + 1
        padded = "\n" * (line - 1) + " " * (column - 1) + region
        try:
            program, warnings = parse_source(SourceFile(self.source.name, padded, self.source.path))
        except (RobolangError, RecursionError):
            raise _Fallback from None
        return tuple(program.body), list(warnings)


class _Mover:
    """Moves positions at or after the edit's old end to where that text now is, in place."""

    _FIELDS: ClassVar[dict[type, tuple[str, ...]]] = {}

    def __init__(self, last: _Parsed, old_end: int, new_text: str, new_end: int) -> None:
        line = bisect_right(last.starts, old_end)
        self.old = (line, old_end - last.starts[line - 1] + 1)
        new_line = new_text.count("\n", 0, new_end) + 1
        new_start = new_text.rfind("\n", 0, new_end) + 1
        self.new = (new_line, new_end - new_start + 1)
        self.lines = self.new[0] - self.old[0]
        self.idle = self.old == self.new
        self._seen: set[int] = set()

    def point(self, line: int, column: int) -> tuple[int, int]:
        """Where the old ``line``:``column`` is now."""
        if (line, column) < self.old:
            return line, column
        if line == self.old[0]:
            return self.new[0], self.new[1] + column - self.old[1]
        return line + self.lines, column

    def span(self, span: Span) -> Span:
        """A new span for ``span``, moved."""
        if self.idle:
            return span
        line, column = self.point(span.line, span.column)
        end_line, end_column = self.point(span.end_line, span.end_column)
        return Span(span.file, line, column, end_line, end_column)

    def diagnostic(self, d: Diagnostic) -> Diagnostic:
        """A kept warning, moved."""
        if self.idle:
            return d
        return dataclasses.replace(
            d, span=self.span(d.span), notes=tuple((self.span(s), m) for s, m in d.notes)
        )

    def node(self, node: Any) -> Any:
        """``node`` with every span in it moved in place (spans are not shared outside the cache)."""
        if self.idle:
            return node
        span = getattr(node, "span", None)
        if not self.lines and isinstance(span, Span) and span.line > self.old[0]:
            return node  # only the edited line's columns moved: a later statement keeps its place
        self._walk(node)
        return node

    def _walk(self, node: Any) -> None:
        if isinstance(node, Span):
            if id(node) not in self._seen:
                self._seen.add(id(node))
                line, column = self.point(node.line, node.column)
                end_line, end_column = self.point(node.end_line, node.end_column)
                object.__setattr__(node, "line", line)
                object.__setattr__(node, "column", column)
                object.__setattr__(node, "end_line", end_line)
                object.__setattr__(node, "end_column", end_column)
            return
        if isinstance(node, tuple):
            for item in node:
                self._walk(item)
            return
        names = self._FIELDS.get(type(node))
        if names is None:
            is_node = dataclasses.is_dataclass(node) and not isinstance(node, type)
            names = tuple(f.name for f in dataclasses.fields(node)) if is_node else ()
            self._FIELDS[type(node)] = names
        for name in names:
            self._walk(getattr(node, name))
