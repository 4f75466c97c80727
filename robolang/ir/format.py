"""Prints IR readably (``robolang check --ir``): one statement per line, indented, with its position."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, TypeVar

from robolang.ir import nodes as ir
from robolang.registry import Registrar
from robolang.source import Span


def _num(value: float) -> str:
    return f"{value:.12g}"


def expr_text(e: ir.Expr) -> str:
    """An expression as text; operations keep the name the checker resolved (``pose_mul_pose``…)."""
    if isinstance(e, ir.Const):
        if isinstance(e.value, str):
            return '"' + e.value.replace('"', '""') + '"'
        if e.label and not e.label[0].isdigit() and e.label.lstrip("-")[:1].isalpha():
            return e.label
        return _num(e.value)
    if isinstance(e, ir.Global | ir.Device):
        return e.name
    if isinstance(e, ir.Var):
        return e.name
    if isinstance(e, ir.Element):
        return f"{e.array.name}[{', '.join(expr_text(i) for i in e.indices)}]"
    if isinstance(e, ir.CurrentLocation):
        return "⊗"
    if isinstance(e, ir.Apply):
        return f"{e.fn}({', '.join(expr_text(a) for a in e.args)})"
    if isinstance(e, ir.CallValue):
        return f"call {e.name}#{e.proc}({', '.join(expr_text(a) for a in e.args)})"
    if isinstance(e, ir.Aggregate):
        return "<" + ", ".join(expr_text(a) for a in e.items) + ">"
    if isinstance(e, ir.Conditional):
        return f"(if {expr_text(e.condition)} then {expr_text(e.then)} else {expr_text(e.else_)})"
    raise AssertionError(f"unknown IR expression {e!r}")


def _at(span: Span) -> str:
    return f"  @{span.file}:{span.line}:{span.column}"


class _Printer:
    def __init__(self) -> None:
        self.lines: list[str] = []

    def line(self, depth: int, text: str, span: Span | None = None) -> None:
        self.lines.append("  " * depth + text + (_at(span) if span is not None else ""))

    def body(self, stmts: Sequence[ir.Stmt], depth: int) -> None:
        for s in stmts:
            self.stmt(s, depth)

    def monitor(self, m: ir.Monitor, depth: int, where: str) -> None:
        label = f" {m.label}:" if m.label else ""
        deferred = " deferred" if m.deferred else ""
        self.line(depth, f"monitor #{m.uid}{label}{deferred} {where}on {expr_text(m.condition)} do", m.span)
        self.body(m.action, depth + 1)

    def stmt(self, s: ir.Stmt, depth: int) -> None:
        printer = STATEMENTS.get(type(s))
        if printer is None:
            raise AssertionError(f"unknown IR statement {s!r}")
        printer(self, s, depth)

    def move(self, m: ir.Move, depth: int) -> None:
        self.line(depth, f"move {expr_text(m.subject)}", m.span)
        d = depth + 1
        if isinstance(m.target, ir.FrameTarget):
            self.line(d, f"to {expr_text(m.target.pose)}")
        else:
            kind = "by" if m.target.relative else "to"
            pairs = ", ".join(
                f"j{j}={expr_text(v)}" for j, v in zip(m.target.joints, m.target.values, strict=True)
            )
            self.line(d, f"joints {kind} {pairs}")
        for v in m.via:
            extra = ""
            if v.duration is not None:
                extra += f" duration {expr_text(v.duration)}"
            if v.velocity is not None:
                extra += f" velocity {expr_text(v.velocity)}"
            self.line(d, f"via {expr_text(v.pose)}{extra}")
        for word, dep in (("departure", m.departure), ("approach", m.approach)):
            if dep is not None:
                self.line(d, f"{word} {dep.kind} {expr_text(dep.value)}")
        for text in _move_clauses(m):
            self.line(d, text)
        for g in m.guards:
            self.line(d, f"stop when {expr_text(g)} trips")
        for mon in m.monitors:
            self.monitor(mon, d, "")


def _move_clauses(m: ir.Move) -> list[str]:
    """A MOVE's clauses after its via points and approach/departure, one line each."""
    out = ["directly"] if m.directly else []
    if m.duration is not None:
        out.append(f"duration {m.duration.relation.replace('_', ' ')} {expr_text(m.duration.value)}")
    if m.speed_factor is not None:
        out.append(f"speed_factor {expr_text(m.speed_factor)}")
    if m.force_frame is not None:
        out.append(f"force_frame {expr_text(m.force_frame)} in {m.force_frame_mode}")
    out.extend(f"{f.kind}({expr_text(f.axis)}) = {expr_text(f.value)}" for f in m.forces)
    if m.stiffness:
        out.append("stiffness " + ", ".join(expr_text(k) for k in m.stiffness))
    if m.config:
        out.append("config " + ", ".join(m.config))
    if m.path != "joint":
        out.append(f"path {m.path}")
    if m.profile is not None:
        p = m.profile
        out.append(f"profile speed {expr_text(p.speed)} accel {expr_text(p.acceleration)} "
                   f"decel {expr_text(p.deceleration)}")
    return out


_Print = Callable[[_Printer, Any, int], None]
#: How each IR statement class is printed (a test checks every class of ``ir.Stmt`` is here).
STATEMENTS: dict[type, _Print] = {}


_prints = Registrar(STATEMENTS, "printers")
_S = TypeVar("_S", bound=ir.Stmt)


def _one_line(cls: type[_S], text: Callable[[_S], str]) -> None:
    """Statements of class ``cls`` print as one line: ``text`` of the statement, and its position."""
    _prints(cls)(lambda p, s, depth: p.line(depth, text(s), s.span))


def _args(items: Sequence[ir.Expr]) -> str:
    return ", ".join(expr_text(a) for a in items)


@_prints(ir.Declare)
def _declare(p: _Printer, s: ir.Declare, depth: int) -> None:
    bounds = ""
    if s.bounds:
        bounds = "[" + ", ".join(f"{expr_text(a)}:{expr_text(b)}" for a, b in s.bounds) + "]"
    p.line(depth, f"declare {s.var.name}#{s.var.uid}{bounds}: {s.var.type}", s.span)


@_prints(ir.Block)
def _block(p: _Printer, s: ir.Block, depth: int) -> None:
    p.line(depth, "block" + (f' "{s.name}"' if s.name else ""), s.span)
    p.body(s.body, depth + 1)


@_prints(ir.If)
def _if(p: _Printer, s: ir.If, depth: int) -> None:
    p.line(depth, f"if {expr_text(s.condition)}", s.span)
    p.line(depth + 1, "then")
    p.body(s.then, depth + 2)
    if s.else_:
        p.line(depth + 1, "else")
        p.body(s.else_, depth + 2)


@_prints(ir.While)
def _while(p: _Printer, s: ir.While, depth: int) -> None:
    p.line(depth, f"while {expr_text(s.condition)}", s.span)
    p.body(s.body, depth + 1)


@_prints(ir.DoUntil)
def _do_until(p: _Printer, s: ir.DoUntil, depth: int) -> None:
    p.line(depth, "do", s.span)
    p.body(s.body, depth + 1)
    p.line(depth, f"until {expr_text(s.condition)}")


@_prints(ir.For)
def _for(p: _Printer, s: ir.For, depth: int) -> None:
    p.line(depth, f"for {s.var.name} ← {expr_text(s.start)} step {expr_text(s.step)} until "
           f"{expr_text(s.until)}", s.span)
    p.body(s.body, depth + 1)


@_prints(ir.Case)
def _case(p: _Printer, s: ir.Case, depth: int) -> None:
    p.line(depth, f"case {expr_text(s.selector)}", s.span)
    for arm in s.arms:
        p.line(depth + 1, "[" + ", ".join(map(str, arm.labels)) + "]")
        p.body(arm.body, depth + 2)


@_prints(ir.Cobegin)
def _cobegin(p: _Printer, s: ir.Cobegin, depth: int) -> None:
    p.line(depth, "cobegin", s.span)
    for i, branch in enumerate(s.branches, 1):
        p.line(depth + 1, f"branch {i}")
        p.body(branch, depth + 2)


@_prints(ir.MoveStmt)
def _move(p: _Printer, s: ir.MoveStmt, depth: int) -> None:
    p.move(s.move, depth)


@_prints(ir.Hand)
def _hand(p: _Printer, s: ir.Hand, depth: int) -> None:
    width = f" to {expr_text(s.width)}" if s.width is not None else ""
    guards = "".join(f" (stop when {expr_text(g)} trips)" for g in s.guards)
    p.line(depth, f"{s.op} {s.hand.name}{width}{guards}", s.span)


@_prints(ir.Affix)
def _affix(p: _Printer, s: ir.Affix, depth: int) -> None:
    at = f" at {expr_text(s.at)}" if s.at is not None else ""
    mode = "rigidly" if s.rigid else "nonrigidly"
    p.line(depth, f"affix {expr_text(s.child)} to {expr_text(s.parent)}{at} {mode}", s.span)


@_prints(ir.ArmMonitor)
def _arm_monitor(p: _Printer, s: ir.ArmMonitor, depth: int) -> None:
    p.monitor(s.monitor, depth, "")


@_prints(ir.Enable, ir.Disable)
def _enable(p: _Printer, s: ir.Enable | ir.Disable, depth: int) -> None:
    word = "enable" if isinstance(s, ir.Enable) else "disable"
    p.line(depth, f"{word} {s.label} (#{s.monitor})", s.span)


@_prints(ir.Signal, ir.Wait, ir.Pause)
def _event(p: _Printer, s: ir.Signal | ir.Wait | ir.Pause, depth: int) -> None:
    value = s.duration if isinstance(s, ir.Pause) else s.event
    p.line(depth, f"{type(s).__name__.lower()} {expr_text(value)}", s.span)


@_prints(ir.Abort, ir.Print, ir.Prompt)
def _output(p: _Printer, s: ir.Abort | ir.Print | ir.Prompt, depth: int) -> None:
    p.line(depth, f"{type(s).__name__.lower()}({_args(s.items)})", s.span)


_one_line(ir.Assign, lambda s: f"assign {expr_text(s.target)}: {s.target.type} ← {expr_text(s.value)}")
_one_line(ir.Center, lambda s: f"center {s.arm.name}")
_one_line(ir.Stop, lambda s: "stop" + (f" {s.arm.name}" if s.arm else ""))
_one_line(ir.Unfix, lambda s: f"unfix {expr_text(s.child)} from {expr_text(s.parent)}")
_one_line(ir.CallProc, lambda s: f"call {s.name}#{s.proc}({_args(s.args)})")
_one_line(ir.Effect, lambda s: f"{s.fn}({_args(s.args)})")
_one_line(ir.Return, lambda s: "return" + (f" {expr_text(s.value)}" if s.value is not None else ""))


def format_program(program: ir.Program) -> str:
    """The whole program as indented text."""
    p = _Printer()
    p.line(0, f"program ({program.dialect}) from {', '.join(program.files) or '<input>'}")
    for proc in program.procedures:
        params = ", ".join(
            f"{'REFERENCE ' if q.by_reference else ''}{q.var.name}: {q.var.type}" for q in proc.params
        )
        result = f" → {proc.result}" if proc.result is not None else ""
        p.line(1, f"procedure {proc.name} #{proc.uid}({params}){result}", proc.span)
        p.body(proc.body, 2)
    p.line(1, "main")
    p.body(program.body, 2)
    return "\n".join(p.lines) + "\n"
