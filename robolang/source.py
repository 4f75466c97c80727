"""Source files and spans: the one place that defines how positions are counted.

A :class:`Span` is 1-based in both line and column with an *exclusive* end, which is Lark's
convention, so converting a Lark position changes nothing. A zero-width span (start == end)
marks a point, e.g. the end of the input for "missing END". Columns count characters
(code points), not bytes.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path


@dataclass(frozen=True, slots=True)
class Span:
    """A region of one source file: 1-based line and column, end exclusive."""

    file: str
    line: int
    column: int
    end_line: int
    end_column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"

    def to(self, other: Span) -> Span:
        """The span from the start of ``self`` to the end of ``other``."""
        return Span(self.file, self.line, self.column, other.end_line, other.end_column)


NO_SPAN = Span("<none>", 0, 0, 0, 0)


@dataclass(frozen=True, slots=True)
class SourceFile:
    """The text of one program file with a line index; ``name`` is how diagnostics show it."""

    name: str
    text: str
    path: Path | None = None
    _lines: tuple[str, ...] = field(default=(), compare=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_lines", tuple(self.text.splitlines()))

    @staticmethod
    def read(path: Path, name: str | None = None) -> SourceFile:
        """Read a UTF-8 program file (a BOM is dropped); raises OSError / UnicodeDecodeError."""
        text = path.read_text(encoding="utf-8-sig")
        return SourceFile(name or str(path), text, path)

    def line(self, number: int) -> str:
        """Line ``number`` (1-based) without its newline; empty past the end."""
        if 1 <= number <= len(self._lines):
            return self._lines[number - 1]
        return ""

    @property
    def line_count(self) -> int:
        """The number of lines."""
        return len(self._lines)

    def end_span(self) -> Span:
        """A zero-width span just after the last character."""
        if not self._lines:
            return Span(self.name, 1, 1, 1, 1)
        last = len(self._lines)
        col = len(self._lines[-1]) + 1
        return Span(self.name, last, col, last, col)
