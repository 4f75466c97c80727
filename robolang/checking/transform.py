"""The rule methods AL's and AML's tree transformers share: names, numbers, IF, WHILE, RETURN, ``;;``.

Both grammars spell these rules alike; the leaves are the shared nodes of
:mod:`robolang.checking.nodes`, and the three statements are built from each dialect's own
class (named by the subclass), whose fields are the same.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from lark import Token, v_args
from lark.tree import Meta

from robolang.checking.nodes import Empty, Ident, Name, Number
from robolang.frontend import SpanTransformer


def tree_nodes(children: Sequence[Any]) -> list[Any]:
    """The children that are not tokens (the nodes the rule's parts became)."""
    return [c for c in children if not isinstance(c, Token)]


class DialectTransformer(SpanTransformer):
    """A transformer's rules common to both dialects; a subclass names its statement classes."""

    #: The dialect's ``If(condition, then, else_, span)``, ``While(condition, body, span)`` and
    #: ``Return(value, span)``.
    if_node: Callable[..., Any]
    while_node: Callable[..., Any]
    return_node: Callable[..., Any]

    def _ident(self, tok: Token) -> Ident:
        return Ident(str(tok), self._tok(tok))

    @v_args(meta=True)
    def empty(self, meta: Meta, children: list[Any]) -> Empty:
        """``;;``: the empty statement."""
        return Empty(self._span(meta))

    @v_args(meta=True)
    def if_stmt(self, meta: Meta, children: list[Any]) -> Any:
        """IF condition THEN statement [ELSE statement]."""
        parts = tree_nodes(children)
        return self.if_node(parts[0], parts[1], parts[2] if len(parts) > 2 else None, self._span(meta))

    @v_args(meta=True)
    def while_stmt(self, meta: Meta, children: list[Any]) -> Any:
        """WHILE condition DO statement."""
        cond, body = tree_nodes(children)
        return self.while_node(cond, body, self._span(meta))

    @v_args(meta=True)
    def return_stmt(self, meta: Meta, children: list[Any]) -> Any:
        """RETURN [value]."""
        parts = tree_nodes(children)
        return self.return_node(parts[0] if parts else None, self._span(meta))

    def args(self, children: list[Any]) -> tuple[Any, ...]:
        """An argument list, as a tuple of expressions."""
        return tuple(children)

    @v_args(meta=True)
    def number(self, meta: Meta, children: list[Token]) -> Number:
        """A numeric literal, its text kept."""
        text = str(children[0])
        return Number(float(text), text, self._span(meta))

    @v_args(meta=True)
    def name(self, meta: Meta, children: list[Token]) -> Name:
        """A name as an expression."""
        return Name(str(children[0]), self._span(meta))
