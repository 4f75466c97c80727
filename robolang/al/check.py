"""The AL checker: names, scopes, types and dimensions; turns the node tree into IR.

It collects every diagnostic it can (an expression that already failed gets the error type,
which fits anywhere, so one mistake does not cascade) and returns the IR only when there is
no error. Scoping follows ALGOL: declarations are visible in their whole block (procedures and
monitor labels too, so they may be used before the line that declares them); a variable may
also be introduced by its first assignment, as the seed's snippets do — it then lives at
program (or procedure) level, and ``strict`` makes that an error.
"""

from __future__ import annotations

import dataclasses
import difflib
import itertools
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import TypeVar

from robolang.al import nodes as n
from robolang.al.keywords import KEYWORDS
from robolang.al.prelude import (
    CONFIG_WORDS,
    CONSTANTS,
    DEVICES,
    DIMENSION_WORDS,
    FUNCTIONS,
    UNIT_NAMES,
    VARIABLES,
    Constant,
    DeviceInfo,
)
from robolang.al.syntax_errors import decimal_comma_error
from robolang.diagnostics import Diagnostic, Severity
from robolang.frontend import Reporter, did_you_mean, with_article
from robolang.ir import nodes as ir, types as t
from robolang.ir.types import dim_text
from robolang.source import NO_SPAN, Span
from robolang.units import (
    ANGLE,
    ANGULAR_STIFFNESS,
    DIMENSIONLESS,
    FORCE,
    LENGTH,
    STIFFNESS,
    TIME,
    TORQUE,
    VELOCITY,
    Dim,
)

_T = TypeVar("_T")

# ---- symbols ------------------------------------------------------------------------


@dataclass
class VarSym:
    """A variable in scope; ``type`` may still gain a dimension (see the module doc)."""

    name: str
    uid: int
    type: t.Type
    span: Span
    owner: int = 0
    implicit: bool = False

    def ref(self, span: Span) -> ir.Var:
        return ir.Var(self.name, self.uid, self.type, self.owner, span)


@dataclass
class ConstSym:
    """A predeclared constant."""

    const: Constant


@dataclass
class DeviceSym:
    """A predeclared device."""

    info: DeviceInfo


@dataclass
class UnitSym:
    """A unit name."""

    name: str
    scale: float
    dim: Dim


@dataclass
class ProcSym:
    """A procedure: parameter types and modes, result type."""

    name: str
    uid: int
    params: list[tuple[str, t.Type, bool]]
    result: t.Type | None
    span: Span


@dataclass
class LabelSym:
    """A monitor label."""

    name: str
    uid: int
    span: Span


Symbol = VarSym | ConstSym | DeviceSym | UnitSym | ProcSym | LabelSym


@dataclass
class Scope:
    """One level of names (keys are lower case)."""

    kind: str  # "prelude" | "program" | "session" | "block" | "procedure"
    names: dict[str, Symbol] = field(default_factory=dict)
    implicit: list[VarSym] = field(default_factory=list)


@dataclass
class _MoveParts:
    """The clauses of one MOVE as they are collected."""

    approach: ir.Deproach | None = None
    departure: ir.Deproach | None = None
    directly: bool = False
    duration: ir.DurationSpec | None = None
    speed_factor: ir.Expr | None = None
    force_frame: ir.Expr | None = None
    force_frame_mode: str | None = None
    stiffness: tuple[ir.Expr, ...] = ()
    config: tuple[str, ...] = ()
    path: str = "joint"


@dataclass(frozen=True, slots=True)
class CheckResult:
    """The checker's output: the IR (None when there are errors) and all diagnostics."""

    program: ir.Program | None
    diagnostics: tuple[Diagnostic, ...]

    @property
    def ok(self) -> bool:
        """True when there is no error."""
        return self.program is not None


def _kind(ty: t.Type) -> str:
    return str(ty)


def _a_kind(ty: t.Type) -> str:
    """A type with its article, for messages: "a distance SCALAR", "an EVENT"."""
    return with_article(_kind(ty))


def _dim_phrase(dim: Dim | None) -> str:
    """A dimension with its article for messages: "a distance", "an angle", "a plain number"."""
    if dim == DIMENSIONLESS:
        return "a plain number"
    return with_article(dim_text(dim))


def _is_scalar(ty: t.Type) -> bool:
    return isinstance(ty, t.ScalarType)


def _err_t(ty: t.Type) -> bool:
    return isinstance(ty, t.ErrorType)


def _mul_dims(a: Dim | None, b: Dim | None) -> Dim | None:
    # An operand of open dimension (a literal 0, or a plain SCALAR not yet assigned a dimension)
    # leaves the product open too: fixing it as dimensionless rejected ALGOL-layout programs
    # whose procedures use a variable before the main body assigns it.
    if a is None or b is None:
        return None
    return a * b


def _div_dims(a: Dim | None, b: Dim | None) -> Dim | None:
    if a is None or b is None:
        return None
    return a / b


def _unify(a: Dim | None, b: Dim | None) -> tuple[bool, Dim | None]:
    if a is None:
        return True, b
    if b is None or a == b:
        return True, a
    return False, a


def _dim_of(ty: t.Type) -> Dim | None:
    if isinstance(ty, t.ScalarType | t.VectorType):
        return ty.dim
    return DIMENSIONLESS


_DECLARATIONS = (n.ProcDecl, n.VarDecl, n.ArrayDecl, n.EventDecl, n.DimensionDecl, n.Empty)
_RELATIONS = {"=": "eq", "<>": "ne", "<": "lt", ">": "gt", "<=": "le", ">=": "ge"}
_UNIT_HINT = "multiply by a unit, e.g. 2*inches, 90*deg, 3*seconds, 10*ounces"


class Checker(Reporter):
    """Checks one program (see the module doc); use :func:`check_program`."""

    def __init__(self, strict: bool = False, predeclared: Iterable[str] = ()) -> None:
        self.strict = strict
        super().__init__()
        self._uids = itertools.count(1)
        self._predeclared = tuple(predeclared)
        self.scopes: list[Scope] = [self._prelude()]
        self.procedures: list[ir.Procedure] = []
        self.proc_stack: list[ProcSym] = []
        self.motion_depth = 0
        self.monitor_depth = 0
        self.dimensions: dict[str, Dim] = dict(DIMENSION_WORDS)
        self.monitor_uids = itertools.count(1)
        self._typo_index: dict[str, set[str]] = {}
        self._long_names: dict[int, set[str]] = {}  # names too long for the index, by length
        self._dimension_spans: dict[str, Span] = {}
        self._bad_dimensions: set[str] = set()
        # Variables whose open dimension was fixed after they were first referenced: the IR is
        # re-typed at the end so that each variable has one type throughout.
        self._refined: dict[int, VarSym] = {}
        self._fresh: set[str] = set()  # names declared by the current REPL input

    # ---- scopes -----------------------------------------------------------------------
    def _prelude(self) -> Scope:
        scope = Scope("prelude")
        for key, (name, scale, dim) in UNIT_NAMES.items():
            scope.names[key] = UnitSym(name if key == name.lower() else key, scale, dim)
        for key, const in CONSTANTS.items():
            scope.names[key] = ConstSym(const)
        for key, info in DEVICES.items():
            scope.names[key] = DeviceSym(info)
        for key, ty in VARIABLES.items():
            scope.names[key] = VarSym(key.upper(), next(self._uids), ty, Span("<prelude>", 0, 0, 0, 0))
        for name in self._predeclared:  # the workcell's named frames: FRAME variables set by the cell
            scope.names[name.lower()] = VarSym(name, next(self._uids), t.FRAME, Span("<cell>", 0, 0, 0, 0))
        return scope

    def lookup(self, key: str) -> Symbol | None:
        for scope in reversed(self.scopes):
            sym = scope.names.get(key)
            if sym is not None:
                return sym
        return None

    def _visible_names(self) -> list[str]:
        names: set[str] = set()
        for scope in self.scopes:
            names.update(scope.names)
        return sorted(names)

    def _did_you_mean(self, word: str, candidates: Iterable[str]) -> str | None:
        return did_you_mean(word, candidates)

    def _implicit_scope(self) -> Scope:
        for scope in reversed(self.scopes):
            if scope.kind in ("program", "session", "procedure"):
                return scope
        return self.scopes[-1]

    def _owner(self) -> int:
        return self.proc_stack[-1].uid if self.proc_stack else 0

    def declare(self, scope: Scope, ident: n.Ident, sym: Symbol) -> None:
        old = scope.names.get(ident.key)
        if scope.kind == "session" and ident.key not in self._fresh:
            old = None  # at the REPL a new declaration replaces the old one (a fresh variable)
        self._fresh.add(ident.key)
        if old is not None and not isinstance(old, UnitSym | ConstSym | DeviceSym):
            old_span = getattr(old, "span", None)
            notes = ((old_span, "first declared here"),) if isinstance(old_span, Span) else ()
            self.error("E209", f"'{ident.name}' is declared twice in the same block", ident.span, notes=notes)
            return
        scope.names[ident.key] = sym
        if isinstance(sym, VarSym):
            self._index_name(ident.key)

    def _index_name(self, key: str) -> None:
        """Remember a variable name for the typo check of later implicit declarations.

        Names up to :data:`_INDEXED_LENGTH` characters go into the deletion index; a longer
        name would cost memory quadratic in its length there (a 40 KB name: 1.6 GB), so it is
        kept by length and compared directly (:func:`_one_edit_apart`).
        """
        if len(key) > _INDEXED_LENGTH:
            self._long_names.setdefault(len(key), set()).add(key)
            return
        for variant in _deletions(key):
            self._typo_index.setdefault(variant, set()).add(key)

    def _typo_of(self, key: str) -> str | None:
        """A known variable one edit away from ``key`` (names that differ only in digits excepted).

        A deletion index keeps this O(len) per name; comparing with every variable (difflib)
        made big programs quadratic.
        """
        if len(key) < 4:
            return None
        found: set[str] = set()
        if len(key) >= _INDEXED_LENGTH:
            for length in (len(key) - 1, len(key), len(key) + 1):
                found |= {o for o in self._long_names.get(length, ()) if _one_edit_apart(o, key)}
        if len(key) <= _INDEXED_LENGTH + 1:
            for variant in _deletions(key):
                found |= self._typo_index.get(variant, set())
        for other in sorted(found - {key}):
            if _strip_digits(other) != _strip_digits(key):
                return other
        return None

    # ---- program ----------------------------------------------------------------------
    def check(self, program: n.Program, files: Sequence[str]) -> CheckResult:
        scope = Scope("program")
        self.scopes.append(scope)
        body = self.block_body(program.body, scope)
        declares = tuple(ir.Declare(v.ref(v.span), (), v.span) for v in scope.implicit)
        self.scopes.pop()
        if self._refined:
            final = {uid: sym.type for uid, sym in self._refined.items()}
            body = _retype(body, final)
            self.procedures = list(_retype(tuple(self.procedures), final))
            declares = _retype(declares, final)
        result = ir.Program(
            "al",
            declares + body,
            tuple(sorted(self.procedures, key=lambda p: p.uid)),
            tuple(files),
            program.span,
        )
        ok = not any(d.severity is Severity.ERROR for d in self.diagnostics)
        return CheckResult(result if ok else None, tuple(self.diagnostics))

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
        self._fresh = set()
        before_implicit, before_procs = len(scope.implicit), len(self.procedures)
        body = self.block_body(program.body, scope)
        declares = tuple(ir.Declare(v.ref(v.span), (), v.span) for v in scope.implicit[before_implicit:])
        procedures = tuple(self.procedures[before_procs:])
        if self._refined:
            final = {uid: sym.type for uid, sym in self._refined.items()}
            body, declares = _retype(body, final), _retype(declares, final)
            procedures = _retype(procedures, final)
        return declares + body, procedures

    # ---- blocks and declarations --------------------------------------------------------
    def _flatten(self, body: Sequence[n.Stmt]) -> list[n.Stmt]:
        out: list[n.Stmt] = []
        for stmt in body:
            if isinstance(stmt, n.Included):
                out.extend(self._flatten(stmt.body))
            else:
                out.append(stmt)
        return out

    def block_body(self, body: Sequence[n.Stmt], scope: Scope) -> tuple[ir.Stmt, ...]:
        """Hoist the declarations of ``body`` into ``scope``, then check its statements."""
        stmts = self._flatten(body)
        hoisted: list[tuple[VarSym, tuple[tuple[ir.Expr, ir.Expr], ...], Span]] = []
        # Dimensions first: a declaration may use a dimension declared further down.
        for stmt in stmts:
            if isinstance(stmt, n.DimensionDecl):
                self._declare_dimension(stmt)
        for stmt in stmts:
            hoisted.extend(self._hoist(stmt, scope))
        out: list[ir.Stmt] = []
        stopped: str | None = None
        for stmt in stmts:
            if stopped is not None and not isinstance(stmt, _DECLARATIONS):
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

    def _type_of_spec(self, spec: n.TypeSpec, what: str, open_dim: bool = True) -> t.Type:
        """The type a declaration names.

        A bare SCALAR/VECTOR has an open dimension (``open_dim``) in a variable declaration and
        is dimensionless for parameters and results.
        """
        dim: Dim | None = None if open_dim else DIMENSIONLESS
        if spec.dim_word is not None:
            dim = self.dimensions.get(spec.dim_word.key)
            if dim is None and spec.dim_word.key in self._bad_dimensions:
                return t.ERROR
            if dim is None:
                hint = self._did_you_mean(spec.dim_word.name, self.dimensions)
                self.error(
                    "E205",
                    f"unknown dimension '{spec.dim_word.name}'",
                    spec.dim_word.span,
                    hint or "dimensions: " + ", ".join(sorted(self.dimensions)),
                )
                return t.ERROR
        word = spec.type_word
        if word in ("ROT", "FRAME", "TRANS", "EVENT") and spec.dim_word is not None:
            self.error("E206", f"a {word} has no dimension; drop '{spec.dim_word.name}'", spec.dim_word.span)
            return t.ERROR
        if word == "SCALAR":
            return t.ScalarType(dim)
        if word == "VECTOR":
            return t.VectorType(dim)
        if word == "ROT":
            return t.ROT
        if word == "FRAME":
            return t.FRAME
        if word == "TRANS":
            return t.TRANS
        if word == "EVENT":
            return t.EVENT
        if spec.dim_word is not None:
            return t.ScalarType(dim)
        self.error("E207", f"{what} needs a type (SCALAR, VECTOR, ROT, FRAME or TRANS)", spec.span)
        return t.ERROR

    def _hoist(
        self, stmt: n.Stmt, scope: Scope
    ) -> list[tuple[VarSym, tuple[tuple[ir.Expr, ir.Expr], ...], Span]]:
        out: list[tuple[VarSym, tuple[tuple[ir.Expr, ir.Expr], ...], Span]] = []
        if isinstance(stmt, n.VarDecl):
            ty = self._type_of_spec(stmt.type, "a declaration")
            for ident in stmt.names:
                sym = VarSym(ident.name, next(self._uids), ty, ident.span, self._owner())
                self.declare(scope, ident, sym)
                out.append((sym, (), stmt.span))
        elif isinstance(stmt, n.EventDecl):
            for ident in stmt.names:
                sym = VarSym(ident.name, next(self._uids), t.EVENT, ident.span, self._owner())
                self.declare(scope, ident, sym)
                out.append((sym, (), stmt.span))
        elif isinstance(stmt, n.ArrayDecl):
            elem = self._type_of_spec(stmt.type, "an array declaration")
            for item in stmt.items:
                bounds = tuple((self.index_value(lo), self.index_value(hi)) for lo, hi in item.bounds)
                sym = VarSym(
                    item.name.name,
                    next(self._uids),
                    t.ArrayType(elem, len(item.bounds)),
                    item.name.span,
                    self._owner(),
                )
                self.declare(scope, item.name, sym)
                out.append((sym, bounds, item.span))
        elif isinstance(stmt, n.ProcDecl):
            result = self._type_of_spec(stmt.result, "a typed procedure", False) if stmt.result else None
            params = []
            for p in stmt.params:
                ty = self._type_of_spec(p.type, f"parameter '{p.name.name}'", open_dim=False)
                params.append((p.name.name, ty, p.mode == "REFERENCE"))
            self.declare(
                scope, stmt.name, ProcSym(stmt.name.name, next(self._uids), params, result, stmt.name.span)
            )
        for labelled in _labelled_monitors(stmt):
            label = labelled.label
            self.declare(scope, label, LabelSym(label.name, next(self.monitor_uids), label.span))
        return out

    def _declare_dimension(self, stmt: n.DimensionDecl) -> None:
        dim = self._dimension_expr(stmt.value)
        if dim is None:
            self._bad_dimensions.add(stmt.name.key)  # already reported: no "unknown dimension" later
            return
        key = stmt.name.key
        if key in DIMENSION_WORDS:
            self.error("E209", f"'{stmt.name.name}' is a predefined dimension", stmt.name.span)
        elif key in self._dimension_spans:
            self.error(
                "E209",
                f"the dimension '{stmt.name.name}' is declared twice",
                stmt.name.span,
                notes=((self._dimension_spans[key], "first declared here"),),
            )
        else:
            self.dimensions[key] = dim
            self._dimension_spans[key] = stmt.name.span

    def _dimension_expr(self, expr: n.Expr) -> Dim | None:
        if isinstance(expr, n.Name):
            dim = self.dimensions.get(expr.name.lower())
            if dim is None:
                self.error(
                    "E205",
                    f"unknown dimension '{expr.name}'",
                    expr.span,
                    self._did_you_mean(expr.name, self.dimensions),
                )
            return dim
        if isinstance(expr, n.Number) and expr.value == 1:
            return DIMENSIONLESS
        if isinstance(expr, n.Binary) and expr.op in ("*", "/"):
            a, b = self._dimension_expr(expr.left), self._dimension_expr(expr.right)
            if a is None or b is None:
                return None
            return a * b if expr.op == "*" else a / b
        if isinstance(expr, n.Binary) and expr.op == "^":
            a = self._dimension_expr(expr.left)
            k = _constant_number(expr.right)
            if a is None:
                return None
            if k is None or not (2 * k).is_integer():
                self.error(
                    "E208",
                    "a dimension can only be raised to a whole or half constant power",
                    expr.right.span if hasattr(expr.right, "span") else expr.span,
                )
                return None
            from fractions import Fraction

            return a ** Fraction(k).limit_denominator(2)
        self.error(
            "E208",
            "a DIMENSION is built from dimension names with *, / and ^ (whole or half powers)",
            getattr(expr, "span", NO_SPAN),
        )
        return None

    def index_value(self, expr: n.Expr) -> ir.Expr:
        value = self.expr(expr)
        if not _err_t(value.type) and not (
            _is_scalar(value.type) and _dim_of(value.type) in (None, DIMENSIONLESS)
        ):
            return self.error(
                "E307",
                f"an index or bound must be a plain number, not {_a_kind(value.type)}",
                expr.span,
            )
        constant = _constant_number(expr)
        if constant is not None and not constant.is_integer():
            return self.error(
                "E307", f"an index or bound must be a whole number, not {constant:g}", expr.span
            )
        return value

    # ---- statements -------------------------------------------------------------------
    def statement(self, stmt: n.Stmt) -> list[ir.Stmt]:
        method = getattr(self, "stmt_" + type(stmt).__name__.lower())
        result: list[ir.Stmt] = method(stmt)
        return result

    def stmts(self, stmt: n.Stmt) -> tuple[ir.Stmt, ...]:
        """Check a statement used as the body of IF/WHILE/ON …: a block gets its own scope."""
        return tuple(self.statement(stmt))

    def stmt_empty(self, stmt: n.Empty) -> list[ir.Stmt]:
        return []

    def stmt_vardecl(self, stmt: n.VarDecl) -> list[ir.Stmt]:
        return []

    stmt_arraydecl = stmt_eventdecl = stmt_dimensiondecl = stmt_vardecl  # hoisted

    def stmt_require(self, stmt: n.Require) -> list[ir.Stmt]:
        return []  # the loader already reported it

    def stmt_included(self, stmt: n.Included) -> list[ir.Stmt]:
        return []  # flattened by block_body

    def stmt_block(self, stmt: n.Block) -> list[ir.Stmt]:
        scope = Scope("block")
        self.scopes.append(scope)
        body = self.block_body(stmt.body, scope)
        self.scopes.pop()
        return [ir.Block(body, stmt.name, stmt.span)]

    def stmt_procdecl(self, stmt: n.ProcDecl) -> list[ir.Stmt]:
        sym = self.lookup(stmt.name.key)
        if not isinstance(sym, ProcSym) or sym.span != stmt.name.span:
            return []
        scope = Scope("procedure")
        self.scopes.append(scope)
        self.proc_stack.append(sym)
        params = []
        for (name, ty, by_ref), p in zip(sym.params, stmt.params, strict=True):
            var = VarSym(name, next(self._uids), ty, p.name.span, sym.uid)
            self.declare(scope, p.name, var)
            params.append(ir.Param(var.ref(p.name.span), by_ref))
        body = self.stmts(stmt.body)
        declares = tuple(ir.Declare(v.ref(v.span), (), v.span) for v in scope.implicit)
        self.proc_stack.pop()
        self.scopes.pop()
        self.procedures.append(
            ir.Procedure(sym.uid, sym.name, tuple(params), sym.result, declares + body, stmt.span)
        )
        return []

    def stmt_assign(self, stmt: n.Assign) -> list[ir.Stmt]:
        value = self.expr(stmt.value)
        target = self.assign_target(stmt.target, value.type, stmt.span)
        if target is None:
            return []
        return [ir.Assign(target, value, stmt.span)]

    def assign_target(
        self, target: n.Name | n.Index, value_type: t.Type, span: Span
    ) -> ir.Var | ir.Element | None:
        key = target.name.lower()
        sym = self.lookup(key)
        if isinstance(target, n.Index):
            if not isinstance(sym, VarSym) or not isinstance(sym.type, t.ArrayType):
                self._unknown(target.name, target.span, "array")
                return None
            element = self._element(sym, target)
            if element is not None:
                self._check_assignable(sym.type.element, value_type, target.span, sym, update=True)
            return element
        if sym is None or (_soft(key, sym) and not self.strict):
            if isinstance(sym, ConstSym):
                self.warn(
                    "W203",
                    f"the new variable '{target.name}' hides the predeclared axis {sym.const.name}",
                    target.span,
                    hint=f"from here on '{target.name}' is this variable; the axis is {sym.const.name}",
                )
            elif isinstance(sym, UnitSym) and len(key) > 3:  # n, s, m, g, min … are common names
                self.warn(
                    "W203",
                    f"the new variable '{target.name}' hides the unit {target.name}",
                    target.span,
                    hint="pick another name if you meant the unit",
                )
            return self._implicit(target, value_type)
        if isinstance(sym, VarSym):
            if isinstance(sym.type, t.ArrayType | t.EventType):
                self.error(
                    "E305", f"cannot assign to the {_kind(sym.type)} '{target.name}' as a whole", target.span
                )
                return None
            self._check_assignable(sym.type, value_type, target.span, sym, update=True)
            return sym.ref(target.span)
        if isinstance(sym, DeviceSym):
            hint = (
                "move it: MOVE " + sym.info.name + " TO destination"
                if sym.info.kind == "arm"
                else "open or close it: OPEN " + sym.info.name + " TO width"
            )
            self.error("E204", f"'{target.name}' is a device and cannot be assigned", target.span, hint)
            return None
        if isinstance(sym, ConstSym):
            what_const = f"the predeclared {_kind(sym.const.type)} {sym.const.name}"
            self.error("E203", f"cannot assign to '{target.name}': it is {what_const}", target.span)
            return None
        what = {
            ConstSym: "a predeclared constant",
            UnitSym: "a unit",
            ProcSym: "a procedure",
            LabelSym: "a monitor label",
        }[type(sym)]
        self.error("E203", f"cannot assign to '{target.name}': it is {what}", target.span)
        return None

    def _implicit(self, target: n.Name, value_type: t.Type) -> ir.Var | None:
        if self.strict:
            self._declare_silently(target, value_type)
            self.error(
                "E201",
                f"'{target.name}' is not declared (--strict forbids declaring by assignment)",
                target.span,
                hint=f"declare it first, e.g. {self._decl_hint(value_type)} {target.name}",
            )
            return None
        if isinstance(value_type, t.StringType | t.ArrayType | t.EventType):
            self.error("E305", f"{_a_kind(value_type)} cannot be assigned to a variable", target.span)
            return None
        close = self._typo_of(target.name.lower())
        if close:
            self.warn("W202", f"'{target.name}' is a new variable; did you mean '{close}'?", target.span)
        scope = self._implicit_scope()
        sym = VarSym(target.name, next(self._uids), value_type, target.span, self._owner(), implicit=True)
        scope.names[target.name.lower()] = sym
        scope.implicit.append(sym)
        self._index_name(target.name.lower())
        return sym.ref(target.span)

    def _declare_silently(self, target: n.Name, value_type: t.Type) -> None:
        """After E201, declare the name anyway so that its uses do not report it again."""
        scope = self._implicit_scope()
        sym = VarSym(target.name, next(self._uids), value_type, target.span, self._owner(), implicit=True)
        scope.names[target.name.lower()] = sym

    def _decl_hint(self, ty: t.Type) -> str:
        """How to declare a variable of type ``ty`` (``DISTANCE SCALAR``, ``FRAME``, …)."""
        if isinstance(ty, t.ScalarType | t.VectorType):
            kind = "SCALAR" if isinstance(ty, t.ScalarType) else "VECTOR"
            if ty.dim not in (None, DIMENSIONLESS):
                word = next((w for w, d in self.dimensions.items() if d == ty.dim), None)
                if word is not None:
                    return f"{word.upper()} {kind}"
            return kind
        return "SCALAR" if _err_t(ty) else str(ty)

    def _check_assignable(self, target: t.Type, value: t.Type, span: Span, sym: VarSym, update: bool) -> None:
        if _err_t(target) or _err_t(value):
            return
        if (isinstance(target, t.ScalarType) and isinstance(value, t.ScalarType)) or (
            isinstance(target, t.VectorType) and isinstance(value, t.VectorType)
        ):
            ok, dim = _unify(target.dim, value.dim)
            if not ok:
                self.error(
                    "E301",
                    f"'{sym.name}' is {_a_kind(target)}; the value is {_a_kind(value)}",
                    span,
                    notes=_declared_here(sym),
                )
            elif update and target.dim is None and dim is not None:
                refined: t.Type = type(target)(dim)
                if isinstance(sym.type, t.ArrayType):
                    refined = t.ArrayType(refined, sym.type.rank)
                sym.type = refined
                self._refined[sym.uid] = sym
            return
        if t.is_pose(target) and t.is_pose(value):
            return  # FRAME and TRANS are both homogeneous transforms; the variable keeps its kind
        if type(target) is type(value):
            return
        self.error(
            "E305",
            f"cannot assign {_a_kind(value)} to '{sym.name}', {_a_kind(target)}",
            span,
            notes=_declared_here(sym),
        )

    def _element(self, sym: VarSym, target: n.Index) -> ir.Element | None:
        assert isinstance(sym.type, t.ArrayType)
        if len(target.args) != sym.type.rank:
            self.error(
                "E308", f"'{target.name}' has {sym.type.rank} index(es), got {len(target.args)}", target.span
            )
            return None
        indices = tuple(self.index_value(a) for a in target.args)
        return ir.Element(sym.ref(target.span), indices, sym.type.element, target.span)

    def stmt_if(self, stmt: n.If) -> list[ir.Stmt]:
        cond = self.condition(stmt.condition, "IF")
        then = self.stmts(stmt.then)
        else_ = self.stmts(stmt.else_) if stmt.else_ is not None else ()
        return [ir.If(cond, then, else_, stmt.span)]

    def stmt_while(self, stmt: n.While) -> list[ir.Stmt]:
        cond = self.condition(stmt.condition, "WHILE")
        return [ir.While(cond, self.stmts(stmt.body), stmt.span)]

    def stmt_dountil(self, stmt: n.DoUntil) -> list[ir.Stmt]:
        body: list[ir.Stmt] = []
        for s in stmt.body:
            body.extend(self.statement(s))
        cond = self.condition(stmt.condition, "UNTIL")
        return [ir.DoUntil(tuple(body), cond, stmt.span)]

    def stmt_for(self, stmt: n.For) -> list[ir.Stmt]:
        start = self.expr(stmt.start)
        step = self.expr(stmt.step)
        until = self.expr(stmt.until)
        dim: Dim | None = None
        fixed_by = "start"
        for part, what in ((start, "start"), (step, "STEP"), (until, "UNTIL")):
            if _err_t(part.type):
                continue
            if not _is_scalar(part.type):
                self.error(
                    "E309",
                    f"the {what} of a FOR must be a scalar, not {_a_kind(part.type)}",
                    part.span,
                )
                continue
            before = dim
            ok, dim = _unify(dim, _dim_of(part.type))
            if not ok:
                self.error(
                    "E301",
                    f"the {what} of this FOR is {_a_kind(part.type)}, but its {fixed_by} is "
                    f"{_dim_phrase(dim)}",
                    part.span,
                )
            elif before is None and dim is not None:
                fixed_by = what
        declared = self.lookup(stmt.var.key)
        if isinstance(declared, VarSym) and not isinstance(declared.type, t.ScalarType | t.ErrorType):
            self.error(
                "E309",
                f"the FOR variable '{stmt.var.name}' must be a SCALAR, not {_a_kind(declared.type)}",
                stmt.var.span,
                notes=_declared_here(declared),
            )
            return []
        var = self.assign_target(n.Name(stmt.var.name, stmt.var.span), t.ScalarType(dim), stmt.var.span)
        if not isinstance(var, ir.Var):
            return []
        body = self.stmts(stmt.body)
        return [ir.For(var, start, step, until, body, stmt.span)]

    def stmt_case(self, stmt: n.Case) -> list[ir.Stmt]:
        selector = self.expr(stmt.selector)
        if not _err_t(selector.type) and not (
            _is_scalar(selector.type) and _dim_of(selector.type) in (None, DIMENSIONLESS)
        ):
            self.error(
                "E309",
                f"a CASE selector must be a plain number, not {_a_kind(selector.type)}",
                stmt.selector.span,
            )
        arms: list[ir.CaseArm] = []
        seen: dict[int, Span] = {}
        next_label = 0
        for item in stmt.items:
            labels: list[int] = []
            if item.labels is None:
                labels = [next_label]
            else:
                for lab in item.labels:
                    value = _constant_int(lab)
                    if value is None:
                        self.error("E310", "a CASE label must be an integer constant", lab.span)
                        continue
                    labels.append(value)
            for value in labels:
                if value in seen:
                    self.error(
                        "E310",
                        f"CASE label {value} appears twice",
                        item.span,
                        notes=((seen[value], "first here"),),
                    )
                seen[value] = item.span
            if labels:
                next_label = max(labels) + 1
            arms.append(ir.CaseArm(tuple(labels), self.stmts(item.body), item.span))
        return [ir.Case(selector, tuple(arms), stmt.span)]

    def stmt_cobegin(self, stmt: n.Cobegin) -> list[ir.Stmt]:
        for b in stmt.branches:
            if isinstance(b, _DECLARATIONS) and not isinstance(b, n.Empty):
                self.error(
                    "E419",
                    "a declaration cannot be a COBEGIN branch",
                    b.span,
                    hint="declare before COBEGIN, or make the branch a BEGIN … END block",
                )
        branches = [b for b in stmt.branches if not isinstance(b, _DECLARATIONS)]
        return [ir.Cobegin(tuple(self.stmts(b) for b in branches), stmt.span)]

    def stmt_labelled(self, stmt: n.Labelled) -> list[ir.Stmt]:
        if not isinstance(stmt.stmt, n.Monitor):
            self.error(
                "E411",
                f"only a monitor (ON … DO …) can carry a label; '{stmt.label.name}:' labels something else",
                stmt.label.span,
                hint="AL has no GOTO; remove the label",
            )
            return self.statement(stmt.stmt)
        sym = self.lookup(stmt.label.key)
        uid = sym.uid if isinstance(sym, LabelSym) else next(self.monitor_uids)
        monitor = self.monitor(
            stmt.stmt.condition, stmt.stmt.action, stmt.label.name, stmt.stmt.deferred, stmt.span, uid
        )
        return [ir.ArmMonitor(monitor, stmt.span)]

    def stmt_monitor(self, stmt: n.Monitor) -> list[ir.Stmt]:
        monitor = self.monitor(stmt.condition, stmt.action, None, stmt.deferred, stmt.span)
        if stmt.deferred:
            self.warn(
                "W403",
                "a DEFERred monitor without a label can never be enabled",
                stmt.span,
                hint="label it: name: DEFER ON … DO …, then ENABLE name",
            )
        return [ir.ArmMonitor(monitor, stmt.span)]

    def monitor(
        self,
        cond_node: n.Expr,
        action_node: n.Stmt,
        label: str | None,
        deferred: bool,
        span: Span,
        uid: int | None = None,
    ) -> ir.Monitor:
        self.monitor_depth += 1
        try:
            cond = self.condition(cond_node, "ON")
        finally:
            self.monitor_depth -= 1
        action = self.stmts(action_node)
        if isinstance(action_node, n.Empty):
            self.error("E412", "an ON monitor needs an action after DO", span)
        return ir.Monitor(
            uid if uid is not None else next(self.monitor_uids), label, cond, action, deferred, span
        )

    def _label(self, ident: n.Ident, what: str) -> int | None:
        sym = self.lookup(ident.key)
        if isinstance(sym, LabelSym):
            return sym.uid
        labels = [s.name for sc in self.scopes for s in sc.names.values() if isinstance(s, LabelSym)]
        self.error(
            "E210",
            f"{what} names '{ident.name}', which is not a monitor label in scope",
            ident.span,
            self._did_you_mean(ident.name, labels) or "label a monitor: name: ON … DO …",
        )
        return None

    def stmt_enable(self, stmt: n.Enable) -> list[ir.Stmt]:
        uid = self._label(stmt.label, "ENABLE")
        return [] if uid is None else [ir.Enable(uid, stmt.label.name, stmt.span)]

    def stmt_disable(self, stmt: n.Disable) -> list[ir.Stmt]:
        uid = self._label(stmt.label, "DISABLE")
        return [] if uid is None else [ir.Disable(uid, stmt.label.name, stmt.span)]

    def _event(self, expr: n.Expr, what: str) -> ir.Expr:
        value = self.expr(expr)
        if not _err_t(value.type) and not isinstance(value.type, t.EventType):
            return self.error(
                "E311",
                f"{what} needs an EVENT, not {_a_kind(value.type)}",
                expr.span,
                "declare one: EVENT name",
            )
        return value

    def stmt_signal(self, stmt: n.Signal) -> list[ir.Stmt]:
        return [ir.Signal(self._event(stmt.event, "SIGNAL"), stmt.span)]

    def stmt_wait(self, stmt: n.Wait) -> list[ir.Stmt]:
        return [ir.Wait(self._event(stmt.event, "WAIT"), stmt.span)]

    def stmt_pause(self, stmt: n.Pause) -> list[ir.Stmt]:
        return [ir.Pause(self.expect_scalar(stmt.duration, TIME, "PAUSE"), stmt.span)]

    def _items(self, args: Sequence[n.Expr], what: str) -> tuple[ir.Expr, ...]:
        out = []
        for a in args:
            value = self.expr(a, allow_string=True)
            if isinstance(value.type, t.ArrayType | t.EventType):
                self.error("E312", f"{what} cannot show a whole {_kind(value.type)}", a.span)
            out.append(value)
        return tuple(out)

    def stmt_abort(self, stmt: n.Abort) -> list[ir.Stmt]:
        return [ir.Abort(self._items(stmt.args, "ABORT"), stmt.span)]

    def stmt_print(self, stmt: n.Print) -> list[ir.Stmt]:
        return [ir.Print(self._items(stmt.args, "PRINT"), stmt.span)]

    def stmt_prompt(self, stmt: n.Prompt) -> list[ir.Stmt]:
        return [ir.Prompt(self._items(stmt.args, "PROMPT"), stmt.span)]

    def stmt_return(self, stmt: n.Return) -> list[ir.Stmt]:
        if not self.proc_stack:
            self.error("E413", "RETURN outside a procedure", stmt.span, hint="use ABORT to end the program")
            return []
        proc = self.proc_stack[-1]
        if stmt.value is None:
            if proc.result is not None:
                self.error(
                    "E413",
                    f"'{proc.name}' returns {_a_kind(proc.result)}: write RETURN(value)",
                    stmt.span,
                )
            return [ir.Return(None, stmt.span)]
        value = self.expr(stmt.value)
        if proc.result is None:
            self.error(
                "E413",
                f"'{proc.name}' has no result type, so RETURN takes no value",
                stmt.value.span,
                hint=f"declare it as e.g. SCALAR PROCEDURE {proc.name}",
            )
        elif not _err_t(value.type) and not self._fits(proc.result, value.type):
            self.error(
                "E305",
                f"'{proc.name}' returns {_a_kind(proc.result)}, not {_a_kind(value.type)}",
                stmt.value.span,
            )
        return [ir.Return(value, stmt.span)]

    def _fits(self, want: t.Type, got: t.Type) -> bool:
        if _err_t(want) or _err_t(got):
            return True
        if (isinstance(want, t.ScalarType) and isinstance(got, t.ScalarType)) or (
            isinstance(want, t.VectorType) and isinstance(got, t.VectorType)
        ):
            return _unify(want.dim, got.dim)[0]
        if t.is_pose(want) and t.is_pose(got):
            return True
        return type(want) is type(got) and want == got

    def stmt_callstmt(self, stmt: n.CallStmt) -> list[ir.Stmt]:
        call = stmt.call
        sym = self.lookup(call.name.lower())
        if isinstance(sym, ProcSym):
            args = self._proc_args(sym, call)
            if sym.result is not None:
                self.warn("W404", f"the value returned by '{sym.name}' is not used", call.span)
            return [ir.CallProc(sym.uid, sym.name, args, stmt.span)]
        if stmt.bare:
            if (
                sym is None
                and self._did_you_mean(
                    call.name,
                    [k for sc in self.scopes for k, v in sc.names.items() if isinstance(v, ProcSym)],
                )
                is None
            ):
                close = difflib.get_close_matches(call.name.upper(), sorted(KEYWORDS), n=1, cutoff=0.75)
                self.error(
                    "E134",
                    f"'{call.name}' alone is not a statement",
                    call.name_span,
                    hint=f"did you mean {close[0]}?"
                    if close
                    else "assign it (x ← value) or call a procedure",
                )
                return []
            if sym is not None:
                self.error(
                    "E134",
                    f"'{call.name}' is not a procedure; a name alone is not a statement",
                    call.name_span,
                    hint="assign it (x ← value) or call a procedure",
                )
                return []
        if call.name.upper() in FUNCTIONS:
            self.error(
                "E414",
                f"{call.name.upper()}(…) computes a value; a statement cannot throw it away",
                call.span,
                hint="assign it: x ← " + call.name.upper() + "(…)",
            )
            return []
        self._unknown(call.name, call.name_span, "procedure")
        return []

    def _proc_args(self, sym: ProcSym, call: n.Call) -> tuple[ir.Expr, ...]:
        if len(call.args) != len(sym.params):
            self.error(
                "E313",
                f"'{sym.name}' takes {len(sym.params)} argument(s), got {len(call.args)}",
                call.span,
                notes=((sym.span, "declared here"),),
            )
        out = []
        for (pname, ptype, by_ref), arg in zip(sym.params, call.args, strict=False):
            value = self.expr(arg)
            if by_ref and not isinstance(value, ir.Var | ir.Element):
                self.error("E314", f"parameter '{pname}' is REFERENCE: pass a variable", arg.span)
            elif (
                by_ref
                and isinstance(arg, n.Name | n.Index)
                and isinstance(var := self.lookup(arg.name.lower()), VarSym)
            ):
                # The procedure may assign the parameter: the variable must be able to hold it.
                target = var.type.element if isinstance(var.type, t.ArrayType) else var.type
                self._check_assignable(target, ptype, arg.span, var, update=True)
            elif not self._fits(ptype, value.type):
                self.error(
                    "E305",
                    f"argument '{pname}' of '{sym.name}' must be {_a_kind(ptype)}, not {_a_kind(value.type)}",
                    arg.span,
                )
            out.append(value)
        return tuple(out)

    # ---- devices, affixment -------------------------------------------------------------
    def _device(
        self, expr: n.Expr, kinds: tuple[str, ...], what: str, hint: str, as_arm: bool = False
    ) -> ir.Device | None:
        """The device named by ``expr``; ``as_arm`` maps a hand to its arm (CENTER bhand = CENTER barm)."""
        if isinstance(expr, n.Name):
            sym = self.lookup(expr.name.lower())
            if isinstance(sym, DeviceSym) and sym.info.kind in kinds:
                if as_arm:
                    return ir.Device(sym.info.arm, "arm", t.FRAME, expr.span)
                return ir.Device(sym.info.name, sym.info.kind, sym.info.type, expr.span)
        devices = " or ".join("an arm" if k == "arm" else "a hand" for k in kinds)
        self.error("E415", f"{what} needs {devices}, such as {hint}", expr.span)
        return None

    def stmt_hand(self, stmt: n.Hand) -> list[ir.Stmt]:
        hand = self._device(stmt.hand, ("hand",), f"{stmt.op}", "bhand")
        width = self.expect_scalar(stmt.width, LENGTH, f"{stmt.op} … TO") if stmt.width is not None else None
        if hand is None:
            return []
        return [ir.Hand(stmt.op.lower(), hand, width, span=stmt.span)]

    def stmt_center(self, stmt: n.Center) -> list[ir.Stmt]:
        arm = self._device(stmt.device, ("arm", "hand"), "CENTER", "barm", as_arm=True)
        return [] if arm is None else [ir.Center(arm, stmt.span)]

    def stmt_stop(self, stmt: n.Stop) -> list[ir.Stmt]:
        if stmt.device is None:
            return [ir.Stop(None, stmt.span)]
        arm = self._device(stmt.device, ("arm", "hand"), "STOP", "barm", as_arm=True)
        return [] if arm is None else [ir.Stop(arm, stmt.span)]

    def _frame_var(self, expr: n.Expr, what: str, allow_arm: bool) -> ir.Var | ir.Element | ir.Device | None:
        """A FRAME variable (or element of a FRAME array), or an arm when ``allow_arm``.

        Only FRAMEs are located things that can be moved and affixed; a TRANS is a relation.
        """
        if isinstance(expr, n.Index):
            sym = self.lookup(expr.name.lower())
            if (
                isinstance(sym, VarSym)
                and isinstance(sym.type, t.ArrayType)
                and isinstance(sym.type.element, t.FrameType)
            ):
                return self._element(sym, expr)
        if isinstance(expr, n.Name):
            sym = self.lookup(expr.name.lower())
            if isinstance(sym, VarSym) and isinstance(sym.type, t.FrameType):
                return sym.ref(expr.span)
            if isinstance(sym, VarSym) and isinstance(sym.type, t.TransType):
                self.error(
                    "E416",
                    f"{what}: '{expr.name}' is a TRANS, a relation; only a FRAME can be moved or affixed",
                    expr.span,
                    hint=f"declare it FRAME {expr.name}",
                )
                return None
            if isinstance(sym, DeviceSym) and sym.info.kind == "arm":
                if allow_arm:
                    return ir.Device(sym.info.name, "arm", t.FRAME, expr.span)
                self.error(
                    "E416",
                    f"{what}: an arm cannot be affixed to something; affix objects to the arm",
                    expr.span,
                    hint=f"AFFIX object TO {sym.info.name}",
                )
                return None
            if sym is None:
                self._unknown(expr.name, expr.span, "frame")
                return None
        self.error("E416", f"{what} needs a FRAME variable{' or an arm' if allow_arm else ''}", expr.span)
        return None

    def stmt_affix(self, stmt: n.Affix) -> list[ir.Stmt]:
        child = self._frame_var(stmt.child, "AFFIX", allow_arm=False)
        parent = self._frame_var(stmt.parent, "AFFIX … TO", allow_arm=True)
        if isinstance(child, ir.Var) and isinstance(parent, ir.Var) and child.uid == parent.uid:
            self.error("E418", f"'{child.name}' cannot be affixed to itself", stmt.span)
            return []
        at = None
        if stmt.at is not None:
            at = self.expr(stmt.at)
            if not _err_t(at.type) and not t.is_pose(at.type):
                self.error("E304", f"AT needs a TRANS (or FRAME), not {_a_kind(at.type)}", stmt.at.span)
        if stmt.mode is None:
            self.warn(
                "W301",
                "AFFIX without RIGIDLY or NONRIGIDLY: NONRIGIDLY is assumed",
                stmt.span,
                hint="say which you mean; the historical default is uncertain",
            )
        if not isinstance(child, ir.Var | ir.Element) or parent is None:
            return []
        return [ir.Affix(child, parent, at, stmt.mode == "RIGIDLY", stmt.span)]

    def stmt_unfix(self, stmt: n.Unfix) -> list[ir.Stmt]:
        child = self._frame_var(stmt.child, "UNFIX", allow_arm=False)
        parent = self._frame_var(stmt.parent, "UNFIX … FROM", allow_arm=True)
        if not isinstance(child, ir.Var | ir.Element) or parent is None:
            return []
        return [ir.Unfix(child, parent, stmt.span)]

    # ---- MOVE ---------------------------------------------------------------------------
    def stmt_move(self, stmt: n.Move) -> list[ir.Stmt]:
        named = self.lookup(stmt.subject.name.lower()) if isinstance(stmt.subject, n.Name) else None
        is_hand = isinstance(named, DeviceSym) and named.info.kind == "hand"
        subject = None if is_hand else self._frame_var(stmt.subject, "MOVE", allow_arm=True)
        if is_hand and isinstance(stmt.subject, n.Name):
            self.error(
                "E401",
                f"a hand is not moved with MOVE: write OPEN {stmt.subject.name} TO width or "
                f"CLOSE {stmt.subject.name}",
                stmt.subject.span,
            )
        self.motion_depth += 1
        try:
            move = self._move(stmt, subject)
        finally:
            self.motion_depth -= 1
        return [] if move is None else [ir.MoveStmt(move, stmt.span)]

    def _move(self, stmt: n.Move, subject: ir.Var | ir.Element | ir.Device | None) -> ir.Move | None:
        target = self.expr(stmt.target)
        if not _err_t(target.type) and not t.is_pose(target.type):
            self.error(
                "E402",
                f"a MOVE destination must be a FRAME or TRANS, not {_a_kind(target.type)}",
                stmt.target.span,
                hint="a location relative to here is ⊗ + vector, e.g. ⊗ - 1*Z*inches",
            )
        parts = _MoveParts()
        seen: dict[str, Span] = {}
        via: list[ir.ViaPoint] = []
        forces: list[ir.ForceSpec] = []
        monitors: list[ir.Monitor] = []
        for clause in stmt.clauses:
            if isinstance(clause, n.Via):
                via.extend(self._via_point(p) for p in clause.points)
            elif isinstance(clause, n.Directly):
                self._once("DIRECTLY", clause.span, seen)
                parts.directly = True
            elif isinstance(clause, n.OnClause):
                monitors.append(self.monitor(clause.condition, clause.action, None, False, clause.span))
            else:
                self._with(clause, parts, seen, forces)
        if parts.directly and ("APPROACH" in seen or "DEPARTURE" in seen):
            self.error(
                "E408",
                "DIRECTLY means no approach or departure, but one is given",
                seen.get("APPROACH") or seen["DEPARTURE"],
            )
        if subject is None:
            return None
        return ir.Move(
            subject,
            ir.FrameTarget(target, stmt.target.span),
            tuple(via),
            parts.approach,
            parts.departure,
            parts.directly,
            parts.duration,
            parts.speed_factor,
            parts.force_frame,
            parts.force_frame_mode,
            tuple(forces),
            parts.stiffness,
            parts.config,
            parts.path,
            tuple(monitors),
            span=stmt.span,
        )

    def _once(self, name: str, span: Span, seen: dict[str, Span]) -> bool:
        if name in seen:
            self.error(
                "E406", f"{name} is given twice in one MOVE", span, notes=((seen[name], "first here"),)
            )
            return False
        seen[name] = span
        return True

    def _via_point(self, point: n.ViaPoint) -> ir.ViaPoint:
        pose = self.expr(point.point)
        if not _err_t(pose.type) and not t.is_pose(pose.type):
            self.error(
                "E402",
                f"a VIA point must be a FRAME or TRANS, not {_a_kind(pose.type)}",
                point.point.span,
            )
        duration = velocity = None
        items: list[n.Expr] = []
        for w in point.where:
            items.extend(_split_and(w))
        for item in items:
            if isinstance(item, n.Binary) and item.op == "=" and isinstance(item.left, n.Name):
                word = item.left.name.upper()
                if word == "DURATION" and duration is None:
                    duration = self.expect_scalar(item.right, TIME, "WHERE DURATION")
                    continue
                if word == "VELOCITY" and velocity is None:
                    velocity = self.expr(item.right)
                    if not _err_t(velocity.type) and not (
                        isinstance(velocity.type, t.VectorType) and _unify(velocity.type.dim, VELOCITY)[0]
                    ):
                        self.error(
                            "E302",
                            f"WHERE VELOCITY needs a velocity VECTOR (distance/time), not a "
                            f"{_kind(velocity.type)}",
                            item.right.span,
                            hint="e.g. -2*zhat*inches/seconds",
                        )
                    continue
            if (
                isinstance(item, n.Binary)
                and isinstance(item.left, n.Name)
                and item.left.name.upper() in ("DURATION", "VELOCITY")
                and item.op == "="
            ):
                self.error("E406", f"{item.left.name.upper()} is given twice for this VIA point", item.span)
                continue
            self.error("E403", "a WHERE item is DURATION = time or VELOCITY = vector", item.span)
        return ir.ViaPoint(pose, duration, velocity, point.span)

    def _with(
        self, clause: n.With, parts: _MoveParts, seen: dict[str, Span], forces: list[ir.ForceSpec]
    ) -> None:
        first, rest = clause.items[0], clause.items[1:]
        comma = first_decimal_comma(clause.items)
        if comma is not None:  # WITH DURATION = 1,5*segundos (the seed's decimal comma)
            self.diagnostics.append(comma)
            return
        if clause.frame_mode is not None and not (
            isinstance(first, n.Binary)
            and isinstance(first.left, n.Name)
            and first.left.name.upper() == "FORCE_FRAME"
        ):
            self.error(
                "E407", "IN WORLD / IN HAND belongs to WITH FORCE_FRAME = frame", clause.frame_mode.span
            )
        if isinstance(first, n.Name) and first.name.upper() == "STRAIGHT" and not rest:
            if self._once("STRAIGHT", clause.span, seen):
                parts.path = "straight"
            return
        if (
            isinstance(first, n.Binary)
            and first.op == "="
            and isinstance(first.left, n.Call)
            and first.left.name.upper() in ("FORCE", "TORQUE")
        ):
            kind = first.left.name.lower()
            if len(first.left.args) != 1:
                self.error("E313", f"{kind.upper()}(axis) takes one axis vector", first.left.span)
                return
            axis = self._axis(first.left.args[0], kind.upper())
            value = self.expect_scalar(
                first.right, FORCE if kind == "force" else TORQUE, f"WITH {kind.upper()}(…) ="
            )
            key = f"{kind.upper()}({axis.name})" if isinstance(axis, ir.Global) else None
            if key is None or self._once(key, clause.span, seen):
                forces.append(ir.ForceSpec(kind, axis, value, clause.span))
            self._no_rest(rest, kind.upper())
            return
        if isinstance(first, n.Binary) and isinstance(first.left, n.Name) and first.op in ("<", ">", "<>"):
            word = first.left.name.upper()
            takes = "'=', '≤' or '≥'" if word == "DURATION" else "'='"
            self.error("E403", f"{word} takes {takes}, not '{first.op}'", first.op_span)
            return
        if not (
            isinstance(first, n.Binary) and first.op in ("=", "<=", ">=") and isinstance(first.left, n.Name)
        ):
            self.error(
                "E403",
                "not a MOVE clause; expected WITH name = value",
                first.span if hasattr(first, "span") else clause.span,
                hint="clauses: APPROACH, DEPARTURE, DURATION, SPEED_FACTOR, FORCE_FRAME,"
                " FORCE(axis), TORQUE(axis), STIFFNESS, CONFIG, STRAIGHT",
            )
            return
        word = first.left.name.upper()
        value_node = first.right
        known = ("APPROACH", "DEPARTURE", "DURATION", "SPEED_FACTOR", "FORCE_FRAME", "STIFFNESS", "CONFIG")
        if word not in known:
            self.error(
                "E403",
                f"'{first.left.name}' is not a MOVE clause",
                first.left.span,
                self._did_you_mean(first.left.name, (*known, "STRAIGHT")) or "clauses: " + ", ".join(known),
            )
            return
        if first.op != "=" and word != "DURATION":
            self.error("E403", f"{word} takes '=', not '{first.op}'", first.op_span)
        if not self._once(word, clause.span, seen):
            return
        if word in ("APPROACH", "DEPARTURE"):
            setattr(parts, word.lower(), self._deproach(value_node, word))
        elif word == "DURATION":
            relation = {"=": "exactly", ">=": "at_least", "<=": "at_most"}[first.op]
            parts.duration = ir.DurationSpec(
                relation, self.expect_scalar(value_node, TIME, "DURATION"), clause.span
            )
        elif word == "SPEED_FACTOR":
            parts.speed_factor = self.expect_scalar(value_node, DIMENSIONLESS, "SPEED_FACTOR")
        elif word == "FORCE_FRAME":
            frame = self.expr(value_node)
            if not _err_t(frame.type) and not t.is_pose(frame.type):
                self.error(
                    "E304",
                    f"FORCE_FRAME needs a FRAME, not {_a_kind(frame.type)}",
                    value_node.span,
                )
            parts.force_frame = frame
            mode = "world"
            if clause.frame_mode is not None:
                mode = clause.frame_mode.name.lower()
                if mode not in ("world", "hand"):
                    self.error(
                        "E407",
                        f"after IN comes WORLD or HAND, not '{clause.frame_mode.name}'",
                        clause.frame_mode.span,
                    )
            parts.force_frame_mode = mode
        elif word == "STIFFNESS":
            values = [value_node, *rest]
            if len(values) > 6:
                self.error(
                    "E403",
                    "STIFFNESS takes at most six values (three translational, three rotational)",
                    clause.span,
                )
            out = []
            for i, v in enumerate(values[:6]):
                want = STIFFNESS if i < 3 else ANGULAR_STIFFNESS
                out.append(self.expect_scalar(v, want, f"STIFFNESS value {i + 1}"))
            parts.stiffness = tuple(out)
            return
        elif word == "CONFIG":
            parts.config = self._config([value_node, *rest])
            return
        self._no_rest(rest, word)

    def _no_rest(self, rest: Sequence[n.Expr], word: str) -> None:
        if rest:
            self.error("E403", f"{word} takes one value; start another clause with WITH", rest[0].span)

    def _config(self, values: Sequence[n.Expr]) -> tuple[str, ...]:
        words: dict[str, str] = {}
        for v in values:
            if not isinstance(v, n.Name) or v.name.lower() not in CONFIG_WORDS:
                self.error(
                    "E417",
                    "CONFIG takes LEFTY/RIGHTY, ABOVE/BELOW, FLIP/NOFLIP",
                    v.span,
                    self._did_you_mean(v.name, CONFIG_WORDS) if isinstance(v, n.Name) else None,
                )
                continue
            part = CONFIG_WORDS[v.name.lower()]
            if part in words:
                self.error(
                    "E417", f"CONFIG names the {part} twice ({words[part]} and {v.name.upper()})", v.span
                )
                continue
            words[part] = v.name.upper()
        return tuple(words[p] for p in ("arm", "elbow", "wrist") if p in words)

    def _deproach(self, node: n.Expr, word: str) -> ir.Deproach | None:
        value = self.expr(node)
        ty = value.type
        if _err_t(ty):
            return None
        if t.is_pose(ty):
            return ir.Deproach(value, "frame", node.span)
        if isinstance(ty, t.VectorType):
            if ty.dim is None or ty.dim == LENGTH:
                return ir.Deproach(value, "offset", node.span)
            if ty.dim == DIMENSIONLESS:
                if not _is_unit_direction(value):
                    self.warn(
                        "W302",
                        f"{word} is a vector without a unit: it is taken as a direction, and the motion goes "
                        "3 inches along it whatever its length",
                        node.span,
                        hint="give the distance a unit, e.g. 5*zhat*inches",
                    )
                return ir.Deproach(value, "direction", node.span)
        self.error(
            "E302",
            f"{word} needs a distance VECTOR, a direction, or a FRAME, not {_a_kind(ty)}",
            node.span,
            hint="e.g. 3*zhat*inches, or Z WRT feeder for a direction (3 inches)",
        )
        return None

    def _axis(self, node: n.Expr, what: str) -> ir.Expr:
        axis = self.expr(node)
        return self._check_axis(axis, node, f"{what}(axis)")

    def _check_axis(self, axis: ir.Expr, node: n.Expr, what: str) -> ir.Expr:
        """An axis is a direction: a VECTOR without dimension, and not the zero vector."""
        if _err_t(axis.type):
            return axis
        if not isinstance(axis.type, t.VectorType):
            return self.error(
                "E302",
                f"{what} needs a VECTOR axis such as Z or xhat, not {_a_kind(axis.type)}",
                node.span,
            )
        if isinstance(axis, ir.Global) and axis.name in ("nilvect", "nildeproach"):
            return self.error("E302", f"{what} needs a direction; the zero vector has none", node.span)
        if axis.type.dim not in (None, DIMENSIONLESS):
            return self.error(
                "E301",
                f"{what} is a direction, without dimension, not {_a_kind(axis.type)}",
                node.span,
                hint="write the axis alone: Z, xhat, or a unit vector",
            )
        return axis

    # ---- expressions ------------------------------------------------------------------
    def condition(self, node: n.Expr, what: str) -> ir.Expr:
        value = self.expr(node)
        if not _err_t(value.type) and not (
            _is_scalar(value.type) and _dim_of(value.type) in (None, DIMENSIONLESS)
        ):
            return self.error(
                "E306",
                f"the condition of {what} must be a comparison or a truth value, not {_a_kind(value.type)}",
                node.span,
            )
        return value

    def expect_scalar(self, node: n.Expr, dim: Dim, what: str) -> ir.Expr:
        value = self.expr(node)
        ty = value.type
        if _err_t(ty):
            return value
        if not isinstance(ty, t.ScalarType):
            return self.error("E302", f"{what} needs {_dim_phrase(dim)} SCALAR, not {_a_kind(ty)}", node.span)
        if not _unify(ty.dim, dim)[0]:
            hint = _UNIT_HINT if ty.dim == DIMENSIONLESS else None
            return self.error(
                "E301", f"{what} needs {_dim_phrase(dim)}, not {_dim_phrase(ty.dim)}", node.span, hint
            )
        return value

    def expr(self, node: n.Expr, allow_string: bool = False) -> ir.Expr:
        """Check an expression and return its IR (with type)."""
        if isinstance(node, n.Number):
            if not math.isfinite(node.value):
                too_big = f"the number {node.text[:40]} is too large: the largest is about 1.8e308"
                return self.error("E106", too_big, node.span)
            return ir.Const(
                node.value, t.ScalarType(None if node.value == 0 else DIMENSIONLESS), node.text, node.span
            )
        if isinstance(node, n.String):
            if not allow_string:
                return self.error("E315", "a string can only be printed (PRINT, PROMPT, ABORT)", node.span)
            return ir.Const(node.value, t.STRING, "", node.span)
        if isinstance(node, n.Name):
            return self.name(node)
        if isinstance(node, n.Current):
            if self.motion_depth == 0:
                return self.error(
                    "E410",
                    "⊗ (the current location) only has a meaning inside a MOVE",
                    node.span,
                    hint="read the arm's location with barm",
                )
            return ir.CurrentLocation(t.FRAME, node.span)
        if isinstance(node, n.Call):
            return self.call(node)
        if isinstance(node, n.Index):
            sym = self.lookup(node.name.lower())
            if not isinstance(sym, VarSym) or not isinstance(sym.type, t.ArrayType):
                return self._unknown(node.name, node.span, "array")
            element = self._element(sym, node)
            return element if element is not None else ir.Const(0.0, t.ERROR, "", node.span)
        if isinstance(node, n.Unary):
            return self.unary(node)
        if isinstance(node, n.Magnitude):
            return self.magnitude(node)
        if isinstance(node, n.Binary):
            return self.binary(node)
        raise AssertionError(f"unknown expression node {node!r}")

    def _unknown(self, name: str, span: Span, what: str) -> ir.Const:
        """E202 with a "did you mean" among the names that could stand there."""
        if what == "procedure":  # a call statement: procedures and the statements written like calls
            words = [k for sc in self.scopes for k, v in sc.names.items() if isinstance(v, ProcSym)]
            words += ["PRINT", "PROMPT", "ABORT"]
            default = f"declare it: PROCEDURE {name}(…); …"
        elif what == "name":
            words = self._visible_names()
            default = "declare it, or assign it first"
        else:
            kind = what.upper()
            words = [
                k
                for sc in self.scopes
                for k, v in sc.names.items()
                if isinstance(v, VarSym) and (what != "array" or isinstance(v.type, t.ArrayType))
            ]
            default = (
                f"declare it, e.g. {kind} {name}"
                if what != "array"
                else f"declare it: SCALAR ARRAY {name}[1:n]"
            )
        hint = self._did_you_mean(name, words)
        if hint:
            for k in (*KEYWORDS, "PRINT", "PROMPT", "ABORT"):  # keywords in capitals: did you mean 'PRINT'?
                hint = hint.replace(f"'{k.lower()}'", f"'{k}'")
        return self.error("E202", f"unknown {what} '{name}'", span, hint or default)

    def name(self, node: n.Name) -> ir.Expr:
        sym = self.lookup(node.name.lower())
        if sym is None and self.monitor_depth > 0 and node.name.lower() == "duration":
            # ON DURATION > 3*seconds: the time since the monitor was armed (for a MOVE's own
            # monitors, since the motion started).
            return ir.Apply("elapsed", (), t.ScalarType(TIME), node.span)
        if sym is None:
            return self._unknown(node.name, node.span, "name")
        if isinstance(sym, VarSym):
            return sym.ref(node.span)
        if isinstance(sym, ConstSym):
            c = sym.const
            if c.value is not None:
                return ir.Const(c.value, c.type, c.name, node.span)
            return ir.Global(c.name, c.type, node.span)
        if isinstance(sym, DeviceSym):
            return ir.Device(sym.info.name, sym.info.kind, sym.info.type, node.span)
        if isinstance(sym, UnitSym):
            return ir.Const(sym.scale, t.ScalarType(sym.dim), node.name, node.span)
        if isinstance(sym, ProcSym):
            if sym.params:
                return self.error("E313", f"'{sym.name}' needs arguments: {sym.name}(…)", node.span)
            if sym.result is None:
                return self.error("E414", f"'{sym.name}' returns no value", node.span)
            return ir.CallValue(sym.uid, sym.name, (), sym.result, node.span)
        return self.error("E202", f"'{node.name}' is a monitor label, not a value", node.span)

    def unary(self, node: n.Unary) -> ir.Expr:
        operand = self.expr(node.operand)
        ty = operand.type
        if _err_t(ty):
            return operand
        if node.op == "NOT":
            if _is_scalar(ty) and _dim_of(ty) in (None, DIMENSIONLESS):
                return ir.Apply("not", (operand,), t.TRUTH, node.span)
            return self.error("E306", f"NOT needs a truth value, not {_a_kind(ty)}", node.span)
        if node.op == "+":
            if isinstance(ty, t.ScalarType | t.VectorType):
                return operand
        elif isinstance(ty, t.ScalarType):
            if isinstance(operand, ir.Const) and isinstance(operand.value, float):
                return ir.Const(-operand.value, ty, "-" + operand.label, node.span)
            return ir.Apply("neg", (operand,), ty, node.span)
        elif isinstance(ty, t.VectorType):
            return ir.Apply("neg_v", (operand,), ty, node.span)
        return self.error(
            "E303",
            f"cannot negate {_a_kind(ty)}",
            node.span,
            hint="INV(…) inverts a ROT, FRAME or TRANS" if not isinstance(ty, t.StringType) else None,
        )

    def magnitude(self, node: n.Magnitude) -> ir.Expr:
        operand = self.expr(node.operand)
        ty = operand.type
        if _err_t(ty):
            return operand
        if isinstance(ty, t.ScalarType):
            return ir.Apply("abs", (operand,), ty, node.span)
        if isinstance(ty, t.VectorType):
            return ir.Apply("norm", (operand,), t.ScalarType(ty.dim), node.span)
        if isinstance(ty, t.RotType):
            return ir.Apply("rot_angle", (operand,), t.ScalarType(ANGLE), node.span)
        return self.error("E303", f"|…| takes a scalar, a vector or a rotation, not {_a_kind(ty)}", node.span)

    def binary(self, node: n.Binary) -> ir.Expr:
        op = node.op
        if op in ("AND", "OR"):
            left = self.condition(node.left, op)
            right = self.condition(node.right, op)
            return ir.Apply(op.lower(), (left, right), t.TRUTH, node.span)
        left = self.expr(node.left)
        right = self.expr(node.right)
        a, b = left.type, right.type
        if _err_t(a) or _err_t(b):
            return ir.Const(0.0, t.ERROR, "", node.span)
        result = self._binary_type(op, left, right, node)
        if result is None:
            x, y = _a_kind(a), _a_kind(b)
            text = {
                "+": f"cannot add {x} and {y}",
                "-": f"cannot subtract {y} from {x}",
                "*": f"cannot multiply {x} by {y}",
                "/": f"cannot divide {x} by {y}",
                ".": f"cannot take the dot product of {x} and {y}",
                "WRT": f"cannot express {x} with respect to {y}",
                "->": f"cannot relate {x} to {y} with →",
                "^": f"cannot raise {x} to the power of {y}",
            }.get(op, f"cannot compare {x} with {y} using '{op}'")
            return self.error("E303", text, node.op_span, hint=_binary_hint(op, a, b))
        return result

    def _binary_type(self, op: str, left: ir.Expr, right: ir.Expr, node: n.Binary) -> ir.Expr | None:
        a, b = left.type, right.type
        span = node.span
        args = (left, right)
        sa, sb = isinstance(a, t.ScalarType), isinstance(b, t.ScalarType)
        va, vb = isinstance(a, t.VectorType), isinstance(b, t.VectorType)
        pa, pb = t.is_pose(a), t.is_pose(b)
        ra, rb = isinstance(a, t.RotType), isinstance(b, t.RotType)
        da, db = _dim_of(a), _dim_of(b)
        if op in ("*", "/", "."):
            # A literal 0 times a unit has that unit's dimension (0*inches is a distance); an
            # open variable keeps the product open (see _mul_dims).
            da = DIMENSIONLESS if da is None and isinstance(left, ir.Const) else da
            db = DIMENSIONLESS if db is None and isinstance(right, ir.Const) else db
        if op in _RELATIONS:
            if (sa and sb) or (op in ("=", "<>") and va and vb):
                ok, _ = _unify(da, db)
                if not ok:
                    self.error(
                        "E301",
                        f"cannot compare {_dim_phrase(da)} with {_dim_phrase(db)}",
                        node.op_span,
                        hint=_UNIT_HINT if DIMENSIONLESS in (da, db) else None,
                    )
                return ir.Apply(_RELATIONS[op] + ("" if sa else "_v"), args, t.TRUTH, span)
            return None
        if op in ("+", "-"):
            if (sa and sb) or (va and vb):
                ok, dim = _unify(da, db)
                if not ok:
                    text = (
                        f"cannot add {_dim_phrase(da)} and {_dim_phrase(db)}"
                        if op == "+"
                        else f"cannot subtract {_dim_phrase(db)} from {_dim_phrase(da)}"
                    )
                    self.error(
                        "E301",
                        text,
                        node.op_span,
                        hint=_UNIT_HINT if DIMENSIONLESS in (da, db) else None,
                    )
                suffix = "" if sa else "_v"
                result_t: t.Type = t.ScalarType(dim) if sa else t.VectorType(dim)
                return ir.Apply(("add" if op == "+" else "sub") + suffix, args, result_t, span)
            if (pa and vb) or (op == "+" and va and pb):
                vec_dim = db if pa else da
                if vec_dim not in (None, LENGTH):
                    self.error(
                        "E301",
                        f"a frame moves by a distance vector, not {with_article(dim_text(vec_dim))} vector",
                        node.op_span,
                        hint="multiply the vector by a length unit, e.g. 2*Z*inches",
                    )
                pose_t = a if pa else b
                fn = ("pose_add_v" if op == "+" else "pose_sub_v") if pa else "v_add_pose"
                return ir.Apply(fn, args, pose_t, span)
            return None
        if op == "*":
            if sa and sb:
                return ir.Apply("mul", args, t.ScalarType(_mul_dims(da, db)), span)
            if sa and vb:
                return ir.Apply("mul_sv", args, t.VectorType(_mul_dims(da, db)), span)
            if va and sb:
                return ir.Apply("mul_vs", args, t.VectorType(_mul_dims(da, db)), span)
            if va and vb:
                return ir.Apply("cross", args, t.VectorType(_mul_dims(da, db)), span)
            if ra and rb:
                return ir.Apply("rot_mul_rot", args, t.ROT, span)
            if ra and vb:
                return ir.Apply("rot_mul_v", args, b, span)
            if pa and pb:
                ty: t.Type = t.TRANS if isinstance(a, t.TransType) and isinstance(b, t.TransType) else t.FRAME
                return ir.Apply("pose_mul_pose", args, ty, span)
            if pa and vb:
                if db not in (None, LENGTH):
                    self.error(
                        "E301",
                        "a FRAME or TRANS maps points (distance vectors), not "
                        f"{with_article(dim_text(db))} vector",
                        node.op_span,
                        hint="to rotate a direction use v WRT frame",
                    )
                return ir.Apply("pose_mul_v", args, t.VectorType(LENGTH), span)
            return None
        if op == "/":
            if sa and sb:
                return ir.Apply("div", args, t.ScalarType(_div_dims(da, db)), span)
            if va and sb:
                return ir.Apply("div_vs", args, t.VectorType(_div_dims(da, db)), span)
            return None
        if op == ".":
            if va and vb:
                return ir.Apply("dot", args, t.ScalarType(_mul_dims(da, db)), span)
            return None
        if op == "WRT":
            if pb and (va or ra):
                return ir.Apply("v_wrt" if va else "rot_wrt", args, a, span)
            if pb and pa:
                return ir.Apply("pose_wrt", args, t.FRAME, span)
            return None
        if op == "->":
            if pa and pb:
                return ir.Apply("arrow", args, t.TRANS, span)
            return None
        if op == "^":
            if sa and sb:
                if db not in (None, DIMENSIONLESS):
                    self.error(
                        "E301", f"an exponent must be a plain number, not {_dim_phrase(db)}", node.op_span
                    )
                    return ir.Apply("pow", args, t.ERROR, span)
                if da in (None, DIMENSIONLESS):
                    return ir.Apply("pow", args, a, span)
                k = _constant_number(node.right)
                if k is None or not (2 * k).is_integer():
                    self.error(
                        "E301",
                        f"{_dim_phrase(da)} can only be raised to a constant whole or half power",
                        node.op_span,
                    )
                    return ir.Apply("pow", args, t.ERROR, span)
                from fractions import Fraction

                assert da is not None
                return ir.Apply("pow", args, t.ScalarType(da ** Fraction(k).limit_denominator(2)), span)
            return None
        raise AssertionError(f"unknown operator {op}")

    # ---- built-in functions -------------------------------------------------------------
    def call(self, node: n.Call) -> ir.Expr:
        name = node.name.upper()
        sym = self.lookup(node.name.lower())
        if isinstance(sym, ProcSym):
            if sym.result is None:
                return self.error(
                    "E414",
                    f"'{sym.name}' returns no value, so it cannot be used in an expression",
                    node.span,
                    hint=f"call it as a statement: {sym.name}(…);",
                )
            return ir.CallValue(sym.uid, sym.name, self._proc_args(sym, node), sym.result, node.span)
        if name not in FUNCTIONS:
            hint = self._did_you_mean(
                node.name,
                [*FUNCTIONS, *(k for s in self.scopes for k, v in s.names.items() if isinstance(v, ProcSym))],
            )
            return self.error("E202", f"unknown function or procedure '{node.name}'", node.name_span, hint)
        args = [self.expr(a) for a in node.args]
        if any(_err_t(a.type) for a in args):
            return ir.Const(0.0, t.ERROR, "", node.span)
        return self._builtin(name, node, args)

    def _builtin(self, name: str, node: n.Call, args: list[ir.Expr]) -> ir.Expr:
        span = node.span
        sig = FUNCTIONS[name]

        def arity(*counts: int) -> bool:
            if len(args) in counts:
                return True
            comma = first_decimal_comma(node.args)
            if comma is not None:  # VECTOR(1, 2,5, 3): the seed's decimal comma
                self.diagnostics.append(comma)
                return False
            self.error(
                "E313",
                f"{name} takes {' or '.join(map(str, counts))} argument(s), got {len(args)}",
                span,
                hint=sig,
            )
            return False

        def bad(i: int, want: str) -> ir.Const:
            return self.error(
                "E302",
                f"argument {i + 1} of {name} must be {want}, not {_a_kind(args[i].type)}",
                node.args[i].span,
                hint=sig,
            )

        types = [a.type for a in args]
        tup = tuple(args)
        if name == "VECTOR":
            if not arity(3):
                return ir.Const(0.0, t.ERROR, "", span)
            dim: Dim | None = None
            for i, ty in enumerate(types):
                if not isinstance(ty, t.ScalarType):
                    return bad(i, "a scalar")
                ok, dim = _unify(dim, ty.dim)
                if not ok:
                    return self.error(
                        "E301",
                        f"the components of a VECTOR must share one dimension; component "
                        f"{i + 1} is {_dim_phrase(ty.dim)}",
                        node.args[i].span,
                        hint="write VECTOR(x, y, z)*inches to give all three a unit",
                    )
            return ir.Apply("vector", tup, t.VectorType(dim), span)
        if name == "ROT":
            if not arity(2):
                return ir.Const(0.0, t.ERROR, "", span)
            if not isinstance(types[0], t.VectorType):
                return bad(0, "an axis VECTOR (X, Y, Z, xhat, …)")
            if _err_t(self._check_axis(args[0], node.args[0], "ROT's axis").type):
                return ir.Const(0.0, t.ERROR, "", span)
            if not isinstance(types[1], t.ScalarType) or not _unify(types[1].dim, ANGLE)[0]:
                if isinstance(types[1], t.ScalarType) and types[1].dim == DIMENSIONLESS:
                    return self.error(
                        "E301",
                        "the angle of ROT needs a unit",
                        node.args[1].span,
                        hint="write e.g. 90*deg (or 90*grad, 1.57*rad)",
                    )
                return bad(1, "an angle")
            return ir.Apply("rot", tup, t.ROT, span)
        if name in ("FRAME", "TRANS"):
            if not arity(2):
                return ir.Const(0.0, t.ERROR, "", span)
            if not isinstance(types[0], t.RotType):
                return bad(0, "a ROT")
            if not isinstance(types[1], t.VectorType):
                return bad(1, "a distance VECTOR")
            if types[1].dim not in (None, LENGTH):
                hint = "write VECTOR(x, y, z)*inches" if types[1].dim == DIMENSIONLESS else None
                return self.error(
                    "E301",
                    f"the position of a {name} must be a distance vector, not a "
                    f"{dim_text(types[1].dim)} vector",
                    node.args[1].span,
                    hint,
                )
            return ir.Apply(name.lower(), tup, t.FRAME if name == "FRAME" else t.TRANS, span)
        if name == "INPUT":  # POINTY's teach read: the arm's hand frame as it is now
            if not arity(1):
                return ir.Const(0.0, t.ERROR, "", span)
            if not (isinstance(args[0], ir.Device) and args[0].kind == "arm"):
                return bad(0, "an arm (barm, yarm)")
            return args[0]
        if name in ("POS", "ORIENT"):
            if not arity(1):
                return ir.Const(0.0, t.ERROR, "", span)
            if not t.is_pose(types[0]):
                return bad(0, "a FRAME or TRANS")
            return ir.Apply(name.lower(), tup, t.VectorType(LENGTH) if name == "POS" else t.ROT, span)
        if name in ("AXIS", "ANGLE"):
            if not arity(1):
                return ir.Const(0.0, t.ERROR, "", span)
            if not isinstance(types[0], t.RotType):
                return bad(0, "a ROT")
            return ir.Apply(
                "rot_axis" if name == "AXIS" else "rot_angle",
                tup,
                t.VectorType(DIMENSIONLESS) if name == "AXIS" else t.ScalarType(ANGLE),
                span,
            )
        if name == "UNIT":
            if not arity(1):
                return ir.Const(0.0, t.ERROR, "", span)
            if not isinstance(types[0], t.VectorType):
                return bad(0, "a VECTOR")
            return ir.Apply("unit", tup, t.VectorType(DIMENSIONLESS), span)
        if name == "INV":
            if not arity(1):
                return ir.Const(0.0, t.ERROR, "", span)
            if isinstance(types[0], t.RotType):
                return ir.Apply("rot_inv", tup, t.ROT, span)
            if t.is_pose(types[0]):
                return ir.Apply("pose_inv", tup, t.TRANS, span)
            return bad(0, "a ROT, FRAME or TRANS")
        if name in ("XCOMP", "YCOMP", "ZCOMP"):
            if not arity(1):
                return ir.Const(0.0, t.ERROR, "", span)
            if not isinstance(types[0], t.VectorType):
                return bad(0, "a VECTOR")
            return ir.Apply(name.lower(), tup, t.ScalarType(types[0].dim), span)
        if name in ("FORCE", "TORQUE"):
            if not arity(1):
                return ir.Const(0.0, t.ERROR, "", span)
            if not isinstance(types[0], t.VectorType):
                return bad(0, "an axis VECTOR (X, Y, Z, xhat, …)")
            return ir.Apply(name.lower(), tup, t.ScalarType(FORCE if name == "FORCE" else TORQUE), span)
        # scalar math
        for i, ty in enumerate(types):
            if not isinstance(ty, t.ScalarType):
                return bad(i, "a scalar")
        dims = [_dim_of(ty) for ty in types]
        if name in ("SIN", "COS", "TAN"):
            if not arity(1):
                return ir.Const(0.0, t.ERROR, "", span)
            if not _unify(dims[0], ANGLE)[0]:
                hint = (
                    f"write e.g. {name}(30*deg), or {name}(x*rad) for a number in radians"
                    if dims[0] == DIMENSIONLESS
                    else None
                )
                return self.error(
                    "E301", f"{name} takes an angle, not {_dim_phrase(dims[0])}", node.args[0].span, hint
                )
            return ir.Apply(name.lower(), tup, t.TRUTH, span)
        if name in ("ASIN", "ACOS", "EXP", "LOG", "INT"):
            if not arity(1):
                return ir.Const(0.0, t.ERROR, "", span)
            if dims[0] not in (None, DIMENSIONLESS):
                return self.error(
                    "E301", f"{name} takes a plain number, not {_dim_phrase(dims[0])}", node.args[0].span
                )
            result = t.ScalarType(ANGLE) if name in ("ASIN", "ACOS") else t.TRUTH
            return ir.Apply(name.lower(), tup, result, span)
        if name == "ATAN2":
            if not arity(2):
                return ir.Const(0.0, t.ERROR, "", span)
            if not _unify(dims[0], dims[1])[0]:
                return self.error(
                    "E301",
                    f"ATAN2 needs y and x of one dimension; got {dim_text(dims[0])} and {dim_text(dims[1])}",
                    span,
                )
            return ir.Apply("atan2", tup, t.ScalarType(ANGLE), span)
        if name == "SQRT":
            if not arity(1):
                return ir.Const(0.0, t.ERROR, "", span)
            return ir.Apply("sqrt", tup, t.ScalarType(None if dims[0] is None else dims[0].sqrt()), span)
        if name == "ABS":
            if not arity(1):
                return ir.Const(0.0, t.ERROR, "", span)
            return ir.Apply("abs", tup, types[0], span)
        if name in ("MIN", "MAX"):
            if len(args) < 2:
                return self.error("E313", f"{name} takes two or more arguments", span)
            dim = None
            for i, d in enumerate(dims):
                ok, dim = _unify(dim, d)
                if not ok:
                    return self.error(
                        "E301",
                        f"the arguments of {name} must share one dimension; argument {i + 1}"
                        f" is {_dim_phrase(d)}",
                        node.args[i].span,
                    )
            return ir.Apply(name.lower(), tup, t.ScalarType(dim), span)
        raise AssertionError(f"built-in {name} has no checker")


_NOT_RETYPED = frozenset({"span", "type", "result"})
_LEAVES = (ir.Const, ir.Global, ir.Device, ir.CurrentLocation, str, float, int, bool, type(None))
_RETYPED_FIELDS: dict[type, tuple[str, ...]] = {}


def _retype(node: _T, types: dict[int, t.Type]) -> _T:
    """``node`` with every reference to a variable in ``types`` carrying that (final) type."""
    if isinstance(node, _LEAVES):
        return node
    if isinstance(node, ir.Var):
        ty = types.get(node.uid)
        return node if ty is None or ty == node.type else dataclasses.replace(node, type=ty)
    if isinstance(node, tuple):
        items = tuple(_retype(x, types) for x in node)
        return node if all(a is b for a, b in zip(items, node, strict=True)) else items  # type: ignore[return-value]
    cls = type(node)
    names = _RETYPED_FIELDS.get(cls)
    if names is None:
        if not dataclasses.is_dataclass(node):
            return node
        names = tuple(f.name for f in dataclasses.fields(node) if f.name not in _NOT_RETYPED)
        _RETYPED_FIELDS[cls] = names
    changes: dict[str, object] = {}
    for name in names:
        value = getattr(node, name)
        new = _retype(value, types)
        if new is not value:
            changes[name] = new
    if isinstance(node, ir.Element):
        array_t = types.get(node.array.uid)
        if isinstance(array_t, t.ArrayType) and array_t.element != node.type:
            changes["type"] = array_t.element
    return dataclasses.replace(node, **changes) if changes else node  # type: ignore[type-var]


def _labelled_monitors(stmt: n.Stmt) -> Iterable[n.Labelled]:
    """Labelled monitors in ``stmt`` that belong to the enclosing block (not to an inner block)."""
    if isinstance(stmt, n.Labelled):
        if isinstance(stmt.stmt, n.Monitor):
            yield stmt
    elif isinstance(stmt, n.If):
        yield from _labelled_monitors(stmt.then)
        if stmt.else_ is not None:
            yield from _labelled_monitors(stmt.else_)
    elif isinstance(stmt, n.While | n.For):
        yield from _labelled_monitors(stmt.body)
    elif isinstance(stmt, n.DoUntil):
        for s in stmt.body:
            yield from _labelled_monitors(s)
    elif isinstance(stmt, n.Case):
        for item in stmt.items:
            yield from _labelled_monitors(item.body)
    elif isinstance(stmt, n.Cobegin):
        for s in stmt.branches:
            yield from _labelled_monitors(s)


def _leaf(expr: object, side: str) -> object:
    # Any binary node (AL's or AML's) has .left and .right.
    while hasattr(expr, "left") and hasattr(expr, "right"):
        expr = getattr(expr, side)
    return expr


def decimal_comma(left: object, right: object) -> Diagnostic | None:
    """E102 when two items of a list (AL or AML nodes) are ``digits,digits`` with nothing between."""
    a, b = _leaf(left, "right"), _leaf(right, "left")
    if not (isinstance(a, n.Number) and isinstance(b, n.Number) and a.text.isdigit() and b.text.isdigit()):
        return None
    if a.span.end_line != b.span.line or b.span.column != a.span.end_column + 1:
        return None
    return decimal_comma_error(a.span.file, a.span.line, a.span.column, a.text, b.text)


def first_decimal_comma(items: Sequence[object]) -> Diagnostic | None:
    """The first decimal comma between neighbouring items (``VECTOR(1, 2,5, 3)``), if any."""
    for left, right in itertools.pairwise(items):
        comma = decimal_comma(left, right)
        if comma is not None:
            return comma
    return None


def _declared_here(sym: VarSym) -> tuple[tuple[Span, str], ...]:
    """A "declared here" note, except for predeclared variables (they have no source line)."""
    if sym.span.file == "<prelude>":
        return ()
    return ((sym.span, f"'{sym.name}' declared here"),)


def _is_unit_direction(value: ir.Expr) -> bool:
    """An evidently unit vector: an axis, its negation, an axis WRT a frame, UNIT(v), AXIS(r)."""
    if isinstance(value, ir.Global):
        return value.name in ("xhat", "yhat", "zhat")
    if isinstance(value, ir.Apply):
        if value.fn in ("unit", "rot_axis"):
            return True
        if value.fn in ("neg_v", "v_wrt", "rot_mul_v"):
            return _is_unit_direction(value.args[0] if value.fn != "rot_mul_v" else value.args[1])
    return False


#: The longest variable name kept in the typo check's deletion index (see ``_index_name``).
_INDEXED_LENGTH = 32


def _one_edit_apart(a: str, b: str) -> bool:
    """``a`` and ``b`` are equal but for one substituted, inserted or deleted character: O(len)."""
    if len(a) > len(b):
        a, b = b, a
    if len(b) - len(a) > 1:
        return False
    i = 0
    while i < len(a) and a[i] == b[i]:
        i += 1
    return a[i + 1 :] == b[i + 1 :] if len(a) == len(b) else a[i:] == b[i + 1 :]


def _deletions(word: str) -> set[str]:
    """``word`` and every string made by deleting one of its characters."""
    return {word} | {word[:i] + word[i + 1 :] for i in range(len(word))}


def _strip_digits(word: str) -> str:
    return "".join(c for c in word if not c.isdigit())


def _soft(key: str, sym: Symbol) -> bool:
    """Predeclared names an implicit variable may hide (with a warning): units and X/Y/Z."""
    if isinstance(sym, UnitSym):
        return True
    return isinstance(sym, ConstSym) and key in ("x", "y", "z")


def _split_and(expr: n.Expr) -> list[n.Expr]:
    if isinstance(expr, n.Binary) and expr.op == "AND":
        return _split_and(expr.left) + _split_and(expr.right)
    return [expr]


def _constant_number(expr: n.Expr) -> float | None:
    if isinstance(expr, n.Number):
        return expr.value
    if isinstance(expr, n.Unary) and expr.op in ("-", "+"):
        inner = _constant_number(expr.operand)
        return None if inner is None else (-inner if expr.op == "-" else inner)
    return None


def _constant_int(expr: n.Expr) -> int | None:
    value = _constant_number(expr)
    if value is None or not value.is_integer():
        return None
    return int(value)


def _binary_hint(op: str, a: t.Type, b: t.Type) -> str | None:
    if op in ("+", "-") and t.is_pose(a) and t.is_pose(b):
        return "compose poses with *, or get the relation with f1 → f2"
    if op in ("+", "-") and t.is_pose(a) and isinstance(b, t.ScalarType):
        return "a frame moves by a vector: ⊗ - 1*Z*inches"
    if op == "WRT":
        return "WRT takes a VECTOR (or ROT, FRAME) on the left and a FRAME on the right: Z WRT feeder"
    if op == "*" and t.is_pose(a) and isinstance(b, t.RotType):
        return "build a TRANS first: f * TRANS(rot, nilvect)"
    return None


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
