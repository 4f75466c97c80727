"""The AML checker: names, arity, joint numbers and literal shapes; turns AML nodes into the IR.

AML is dynamically typed, so most values get the IR's dynamic type and arithmetic becomes
``aml.*`` operations that work element-wise on aggregates at run time. What can be known
statically is checked here: names (with "did you mean"), the arity of routines and SUBRs, joint
numbers and names against the robot, the shapes of literal goals, sensor names, and frames
written ``<<x, y, z>, EULERROT(<a, b, c>)>``. Joint values become SI in the IR (inches and
degrees are multiplied out per joint), so the executor sees the same motions as for AL.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

from robolang.al.check import Scope, VarSym, decimal_comma, first_decimal_comma
from robolang.aml import nodes as n
from robolang.aml.parser import KEYWORDS
from robolang.aml.prelude import (
    ARM_NAMES,
    DEG,
    GRIPPER_NAMES,
    ROUTINES,
    RS1_JOINT_NAMES,
    SENSORS,
    STATEMENT_ROUTINES,
)
from robolang.diagnostics import Diagnostic, Severity
from robolang.frontend import Reporter, did_you_mean, with_article
from robolang.ir import nodes as ir, types as t
from robolang.source import NO_SPAN, Span
from robolang.units import INCH, LENGTH


@dataclass(frozen=True, slots=True)
class JointInfo:
    """What the checker needs to know about the robot: joint kinds and the model's name."""

    robot: str
    prismatic: tuple[bool, ...]

    @property
    def dof(self) -> int:
        """Number of arm joints (the gripper is extra)."""
        return len(self.prismatic)

    @staticmethod
    def of(robot_name: str) -> JointInfo:
        """Read the joint kinds of a model from the robot library."""
        from robolang.kinematics.dh import JointType
        from robolang.kinematics.robot import robot

        arm = robot(robot_name)
        return JointInfo(arm.name, tuple(j.joint_type is JointType.PRISMATIC for j in arm.joints))


@dataclass
class SubrSym:
    """A SUBR: its parameters."""

    name: str
    uid: int
    params: tuple[str, ...]
    span: Span


@dataclass(frozen=True, slots=True)
class AmlCheckResult:
    """The IR (None when there are errors) and the diagnostics."""

    program: ir.Program | None
    diagnostics: tuple[Diagnostic, ...]


@dataclass
class _Selection:
    """A checked joint selector: arm joints (1-based), or the gripper, or the whole arm."""

    joints: tuple[int, ...] = ()
    gripper: bool = False
    arm: bool = False
    spans: tuple[Span, ...] = field(default=())


_ARITH = {"+": "aml.add", "-": "aml.sub", "*": "aml.mul", "/": "aml.div"}
_RELATION = {"=": "aml.eq", "<>": "aml.ne", "<": "aml.lt", ">": "aml.gt", "<=": "aml.le", ">=": "aml.ge"}


def _arm(span: Span) -> ir.Device:
    return ir.Device("barm", "arm", t.FRAME, span)


class AmlChecker(Reporter):
    """Checks one AML program against one robot (see the module doc)."""

    def __init__(self, joints: JointInfo, strict: bool = False, predeclared: Sequence[str] = ()) -> None:
        self.info = joints
        self.strict = strict
        super().__init__()
        self._uids = itertools.count(1)
        self.globals = Scope("program")
        for name in predeclared:  # the workcell's named frames, set by the cell
            self.globals.names[name.lower()] = VarSym(
                name, next(self._uids), t.FRAME, Span("<cell>", 0, 0, 0, 0))
        self.locals: list[Scope] = []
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

    def _did_you_mean(self, word: str, candidates: Sequence[str]) -> str | None:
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
        hint = self._did_you_mean(name, self._known_names())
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
        implicit = tuple(ir.Declare(v.ref(v.span), (), v.span) for v in self.globals.implicit)
        result = ir.Program(
            "aml",
            implicit + tuple(self.static_inits) + body,
            tuple(sorted(self.procedures, key=lambda p: p.uid)),
            tuple(files),
            program.span,
        )
        ok = not any(d.severity is Severity.ERROR for d in self.diagnostics)
        return AmlCheckResult(result if ok else None, tuple(self.diagnostics))

    def check_increment(self, program: n.Program) -> tuple[tuple[ir.Stmt, ...], tuple[ir.Procedure, ...]]:
        """Check one more input of a REPL session (set ``session`` first): statements and SUBRs.

        Globals and SUBRs of earlier inputs stay known; defining one again replaces it. The
        caller discards this checker (keeping a copy made before) when an error was reported.
        """
        self._fresh = set()
        n_implicit, n_procs = len(self.globals.implicit), len(self.procedures)
        n_static = len(self.static_inits)
        body = self._statements_and_subrs(program.body)
        implicit = tuple(ir.Declare(v.ref(v.span), (), v.span) for v in self.globals.implicit[n_implicit:])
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
            item_of = self.lookup(stmt.target.name.lower())
            if item_of is None:
                self._unknown(stmt.target.name, stmt.target.span)
                return []
            indices = tuple(self.expr(i) for i in stmt.indices)
            value = self.expr(stmt.value)
            element = ir.Element(item_of.ref(stmt.target.span), indices, t.DYNAMIC, stmt.target.span)
            return [ir.Assign(element, value, stmt.span)]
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
            if self.current is None:
                self.error("E413", "RETURN outside a SUBR", stmt.span)
                return []
            returned = self.expr(stmt.value) if stmt.value is not None else None
            return [ir.Return(returned, stmt.span)]
        if isinstance(stmt, n.Empty):
            return []
        raise AssertionError(f"unknown AML statement {stmt!r}")

    def subr(self, stmt: n.Subr) -> list[ir.Stmt]:
        sym = self.subrs.get(stmt.name.key)
        if sym is None or sym.span != stmt.name.span:
            return []
        scope = Scope("procedure")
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
            return [ir.CallProc(sym.uid, sym.name, self._subr_args(sym, call), call.span)]
        if name in ("MOVE", "DMOVE"):
            return self.move(call, relative=name == "DMOVE")
        if name in ("PRINT", "DISPLAY"):
            items = tuple(self.expr(a, allow_string=True) for a in call.args)
            return [ir.Print(items, call.span)]
        if name == "ABORT":  # robolang extension: end the run with a message (exit 3)
            items = tuple(self.expr(a, allow_string=True) for a in call.args)
            return [ir.Abort(items, call.span)]
        if name == "SPEED":
            if self._arity(call):
                return [ir.Effect("speed", (self.expr(call.args[0]),), call.span)]
            return []
        if name == "GUIDE":
            if not self._arity(call):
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
        hint = self._did_you_mean(call.name, [*self.subrs, *(r.lower() for r in ROUTINES)])
        self.error(
            "E202",
            f"unknown routine '{call.name}'",
            call.name_span,
            hint or f"define it: {call.name}: SUBR(…); … END;",
        )
        return []

    def _arity(self, call: n.Call) -> bool:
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

    def _subr_args(self, sym: SubrSym, call: n.Call) -> tuple[ir.Expr, ...]:
        if len(call.args) != len(sym.params):
            self.error(
                "E313",
                f"'{sym.name}' takes {len(sym.params)} argument(s), got {len(call.args)}",
                call.span,
                notes=((sym.span, "defined here"),),
            )
        return tuple(self.expr(a) for a in call.args)

    # ---- motion -----------------------------------------------------------------------
    def selection(self, node: n.Expr) -> _Selection:
        """A joint selector: a joint number, a joint or gripper name, ARM, or an aggregate of them."""
        items = node.items if isinstance(node, n.Aggregate) else (node,)
        sel = _Selection()
        joints: list[int] = []
        for item in items:
            if isinstance(item, n.Number):
                if not item.value.is_integer() or not 1 <= item.value <= self.info.dof:
                    self.error(
                        "E601",
                        f"the {self.info.robot} has joints 1 to {self.info.dof}, not {item.text}",
                        item.span,
                        hint="the gripper is GRIPPER (or PINZA)",
                    )
                    continue
                joints.append(int(item.value))
            elif isinstance(item, n.Name) and item.name.lower() in GRIPPER_NAMES:
                sel.gripper = True
            elif (
                isinstance(item, n.Name)
                and item.name.lower() in ARM_NAMES
                and not isinstance(node, n.Aggregate)
            ):
                sel.arm = True
            elif (
                isinstance(item, n.Name) and self.info.robot == "rs1" and item.name.lower() in RS1_JOINT_NAMES
            ):
                joints.append(RS1_JOINT_NAMES[item.name.lower()])
            elif isinstance(item, n.Name) and item.name.upper().startswith("J") and item.name[1:].isdigit():
                number = int(item.name[1:])
                if 1 <= number <= self.info.dof:
                    joints.append(number)
                else:
                    self.error("E601", f"the {self.info.robot} has joints J1 to J{self.info.dof}", item.span)
            else:
                self.error(
                    "E602",
                    "a joint selector is a joint number, a joint name, GRIPPER, ARM, or an "
                    "aggregate of joint numbers",
                    getattr(item, "span", NO_SPAN),
                    hint="for example MOVE(<1, 4>, <10, 20>) or MOVE(GRIPPER, 2.5)",
                )
        if len(set(joints)) != len(joints):
            self.error("E602", "a joint appears twice in the selector", node.span)
        sel.joints = tuple(joints)
        if isinstance(node, n.Aggregate) and not node.items:
            self.error("E602", "the joint selector is empty", node.span, hint="name at least one joint: <1>")
        if sel.gripper and joints:
            self.error(
                "E602",
                "move the gripper in its own MOVE",
                node.span,
                hint="MOVE(GRIPPER, opening); then MOVE(joints, goals)",
            )
        return sel

    def move(self, call: n.Call, relative: bool) -> list[ir.Stmt]:
        if not self._arity(call):
            return []
        name = call.name.upper()
        errors_before = sum(d.is_error for d in self.diagnostics)
        sel = self.selection(call.args[0])
        if sum(d.is_error for d in self.diagnostics) > errors_before:
            return []  # one mistake in the selector: no second error about the goals
        goal_node = call.args[1]
        third = call.args[2] if len(call.args) > 2 else None
        guards: tuple[ir.Expr, ...] = ()
        profile: ir.MotionProfile | None = None
        if third is not None:
            items3 = [self.expr(i) for i in third.items] if isinstance(third, n.Aggregate) else []
            if len(items3) == 3 and not any(self._monitor_like(v) for v in items3):
                s, a, d = items3
                profile = ir.MotionProfile(s, a, d, third.span)
                if sel.gripper:
                    self.error(
                        "E604",
                        "the gripper takes no speed profile",
                        third.span,
                        hint="give the profile to a MOVE of arm joints",
                    )
                    return []
            elif isinstance(third, n.Number):
                comma = decimal_comma(goal_node, third)
                if comma is not None:
                    self.diagnostics.append(comma)
                else:
                    self.error(
                        "E604",
                        f"the third argument of {name} is <speed, acceleration, deceleration> or a monitor",
                        third.span,
                    )
                return []
            else:
                items = third.items if isinstance(third, n.Aggregate) else (third,)
                guards = tuple(items3) if items3 else tuple(self.expr(i) for i in items)
                for g, node in zip(guards, items, strict=True):
                    if not isinstance(g.type, t.MonitorType | t.DynamicType | t.ErrorType):
                        self.error(
                            "E604",
                            f"{name} stops on monitors; this is {with_article(str(g.type))}",
                            node.span,
                            hint="make one with MONITOR(<sensors>, type, low, high)",
                        )
        if sel.arm:
            if relative:
                self.error(
                    "E603",
                    "DMOVE moves joints; move the arm relative to where it is with "
                    "MOVE(ARM, DOT(WHERE(ARM), offset))",
                    call.args[0].span,
                )
                return []
            goal = self.expr(goal_node)
            if not isinstance(goal.type, t.FrameType | t.TransType | t.DynamicType | t.ErrorType):
                self.error(
                    "E603",
                    f"MOVE(ARM, …) needs a frame, not {with_article(str(goal.type))}",
                    goal_node.span,
                    hint="a frame is <<x, y, z>, EULERROT(<a, b, c>)>",
                )
            move = ir.Move(
                _arm(call.span),
                ir.FrameTarget(goal, goal_node.span),
                guards=guards,
                profile=profile,
                span=call.span,
            )
            return [ir.MoveStmt(move, call.span)]
        if sel.gripper:
            width = self._goal_values(goal_node, 1, call)
            if not width:
                return []
            value = ir.Apply(
                "mul",
                (width[0], ir.Const(INCH, t.ScalarType(LENGTH), "inches", width[0].span)),
                t.ScalarType(LENGTH),
                goal_node.span,
            )
            hand = ir.Device("bhand", "hand", t.ScalarType(LENGTH), call.span)
            return [ir.Hand("move_by" if relative else "move", hand, value, guards, call.span)]
        if not sel.joints:
            return []
        prelude: list[ir.Stmt] = []
        raw = self._goal_values(goal_node, len(sel.joints), call, prelude)
        if not raw:
            return []
        values = []
        for j, v in zip(sel.joints, raw, strict=True):
            prismatic = self.info.prismatic[j - 1]
            unit = ir.Const(INCH if prismatic else DEG, t.TRUTH, "inches" if prismatic else "deg", v.span)
            values.append(ir.Apply("mul", (v, unit), t.TRUTH, v.span))
        target = ir.JointTarget(sel.joints, tuple(values), relative, call.span)
        move = ir.Move(_arm(call.span), target, guards=guards, profile=profile, span=call.span)
        return [*prelude, ir.MoveStmt(move, call.span)]

    def _monitor_like(self, value: ir.Expr) -> bool:
        """A monitor, or a variable that has been given one."""
        return isinstance(value.type, t.MonitorType) or (
            isinstance(value, ir.Var) and value.uid in self.monitor_vars
        )

    def _goal_values(
        self, node: n.Expr, count: int, call: n.Call, prelude: list[ir.Stmt] | None = None
    ) -> list[ir.Expr]:
        """The goal of each selected joint (AML units): items of a literal, or of a value at run time.

        A computed goal is evaluated once, into a temporary variable (``prelude`` receives its
        declaration and assignment), and the joints take its items.
        """
        if isinstance(node, n.Aggregate):
            if len(node.items) != count:
                self.error(
                    "E605",
                    f"{call.name.upper()} selects {count} joint(s) but gives {len(node.items)} goal(s)",
                    node.span,
                )
                return []
            return [self.expr(i) for i in node.items]
        value = self.expr(node)
        if count == 1:
            return [value]
        if prelude is not None and not isinstance(value, ir.Var):
            owner = self.current.uid if self.current is not None else 0
            temp = ir.Var(
                f"goal@{node.span.line}:{node.span.column}", next(self._uids), t.DYNAMIC, owner, node.span
            )
            prelude += [ir.Declare(temp, (), node.span), ir.Assign(temp, value, node.span)]
            value = temp
        return [
            ir.Apply(
                "aml.item", (value, ir.Const(float(i), t.TRUTH, str(i), node.span)), t.DYNAMIC, node.span
            )
            for i in range(1, count + 1)
        ]

    # ---- expressions ------------------------------------------------------------------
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
            operand = self.expr(node.operand)
            if node.op == "NOT":
                return ir.Apply("not", (operand,), t.TRUTH, node.span)
            if node.op == "+":
                return operand
            if isinstance(operand, ir.Const) and isinstance(operand.value, float):
                return ir.Const(-operand.value, operand.type, "-" + operand.label, node.span)
            return ir.Apply("aml.neg", (operand,), operand.type, node.span)
        if isinstance(node, n.Binary):
            left, right = self.expr(node.left), self.expr(node.right)
            if node.op in ("AND", "OR"):
                return ir.Apply(node.op.lower(), (left, right), t.TRUTH, node.span)
            if node.op in _RELATION:
                return ir.Apply(_RELATION[node.op], (left, right), t.TRUTH, node.span)
            scalar = left.type == t.TRUTH and right.type == t.TRUTH
            return ir.Apply(_ARITH[node.op], (left, right), t.TRUTH if scalar else t.DYNAMIC, node.span)
        if isinstance(node, n.IfExpr):
            cond, then, else_ = self.expr(node.condition), self.expr(node.then), self.expr(node.else_)
            same = then.type if then.type == else_.type else t.DYNAMIC
            return ir.Conditional(cond, then, else_, same, node.span)
        raise AssertionError(f"unknown AML expression {node!r}")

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
        name = node.name.upper()
        key = node.name.lower()
        if key in self.subrs:
            sub = self.subrs[key]
            return ir.CallValue(sub.uid, sub.name, self._subr_args(sub, node), t.DYNAMIC, node.span)
        sym = self.lookup(key)
        if sym is not None:  # A(i): an element of an aggregate, 1-based
            indices = tuple(self.expr(a) for a in node.args)
            if not indices:
                return self.error("E308", f"'{node.name}()' needs an index: {node.name}(1)", node.span)
            return ir.Apply("aml.item", (sym.ref(node.name_span), *indices), t.DYNAMIC, node.span)
        if name not in ROUTINES:
            hint = self._did_you_mean(node.name, [*self.subrs, *(r.lower() for r in ROUTINES)])
            return self.error("E202", f"unknown routine '{node.name}'", node.name_span, hint)
        if name in STATEMENT_ROUTINES:
            return self.error("E414", f"{name}(…) is a statement; it has no value", node.span)
        if not self._arity(node):
            return ir.Const(0.0, t.ERROR, "", node.span)
        args = node.args
        if name == "EULERROT":
            if isinstance(args[0], n.Aggregate) and len(args[0].items) != 3:
                self.error(
                    "E605", "EULERROT takes three angles <about x, about y, about z> in degrees", args[0].span
                )
            return ir.Apply("aml.eulerrot", (self.expr(args[0]),), t.ROT, node.span)
        if name == "DOT":
            a, b = self.expr(args[0]), self.expr(args[1])
            poses = t.is_pose(a.type) and t.is_pose(b.type)
            return ir.Apply("aml.dot", (a, b), t.FRAME if poses else t.DYNAMIC, node.span)
        if name == "MONITOR":
            sensors = self.sensors(args[0])
            rest = tuple(self.expr(a) for a in args[1:])
            kind = rest[0]
            if isinstance(kind, ir.Const) and isinstance(kind.value, float) and kind.value not in (0.0, 1.0):
                self.error(
                    "E609",
                    "the type of a MONITOR is 1 (trip outside the range) or 0 (trip inside it)",
                    args[1].span,
                )
            return ir.Apply("aml.monitor", (sensors, *rest), t.MONITOR, node.span)
        if name == "QMONITOR":
            return ir.Apply("aml.qmonitor", (self.expr(args[0]),), t.TRUTH, node.span)
        if name in ("QPOSITION", "WHERE"):
            if name == "WHERE" and not args:
                return ir.Apply("aml.where", (), t.AggregateType(self.info.dof), node.span)
            sel = self.selection(args[0])
            if sel.arm:
                return ir.Apply("aml.where_frame", (), t.FRAME, node.span)
            selected: list[ir.Expr] = [ir.Const(float(j), t.TRUTH, str(j), args[0].span) for j in sel.joints]
            if sel.gripper:
                selected.append(ir.Const("GRIPPER", t.STRING, "", args[0].span))
            ty: t.Type = t.TRUTH if len(selected) == 1 else t.AggregateType(len(selected))
            return ir.Apply("aml.qposition", tuple(selected), ty, node.span)
        if name == "APPLY":
            target = args[0]
            if not isinstance(target, n.Quoted):
                return self.error(
                    "E607", "APPLY's first argument is a quoted routine name: $NAME", target.span
                )
            tkey = target.name.lower()
            if tkey not in self.subrs and target.name.upper() not in ROUTINES:
                return self.error(
                    "E202",
                    f"unknown routine '{target.name}'",
                    target.span,
                    self._did_you_mean(target.name, [*self.subrs, *(r.lower() for r in ROUTINES)]),
                )
            result: t.Type = t.MONITOR if target.name.upper() == "MONITOR" else t.DYNAMIC
            if target.name.upper() in STATEMENT_ROUTINES:
                return self.error(
                    "E414",
                    f"{target.name.upper()} is a statement; APPLY needs a routine with a value",
                    target.span,
                )
            routine = ir.Const(
                target.name.upper() if tkey not in self.subrs else self.subrs[tkey].name,
                t.STRING,
                "",
                target.span,
            )
            arguments = self.expr(args[1])
            if not isinstance(arguments.type, t.AggregateType | t.DynamicType | t.ErrorType):
                return self.error(
                    "E607",
                    "APPLY's second argument is an aggregate of the arguments",
                    args[1].span,
                    hint=f"APPLY($ {target.name}, <a, b>)",
                )
            if (
                tkey in self.subrs
                and isinstance(arguments, ir.Aggregate)
                and len(arguments.items) != len(self.subrs[tkey].params)
            ):
                sub = self.subrs[tkey]
                self.error(
                    "E313",
                    f"'{sub.name}' takes {len(sub.params)} argument(s), APPLY gives {len(arguments.items)}",
                    args[1].span,
                    notes=((sub.span, "defined here"),),
                )
            return ir.Apply("aml.apply", (routine, arguments), result, node.span)
        # plain numeric routines (angles in degrees, as everywhere in AML)
        values = tuple(self.expr(a) for a in args)
        return ir.Apply("aml." + name.lower(), values, t.DYNAMIC, node.span)

    def sensors(self, node: n.Expr) -> ir.Expr:
        items = node.items if isinstance(node, n.Aggregate) else (node,)
        names: list[ir.Expr] = []
        for item in items:
            if isinstance(item, n.Name) and item.name.lower() in SENSORS:
                names.append(ir.Const(SENSORS[item.name.lower()].name, t.STRING, "", item.span))
            elif isinstance(item, n.Name):
                hint = self._did_you_mean(item.name, list(SENSORS))
                self.error(
                    "E610",
                    f"unknown sensor '{item.name}'",
                    item.span,
                    hint or "sensors: " + ", ".join(s.name for s in SENSORS.values()),
                )
            else:
                self.error(
                    "E610",
                    "MONITOR's first argument names sensors: <SLP, SLR>",
                    getattr(item, "span", NO_SPAN),
                )
        return ir.Aggregate(tuple(names), t.AggregateType(len(names)), node.span)


def check_program(
    program: n.Program, robot: str, files: Sequence[str] = (), strict: bool = False,
    predeclared: Sequence[str] = (),
) -> AmlCheckResult:
    """Check a parsed AML program for ``robot``; ``predeclared``: the workcell's named frames."""
    return AmlChecker(JointInfo.of(robot), strict, predeclared).check(program, files)
