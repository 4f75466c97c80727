"""The AL ``Checker``: its state, whole programs and REPL inputs, blocks, statement dispatch."""

from __future__ import annotations

import contextlib
import itertools
from collections.abc import Iterable, Iterator, Sequence
from typing import Literal

from robolang.al import nodes as n
from robolang.al.check import declarations, devices, events, exprs, moves, procedures, statements
from robolang.al.check.dispatch import DECLARATIONS, STATEMENTS
from robolang.al.check.retype import retype
from robolang.al.check.scopes import ScopeStack, prelude
from robolang.al.check.symbols import AlScope, CheckResult, ProcSym, Symbol
from robolang.al.prelude import DIMENSION_WORDS
from robolang.checking import Reporter, Scope, VarSym
from robolang.diagnostics import Diagnostic
from robolang.frontend import did_you_mean
from robolang.ir import nodes as ir, types as t
from robolang.source import Span
from robolang.units import Dim

#: The modules whose ``@handles`` functions fill the statement table.
HANDLER_MODULES = (devices, events, moves, procedures, statements)


class Checker(Reporter):
    """Checks one program (see the package doc); use :func:`check_program`.

    The checker is the context every handler receives: scopes and symbols, the procedure,
    motion and monitor being checked, the dimensions declared, and the diagnostics.
    """

    def __init__(self, strict: bool = False, predeclared: Iterable[str] = ()) -> None:
        self.strict = strict
        super().__init__()
        self._uids = itertools.count(1)
        self._predeclared = tuple(predeclared)
        self.names = ScopeStack(prelude(self._uids, self._predeclared))
        self.procedures: list[ir.Procedure] = []
        self.proc_stack: list[ProcSym] = []
        self.motion_depth = 0
        self.monitor_depth = 0
        self.dimensions: dict[str, Dim] = dict(DIMENSION_WORDS)
        self.monitor_uids = itertools.count(1)
        self.dimension_spans: dict[str, Span] = {}
        self.bad_dimensions: set[str] = set()
        # Variables whose open dimension was fixed after they were first referenced: the IR is
        # re-typed at the end so that each variable has one type throughout.
        self.refined: dict[int, VarSym] = {}

    # ---- shared services ----------------------------------------------------------------
    @property
    def scopes(self) -> list[AlScope]:
        """The open scopes, the prelude first."""
        return self.names.scopes

    def uid(self) -> int:
        """A fresh id for a variable or procedure."""
        return next(self._uids)

    def owner(self) -> int:
        """The uid of the procedure being checked (0 at program level)."""
        return self.proc_stack[-1].uid if self.proc_stack else 0

    def lookup(self, key: str) -> Symbol | None:
        """The innermost symbol named ``key`` (lower case), or None."""
        return self.names.lookup(key)

    def declare(self, scope: AlScope, ident: n.Ident, sym: Symbol) -> None:
        """Declare ``sym`` in ``scope``; E209 when the block already declares the name."""
        old = self.names.declare(scope, ident, sym)
        if old is not None:
            old_span = getattr(old, "span", None)
            notes = ((old_span, "first declared here"),) if isinstance(old_span, Span) else ()
            self.error("E209", f"'{ident.name}' is declared twice in the same block", ident.span, notes=notes)

    def did_you_mean(self, word: str, candidates: Iterable[str]) -> str | None:
        """The hint "did you mean …?" for names close to ``word``."""
        return did_you_mean(word, candidates)

    # ---- nesting --------------------------------------------------------------------------
    @contextlib.contextmanager
    def scope(self, kind: str) -> Iterator[AlScope]:
        """A new innermost scope for the ``with`` body."""
        opened: AlScope = Scope(kind)
        self.scopes.append(opened)
        try:
            yield opened
        finally:
            self.scopes.pop()

    @contextlib.contextmanager
    def procedure(self, sym: ProcSym) -> Iterator[None]:
        """Check the ``with`` body as the body of procedure ``sym``."""
        self.proc_stack.append(sym)
        try:
            yield
        finally:
            self.proc_stack.pop()

    def motion(self) -> contextlib.AbstractContextManager[None]:
        """Check the ``with`` body inside a MOVE (where ⊗ means the current location)."""
        return self._deeper("motion_depth")

    def monitor_condition(self) -> contextlib.AbstractContextManager[None]:
        """Check the ``with`` body as a monitor's condition (where DURATION is the time armed)."""
        return self._deeper("monitor_depth")

    @contextlib.contextmanager
    def _deeper(self, depth: Literal["motion_depth", "monitor_depth"]) -> Iterator[None]:
        """The ``with`` body one level deeper in the counter ``depth``."""
        setattr(self, depth, getattr(self, depth) + 1)
        try:
            yield
        finally:
            setattr(self, depth, getattr(self, depth) - 1)

    # ---- program ----------------------------------------------------------------------
    def check(self, program: n.Program, files: Sequence[str]) -> CheckResult:
        """Check a whole program."""
        with self.scope("program") as scope:
            body = self.block_body(program.body, scope)
            declares = scope.implicit_declares()
        if self.refined:
            final = self._final_types()
            body = retype(body, final)
            self.procedures = list(retype(tuple(self.procedures), final))
            declares = retype(declares, final)
        result = ir.Program(
            "al",
            declares + body,
            tuple(sorted(self.procedures, key=lambda p: p.uid)),
            tuple(files),
            program.span,
        )
        return CheckResult(None if self.has_errors else result, tuple(self.diagnostics))

    def _final_types(self) -> dict[int, t.Type]:
        return {uid: sym.type for uid, sym in self.refined.items()}

    # ---- interactive sessions ---------------------------------------------------------
    def open_session(self) -> None:
        """Keep one program-level scope open across inputs (the REPL; see :meth:`check_increment`)."""
        self.scopes.append(Scope("session"))

    def check_increment(self, program: n.Program) -> tuple[tuple[ir.Stmt, ...], tuple[ir.Procedure, ...]]:
        """Check one more input of a session: its statements and the procedures it declares.

        Names declared by earlier inputs stay visible; a name declared again replaces the old
        one. The caller discards this checker (keeping a copy made before) if an error was
        reported, so that a failed input leaves no trace.
        """
        scope = self.scopes[-1]
        assert scope.kind == "session", "open_session() first"
        self.names.fresh = set()
        before_implicit, before_procs = len(scope.implicit), len(self.procedures)
        body = self.block_body(program.body, scope)
        declares = scope.implicit_declares(before_implicit)
        procs = tuple(self.procedures[before_procs:])
        if self.refined:
            final = self._final_types()
            body, declares = retype(body, final), retype(declares, final)
            procs = retype(procs, final)
        return declares + body, procs

    # ---- blocks and statements ------------------------------------------------------------
    def block_body(self, body: Sequence[n.Stmt], scope: AlScope) -> tuple[ir.Stmt, ...]:
        """Hoist the declarations of ``body`` into ``scope``, then check its statements."""
        stmts = _flatten(body)
        hoisted = declarations.hoist_all(self, stmts, scope)
        out: list[ir.Stmt] = []
        stopped: str | None = None
        for stmt in stmts:
            if stopped is not None and not isinstance(stmt, DECLARATIONS):
                what = "ends the program" if stopped == "ABORT" else "leaves the procedure"
                self.warn("W401", f"unreachable: the {stopped} before this {what}", stmt.span)
                stopped = None  # one warning per run of dead statements
            out.extend(self.statement(stmt))
            if isinstance(stmt, n.Abort):
                stopped = "ABORT"
            elif isinstance(stmt, n.Return) and self.proc_stack:
                stopped = "RETURN"
        # Declarations are emitted after the statements are checked, so that a plain SCALAR shows
        # the dimension its first assignment gave it.
        declares = tuple(ir.Declare(sym.ref(sym.span), bounds, span) for sym, bounds, span in hoisted)
        return declares + tuple(out)

    def statement(self, stmt: n.Stmt) -> list[ir.Stmt]:
        """Check one statement (its handler is in the table of :mod:`.dispatch`)."""
        return STATEMENTS[type(stmt)](self, stmt)

    def stmts(self, stmt: n.Stmt) -> tuple[ir.Stmt, ...]:
        """Check a statement used as the body of IF/WHILE/ON …: a block gets its own scope."""
        return tuple(self.statement(stmt))

    # ---- expressions ------------------------------------------------------------------
    def expr(self, node: n.Expr, allow_string: bool = False) -> ir.Expr:
        """Check an expression and return its IR (with type)."""
        return exprs.expr(self, node, allow_string)

    def condition(self, node: n.Expr, what: str) -> ir.Expr:
        """Check the condition of ``what`` (IF, WHILE, ON …): a truth value."""
        return exprs.condition(self, node, what)

    def expect_scalar(self, node: n.Expr, dim: Dim, what: str) -> ir.Expr:
        """Check an expression that ``what`` needs as a SCALAR of dimension ``dim``."""
        return exprs.expect_scalar(self, node, dim, what)


def _flatten(body: Sequence[n.Stmt]) -> list[n.Stmt]:
    """The statements of ``body`` with those of REQUIREd files in their place."""
    out: list[n.Stmt] = []
    for stmt in body:
        if isinstance(stmt, n.Included):
            out.extend(_flatten(stmt.body))
        else:
            out.append(stmt)
    return out


def check_program(
    program: n.Program,
    files: Sequence[str] = (),
    strict: bool = False,
    diagnostics: Iterable[Diagnostic] = (),
    predeclared: Iterable[str] = (),
) -> CheckResult:
    """Check a (loaded) program; earlier diagnostics (syntax warnings) are kept in front.

    ``predeclared`` names FRAME variables the workcell provides (its named frames).
    """
    checker = Checker(strict, predeclared)
    checker.diagnostics.extend(diagnostics)
    return checker.check(program, files)
