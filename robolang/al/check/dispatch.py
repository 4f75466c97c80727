"""The statement table: AL node class → handler, filled by ``@handles`` in each handler module."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from robolang.al import nodes as n
from robolang.ir import nodes as ir
from robolang.registry import Registrar

if TYPE_CHECKING:
    from robolang.al.check.checker import Checker

Handler = Callable[["Checker", Any], list[ir.Stmt]]

#: Node class → the function that checks such a statement and returns its IR.
STATEMENTS: dict[type, Handler] = {}

#: Statements that only declare (hoisted by the block that holds them).
DECLARATIONS = (n.ProcDecl, n.VarDecl, n.ArrayDecl, n.EventDecl, n.DimensionDecl, n.Empty)

#: ``@handles(cls, …)``: the decorated function is the handler of the statement node classes.
handles = Registrar(STATEMENTS, "handlers")
