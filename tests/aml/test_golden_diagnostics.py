"""Golden diagnostics: every bad program in tests/fixtures/bad_aml/ renders to exactly its .err file.

Conventions (as tests/al/test_golden_diagnostics.py):

* A case is ``X.aml`` next to ``X.err``.
* Each case is checked with the working directory at the repository root, as
  ``aml.check_file(Path("tests/fixtures/bad_aml/X.aml"))``, so every file name in the output reads
  ``tests/fixtures/bad_aml/…``.
* A case whose first line is exactly ``-- strict`` is checked in strict mode; a case with a line
  ``-- robot: NAME`` among its first two lines is checked for that robot (default rs1).
* ``X.err`` is ``render_all`` of all diagnostics, followed by one newline.
* ``EXPECTED`` below lists the codes each case must produce, so regenerating the goldens cannot
  silently accept a different diagnosis.

Set ``ROBOLANG_UPDATE_GOLDEN=1`` to rewrite the .err files, then review every changed file by eye.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from robolang import aml
from robolang.al import Checked
from robolang.diagnostics import render_all
from tests.conftest import REPO
from tests.helpers import assert_matches_golden

FOLDER = REPO / "tests" / "fixtures" / "bad_aml"
CASES = sorted(FOLDER.glob("*.aml"))

EXPECTED: dict[str, list[str]] = {
    "monitors": ["E610", "E609", "E607"],
    "move_arm_and_goals": ["E603", "E603", "E605", "E605", "E608"],
    "move_joint_numbers": ["E601", "E601", "E602", "E602", "E602"],
    "move_puma_joints": ["E602", "E605", "E601"],
    "move_third_argument": ["E604", "E604"],
    "names_and_routines": ["E202", "E202", "E414", "E414", "E203", "E313"],
    "seed_decimal_comma": ["E102"],
    "strict_implicit_variable": ["E201", "E201", "E202"],
    "subr_rules": ["W401", "W601", "E606", "E209", "E313", "E413"],
    "syntax_aggregate_without_close": ["E136"],
    "syntax_double_quoted_string": ["E103"],
    "syntax_expression_missing": ["E117"],
    "syntax_missing_paren": ["E116"],
    "syntax_missing_semicolon": ["E110"],
    "syntax_reserved_word_as_name": ["E124"],
    "syntax_subr_without_end": ["E115"],
    "syntax_unclosed_string": ["E105"],
}


def _options(path: Path) -> tuple[str, bool]:
    head = path.read_text(encoding="utf-8").splitlines()[:2]
    strict = bool(head) and head[0].strip() == "-- strict"
    robot = next((line.split(":", 1)[1].strip() for line in head if line.startswith("-- robot:")), "rs1")
    return robot, strict


def _check(path: Path, monkeypatch: pytest.MonkeyPatch) -> Checked:
    monkeypatch.chdir(REPO)
    robot, strict = _options(path)
    return aml.check_file(path.relative_to(REPO), robot=robot, strict=strict)


def _rendered(checked: Checked) -> str:
    return render_all(checked.diagnostics, checked.sources).replace(str(REPO), "<repo>") + "\n"


def test_every_case_has_a_golden_and_an_expectation() -> None:
    names = {p.stem for p in CASES}
    assert len(names) >= 15
    assert names == set(EXPECTED)
    orphans = {p.stem for p in FOLDER.glob("*.err")} - names
    assert not orphans


def test_the_options_are_read_from_the_first_lines() -> None:
    assert _options(FOLDER / "move_puma_joints.aml") == ("puma560", False)
    assert _options(FOLDER / "strict_implicit_variable.aml") == ("rs1", True)
    assert _options(FOLDER / "monitors.aml") == ("rs1", False)


@pytest.mark.parametrize("path", CASES, ids=lambda p: p.stem)
def test_codes(path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    checked = _check(path, monkeypatch)
    assert [d.code for d in checked.diagnostics] == EXPECTED[path.stem], _rendered(checked)
    has_error = any(d.is_error for d in checked.diagnostics)
    assert checked.ok is not has_error
    assert (checked.program is None) is has_error


@pytest.mark.parametrize("path", CASES, ids=lambda p: p.stem)
def test_rendered_diagnostics_match_golden(path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    text = _rendered(_check(path, monkeypatch))
    golden = path.with_suffix(".err")
    assert_matches_golden(text, golden)


@pytest.mark.parametrize("path", CASES, ids=lambda p: p.stem)
def test_every_position_names_a_real_file_and_line(path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    checked = _check(path, monkeypatch)
    for d in checked.diagnostics:
        for span in (d.span, *(s for s, _ in d.notes)):
            assert span.file.startswith("tests/fixtures/bad_aml/"), span
            source = checked.sources[span.file]
            assert 1 <= span.line <= max(source.line_count, 1), span
            assert span.column >= 1 and (span.end_line, span.end_column) >= (span.line, span.column), span


def test_the_seed_decimal_comma_as_written_on_the_slide(monkeypatch: pytest.MonkeyPatch) -> None:
    checked = _check(FOLDER / "seed_decimal_comma.aml", monkeypatch)
    [d] = checked.diagnostics
    assert (d.code, d.span.line, d.span.column, d.span.end_column) == ("E102", 5, 13, 16)
    assert d.message == "'2,5' is not a number: decimals are written with a point"
    assert d.hint == "write 2.5"
    assert checked.sources[d.span.file].text.splitlines()[4] == "MOVE(PINZA, 2,5);"
