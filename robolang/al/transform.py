"""Turns the Lark tree of an AL file into :mod:`robolang.al.nodes` (one method per grammar rule).

Besides building nodes it reports the purely syntactic warnings that need no names or types:
the seed's ``;`` continuations (W101) and a block whose END name differs from its BEGIN name.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from typing import Any

from lark import Token, Tree, v_args
from lark.exceptions import VisitError
from lark.tree import Meta

from robolang.al import nodes as n
from robolang.checking.transform import DialectTransformer, tree_nodes as _nodes
from robolang.diagnostics import Diagnostic, RobolangError, error, warning
from robolang.frontend import GivenSpans, SpanTransformer
from robolang.source import SourceFile, Span

_KEYWORD_TYPES = frozenset({"SCALAR", "VECTOR", "ROT", "FRAME", "TRANS", "EVENT"})
_OP_SPELLING = {
    "←": "<-",
    ":=": "<-",
    "→": "->",
    "≤": "<=",
    "≥": ">=",
    "≠": "<>",
    "#": "<>",
    "↑": "^",
    "∧": "AND",
    "&": "AND",
    "∨": "OR",
    "¬": "NOT",
    "~": "NOT",
}


def _op(tok: Token) -> str:
    value = str(tok)
    text = value.upper() if value.isalpha() else value
    return _OP_SPELLING.get(text, text)


def _tokens(children: Sequence[Any]) -> list[Token]:
    return [c for c in children if isinstance(c, Token)]


def _built(cls: Callable[..., Any]) -> Any:
    """A rule method that makes the node ``cls`` of the rule's parts, in order, and its span."""

    @v_args(meta=True)
    def rule(self: SpanTransformer, meta: Meta, children: list[Any]) -> Any:
        return cls(*_nodes(children), span=self._span(meta))

    return rule


class AlTransformer(DialectTransformer):
    """Lark tree → nodes; collects syntactic warnings in ``self.diagnostics``."""

    if_node, while_node, return_node = n.If, n.While, n.Return

    def __init__(self, source: SourceFile) -> None:
        super().__init__(source)
        self.diagnostics: list[Diagnostic] = []

    # ---- helpers (names, numbers, IF, WHILE, RETURN, ;; are DialectTransformer's) -------
    def _continued(self, tok: Token, before: str) -> Span:
        span = self._tok(tok)
        self.diagnostics.append(
            warning(
                "W101",
                f"';' before {before} continues the statement (the seed's layout)",
                span,
                hint=f"drop this ';' — a statement ends only at a ';' that is not followed by {before}",
            )
        )
        return span

    # ---- program and statements ---------------------------------------------------------
    @v_args(meta=True)
    def program(self, meta: Meta, children: list[Any]) -> n.Program:
        return n.Program(self.source.name, children[0], self._span(meta))

    def stmt_list(self, children: list[Any]) -> tuple[n.Stmt, ...]:
        return tuple(c for c in _nodes(children) if not isinstance(c, n.Empty))

    @v_args(meta=True)
    def labelled(self, meta: Meta, children: list[Any]) -> n.Labelled:
        name = children[0]
        return n.Labelled(self._ident(name), children[-1], self._span(meta))

    # ---- declarations -------------------------------------------------------------------
    def _typespec(self, toks: Sequence[Token], span: Span) -> n.TypeSpec:
        type_word = None
        dim = None
        for t in toks:
            if t.type in _KEYWORD_TYPES:
                type_word = t.type
            elif t.type == "NAME":
                dim = self._ident(t)
        return n.TypeSpec(type_word, dim, span)

    @v_args(meta=True)
    def var_decl(self, meta: Meta, children: list[Any]) -> n.VarDecl:
        names = children[-1]
        head = _tokens(children)
        return n.VarDecl(
            self._typespec(head, self._tok(head[0]).to(self._tok(head[-1]))), names, self._span(meta)
        )

    def name_list(self, children: list[Token]) -> tuple[n.Ident, ...]:
        return tuple(self._ident(t) for t in children)

    @v_args(meta=True)
    def array_decl(self, meta: Meta, children: list[Any]) -> n.ArrayDecl:
        head = [t for t in _tokens(children) if t.type != "ARRAY"]
        spec = self._typespec(head, self._tok(head[0]).to(self._tok(head[-1])))
        return n.ArrayDecl(spec, tuple(_nodes(children)), self._span(meta))

    @v_args(meta=True)
    def event_array_decl(self, meta: Meta, children: list[Any]) -> n.ArrayDecl:
        head = _tokens(children)[0]
        return n.ArrayDecl(
            n.TypeSpec("EVENT", None, self._tok(head)), tuple(_nodes(children)), self._span(meta)
        )

    @v_args(meta=True)
    def array_item(self, meta: Meta, children: list[Any]) -> n.ArrayItem:
        return n.ArrayItem(self._ident(children[0]), tuple(children[1:]), self._span(meta))

    def bound(self, children: list[Any]) -> tuple[n.Expr, n.Expr]:
        return (children[0], children[1])

    @v_args(meta=True)
    def event_decl(self, meta: Meta, children: list[Any]) -> n.EventDecl:
        return n.EventDecl(children[-1], self._span(meta))

    @v_args(meta=True)
    def dimension_decl(self, meta: Meta, children: list[Any]) -> n.DimensionDecl:
        name = _tokens(children)[1]
        return n.DimensionDecl(self._ident(name), children[-1], self._span(meta))

    @v_args(meta=True)
    def proc_decl(self, meta: Meta, children: list[Any]) -> n.ProcDecl:
        toks = _tokens(children)
        k = next(i for i, t in enumerate(toks) if t.type == "PROCEDURE")
        result = None
        if k > 0:
            result = self._typespec(toks[:k], self._tok(toks[0]).to(self._tok(toks[k - 1])))
        name = self._ident(toks[k + 1])
        rest = _nodes(children)
        params: tuple[n.Param, ...] = rest[0] if len(rest) == 2 else ()
        return n.ProcDecl(result, name, params, rest[-1], self._span(meta))

    def params(self, children: list[Any]) -> tuple[n.Param, ...]:
        out: list[n.Param] = []
        previous: tuple[str | None, n.TypeSpec] | None = None
        for words, span in _nodes(children):
            mode = None
            type_toks: list[Token] = []
            for t in words[:-1]:
                if t.type in ("VALUE", "REFERENCE"):
                    mode = t.type
                else:
                    type_toks.append(t)
            name = words[-1]
            if type_toks:
                spec = self._typespec(type_toks, self._tok(type_toks[0]).to(self._tok(type_toks[-1])))
                previous = (mode, spec)
            elif previous is not None and mode is None:
                mode, spec = previous
            else:
                spec = n.TypeSpec(None, None, self._tok(name))
            out.append(n.Param(mode, spec, self._ident(name), span))
        return tuple(out)

    @v_args(meta=True)
    def param_item(self, meta: Meta, children: list[Token]) -> tuple[list[Token], Span]:
        return (list(children), self._span(meta))

    # ---- simple statements --------------------------------------------------------------
    @v_args(meta=True)
    def assign(self, meta: Meta, children: list[Any]) -> n.Assign:
        return n.Assign(children[0], children[-1], self._span(meta))

    @v_args(meta=True)
    def lvalue(self, meta: Meta, children: list[Any]) -> n.Name:
        return n.Name(str(children[0]), self._span(meta))

    @v_args(meta=True)
    def lvalue_index(self, meta: Meta, children: list[Any]) -> n.Index:
        return n.Index(str(children[0]), children[1], self._span(meta))

    @v_args(meta=True)
    def move(self, meta: Meta, children: list[Any]) -> n.Move:
        parts = _nodes(children)
        return n.Move(parts[0], parts[1], tuple(parts[2:]), self._span(meta))

    def clause(self, children: list[Any]) -> n.Clause:
        body = children[-1]
        if len(children) == 2:
            first = _nodes([body])[0]
            word = {n.Via: "VIA", n.With: "WITH", n.OnClause: "ON", n.Directly: "DIRECTLY"}[type(first)]
            span = self._continued(children[0], word)
            replaced: n.Clause = dataclasses.replace(body, continued=span)
            return replaced
        clause: n.Clause = body
        return clause

    @v_args(meta=True)
    def via(self, meta: Meta, children: list[Any]) -> n.Via:
        return n.Via(tuple(_nodes(children)), self._span(meta))

    @v_args(meta=True)
    def via_point(self, meta: Meta, children: list[Any]) -> n.ViaPoint:
        exprs = _nodes(children)
        return n.ViaPoint(exprs[0], tuple(exprs[1:]), self._span(meta))

    @v_args(meta=True)
    def with_clause(self, meta: Meta, children: list[Any]) -> n.With:
        toks = _tokens(children)
        mode = self._ident(toks[-1]) if toks and toks[-1].type == "NAME" else None
        return n.With(tuple(_nodes(children)), mode, self._span(meta))

    @v_args(meta=True)
    def directly(self, meta: Meta, children: list[Any]) -> n.Directly:
        return n.Directly(self._span(meta))

    @v_args(meta=True)
    def on_clause(self, meta: Meta, children: list[Any]) -> n.OnClause:
        cond, action = _nodes(children)
        semi = [t for t in _tokens(children) if t.type == "SEMI_DO"]
        do_cont = self._continued(semi[0], "the DO of an ON clause") if semi else None
        return n.OnClause(cond, action, self._span(meta), do_continued=do_cont)

    @v_args(meta=True)
    def monitor(self, meta: Meta, children: list[Any]) -> n.Monitor:
        toks = _tokens(children)
        cond, action = _nodes(children)
        semi = [t for t in toks if t.type == "SEMI_DO"]
        do_cont = self._continued(semi[0], "the DO of an ON clause") if semi else None
        deferred = any(t.type == "DEFER" for t in toks)
        return n.Monitor(cond, action, deferred, self._span(meta), do_continued=do_cont)

    @v_args(meta=True)
    def open_hand(self, meta: Meta, children: list[Any]) -> n.Hand:
        parts = _nodes(children)
        return n.Hand("OPEN", parts[0], parts[1] if len(parts) > 1 else None, self._span(meta))

    @v_args(meta=True)
    def close_hand(self, meta: Meta, children: list[Any]) -> n.Hand:
        parts = _nodes(children)
        return n.Hand("CLOSE", parts[0], parts[1] if len(parts) > 1 else None, self._span(meta))

    @v_args(meta=True)
    def center(self, meta: Meta, children: list[Any]) -> n.Center:
        return n.Center(_nodes(children)[0], self._span(meta))

    @v_args(meta=True)
    def affix(self, meta: Meta, children: list[Any]) -> n.Affix:
        parts = _nodes(children)
        mode = parts.pop() if parts and isinstance(parts[-1], str) else None
        at = parts[2] if len(parts) > 2 else None
        return n.Affix(parts[0], parts[1], at, mode, self._span(meta))

    @v_args(meta=True)
    def affix_mode_first(self, meta: Meta, children: list[Any]) -> n.Affix:
        child, parent, mode, at = _nodes(children)
        return n.Affix(child, parent, at, mode, self._span(meta))

    def affix_mode(self, children: list[Token]) -> str:
        return children[0].type

    @v_args(meta=True)
    def unfix(self, meta: Meta, children: list[Any]) -> n.Unfix:
        parts = _nodes(children)
        return n.Unfix(parts[0], parts[1], self._span(meta))

    @v_args(meta=True)
    def for_stmt(self, meta: Meta, children: list[Any]) -> n.For:
        var = _tokens(children)[1]
        start, step, until, body = _nodes(children)
        return n.For(self._ident(var), start, step, until, body, self._span(meta))

    @v_args(meta=True)
    def case_stmt(self, meta: Meta, children: list[Any]) -> n.Case:
        parts = _nodes(children)
        items = list(parts[1:])
        while items and items[-1].labels is None and isinstance(items[-1].body, n.Empty):
            items.pop()  # a ';' before END
        return n.Case(parts[0], tuple(items), self._span(meta))

    @v_args(meta=True)
    def case_item(self, meta: Meta, children: list[Any]) -> n.CaseItem:
        return n.CaseItem(None, _nodes(children)[0], self._span(meta))

    @v_args(meta=True)
    def cobegin(self, meta: Meta, children: list[Any]) -> n.Cobegin:
        return n.Cobegin(_nodes(children)[0], self._span(meta))

    @v_args(meta=True)
    def block(self, meta: Meta, children: list[Any]) -> n.Block:
        names = [t for t in _tokens(children) if t.type == "STRING"]
        end = next(t for t in _tokens(children) if t.type == "END")
        begin_name = end_name = None
        body = _nodes(children)[0]
        for t in names:
            value = _unquote(t)
            if t.start_pos is not None and end.start_pos is not None and t.start_pos < end.start_pos:
                begin_name = value
            else:
                end_name = value
        span = self._span(meta)
        if begin_name is not None and end_name is not None and begin_name.lower() != end_name.lower():
            self.diagnostics.append(
                warning(
                    "W102",
                    f'END "{end_name}" closes BEGIN "{begin_name}"',
                    self._tok([t for t in names if _unquote(t) == end_name][-1]),
                    hint="the names of BEGIN and END should match",
                )
            )
        return n.Block(body, begin_name, end_name, span, self._tok(end))

    # rules whose node is its parts in order, then its span
    signal, wait, pause, stop = _built(n.Signal), _built(n.Wait), _built(n.Pause), _built(n.Stop)
    do_stmt, case_labelled = _built(n.DoUntil), _built(n.CaseItem)

    def _args_of(self, children: list[Any]) -> tuple[n.Expr, ...]:
        parts = _nodes(children)
        return tuple(parts[0]) if parts else ()

    @v_args(meta=True)
    def abort(self, meta: Meta, children: list[Any]) -> n.Abort:
        return n.Abort(self._args_of(children), self._span(meta))

    @v_args(meta=True)
    def print(self, meta: Meta, children: list[Any]) -> n.Print:
        return n.Print(self._args_of(children), self._span(meta))

    @v_args(meta=True)
    def prompt(self, meta: Meta, children: list[Any]) -> n.Prompt:
        return n.Prompt(self._args_of(children), self._span(meta))

    @v_args(meta=True)
    def enable(self, meta: Meta, children: list[Any]) -> n.Enable:
        return n.Enable(self._ident(_tokens(children)[-1]), self._span(meta))

    @v_args(meta=True)
    def disable(self, meta: Meta, children: list[Any]) -> n.Disable:
        return n.Disable(self._ident(_tokens(children)[-1]), self._span(meta))

    @v_args(meta=True)
    def call_stmt(self, meta: Meta, children: list[Any]) -> n.CallStmt:
        call = self.call(meta, children)
        return n.CallStmt(call, call.span)

    @v_args(meta=True)
    def name_stmt(self, meta: Meta, children: list[Any]) -> n.CallStmt:
        head = children[0]
        span = self._span(meta)
        return n.CallStmt(n.Call(str(head), (), span, self._tok(head)), span, bare=True)

    @v_args(meta=True)
    def require(self, meta: Meta, children: list[Any]) -> n.Require:
        path = next(t for t in _tokens(children) if t.type == "STRING")
        for word in (t for t in _tokens(children) if t.type == "NAME"):
            if word.value.upper() != "SOURCE_FILE":  # SAIL's REQUIRE "f" SOURCE_FILE
                self.diagnostics.append(
                    error(
                        "E506",
                        f"after REQUIRE \"file\" only SOURCE_FILE may follow, not '{word.value}'",
                        self._tok(word),
                    )
                )
        return n.Require(_unquote(path), self._span(meta))

    # ---- expressions --------------------------------------------------------------------
    @v_args(meta=True)
    def string(self, meta: Meta, children: list[Token]) -> n.String:
        return n.String(_unquote(children[0]), self._span(meta))

    @v_args(meta=True)
    def current(self, meta: Meta, children: list[Token]) -> n.Current:
        return n.Current(self._span(meta))

    @v_args(meta=True)
    def call(self, meta: Meta, children: list[Any]) -> n.Call:
        head = children[0]
        args = children[1] if len(children) > 1 and isinstance(children[1], tuple) else ()
        return n.Call(str(head), args, self._span(meta), self._tok(head))

    @v_args(meta=True)
    def constructor(self, meta: Meta, children: list[Any]) -> n.Call:
        head = children[0]
        args = children[1] if len(children) > 1 and isinstance(children[1], tuple) else ()
        return n.Call(head.type, args, self._span(meta), self._tok(head))

    @v_args(meta=True)
    def index(self, meta: Meta, children: list[Any]) -> n.Index:
        return n.Index(str(children[0]), children[1], self._span(meta))

    @v_args(meta=True)
    def magnitude(self, meta: Meta, children: list[Any]) -> n.Magnitude:
        return n.Magnitude(_nodes(children)[0], self._span(meta))

    # Operators arrive as a flat sequence (see the grammar) and are grouped here by precedence
    # climbing over the terms and operator tokens.
    def flat(self, children: list[Any]) -> n.Expr:
        stream: list[tuple[str, Any]] = []
        for c in children:
            if isinstance(c, _Prefixed):
                stream.extend(("pre", t) for t in c.ops)
                stream.append(("atom", c.operand))
            elif isinstance(c, Token):
                stream.append(("bin", c))
            else:
                stream.append(("atom", c))
        return _Climber(self, stream).run()

    def prefixed(self, children: list[Any]) -> _Prefixed:
        return _Prefixed(tuple(children[:-1]), children[-1])

    def prefixed_alone(self, children: list[Any]) -> n.Expr:
        stream: list[tuple[str, Any]] = [("pre", t) for t in children[:-1]]
        stream.append(("atom", children[-1]))
        return _Climber(self, stream).run()

    def paren(self, children: list[Any]) -> n.Expr:
        inner: n.Expr = children[0]
        return inner


@dataclasses.dataclass(frozen=True)
class _Prefixed:
    """Prefix operators in front of a primary, before precedence climbing."""

    ops: tuple[Token, ...]
    operand: n.Expr


_RELATION_OPS = frozenset({"=", "<>", "<", ">", "<=", ">="})
#: infix operator → (left binding power, right binding power); higher binds tighter.
_INFIX = {
    "OR": (1, 2),
    "AND": (2, 3),
    **dict.fromkeys(_RELATION_OPS, (4, 5)),
    "+": (5, 6),
    "-": (5, 6),
    "*": (6, 7),
    "/": (6, 7),
    ".": (6, 7),
    "WRT": (6, 7),
    "->": (6, 7),
    "^": (8, 8),  # right-associative
}
_PREFIX = {"NOT": 3, "-": 7, "+": 7}


class _Climber:
    """Precedence climbing (Pratt) over ("pre" | "bin", Token) and ("atom", node) items."""

    def __init__(self, owner: AlTransformer, stream: list[tuple[str, Any]]) -> None:
        self.owner = owner
        self.stream = stream
        self.pos = 0

    def run(self) -> n.Expr:
        return self.expr(0)

    def expr(self, min_bp: int) -> n.Expr:
        kind, item = self.stream[self.pos]
        self.pos += 1
        left: n.Expr
        if kind == "pre":
            op = _op(item)
            operand = self.expr(_PREFIX[op])
            left = n.Unary(op, operand, self.owner._tok(item).to(operand.span))
        else:
            left = item
        while self.pos < len(self.stream):
            tok = self.stream[self.pos][1]
            op = _op(tok)
            lbp, rbp = _INFIX[op]
            if lbp < min_bp:
                break
            self.pos += 1
            right = self.expr(rbp)
            left = n.Binary(op, left, right, left.span.to(right.span), self.owner._tok(tok))
            if op in _RELATION_OPS and self.pos < len(self.stream):
                nxt = _op(self.stream[self.pos][1])
                if nxt in _RELATION_OPS and _INFIX[nxt][0] >= min_bp:
                    raise RobolangError(
                        [
                            error(
                                "E132",
                                "comparisons do not chain",
                                self.owner._tok(self.stream[self.pos][1]),
                                hint="write a < b AND b < c",
                            )
                        ]
                    )
        return left


def _unquote(tok: Token) -> str:
    return str(tok)[1:-1].replace('""', '"')


class FastAlTransformer(GivenSpans, AlTransformer):
    """The same rule methods, called by :mod:`robolang.checking.lalr` with spans for metas."""


def to_program(tree: Tree[Token], source: SourceFile) -> tuple[n.Program, list[Diagnostic]]:
    """Build the node tree of one file and the syntactic warnings found on the way."""
    transformer = AlTransformer(source)
    try:
        program = transformer.transform(tree)
    except VisitError as exc:  # a syntax diagnostic raised inside a rule method
        if isinstance(exc.orig_exc, RobolangError):
            raise exc.orig_exc from None
        raise
    return program, transformer.diagnostics
