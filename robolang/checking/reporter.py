"""A checker's diagnostics: errors that return an error-typed IR value, and warnings."""

from __future__ import annotations

from robolang.diagnostics import Diagnostic, Severity, error, warning
from robolang.ir import nodes as ir, types as t
from robolang.source import Span


class Reporter:
    """Collects a checker's diagnostics; ``error`` returns a value of the error type."""

    def __init__(self) -> None:
        self.diagnostics: list[Diagnostic] = []

    def error(
        self,
        code: str,
        message: str,
        span: Span,
        hint: str | None = None,
        notes: tuple[tuple[Span, str], ...] = (),
    ) -> ir.Const:
        """Record an error; the returned constant has the error type, which fits anywhere."""
        self.diagnostics.append(error(code, message, span, hint, notes))
        return ir.Const(0.0, t.ERROR, "<error>", span)

    def argument_count(self, name: str, wanted: int, given: int, span: Span,
                       definition: tuple[Span, str]) -> None:
        """E313 at the call ``span`` unless ``name`` gets its ``wanted`` arguments (noting ``definition``)."""
        if given != wanted:
            self.error("E313", f"'{name}' takes {wanted} argument(s), got {given}", span, notes=(definition,))

    def warn(self, code: str, message: str, span: Span, hint: str | None = None) -> None:
        """Record a warning."""
        self.diagnostics.append(warning(code, message, span, hint))

    @property
    def has_errors(self) -> bool:
        """True when an error (not only warnings) has been recorded."""
        return any(d.severity is Severity.ERROR for d in self.diagnostics)
