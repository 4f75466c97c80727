"""MOVE: subject and destination, VIA points, the WITH clauses, APPROACH/DEPARTURE and CONFIG."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from robolang.al import nodes as n
from robolang.al.check.builtins import check_axis
from robolang.al.check.devices import frame_var
from robolang.al.check.dims import a_kind, err_t, kind, unify
from robolang.al.check.dispatch import handles
from robolang.al.check.events import monitor
from robolang.al.check.symbols import DeviceSym
from robolang.al.prelude import CONFIG_WORDS
from robolang.checking import first_decimal_comma
from robolang.ir import nodes as ir, types as t
from robolang.registry import Registrar
from robolang.source import Span
from robolang.units import ANGULAR_STIFFNESS, DIMENSIONLESS, FORCE, LENGTH, STIFFNESS, TIME, TORQUE, VELOCITY

if TYPE_CHECKING:
    from robolang.al.check.checker import Checker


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
    via: list[ir.ViaPoint] = field(default_factory=list)
    forces: list[ir.ForceSpec] = field(default_factory=list)
    monitors: list[ir.Monitor] = field(default_factory=list)
    seen: dict[str, Span] = field(default_factory=dict)  # clause word → where it was first given


@handles(n.Move)
def _stmt_move(chk: Checker, stmt: n.Move) -> list[ir.Stmt]:
    named = chk.lookup(stmt.subject.name.lower()) if isinstance(stmt.subject, n.Name) else None
    is_hand = isinstance(named, DeviceSym) and named.info.kind == "hand"
    subject = None if is_hand else frame_var(chk, stmt.subject, "MOVE", allow_arm=True)
    if is_hand and isinstance(stmt.subject, n.Name):
        chk.error(
            "E401",
            f"a hand is not moved with MOVE: write OPEN {stmt.subject.name} TO width or "
            f"CLOSE {stmt.subject.name}",
            stmt.subject.span,
        )
    with chk.motion():
        move = _move(chk, stmt, subject)
    return [] if move is None else [ir.MoveStmt(move, stmt.span)]


def _move(chk: Checker, stmt: n.Move, subject: ir.Var | ir.Element | ir.Device | None) -> ir.Move | None:
    target = chk.expr(stmt.target)
    if not err_t(target.type) and not t.is_pose(target.type):
        chk.error(
            "E402",
            f"a MOVE destination must be a FRAME or TRANS, not {a_kind(target.type)}",
            stmt.target.span,
            hint="a location relative to here is ⊗ + vector, e.g. ⊗ - 1*Z*inches",
        )
    parts = _MoveParts()
    for clause in stmt.clauses:
        if isinstance(clause, n.Via):
            parts.via.extend(_via_point(chk, p) for p in clause.points)
        elif isinstance(clause, n.Directly):
            _once(chk, "DIRECTLY", clause.span, parts.seen)
            parts.directly = True
        elif isinstance(clause, n.OnClause):
            parts.monitors.append(monitor(chk, clause.condition, clause.action, None, False, clause.span))
        else:
            _with(chk, clause, parts)
    seen = parts.seen
    if parts.directly and ("APPROACH" in seen or "DEPARTURE" in seen):
        chk.error(
            "E408",
            "DIRECTLY means no approach or departure, but one is given",
            seen.get("APPROACH") or seen["DEPARTURE"],
        )
    if subject is None:
        return None
    _stop_distance_warning(chk, target, parts, stmt.span)
    return ir.Move(
        subject,
        ir.FrameTarget(target, stmt.target.span),
        tuple(parts.via),
        parts.approach,
        parts.departure,
        parts.directly,
        parts.duration,
        parts.speed_factor,
        parts.force_frame,
        parts.force_frame_mode,
        tuple(parts.forces),
        parts.stiffness,
        parts.config,
        parts.path,
        tuple(parts.monitors),
        span=stmt.span,
    )


def _once(chk: Checker, name: str, span: Span, seen: dict[str, Span]) -> bool:
    """E406 if the clause ``name`` was given before in this MOVE; else remember it."""
    if name in seen:
        chk.error("E406", f"{name} is given twice in one MOVE", span, notes=((seen[name], "first here"),))
        return False
    seen[name] = span
    return True


# ---- VIA points -------------------------------------------------------------------------
@dataclass
class _Where:
    """The WHERE items of one VIA point as they are collected."""

    duration: ir.Expr | None = None
    velocity: ir.Expr | None = None


def _via_point(chk: Checker, point: n.ViaPoint) -> ir.ViaPoint:
    pose = chk.expr(point.point)
    if not err_t(pose.type) and not t.is_pose(pose.type):
        chk.error("E402", f"a VIA point must be a FRAME or TRANS, not {a_kind(pose.type)}", point.point.span)
    where = _Where()
    for item in [i for w in point.where for i in _split_and(w)]:
        _where_item(chk, item, where)
    return ir.ViaPoint(pose, where.duration, where.velocity, point.span)


def _where_item(chk: Checker, item: n.Expr, where: _Where) -> None:
    if isinstance(item, n.Binary) and item.op == "=" and isinstance(item.left, n.Name):
        word = item.left.name.upper()
        if word == "DURATION" and where.duration is None:
            where.duration = chk.expect_scalar(item.right, TIME, "WHERE DURATION")
            return
        if word == "VELOCITY" and where.velocity is None:
            where.velocity = _velocity(chk, item.right)
            return
        if word in ("DURATION", "VELOCITY"):
            chk.error("E406", f"{word} is given twice for this VIA point", item.span)
            return
    chk.error("E403", "a WHERE item is DURATION = time or VELOCITY = vector", item.span)


def _velocity(chk: Checker, node: n.Expr) -> ir.Expr:
    velocity = chk.expr(node)
    if not err_t(velocity.type) and not (
        isinstance(velocity.type, t.VectorType) and unify(velocity.type.dim, VELOCITY)[0]
    ):
        chk.error(
            "E302",
            f"WHERE VELOCITY needs a velocity VECTOR (distance/time), not a {kind(velocity.type)}",
            node.span,
            hint="e.g. -2*zhat*inches/seconds",
        )
    return velocity


def _split_and(expr: n.Expr) -> list[n.Expr]:
    if isinstance(expr, n.Binary) and expr.op == "AND":
        return _split_and(expr.left) + _split_and(expr.right)
    return [expr]


# ---- WITH clauses -------------------------------------------------------------------------
@dataclass(frozen=True, slots=True)
class _Clause:
    """A ``WITH word = value[, more values]`` clause whose word is known."""

    clause: n.With
    first: n.Binary
    word: str
    rest: tuple[n.Expr, ...]

    @property
    def value(self) -> n.Expr:
        """The (first) value."""
        return self.first.right


_ClauseCheck = Callable[["Checker", _Clause, _MoveParts], None]

#: Clause word → its checker, which records the clause in the MOVE's parts.
CLAUSES: dict[str, _ClauseCheck] = {}
#: Clauses that take a list of values (the others take one).
_LISTS = ("STIFFNESS", "CONFIG")
_ALL_CLAUSES = (
    "clauses: APPROACH, DEPARTURE, DURATION, SPEED_FACTOR, FORCE_FRAME,"
    " FORCE(axis), TORQUE(axis), STIFFNESS, CONFIG, STRAIGHT"
)


_clause = Registrar(CLAUSES, "clause checkers")


def _with(chk: Checker, clause: n.With, parts: _MoveParts) -> None:
    first, rest = clause.items[0], clause.items[1:]
    comma = first_decimal_comma(clause.items)
    if comma is not None:  # WITH DURATION = 1,5*segundos (the seed's decimal comma)
        chk.diagnostics.append(comma)
        return
    if clause.frame_mode is not None and not (
        isinstance(first, n.Binary)
        and isinstance(first.left, n.Name)
        and first.left.name.upper() == "FORCE_FRAME"
    ):
        chk.error("E407", "IN WORLD / IN HAND belongs to WITH FORCE_FRAME = frame", clause.frame_mode.span)
    if isinstance(first, n.Name) and first.name.upper() == "STRAIGHT" and not rest:
        if _once(chk, "STRAIGHT", clause.span, parts.seen):
            parts.path = "straight"
        return
    if (
        isinstance(first, n.Binary)
        and first.op == "="
        and isinstance(first.left, n.Call)
        and first.left.name.upper() in ("FORCE", "TORQUE")
    ):
        _force(chk, clause, first, first.left, parts)
        return
    known = _known_clause(chk, clause, first)
    if known is None:
        return
    if known.first.op != "=" and known.word != "DURATION":
        chk.error("E403", f"{known.word} takes '=', not '{known.first.op}'", known.first.op_span)
    if not _once(chk, known.word, clause.span, parts.seen):
        return
    CLAUSES[known.word](chk, known, parts)
    if known.word not in _LISTS:
        _no_rest(chk, rest, known.word)


def _known_clause(chk: Checker, clause: n.With, first: n.Expr) -> _Clause | None:
    """The clause ``WITH word = value`` (also ≤, ≥), or None when it is reported as no clause."""
    if isinstance(first, n.Binary) and isinstance(first.left, n.Name) and first.op in ("<", ">", "<>"):
        word = first.left.name.upper()
        takes = "'=', '≤' or '≥'" if word == "DURATION" else "'='"
        chk.error("E403", f"{word} takes {takes}, not '{first.op}'", first.op_span)
        return None
    if not (isinstance(first, n.Binary) and first.op in ("=", "<=", ">=") and isinstance(first.left, n.Name)):
        span = first.span if hasattr(first, "span") else clause.span
        chk.error("E403", "not a MOVE clause; expected WITH name = value", span, hint=_ALL_CLAUSES)
        return None
    word = first.left.name.upper()
    if word not in CLAUSES:
        hint = chk.did_you_mean(first.left.name, (*CLAUSES, "STRAIGHT"))
        chk.error(
            "E403",
            f"'{first.left.name}' is not a MOVE clause",
            first.left.span,
            hint or "clauses: " + ", ".join(CLAUSES),
        )
        return None
    return _Clause(clause, first, word, clause.items[1:])


def _force(chk: Checker, clause: n.With, first: n.Binary, call: n.Call, parts: _MoveParts) -> None:
    """``WITH FORCE(axis) = f`` or ``WITH TORQUE(axis) = t``: force control along or about an axis."""
    what = call.name.lower()
    if len(call.args) != 1:
        chk.error("E313", f"{what.upper()}(axis) takes one axis vector", call.span)
        return
    axis = check_axis(chk, chk.expr(call.args[0]), call.args[0], f"{what.upper()}(axis)")
    value = chk.expect_scalar(first.right, FORCE if what == "force" else TORQUE, f"WITH {what.upper()}(…) =")
    key = f"{what.upper()}({axis.name})" if isinstance(axis, ir.Global) else None
    if key is None or _once(chk, key, clause.span, parts.seen):
        parts.forces.append(ir.ForceSpec(what, axis, value, clause.span))
    _no_rest(chk, clause.items[1:], what.upper())


@_clause("APPROACH", "DEPARTURE")
def _deproach_clause(chk: Checker, c: _Clause, parts: _MoveParts) -> None:
    setattr(parts, c.word.lower(), _deproach(chk, c.value, c.word))


@_clause("DURATION")
def _duration_clause(chk: Checker, c: _Clause, parts: _MoveParts) -> None:
    relation = {"=": "exactly", ">=": "at_least", "<=": "at_most"}[c.first.op]
    parts.duration = ir.DurationSpec(relation, chk.expect_scalar(c.value, TIME, "DURATION"), c.clause.span)


@_clause("SPEED_FACTOR")
def _speed_factor_clause(chk: Checker, c: _Clause, parts: _MoveParts) -> None:
    parts.speed_factor = chk.expect_scalar(c.value, DIMENSIONLESS, "SPEED_FACTOR")


@_clause("FORCE_FRAME")
def _force_frame_clause(chk: Checker, c: _Clause, parts: _MoveParts) -> None:
    frame = chk.expr(c.value)
    if not err_t(frame.type) and not t.is_pose(frame.type):
        chk.error("E304", f"FORCE_FRAME needs a FRAME, not {a_kind(frame.type)}", c.value.span)
    parts.force_frame = frame
    mode = "world"
    frame_mode = c.clause.frame_mode
    if frame_mode is not None:
        mode = frame_mode.name.lower()
        if mode not in ("world", "hand"):
            chk.error("E407", f"after IN comes WORLD or HAND, not '{frame_mode.name}'", frame_mode.span)
    parts.force_frame_mode = mode


@_clause("STIFFNESS")
def _stiffness_clause(chk: Checker, c: _Clause, parts: _MoveParts) -> None:
    values = [c.value, *c.rest]
    if len(values) > 6:
        chk.error(
            "E403",
            "STIFFNESS takes at most six values (three translational, three rotational)",
            c.clause.span,
        )
    out = []
    for i, v in enumerate(values[:6]):
        want = STIFFNESS if i < 3 else ANGULAR_STIFFNESS
        out.append(chk.expect_scalar(v, want, f"STIFFNESS value {i + 1}"))
    parts.stiffness = tuple(out)


@_clause("CONFIG")
def _config_clause(chk: Checker, c: _Clause, parts: _MoveParts) -> None:
    parts.config = _config(chk, [c.value, *c.rest])


def _no_rest(chk: Checker, rest: Sequence[n.Expr], word: str) -> None:
    if rest:
        chk.error("E403", f"{word} takes one value; start another clause with WITH", rest[0].span)


def _config(chk: Checker, values: Sequence[n.Expr]) -> tuple[str, ...]:
    words: dict[str, str] = {}
    for v in values:
        if not isinstance(v, n.Name) or v.name.lower() not in CONFIG_WORDS:
            chk.error(
                "E417",
                "CONFIG takes LEFTY/RIGHTY, ABOVE/BELOW, FLIP/NOFLIP",
                v.span,
                chk.did_you_mean(v.name, CONFIG_WORDS) if isinstance(v, n.Name) else None,
            )
            continue
        part = CONFIG_WORDS[v.name.lower()]
        if part in words:
            chk.error("E417", f"CONFIG names the {part} twice ({words[part]} and {v.name.upper()})", v.span)
            continue
        words[part] = v.name.upper()
    return tuple(words[p] for p in ("arm", "elbow", "wrist") if p in words)


# ---- APPROACH and DEPARTURE ---------------------------------------------------------------
def _deproach(chk: Checker, node: n.Expr, word: str) -> ir.Deproach | None:
    value = chk.expr(node)
    ty = value.type
    if err_t(ty):
        return None
    if t.is_pose(ty):
        return ir.Deproach(value, "frame", node.span)
    if isinstance(ty, t.VectorType) and (ty.dim is None or ty.dim == LENGTH):
        return ir.Deproach(value, "offset", node.span)
    if isinstance(ty, t.VectorType) and ty.dim == DIMENSIONLESS:
        if not _is_unit_direction(value):
            chk.warn(
                "W302",
                f"{word} is a vector without a unit: it is taken as a direction, and the motion goes "
                "3 inches along it whatever its length",
                node.span,
                hint="give the distance a unit, e.g. 5*zhat*inches",
            )
        return ir.Deproach(value, "direction", node.span)
    chk.error(
        "E302",
        f"{word} needs a distance VECTOR, a direction, or a FRAME, not {a_kind(ty)}",
        node.span,
        hint="e.g. 3*zhat*inches, or Z WRT feeder for a direction (3 inches)",
    )
    return None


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


# ---- W303: a guarded MOVE too fast to stop near its contact -----------------------------------
#: The run-time estimate's terms that the checker can know without the workcell (they must agree
#: with robolang.runtime.executor.planning, which a test checks): the contact is seen one tick at
#: the default 240 Hz late, plus the sensor filter's 10 ms; the tool brakes no harder than
#: STATIC_STOP_DECELERATION, above every shipped robot's tool stop deceleration, so the static
#: distance is at most the run-time one; the warning is for more than 3 mm.
STATIC_LATENCY = 1 / 240 + 0.010
STATIC_STOP_DECELERATION = 20.0
STOP_WARNING_DISTANCE = 0.003


def _stop_distance_warning(chk: Checker, target: ir.Expr, parts: _MoveParts, span: Span) -> None:
    """W303 when a guarded MOVE's literal distance and DURATION make its stop distance over 3 mm.

    Known statically for a target ``⊗ ± literal vector`` with ``DURATION = t`` or ``≤ t`` (a
    literal): the tool's mean speed is at least |vector| / t, and from contact to rest it travels
    at least ``v·latency + v²/(2·a)`` (see :data:`STATIC_STOP_DECELERATION`). Other guarded
    MOVEs are estimated when they are planned, at run time (the same code).
    """
    if not any(_reads_wrench(m.condition) for m in parts.monitors) or parts.duration is None:
        return
    if parts.duration.relation == "at_least" or parts.speed_factor is not None:
        return
    seconds = _literal(parts.duration.value)
    offset = _offset(target)
    if not isinstance(seconds, float) or offset is None or not seconds > 0:
        return
    distance = math.sqrt(sum(x * x for x in offset))
    v = distance / seconds
    stop = v * STATIC_LATENCY + v * v / (2 * STATIC_STOP_DECELERATION)
    if stop > STOP_WARNING_DISTANCE:
        chk.warn(
            "W303",
            f"this guarded MOVE goes {distance * 1000:.0f} mm in {seconds:g} s: at {v * 1000:.0f} mm/s its "
            f"tool would travel at least {stop * 1000:.1f} mm after a contact before it stops "
            f"(more than {STOP_WARNING_DISTANCE * 1000:g} mm)",
            parts.duration.span,
            hint="leave out DURATION for the guarded speed, or give it a longer DURATION",
        )


def _reads_wrench(e: ir.Expr) -> bool:
    """True if the expression reads the wrist sensor (FORCE(axis), TORQUE(axis))."""
    if isinstance(e, ir.Apply):
        return e.fn in ("force", "torque") or any(_reads_wrench(a) for a in e.args)
    if isinstance(e, ir.Conditional):
        return any(_reads_wrench(x) for x in (e.condition, e.then, e.else_))
    return False


def _offset(target: ir.Expr) -> tuple[float, float, float] | None:
    """The literal vector of a target ``⊗ + vector`` or ``⊗ - vector`` (m), else None."""
    if not (isinstance(target, ir.Apply) and target.fn in ("pose_add_v", "pose_sub_v")
            and isinstance(target.args[0], ir.CurrentLocation)):
        return None
    value = _literal(target.args[1])
    return value if isinstance(value, tuple) else None


_AXES = {"xhat": (1.0, 0.0, 0.0), "yhat": (0.0, 1.0, 0.0), "zhat": (0.0, 0.0, 1.0)}
_Literal = float | tuple[float, float, float] | None


def _literal(e: ir.Expr) -> _Literal:
    """The value (SI) of an expression of numbers, units, axes, VECTOR, × ÷ + − only; else None."""
    if isinstance(e, ir.Const):
        return float(e.value) if isinstance(e.value, int | float) else None
    if isinstance(e, ir.Global):
        return _AXES.get(e.name)
    if not isinstance(e, ir.Apply):
        return None
    args = [_literal(a) for a in e.args]
    if any(a is None for a in args):
        return None
    return _fold(e.fn, args)


def _fold(fn: str, args: list[_Literal]) -> _Literal:
    """One operation of :func:`_literal` on known operands (None for any other)."""
    s = [a for a in args if isinstance(a, float)]
    v = [a for a in args if isinstance(a, tuple)]
    try:
        if fn == "vector" and len(s) == 3:
            return (s[0], s[1], s[2])
        if fn in ("mul", "div", "add", "sub") and len(s) == 2:
            a, b = s
            return {"mul": a * b, "div": a / b, "add": a + b, "sub": a - b}[fn]
        if fn == "neg" and len(s) == 1:
            return -s[0]
        if fn in ("mul_sv", "mul_vs", "div_vs") and len(s) == 1 and len(v) == 1:
            k = 1 / s[0] if fn == "div_vs" else s[0]
            x, y, z = v[0]
            return (x * k, y * k, z * k)
        if fn == "neg_v" and len(v) == 1:
            x, y, z = v[0]
            return (-x, -y, -z)
    except ZeroDivisionError:
        return None
    return None
