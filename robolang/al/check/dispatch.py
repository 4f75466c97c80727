"""The statement table: AL node class → handler, filled by ``@handles`` in each handler module."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any, TypeVar

from robolang.al import nodes as n
from robolang.ir import nodes as ir

if TYPE_CHECKING:
    from robolang.al.check.checker import Checker

Handler = Callable[["Checker", Any], list[ir.Stmt]]
_H = TypeVar("_H", bound=Handler)

#: Node class → the function that checks such a statement and returns its IR.
STATEMENTS: dict[type, Handler] = {}

#: Statements that only declare (hoisted by the block that holds them).
DECLARATIONS = (n.ProcDecl, n.VarDecl, n.ArrayDecl, n.EventDecl, n.DimensionDecl, n.Empty)


def handles(*classes: type) -> Callable[[_H], _H]:
    """Register the decorated function as the handler of the statement node ``classes``."""

    def register(handler: _H) -> _H:
        for cls in classes:
            assert cls not in STATEMENTS, f"two handlers for {cls.__name__}"
            STATEMENTS[cls] = handler
        return handler

    return register
