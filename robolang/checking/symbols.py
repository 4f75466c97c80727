"""Variables and scope levels, as both checkers keep them."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Generic, TypeVar

from robolang.ir import nodes as ir, types as t
from robolang.source import Span

_Sym = TypeVar("_Sym")


@dataclass
class VarSym:
    """A variable in scope; an AL ``type`` may still gain a dimension (see robolang.al.check)."""

    name: str
    uid: int
    type: t.Type
    span: Span
    owner: int = 0
    implicit: bool = False

    def ref(self, span: Span) -> ir.Var:
        """A reference to the variable at ``span``."""
        return ir.Var(self.name, self.uid, self.type, self.owner, span)


@dataclass
class Scope(Generic[_Sym]):
    """One level of names (keys are lower case) and the variables declared by assignment in it."""

    kind: str  # "prelude" | "program" | "session" | "block" | "procedure"
    names: dict[str, _Sym] = field(default_factory=dict)
    implicit: list[VarSym] = field(default_factory=list)

    def implicit_declares(self, start: int = 0) -> tuple[ir.Declare, ...]:
        """The declarations of the implicit variables from the ``start``-th on."""
        return tuple(ir.Declare(v.ref(v.span), (), v.span) for v in self.implicit[start:])
