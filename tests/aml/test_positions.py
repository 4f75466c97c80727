"""Positions survive from AML source to the IR (checked after a leading newline, as for AL)."""

from __future__ import annotations

from pathlib import Path

import pytest

from robolang import aml
from robolang.ir import nodes as ir
from robolang.source import NO_SPAN
from tests.al.util import walk
from tests.aml.util import col, where
from tests.conftest import REPO

ONE_LINE = (
    "F: SUBR(N); IF N LE 1 THEN RETURN(1); RETURN(N * F(N - 1)); END; "
    "P: NEW <1, 2, 3>; s: STATIC 0; k = F(3); P(2) = k; "
    "m = MONITOR(<SLP, SLR>, 1, 0, 10); g = APPLY($ MONITOR, <<FZ>, 1, -1, 1>); "
    "MOVE(<1, 4>, <10, 20>, <1, 1, 1>); DMOVE(<3>, <1>, m); MOVE(<1, 2, 3>, P + <0, 0, 1>); "
    "MOVE(GRIPPER, 2.5, <m, g>); DMOVE(PINZA, -0.5); "
    "MOVE(ARM, <<1, 2, 3>, EULERROT(<0, 0, 90>)>); SPEED(0.5); GUIDE(<1, 2>); "
    "q = QPOSITION(<1, 2>) + WHERE(); r = IF QMONITOR(m) = 1 THEN 'hit' ELSE 'free'; "
    "WHILE k > 0 DO k = k - 1; REPEAT k = k + 1; UNTIL k GE 2; BEGIN PRINT('k', k); END; "
    "(F 2); DISPLAY(SQRT(4), SIZE(P));"
)
PROGRAMS = sorted((REPO / "programs" / "aml").rglob("*.aml"))


def _statements(program: ir.Program) -> list[object]:
    stmt_types = tuple(ir.Stmt.__args__)  # type: ignore[attr-defined]
    return [x for x in walk(program) if isinstance(x, (*stmt_types, ir.Procedure, ir.Move))]


def _checked(text: str, name: str = "<input>") -> ir.Program:
    checked = aml.check_text(text, name)
    assert checked.ok and not checked.diagnostics, checked.diagnostics
    assert checked.program is not None
    return checked.program


@pytest.mark.parametrize(
    "text",
    [ONE_LINE, *(p.read_text(encoding="utf-8") for p in PROGRAMS)],
    ids=["one_line", *(p.stem for p in PROGRAMS)],
)
def test_every_ir_statement_after_a_leading_newline_is_on_line_2_or_later(text: str) -> None:
    program = _checked("\n" + text)
    statements = _statements(program)
    assert statements
    wrong = [(type(s).__name__, s.span) for s in statements if s.span.line < 2]  # type: ignore[attr-defined]
    assert not wrong
    assert all(s.span.file == "<input>" for s in statements)  # type: ignore[attr-defined]
    shifted = _statements(_checked(text))
    assert [s.span.line + 1 for s in shifted] == [s.span.line for s in statements]  # type: ignore[attr-defined]


def test_the_one_line_program_covers_the_statement_kinds() -> None:
    kinds = {type(s).__name__ for s in _statements(_checked("\n" + ONE_LINE))}
    assert kinds >= {
        "Procedure",
        "If",
        "Return",
        "Declare",
        "Assign",
        "MoveStmt",
        "Move",
        "Hand",
        "Effect",
        "While",
        "DoUntil",
        "Block",
        "Print",
        "CallProc",
    }


def test_every_ir_node_of_a_second_line_program_has_a_real_span() -> None:
    # As for AL (tests/al/test_positions.py): every node, also the ones the checker makes up
    # (unit multipliers, item indices, the arm and the gripper), points into the source.
    program = _checked("\n" + ONE_LINE)
    nodes = [x for x in walk(program) if hasattr(x, "span")]
    assert len(nodes) > 150
    wrong = sorted(
        {
            (type(x).__name__, getattr(x, "label", getattr(x, "name", "")))
            for x in nodes
            if x.span == NO_SPAN or x.span.line != 2
        }
    )  # type: ignore[attr-defined]
    assert not wrong


def test_the_joint_values_of_a_move_point_at_the_goal_items() -> None:
    program = _checked(ONE_LINE)
    [first, _, third, _] = [m for m in walk(program) if isinstance(m, ir.Move)]
    assert isinstance(first.target, ir.JointTarget)
    spans = [where(v.span) for v in first.target.values]
    assert spans == [
        (1, col(ONE_LINE, "10, 20"), 1, col(ONE_LINE, "10, 20") + 2),
        (1, col(ONE_LINE, "20>"), 1, col(ONE_LINE, "20>") + 2),
    ]
    # the raw values inside keep the same positions
    assert [where(v.args[0].span) for v in first.target.values] == spans  # type: ignore[attr-defined]
    assert first.profile is not None and first.profile.span.column == col(ONE_LINE, "<1, 1, 1>")
    # a computed goal: every joint's value points at the whole goal expression
    assert isinstance(third.target, ir.JointTarget)
    goal = (1, col(ONE_LINE, "P + <0"), 1, col(ONE_LINE, "P + <0") + len("P + <0, 0, 1>"))
    assert [where(v.span) for v in third.target.values] == [goal] * 3


def test_the_temporary_of_a_computed_goal_points_at_the_goal() -> None:
    program = _checked("\n" + ONE_LINE)
    [temp] = {
        v.uid: v for v in walk(program) if isinstance(v, ir.Var) and v.name.startswith("goal@")
    }.values()
    column = col(ONE_LINE, "P + <0")
    assert temp.name == f"goal@2:{column}"
    assert (temp.span.line, temp.span.column) == (2, column)


def test_single_goals_gripper_and_guards_point_at_their_source() -> None:
    text = "m = MONITOR(<FZ>, 1, 0, 1);\n  DMOVE(3,   -1.5, m);\nMOVE(GRIPPER, 2.5, m);"
    program = _checked(text)
    move = next(m for m in walk(program) if isinstance(m, ir.Move))
    assert isinstance(move.target, ir.JointTarget)
    [value] = move.target.values
    assert where(value.span) == (2, 14, 2, 18)
    [guard] = move.guards
    assert where(guard.span) == (2, 20, 2, 21)
    assert where(move.span) == (2, 3, 2, 22)
    hand = next(h for h in walk(program) if isinstance(h, ir.Hand))
    assert where(hand.span) == (3, 1, 3, 22)
    assert hand.width is not None and where(hand.width.span) == (3, 15, 3, 18)
    assert where(hand.guards[0].span) == (3, 20, 3, 21)


def test_each_statement_keeps_its_own_line() -> None:
    text = "x: NEW 1;\n\nx = 2;\n  MOVE(<1, 4>,\n       <10, 20>);\nPRINT('done');\n"
    program = _checked(text, "prog.aml")
    lines = [(type(s).__name__, s.span.line, s.span.column, s.span.file) for s in program.body]
    assert lines == [
        ("Declare", 1, 1, "prog.aml"),
        ("Assign", 1, 1, "prog.aml"),
        ("Assign", 3, 1, "prog.aml"),
        ("MoveStmt", 4, 3, "prog.aml"),
        ("Print", 6, 1, "prog.aml"),
    ]
    move = program.body[3]
    assert isinstance(move, ir.MoveStmt) and move.span.end_line == 5
    assert isinstance(move.move.target, ir.JointTarget)
    assert [v.span.line for v in move.move.target.values] == [5, 5]


def test_implicit_declaration_points_at_the_first_assignment() -> None:
    program = _checked("\n\n   width = 2;\nwidth = 3;")
    declare = program.body[0]
    assert isinstance(declare, ir.Declare)
    assert (declare.span.line, declare.span.column, declare.var.span.line) == (3, 4, 3)


def test_procedure_positions() -> None:
    program = _checked("\nGRASP: SUBR(WIDTH, P);\n  MOVE(GRIPPER, WIDTH);\n  RETURN(P);\nEND;\nGRASP(1, 2);")
    [proc] = program.procedures
    assert where(proc.span) == (2, 1, 5, 5)
    assert [where(p.var.span) for p in proc.params] == [(2, 13, 2, 18), (2, 20, 2, 21)]
    assert [s.span.line for s in proc.body] == [3, 4]
    assert program.body[0].span.line == 6


def test_diagnostics_after_a_leading_newline_are_on_line_2() -> None:
    for text in (
        "MOVE(7, 1);",
        "x = widht;",
        "MOVE(ARM, 3);",
        "m = MONITOR(<SLX>, 1, 0, 1);",
        "x = (1 + 2;",
        'PRINT("x");',
        "x = <1, 2;",
        "MOVE(PINZA, 2,5);",
    ):
        [d] = aml.check_text("\n" + text).diagnostics
        assert d.span.line == 2, (text, d)
        assert aml.check_text(text).diagnostics[0].span.column == d.span.column


def test_spans_name_the_file_that_was_read(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    Path("cell.aml").write_text(
        "\n".join(["-- cell", "MOVE(<1, 4>, <10, 20>);", "MOVE(9, 1);"]), encoding="utf-8"
    )
    checked = aml.check_file(Path("cell.aml"))
    [d] = checked.diagnostics
    assert (d.span.file, d.span.line, d.span.column) == ("cell.aml", 3, 6)
    assert set(checked.sources) == {"cell.aml"}
