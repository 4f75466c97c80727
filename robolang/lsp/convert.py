"""robolang diagnostics as LSP diagnostics: ranges, severities, codes, hints, notes, REQUIREd files.

A diagnostic in the document itself keeps its span. One in a file the document REQUIREs is
shown at the REQUIRE line that brought the file in (``in punto_A.al:3:5: …``) with the real
place as related information, so that an error in an included file is seen where it matters.
The hint is the message's second line (``hint: …``) and is kept in ``data`` for code actions.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from lsprotocol import types as lsp

from robolang.diagnostics import Diagnostic, Severity
from robolang.lsp.analysis import Analysis
from robolang.lsp.positions import UTF16, span_range, text_lines
from robolang.source import SourceFile, Span

_SEVERITY = {
    Severity.ERROR: lsp.DiagnosticSeverity.Error,
    Severity.WARNING: lsp.DiagnosticSeverity.Warning,
    Severity.NOTE: lsp.DiagnosticSeverity.Information,
}
SOURCE = "robolang"


def file_uri(path: Path) -> str:
    """The ``file:`` URI of a path."""
    return path.resolve().as_uri()


def _location(span: Span, sources: dict[str, SourceFile], encoding: str) -> lsp.Location | None:
    source = sources.get(span.file)
    if source is None or source.path is None or span.line < 1:
        return None
    return lsp.Location(file_uri(source.path), span_range(span, text_lines(source.text), encoding))


def to_lsp(
    d: Diagnostic,
    lines: Sequence[str],
    sources: dict[str, SourceFile],
    encoding: str = UTF16,
    at: Span | None = None,
) -> lsp.Diagnostic:
    """One diagnostic; ``at`` (a REQUIRE line) when it belongs to another file."""
    message = d.message if at is None else f"in {d.span}: {d.message}"
    if d.hint:
        message += f"\nhint: {d.hint}"
    related = []
    if at is not None:
        here = _location(d.span, sources, encoding)
        if here is not None:
            related.append(lsp.DiagnosticRelatedInformation(here, d.message))
    for span, note in d.notes:
        where = _location(span, sources, encoding)
        if where is not None:
            related.append(lsp.DiagnosticRelatedInformation(where, note))
    data = {"hint": d.hint, "code": d.code} if at is None else None
    return lsp.Diagnostic(
        range=span_range(at or d.span, lines, encoding),
        message=message,
        severity=_SEVERITY[d.severity],
        code=d.code,
        source=SOURCE,
        related_information=related or None,
        data=data,
    )


def document_diagnostics(
    diagnostics: Sequence[Diagnostic],
    main: str,
    text: str,
    analysis: Analysis | None,
    encoding: str = UTF16,
) -> list[lsp.Diagnostic]:
    """The diagnostics to publish for document ``main``, in reading order."""
    lines = text_lines(text)
    requires = analysis.requires() if analysis is not None else {}
    sources = analysis.sources if analysis is not None else {}
    out = []
    for d in diagnostics:
        if d.span.file == main:
            out.append(to_lsp(d, lines, sources, encoding))
        elif d.span.file in requires:
            out.append(to_lsp(d, lines, sources, encoding, at=requires[d.span.file]))
        else:  # a predeclared or unknown place: the start of the file
            out.append(to_lsp(d, lines, sources, encoding, at=Span(main, 1, 1, 1, 1)))
    return out
