"""Turns the Lark tree of an AML file into :mod:`robolang.aml.nodes` (one method per grammar rule)."""

from __future__ import annotations

from typing import Any

from lark import Token, Tree, v_args
from lark.tree import Meta

from robolang.aml import nodes as n
from robolang.checking.transform import DialectTransformer, tree_nodes as _nodes
from robolang.frontend import GivenSpans
from robolang.source import SourceFile

_RELATIONS = {"LT": "<", "LE": "<=", "EQ": "=", "NE": "<>", "GE": ">=", "GT": ">", "~=": "<>", "#": "<>"}


class AmlTransformer(DialectTransformer):
    """Lark tree → AML nodes."""

    if_node, while_node, return_node = n.If, n.While, n.Return

    @v_args(meta=True)
    def program(self, meta: Meta, children: list[Any]) -> n.Program:
        return n.Program(
            self.source.name, tuple(c for c in children if not isinstance(c, n.Empty)), self._span(meta)
        )

    @v_args(meta=True)
    def new_decl(self, meta: Meta, children: list[Any]) -> n.NewDecl:
        return n.NewDecl(self._ident(children[0]), _nodes(children)[0], False, self._span(meta))

    @v_args(meta=True)
    def static_decl(self, meta: Meta, children: list[Any]) -> n.NewDecl:
        return n.NewDecl(self._ident(children[0]), _nodes(children)[0], True, self._span(meta))

    @v_args(meta=True)
    def subr(self, meta: Meta, children: list[Any]) -> n.Subr:
        rest = _nodes(children)
        params: tuple[n.Ident, ...] = ()
        if rest and isinstance(rest[0], tuple):
            params = rest.pop(0)
        body = tuple(s for s in rest if not isinstance(s, n.Empty))
        return n.Subr(self._ident(children[0]), params, body, self._span(meta))

    def params(self, children: list[Token]) -> tuple[n.Ident, ...]:
        return tuple(self._ident(t) for t in children if t.type == "NAME")

    @v_args(meta=True)
    def assign(self, meta: Meta, children: list[Any]) -> n.Assign:
        name = children[0]
        return n.Assign(n.Name(str(name), self._tok(name)), _nodes(children)[0], self._span(meta))

    @v_args(meta=True)
    def assign_item(self, meta: Meta, children: list[Any]) -> n.AssignItem:
        name = children[0]
        indices, value = _nodes(children)
        return n.AssignItem(n.Name(str(name), self._tok(name)), indices, value, self._span(meta))

    @v_args(meta=True)
    def call_stmt(self, meta: Meta, children: list[Any]) -> n.CallStmt:
        return n.CallStmt(children[0], False, self._span(meta))

    @v_args(meta=True)
    def command(self, meta: Meta, children: list[Any]) -> n.Call:
        head = children[0]
        return n.Call(str(head), tuple(_nodes(children)), self._span(meta), self._tok(head))

    @v_args(meta=True)
    def command_call(self, meta: Meta, children: list[Any]) -> n.CallStmt:
        return n.CallStmt(children[0], True, self._span(meta))

    @v_args(meta=True)
    def repeat_stmt(self, meta: Meta, children: list[Any]) -> n.Repeat:
        parts = _nodes(children)
        body = tuple(s for s in parts[:-1] if not isinstance(s, n.Empty))
        return n.Repeat(body, parts[-1], self._span(meta))

    @v_args(meta=True)
    def block(self, meta: Meta, children: list[Any]) -> n.Block:
        body = tuple(s for s in _nodes(children) if not isinstance(s, n.Empty))
        return n.Block(body, self._span(meta))

    # ---- expressions ------------------------------------------------------------------
    agg_items = DialectTransformer.args  # names, numbers, IF, WHILE, RETURN: DialectTransformer

    @v_args(meta=True)
    def if_expr(self, meta: Meta, children: list[Any]) -> n.IfExpr:
        cond, then, else_ = _nodes(children)
        return n.IfExpr(cond, then, else_, self._span(meta))

    @v_args(meta=True)
    def binary(self, meta: Meta, children: list[Any]) -> n.Binary:
        left, op, right = children
        if isinstance(op, Tree):  # relop
            tok: Token = op.children[0]  # type: ignore[assignment]
            text = str(tok).upper()
            return n.Binary(_RELATIONS.get(text, text), left, right, self._span(meta), self._tok(tok))
        text = str(op).upper()
        return n.Binary(text, left, right, self._span(meta), self._tok(op))

    @v_args(meta=True)
    def unary(self, meta: Meta, children: list[Any]) -> n.Unary:
        op, operand = children
        return n.Unary(str(op).upper(), operand, self._span(meta))

    @v_args(meta=True)
    def string(self, meta: Meta, children: list[Token]) -> n.String:
        return n.String(str(children[0])[1:-1].replace("''", "'"), self._span(meta))

    @v_args(meta=True)
    def quoted(self, meta: Meta, children: list[Token]) -> n.Quoted:
        return n.Quoted(str(children[-1]), self._span(meta))

    @v_args(meta=True)
    def aggregate(self, meta: Meta, children: list[Any]) -> n.Aggregate:
        return n.Aggregate(tuple(_nodes(children)[0]), self._span(meta))

    @v_args(meta=True)
    def empty_aggregate(self, meta: Meta, children: list[Any]) -> n.Aggregate:
        return n.Aggregate((), self._span(meta))

    @v_args(meta=True)
    def call(self, meta: Meta, children: list[Any]) -> n.Call:
        head = children[0]
        args = children[1] if len(children) > 1 else ()
        return n.Call(str(head), tuple(args), self._span(meta), self._tok(head))


class FastAmlTransformer(GivenSpans, AmlTransformer):
    """The same rule methods, called by :mod:`robolang.checking.lalr` with spans for metas."""


def to_program(tree: Tree[Token], source: SourceFile) -> n.Program:
    """Build the node tree of one AML file."""
    program: n.Program = AmlTransformer(source).transform(tree)
    return program
