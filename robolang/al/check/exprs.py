"""Expressions: literals, names, conditions, unary and binary operators (by operator family)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

from robolang.al import nodes as n
from robolang.al.check.builtins import call
from robolang.al.check.dims import (
    UNIT_HINT,
    a_kind,
    binary_hint,
    constant_number,
    dim_of,
    dim_phrase,
    div_dims,
    err_t,
    is_plain_number,
    mul_dims,
    power,
    unify,
)
from robolang.al.check.names import element, expect_plain, unknown
from robolang.al.check.symbols import ConstSym, DeviceSym, ProcSym, UnitSym
from robolang.checking import VarSym
from robolang.frontend import with_article
from robolang.ir import nodes as ir, types as t
from robolang.ir.types import dim_text
from robolang.units import ANGLE, DIMENSIONLESS, LENGTH, TIME, Dim

if TYPE_CHECKING:
    from robolang.al.check.checker import Checker

_RELATIONS = {"=": "eq", "<>": "ne", "<": "lt", ">": "gt", "<=": "le", ">=": "ge"}


def condition(chk: Checker, node: n.Expr, what: str) -> ir.Expr:
    """The condition of ``what``: a comparison or a truth value (a plain number)."""
    return expect_plain(chk, node, "E306", f"the condition of {what} must be a comparison or a truth value")


def expect_scalar(chk: Checker, node: n.Expr, dim: Dim, what: str) -> ir.Expr:
    """A SCALAR of dimension ``dim``, which ``what`` needs."""
    value = chk.expr(node)
    ty = value.type
    if err_t(ty):
        return value
    if not isinstance(ty, t.ScalarType):
        return chk.error("E302", f"{what} needs {dim_phrase(dim)} SCALAR, not {a_kind(ty)}", node.span)
    if not unify(ty.dim, dim)[0]:
        hint = UNIT_HINT if ty.dim == DIMENSIONLESS else None
        return chk.error("E301", f"{what} needs {dim_phrase(dim)}, not {dim_phrase(ty.dim)}", node.span, hint)
    return value


def expr(chk: Checker, node: n.Expr, allow_string: bool = False) -> ir.Expr:
    """Check an expression and return its IR (with type)."""
    if isinstance(node, n.Number):
        return _number(chk, node)
    if isinstance(node, n.String):
        if not allow_string:
            return chk.error("E315", "a string can only be printed (PRINT, PROMPT, ABORT)", node.span)
        return ir.Const(node.value, t.STRING, "", node.span)
    if isinstance(node, n.Name):
        return name(chk, node)
    if isinstance(node, n.Current):
        if chk.motion_depth == 0:
            return chk.error(
                "E410",
                "⊗ (the current location) only has a meaning inside a MOVE",
                node.span,
                hint="read the arm's location with barm",
            )
        return ir.CurrentLocation(t.FRAME, node.span)
    if isinstance(node, n.Call):
        return call(chk, node)
    if isinstance(node, n.Index):
        sym = chk.lookup(node.name.lower())
        if not isinstance(sym, VarSym) or not isinstance(sym.type, t.ArrayType):
            return unknown(chk, node.name, node.span, "array")
        elem = element(chk, sym, node)
        return elem if elem is not None else ir.Const(0.0, t.ERROR, "", node.span)
    if isinstance(node, n.Unary):
        return unary(chk, node)
    if isinstance(node, n.Magnitude):
        return magnitude(chk, node)
    if isinstance(node, n.Binary):
        return binary(chk, node)
    raise AssertionError(f"unknown expression node {node!r}")


def _number(chk: Checker, node: n.Number) -> ir.Expr:
    if not math.isfinite(node.value):
        too_big = f"the number {node.text[:40]} is too large: the largest is about 1.8e308"
        return chk.error("E106", too_big, node.span)
    return ir.Const(
        node.value, t.ScalarType(None if node.value == 0 else DIMENSIONLESS), node.text, node.span
    )


def name(chk: Checker, node: n.Name) -> ir.Expr:
    """A name used as a value: a variable, constant, device, unit or parameterless procedure."""
    sym = chk.lookup(node.name.lower())
    if sym is None and chk.monitor_depth > 0 and node.name.lower() == "duration":
        # ON DURATION > 3*seconds: the time since the monitor was armed (for a MOVE's own
        # monitors, since the motion started).
        return ir.Apply("elapsed", (), t.ScalarType(TIME), node.span)
    if sym is None:
        return unknown(chk, node.name, node.span, "name")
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
            return chk.error("E313", f"'{sym.name}' needs arguments: {sym.name}(…)", node.span)
        if sym.result is None:
            return chk.error("E414", f"'{sym.name}' returns no value", node.span)
        return ir.CallValue(sym.uid, sym.name, (), sym.result, node.span)
    return chk.error("E202", f"'{node.name}' is a monitor label, not a value", node.span)


def unary(chk: Checker, node: n.Unary) -> ir.Expr:
    """NOT, unary plus and minus."""
    operand = chk.expr(node.operand)
    ty = operand.type
    if err_t(ty):
        return operand
    if node.op == "NOT":
        if is_plain_number(ty):
            return ir.Apply("not", (operand,), t.TRUTH, node.span)
        return chk.error("E306", f"NOT needs a truth value, not {a_kind(ty)}", node.span)
    if node.op == "+":
        if isinstance(ty, t.ScalarType | t.VectorType):
            return operand
    elif isinstance(ty, t.ScalarType):
        if isinstance(operand, ir.Const) and isinstance(operand.value, float):
            return ir.Const(-operand.value, ty, "-" + operand.label, node.span)
        return ir.Apply("neg", (operand,), ty, node.span)
    elif isinstance(ty, t.VectorType):
        return ir.Apply("neg_v", (operand,), ty, node.span)
    return chk.error(
        "E303",
        f"cannot negate {a_kind(ty)}",
        node.span,
        hint="INV(…) inverts a ROT, FRAME or TRANS" if not isinstance(ty, t.StringType) else None,
    )


def magnitude(chk: Checker, node: n.Magnitude) -> ir.Expr:
    """``|x|``: the absolute value, the length of a vector, the angle of a rotation."""
    operand = chk.expr(node.operand)
    ty = operand.type
    if err_t(ty):
        return operand
    if isinstance(ty, t.ScalarType):
        return ir.Apply("abs", (operand,), ty, node.span)
    if isinstance(ty, t.VectorType):
        return ir.Apply("norm", (operand,), t.ScalarType(ty.dim), node.span)
    if isinstance(ty, t.RotType):
        return ir.Apply("rot_angle", (operand,), t.ScalarType(ANGLE), node.span)
    return chk.error("E303", f"|…| takes a scalar, a vector or a rotation, not {a_kind(ty)}", node.span)


def binary(chk: Checker, node: n.Binary) -> ir.Expr:
    """A binary operator: AND/OR on conditions, else typed by the operator's family."""
    op = node.op
    if op in ("AND", "OR"):
        left = chk.condition(node.left, op)
        right = chk.condition(node.right, op)
        return ir.Apply(op.lower(), (left, right), t.TRUTH, node.span)
    left = chk.expr(node.left)
    right = chk.expr(node.right)
    a, b = left.type, right.type
    if err_t(a) or err_t(b):
        return ir.Const(0.0, t.ERROR, "", node.span)
    family = _FAMILIES.get(op)
    if family is None:
        raise AssertionError(f"unknown operator {op}")
    result = family(chk, _Operands.of(left, right, node))
    if result is None:
        x, y = a_kind(a), a_kind(b)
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
        return chk.error("E303", text, node.op_span, hint=binary_hint(op, a, b))
    return result


@dataclass(frozen=True, slots=True)
class _Operands:
    """The checked operands of a binary operator, with their kinds and dimensions."""

    left: ir.Expr
    right: ir.Expr
    node: n.Binary
    da: Dim | None
    db: Dim | None

    @staticmethod
    def of(left: ir.Expr, right: ir.Expr, node: n.Binary) -> _Operands:
        da, db = dim_of(left.type), dim_of(right.type)
        if node.op in ("*", "/", "."):
            # A literal 0 times a unit has that unit's dimension (0*inches is a distance); an
            # open variable keeps the product open (see mul_dims).
            da = DIMENSIONLESS if da is None and isinstance(left, ir.Const) else da
            db = DIMENSIONLESS if db is None and isinstance(right, ir.Const) else db
        return _Operands(left, right, node, da, db)

    @property
    def a(self) -> t.Type:
        return self.left.type

    @property
    def b(self) -> t.Type:
        return self.right.type

    def kinds(self, cls: type | tuple[type, ...]) -> tuple[bool, bool]:
        """Whether the left and the right operand are of type class ``cls``."""
        return isinstance(self.a, cls), isinstance(self.b, cls)

    def poses(self) -> tuple[bool, bool]:
        """Whether the left and the right operand are FRAMEs or TRANSes."""
        return t.is_pose(self.a), t.is_pose(self.b)

    def apply(self, fn: str, ty: t.Type) -> ir.Apply:
        """The IR of the operation: ``fn`` of both operands, of type ``ty``."""
        return ir.Apply(fn, (self.left, self.right), ty, self.node.span)


_Family = Callable[["Checker", _Operands], "ir.Expr | None"]


def _relation(chk: Checker, o: _Operands) -> ir.Expr | None:
    op = o.node.op
    sa, sb = o.kinds(t.ScalarType)
    va, vb = o.kinds(t.VectorType)
    if not ((sa and sb) or (op in ("=", "<>") and va and vb)):
        return None
    if not unify(o.da, o.db)[0]:
        chk.error(
            "E301",
            f"cannot compare {dim_phrase(o.da)} with {dim_phrase(o.db)}",
            o.node.op_span,
            hint=UNIT_HINT if DIMENSIONLESS in (o.da, o.db) else None,
        )
    return o.apply(_RELATIONS[op] + ("" if sa else "_v"), t.TRUTH)


def _sum(chk: Checker, o: _Operands) -> ir.Expr | None:
    op = o.node.op
    sa, sb = o.kinds(t.ScalarType)
    va, vb = o.kinds(t.VectorType)
    if (sa and sb) or (va and vb):
        ok, dim = unify(o.da, o.db)
        if not ok:
            text = (
                f"cannot add {dim_phrase(o.da)} and {dim_phrase(o.db)}"
                if op == "+"
                else f"cannot subtract {dim_phrase(o.db)} from {dim_phrase(o.da)}"
            )
            chk.error("E301", text, o.node.op_span, hint=UNIT_HINT if DIMENSIONLESS in (o.da, o.db) else None)
        result_t: t.Type = t.ScalarType(dim) if sa else t.VectorType(dim)
        return o.apply(("add" if op == "+" else "sub") + ("" if sa else "_v"), result_t)
    pa, pb = o.poses()
    if (pa and vb) or (op == "+" and va and pb):
        vec_dim = o.db if pa else o.da
        if vec_dim not in (None, LENGTH):
            chk.error(
                "E301",
                f"a frame moves by a distance vector, not {with_article(dim_text(vec_dim))} vector",
                o.node.op_span,
                hint="multiply the vector by a length unit, e.g. 2*Z*inches",
            )
        fn = ("pose_add_v" if op == "+" else "pose_sub_v") if pa else "v_add_pose"
        return o.apply(fn, o.a if pa else o.b)
    return None


_PRODUCTS: dict[tuple[type, type], tuple[str, type[t.ScalarType] | type[t.VectorType]]] = {
    (t.ScalarType, t.ScalarType): ("mul", t.ScalarType),
    (t.ScalarType, t.VectorType): ("mul_sv", t.VectorType),
    (t.VectorType, t.ScalarType): ("mul_vs", t.VectorType),
    (t.VectorType, t.VectorType): ("cross", t.VectorType),
}


def _product(chk: Checker, o: _Operands) -> ir.Expr | None:
    product = _PRODUCTS.get((type(o.a), type(o.b)))
    if product is not None:
        fn, result = product
        return o.apply(fn, result(mul_dims(o.da, o.db)))
    ra, rb = o.kinds(t.RotType)
    if ra and rb:
        return o.apply("rot_mul_rot", t.ROT)
    if ra and isinstance(o.b, t.VectorType):
        return o.apply("rot_mul_v", o.b)
    pa, pb = o.poses()
    if pa and pb:
        both_trans = isinstance(o.a, t.TransType) and isinstance(o.b, t.TransType)
        return o.apply("pose_mul_pose", t.TRANS if both_trans else t.FRAME)
    if pa and isinstance(o.b, t.VectorType):
        if o.db not in (None, LENGTH):
            chk.error(
                "E301",
                f"a FRAME or TRANS maps points (distance vectors), not {with_article(dim_text(o.db))} vector",
                o.node.op_span,
                hint="to rotate a direction use v WRT frame",
            )
        return o.apply("pose_mul_v", t.VectorType(LENGTH))
    return None


def _quotient(chk: Checker, o: _Operands) -> ir.Expr | None:
    if not isinstance(o.b, t.ScalarType):
        return None
    if isinstance(o.a, t.ScalarType):
        return o.apply("div", t.ScalarType(div_dims(o.da, o.db)))
    if isinstance(o.a, t.VectorType):
        return o.apply("div_vs", t.VectorType(div_dims(o.da, o.db)))
    return None


def _dot(chk: Checker, o: _Operands) -> ir.Expr | None:
    va, vb = o.kinds(t.VectorType)
    return o.apply("dot", t.ScalarType(mul_dims(o.da, o.db))) if va and vb else None


def _wrt(chk: Checker, o: _Operands) -> ir.Expr | None:
    pa, pb = o.poses()
    if not pb:
        return None
    if isinstance(o.a, t.VectorType | t.RotType):
        return o.apply("v_wrt" if isinstance(o.a, t.VectorType) else "rot_wrt", o.a)
    return o.apply("pose_wrt", t.FRAME) if pa else None


def _arrow(chk: Checker, o: _Operands) -> ir.Expr | None:
    pa, pb = o.poses()
    return o.apply("arrow", t.TRANS) if pa and pb else None


def _power(chk: Checker, o: _Operands) -> ir.Expr | None:
    sa, sb = o.kinds(t.ScalarType)
    if not (sa and sb):
        return None
    span = o.node.op_span
    if o.db not in (None, DIMENSIONLESS):
        chk.error("E301", f"an exponent must be a plain number, not {dim_phrase(o.db)}", span)
        return o.apply("pow", t.ERROR)
    if o.da in (None, DIMENSIONLESS):
        return o.apply("pow", o.a)
    k = constant_number(o.node.right)
    if k is None or not (2 * k).is_integer():
        chk.error("E301", f"{dim_phrase(o.da)} can only be raised to a constant whole or half power", span)
        return o.apply("pow", t.ERROR)
    assert o.da is not None
    return o.apply("pow", t.ScalarType(power(o.da, k)))


#: Operator → the function that types it (None: the operands do not fit it).
_FAMILIES: dict[str, _Family] = {
    **dict.fromkeys(_RELATIONS, _relation),
    "+": _sum,
    "-": _sum,
    "*": _product,
    "/": _quotient,
    ".": _dot,
    "WRT": _wrt,
    "->": _arrow,
    "^": _power,
}
