"""Evaluates IR expressions that need no robot: constants, algebra of frames, AML aggregates.

This is the pure part of the executor: values are Python floats and strings, numpy arrays
(a vector is shape (3,), a rotation (3, 3), a frame or trans (4, 4)) and tuples (AML
aggregates). Everything is SI. Operations that need the cell (``force``, ``aml.qposition``,
``⊗`` …) raise :class:`NeedsRobot`; the executor supplies them.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from robolang.ir import nodes as ir
from robolang.spatial import axis_angle, rigid_inverse, rot_axis, rot_x, rot_y, rot_z
from robolang.spatial.homogeneous import homogeneous

Value = Any

GLOBALS: Mapping[str, Callable[[], Value]] = {
    "nilrot": lambda: np.eye(3),
    "niltrans": lambda: np.eye(4),
    "station": lambda: np.eye(4),
    "nilvect": lambda: np.zeros(3),
    "nildeproach": lambda: np.zeros(3),
    "xhat": lambda: np.array([1.0, 0.0, 0.0]),
    "yhat": lambda: np.array([0.0, 1.0, 0.0]),
    "zhat": lambda: np.array([0.0, 0.0, 1.0]),
}


class NeedsRobot(LookupError):
    """The expression reads the robot or its sensors; only the executor can evaluate it."""


class EvaluationError(ValueError):
    """A value that the operation cannot take (a zero rotation axis, an index out of range …)."""


#: The largest AML aggregate: elements counted through nested aggregates (each nested
#: aggregate is one element of its parent and has its own). ``A = <A, A>`` in a loop doubles
#: one; without a bound, one statement would take exponential time and memory.
MAX_AGGREGATE_ELEMENTS = 1_000_000
#: How deeply aggregates may nest (``A = <A>`` in a loop).
MAX_AGGREGATE_DEPTH = 100
#: The longest string a program can make (AML's ``S + S``).
MAX_STRING_LENGTH = 1_000_000


def aggregate(items: tuple[Value, ...]) -> tuple[Value, ...]:
    """``items`` as an aggregate; EvaluationError if it is larger or deeper than the bounds."""
    count = len(items)
    nested = [(x, 2) for x in items if type(x) is tuple]
    while nested:
        value, depth = nested.pop()
        count += len(value)
        if count > MAX_AGGREGATE_ELEMENTS:
            raise EvaluationError(
                f"the aggregate would have more than {MAX_AGGREGATE_ELEMENTS:,} elements "
                "(counting those of the aggregates in it)")
        if depth > MAX_AGGREGATE_DEPTH:
            raise EvaluationError(f"aggregates nest at most {MAX_AGGREGATE_DEPTH} deep")
        nested.extend((x, depth + 1) for x in value if type(x) is tuple)
    if count > MAX_AGGREGATE_ELEMENTS:
        raise EvaluationError(f"the aggregate would have more than {MAX_AGGREGATE_ELEMENTS:,} elements")
    return items


def _plus(a: Value, b: Value) -> Value:
    result = a + b
    if type(result) is str and len(result) > MAX_STRING_LENGTH:
        raise EvaluationError(f"the string would be longer than {MAX_STRING_LENGTH:,} characters")
    return result


def _aggregate_op(op: Callable[[Value, Value], Value]) -> Callable[[Value, Value], Value]:
    """AML arithmetic: element-wise on aggregates of equal size, a number broadcast over one."""

    def apply(a: Value, b: Value) -> Value:
        if isinstance(a, tuple) and isinstance(b, tuple):
            if len(a) != len(b):
                raise EvaluationError(f"aggregates of {len(a)} and {len(b)} elements")
            return tuple(apply(x, y) for x, y in zip(a, b, strict=True))
        if isinstance(a, tuple):
            return tuple(apply(x, b) for x in a)
        if isinstance(b, tuple):
            return tuple(apply(a, y) for y in b)
        return op(a, b)

    return apply


def _euler_rot(angles: Value) -> Value:
    """AML's EULERROT(<a, b, c>), degrees: a about x, then b about y, then c about z (fixed axes)."""
    a, b, c = (math.radians(float(v)) for v in angles)
    return rot_z(c) @ rot_y(b) @ rot_x(a)


def _aml_vector(position: Value, scale: float) -> Value:
    if not isinstance(position, tuple | np.ndarray) or len(position) != 3:
        raise EvaluationError("a frame's position has three coordinates <x, y, z>")
    return np.array([float(v) for v in position]) * scale


def _aml_dot(a: Value, b: Value) -> Value:
    if isinstance(a, np.ndarray) and isinstance(b, np.ndarray) and a.shape == b.shape == (4, 4):
        return a @ b
    if isinstance(a, tuple) and isinstance(b, tuple):
        if len(a) != len(b):
            raise EvaluationError(f"DOT of aggregates of {len(a)} and {len(b)} elements")
        return sum(float(x) * float(y) for x, y in zip(a, b, strict=True))
    raise EvaluationError("DOT composes two frames or multiplies two aggregates")


def _divide(a: Value, b: Value) -> Value:
    if b == 0:
        raise EvaluationError("division by zero")
    return a / b


def _aml_neg(a: Value) -> Value:
    return tuple(_aml_neg(x) for x in a) if isinstance(a, tuple) else -a


def _equal(a: Value, b: Value) -> bool:
    if isinstance(a, tuple) or isinstance(b, tuple):
        return (
            isinstance(a, tuple)
            and isinstance(b, tuple)
            and len(a) == len(b)
            and all(_equal(x, y) for x, y in zip(a, b, strict=True))
        )
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return bool(np.array_equal(a, b))
    return bool(a == b)


def _unit_vector(v: Value) -> Value:
    norm = float(np.linalg.norm(v))
    if norm < 1e-12:
        raise EvaluationError("UNIT of a zero vector")
    return v / norm


def _power(a: Value, b: Value) -> Value:
    try:
        result = a**b
    except (OverflowError, ZeroDivisionError) as exc:
        raise EvaluationError(f"{a:g}^{b:g}: {exc}") from None
    if isinstance(result, complex):
        raise EvaluationError(f"{a:g}^{b:g} is not a real number")
    return result


def _checked(name: str, fn: Callable[[float], float]) -> Callable[[float], float]:
    def apply(x: float) -> float:
        try:
            return fn(x)
        except (ValueError, OverflowError):
            raise EvaluationError(f"{name}({x:g}) is not defined") from None

    return apply


def _truth(flag: bool) -> float:
    return 1.0 if flag else 0.0


def _item(value: Value, *indices: Value) -> Value:
    for i in indices:
        if not isinstance(i, int | float) or not math.isfinite(i):
            raise EvaluationError(f"an index must be a finite number, not {i}")
        k = int(i)
        if not isinstance(value, tuple) or not 1 <= k <= len(value):
            raise EvaluationError(f"index {k} outside the aggregate")
        value = value[k - 1]
    return value


FUNCTIONS: Mapping[str, Callable[..., Value]] = {
    "vector": lambda x, y, z: np.array([x, y, z], dtype=float),
    "rot": lambda axis, angle: rot_axis(axis, angle),
    "frame": lambda r, p: homogeneous(r, p),
    "trans": lambda r, p: homogeneous(r, p),
    "mul": lambda a, b: a * b,
    "div": _divide,
    "eq": lambda a, b: _truth(a == b),
    "ne": lambda a, b: _truth(a != b),
    "lt": lambda a, b: _truth(a < b),
    "gt": lambda a, b: _truth(a > b),
    "le": lambda a, b: _truth(a <= b),
    "ge": lambda a, b: _truth(a >= b),
    "eq_v": lambda a, b: _truth(bool(np.array_equal(a, b))),
    "ne_v": lambda a, b: _truth(not np.array_equal(a, b)),
    "and": lambda a, b: _truth(bool(a) and bool(b)),
    "or": lambda a, b: _truth(bool(a) or bool(b)),
    "not": lambda a: _truth(not a),
    "min": min,
    "max": max,
    "add": _plus,
    "sub": lambda a, b: a - b,
    "neg": lambda a: -a,
    "mul_sv": lambda s, v: s * v,
    "mul_vs": lambda v, s: v * s,
    "div_vs": _divide,
    "add_v": lambda a, b: a + b,
    "sub_v": lambda a, b: a - b,
    "neg_v": lambda a: -a,
    "cross": lambda a, b: np.cross(a, b),
    "dot": lambda a, b: float(np.dot(a, b)),
    "norm": lambda v: float(np.linalg.norm(v)),
    "abs": abs,
    "rot_mul_rot": lambda a, b: a @ b,
    "rot_mul_v": lambda r, v: r @ v,
    "rot_inv": lambda r: r.T,
    "pose_mul_pose": lambda a, b: a @ b,
    "pose_mul_v": lambda t, v: t[:3, :3] @ v + t[:3, 3],
    "pose_add_v": lambda t, v: homogeneous(t[:3, :3], t[:3, 3] + v),
    "pose_sub_v": lambda t, v: homogeneous(t[:3, :3], t[:3, 3] - v),
    "v_add_pose": lambda v, t: homogeneous(t[:3, :3], t[:3, 3] + v),
    "pose_inv": rigid_inverse,
    "arrow": lambda a, b: rigid_inverse(a) @ b,
    "v_wrt": lambda v, t: t[:3, :3] @ v,
    "rot_wrt": lambda r, t: t[:3, :3] @ r @ t[:3, :3].T,
    "pose_wrt": lambda a, t: t @ a,
    "pos": lambda t: t[:3, 3].copy(),
    "orient": lambda t: t[:3, :3].copy(),
    "sin": math.sin,
    "cos": math.cos,
    "tan": math.tan,
    "asin": _checked("ASIN", math.asin),
    "acos": _checked("ACOS", math.acos),
    "atan2": math.atan2,
    "sqrt": _checked("SQRT", math.sqrt),
    "exp": _checked("EXP", math.exp),
    "log": _checked("LOG", math.log),
    "pow": _power,
    "int": lambda x: float(math.trunc(x)),
    "unit": _unit_vector,
    "rot_axis": lambda r: axis_angle(r)[0],
    "rot_angle": lambda r: axis_angle(r)[1],
    "xcomp": lambda v: float(v[0]),
    "ycomp": lambda v: float(v[1]),
    "zcomp": lambda v: float(v[2]),
    "aml.eulerrot": _euler_rot,
    "aml.vector": _aml_vector,
    "aml.dot": _aml_dot,
    "aml.item": _item,
    "aml.add": _aggregate_op(_plus),
    "aml.sub": _aggregate_op(lambda a, b: a - b),
    "aml.mul": _aggregate_op(lambda a, b: a * b),
    "aml.div": _aggregate_op(_divide),
    "aml.neg": _aml_neg,
    "aml.eq": lambda a, b: _truth(_equal(a, b)),
    "aml.ne": lambda a, b: _truth(not _equal(a, b)),
    "aml.lt": lambda a, b: _truth(a < b),
    "aml.gt": lambda a, b: _truth(a > b),
    "aml.le": lambda a, b: _truth(a <= b),
    "aml.ge": lambda a, b: _truth(a >= b),
    # AML's numeric routines work in degrees
    "aml.sqrt": _checked("SQRT", math.sqrt),
    "aml.abs": abs,
    "aml.sin": lambda a: math.sin(math.radians(a)),
    "aml.cos": lambda a: math.cos(math.radians(a)),
    "aml.tan": lambda a: math.tan(math.radians(a)),
    "aml.atan2": lambda y, x: math.degrees(math.atan2(y, x)),
    "aml.size": lambda a: float(len(a)) if isinstance(a, tuple) else 1.0,
}


def evaluate(expr: ir.Expr, env: Mapping[int, Value] | None = None) -> Value:
    """The value of ``expr``; ``env`` maps variable uids to values."""
    env = env or {}
    if isinstance(expr, ir.Const):
        return expr.value
    if isinstance(expr, ir.Global):
        make = GLOBALS.get(expr.name)
        if make is None:
            raise NeedsRobot(expr.name)
        return make()
    if isinstance(expr, ir.Var):
        if expr.uid not in env:
            raise EvaluationError(f"'{expr.name}' has no value yet")
        return env[expr.uid]
    if isinstance(expr, ir.Aggregate):
        return aggregate(tuple(evaluate(i, env) for i in expr.items))
    if isinstance(expr, ir.Conditional):
        return evaluate(expr.then if evaluate(expr.condition, env) else expr.else_, env)
    if isinstance(expr, ir.Apply):
        fn = FUNCTIONS.get(expr.fn)
        if fn is None:
            raise NeedsRobot(expr.fn)
        return fn(*(evaluate(a, env) for a in expr.args))
    raise NeedsRobot(type(expr).__name__)


def replaced(aggregate: Value, indices: list[int], value: Value) -> Value:
    """``aggregate`` with the element at ``indices`` (1-based) replaced by ``value``."""
    if not indices:
        return value
    k = indices[0]
    if not isinstance(aggregate, tuple) or not 1 <= k <= len(aggregate):
        raise EvaluationError(f"index {k} outside the aggregate")
    items = list(aggregate)
    items[k - 1] = replaced(items[k - 1], indices[1:], value)
    return tuple(items)


def assignments(program: ir.Program) -> dict[str, Value]:
    """Run a program's top-level assignments that need no robot; variable name → value.

    Used to compare what programs compute (e.g. the seed's AL and AML frames); statements
    that need the cell are skipped.
    """
    env: dict[int, Value] = {}
    names: dict[str, Value] = {}

    def run(body: tuple[ir.Stmt, ...]) -> None:
        for stmt in body:
            if isinstance(stmt, ir.Block):
                run(stmt.body)
            elif isinstance(stmt, ir.Assign):
                try:
                    value = evaluate(stmt.value, env)
                    if isinstance(stmt.target, ir.Element):
                        target = stmt.target.array
                        indices = [int(evaluate(i, env)) for i in stmt.target.indices]
                        value = replaced(env.get(target.uid), indices, value)
                    else:
                        target = stmt.target
                except NeedsRobot:
                    continue
                env[target.uid] = value
                names[target.name] = value

    run(program.body)
    return names
