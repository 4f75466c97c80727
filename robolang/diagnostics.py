"""The one Diagnostic type, its renderer, and the error that carries diagnostics.

Every mistake a user can make — syntax, names, types, dimensions, and later run-time
failures — becomes a :class:`Diagnostic` with a stable code. Only ``cli`` and ``repl`` print;
everything else returns or raises diagnostics. Codes: ``E1xx`` syntax, ``E2xx`` names and
declarations, ``E3xx`` types and dimensions, ``E4xx`` statements and clauses, ``E5xx`` files,
``W…`` warnings (see docs/pages/al-diagnostics.md for the catalogue).
"""

from __future__ import annotations

import enum
import json
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from robolang.source import SourceFile, Span


class Severity(enum.Enum):
    """How bad a diagnostic is; only errors make ``check`` fail."""

    ERROR = "error"
    WARNING = "warning"
    NOTE = "note"


@dataclass(frozen=True, slots=True)
class Diagnostic:
    """One message about a place in a source file."""

    severity: Severity
    code: str
    message: str
    span: Span
    notes: tuple[tuple[Span, str], ...] = ()
    hint: str | None = None

    @property
    def is_error(self) -> bool:
        """True for severity ERROR."""
        return self.severity is Severity.ERROR

    def to_json(self) -> dict[str, object]:
        """A JSON-ready dict (positions 1-based, end exclusive)."""
        return {
            "severity": self.severity.value,
            "code": self.code,
            "message": self.message,
            "file": self.span.file,
            "line": self.span.line,
            "column": self.span.column,
            "end_line": self.span.end_line,
            "end_column": self.span.end_column,
            "notes": [
                {"file": s.file, "line": s.line, "column": s.column, "message": m} for s, m in self.notes
            ],
            "hint": self.hint,
        }


def error(
    code: str, message: str, span: Span, hint: str | None = None, notes: tuple[tuple[Span, str], ...] = ()
) -> Diagnostic:
    """Shorthand for an ERROR diagnostic."""
    return Diagnostic(Severity.ERROR, code, message, span, notes, hint)


def warning(
    code: str, message: str, span: Span, hint: str | None = None, notes: tuple[tuple[Span, str], ...] = ()
) -> Diagnostic:
    """Shorthand for a WARNING diagnostic."""
    return Diagnostic(Severity.WARNING, code, message, span, notes, hint)


class RobolangError(Exception):
    """A user mistake: carries the diagnostics that explain it (never an interpreter bug)."""

    def __init__(self, diagnostics: Iterable[Diagnostic]) -> None:
        self.diagnostics = tuple(diagnostics)
        first = self.diagnostics[0] if self.diagnostics else None
        super().__init__(f"{first.span}: {first.message}" if first else "error")


def _excerpt(span: Span, source: SourceFile | None) -> list[str]:
    if source is None or span.line < 1:
        return []
    text = source.line(span.line)
    gutter = str(span.line)
    pad = " " * len(gutter)
    start = max(span.column, 1)
    if span.end_line == span.line:
        end = max(span.end_column, start + 1)
    else:
        end = max(len(text) + 1, start + 1)
    # Tabs are expanded the same way in the line and in the caret padding, as Lark does.
    shown = text.expandtabs()
    lead = len(text[: start - 1].expandtabs())
    width = max(len(text[start - 1 : end - 1].expandtabs()), 1)
    if len(shown) > _EXCERPT_WIDTH:  # a very long line: a window round the caret, marked with …
        first = max(0, min(lead - _EXCERPT_WIDTH // 4, len(shown) - _EXCERPT_WIDTH))
        cut = shown[first : first + _EXCERPT_WIDTH]
        before = "…" if first > 0 else ""
        after = "…" if first + _EXCERPT_WIDTH < len(shown) else ""
        lead = lead - first + len(before)
        width = max(1, min(width, _EXCERPT_WIDTH - (lead - len(before))))
        shown = before + cut + after
    return [f"{gutter} | {shown}", f"{pad} | {' ' * lead}{'^' * width}"]


#: The widest source line a diagnostic shows whole; longer ones are cut round the caret.
_EXCERPT_WIDTH = 160


def render(diagnostic: Diagnostic, sources: Mapping[str, SourceFile]) -> str:
    """Render as ``file:line:col: error[E123]: message``, the source line, a caret run, notes, hint."""
    d = diagnostic
    lines = [f"{d.span}: {d.severity.value}[{d.code}]: {d.message}"]
    lines += _excerpt(d.span, sources.get(d.span.file))
    for span, message in d.notes:
        lines.append(f"  note: {span}: {message}")
        lines += ["  " + x for x in _excerpt(span, sources.get(span.file))]
    if d.hint:
        lines.append(f"  hint: {d.hint}")
    return "\n".join(lines)


def render_all(diagnostics: Iterable[Diagnostic], sources: Mapping[str, SourceFile]) -> str:
    """Render several diagnostics separated by blank lines."""
    return "\n\n".join(render(d, sources) for d in diagnostics)


def to_json(diagnostics: Iterable[Diagnostic]) -> str:
    """The diagnostics as a JSON list."""
    return json.dumps([d.to_json() for d in diagnostics], indent=2, ensure_ascii=False)
