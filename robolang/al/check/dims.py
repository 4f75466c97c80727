"""Dimension algebra and the wording of types and dimensions in messages."""

from __future__ import annotations

from fractions import Fraction

from robolang.al import nodes as n
from robolang.frontend import with_article
from robolang.ir import types as t
from robolang.ir.types import dim_text
from robolang.units import DIMENSIONLESS, NAMED_DIMENSIONS, Dim

UNIT_HINT = "multiply by a unit, e.g. 2*inches, 90*deg, 3*seconds, 10*ounces"


def kind(ty: t.Type) -> str:
    """A type for messages: "distance SCALAR", "EVENT"."""
    return str(ty)


def a_kind(ty: t.Type) -> str:
    """A type with its article, for messages: "a distance SCALAR", "an EVENT"."""
    return with_article(kind(ty))


def dim_phrase(dim: Dim | None) -> str:
    """A dimension with its article for messages: "a distance", "an angle", "a plain number"."""
    if dim == DIMENSIONLESS:
        return "a plain number"
    return with_article(dim_text(dim))


def is_scalar(ty: t.Type) -> bool:
    """A SCALAR of any dimension."""
    return isinstance(ty, t.ScalarType)


def err_t(ty: t.Type) -> bool:
    """The error type: something already reported, which fits anywhere."""
    return isinstance(ty, t.ErrorType)


def is_plain_number(ty: t.Type) -> bool:
    """A SCALAR without dimension (or of a dimension still open): a truth value, an index."""
    return is_scalar(ty) and dim_of(ty) in (None, DIMENSIONLESS)


#: Products and quotients already formed, by the identities of their operands (which the
#: entries keep alive, so an id is never reused while it is a key). Hashing a Dim hashes four
#: Fractions in Python code, a fifth of the checker's time on long programs.
_FORMED: dict[tuple[str, int, int], tuple[Dim, Dim, Dim]] = {}
_FORMED_MAX = 4096
#: One object per dimension formed, the named ones first, so that the comparisons that follow
#: (``dim in (None, LENGTH)``) mostly succeed on identity.
_CANONICAL: dict[Dim, Dim] = {d: d for d in (DIMENSIONLESS, *NAMED_DIMENSIONS.values())}


def _formed(op: str, a: Dim, b: Dim) -> Dim:
    key = (op, id(a), id(b))
    hit = _FORMED.get(key)
    if hit is not None and hit[0] is a and hit[1] is b:
        return hit[2]
    result = a * b if op == "*" else a / b
    if len(_FORMED) < _FORMED_MAX:
        result = _CANONICAL.setdefault(result, result)
        _FORMED[key] = (a, b, result)
    return result


def mul_dims(a: Dim | None, b: Dim | None) -> Dim | None:
    """The dimension of a product."""
    # An operand of open dimension (a literal 0, or a plain SCALAR not yet assigned a dimension)
    # leaves the product open too: fixing it as dimensionless rejected ALGOL-layout programs
    # whose procedures use a variable before the main body assigns it.
    if a is None or b is None:
        return None
    return _formed("*", a, b)


def div_dims(a: Dim | None, b: Dim | None) -> Dim | None:
    """The dimension of a quotient."""
    if a is None or b is None:
        return None
    return _formed("/", a, b)


def unify(a: Dim | None, b: Dim | None) -> tuple[bool, Dim | None]:
    """Whether two dimensions agree (an open one agrees with any), and the one they make."""
    if a is None:
        return True, b
    if b is None or a is b or a == b:
        return True, a
    return False, a


def dim_of(ty: t.Type) -> Dim | None:
    """The dimension of a SCALAR or VECTOR type (other types count as dimensionless)."""
    if isinstance(ty, t.ScalarType | t.VectorType):
        return ty.dim
    return DIMENSIONLESS


def power(dim: Dim, k: float) -> Dim:
    """``dim`` to a whole or half power ``k``."""
    return dim ** Fraction(k).limit_denominator(2)


def constant_number(expr: n.Expr) -> float | None:
    """The value of a number literal, possibly signed; None for anything else."""
    if isinstance(expr, n.Number):
        return expr.value
    if isinstance(expr, n.Unary) and expr.op in ("-", "+"):
        inner = constant_number(expr.operand)
        return None if inner is None else (-inner if expr.op == "-" else inner)
    return None


def constant_int(expr: n.Expr) -> int | None:
    """The value of a whole-number literal, possibly signed; None for anything else."""
    value = constant_number(expr)
    if value is None or not value.is_integer():
        return None
    return int(value)


def binary_hint(op: str, a: t.Type, b: t.Type) -> str | None:
    """A hint for an operator that does not apply to these operand types."""
    if op in ("+", "-") and t.is_pose(a) and t.is_pose(b):
        return "compose poses with *, or get the relation with f1 → f2"
    if op in ("+", "-") and t.is_pose(a) and isinstance(b, t.ScalarType):
        return "a frame moves by a vector: ⊗ - 1*Z*inches"
    if op == "WRT":
        return "WRT takes a VECTOR (or ROT, FRAME) on the left and a FRAME on the right: Z WRT feeder"
    if op == "*" and t.is_pose(a) and isinstance(b, t.RotType):
        return "build a TRANS first: f * TRANS(rot, nilvect)"
    return None
