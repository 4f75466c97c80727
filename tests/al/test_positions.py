"""Positions survive from the source to every IR node (checked after a leading newline, Hy style)."""

from __future__ import annotations

from pathlib import Path

import pytest

from robolang.al import check_file, check_text
from robolang.ir import nodes as ir
from robolang.source import NO_SPAN
from tests.al.util import walk

ONE_LINE = (
    "FRAME f; SCALAR ARRAY a[1:2]; EVENT e; f ← bpark; a[1] ← SIN(30*deg); SIGNAL e; "
    'IF a[1] > 0 THEN PRINT("x") ELSE PAUSE 1*seconds; '
    "MOVE barm TO ⊗ - 1*zhat*inches VIA f WHERE DURATION = 1*seconds "
    "WITH APPROACH = 3*zhat*inches WITH DURATION = 2*seconds WITH FORCE(zhat) = -1*ounces "
    "ON FORCE(zhat) > 10*ounces DO STOP barm; "
    'm: DEFER ON bhand < 1*inches DO ABORT("lost it"); ENABLE m'
)


def _nodes_with_spans(program: ir.Program) -> list[object]:
    return [x for x in walk(program) if hasattr(x, "span")]


def test_every_ir_node_of_a_second_line_program_is_on_line_2() -> None:
    checked = check_text("\n" + ONE_LINE)
    assert checked.ok and not checked.diagnostics
    assert checked.program is not None
    nodes = _nodes_with_spans(checked.program)
    assert len(nodes) > 60
    wrong = [(type(x).__name__, x.span) for x in nodes if x.span.line != 2]  # type: ignore[attr-defined]
    assert not wrong
    assert all(x.span.file == "<input>" for x in nodes)  # type: ignore[attr-defined]
    assert all(x.span != NO_SPAN for x in nodes)  # type: ignore[attr-defined]


def _column(fragment: str, occurrence: int = 0) -> int:
    start = -1
    for _ in range(occurrence + 1):
        start = ONE_LINE.index(fragment, start + 1)
    return start + 1


def test_move_parts_have_their_own_columns() -> None:
    checked = check_text("\n" + ONE_LINE)
    assert checked.program is not None
    [stmt] = [s for s in checked.program.body if isinstance(s, ir.MoveStmt)]
    move = stmt.move
    assert (stmt.span.line, stmt.span.column) == (2, _column("MOVE"))
    assert move.span == stmt.span
    assert move.target.span.column == _column("⊗")
    [current] = [x for x in walk(move.target) if isinstance(x, ir.CurrentLocation)]
    assert (current.span.column, current.span.end_column) == (_column("⊗"), _column("⊗") + 1)
    [via] = move.via
    assert (via.span.line, via.span.column) == (2, _column("f WHERE"))
    assert via.pose.span.column == _column("f WHERE")
    assert via.duration is not None and via.duration.span.column == _column("= 1*seconds") + 2
    assert move.approach is not None and move.approach.span.column == _column("3*zhat*inches")
    assert move.duration is not None and move.duration.span.column == _column("WITH DURATION")
    [force] = move.forces
    assert force.span.column == _column("WITH FORCE")
    [monitor] = move.monitors
    assert (monitor.span.line, monitor.span.column) == (2, _column("ON FORCE"))
    assert monitor.condition.span.column == _column("FORCE(zhat) >")
    [action] = monitor.action
    assert isinstance(action, ir.Stop) and action.span.column == _column("STOP barm")
    assert action.span.end_column == _column("STOP barm") + len("STOP barm")


def test_monitor_statement_and_enable_positions() -> None:
    checked = check_text("\n" + ONE_LINE)
    assert checked.program is not None
    [arm] = [s for s in checked.program.body if isinstance(s, ir.ArmMonitor)]
    assert (arm.span.line, arm.span.column) == (2, _column("m: DEFER"))
    assert arm.monitor.span == arm.span
    [abort] = arm.monitor.action
    assert abort.span.column == _column("ABORT")
    [enable] = [s for s in checked.program.body if isinstance(s, ir.Enable)]
    assert enable.span.column == _column("ENABLE m")


def test_each_statement_keeps_its_own_line() -> None:
    text = 'FRAME f;\n\nf ← bpark;\n  MOVE barm TO f\n    WITH DURATION = 2*seconds;\nPRINT("done")\n'
    checked = check_text(text, name="prog.al")
    assert checked.program is not None
    lines = [(type(s).__name__, s.span.line, s.span.column, s.span.file) for s in checked.program.body]
    assert lines == [
        ("Declare", 1, 1, "prog.al"),
        ("Assign", 3, 1, "prog.al"),
        ("MoveStmt", 4, 3, "prog.al"),
        ("Print", 6, 1, "prog.al"),
    ]
    move = checked.program.body[2]
    assert isinstance(move, ir.MoveStmt) and move.span.end_line == 5
    assert move.move.duration is not None and move.move.duration.span.line == 5


def test_implicit_declaration_points_at_the_first_assignment() -> None:
    checked = check_text("\n\n   width ← 2*inches")
    assert checked.program is not None
    declare = checked.program.body[0]
    assert isinstance(declare, ir.Declare)
    assert (declare.span.line, declare.span.column, declare.var.span.line) == (3, 4, 3)


def test_procedure_positions() -> None:
    checked = check_text("\nPROCEDURE p(SCALAR a);\n  PRINT(a);\np(1)")
    assert checked.program is not None
    [proc] = checked.program.procedures
    assert (proc.span.line, proc.span.column) == (2, 1)
    assert proc.params[0].var.span.line == 2
    assert proc.body[0].span.line == 3
    assert checked.program.body[0].span.line == 4


def test_diagnostics_after_a_leading_newline_are_on_line_2() -> None:
    for text in (
        "x1 ← 2*inches + 3*deg",
        "MOVE barm TO bpark WITH DURATON = 1*seconds",
        "x1 ← (1",
        "ENABLE nothing",
    ):
        [d] = check_text("\n" + text).diagnostics
        assert d.span.line == 2, (text, d)
        assert check_text(text).diagnostics[0].span.column == d.span.column


def test_statements_of_a_required_file_name_that_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "world.al").write_text(
        "{ world }\nFRAME feeder;\nfeeder ← FRAME(nilrot, VECTOR(25, 20, 0)*inches);\n"
        "ON FORCE(zhat) > 1*ounces DO STOP\n",
        encoding="utf-8",
    )
    (tmp_path / "main.al").write_text('REQUIRE "world.al";\nMOVE barm TO feeder\n', encoding="utf-8")
    checked = check_file(Path("main.al"))
    assert checked.ok, checked.diagnostics
    assert checked.program is not None
    by_file = [(type(s).__name__, s.span.file, s.span.line) for s in checked.program.body]
    assert by_file == [
        ("Declare", "world.al", 2),
        ("Assign", "world.al", 3),
        ("ArmMonitor", "world.al", 4),
        ("MoveStmt", "main.al", 2),
    ]
    assign = checked.program.body[1]
    inner = [x for x in walk(assign) if hasattr(x, "span")]
    assert {x.span.file for x in inner} == {"world.al"}  # type: ignore[attr-defined]
