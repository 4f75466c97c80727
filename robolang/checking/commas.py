"""The seed's decimal comma (``VECTOR(1, 2,5, 3)``) between list items of AL or AML nodes: E102."""

from __future__ import annotations

import itertools
from collections.abc import Sequence

from robolang.checking.nodes import Number
from robolang.diagnostics import Diagnostic, error
from robolang.source import Span


def _leaf(expr: object, side: str) -> object:
    # Any binary node (AL's or AML's) has .left and .right.
    while hasattr(expr, "left") and hasattr(expr, "right"):
        expr = getattr(expr, side)
    return expr


def decimal_comma(left: object, right: object) -> Diagnostic | None:
    """E102 when two items of a list (AL or AML nodes) are ``digits,digits`` with nothing between."""
    a, b = _leaf(left, "right"), _leaf(right, "left")
    if not (isinstance(a, Number) and isinstance(b, Number) and a.text.isdigit() and b.text.isdigit()):
        return None
    if a.span.end_line != b.span.line or b.span.column != a.span.end_column + 1:
        return None
    return decimal_comma_error(a.span.file, a.span.line, a.span.column, a.text, b.text)


def first_decimal_comma(items: Sequence[object]) -> Diagnostic | None:
    """The first decimal comma between neighbouring items (``VECTOR(1, 2,5, 3)``), if any."""
    for left, right in itertools.pairwise(items):
        comma = decimal_comma(left, right)
        if comma is not None:
            return comma
    return None


def decimal_comma_error(file: str, line: int, column: int, whole: str, fraction: str) -> Diagnostic:
    """E102 for ``whole,fraction`` written at ``line:column`` (also used by the checker)."""
    written = f"{whole},{fraction}"
    span = Span(file, line, column, line, column + len(written))
    return error(
        "E102",
        f"'{written}' is not a number: decimals are written with a point",
        span,
        hint=f"write {whole}.{fraction}",
    )
