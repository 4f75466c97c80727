"""Names and their uses in a syntax tree: what each name refers to, by AL's and AML's scope rules.

The checker resolves names too, but keeps no record of where; this walk follows the same rules
over the syntax tree (so it also works when the program has type errors): in AL declarations
are visible in their whole block (procedures and monitor labels too), a variable assigned
before any declaration lives at program (or procedure) level from that assignment on, a
procedure's parameters in its body; in AML the globals and SUBRs are the file's, NEW and the
parameters of a SUBR are its own, and the main statements are read before the SUBR bodies, as
the checker does. Predeclared names (units, constants, devices, built-ins, the cell's frames)
resolve to no definition: :mod:`.hover` explains them from the prelude tables.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

from robolang.al import nodes as n
from robolang.al.check.declarations import labelled_monitors
from robolang.aml import nodes as m
from robolang.lsp.analysis import Key, key_of
from robolang.source import Span


@dataclass
class Definition:
    """A declared name: its kind, where it is declared, and the extent of its scope."""

    name: str
    kind: str  # variable, array, event, procedure, parameter, label, dimension, subr
    span: Span
    scope: Span | None  # the block (or file) it is visible in; None: the whole file
    implicit: bool = False
    container: str | None = None  # the procedure or SUBR it belongs to


@dataclass
class Use:
    """One occurrence of a name: its span, and the definition it refers to (None: predeclared)."""

    name: str
    span: Span
    definition: Definition | None
    role: str = "use"  # use, declaration, call


@dataclass
class Index:
    """Every definition and every occurrence of a name, in reading order."""

    definitions: list[Definition] = field(default_factory=list)
    uses: list[Use] = field(default_factory=list)
    by_key: dict[Key, Definition] = field(default_factory=dict)

    def at(self, file: str, line: int, column: int) -> Use | None:
        """The occurrence under 1-based ``line``:``column`` (a cursor just after a name counts)."""
        best = None
        for use in self.uses:
            s = use.span
            if s.file == file and s.line == line and s.column <= column <= s.end_column:
                best = use
                if column < s.end_column:
                    return use
        return best

    def uses_of(self, definition: Definition) -> list[Use]:
        """Every occurrence of ``definition``, its declaration first."""
        return [u for u in self.uses if u.definition is definition]

    def visible(self, file: str, line: int, column: int) -> list[Definition]:
        """The definitions in scope at a place (innermost last; a later one of a name wins)."""
        out = []
        for d in self.definitions:
            if d.scope is None or (d.scope.file == file and _inside(d.scope, line, column)):
                out.append(d)
        return out


def _inside(span: Span, line: int, column: int) -> bool:
    return (span.line, span.column) <= (line, column) <= (span.end_line, span.end_column)


class _Scopes:
    """A stack of name levels while walking."""

    def __init__(self, index: Index) -> None:
        self.index = index
        self.levels: list[tuple[str, Span | None, dict[str, Definition]]] = []

    def push(self, kind: str, span: Span | None) -> None:
        self.levels.append((kind, span, {}))

    def pop(self) -> None:
        self.levels.pop()

    def lookup(self, name: str) -> Definition | None:
        key = name.lower()
        for _, _, names in reversed(self.levels):
            if key in names:
                return names[key]
        return None

    def define(
        self,
        name: str,
        kind: str,
        span: Span,
        level: int = -1,
        implicit: bool = False,
        container: str | None = None,
    ) -> Definition:
        _, scope, names = self.levels[level]
        definition = Definition(name, kind, span, scope, implicit, container)
        names.setdefault(name.lower(), definition)
        self.index.definitions.append(definition)
        self.index.by_key[key_of(span)] = definition
        self.index.uses.append(Use(name, span, definition, "declaration"))
        return definition

    def use(self, name: str, span: Span, role: str = "use") -> Definition | None:
        found = self.lookup(name)
        self.index.uses.append(Use(name, span, found, role))
        return found


def _name_span(span: Span, name: str) -> Span:
    """The span of the name at the start of ``span`` (``a[i]``, ``f(x)``)."""
    return Span(span.file, span.line, span.column, span.line, span.column + len(name))


# ---- AL -----------------------------------------------------------------------------------
class _AlWalk:
    def __init__(self) -> None:
        self.index = Index()
        self.scopes = _Scopes(self.index)
        self.procedure: str | None = None

    def program(self, program: n.Program) -> Index:
        self.scopes.push("program", None)
        self.body(program.body)
        return self.index

    def body(self, body: Sequence[n.Stmt]) -> None:
        stmts = _flatten(body)
        for stmt in stmts:
            self.hoist(stmt)
        for stmt in stmts:
            self.stmt(stmt)

    def hoist(self, stmt: Any) -> None:
        if isinstance(stmt, n.VarDecl):
            self.type_spec(stmt.type)
            for ident in stmt.names:
                self.scopes.define(ident.name, "variable", ident.span, container=self.procedure)
        elif isinstance(stmt, n.EventDecl):
            for ident in stmt.names:
                self.scopes.define(ident.name, "event", ident.span, container=self.procedure)
        elif isinstance(stmt, n.ArrayDecl):
            self.type_spec(stmt.type)
            for item in stmt.items:
                self.scopes.define(item.name.name, "array", item.name.span, container=self.procedure)
        elif isinstance(stmt, n.ProcDecl):
            self.scopes.define(stmt.name.name, "procedure", stmt.name.span, container=self.procedure)
        elif isinstance(stmt, n.DimensionDecl):
            self.scopes.define(stmt.name.name, "dimension", stmt.name.span)
        for labelled in labelled_monitors(stmt):
            self.scopes.define(labelled.label.name, "label", labelled.label.span, container=self.procedure)

    def type_spec(self, spec: n.TypeSpec | None) -> None:
        if spec is not None and spec.dim_word is not None:
            self.scopes.use(spec.dim_word.name, spec.dim_word.span)

    def implicit_level(self) -> int:
        for i in range(len(self.scopes.levels) - 1, -1, -1):
            if self.scopes.levels[i][0] in ("program", "procedure"):
                return i
        return 0

    def assign_target(self, target: Any) -> None:
        if isinstance(target, n.Index):
            self.scopes.use(target.name, _name_span(target.span, target.name))
            self.exprs(target.args)
            return
        if self.scopes.lookup(target.name) is None:
            self.scopes.define(
                target.name,
                "variable",
                target.span,
                self.implicit_level(),
                implicit=True,
                container=self.procedure,
            )
        else:
            self.scopes.use(target.name, target.span)

    def stmt(self, stmt: Any) -> None:
        if isinstance(stmt, n.VarDecl | n.EventDecl | n.ArrayDecl | n.DimensionDecl | n.Require):
            if isinstance(stmt, n.ArrayDecl):
                for item in stmt.items:
                    for lo, hi in item.bounds:
                        self.exprs((lo, hi))
            elif isinstance(stmt, n.DimensionDecl):
                self.expr(stmt.value)
            return
        if isinstance(stmt, n.Block):
            self.scopes.push("block", stmt.span)
            self.body(stmt.body)
            self.scopes.pop()
        elif isinstance(stmt, n.ProcDecl):
            self.procedure_decl(stmt)
        elif isinstance(stmt, n.Assign):
            self.expr(stmt.value)
            self.assign_target(stmt.target)
        elif isinstance(stmt, n.For):
            self.exprs((stmt.start, stmt.step, stmt.until))
            self.assign_target(n.Name(stmt.var.name, stmt.var.span))
            self.stmt(stmt.body)
        elif isinstance(stmt, n.Labelled):
            if self.scopes.lookup(stmt.label.name) is None:
                self.scopes.define(stmt.label.name, "label", stmt.label.span, container=self.procedure)
            self.stmt(stmt.stmt)
        elif isinstance(stmt, n.Enable | n.Disable):
            self.scopes.use(stmt.label.name, stmt.label.span)
        elif isinstance(stmt, n.CallStmt):
            self.expr(stmt.call)
        else:
            self.generic(stmt)

    def procedure_decl(self, stmt: n.ProcDecl) -> None:
        self.type_spec(stmt.result)
        outer = self.procedure
        self.procedure = stmt.name.name
        self.scopes.push("procedure", stmt.span)
        for p in stmt.params:
            self.type_spec(p.type)
            self.scopes.define(p.name.name, "parameter", p.name.span, container=stmt.name.name)
        self.stmt(stmt.body)
        self.scopes.pop()
        self.procedure = outer

    def generic(self, node: Any) -> None:
        """Every expression and statement inside a node without names of its own."""
        for f in dataclasses.fields(node):
            value = getattr(node, f.name)
            for item in value if isinstance(value, tuple) else (value,):
                if isinstance(item, n.Ident | Span | str) or item is None:
                    continue
                if _is_al_stmt(item):
                    self.stmt(item)
                elif dataclasses.is_dataclass(item):
                    self.expr(item)

    def exprs(self, items: Iterable[Any]) -> None:
        for item in items:
            self.expr(item)

    def expr(self, node: Any) -> None:
        if isinstance(node, n.Name):
            self.scopes.use(node.name, node.span)
        elif isinstance(node, n.Call):
            self.scopes.use(
                node.name,
                node.name_span if node.name_span.line else _name_span(node.span, node.name),
                "call",
            )
            self.exprs(node.args)
        elif isinstance(node, n.Index):
            self.scopes.use(node.name, _name_span(node.span, node.name))
            self.exprs(node.args)
        elif _is_al_stmt(node):
            self.stmt(node)
        elif dataclasses.is_dataclass(node) and not isinstance(node, type):
            self.generic(node)


_AL_STMTS: tuple[type, ...] = tuple(
    c
    for c in vars(n).values()
    if isinstance(c, type)
    and dataclasses.is_dataclass(c)
    and c.__module__ == n.__name__
    and c.__name__
    in {
        "VarDecl",
        "ArrayDecl",
        "EventDecl",
        "DimensionDecl",
        "ProcDecl",
        "Assign",
        "Move",
        "Hand",
        "Center",
        "Affix",
        "Unfix",
        "If",
        "For",
        "While",
        "DoUntil",
        "Case",
        "Cobegin",
        "Block",
        "Monitor",
        "Labelled",
        "Signal",
        "Wait",
        "Pause",
        "Abort",
        "Stop",
        "Print",
        "Prompt",
        "Enable",
        "Disable",
        "Return",
        "CallStmt",
        "Require",
        "Included",
    }
)


def _is_al_stmt(node: Any) -> bool:
    return isinstance(node, _AL_STMTS)


def _flatten(body: Sequence[Any]) -> list[Any]:
    out: list[Any] = []
    for stmt in body:
        if isinstance(stmt, n.Included):
            out.extend(_flatten(stmt.body))
        else:
            out.append(stmt)
    return out


# ---- AML ----------------------------------------------------------------------------------
class _AmlWalk:
    def __init__(self) -> None:
        self.index = Index()
        self.scopes = _Scopes(self.index)
        self.subr: str | None = None

    def program(self, program: m.Program) -> Index:
        self.scopes.push("program", None)
        for stmt in program.body:
            if isinstance(stmt, m.Subr) and self.scopes.lookup(stmt.name.name) is None:
                self.scopes.define(stmt.name.name, "subr", stmt.name.span)
        for stmt in program.body:
            if not isinstance(stmt, m.Subr):
                self.stmt(stmt)
        for stmt in program.body:
            if isinstance(stmt, m.Subr):
                self.subr_body(stmt)
        return self.index

    def subr_body(self, stmt: m.Subr) -> None:
        self.subr = stmt.name.name
        self.scopes.push("procedure", stmt.span)
        for p in stmt.params:
            self.scopes.define(p.name, "parameter", p.span, container=self.subr)
        for s in stmt.body:
            self.stmt(s)
        self.scopes.pop()
        self.subr = None

    def stmt(self, stmt: Any) -> None:
        if isinstance(stmt, m.NewDecl):
            self.expr(stmt.value)
            self.scopes.define(stmt.name.name, "variable", stmt.name.span, container=self.subr)
        elif isinstance(stmt, m.Assign):
            self.expr(stmt.value)
            if self.scopes.lookup(stmt.target.name) is None:
                self.scopes.define(
                    stmt.target.name, "variable", stmt.target.span, implicit=True, container=self.subr
                )
            else:
                self.scopes.use(stmt.target.name, stmt.target.span)
        elif isinstance(stmt, m.AssignItem):
            self.scopes.use(stmt.target.name, stmt.target.span)
            for i in stmt.indices:
                self.expr(i)
            self.expr(stmt.value)
        elif isinstance(stmt, m.Subr):
            self.subr_body(stmt)  # nested: the checker reports it (E606)
        elif isinstance(stmt, m.CallStmt):
            self.expr(stmt.call)
        elif dataclasses.is_dataclass(stmt):
            self.generic(stmt)

    def generic(self, node: Any) -> None:
        for f in dataclasses.fields(node):
            value = getattr(node, f.name)
            for item in value if isinstance(value, tuple) else (value,):
                if (
                    item is None
                    or isinstance(item, Span | str | m.Ident)
                    or not dataclasses.is_dataclass(item)
                ):
                    continue
                if isinstance(
                    item,
                    m.NewDecl
                    | m.Assign
                    | m.AssignItem
                    | m.CallStmt
                    | m.If
                    | m.While
                    | m.Repeat
                    | m.Block
                    | m.Return
                    | m.Subr,
                ):
                    self.stmt(item)
                else:
                    self.expr(item)

    def expr(self, node: Any) -> None:
        if isinstance(node, m.Name):
            self.scopes.use(node.name, node.span)
        elif isinstance(node, m.Call):
            span = node.name_span if node.name_span.line else _name_span(node.span, node.name)
            self.scopes.use(node.name, span, "call")
            for a in node.args:
                self.expr(a)
        elif isinstance(node, m.Quoted):
            self.scopes.use(
                node.name,
                Span(
                    node.span.file,
                    node.span.line,
                    node.span.end_column - len(node.name),
                    node.span.end_line,
                    node.span.end_column,
                ),
                "call",
            )
        elif dataclasses.is_dataclass(node) and not isinstance(node, type):
            self.generic(node)


def build_index(dialect: str, program: Any) -> Index:
    """The index of an AL or AML syntax tree."""
    if program is None:
        return Index()
    return _AlWalk().program(program) if dialect == "al" else _AmlWalk().program(program)
