"""Hover: what a word under the cursor is — a name's type and dimension, a unit, a built-in, a keyword.

A declared name shows its declaration as AL writes it (``DISTANCE SCALAR d``, with the dimension
its first assignment gave a plain ``SCALAR``) and the SI unit of its dimension; a unit its factor
to SI; a built-in its signature and one line; a keyword one line (:mod:`.words`); a cell's frame
or device the cell it comes from.
"""

from __future__ import annotations

import re
from fractions import Fraction
from typing import Any

from robolang.ir import types as t
from robolang.lsp.analysis import Analysis, key_of
from robolang.lsp.cells import CellInfo
from robolang.lsp.index import Definition, Index, Use
from robolang.lsp.words import (
    AL_CLAUSE_DOCS,
    AL_CONSTANT_DOCS,
    AL_FUNCTION_DOCS,
    AL_KEYWORD_DOCS,
    AML_KEYWORD_DOCS,
    AML_ROUTINE_DOCS,
)
from robolang.source import Span
from robolang.units import NAMED_DIMENSIONS, UNITS, Dim

WORD = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")
_SI = (("m", "length"), ("rad", "angle"), ("s", "time"), ("kg", "mass"))


def word_at(line_text: str, column: int) -> tuple[str, int, int] | None:
    """The word under (or just before) 1-based ``column``, with its start and end columns."""
    for m in WORD.finditer(line_text):
        if m.start() + 1 <= column <= m.end() + 1:
            return m.group(0), m.start() + 1, m.end() + 1
    return None


def si_unit(dim: Dim) -> str:
    """The SI unit of a dimension, as ``m``, ``rad/s``, ``kg·m·s^-2``; ``1`` when dimensionless."""
    up: list[str] = []
    down: list[str] = []
    for symbol, base in _SI:
        exp: Fraction = getattr(dim, base)
        if exp == 0:
            continue
        text = symbol if abs(exp) == 1 else f"{symbol}^{abs(exp)}"
        (up if exp > 0 else down).append(text)
    if not up and not down:
        return "1"
    head = "·".join(up) or "1"
    return head + ("/" + "·".join(down) if down else "")


def dimension_word(dim: Dim) -> str:
    """The word AL declares ``dim`` with (``DISTANCE``), or its formula when it has no word."""
    for word, d in NAMED_DIMENSIONS.items():
        if d == dim:
            return word.upper()
    return dim.name


def declared_as(ty: t.Type) -> str:
    """A type as an AL declaration writes it: ``DISTANCE SCALAR``, ``FRAME``, ``TIME SCALAR ARRAY[2]``."""
    if isinstance(ty, t.ScalarType | t.VectorType):
        word = "SCALAR" if isinstance(ty, t.ScalarType) else "VECTOR"
        if ty.dim is None:
            return word
        return word if ty.dim.is_dimensionless else f"{dimension_word(ty.dim)} {word}"
    if isinstance(ty, t.ArrayType):
        return f"{declared_as(ty.element)} ARRAY[{', '.join(['…'] * ty.rank)}]"
    return str(ty)


def _dimension_line(ty: t.Type) -> str:
    dim = getattr(ty, "dim", None)
    if isinstance(ty, t.ArrayType):
        dim = getattr(ty.element, "dim", None)
    if isinstance(ty, t.ScalarType | t.VectorType | t.ArrayType) and dim is None:
        return "dimension: not fixed yet (its first assignment with a unit fixes it)"
    if isinstance(dim, Dim):
        return (
            "dimensionless" if dim.is_dimensionless else f"dimension: {dim.name} · SI unit {si_unit(dim)}"
        )
    return ""


def _code(dialect: str, text: str) -> str:
    return f"```{dialect}\n{text}\n```"


def _where(d: Definition, main: str) -> str:
    place = f"line {d.span.line}" if d.span.file == main else f"{d.span.file}:{d.span.line}"
    how = "declared by its first assignment" if d.implicit else "declared"
    inside = f" in {d.container}" if d.container else ""
    return f"{d.kind}{inside}, {how} at {place}"


def _procedure(sym: Any) -> str:
    params = ", ".join(
        f"{'REFERENCE ' if by_ref else ''}{declared_as(ty)} {name}" for name, ty, by_ref in sym.params
    )
    result = f"{declared_as(sym.result)} " if sym.result is not None else ""
    return f"{result}PROCEDURE {sym.name}({params})"


def describe_definition(analysis: Analysis, d: Definition) -> str:
    """The hover text of a declared name."""
    sym = analysis.symbols.get(key_of(d.span))
    dialect = analysis.dialect
    if d.kind in ("procedure",) and sym is not None and hasattr(sym, "params"):
        return _code(dialect, _procedure(sym)) + "\n\n" + _where(d, analysis.main)
    if d.kind == "subr":
        params = ", ".join(getattr(sym, "params", ()))
        return _code(dialect, f"{d.name}: SUBR({params})") + "\n\n" + _where(d, analysis.main)
    if d.kind == "label":
        return (
            _code(dialect, f"{d.name}: ON … DO …")
            + "\n\nmonitor label (ENABLE / DISABLE it), "
            + _where(d, analysis.main)
        )
    if d.kind == "dimension":
        return _code(dialect, f"DIMENSION {d.name}") + "\n\n" + _where(d, analysis.main)
    ty = getattr(sym, "type", None)
    if dialect == "aml" or ty is None or isinstance(ty, t.DynamicType):
        shown = _code(dialect, f"{d.name}: NEW …") if dialect == "aml" else _code(dialect, d.name)
        return (
            shown + "\n\n" + _where(d, analysis.main) + (" · dynamically typed" if dialect == "aml" else "")
        )
    parts = [_code(dialect, f"{declared_as(ty)} {d.name}"), _where(d, analysis.main)]
    line = _dimension_line(ty)
    if line:
        parts.append(line)
    return "\n\n".join(parts)


def describe_predeclared(dialect: str, word: str, cell: CellInfo | None) -> str | None:
    """The hover text of a predeclared name of ``dialect`` (or of the cell), or None."""
    return _al_predeclared(word, cell) if dialect == "al" else _aml_predeclared(word, cell)


def _cell_word(word: str, cell: CellInfo | None, dialect: str) -> str | None:
    if cell is None:
        return None
    low = word.lower()
    for frame in cell.frames:
        if frame.lower() == low:
            return (
                _code(dialect, f"FRAME {frame}")
                + f"\n\na named frame of the cell `{cell.name}` (predeclared)"
            )
    for device, what in cell.devices.items():
        if device.lower() == low:
            return _code(dialect, device) + f"\n\ndevice of the cell `{cell.name}`: {what}"
    return None


def _al_predeclared(word: str, cell: CellInfo | None) -> str | None:
    from robolang.al.prelude import CONFIG_WORDS, CONSTANTS, DEVICES, DIMENSION_WORDS, FUNCTIONS, UNIT_NAMES

    low, up = word.lower(), word.upper()
    found = _cell_word(word, cell, "al")
    if found is not None:
        return found
    if up in FUNCTIONS and up in AL_FUNCTION_DOCS:
        return _code("al", FUNCTIONS[up]) + f"\n\n{AL_FUNCTION_DOCS[up]}"
    if low in UNIT_NAMES:
        name, scale, dim = UNIT_NAMES[low]
        return (
            _code("al", word) + f"\n\nunit **{name}** of {dim.name}: 1 {word} = {scale:.10g} {si_unit(dim)}"
        )
    if low in CONSTANTS:
        const = CONSTANTS[low]
        return _code("al", f"{declared_as(const.type)} {const.name}") + (
            f"\n\npredeclared constant: {AL_CONSTANT_DOCS.get(low, '')}"
        )
    if low in DEVICES:
        info = DEVICES[low]
        what = "its value is its hand frame" if info.kind == "arm" else "its value is the finger opening"
        return _code("al", f"{declared_as(info.type)} {info.name}") + f"\n\n{info.kind} device ({what})"
    if low == "speed_factor" or up in AL_CLAUSE_DOCS:
        return _code("al", up) + f"\n\n{AL_CLAUSE_DOCS.get(up, '')}"
    if low in DIMENSION_WORDS:
        dim = DIMENSION_WORDS[low]
        return _code("al", up) + f"\n\ndimension word: {dim.name} · SI unit {si_unit(dim)}"
    if low in CONFIG_WORDS:
        return _code("al", up) + f"\n\nWITH CONFIG word of the PUMA's {CONFIG_WORDS[low]} (extension)"
    return None


def _aml_predeclared(word: str, cell: CellInfo | None) -> str | None:
    from robolang.aml.prelude import ARM_NAMES, GRIPPER_NAMES, RS1_JOINT_NAMES, SENSORS

    low, up = word.lower(), word.upper()
    found = _cell_word(word, cell, "aml")
    if found is not None:
        return found
    if up in AML_ROUTINE_DOCS:
        return (
            _code("aml", AML_ROUTINE_DOCS[up].split(":")[0])
            + "\n\n"
            + AML_ROUTINE_DOCS[up].split(": ", 1)[1]
        )
    if low in SENSORS:
        s = SENSORS[low]
        return _code("aml", s.name) + f"\n\nsensor: {s.meaning} (in {s.unit})"
    if low in GRIPPER_NAMES:
        return _code("aml", up) + "\n\nthe gripper as a joint (its opening in inches)"
    if low in ARM_NAMES:
        return (
            _code("aml", up)
            + "\n\nthe whole arm: MOVE(ARM, frame) moves the tool through inverse kinematics"
        )
    if low in RS1_JOINT_NAMES:
        return _code("aml", up) + f"\n\nthe RS-1's joint {RS1_JOINT_NAMES[low]}"
    if re.fullmatch(r"j[1-9]", low):
        return _code("aml", up) + f"\n\njoint {low[1]} of the robot"
    return None


def describe_keyword(dialect: str, word: str) -> str | None:
    """The hover text of a reserved word, or None."""
    docs = AL_KEYWORD_DOCS if dialect == "al" else AML_KEYWORD_DOCS
    up = word.upper()
    if up not in docs:
        return None
    return _code(dialect, up) + f"\n\n{docs[up]}"


def hover_text(
    analysis: Analysis | None,
    index: Index,
    dialect: str,
    cell: CellInfo | None,
    file: str,
    line_text: str,
    line: int,
    column: int,
) -> tuple[str, Span] | None:
    """The hover of the word at ``line``:``column`` and the span it covers, or None."""
    use: Use | None = index.at(file, line, column)
    if use is not None and use.definition is not None and analysis is not None:
        return describe_definition(analysis, use.definition), use.span
    found = word_at(line_text, column)
    if found is None:
        return None
    word, start, end = found
    span = Span(file, line, start, line, end)
    text = describe_keyword(dialect, word) if use is None else None
    if text is None:
        text = describe_predeclared(dialect, word, cell)
    if text is None and dialect == "al" and word.lower() in UNITS:
        return None
    return (text, span) if text is not None else None
