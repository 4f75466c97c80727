"""``--measure FIELD`` (a figure of each run's report, tabulated) and ``--require FIELD=LOW:HIGH``.

A field is a dotted path into the run report (docs/pages/execution.md), in the report's units
(mm, degrees, seconds): ``sim_time_s``, ``statements_executed``, ``objects.tornillo.position_mm.z``
(``x``, ``y``, ``z`` index a list, as do 0, 1, 2 …), ``arms.barm.joints.2``, ``final.gripper_mm``,
``final.tool_frame.2.3``. Two fields read what the program PRINTed: ``print.N`` is the first
number of its N-th PRINT line (1 the first, -1 the last), ``print.N.K`` the K-th number of that
line; ``printed`` is the text of its last PRINT line.

A requirement makes an ``ok`` run ``unmet`` when the field is outside LOW…HIGH (either may be
left out: ``:65mm``); its numbers may carry a unit of the field's (mm for ``…_mm`` fields,
s for ``…_s``, degrees for joints).
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from robolang import units
from robolang.app.errors import BadInput
from robolang.sweep.spec import split_assignment, written

#: The report's top-level fields a measure may start with.
FIELDS = ("sim_time_s", "statements_executed", "exit_code", "objects", "arms", "final", "print", "printed")
_INDEX = {"x": 0, "y": 1, "z": 2}
_NUMBERS = re.compile(r"[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?")


class MeasureError(BadInput):
    """A ``--measure`` or ``--require`` that cannot be read: one line, exit 2."""


@dataclass(frozen=True)
class Measure:
    """A report field: its text and its path."""

    field: str
    path: tuple[str, ...]

    @property
    def text(self) -> bool:
        """True for ``printed`` (a string column); the others are numbers."""
        return self.path == ("printed",)


def parse_measure(text: str, bodies: Sequence[str] = (), arms: Sequence[str] = ()) -> Measure:
    """A measure; a field the report cannot have is a MeasureError (``bodies``/``arms``: the cell's)."""
    field = text.strip()
    path = tuple(field.split("."))
    where = f"--measure {field}"
    if not field or any(not p for p in path):
        raise MeasureError(f"{where}: write a dotted report field (e.g. objects.tornillo.position_mm.z)")
    if path[0] not in FIELDS:
        raise MeasureError(f"{where}: the report has no field {path[0]!r} (it has: {', '.join(FIELDS)})")
    if path[0] == "print":
        if len(path) not in (2, 3) or not all(re.fullmatch(r"-?[1-9]\d*", p) for p in path[1:]):
            raise MeasureError(f"{where}: write print.N (the N-th PRINT line's first number) or print.N.K")
    elif path[0] == "objects" and bodies and (len(path) < 2 or path[1].lower() not in bodies):
        which = path[1] if len(path) > 1 else ""
        raise MeasureError(
            f"{where}: the cell has no body {which!r} (its bodies: {', '.join(bodies) or 'none'})"
        )
    elif path[0] == "arms" and arms and (len(path) < 2 or path[1].lower() not in arms):
        which = path[1] if len(path) > 1 else ""
        raise MeasureError(f"{where}: the cell has no arm {which!r} (its arms: {', '.join(arms)})")
    return Measure(field, path)


def field_unit(measure: Measure) -> units.Unit | None:
    """The unit a field is reported in (None: a plain number, or the PRINT's own)."""
    last = next((p for p in reversed(measure.path) if not p.isdigit() and p not in _INDEX), "")
    if last.endswith("_mm") or last == "tool_frame":
        return units.unit("mm")
    if last.endswith("_s"):
        return units.unit("s")
    if last == "joints":
        return units.unit("deg")
    return None


def _printed(report: Mapping[str, Any]) -> list[str]:
    return [
        str(e.get("text", ""))
        for e in report.get("events") or ()
        if isinstance(e, Mapping) and e.get("kind") == "print"
    ]


def extract(report: Mapping[str, Any], measure: Measure) -> float | str | None:
    """The field's value in ``report`` (None when the run has no such value)."""
    if measure.text:
        lines = _printed(report)
        return lines[-1] if lines else None
    if measure.path[0] == "print":
        lines = _printed(report)
        n = int(measure.path[1])
        k = int(measure.path[2]) if len(measure.path) == 3 else 1
        if not (-len(lines) <= n <= len(lines)):
            return None
        numbers = _NUMBERS.findall(lines[n - 1 if n > 0 else n])
        return float(numbers[k - 1]) if 0 < k <= len(numbers) else None
    node: Any = report
    for part in measure.path:
        if isinstance(node, Mapping):
            node = next((v for key, v in node.items() if str(key).lower() == part.lower()), None)
        elif isinstance(node, list):
            i = _INDEX.get(part, int(part) if part.lstrip("-").isdigit() else None)
            node = node[i] if i is not None and -len(node) <= i < len(node) else None
        else:
            return None
    if isinstance(node, bool) or not isinstance(node, int | float):
        return None
    return float(node) if math.isfinite(node) else None


@dataclass(frozen=True)
class Requirement:
    """``FIELD=LOW:HIGH``: an ok run whose field lies outside is ``unmet`` (bounds in the field's unit)."""

    measure: Measure
    low: float | None
    high: float | None
    text: str

    def failure(self, report: Mapping[str, Any]) -> str | None:
        """Why the run does not meet it, or None."""
        value = extract(report, self.measure)
        if not isinstance(value, float):
            return f"{self.measure.field} is not in the report"
        if (self.low is not None and value < self.low) or (self.high is not None and value > self.high):
            return f"{self.measure.field} = {value:g}, not in {self.text}"
        return None


def parse_requirement(text: str, bodies: Sequence[str] = (), arms: Sequence[str] = ()) -> Requirement:
    """``FIELD=LOW:HIGH`` (``--require``); units convert to the field's."""
    name, bounds = split_assignment(text, "--require")
    measure = parse_measure(name, bodies, arms)
    if measure.text:
        raise MeasureError(f"--require {text}: printed is text; require a number (print.N)")
    low_text, sep, high_text = bounds.partition(":")
    if not sep or (not low_text.strip() and not high_text.strip()):
        raise MeasureError(f"--require {text}: write FIELD=LOW:HIGH (either bound may be left out)")
    unit = field_unit(measure)
    where = f"--require {text}"

    def bound(part: str) -> float | None:
        if not part.strip():
            return None
        w = written(part, where)
        if w.unit is None:
            return w.value
        target = unit or units.DISPLAY_UNITS.get(w.unit.dim)
        if target is None or target.dim != w.unit.dim:
            shown = unit.name if unit is not None else "a plain number"
            raise MeasureError(f"{where}: {measure.field} is in {shown}, not {w.unit.dim.name}")
        return w.unit.to_si(w.value) / target.scale

    low, high = bound(low_text), bound(high_text)
    if low is not None and high is not None and low > high:
        raise MeasureError(f"{where}: LOW is above HIGH")
    return Requirement(measure, low, high, bounds)
