"""The AML syntax tree: frozen dataclasses from the transformer, read by the AML checker.

Leaves that are the same in both languages (numbers, strings, names, identifiers, the empty
statement) are AL's classes, re-exported; every node that holds AML expressions or statements
is AML's own, so the two syntax trees stay separately typed.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from robolang.al.nodes import Empty, Ident, Name, Number, String
from robolang.source import NO_SPAN, Span

__all__ = [
    "Aggregate",
    "Assign",
    "AssignItem",
    "Binary",
    "Block",
    "Call",
    "CallStmt",
    "Empty",
    "Expr",
    "Ident",
    "If",
    "IfExpr",
    "Name",
    "NewDecl",
    "Number",
    "Program",
    "Quoted",
    "Repeat",
    "Return",
    "Stmt",
    "String",
    "Subr",
    "Unary",
    "While",
]


@dataclass(frozen=True, slots=True)
class Aggregate:
    """``<a, b, c>`` (``<>`` is the empty aggregate)."""

    items: tuple[Expr, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Quoted:
    """``$ NAME``: a routine's name as a value (for APPLY)."""

    name: str
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class IfExpr:
    """``IF c THEN a ELSE b`` used as a value."""

    condition: Expr
    then: Expr
    else_: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Call:
    """``NAME(args)``: a routine, a SUBR, or an aggregate's element (``A(i)``)."""

    name: str
    args: tuple[Expr, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)
    name_span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Unary:
    """``-x``, ``+x`` or ``NOT x``."""

    op: str
    operand: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Binary:
    """``a op b``; relations are normalised to ``= <> < > <= >=``."""

    op: str
    left: Expr
    right: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)
    op_span: Span = field(default=NO_SPAN, compare=False, repr=False)


Expr = Number | String | Name | Quoted | Aggregate | Call | Unary | Binary | IfExpr


@dataclass(frozen=True, slots=True)
class NewDecl:
    """``NAME: NEW value;`` (or ``STATIC``: one variable shared by every call of the SUBR)."""

    name: Ident
    value: Expr
    static: bool = False
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Subr:
    """``NAME: SUBR(params); statements END;``."""

    name: Ident
    params: tuple[Ident, ...]
    body: tuple[Stmt, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Assign:
    """``name = value;``."""

    target: Name
    value: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class AssignItem:
    """``name(i) = value;``: one element of an aggregate (1-based)."""

    target: Name
    indices: tuple[Expr, ...]
    value: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class CallStmt:
    """``NAME(args);`` or the command form ``(NAME arg arg);``."""

    call: Call
    command_form: bool = False
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Repeat:
    """``REPEAT statements UNTIL condition;``."""

    body: tuple[Stmt, ...]
    condition: Expr
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class If:
    """``IF c THEN s [ELSE s]`` as a statement."""

    condition: Expr
    then: Stmt
    else_: Stmt | None = None
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class While:
    """``WHILE c DO s``."""

    condition: Expr
    body: Stmt
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Block:
    """``BEGIN statements END;``."""

    body: tuple[Stmt, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


@dataclass(frozen=True, slots=True)
class Return:
    """``RETURN;`` or ``RETURN(value);``."""

    value: Expr | None = None
    span: Span = field(default=NO_SPAN, compare=False, repr=False)


Stmt = NewDecl | Subr | Assign | AssignItem | CallStmt | If | While | Repeat | Block | Return | Empty


@dataclass(frozen=True, slots=True)
class Program:
    """A parsed AML file."""

    file: str
    body: tuple[Stmt, ...]
    span: Span = field(default=NO_SPAN, compare=False, repr=False)
