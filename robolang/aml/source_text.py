"""Values written back as AML source: what ``:save`` and ``:teach save`` emit in an AML session.

Numbers are written with 12 significant digits (:func:`robolang.checking.source_text.number`);
joints in inches (slides) and degrees (rotary joints), the seed's AML units. AL's writer is
:mod:`robolang.al.source_text`: the two dialects share only the number rule.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from robolang.checking.source_text import number
from robolang.units import INCH


def aml_joints(q: Sequence[float], prismatic: Sequence[bool]) -> str:
    """An AML aggregate of joint values: inches for slides, degrees for rotary joints."""
    parts = [number(x / INCH) if p else number(math.degrees(x)) for x, p in zip(q, prismatic, strict=True)]
    return "<" + ", ".join(parts) + ">"


def aml_value(value: object) -> str | None:
    """An AML literal for a plain value (a number, a string, an aggregate of them)."""
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, int | float):
        return number(float(value))
    if isinstance(value, str):
        return "'" + value.replace("'", "''") + "'"
    if isinstance(value, tuple):
        parts = [aml_value(v) for v in value]
        if any(p is None for p in parts):
            return None
        return "<" + ", ".join(p for p in parts if p is not None) + ">"
    return None
