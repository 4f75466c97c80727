"""What a sweep varies: ``NAME=SPEC`` in the user's units (a grid, a list or a distribution).

A spec is one of

* a range ``FROM:TO:STEP`` (``-3mm:3mm:1mm``; TO is included when the steps land on it),
* a list ``A,B,C`` (``0.3,0.6,1.0`` or ``20g,30g``),
* a distribution ``normal(MEAN, SD)`` or ``uniform(LOW, HIGH)``, drawn ``--samples`` times.

Every number may carry a unit (``mm``, ``in``, ``deg``, ``kg``, ``oz``, ``N/mm`` …: the units
of :mod:`robolang.units`); a number written without one takes the unit written elsewhere in the
same spec (``-3:3:1mm`` is in mm). A spec has one dimension; whether it fits what it varies is
checked when the name is resolved (:mod:`robolang.sweep.cellpath`, :mod:`robolang.sweep.constants`).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from robolang import units
from robolang.app.errors import BadInput

#: The most runs a grid may have (a typo like ``0:1000mm:0.001mm`` is refused, not started).
MAX_RUNS = 1_000_000

_NUMBER = re.compile(r"^\s*([-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")
_CALL = re.compile(r"^\s*(normal|uniform)\s*\((.*)\)\s*$", re.IGNORECASE)
_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*(\.[A-Za-z0-9_]+)*$")


class SpecError(BadInput):
    """A ``--vary`` or ``--set`` that cannot be read: a one-line message (exit 2)."""


@dataclass(frozen=True)
class Written:
    """A number as the user wrote it: its value and its unit (None: no unit written)."""

    value: float
    unit: units.Unit | None


@dataclass(frozen=True)
class Spec:
    """The values of one varied name, in SI and as the user reads them (``unit``).

    ``kind`` is ``grid`` (``values``: every value, in order) or ``normal`` / ``uniform``
    (``params``: mean and SD, or low and high, SI). ``unit`` is the unit written ("" for a
    plain number) and ``scale`` its SI factor; ``dim`` the dimension (dimensionless for plain
    numbers).
    """

    name: str
    text: str
    kind: str
    values: tuple[float, ...] = ()
    params: tuple[float, float] = (0.0, 0.0)
    unit: str = ""
    scale: float = 1.0
    dim: units.Dim = units.DIMENSIONLESS

    @property
    def sampled(self) -> bool:
        """True for a distribution (drawn ``--samples`` times)."""
        return self.kind != "grid"

    def shown(self, si: float) -> float:
        """An SI value in the spec's unit, as the table and the pictures show it."""
        return _tidy(si / self.scale)

    @property
    def column(self) -> str:
        """The table's column for this name: ``bloque.at.x [mm]``."""
        return f"{self.name} [{self.unit}]" if self.unit else self.name

    def describe(self) -> dict[str, object]:
        """The spec as plain data (the sweep's identity, written to sweep.json)."""
        return {"name": self.name, "spec": self.text, "kind": self.kind, "unit": self.unit}


def _tidy(x: float) -> float:
    """``x`` without the last bits of float noise (0.30000000000000004 → 0.3) and without -0."""
    if x == 0 or not math.isfinite(x):
        return 0.0 if x == 0 else x
    digits = 12 - math.floor(math.log10(abs(x)))
    return float(round(x, max(0, digits))) + 0.0


def split_assignment(text: str, option: str) -> tuple[str, str]:
    """``NAME=SPEC`` → (NAME, SPEC); a malformed one is a SpecError naming the option."""
    name, sep, spec = text.partition("=")
    name = name.strip()
    if not sep or not name or not spec.strip():
        raise SpecError(f"{option} {text!r}: write NAME=VALUES (e.g. {option} bloque.at.x=-3mm:3mm:1mm)")
    if not _NAME.match(name):
        raise SpecError(f"{option} {text!r}: {name!r} is not a name or a dotted path (bloque.at.x)")
    return name, spec.strip()


def written(text: str, where: str) -> Written:
    """One number with its optional unit (``-3mm``, ``0.5 in``, ``20N/mm``, ``−2``)."""
    clean = text.replace("−", "-").strip()
    m = _NUMBER.match(clean)
    if m is None:
        raise SpecError(f"{where}: {text.strip()!r} is not a number with an optional unit (e.g. -3mm)")
    value = float(m.group(1))
    if not math.isfinite(value):
        raise SpecError(f"{where}: {text.strip()!r} is not a finite number")
    if not m.group(2):
        return Written(value, None)
    try:
        u = units.unit(m.group(2))
    except ValueError as exc:
        raise SpecError(f"{where}: {exc}") from None
    return Written(value, u)


def _common_unit(items: list[Written], where: str) -> units.Unit | None:
    """The unit numbers without one take: the first written; all written ones of one dimension."""
    given = [w.unit for w in items if w.unit is not None]
    if not given:
        return None
    first = given[0]
    for u in given[1:]:
        if u.dim != first.dim:
            raise SpecError(
                f"{where}: {first.name} ({first.dim.name}) and {u.name} ({u.dim.name}) "
                "do not measure the same thing"
            )
    return first


def _si(w: Written, common: units.Unit | None) -> float:
    u = w.unit or common
    return w.value * (u.scale if u is not None else 1.0)


def parse_spec(name: str, text: str, where: str | None = None) -> Spec:
    """The values ``text`` says for ``name`` (``where`` prefixes messages; default ``--vary NAME=…``)."""
    at = where or f"--vary {name}={text}"
    call = _CALL.match(text)
    if call is not None:
        return _distribution(name, text, call.group(1).lower(), call.group(2), at)
    if ":" in text:
        return _range(name, text, at)
    parts = text.split(",")
    if any(not p.strip() for p in parts):
        raise SpecError(f"{at}: an empty value in the list (write A,B,C)")
    items = [written(p, at) for p in parts]
    common = _common_unit(items, at)
    values = tuple(_si(w, common) for w in items)
    if len(set(values)) != len(values):
        raise SpecError(f"{at}: a value is listed twice")
    return _spec(name, text, "grid", values, (0.0, 0.0), common)


def _spec(
    name: str,
    text: str,
    kind: str,
    values: tuple[float, ...],
    params: tuple[float, float],
    common: units.Unit | None,
) -> Spec:
    unit = common.name if common is not None else ""
    scale = common.scale if common is not None else 1.0
    dim = common.dim if common is not None else units.DIMENSIONLESS
    return Spec(name, text, kind, values, params, unit, scale, dim)


def _range(name: str, text: str, at: str) -> Spec:
    parts = text.split(":")
    if len(parts) != 3:
        raise SpecError(f"{at}: a range is FROM:TO:STEP (e.g. -3mm:3mm:1mm)")
    items = [written(p, at) for p in parts]
    common = _common_unit(items, at)
    scale = common.scale if common is not None else 1.0
    lo, hi, step = (_si(w, common) / scale for w in items)  # in the spec's unit, as written
    if step == 0:
        raise SpecError(f"{at}: the STEP is zero")
    if (hi - lo) * step < 0:
        raise SpecError(f"{at}: a STEP of {step:g} never goes from {lo:g} to {hi:g}")
    count = math.floor((hi - lo) / step + 1e-9) + 1
    if count > MAX_RUNS:
        raise SpecError(f"{at}: {count} values; a sweep has at most {MAX_RUNS}")
    values = tuple(_tidy(lo + k * step) * scale for k in range(count))
    return _spec(name, text, "grid", values, (0.0, 0.0), common)


def _distribution(name: str, text: str, kind: str, inside: str, at: str) -> Spec:
    parts = inside.split(",")
    if len(parts) != 2 or not all(p.strip() for p in parts):
        shape = "normal(MEAN, SD)" if kind == "normal" else "uniform(LOW, HIGH)"
        raise SpecError(f"{at}: write {shape}")
    items = [written(p, at) for p in parts]
    common = _common_unit(items, at)
    a, b = (_si(w, common) for w in items)
    if kind == "normal" and b <= 0:
        raise SpecError(f"{at}: the standard deviation must be positive")
    if kind == "uniform" and not a < b:
        raise SpecError(f"{at}: uniform(LOW, HIGH) needs LOW < HIGH")
    return _spec(name, text, kind, (), (a, b), common)


def parse_value(name: str, text: str, where: str) -> Spec:
    """A ``--set NAME=VALUE``: one value (a grid of one)."""
    spec = parse_spec(name, text, where)
    if spec.kind != "grid" or len(spec.values) != 1:
        raise SpecError(f"{where}: --set takes one value (use --vary for several)")
    return spec


def draw(spec: Spec, samples: int, seed: int, index: int) -> tuple[float, ...]:
    """``samples`` values of a distribution (SI): the same for the same seed and variable index."""
    import numpy as np

    rng = np.random.default_rng([seed, index])
    a, b = spec.params
    out = rng.normal(a, b, samples) if spec.kind == "normal" else rng.uniform(a, b, samples)
    return tuple(float(v) for v in out)
