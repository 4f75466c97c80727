r"""Positions: robolang spans (1-based, code points, end exclusive) as LSP ranges (0-based, UTF-16 …).

A span counts characters (code points) from 1; the protocol counts from 0 in the code units the
client and server agreed on at start-up (UTF-16 unless the client offers another). Lines are
split at ``\n`` only, as Lark counts them.
"""

from __future__ import annotations

from collections.abc import Sequence

from lsprotocol import types as lsp

from robolang.source import Span

UTF16 = "utf-16"
UTF8 = "utf-8"
UTF32 = "utf-32"


def text_lines(text: str) -> list[str]:
    """The lines of ``text`` as Lark numbers them (split at newlines only)."""
    return text.split("\n")


def _units(chars: str, encoding: str) -> int:
    """How many code units ``chars`` is in ``encoding``."""
    if encoding == UTF32 or chars.isascii():
        return len(chars)
    if encoding == UTF8:
        return len(chars.encode("utf-8", "surrogatepass"))
    return len(chars.encode("utf-16-le", "surrogatepass")) // 2


def position(lines: Sequence[str], line: int, column: int, encoding: str = UTF16) -> lsp.Position:
    """The LSP position of 1-based ``line``:``column`` (clamped into the text)."""
    row = min(max(line, 1), max(len(lines), 1)) - 1
    text = lines[row] if row < len(lines) else ""
    col = min(max(column, 1), len(text) + 1) - 1
    return lsp.Position(row, _units(text[:col], encoding))


def span_range(span: Span, lines: Sequence[str], encoding: str = UTF16) -> lsp.Range:
    """The LSP range of ``span``; a zero-width point span stays zero-width."""
    if span.line < 1:
        return lsp.Range(lsp.Position(0, 0), lsp.Position(0, 0))
    start = position(lines, span.line, span.column, encoding)
    end = position(lines, span.end_line, span.end_column, encoding)
    if (end.line, end.character) < (start.line, start.character):
        end = start
    return lsp.Range(start, end)


def column_of(lines: Sequence[str], pos: lsp.Position, encoding: str = UTF16) -> tuple[int, int]:
    """The 1-based line and code-point column of an LSP position."""
    row = min(max(pos.line, 0), max(len(lines) - 1, 0))
    text = lines[row] if row < len(lines) else ""
    if encoding == UTF32 or text.isascii():
        return row + 1, min(pos.character, len(text)) + 1
    units = 0
    for i, ch in enumerate(text):
        if units >= pos.character:
            return row + 1, i + 1
        units += _units(ch, encoding)
    return row + 1, len(text) + 1


def contains(span: Span, line: int, column: int) -> bool:
    """True when 1-based ``line``:``column`` lies in ``span`` (its end included: a cursor after a word)."""
    if (line, column) < (span.line, span.column):
        return False
    return (line, column) <= (span.end_line, span.end_column)
