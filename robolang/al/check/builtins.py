"""Calls in expressions: typed procedures, and the built-in functions, one small checker each.

Each checker is registered by :func:`builtin` with its names and allowed argument counts, so
it holds only its typing rule; :data:`robolang.al.prelude.FUNCTIONS` has their signatures.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

from robolang.al import nodes as n
from robolang.al.check.dims import a_kind, dim_of, dim_phrase, err_t, unify
from robolang.al.check.procedures import proc_args
from robolang.al.check.symbols import ProcSym
from robolang.al.prelude import FUNCTIONS
from robolang.checking import first_decimal_comma
from robolang.ir import nodes as ir, types as t
from robolang.ir.types import dim_text
from robolang.source import Span
from robolang.units import ANGLE, DIMENSIONLESS, FORCE, LENGTH, TORQUE, Dim

if TYPE_CHECKING:
    from robolang.al.check.checker import Checker


def call(chk: Checker, node: n.Call) -> ir.Expr:
    """``name(arguments)`` in an expression: a typed procedure or a built-in function."""
    name = node.name.upper()
    sym = chk.lookup(node.name.lower())
    if isinstance(sym, ProcSym):
        if sym.result is None:
            return chk.error(
                "E414",
                f"'{sym.name}' returns no value, so it cannot be used in an expression",
                node.span,
                hint=f"call it as a statement: {sym.name}(…);",
            )
        return ir.CallValue(sym.uid, sym.name, proc_args(chk, sym, node), sym.result, node.span)
    if name not in FUNCTIONS:
        hint = chk.did_you_mean(node.name, [*FUNCTIONS, *chk.names.names_of(ProcSym)])
        return chk.error("E202", f"unknown function or procedure '{node.name}'", node.name_span, hint)
    args = [chk.expr(a) for a in node.args]
    if any(err_t(a.type) for a in args):
        return _failed(node.span)
    return _builtin(BuiltinCall(chk, name, node, tuple(args)))


def check_axis(chk: Checker, axis: ir.Expr, node: n.Expr, what: str) -> ir.Expr:
    """An axis is a direction: a VECTOR without dimension, and not the zero vector."""
    if err_t(axis.type):
        return axis
    if not isinstance(axis.type, t.VectorType):
        return chk.error(
            "E302", f"{what} needs a VECTOR axis such as Z or xhat, not {a_kind(axis.type)}", node.span
        )
    if isinstance(axis, ir.Global) and axis.name in ("nilvect", "nildeproach"):
        return chk.error("E302", f"{what} needs a direction; the zero vector has none", node.span)
    if axis.type.dim not in (None, DIMENSIONLESS):
        return chk.error(
            "E301",
            f"{what} is a direction, without dimension, not {a_kind(axis.type)}",
            node.span,
            hint="write the axis alone: Z, xhat, or a unit vector",
        )
    return axis


def _failed(span: Span) -> ir.Const:
    """The error-typed value of a call already reported."""
    return ir.Const(0.0, t.ERROR, "", span)


@dataclass(frozen=True, slots=True)
class BuiltinCall:
    """One call of a built-in function: its name, node and checked arguments, and the checker."""

    chk: Checker
    name: str
    node: n.Call
    args: tuple[ir.Expr, ...]

    @property
    def types(self) -> list[t.Type]:
        """The argument types."""
        return [a.type for a in self.args]

    @property
    def dims(self) -> list[Dim | None]:
        """The argument dimensions."""
        return [dim_of(a.type) for a in self.args]

    def apply(self, fn: str, ty: t.Type) -> ir.Apply:
        """The IR of the call: ``fn`` applied to the arguments, of type ``ty``."""
        return ir.Apply(fn, self.args, ty, self.node.span)

    def arity(self, counts: tuple[int, ...]) -> bool:
        """True when the call has one of ``counts`` arguments; else E313 (or the decimal comma)."""
        if len(self.args) in counts:
            return True
        comma = first_decimal_comma(self.node.args)
        if comma is not None:  # VECTOR(1, 2,5, 3): the seed's decimal comma
            self.chk.diagnostics.append(comma)
            return False
        self.chk.error(
            "E313",
            f"{self.name} takes {' or '.join(map(str, counts))} argument(s), got {len(self.args)}",
            self.node.span,
            hint=FUNCTIONS[self.name],
        )
        return False

    def bad(self, i: int, want: str) -> ir.Const:
        """E302: argument ``i`` is not ``want``."""
        return self.chk.error(
            "E302",
            f"argument {i + 1} of {self.name} must be {want}, not {a_kind(self.args[i].type)}",
            self.node.args[i].span,
            hint=FUNCTIONS[self.name],
        )

    def dimension_error(self, i: int, message: str, hint: str | None = None) -> ir.Const:
        """E301 at argument ``i``."""
        return self.chk.error("E301", message, self.node.args[i].span, hint)


@dataclass(frozen=True, slots=True)
class Builtin:
    """A built-in function's checker and the argument counts it accepts."""

    check: Callable[[BuiltinCall], ir.Expr]
    counts: tuple[int, ...]
    scalars: bool  # every argument must be a scalar (checked before the count)
    variadic: bool  # two or more arguments


#: Built-in name (upper case) → its checker.
BUILTINS: dict[str, Builtin] = {}


def builtin(
    *names: str, counts: tuple[int, ...] = (1,), scalars: bool = False, variadic: bool = False
) -> Callable[[Callable[[BuiltinCall], ir.Expr]], Callable[[BuiltinCall], ir.Expr]]:
    """Register the decorated checker for the built-ins ``names``."""

    def register(check: Callable[[BuiltinCall], ir.Expr]) -> Callable[[BuiltinCall], ir.Expr]:
        for name in names:
            BUILTINS[name] = Builtin(check, counts, scalars, variadic)
        return check

    return register


def _builtin(c: BuiltinCall) -> ir.Expr:
    entry = BUILTINS[c.name]
    if entry.scalars:
        for i, ty in enumerate(c.types):
            if not isinstance(ty, t.ScalarType):
                return c.bad(i, "a scalar")
    if entry.variadic:
        if len(c.args) < 2:
            return c.chk.error("E313", f"{c.name} takes two or more arguments", c.node.span)
    elif not c.arity(entry.counts):
        return _failed(c.node.span)
    return entry.check(c)


# ---- geometry -------------------------------------------------------------------------------
@builtin("VECTOR", counts=(3,))
def _vector(c: BuiltinCall) -> ir.Expr:
    dim: Dim | None = None
    for i, ty in enumerate(c.types):
        if not isinstance(ty, t.ScalarType):
            return c.bad(i, "a scalar")
        ok, dim = unify(dim, ty.dim)
        if not ok:
            return c.dimension_error(
                i,
                f"the components of a VECTOR must share one dimension; component {i + 1} is "
                f"{dim_phrase(ty.dim)}",
                hint="write VECTOR(x, y, z)*inches to give all three a unit",
            )
    return c.apply("vector", t.VectorType(dim))


@builtin("ROT", counts=(2,))
def _rot(c: BuiltinCall) -> ir.Expr:
    axis, angle = c.types
    if not isinstance(axis, t.VectorType):
        return c.bad(0, "an axis VECTOR (X, Y, Z, xhat, …)")
    if err_t(check_axis(c.chk, c.args[0], c.node.args[0], "ROT's axis").type):
        return _failed(c.node.span)
    if not isinstance(angle, t.ScalarType) or not unify(angle.dim, ANGLE)[0]:
        if isinstance(angle, t.ScalarType) and angle.dim == DIMENSIONLESS:
            return c.dimension_error(
                1, "the angle of ROT needs a unit", hint="write e.g. 90*deg (or 90*grad, 1.57*rad)"
            )
        return c.bad(1, "an angle")
    return c.apply("rot", t.ROT)


@builtin("FRAME", "TRANS", counts=(2,))
def _pose(c: BuiltinCall) -> ir.Expr:
    rot, position = c.types
    if not isinstance(rot, t.RotType):
        return c.bad(0, "a ROT")
    if not isinstance(position, t.VectorType):
        return c.bad(1, "a distance VECTOR")
    if position.dim not in (None, LENGTH):
        hint = "write VECTOR(x, y, z)*inches" if position.dim == DIMENSIONLESS else None
        return c.dimension_error(
            1,
            f"the position of a {c.name} must be a distance vector, not a {dim_text(position.dim)} vector",
            hint,
        )
    return c.apply(c.name.lower(), t.FRAME if c.name == "FRAME" else t.TRANS)


@builtin("INPUT")
def _input(c: BuiltinCall) -> ir.Expr:  # POINTY's teach read: the arm's hand frame as it is now
    arm = c.args[0]
    if not (isinstance(arm, ir.Device) and arm.kind == "arm"):
        return c.bad(0, "an arm (barm, yarm)")
    return arm


@builtin("POS", "ORIENT")
def _pos_orient(c: BuiltinCall) -> ir.Expr:
    if not t.is_pose(c.types[0]):
        return c.bad(0, "a FRAME or TRANS")
    return c.apply(c.name.lower(), t.VectorType(LENGTH) if c.name == "POS" else t.ROT)


@builtin("AXIS", "ANGLE")
def _axis_angle(c: BuiltinCall) -> ir.Expr:
    if not isinstance(c.types[0], t.RotType):
        return c.bad(0, "a ROT")
    if c.name == "AXIS":
        return c.apply("rot_axis", t.VectorType(DIMENSIONLESS))
    return c.apply("rot_angle", t.ScalarType(ANGLE))


@builtin("UNIT")
def _unit(c: BuiltinCall) -> ir.Expr:
    if not isinstance(c.types[0], t.VectorType):
        return c.bad(0, "a VECTOR")
    return c.apply("unit", t.VectorType(DIMENSIONLESS))


@builtin("INV")
def _inv(c: BuiltinCall) -> ir.Expr:
    if isinstance(c.types[0], t.RotType):
        return c.apply("rot_inv", t.ROT)
    if t.is_pose(c.types[0]):
        return c.apply("pose_inv", t.TRANS)
    return c.bad(0, "a ROT, FRAME or TRANS")


@builtin("XCOMP", "YCOMP", "ZCOMP")
def _component(c: BuiltinCall) -> ir.Expr:
    vector = c.types[0]
    if not isinstance(vector, t.VectorType):
        return c.bad(0, "a VECTOR")
    return c.apply(c.name.lower(), t.ScalarType(vector.dim))


@builtin("FORCE", "TORQUE")
def _sensor(c: BuiltinCall) -> ir.Expr:
    if not isinstance(c.types[0], t.VectorType):
        return c.bad(0, "an axis VECTOR (X, Y, Z, xhat, …)")
    return c.apply(c.name.lower(), t.ScalarType(FORCE if c.name == "FORCE" else TORQUE))


# ---- scalar math ----------------------------------------------------------------------------
@builtin("SIN", "COS", "TAN", scalars=True)
def _trigonometric(c: BuiltinCall) -> ir.Expr:
    dim = c.dims[0]
    if not unify(dim, ANGLE)[0]:
        hint = (
            f"write e.g. {c.name}(30*deg), or {c.name}(x*rad) for a number in radians"
            if dim == DIMENSIONLESS
            else None
        )
        return c.dimension_error(0, f"{c.name} takes an angle, not {dim_phrase(dim)}", hint)
    return c.apply(c.name.lower(), t.TRUTH)


@builtin("ASIN", "ACOS", "EXP", "LOG", "INT", scalars=True)
def _of_plain_number(c: BuiltinCall) -> ir.Expr:
    dim = c.dims[0]
    if dim not in (None, DIMENSIONLESS):
        return c.dimension_error(0, f"{c.name} takes a plain number, not {dim_phrase(dim)}")
    return c.apply(c.name.lower(), t.ScalarType(ANGLE) if c.name in ("ASIN", "ACOS") else t.TRUTH)


@builtin("ATAN2", counts=(2,), scalars=True)
def _atan2(c: BuiltinCall) -> ir.Expr:
    y, x = c.dims
    if not unify(y, x)[0]:
        return c.chk.error(
            "E301", f"ATAN2 needs y and x of one dimension; got {dim_text(y)} and {dim_text(x)}", c.node.span
        )
    return c.apply("atan2", t.ScalarType(ANGLE))


@builtin("SQRT", scalars=True)
def _sqrt(c: BuiltinCall) -> ir.Expr:
    dim = c.dims[0]
    return c.apply("sqrt", t.ScalarType(None if dim is None else dim.sqrt()))


@builtin("ABS", scalars=True)
def _abs(c: BuiltinCall) -> ir.Expr:
    return c.apply("abs", c.types[0])


@builtin("MIN", "MAX", scalars=True, variadic=True)
def _min_max(c: BuiltinCall) -> ir.Expr:
    dim: Dim | None = None
    for i, d in enumerate(c.dims):
        ok, dim = unify(dim, d)
        if not ok:
            return c.dimension_error(
                i, f"the arguments of {c.name} must share one dimension; argument {i + 1} is {dim_phrase(d)}"
            )
    return c.apply(c.name.lower(), t.ScalarType(dim))
