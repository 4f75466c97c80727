"""Value types of robot programs: dimensioned scalars and vectors, rotations, frames, transes, events.

A scalar or vector type carries a :class:`~robolang.units.Dim`, or ``None`` for a value that
takes any dimension: the literal ``0`` and ``nilvect`` (zero is a distance, a force, a time …).
A declared ``SCALAR``/``VECTOR`` without a dimension word also starts as ``None`` and gets its
dimension from the first assignment that has one.
"""

from __future__ import annotations

from dataclasses import dataclass

from robolang.units import DIMENSIONLESS, Dim


def dim_text(dim: Dim | None) -> str:
    """How a dimension reads in a message: ``distance``, ``force``, ``dimensionless``, ``any``."""
    if dim is None:
        return "any-dimension"
    if dim.is_dimensionless:
        return "dimensionless"
    name = dim.name
    return "distance" if name == "length" else name


@dataclass(frozen=True, slots=True)
class ScalarType:
    """A real number with a dimension (``None``: any dimension, see the module doc)."""

    dim: Dim | None = DIMENSIONLESS

    def __str__(self) -> str:
        return f"{dim_text(self.dim)} SCALAR"


@dataclass(frozen=True, slots=True)
class VectorType:
    """A 3-vector whose components share one dimension."""

    dim: Dim | None = DIMENSIONLESS

    def __str__(self) -> str:
        return f"{dim_text(self.dim)} VECTOR"


@dataclass(frozen=True, slots=True)
class RotType:
    """A rotation (3×3 orthonormal)."""

    def __str__(self) -> str:
        return "ROT"


@dataclass(frozen=True, slots=True)
class FrameType:
    """A located coordinate system (can be moved and affixed)."""

    def __str__(self) -> str:
        return "FRAME"


@dataclass(frozen=True, slots=True)
class TransType:
    """A transformation / relation between frames."""

    def __str__(self) -> str:
        return "TRANS"


@dataclass(frozen=True, slots=True)
class EventType:
    """A counting semaphore for SIGNAL / WAIT."""

    def __str__(self) -> str:
        return "EVENT"


@dataclass(frozen=True, slots=True)
class StringType:
    """A string literal (only as an argument of PRINT, PROMPT, ABORT)."""

    def __str__(self) -> str:
        return "string"


@dataclass(frozen=True, slots=True)
class ArrayType:
    """An array of ``element`` with ``rank`` indices."""

    element: Type
    rank: int = 1

    def __str__(self) -> str:
        return f"{self.element} ARRAY[{','.join(':' for _ in range(self.rank))}]"


@dataclass(frozen=True, slots=True)
class AggregateType:
    """An AML aggregate ``<a, b, …>``: ``size`` elements (None when not known statically)."""

    size: int | None = None

    def __str__(self) -> str:
        return "aggregate" if self.size is None else f"aggregate of {self.size}"


@dataclass(frozen=True, slots=True)
class MonitorType:
    """An AML monitor value: made by MONITOR, passed to MOVE/DMOVE, queried by QMONITOR."""

    def __str__(self) -> str:
        return "monitor"


@dataclass(frozen=True, slots=True)
class DynamicType:
    """An AML value whose kind is only known when the program runs (AML is dynamically typed)."""

    def __str__(self) -> str:
        return "value"


@dataclass(frozen=True, slots=True)
class ErrorType:
    """The type of an expression that already has an error: fits anywhere, reports nothing more."""

    def __str__(self) -> str:
        return "<error>"


Type = (
    ScalarType
    | VectorType
    | RotType
    | FrameType
    | TransType
    | EventType
    | StringType
    | ArrayType
    | AggregateType
    | MonitorType
    | DynamicType
    | ErrorType
)

TRUTH = ScalarType(DIMENSIONLESS)
ROT = RotType()
FRAME = FrameType()
TRANS = TransType()
EVENT = EventType()
STRING = StringType()
ERROR = ErrorType()
MONITOR = MonitorType()
DYNAMIC = DynamicType()


def is_pose(t: Type) -> bool:
    """FRAME or TRANS (numerically both homogeneous transforms)."""
    return isinstance(t, FrameType | TransType)
