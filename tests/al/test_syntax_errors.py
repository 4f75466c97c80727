"""Syntax errors: the catalogue of labelled examples, the decimal comma, keyword typos, positions."""

from __future__ import annotations

import pytest

from robolang.al import check_text
from robolang.al.syntax_errors import CATALOGUE
from robolang.diagnostics import Severity, render
from robolang.source import SourceFile
from tests.al.util import syntax_error

EXAMPLES = [(code, text) for code, (_, _, examples) in CATALOGUE.items() for text in examples]


@pytest.mark.parametrize(("code", "text"), EXAMPLES, ids=[f"{c}:{t!r}" for c, t in EXAMPLES])
def test_every_catalogue_example_gets_its_own_label(code: str, text: str) -> None:
    d = syntax_error(text)
    message, hint, _ = CATALOGUE[code]
    assert (d.code, d.message) == (code, message)
    assert d.severity is Severity.ERROR
    # The hint may be made specific (naming the word, or a keyword the user probably meant).
    assert (
        d.hint == hint
        or (hint is not None and hint in (d.hint or ""))
        or (d.hint or "").startswith("did you mean")
    )


@pytest.mark.parametrize(("code", "text"), EXAMPLES, ids=[f"{c}:{t!r}" for c, t in EXAMPLES])
def test_catalogue_examples_from_the_stmt_rule(code: str, text: str) -> None:
    assert syntax_error(text, "stmt").code == code


def test_catalogue_shape() -> None:
    assert {f"E{n}" for n in range(110, 131)} <= set(CATALOGUE)
    assert all(len(code) == 4 and code.startswith("E1") for code in CATALOGUE)
    for code, (message, _, examples) in CATALOGUE.items():
        assert message and examples, code
        assert len(set(examples)) == len(examples), code


def test_catalogue_examples_are_real_errors_through_check_text() -> None:
    for code, text in EXAMPLES:
        checked = check_text(text)
        assert [d.code for d in checked.diagnostics] == [code], text
        assert checked.program is None and not checked.ok


# ---- the decimal comma ----------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "written", "column", "hint"),
    [
        ("OPEN bhand TO 2,5 * pulgadas", "2,5", 15, "write 2.5"),
        ("d ← 2,5*pulgadas", "2,5", 5, "write 2.5"),
        ("d ← 12,75*mm", "12,75", 5, "write 12.75"),
        ("x1 ← 1;\nPAUSE 0,25 * seconds", "0,25", 7, "write 0.25"),
    ],
)
def test_decimal_comma(text: str, written: str, column: int, hint: str) -> None:
    d = syntax_error(text)
    assert d.code == "E102"
    assert d.message == f"'{written}' is not a number: decimals are written with a point"
    assert d.hint == hint
    assert (d.span.line, d.span.column, d.span.end_column) == (
        text.count("\n") + 1,
        column,
        column + len(written),
    )


@pytest.mark.parametrize(
    ("text", "hint"),
    [
        ("MOVE barm TO bpark WITH DURATION = 1,5*segundos", "write 1.5"),
        ("MOVE barm TO bpark WITH APPROACH = 2,5*Z*inches", "write 2.5"),
    ],
)
def test_decimal_comma_in_a_with_clause(text: str, hint: str) -> None:
    # A WITH clause takes a list, so "1,5*segundos" parses as two items; written without spaces
    # between digits it is still the seed's decimal comma and should be reported as one.
    checked = check_text(text)
    found = [d for d in checked.diagnostics if d.code == "E102"]
    assert len(found) == 1, [d.code for d in checked.diagnostics]
    assert found[0].hint == hint


def test_the_seed_slide_with_a_decimal_comma() -> None:
    text = (
        "{Mover el brazo desde cabeza_tornillo hasta A}\nMOVE barm TO A;\n"
        "WITH DEPARTURE = Z WRT alimentador;\n"
        "WITH DURATION = 5 * segundos;\n{Abrir la mano 2,5 pulgadas}\nOPEN bhand TO 2,5 * pulgadas;\n"
    )
    d = syntax_error(text)
    assert (d.code, d.span.line, d.span.column, d.hint) == ("E102", 6, 15, "write 2.5")


# ---- misspelt keywords ----------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "code", "hint", "column"),
    [
        ("MOEV barm TO bpark", "E131", "did you mean MOVE?", 1),
        ("BEGN x1 ← 1 END", "E131", "did you mean BEGIN?", 1),
        ("FRAM f", "E131", "did you mean FRAME?", 1),
        ("SCALR s", "E131", "did you mean SCALAR?", 1),
        ("x1 ← 1;\n  AFIX f TO barm", "E131", "did you mean AFFIX?", 3),
        ("IF x1 > 1 THN y1 ← 2", "E112", "did you mean THEN?", 11),
        ("WHILE x1 < 3 DOO x1 ← x1 + 1", "E119", "did you mean DO?", 14),
        (
            "MOVE barm TO bpark WITH DURATION = 3*seconds WTH SPEED_FACTOR = 2",
            "E100",
            "did you mean WITH?",
            46,
        ),
    ],
)
def test_misspelt_keywords_get_did_you_mean(text: str, code: str, hint: str, column: int) -> None:
    d = syntax_error(text)
    assert (d.code, d.hint, d.span.column) == (code, hint, column)
    if code == "E131":
        word = text.split()[0] if "\n" not in text else "AFIX"
        assert d.message == f"'{word}' is not a keyword of AL"
        assert d.span.end_column == column + len(word)


@pytest.mark.parametrize(("text", "keyword"), [('PRNT("x")', "PRINT"), ('ABORTT("no")', "ABORT")])
def test_misspelt_statement_keyword_that_parses_as_a_call(text: str, keyword: str) -> None:
    # 'PRNT("x")' is a well-formed procedure call, so the checker reports it; it should still
    # point at the keyword the user most likely meant.
    [d] = check_text(text).diagnostics
    assert d.code == "E202"
    assert keyword in (d.hint or ""), d


# ---- positions ------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "line", "column", "end_column"),
    [
        ("x1 ← 1\ny1 ← 2", 2, 1, 3),
        ("x1 ← 1;\n\n   y1 ← 2 z1 ← 3", 3, 11, 13),
        ("BEGIN\n  x1 ← 1;\n  IF x1 > 1 y1 ← 2\nEND", 3, 13, 15),
        ("v1 ← ⊗ ⊗", 1, 8, 9),
        ("{ a ⊗ comment }\nMOVE barm TO ⊗ WITH ;", 2, 21, 22),
        ('PRINT("ünï") $', 1, 14, 15),
        ("x1 ← 1;\r\ny1 ← 2 z1 ← 3", 2, 8, 10),
    ],
)
def test_positions_of_syntax_errors(text: str, line: int, column: int, end_column: int) -> None:
    d = syntax_error(text)
    assert (d.span.line, d.span.column, d.span.end_line, d.span.end_column) == (
        line,
        column,
        line,
        end_column,
    )
    assert d.span.file == "<t>"


@pytest.mark.parametrize(
    ("text", "code", "line", "column"),
    [
        ("BEGIN x1 ← 1;", "E115", 1, 14),
        ("BEGIN\n  x1 ← 1;\n  y1 ← 2", "E115", 3, 9),
        ("BEGIN\n  x1 ← 1;\n", "E115", 2, 10),
        ("COBEGIN x1 ← 1; y1 ← 2", "E125", 1, 23),
        ("x1 ← 1;\ny1 ← (2 +\n3", "E116", 3, 2),
        ("x1 ← 3 +", "E117", 1, 9),
        ("MOVE barm TO a WITH", "E121", 1, 20),
        ("DO x1 ← 1", "E126", 1, 10),
        ("x1 ← |v", "E129", 1, 8),
    ],
)
def test_end_of_file_errors_point_at_the_end(text: str, code: str, line: int, column: int) -> None:
    d = syntax_error(text)
    assert d.code == code
    assert (d.span.line, d.span.column, d.span.end_line, d.span.end_column) == (line, column, line, column)
    assert d.span == SourceFile("<t>", text).end_span()


def test_rendered_syntax_error_has_caret_under_the_token() -> None:
    text = "x1 ← 1;\nMOVE barm bpark"
    d = syntax_error(text)
    assert render(d, {"<t>": SourceFile("<t>", text)}) == (
        "<t>:2:11: error[E111]: a MOVE needs TO and a destination\n"
        "2 | MOVE barm bpark\n"
        "  |           ^^^^^\n"
        "  hint: write MOVE barm TO destination"
    )


def test_rendered_end_of_file_error_has_one_caret_after_the_text() -> None:
    text = "BEGIN\n  x1 ← 1;"
    d = syntax_error(text)
    assert render(d, {"<t>": SourceFile("<t>", text)}).splitlines()[:3] == [
        "<t>:2:10: error[E115]: BEGIN without END",
        "2 |   x1 ← 1;",
        "  |          ^",
    ]


@pytest.mark.parametrize(
    ("text", "message", "hint"),
    [
        ("PRINT('hi')", "strings use double quotes", 'write "text"'),
        ("x1 ← 3 $ 4", "unexpected character '$'", None),
    ],
)
def test_bad_characters(text: str, message: str, hint: str | None) -> None:
    d = syntax_error(text)
    assert (d.code, d.message, d.hint) == ("E103", message, hint)


# ---- the labels must not depend on incidental parser states -----------------------------


@pytest.mark.parametrize(
    ("text", "code"),
    [
        ("IF a s ← 1", "E112"),
        ("IF f(1) s ← 1", "E112"),
        ("IF TRUE s ← 1", "E112"),
        ("WHILE busy s ← 1", "E119"),
        ("WHILE NOT done s ← 1", "E119"),
    ],
)
def test_missing_then_or_do_whatever_the_condition_ends_with(text: str, code: str) -> None:
    assert syntax_error(text).code == code


@pytest.mark.parametrize(
    "text", ["SCALAR", "VECTOR;", "ROT;", "TRANS;", "EVENT;", "DISTANCE VECTOR;", "TRANS", "SCALAR a,;"]
)
def test_every_declaration_without_a_name_is_E127(text: str) -> None:
    assert syntax_error(text).code == "E127"


@pytest.mark.parametrize(("text", "column"), [("a", 1), ("a;", 1), ("BEGIN a END", 7),
                                              ("x1 ← 1; grasp; x1 ← 2", 9)])
def test_a_bare_name_that_is_not_a_procedure_is_E134(text: str, column: int) -> None:
    # A name alone parses (it calls a procedure without parameters); the checker rejects the rest.
    [d] = [d for d in check_text(text).diagnostics if d.is_error]
    assert (d.code, d.span.column) == ("E134", column), d
    assert "'='" not in d.message


def test_a_procedure_without_parameters_is_called_by_its_name() -> None:
    checked = check_text("PROCEDURE home; MOVE barm TO bpark;\nhome;\nIF TRUE THEN home ELSE home()")
    assert checked.ok and not checked.diagnostics
    assert checked.program is not None
    calls = [s for s in checked.program.body if type(s).__name__ == "CallProc"]
    assert [c.name for c in calls] == ["home"]


def test_a_second_statement_from_the_stmt_rule_is_not_about_else() -> None:
    d = syntax_error("x1 ← 1; y1 ← 2", "stmt")
    assert d.code != "E113" and "ELSE" not in d.message, d


@pytest.mark.parametrize(
    ("text", "code"),
    [
        ("a +", "E117"),
        ("", "E117"),
        ("* a", "E117"),
        ("(a", "E116"),
        ("SIN(a", "E116"),
        ("a[1", "E128"),
        ("|a", "E129"),
    ],
)
def test_the_expr_rule_uses_the_same_labels_as_programs(text: str, code: str) -> None:
    # The REPL parses expressions on their own: "(a" is the same mistake as in "x ← (a".
    assert syntax_error(text, "expr").code == code


@pytest.mark.parametrize("text", ["DIMENSION x", "ENABLE", "x1 ← VECTOR"])
def test_generic_end_of_file_message_reads_well(text: str) -> None:
    d = syntax_error(text)
    assert d.code == "E100"
    assert "unexpected the " not in d.message, d.message
    assert "end of the file" in d.message


@pytest.mark.parametrize(
    ("text", "line", "column"),
    [
        ("tol ← 1*mm;\nx1 ← tol\nMOVE barm TO bpark", 3, 1),
        ("ends ← 2;\nx1 ← ends\nPRINT(x1)", 3, 1),
    ],
)
def test_a_variable_that_looks_like_a_keyword_is_not_called_a_misspelling(
    text: str, line: int, column: int
) -> None:
    # The mistake is the missing ';'; 'tol' and 'ends' are ordinary names, not typos of TO and END.
    d = syntax_error(text)
    assert (d.code, d.span.line, d.span.column) == ("E110", line, column), d


def test_a_device_name_is_not_a_misspelt_keyword() -> None:
    d = syntax_error("OPEN bhand;\nWITH DURATION = 1*seconds")
    assert d.code != "E131" and "AND" not in (d.hint or ""), d


def test_a_stray_keyword_starting_a_statement_is_not_called_a_name() -> None:
    d = syntax_error("x1 ← 1; THEN y1 ← 2")
    assert d.code != "E124" and "choose another name" not in (d.hint or ""), d


def test_a_comment_statement_between_a_move_and_its_clause_is_skipped() -> None:
    checked = check_text("MOVE barm TO bpark; COMMENT slow; WITH DURATION = 1*seconds")
    assert checked.ok
    assert [d.code for d in checked.diagnostics] == ["W101"]


def test_a_continuation_after_a_statement_that_takes_no_clauses() -> None:
    # The ';' before WITH is read as a continuation, but OPEN takes no WITH clause.
    d = syntax_error("OPEN bhand TO 1*inches; WITH DURATION = 1*seconds")
    assert not ("unexpected ';'" in d.message and "expected ';'" in d.message), d.message
