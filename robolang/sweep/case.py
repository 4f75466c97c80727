"""One run of a sweep: its cell built with the case's values, run through the application layer, classified.

:func:`run_case` is what a Dask worker calls: in its own process, with its own backend (a
PyBullet client of its own), it returns the case's row — the varied values as the user wrote
them, the outcome class, the simulated time and the measured figures.

The outcome classes:

* ``ok`` — the run ended normally (and met every ``--require``);
* ``unmet`` — it ended normally but a ``--require`` is not met, or a task's goal relations do
  not all hold at the end;
* ``aborted`` — the program ABORTed (``message``, ``line``);
* ``error`` — a run-time error (``code`` such as E718, ``line``, ``message``);
* ``check error`` — the program (a task: its synthesis) has errors and did not run;
* ``invalid`` — the case's cell is impossible (a value out of the cell file's ranges);
* ``failed`` — the machinery failed: the worker died (twice) or an internal error; the reason is
  the message. ``--resume`` runs these again.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from robolang.sweep.cellpath import CellFile, Target, build
from robolang.sweep.constants import ConstantError, SetConstants
from robolang.sweep.measure import Measure, Requirement, extract
from robolang.units import Dim

OUTCOMES = ("ok", "unmet", "aborted", "error", "check error", "invalid", "failed")


@dataclass(frozen=True)
class Case:
    """Everything one run needs (picklable: it travels to a worker).

    ``shown``: the varied values as the table shows them (column → value in the user's unit);
    ``cell_values``: (target, SI value) written into the cell; ``constants``: name → SI value.
    """

    index: int
    program: str  # the program file (an absolute path: the workers read it)
    program_shown: str  # as the table names it
    dialect: str | None
    cell: CellFile | None
    backend: str
    max_sim_time: float
    shown: tuple[tuple[str, float], ...] = ()
    cell_values: tuple[tuple[Target, float], ...] = ()
    constants: tuple[tuple[str, float, Dim], ...] = ()
    measures: tuple[Measure, ...] = ()
    requirements: tuple[Requirement, ...] = ()
    many_programs: bool = False


@dataclass
class _Collect:
    """A RunView that keeps what the run showed (nothing is printed on a worker)."""

    diagnostics_seen: list[Any] = field(default_factory=list)
    lines: list[str] = field(default_factory=list)

    def diagnostics(
        self, diagnostics: Sequence[Any], sources: Mapping[str, Any], separate: bool = True
    ) -> None:
        """Keep them."""
        self.diagnostics_seen.extend(diagnostics)

    def event(self, event: Any) -> None:
        """The events are in the result."""

    def line(self, text: str) -> None:
        """Keep it (a task's relations)."""
        self.lines.append(text)


def _outcome(kind: str, message: str = "", code: str = "", line: int | None = None) -> dict[str, Any]:
    return {"outcome": kind, "code": code, "line": line, "message": message}


def run_case(case: Case) -> dict[str, Any]:
    """Run one case and return its row (never raises for the run's own failures)."""
    started = time.perf_counter()
    row: dict[str, Any] = {"case": case.index}
    if case.many_programs:
        row["program"] = case.program_shown
    row.update(dict(case.shown))
    report: dict[str, Any] | None = None
    try:
        outcome, report = _run(case)
    except Exception as exc:  # an interpreter bug: the run failed, the sweep goes on
        outcome = _outcome("failed", f"internal error: {type(exc).__name__}: {exc}")
    row.update(outcome)
    row["sim_time_s"] = None if report is None else report.get("sim_time_s")
    row["statements"] = None if report is None else report.get("statements_executed")
    for m in case.measures:
        row[m.field] = None if report is None else extract(report, m)
    row["_wall_s"] = time.perf_counter() - started
    return row


def _run(case: Case) -> tuple[dict[str, Any], dict[str, Any] | None]:
    from robolang.app.errors import BadInput
    from robolang.app.running import RunRequest, run_program
    from robolang.runtime.executor import RunOptions, RunResult
    from robolang.runtime.report import report as make_report
    from robolang.workcell.cell import CellError

    try:
        cell = build(case.cell, case.cell_values) if case.cell is not None else None
    except CellError as exc:
        return _outcome("invalid", str(exc)), None
    results: list[RunResult] = []
    view = _Collect()
    request = RunRequest(
        file=case.program,
        dialect=case.dialect,
        cell=case.cell.name if case.cell else None,
        backend=case.backend,
        options=RunOptions(max_sim_time=case.max_sim_time),
        loaded_cell=cell,
        edit=SetConstants(case.constants) if case.constants else None,
    )
    try:
        code = run_program(request, view, results.append)
    except ConstantError as exc:
        return _outcome("check error", str(exc)), None
    except BadInput as exc:
        return _outcome("invalid", str(exc)), None
    if not results:
        return _check_error(view), None
    result = results[0]
    doc = make_report(result, case.program_shown, case.backend, cell.name if cell is not None else "")
    return _classify(doc, code, view, case.requirements), doc


def _check_error(view: _Collect) -> dict[str, Any]:
    first = next((d for d in view.diagnostics_seen if getattr(d, "is_error", False)), None)
    if first is None:
        return _outcome("check error", view.lines[-1] if view.lines else "not run")
    return _outcome("check error", first.message, first.code, first.span.line)


def classify(
    report: Mapping[str, Any], requirements: Sequence[Requirement] = (), task_lines: Sequence[str] = ()
) -> dict[str, Any]:
    """The outcome of a run from its report (``task_lines``: a task's relations that do not hold)."""
    status = report.get("status")
    if status == "ok":
        if task_lines:
            return _outcome("unmet", "; ".join(task_lines))
        for r in requirements:
            why = r.failure(report)
            if why is not None:
                return _outcome("unmet", why)
        return _outcome("ok")
    events = [e for e in report.get("events") or () if isinstance(e, Mapping)]
    if status == "aborted":
        abort = next((e for e in reversed(events) if e.get("kind") == "abort"), None)
        return _outcome(
            "aborted", str(report.get("message", "")), "", None if abort is None else abort.get("line")
        )
    for d in report.get("diagnostics") or ():
        if isinstance(d, Mapping) and d.get("severity") == "error":
            return _outcome("error", str(d.get("message", "")), str(d.get("code", "")), d.get("line"))
    error = next((e for e in reversed(events) if e.get("kind") == "error"), None)
    return _outcome("error", str(report.get("message", "")), "", None if error is None else error.get("line"))


def _classify(
    doc: Mapping[str, Any], code: int, view: _Collect, requirements: Sequence[Requirement]
) -> dict[str, Any]:
    unmet = [line.strip() for line in view.lines if " does not: " in line]
    if doc.get("status") == "ok" and code != 0 and not unmet:
        unmet = [line for line in view.lines if "task relations hold" in line]
    return classify(doc, requirements, unmet)
