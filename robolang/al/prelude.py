"""AL's predeclared names: constants, devices, unit names, dimension words, built-in functions.

These live in an outermost scope, not in the lexer (only reserved words are keywords), so a
program may declare its own ``X`` in a block. ``X``/``Y``/``Z`` are the seed's spelling of
``xhat``/``yhat``/``zhat`` (``ROT(Z, 90*grad)``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from robolang.ir import types as t
from robolang.units import LENGTH, NAMED_DIMENSIONS, UNITS, Dim


@dataclass(frozen=True, slots=True)
class Constant:
    """A predeclared constant: a scalar (``value``) or a named global (``value`` None)."""

    name: str
    type: t.Type
    value: float | None = None


@dataclass(frozen=True, slots=True)
class DeviceInfo:
    """An arm (its value is its hand frame) or a hand (its value is the finger opening)."""

    name: str
    kind: str
    arm: str  # the arm this device belongs to

    @property
    def type(self) -> t.Type:
        """FRAME for an arm, distance SCALAR for a hand."""
        return t.FRAME if self.kind == "arm" else t.ScalarType(LENGTH)


_VEC = t.VectorType(Dim())

CONSTANTS: Mapping[str, Constant] = {
    "pi": Constant("pi", t.TRUTH, math.pi),
    "true": Constant("TRUE", t.TRUTH, 1.0),
    "false": Constant("FALSE", t.TRUTH, 0.0),
    "nilrot": Constant("nilrot", t.ROT),
    "niltrans": Constant("niltrans", t.TRANS),
    "nilvect": Constant("nilvect", t.VectorType(None)),
    "nildeproach": Constant("nildeproach", t.VectorType(None)),
    "xhat": Constant("xhat", _VEC),
    "yhat": Constant("yhat", _VEC),
    "zhat": Constant("zhat", _VEC),
    "x": Constant("xhat", _VEC),
    "y": Constant("yhat", _VEC),
    "z": Constant("zhat", _VEC),
    "station": Constant("station", t.FRAME),
    "bpark": Constant("bpark", t.FRAME),
    "ypark": Constant("ypark", t.FRAME),
}

DEVICES: Mapping[str, DeviceInfo] = {
    "barm": DeviceInfo("barm", "arm", "barm"),
    "yarm": DeviceInfo("yarm", "arm", "yarm"),
    "bhand": DeviceInfo("bhand", "hand", "barm"),
    "yhand": DeviceInfo("yhand", "hand", "yarm"),
}

#: Predeclared *variables* (assignable): name → dimensionless scalar.
VARIABLES: Mapping[str, t.Type] = {"speed_factor": t.TRUTH}

#: Unit names usable as identifiers (``N*m`` and the like are not names).
UNIT_NAMES: Mapping[str, tuple[str, float, Dim]] = {
    key: (u.name, u.scale, u.dim) for key, u in UNITS.items() if key.replace("_", "a").isalnum()
}

DIMENSION_WORDS: Mapping[str, Dim] = dict(NAMED_DIMENSIONS)

#: Built-in functions (upper case) with a one-line signature for messages and docs.
FUNCTIONS: Mapping[str, str] = {
    "VECTOR": "VECTOR(x, y, z) → VECTOR (components of one dimension)",
    "ROT": "ROT(axis VECTOR, angle) → ROT",
    "FRAME": "FRAME(ROT, distance VECTOR) → FRAME",
    "TRANS": "TRANS(ROT, distance VECTOR) → TRANS",
    "POS": "POS(FRAME|TRANS) → distance VECTOR",
    "ORIENT": "ORIENT(FRAME|TRANS) → ROT",
    "AXIS": "AXIS(ROT) → VECTOR (unit)",
    "ANGLE": "ANGLE(ROT) → angle",
    "UNIT": "UNIT(VECTOR) → VECTOR (unit)",
    "INV": "INV(ROT|FRAME|TRANS) → ROT|TRANS",
    "SQRT": "SQRT(scalar) → scalar (dimension halved)",
    "ABS": "ABS(scalar) → scalar",
    "SIN": "SIN(angle) → SCALAR",
    "COS": "COS(angle) → SCALAR",
    "TAN": "TAN(angle) → SCALAR",
    "ASIN": "ASIN(SCALAR) → angle",
    "ACOS": "ACOS(SCALAR) → angle",
    "ATAN2": "ATAN2(y, x) → angle (y and x of one dimension)",
    "EXP": "EXP(SCALAR) → SCALAR",
    "LOG": "LOG(SCALAR) → SCALAR",
    "MIN": "MIN(a, b, ...) → scalar",
    "MAX": "MAX(a, b, ...) → scalar",
    "INT": "INT(SCALAR) → SCALAR (truncated toward zero)",
    "XCOMP": "XCOMP(VECTOR) → scalar (extension)",
    "YCOMP": "YCOMP(VECTOR) → scalar (extension)",
    "ZCOMP": "ZCOMP(VECTOR) → scalar (extension)",
    "INPUT": "INPUT(arm) → FRAME (the arm's hand frame now: teaching, as in POINTY)",
    "FORCE": "FORCE(axis VECTOR) → force (wrist sensor along axis)",
    "TORQUE": "TORQUE(axis VECTOR) → torque (wrist sensor about axis)",
}

#: Arm configuration words accepted by WITH CONFIG (an extension for the PUMA).
CONFIG_WORDS: Mapping[str, str] = {
    "lefty": "arm",
    "righty": "arm",
    "above": "elbow",
    "below": "elbow",
    "flip": "wrist",
    "noflip": "wrist",
}

#: Distance used when an approach/departure gives only a direction (a dimensionless vector).
DEFAULT_DEPROACH_M = 3 * 0.0254
