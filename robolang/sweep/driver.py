"""A whole sweep: the journal (and what ``--resume`` keeps), the runs on Dask, the table and the pictures."""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from robolang.sweep.cluster import Where, run_cases
from robolang.sweep.pictures import pictures
from robolang.sweep.plan import Plan
from robolang.sweep.results import Journal, counts, table_rows, working_region, write_table


@dataclass(frozen=True)
class Finished:
    """What a sweep did: its rows (case order), the runs it ran now and kept, its files, its time."""

    rows: list[dict[str, Any]]
    ran: int
    kept: int
    files: list[Path]
    wall_s: float
    counts: dict[str, int] = field(default_factory=dict)
    region: list[str] = field(default_factory=list)
    run_wall_s: float = 0.0  # the runs' own wall time, summed (the workers' busy time)


def title(plan: Plan) -> str:
    """How the pictures name the sweep."""
    names = plan.study.programs
    what = names[0] if len(names) == 1 else f"{len(names)} programs"
    cell = f" in {plan.cell.name}" if plan.cell is not None else ""
    return f"robolang sweep {what}{cell} ({plan.study.backend})"


def run_sweep(
    plan: Plan,
    where: Where,
    out: Path,
    resume: bool = False,
    progress: Callable[[Mapping[str, Any]], None] | None = None,
    started: Callable[[int, int], None] | None = None,
) -> Finished:
    """Run the plan's cases not already in ``out`` (``resume``) and write the outputs there.

    ``started(todo, kept)`` is told how many runs remain; ``progress(row)`` sees each row as it
    comes. A KeyboardInterrupt leaves the journal with every finished row (``--resume`` goes on).
    """
    t0 = time.perf_counter()
    journal = Journal(out, plan, resume)
    kept = len(journal.rows)
    todo = [c for c in plan.cases if c.index not in journal.rows]
    if started is not None:
        started(len(todo), kept)
    busy = [0.0]

    def on_row(row: dict[str, Any]) -> None:
        busy[0] += float(row.pop("_wall_s", 0.0) or 0.0)
        journal.add(row)
        if progress is not None:
            progress(row)

    try:
        run_cases(todo, where, on_row, key=f"robolang-sweep-{_key(plan)}")
    finally:
        journal.close()
    rows = table_rows(plan, journal.rows)
    files = [
        out / "runs.jsonl",
        *write_table(plan, journal.rows, out),
        *pictures(plan, rows, out, title(plan)),
    ]
    return Finished(
        rows,
        len(todo),
        kept,
        files,
        time.perf_counter() - t0,
        counts(rows),
        working_region(plan, rows),
        busy[0],
    )


def _key(plan: Plan) -> str:
    import hashlib
    import json

    return hashlib.sha256(json.dumps(plan.identity, sort_keys=True).encode()).hexdigest()[:12]
