"""Golden diagnostics: every bad program in tests/fixtures/bad_al/ renders to exactly its .err file.

Conventions:

* A case is ``X.al`` next to ``X.err``. Files whose name starts with ``_`` are helpers that the
  REQUIRE cases include; they are not cases themselves.
* Each case is checked with the working directory at the repository root, as
  ``check_file(Path("tests/fixtures/bad_al/X.al"))``, so every file name in the output reads
  ``tests/fixtures/bad_al/…``. The absolute repository path, which some messages contain (E501,
  E504), is written ``<repo>``.
* A case whose first line is exactly ``{ strict }`` is checked in strict mode.
* ``X.err`` is ``render_all`` of all diagnostics, followed by one newline.
* ``EXPECTED`` below lists the codes each case must produce, so regenerating the goldens cannot
  silently accept a different diagnosis.

Set ``ROBOLANG_UPDATE_GOLDEN=1`` to rewrite the .err files, then review every changed file by eye.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from robolang.al import Checked, check_file
from robolang.diagnostics import render_all
from tests.conftest import REPO
from tests.helpers import assert_matches_golden

FOLDER = REPO / "tests" / "fixtures" / "bad_al"
CASES = sorted(p for p in FOLDER.glob("*.al") if not p.name.startswith("_"))

EXPECTED: dict[str, list[str]] = {
    "assign_constant_device": ["E203", "E203", "E204", "E204"],
    "current_outside_move": ["E410"],
    "dim_add_distance_angle": ["E301", "E301"],
    "dim_duration_not_time": ["E301", "E301", "E301"],
    "dim_force_clause_not_force": ["E301", "E301", "E301"],
    "dim_frame_position_dimensionless": ["E301"],
    "dim_in_clauses_and_statements": ["E301", "E301", "E301", "E302", "E301", "E301"],
    "dim_rot_angle_without_unit": ["E301"],
    "dim_trig_argument": ["E301", "E301"],
    "enable_unknown_label": ["E210", "E210"],
    "monitors_and_labels": ["E411", "E412", "W403"],
    "move_config_words": ["E417", "E417"],
    "move_duplicate_clause": ["E406", "E408"],
    "move_unknown_clause": ["E403", "E403", "E403"],
    "procedures": ["E413", "E305", "E314"],
    "require_cycle": ["E503"],
    "require_error_in_included": ["E301"],
    "require_missing": ["E504"],
    "require_not_at_top_level": ["E502"],
    "require_outside": ["E501"],
    "return_outside_procedure": ["E413"],
    "strict_implicit_variable": ["E201", "E201"],
    "syntax_begin_without_end": ["E115"],
    "syntax_decimal_comma": ["E102"],
    "syntax_eof_in_expression": ["E117"],
    "syntax_keyword_as_name": ["E124"],
    "syntax_misspelt_keyword": ["E131"],
    "syntax_missing_semicolon": ["E110"],
    "unknown_names": ["E202", "E202", "E202"],
    "unreachable_after_abort": ["W401"],
    "wrong_arity": ["E313", "E313"],
}


def _check(path: Path, monkeypatch: pytest.MonkeyPatch) -> Checked:
    monkeypatch.chdir(REPO)
    strict = path.read_text(encoding="utf-8").splitlines()[0].strip() == "{ strict }"
    return check_file(path.relative_to(REPO), strict=strict)


def _rendered(checked: Checked) -> str:
    return render_all(checked.diagnostics, checked.sources).replace(str(REPO), "<repo>") + "\n"


def test_every_case_has_a_golden_and_an_expectation() -> None:
    names = {p.stem for p in CASES}
    assert len(names) >= 25
    assert names == set(EXPECTED)
    orphans = {p.stem for p in FOLDER.glob("*.err")} - names
    assert not orphans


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
            assert span.file.startswith("tests/fixtures/"), span
            source = checked.sources[span.file]
            assert 1 <= span.line <= max(source.line_count, 1), span
            assert span.column >= 1 and (span.end_line, span.end_column) >= (span.line, span.column), span
