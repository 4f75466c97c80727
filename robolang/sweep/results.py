"""A sweep's outputs in ``--out DIR``: the journal, the table (Parquet and CSV), the summary.

* ``runs.jsonl``: one line per finished run, appended (and flushed) as each run ends, so an
  interrupted sweep loses nothing; ``--resume`` keeps its rows (all but ``failed``) and runs the
  rest.
* ``sweep.json``: the sweep's identity (programs and cell by content, values, options);
  ``--resume`` refuses a folder that holds another sweep.
* ``results.parquet`` and ``results.csv``: the table, one row per case in case order, columns
  ``case``, [``program``], the varied names in the user's units (``bloque.at.x [mm]``),
  ``outcome``, ``code``, ``line``, ``message``, ``sim_time_s``, ``statements`` and the measures.
  Nothing that depends on the machine or the order the runs finished in is in it: the same
  sweep writes the same table.
"""

from __future__ import annotations

import contextlib
import csv
import json
import math
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import IO, Any

from robolang.app.errors import BadInput, OutputFailure
from robolang.sweep.case import OUTCOMES
from robolang.sweep.plan import Plan

JOURNAL = "runs.jsonl"
IDENTITY = "sweep.json"
PARQUET = "results.parquet"
CSV = "results.csv"
FIXED = ("outcome", "code", "line", "message", "sim_time_s", "statements")


def columns(plan: Plan) -> list[tuple[str, str]]:
    """The table's columns and their types (``int``, ``float``, ``str``), in order."""
    out: list[tuple[str, str]] = [("case", "int")]
    if plan.study.many:
        out.append(("program", "str"))
    out += [(v.spec.column, "float") for v in plan.variables]
    out += [
        ("outcome", "str"),
        ("code", "str"),
        ("line", "int"),
        ("message", "str"),
        ("sim_time_s", "float"),
        ("statements", "int"),
    ]
    out += [(m.field, "str" if m.text else "float") for m in plan.measures]
    return out


class Journal:
    """``runs.jsonl``: finished rows, one JSON line each, flushed as they come."""

    def __init__(self, folder: Path, plan: Plan, resume: bool) -> None:
        self.path = folder / JOURNAL
        self.rows: dict[int, dict[str, Any]] = {}
        identity_path = folder / IDENTITY
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise BadInput(f"--out {folder}: cannot make the folder ({exc.strerror or exc})") from None
        if resume:
            self.rows = _resumed(folder, plan)
        try:
            identity_path.write_text(json.dumps(plan.identity, indent=2) + "\n", encoding="utf-8")
            self._file: IO[str] = self.path.open("w", encoding="utf-8")
        except OSError as exc:
            raise OutputFailure(f"cannot write in {folder}: {exc.strerror or exc}") from None
        for row in self.rows.values():  # the kept rows, rewritten: a torn last line is gone
            self._file.write(json.dumps(row, allow_nan=False) + "\n")
        self._file.flush()

    def add(self, row: Mapping[str, Any]) -> None:
        """Keep a finished row (written at once)."""
        clean = {k: _json_value(v) for k, v in row.items()}
        self.rows[int(clean["case"])] = clean
        try:
            self._file.write(json.dumps(clean, allow_nan=False) + "\n")
            self._file.flush()
        except OSError as exc:
            raise OutputFailure(f"cannot write {self.path}: {exc.strerror or exc}") from None

    def close(self) -> None:
        """Close the file."""
        with contextlib.suppress(OSError):
            self._file.close()


def _json_value(v: Any) -> Any:
    if isinstance(v, float) and not math.isfinite(v):
        return None
    return v


def _resumed(folder: Path, plan: Plan) -> dict[int, dict[str, Any]]:
    """The finished rows of an earlier run of the same sweep in ``folder`` (``failed`` ones left out)."""
    identity_path, journal = folder / IDENTITY, folder / JOURNAL
    if not identity_path.is_file() or not journal.is_file():
        raise BadInput(f"--resume: {folder} holds no sweep to continue (no {IDENTITY} and {JOURNAL})")
    try:
        earlier = json.loads(identity_path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise BadInput(f"--resume: cannot read {identity_path}: {exc}") from None
    if earlier != plan.identity:
        differ = sorted(
            k for k in set(earlier) | set(plan.identity) if earlier.get(k) != plan.identity.get(k)
        )
        raise BadInput(
            f"--resume: {folder} holds another sweep (it differs in: {', '.join(differ)}); "
            "give another --out or leave --resume out to start again"
        )
    rows: dict[int, dict[str, Any]] = {}
    with journal.open(encoding="utf-8") as f:
        for text in f:
            try:
                row = json.loads(text)
            except ValueError:
                continue  # the line a killed sweep was writing
            if (
                isinstance(row, dict)
                and isinstance(row.get("case"), int)
                and row.get("outcome") != "failed"
                and 0 <= row["case"] < len(plan.cases)
            ):
                rows[row["case"]] = row
    return rows


def table_rows(plan: Plan, rows: Mapping[int, Mapping[str, Any]]) -> list[dict[str, Any]]:
    """The rows in case order with exactly the table's columns."""
    names = [name for name, _ in columns(plan)]
    return [{name: rows[i].get(name) for name in names} for i in sorted(rows)]


def write_table(plan: Plan, rows: Mapping[int, Mapping[str, Any]], folder: Path) -> list[Path]:
    """Write results.parquet and results.csv; returns their paths."""
    import pyarrow as pa
    import pyarrow.parquet as pq  # type: ignore[import-untyped]

    ordered = table_rows(plan, rows)
    kinds = {"int": pa.int64(), "float": pa.float64(), "str": pa.string()}
    cols = columns(plan)
    arrays = [pa.array([_typed(r[name], kind) for r in ordered], type=kinds[kind]) for name, kind in cols]
    table = pa.Table.from_arrays(arrays, schema=pa.schema([(name, kinds[kind]) for name, kind in cols]))
    parquet, text = folder / PARQUET, folder / CSV
    try:
        pq.write_table(table, parquet)
        with text.open("w", encoding="utf-8", newline="") as f:
            writer = csv.writer(f)
            writer.writerow([name for name, _ in cols])
            for r in ordered:
                writer.writerow(["" if r[name] is None else _csv(r[name]) for name, _ in cols])
    except OSError as exc:
        raise OutputFailure(f"cannot write the table in {folder}: {exc.strerror or exc}") from None
    return [parquet, text]


def _typed(value: Any, kind: str) -> Any:
    if value is None:
        return None
    if kind == "int":
        return int(value)
    if kind == "float":
        return float(value) if isinstance(value, int | float) and not isinstance(value, bool) else None
    return str(value)


def _csv(value: Any) -> str:
    return repr(value) if isinstance(value, float) else str(value)


def counts(rows: Iterable[Mapping[str, Any]]) -> dict[str, int]:
    """Runs per outcome class, in the classes' order."""
    c = Counter(str(r.get("outcome")) for r in rows)
    return {k: c[k] for k in (*OUTCOMES, *sorted(set(c) - set(OUTCOMES))) if c[k]}


def working_region(plan: Plan, rows: Sequence[Mapping[str, Any]]) -> list[str]:
    """What the ``ok`` runs span: for each varied name, the lowest and highest value that worked.

    One line per name; for a grid name also whether every value between worked (``all of``)
    or only some (the ok values listed when few).
    """
    ok = [r for r in rows if r.get("outcome") == "ok"]
    lines = []
    for v in plan.variables:
        col, unit = v.spec.column, v.spec.unit
        good = sorted({float(r[col]) for r in ok if isinstance(r.get(col), int | float)})
        if not good:
            lines.append(f"{v.spec.name}: no value worked")
            continue
        span = f"{good[0]:g} … {good[-1]:g}{(' ' + unit) if unit else ''}"
        if v.spec.sampled:
            lines.append(f"{v.spec.name}: ok runs from {span}")
            continue
        if len(good) == 1:
            lines.append(f"{v.spec.name}: ok at {good[0]:g}{(' ' + unit) if unit else ''} only")
            continue
        every = [v.spec.shown(x) for x in v.spec.values]
        inside = [x for x in every if good[0] <= x <= good[-1]]
        if inside == good:
            lines.append(f"{v.spec.name}: ok from {span} (every value between)")
        else:
            listed = ", ".join(f"{x:g}" for x in good) if len(good) <= 12 else f"{len(good)} values"
            lines.append(f"{v.spec.name}: ok at {listed}{(' ' + unit) if unit else ''} (within {span})")
    return lines
