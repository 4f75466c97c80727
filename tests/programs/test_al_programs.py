"""Every AL program in programs/ checks clean and its IR matches a reviewed golden file.

Set ROBOLANG_UPDATE_GOLDEN=1 to rewrite tests/programs/golden/*.ir, then review the diff.
The seed's slides are checked as written: they may only warn about the seed's ';' layout.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from robolang.al import check_file
from robolang.diagnostics import render_all
from robolang.ir import nodes as ir
from robolang.ir.format import format_program
from tests.conftest import REPO
from tests.helpers import assert_matches_golden

PROGRAMS = sorted((REPO / "programs" / "al").rglob("*.al"))
GOLDEN = Path(__file__).parent / "golden"
SEED = REPO / "programs" / "al" / "seed"


def _check(path: Path, monkeypatch: pytest.MonkeyPatch):  # type: ignore[no-untyped-def]
    monkeypatch.chdir(REPO)
    return check_file(path.relative_to(REPO))


def test_there_are_programs() -> None:
    names = {p.name for p in PROGRAMS}
    assert {
        "bolt_insertion.al",
        "01_posicion_y_lugar_de_trabajo.al",
        "04_sensores_y_flujo_de_control.al",
        "foo.al",
        "hand_over.al",
        "palletize.al",
        "peg_in_hole.al",
        "transfer.al",
    } <= names


@pytest.mark.parametrize("path", PROGRAMS, ids=lambda p: str(p.relative_to(REPO / "programs")))
def test_program_checks_clean(path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    checked = _check(path, monkeypatch)
    assert checked.ok, render_all(checked.diagnostics, checked.sources)
    codes = {d.code for d in checked.diagnostics}
    if path.parent == SEED:
        assert codes <= {"W101"}, render_all(checked.diagnostics, checked.sources)
    else:
        assert not codes, render_all(checked.diagnostics, checked.sources)


@pytest.mark.parametrize("path", PROGRAMS, ids=lambda p: str(p.relative_to(REPO / "programs")))
def test_program_ir_matches_golden(path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    checked = _check(path, monkeypatch)
    assert checked.program is not None
    text = format_program(checked.program)
    golden = GOLDEN / (str(path.relative_to(REPO / "programs" / "al")).replace("/", "__") + ".ir")
    assert_matches_golden(text, golden)


def _moves(body: tuple[ir.Stmt, ...]) -> list[ir.Move]:
    out: list[ir.Move] = []
    for s in body:
        if isinstance(s, ir.MoveStmt):
            out.append(s.move)
        elif isinstance(s, ir.Block):
            out.extend(_moves(s.body))
    return out


def test_seed_motion_statement_slide(monkeypatch: pytest.MonkeyPatch) -> None:
    checked = _check(SEED / "03_sentencias_de_movimiento.al", monkeypatch)
    assert checked.program is not None
    warnings = [(d.code, d.span.line) for d in checked.diagnostics]
    assert warnings == [("W101", 10), ("W101", 11)]
    move = _moves(checked.program.body)[-1]
    assert move.span.line == 10
    assert move.departure is not None and move.departure.kind == "direction"
    assert isinstance(move.departure.value, ir.Apply) and move.departure.value.fn == "v_wrt"
    assert move.duration is not None and move.duration.relation == "exactly"
    hand = [s for s in checked.program.body if isinstance(s, ir.Hand)]
    assert [(h.op, h.hand.name) for h in hand] == [("open", "bhand")]


def test_seed_force_slide(monkeypatch: pytest.MonkeyPatch) -> None:
    checked = _check(SEED / "04_sensores_y_flujo_de_control.al", monkeypatch)
    assert checked.program is not None
    probe, insert = _moves(checked.program.body)[-2:]
    assert isinstance(probe.target, ir.FrameTarget)
    assert isinstance(probe.target.pose, ir.Apply) and probe.target.pose.fn == "pose_sub_v"
    (monitor,) = probe.monitors
    assert isinstance(monitor.condition, ir.Apply) and monitor.condition.fn == "gt"
    assert isinstance(monitor.action[0], ir.Abort)
    assert monitor.action[0].items[0] == ir.Const("No hay agujero", monitor.action[0].items[0].type)
    assert [(f.kind, f.axis.name) for f in insert.forces if isinstance(f.axis, ir.Global)] == [
        ("force", "zhat"),
        ("force", "xhat"),
        ("force", "yhat"),
    ]
    assert insert.duration is not None
    # the includes keep their own file names
    assert checked.program.files == (
        "programs/al/seed/04_sensores_y_flujo_de_control.al",
        "programs/al/seed/punto_A.al",
        "programs/al/seed/01_posicion_y_lugar_de_trabajo.al",
    )


def test_seed_decimal_comma_as_written(monkeypatch: pytest.MonkeyPatch) -> None:
    """The slide's "2,5 * pulgadas" is an error whose hint says 2.5."""
    monkeypatch.chdir(REPO)
    path = Path("tests/fixtures/seed_verbatim/03_sentencias_de_movimiento.al")
    checked = check_file(path)
    assert not checked.ok
    assert render_all(checked.diagnostics, checked.sources) == (
        "tests/fixtures/seed_verbatim/03_sentencias_de_movimiento.al:6:15: error[E102]: "
        "'2,5' is not a number: decimals are written with a point\n"
        "6 | OPEN bhand TO 2,5 * pulgadas;\n"
        "  |               ^^^\n"
        "  hint: write 2.5"
    )
