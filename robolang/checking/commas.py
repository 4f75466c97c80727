"""The seed's decimal comma (``VECTOR(1, 2,5, 3)``) between list items of AL or AML nodes: E102."""

from __future__ import annotations

import itertools
from collections.abc import Sequence

from robolang.al.nodes import Number
from robolang.al.syntax_errors import decimal_comma_error
from robolang.diagnostics import Diagnostic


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
