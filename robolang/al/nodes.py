"""The AL syntax tree: frozen dataclasses produced by the transformer, read by the checker.

Lark trees and tokens never get past :mod:`robolang.al.transform`; names keep the user's
spelling (AL is case-insensitive, so the checker compares ``name.lower()``). Spans are left out
of equality, so tests can compare trees built without positions.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from robolang.checking.nodes import (
    Empty as Empty,
    Ident as Ident,
    Name as Name,
    Number as Number,
    String as String,
)
from robolang.source import NO_SPAN, Span

# ---- expressions --------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Current:
    """``⊗`` (or ``@``): the location of the moved frame at the start of the motion."""

    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Call:
    """``f(args)``: a built-in function, a constructor (VECTOR, ROT, ...) or a procedure."""

    name: str
    args: tuple[Expr, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)
    name_span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Index:
    """``a[i, j]``: an array element."""

    name: str
    args: tuple[Expr, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Unary:
    """``-x``, ``+x`` or ``NOT x``."""

    op: str
    operand: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Binary:
    """``a op b``; op is one of ``+ - * / . WRT -> ^ = <> < > <= >= AND OR`` (ASCII spelling)."""

    op: str
    left: Expr
    right: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)
    op_span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Magnitude:
    """``|x|``: absolute value, vector length or rotation angle."""

    operand: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


Expr = Number | String | Name | Current | Call | Index | Unary | Binary | Magnitude

# ---- declarations -------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class TypeSpec:
    """``[dimension] type``, e.g. ``DISTANCE SCALAR``; either part may be missing."""

    type_word: str | None
    dim_word: Ident | None = None
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class VarDecl:
    """``[dim] TYPE a, b, c``."""

    type: TypeSpec
    names: tuple[Ident, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class ArrayItem:
    """``name[lo:hi, lo:hi]`` in an array declaration."""

    name: Ident
    bounds: tuple[tuple[Expr, Expr], ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class ArrayDecl:
    """``[dim] TYPE ARRAY a[1:3], b[0:2, 0:2]`` (EVENT ARRAY too)."""

    type: TypeSpec
    items: tuple[ArrayItem, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class EventDecl:
    """``EVENT e1, e2``."""

    names: tuple[Ident, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class DimensionDecl:
    """``DIMENSION acceleration = distance/time^2``."""

    name: Ident
    value: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Param:
    """One formal parameter: mode (VALUE/REFERENCE/None), type, name."""

    mode: str | None
    type: TypeSpec
    name: Ident
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class ProcDecl:
    """``[type] PROCEDURE name(params); body``."""

    result: TypeSpec | None
    name: Ident
    params: tuple[Param, ...]
    body: Stmt
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


# ---- statements ---------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Assign:
    """``target ← value``."""

    target: Name | Index
    value: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class ViaPoint:
    """One VIA point with its WHERE items (``DURATION = t``, ``VELOCITY = v``)."""

    point: Expr
    where: tuple[Expr, ...] = ()
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Via:
    """``VIA p1 [WHERE ...], p2 ...``."""

    points: tuple[ViaPoint, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)
    continued: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class With:
    """``WITH item [, item ...] [IN WORLD|HAND]``; the items are expressions like ``DURATION = 3*s``."""

    items: tuple[Expr, ...]
    frame_mode: Ident | None = None
    span: Span = field(default=NO_SPAN, compare=False, repr=False)
    continued: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Directly:
    """``DIRECTLY``: no approach or departure points."""

    span: Span = field(default=NO_SPAN, compare=False, repr=False)
    continued: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class OnClause:
    """``ON condition DO statement`` inside a MOVE."""

    condition: Expr
    action: Stmt
    span: Span = field(default=NO_SPAN, compare=False, repr=False)
    continued: Span | None = field(default=None, compare=False, repr=False)
    do_continued: Span | None = field(default=None, compare=False, repr=False)


Clause = Via | With | Directly | OnClause


@dataclass(frozen=True, slots=True)
class Move:
    """``MOVE subject TO target clauses``."""

    subject: Expr
    target: Expr
    clauses: tuple[Clause, ...] = ()
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Hand:
    """``OPEN hand [TO width]`` / ``CLOSE hand [TO width]``."""

    op: str
    hand: Expr
    width: Expr | None = None
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Center:
    """``CENTER barm``."""

    device: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Affix:
    """``AFFIX child TO parent [AT trans] [RIGIDLY|NONRIGIDLY]``."""

    child: Expr
    parent: Expr
    at: Expr | None = None
    mode: str | None = None
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Unfix:
    """``UNFIX child FROM parent``."""

    child: Expr
    parent: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class If:
    """``IF c THEN s [ELSE s]``."""

    condition: Expr
    then: Stmt
    else_: Stmt | None = None
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class For:
    """``FOR v ← a STEP b UNTIL c DO s``."""

    var: Ident
    start: Expr
    step: Expr
    until: Expr
    body: Stmt
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class While:
    """``WHILE c DO s``."""

    condition: Expr
    body: Stmt
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class DoUntil:
    """``DO s; ... UNTIL c``."""

    body: tuple[Stmt, ...]
    condition: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class CaseItem:
    """One arm of a CASE: explicit ``[n]`` labels or the next index."""

    labels: tuple[Expr, ...] | None
    body: Stmt
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Case:
    """``CASE e OF BEGIN s0; s1; ... END`` (0-based, SAIL style) with optional ``[n]`` labels."""

    selector: Expr
    items: tuple[CaseItem, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Cobegin:
    """``COBEGIN s1; s2; ... COEND``: branches that run concurrently."""

    branches: tuple[Stmt, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Block:
    """``BEGIN ["name"] ... END ["name"]``."""

    body: tuple[Stmt, ...]
    name: str | None = None
    end_name: str | None = None
    span: Span = field(default=NO_SPAN, compare=False, repr=False)
    end_span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Monitor:
    """A stand-alone condition monitor ``[DEFER] ON c DO s`` (active while its block runs)."""

    condition: Expr
    action: Stmt
    deferred: bool = False
    span: Span = field(default=NO_SPAN, compare=False, repr=False)
    do_continued: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Labelled:
    """``label: statement`` (labels name monitors for ENABLE/DISABLE)."""

    label: Ident
    stmt: Stmt
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Signal:
    """``SIGNAL e``."""

    event: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Wait:
    """``WAIT e``."""

    event: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Pause:
    """``PAUSE t``."""

    duration: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Abort:
    """``ABORT("message", values...)``."""

    args: tuple[Expr, ...] = ()
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Stop:
    """``STOP [arm]``."""

    device: Expr | None = None
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Print:
    """``PRINT(items)``."""

    args: tuple[Expr, ...] = ()
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Prompt:
    """``PROMPT(items)``: print and wait for the operator."""

    args: tuple[Expr, ...] = ()
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Enable:
    """``ENABLE label``."""

    label: Ident
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Disable:
    """``DISABLE label``."""

    label: Ident
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Return:
    """``RETURN [(value)]``."""

    value: Expr | None = None
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class CallStmt:
    """``name(args)`` as a statement: a procedure call (``bare``: written without parentheses)."""

    call: Call
    span: Span = field(default=NO_SPAN, compare=False, repr=False)
    bare: bool = field(default=False, compare=False)


@dataclass(frozen=True, slots=True)
class Require:
    """``REQUIRE "file"``: textual inclusion, resolved by the loader."""

    path: str
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Included:
    """The statements of a REQUIRE'd file, spliced in by the loader."""

    path: str
    body: tuple[Stmt, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


Stmt = (
    VarDecl
    | ArrayDecl
    | EventDecl
    | DimensionDecl
    | ProcDecl
    | Assign
    | Move
    | Hand
    | Center
    | Affix
    | Unfix
    | If
    | For
    | While
    | DoUntil
    | Case
    | Cobegin
    | Block
    | Monitor
    | Labelled
    | Signal
    | Wait
    | Pause
    | Abort
    | Stop
    | Print
    | Prompt
    | Enable
    | Disable
    | Return
    | CallStmt
    | Require
    | Included
    | Empty
)


@dataclass(frozen=True, slots=True)
class Program:
    """A parsed file: its top-level statements."""

    file: str
    body: tuple[Stmt, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)
