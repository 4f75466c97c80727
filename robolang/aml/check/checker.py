"""The ``AmlChecker``: names and SUBRs, whole programs and REPL inputs, statements, expressions."""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence

from robolang.aml import nodes as n
from robolang.aml.check import motion, routines
from robolang.aml.check.symbols import AmlCheckResult, JointInfo, Selection, SubrSym
from robolang.aml.parser import KEYWORDS
from robolang.aml.prelude import ARM_NAMES, GRIPPER_NAMES, ROUTINES, SENSORS
from robolang.checking import Reporter, Scope, VarSym, first_decimal_comma
from robolang.frontend import did_you_mean
from robolang.ir import nodes as ir, types as t
from robolang.source import Span
from robolang.units import INCH, LENGTH

_ARITH = {"+": "aml.add", "-": "aml.sub", "*": "aml.mul", "/": "aml.div"}
_RELATION = {"=": "aml.eq", "<>": "aml.ne", "<": "aml.lt", ">": "aml.gt", "<=": "aml.le", ">=": "aml.ge"}


class AmlChecker(Reporter):
    """Checks one AML program against one robot (see the package doc)."""

    def __init__(self, joints: JointInfo, strict: bool = False, predeclared: Sequence[str] = ()) -> None:
        self.info = joints
        self.strict = strict
        super().__init__()
        self._uids = itertools.count(1)
        self.globals: Scope[VarSym] = Scope("program")
        for name in predeclared:  # the workcell's named frames, set by the cell
            self.globals.names[name.lower()] = VarSym(
                name, next(self._uids), t.FRAME, Span("<cell>", 0, 0, 0, 0)
            )
        self.locals: list[Scope[VarSym]] = []
        self.subrs: dict[str, SubrSym] = {}
        self.procedures: list[ir.Procedure] = []
        self.current: SubrSym | None = None
        # STATIC variables are initialised once, before the program runs, not at each call.
        self.static_inits: list[ir.Stmt] = []
        # Variables ever assigned a monitor: an aggregate of them after MOVE's goals is guards.
        self.monitor_vars: set[int] = set()
        #: a REPL session: names may be declared again (see check_increment)
        self.session = False
        self._fresh: set[str] = set()

    def routine_names(self) -> list[str]:
        """The SUBRs and built-in routines, for "did you mean"."""
        return [*self.subrs, *(r.lower() for r in ROUTINES)]

    def uid(self) -> int:
        """A fresh id for a variable or SUBR."""
        return next(self._uids)

    def did_you_mean(self, word: str, candidates: Sequence[str]) -> str | None:
        return did_you_mean(word, candidates, n=2, show=lambda c: c.upper() if c.upper() in ROUTINES else c)

    # ---- names ------------------------------------------------------------------------
    def lookup(self, key: str) -> VarSym | None:
        for scope in reversed(self.locals):
            sym = scope.names.get(key)
            if isinstance(sym, VarSym):
                return sym
        sym = self.globals.names.get(key)
        return sym if isinstance(sym, VarSym) else None

    def _known_names(self) -> list[str]:
        names = [*self.globals.names, *self.subrs, *(k.lower() for k in ROUTINES)]
        for scope in self.locals:
            names.extend(scope.names)
        return names

    def _unknown(self, name: str, span: Span) -> ir.Const:
        hint = self.did_you_mean(name, self._known_names())
        return self.error(
            "E202",
            f"unknown name '{name}'",
            span,
            hint or f"give it a value first: {name} = …; (or {name}: NEW …;)",
        )

    def _declare(self, ident: n.Ident, static: bool) -> VarSym:
        scope = self.locals[-1] if self.locals else self.globals
        old = scope.names.get(ident.key)
        if self.session and scope is self.globals and ident.key not in self._fresh:
            old = None  # at the REPL a new declaration replaces the old one
        self._fresh.add(ident.key)
        if isinstance(old, VarSym):
            self.error(
                "E209", f"'{ident.name}' is declared twice", ident.span, notes=((old.span, "first here"),)
            )
        owner = 0 if static or self.current is None else self.current.uid
        sym = VarSym(ident.name, next(self._uids), t.DYNAMIC, ident.span, owner)
        scope.names[ident.key] = sym
        return sym

    # ---- program ----------------------------------------------------------------------
    def _register_subrs(self, body: Sequence[n.Stmt]) -> None:
        """Know every SUBR of ``body`` before checking it: they may be called before their definition."""
        seen: set[str] = set()
        for stmt in body:
            if isinstance(stmt, n.Subr):
                key = stmt.name.key
                if key in self.subrs and (not self.session or key in seen):
                    self.error(
                        "E209",
                        f"the SUBR '{stmt.name.name}' is defined twice",
                        stmt.name.span,
                        notes=((self.subrs[key].span, "first here"),),
                    )
                    continue
                seen.add(key)
                if stmt.name.name.upper() in ROUTINES:
                    self.warn(
                        "W601",
                        f"the SUBR '{stmt.name.name}' hides AML's built-in {stmt.name.name.upper()}",
                        stmt.name.span,
                    )
                self.subrs[key] = SubrSym(
                    stmt.name.name, next(self._uids), tuple(p.name for p in stmt.params), stmt.name.span
                )

    def _statements_and_subrs(self, body: Sequence[n.Stmt]) -> tuple[ir.Stmt, ...]:
        self._register_subrs(body)
        # The classic layout defines SUBRs first and the data they use last: the main statements
        # are checked first, so every global is known when the SUBR bodies are.
        checked = self.body([s for s in body if not isinstance(s, n.Subr)])
        for stmt in body:
            if isinstance(stmt, n.Subr):
                self.subr(stmt)
        return checked

    def check(self, program: n.Program, files: Sequence[str]) -> AmlCheckResult:
        body = self._statements_and_subrs(program.body)
        implicit = self.globals.implicit_declares()
        result = ir.Program(
            "aml",
            implicit + tuple(self.static_inits) + body,
            tuple(sorted(self.procedures, key=lambda p: p.uid)),
            tuple(files),
            program.span,
        )
        return AmlCheckResult(None if self.has_errors else result, tuple(self.diagnostics))

    def check_increment(self, program: n.Program) -> tuple[tuple[ir.Stmt, ...], tuple[ir.Procedure, ...]]:
        """Check one more input of a REPL session (set ``session`` first): statements and SUBRs.

        Globals and SUBRs of earlier inputs stay known; defining one again replaces it. The
        caller discards this checker (keeping a copy made before) when an error was reported.
        """
        self._fresh = set()
        n_implicit, n_procs = len(self.globals.implicit), len(self.procedures)
        n_static = len(self.static_inits)
        body = self._statements_and_subrs(program.body)
        implicit = self.globals.implicit_declares(n_implicit)
        return implicit + tuple(self.static_inits[n_static:]) + body, tuple(self.procedures[n_procs:])

    def body(self, stmts: Sequence[n.Stmt]) -> tuple[ir.Stmt, ...]:
        out: list[ir.Stmt] = []
        returned = False
        for stmt in stmts:
            if returned and not isinstance(stmt, n.Subr):
                self.warn("W401", "unreachable: the RETURN before this leaves the SUBR", stmt.span)
                returned = False
            out.extend(self.statement(stmt))
            returned = isinstance(stmt, n.Return) and self.current is not None
        return tuple(out)

    # ---- statements -------------------------------------------------------------------
    def statement(self, stmt: n.Stmt) -> list[ir.Stmt]:
        if isinstance(stmt, n.NewDecl):
            return self.new_decl(stmt)
        if isinstance(stmt, n.Subr):  # top-level SUBRs are checked by check(); this one is nested
            self.error(
                "E606",
                "a SUBR must be defined at the top level of the file",
                stmt.name.span,
                hint="move it out of the SUBR, block or loop it is in",
            )
            return []
        if isinstance(stmt, n.Assign):
            return self.assign(stmt)
        if isinstance(stmt, n.AssignItem):
            return self.assign_item(stmt)
        if isinstance(stmt, n.CallStmt):
            return self.call_statement(stmt.call)
        if isinstance(stmt, n.If):
            cond = self.expr(stmt.condition)
            then = tuple(self.statement(stmt.then))
            else_ = tuple(self.statement(stmt.else_)) if stmt.else_ is not None else ()
            return [ir.If(cond, then, else_, stmt.span)]
        if isinstance(stmt, n.While):
            return [ir.While(self.expr(stmt.condition), tuple(self.statement(stmt.body)), stmt.span)]
        if isinstance(stmt, n.Repeat):
            body = self.body(stmt.body)
            return [ir.DoUntil(body, self.expr(stmt.condition), stmt.span)]
        if isinstance(stmt, n.Block):
            return [ir.Block(self.body(stmt.body), None, stmt.span)]
        if isinstance(stmt, n.Return):
            return self.return_(stmt)
        if isinstance(stmt, n.Empty):
            return []
        raise AssertionError(f"unknown AML statement {stmt!r}")

    def new_decl(self, stmt: n.NewDecl) -> list[ir.Stmt]:
        value = self.expr(stmt.value)
        sym = self._declare(stmt.name, stmt.static)
        ref = sym.ref(stmt.name.span)
        if isinstance(value.type, t.MonitorType):
            self.monitor_vars.add(sym.uid)
        statements: list[ir.Stmt] = [ir.Declare(ref, (), stmt.span), ir.Assign(ref, value, stmt.span)]
        if stmt.static and self.current is not None:
            self.static_inits.extend(statements)
            return []
        return statements

    def assign_item(self, stmt: n.AssignItem) -> list[ir.Stmt]:
        item_of = self.lookup(stmt.target.name.lower())
        if item_of is None:
            self._unknown(stmt.target.name, stmt.target.span)
            return []
        indices = tuple(self.expr(i) for i in stmt.indices)
        value = self.expr(stmt.value)
        element = ir.Element(item_of.ref(stmt.target.span), indices, t.DYNAMIC, stmt.target.span)
        return [ir.Assign(element, value, stmt.span)]

    def return_(self, stmt: n.Return) -> list[ir.Stmt]:
        if self.current is None:
            self.error("E413", "RETURN outside a SUBR", stmt.span)
            return []
        returned = self.expr(stmt.value) if stmt.value is not None else None
        return [ir.Return(returned, stmt.span)]

    def subr(self, stmt: n.Subr) -> list[ir.Stmt]:
        sym = self.subrs.get(stmt.name.key)
        if sym is None or sym.span != stmt.name.span:
            return []
        scope: Scope[VarSym] = Scope("procedure")
        self.locals.append(scope)
        self.current = sym
        params = []
        for p in stmt.params:
            var = self._declare(p, static=False)
            params.append(ir.Param(var.ref(p.span), False))
        body = self.body(stmt.body)
        self.current = None
        self.locals.pop()
        self.procedures.append(ir.Procedure(sym.uid, sym.name, tuple(params), t.DYNAMIC, body, stmt.span))
        return []

    def assign(self, stmt: n.Assign) -> list[ir.Stmt]:
        value = self.expr(stmt.value)
        key = stmt.target.name.lower()
        sym = self.lookup(key)
        if sym is None:
            if key in self.subrs or stmt.target.name.upper() in ROUTINES:
                self.error(
                    "E203", f"cannot assign to '{stmt.target.name}': it is a routine", stmt.target.span
                )
                return []
            if self.strict:
                self.error(
                    "E201",
                    f"'{stmt.target.name}' is not declared (--strict)",
                    stmt.target.span,
                    hint=f"declare it: {stmt.target.name}: NEW value;",
                )
                return []
            scope = self.locals[-1] if self.locals else self.globals
            owner = self.current.uid if self.current is not None else 0
            sym = VarSym(
                stmt.target.name, next(self._uids), t.DYNAMIC, stmt.target.span, owner, implicit=True
            )
            scope.names[key] = sym
            scope.implicit.append(sym)
            if self.locals:
                return [
                    ir.Declare(sym.ref(stmt.target.span), (), stmt.span),
                    ir.Assign(sym.ref(stmt.target.span), value, stmt.span),
                ]
        if isinstance(value.type, t.MonitorType):
            self.monitor_vars.add(sym.uid)
        return [ir.Assign(sym.ref(stmt.target.span), value, stmt.span)]

    def call_statement(self, call: n.Call) -> list[ir.Stmt]:
        name = call.name.upper()
        key = call.name.lower()
        if key in self.subrs:
            sym = self.subrs[key]
            return [ir.CallProc(sym.uid, sym.name, self.subr_args(sym, call), call.span)]
        if name in ("MOVE", "DMOVE"):
            return motion.move(self, call, relative=name == "DMOVE")
        if name in ("PRINT", "DISPLAY"):
            items = tuple(self.expr(a, allow_string=True) for a in call.args)
            return [ir.Print(items, call.span)]
        if name == "ABORT":  # robolang extension: end the run with a message (exit 3)
            items = tuple(self.expr(a, allow_string=True) for a in call.args)
            return [ir.Abort(items, call.span)]
        if name == "SPEED":
            if self.arity(call):
                return [ir.Effect("speed", (self.expr(call.args[0]),), call.span)]
            return []
        if name == "GUIDE":
            if not self.arity(call):
                return []
            sel = self.selection(call.args[0])
            values = tuple(ir.Const(float(j), t.TRUTH, str(j), call.args[0].span) for j in sel.joints)
            if sel.gripper:
                values += (ir.Const("GRIPPER", t.STRING, "", call.args[0].span),)
            return [ir.Effect("guide", values, call.span)]
        if name in ROUTINES:
            self.error(
                "E414",
                f"{name}(…) computes a value; a statement cannot throw it away",
                call.span,
                hint=f"keep it: x = {name}(…);",
            )
            return []
        if self.lookup(key) is not None:
            self.error("E414", f"'{call.name}' is a variable, not a routine", call.name_span)
            return []
        hint = self.did_you_mean(call.name, self.routine_names())
        self.error(
            "E202",
            f"unknown routine '{call.name}'",
            call.name_span,
            hint or f"define it: {call.name}: SUBR(…); … END;",
        )
        return []

    def arity(self, call: n.Call) -> bool:
        lo, hi = ROUTINES[call.name.upper()]
        if lo <= len(call.args) <= hi:
            return True
        comma = first_decimal_comma(call.args)
        if comma is not None:
            self.diagnostics.append(comma)
            return False
        want = str(lo) if lo == hi else f"{lo} to {hi}"
        self.error("E313", f"{call.name.upper()} takes {want} argument(s), got {len(call.args)}", call.span)
        return False

    def subr_args(self, sym: SubrSym, call: n.Call) -> tuple[ir.Expr, ...]:
        self.argument_count(sym.name, len(sym.params), len(call.args), call.span, (sym.span, "defined here"))
        return tuple(self.expr(a) for a in call.args)

    # ---- motion -----------------------------------------------------------------------

    def expr(self, node: n.Expr, allow_string: bool = True) -> ir.Expr:
        if isinstance(node, n.Number):
            if not math.isfinite(node.value):
                too_big = f"the number {node.text[:40]} is too large: the largest is about 1.8e308"
                return self.error("E106", too_big, node.span)
            return ir.Const(node.value, t.TRUTH, node.text, node.span)
        if isinstance(node, n.String):
            return ir.Const(node.value, t.STRING, "", node.span)
        if isinstance(node, n.Name):
            return self.name(node)
        if isinstance(node, n.Quoted):
            return self.error(
                "E607", "$NAME only names a routine for APPLY", node.span, hint="APPLY($ MONITOR, arguments)"
            )
        if isinstance(node, n.Aggregate):
            return self.aggregate(node)
        if isinstance(node, n.Call):
            return self.call(node)
        if isinstance(node, n.Unary):
            return self.unary(node)
        if isinstance(node, n.Binary):
            return self.binary(node)
        if isinstance(node, n.IfExpr):
            cond, then, else_ = self.expr(node.condition), self.expr(node.then), self.expr(node.else_)
            same = then.type if then.type == else_.type else t.DYNAMIC
            return ir.Conditional(cond, then, else_, same, node.span)
        raise AssertionError(f"unknown AML expression {node!r}")

    def unary(self, node: n.Unary) -> ir.Expr:
        operand = self.expr(node.operand)
        if node.op == "NOT":
            return ir.Apply("not", (operand,), t.TRUTH, node.span)
        if node.op == "+":
            return operand
        if isinstance(operand, ir.Const) and isinstance(operand.value, float):
            return ir.Const(-operand.value, operand.type, "-" + operand.label, node.span)
        return ir.Apply("aml.neg", (operand,), operand.type, node.span)

    def binary(self, node: n.Binary) -> ir.Expr:
        left, right = self.expr(node.left), self.expr(node.right)
        if node.op in ("AND", "OR"):
            return ir.Apply(node.op.lower(), (left, right), t.TRUTH, node.span)
        if node.op in _RELATION:
            return ir.Apply(_RELATION[node.op], (left, right), t.TRUTH, node.span)
        scalar = left.type == t.TRUTH and right.type == t.TRUTH
        return ir.Apply(_ARITH[node.op], (left, right), t.TRUTH if scalar else t.DYNAMIC, node.span)

    def name(self, node: n.Name) -> ir.Expr:
        key = node.name.lower()
        sym = self.lookup(key)
        if sym is not None:
            return sym.ref(node.span)
        if key in self.subrs:
            sub = self.subrs[key]
            if sub.params:
                return self.error("E313", f"'{sub.name}' needs arguments: {sub.name}(…)", node.span)
            return ir.CallValue(sub.uid, sub.name, (), t.DYNAMIC, node.span)
        if key in SENSORS:  # a sensor's name is a value, so MONITOR's arguments can be built (APPLY)
            return ir.Const(SENSORS[key].name, t.STRING, "sensor", node.span)
        if key in GRIPPER_NAMES or key in ARM_NAMES:
            return self.error(
                "E608",
                f"'{node.name}' names the gripper or the arm; it is not a value here",
                node.span,
                hint="use it as a MOVE or QPOSITION argument",
            )
        if node.name.upper() in KEYWORDS:
            return self.error("E124", "a reserved word cannot be used as a name", node.span)
        return self._unknown(node.name, node.span)

    def aggregate(self, node: n.Aggregate) -> ir.Expr:
        # A frame: <position, EULERROT(<a, b, c>)> with the position in inches.
        if (
            len(node.items) == 2
            and isinstance(node.items[1], n.Call)
            and node.items[1].name.upper() == "EULERROT"
        ):
            pos = self.expr(node.items[0])
            rot = self.expr(node.items[1])
            if isinstance(node.items[0], n.Aggregate) and len(node.items[0].items) != 3:
                self.error("E605", "a frame's position has three coordinates <x, y, z>", node.items[0].span)
            inches = ir.Const(INCH, t.ScalarType(LENGTH), "inches", node.items[0].span)
            position = ir.Apply("aml.vector", (pos, inches), t.VectorType(LENGTH), node.items[0].span)
            return ir.Apply("frame", (rot, position), t.FRAME, node.span)
        items = tuple(self.expr(i) for i in node.items)
        return ir.Aggregate(items, t.AggregateType(len(items)), node.span)

    def call(self, node: n.Call) -> ir.Expr:
        """A routine, SUBR or element access ``A(i)`` in an expression."""
        return routines.call(self, node)

    def selection(self, node: n.Expr) -> Selection:
        """A joint selector: a joint number, a joint or gripper name, ARM, or an aggregate of them."""
        return motion.selection(self, node)


def check_program(
    program: n.Program,
    robot: str,
    files: Sequence[str] = (),
    strict: bool = False,
    predeclared: Sequence[str] = (),
) -> AmlCheckResult:
    """Check a parsed AML program for ``robot``; ``predeclared``: the workcell's named frames."""
    return AmlChecker(JointInfo.of(robot), strict, predeclared).check(program, files)
