"""Every AML program in programs/ checks clean and its IR matches a reviewed golden file.

Set ROBOLANG_UPDATE_GOLDEN=1 to rewrite tests/programs/golden/aml__*.ir, then review the diff.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from robolang import aml
from robolang.al import check_file as check_al
from robolang.diagnostics import render_all
from robolang.ir.format import format_program
from robolang.runtime.evaluate import assignments
from tests.conftest import REPO
from tests.helpers import assert_matches_golden

PROGRAMS = sorted((REPO / "programs" / "aml").rglob("*.aml"))
GOLDEN = Path(__file__).parent / "golden"


def test_there_are_programs() -> None:
    assert {p.name for p in PROGRAMS} >= {
        "01_posicion_y_lugar_de_trabajo.aml", "02_especificacion_de_movimiento.aml",
        "03_sentencias_de_movimiento.aml", "04_sensores_y_flujo_de_control.aml", "peg_in_hole.aml"}


@pytest.mark.parametrize("path", PROGRAMS, ids=lambda p: str(p.relative_to(REPO / "programs")))
def test_program_checks_clean(path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(REPO)
    checked = aml.check_file(path.relative_to(REPO))
    assert checked.ok and not checked.diagnostics, render_all(checked.diagnostics, checked.sources)


@pytest.mark.parametrize("path", PROGRAMS, ids=lambda p: str(p.relative_to(REPO / "programs")))
def test_program_ir_matches_golden(path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(REPO)
    checked = aml.check_file(path.relative_to(REPO))
    assert checked.program is not None
    text = format_program(checked.program)
    golden = GOLDEN / ("aml__" + str(path.relative_to(REPO / "programs" / "aml")).replace("/", "__") + ".ir")
    assert_matches_golden(text, golden)


def test_the_seed_frames_are_the_same_in_al_and_aml(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(REPO)
    al = check_al(Path("programs/al/seed/01_posicion_y_lugar_de_trabajo.al")).program
    am = aml.check_file(Path("programs/aml/seed/01_posicion_y_lugar_de_trabajo.aml")).program
    assert al is not None and am is not None
    frames_al, frames_aml = assignments(al), assignments(am)
    assert set(frames_al) == set(frames_aml) == {
        "base", "bloque", "alimentador", "T6", "E", "punta_tornillo", "cabeza_tornillo", "taladro_bloque"}
    for name, value in frames_al.items():
        assert np.allclose(value, frames_aml[name], atol=1e-12), name
    # bloque: turned 90° about z, at (20, 15, 0) inches
    inch = 0.0254
    expected = np.array([[0, -1, 0, 20 * inch], [1, 0, 0, 15 * inch], [0, 0, 1, 0], [0, 0, 0, 1]])
    assert np.allclose(frames_aml["bloque"], expected, atol=1e-12)
    # T6 = base · (Rx(180°), 15 in along x): the hand points down, 15 in from the base
    assert np.allclose(frames_aml["T6"][:3, :3], np.diag([1.0, -1.0, -1.0]), atol=1e-12)
    assert np.allclose(frames_aml["T6"][:3, 3], np.array([35, 0, 15]) * inch, atol=1e-12)


def test_the_seed_decimal_comma_in_aml_as_written() -> None:
    checked = aml.check_text("MOVE(PINZA, 2,5);", "slide.aml")
    assert [(d.code, d.span.column, d.hint) for d in checked.diagnostics] == [("E102", 13, "write 2.5")]
