"""Prints IR readably (``robolang check --ir``): one statement per line, indented, with its position."""

from __future__ import annotations

from collections.abc import Sequence

from robolang.ir import nodes as ir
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
        if isinstance(s, ir.Declare):
            bounds = ""
            if s.bounds:
                bounds = "[" + ", ".join(f"{expr_text(a)}:{expr_text(b)}" for a, b in s.bounds) + "]"
            self.line(depth, f"declare {s.var.name}#{s.var.uid}{bounds}: {s.var.type}", s.span)
        elif isinstance(s, ir.Assign):
            target = expr_text(s.target)
            self.line(depth, f"assign {target}: {s.target.type} ← {expr_text(s.value)}", s.span)
        elif isinstance(s, ir.Block):
            self.line(depth, "block" + (f' "{s.name}"' if s.name else ""), s.span)
            self.body(s.body, depth + 1)
        elif isinstance(s, ir.If):
            self.line(depth, f"if {expr_text(s.condition)}", s.span)
            self.line(depth + 1, "then")
            self.body(s.then, depth + 2)
            if s.else_:
                self.line(depth + 1, "else")
                self.body(s.else_, depth + 2)
        elif isinstance(s, ir.While):
            self.line(depth, f"while {expr_text(s.condition)}", s.span)
            self.body(s.body, depth + 1)
        elif isinstance(s, ir.DoUntil):
            self.line(depth, "do", s.span)
            self.body(s.body, depth + 1)
            self.line(depth, f"until {expr_text(s.condition)}")
        elif isinstance(s, ir.For):
            self.line(
                depth,
                f"for {s.var.name} ← {expr_text(s.start)} step {expr_text(s.step)} until "
                f"{expr_text(s.until)}",
                s.span,
            )
            self.body(s.body, depth + 1)
        elif isinstance(s, ir.Case):
            self.line(depth, f"case {expr_text(s.selector)}", s.span)
            for arm in s.arms:
                self.line(depth + 1, "[" + ", ".join(map(str, arm.labels)) + "]")
                self.body(arm.body, depth + 2)
        elif isinstance(s, ir.Cobegin):
            self.line(depth, "cobegin", s.span)
            for i, branch in enumerate(s.branches, 1):
                self.line(depth + 1, f"branch {i}")
                self.body(branch, depth + 2)
        elif isinstance(s, ir.MoveStmt):
            self.move(s.move, depth)
        elif isinstance(s, ir.Hand):
            width = f" to {expr_text(s.width)}" if s.width is not None else ""
            guards = "".join(f" (stop when {expr_text(g)} trips)" for g in s.guards)
            self.line(depth, f"{s.op} {s.hand.name}{width}{guards}", s.span)
        elif isinstance(s, ir.Center):
            self.line(depth, f"center {s.arm.name}", s.span)
        elif isinstance(s, ir.Stop):
            self.line(depth, "stop" + (f" {s.arm.name}" if s.arm else ""), s.span)
        elif isinstance(s, ir.Affix):
            at = f" at {expr_text(s.at)}" if s.at is not None else ""
            mode = "rigidly" if s.rigid else "nonrigidly"
            self.line(depth, f"affix {expr_text(s.child)} to {expr_text(s.parent)}{at} {mode}", s.span)
        elif isinstance(s, ir.Unfix):
            self.line(depth, f"unfix {expr_text(s.child)} from {expr_text(s.parent)}", s.span)
        elif isinstance(s, ir.ArmMonitor):
            self.monitor(s.monitor, depth, "")
        elif isinstance(s, ir.Enable | ir.Disable):
            word = "enable" if isinstance(s, ir.Enable) else "disable"
            self.line(depth, f"{word} {s.label} (#{s.monitor})", s.span)
        elif isinstance(s, ir.Signal | ir.Wait | ir.Pause):
            word = type(s).__name__.lower()
            value = s.duration if isinstance(s, ir.Pause) else s.event
            self.line(depth, f"{word} {expr_text(value)}", s.span)
        elif isinstance(s, ir.Abort | ir.Print | ir.Prompt):
            word = type(s).__name__.lower()
            self.line(depth, f"{word}({', '.join(expr_text(i) for i in s.items)})", s.span)
        elif isinstance(s, ir.CallProc):
            self.line(depth, f"call {s.name}#{s.proc}({', '.join(expr_text(a) for a in s.args)})", s.span)
        elif isinstance(s, ir.Effect):
            self.line(depth, f"{s.fn}({', '.join(expr_text(a) for a in s.args)})", s.span)
        elif isinstance(s, ir.Return):
            self.line(depth, "return" + (f" {expr_text(s.value)}" if s.value is not None else ""), s.span)
        else:
            raise AssertionError(f"unknown IR statement {s!r}")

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
        if m.directly:
            self.line(d, "directly")
        if m.duration is not None:
            self.line(d, f"duration {m.duration.relation.replace('_', ' ')} {expr_text(m.duration.value)}")
        if m.speed_factor is not None:
            self.line(d, f"speed_factor {expr_text(m.speed_factor)}")
        if m.force_frame is not None:
            self.line(d, f"force_frame {expr_text(m.force_frame)} in {m.force_frame_mode}")
        for f in m.forces:
            self.line(d, f"{f.kind}({expr_text(f.axis)}) = {expr_text(f.value)}")
        if m.stiffness:
            self.line(d, "stiffness " + ", ".join(expr_text(k) for k in m.stiffness))
        if m.config:
            self.line(d, "config " + ", ".join(m.config))
        if m.path != "joint":
            self.line(d, f"path {m.path}")
        if m.profile is not None:
            p = m.profile
            self.line(
                d,
                f"profile speed {expr_text(p.speed)} accel {expr_text(p.acceleration)} "
                f"decel {expr_text(p.deceleration)}",
            )
        for g in m.guards:
            self.line(d, f"stop when {expr_text(g)} trips")
        for mon in m.monitors:
            self.monitor(mon, d, "")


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
