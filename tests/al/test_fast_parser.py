"""The fast parser of AL and AML: shipped tables fresh, Lark's results exactly, Lark's errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from robolang import aml
from robolang.al import check_text
from robolang.al.parser import al_parser, fast_parser, parse_program
from robolang.aml.parser import aml_parser
from robolang.checking import lalr
from robolang.diagnostics import RobolangError
from robolang.resources import parse_table_path
from robolang.source import SourceFile
from tests.al.fast_path import same_as_tree

REPO = Path(__file__).resolve().parents[2]
REGENERATE = ("regenerate them: .venv/bin/python -m robolang.al.parser; "
              ".venv/bin/python -m robolang.aml.parser (commit robolang/grammar_tables/)")

_PROGRAMS = sorted(
    p for folder in ("programs", "tests/fixtures", "docs")
    for suffix in ("*.al", "*.aml")
    for p in (REPO / folder).rglob(suffix)
)


@pytest.mark.parametrize("name", ["al", "aml"])
def test_the_shipped_tables_are_those_of_the_grammar(name: str) -> None:
    """A grammar edit (or another Lark) needs new tables; stale ones are never used."""
    shipped = json.loads(parse_table_path(name).read_text(encoding="utf-8"))
    assert shipped["grammar_sha256"] == lalr.grammar_hash(name), f"grammars/{name}.lark changed: {REGENERATE}"
    import lark

    parser = al_parser() if name == "al" else aml_parser()
    fresh = json.loads(json.dumps(lalr.extract(parser, name)))
    # another Lark release (the dependency allows any 1.x) may build other tables: the shipped
    # ones must still be what this Lark builds, apart from the version they are labelled with
    # (with another label they are not used at run time: the tables are extracted instead)
    assert {**shipped, "lark": None} == {**fresh, "lark": None}, f"the tables differ: {REGENERATE}"
    assert (lalr.shipped_tables(name) is not None) == (shipped["lark"] == lark.__version__)


def test_stale_tables_are_not_used(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(lalr, "grammar_hash", lambda name: "edited")
    assert lalr.shipped_tables("al") is None
    monkeypatch.setattr(lalr, "parse_table_path", lambda name: Path("/nonexistent/al.json"))
    assert lalr.shipped_tables("al") is None


@pytest.mark.parametrize("path", _PROGRAMS, ids=lambda p: str(p.relative_to(REPO)))
def test_every_program_parses_as_lark_parses_it(path: Path) -> None:
    text = path.read_text(encoding="utf-8-sig")
    dialect = "al" if path.suffix == ".al" else "aml"
    assert same_as_tree(dialect, SourceFile(str(path), text)) is None


@pytest.mark.parametrize("text", [
    "",
    "   \n\n",
    "x ← 1;;;\n",
    "BEGIN \"a\" x ← 1 END \"b\"",  # W102 and its spans
    "MOVE barm TO ⊗; WITH DURATION = 1*seconds; VIA ⊗ ON FORCE(Z) > 1*oz; DO STOP",  # W101
    "{ a comment\nover lines } x ← -(1 + 2) * 3 ^ 2 ^ 1; COMMENT old style; y ← NOT x",
    "x ← |VECTOR(1, 2, 3)| * inches;\nPRINT(\"a \"\"b\"\"\", x)",
    "PROCEDURE p(VALUE SCALAR a; REFERENCE FRAME f); BEGIN RETURN END;\np(1, f)",
    "CASE i OF BEGIN [1] x ← 1; [2, 3] x ← 2; x ← 3; END",
    "AFFIX a TO b AT TRANS(nilrot, nilvect) RIGIDLY; AFFIX a TO b RIGIDLY AT c; UNFIX a FROM b",
    "DISTANCE SCALAR ARRAY a[1:3, 0:2]; EVENT ARRAY e[1:2]; DIMENSION acc = distance/time^2",
    "x ← 1 < 2 AND 3 >= 4 OR 5 ≠ 6",
    "x ← 1 < 2 < 3; y ← ",  # E132 before a syntax error: the syntax error wins, as before
    "x ← 1 < 2 < 3",  # E132 alone
    "x ← (" * 600 + "1" + ")" * 600,  # deeper than the fast path goes: Lark decides
])
def test_snippets_parse_as_lark_parses_them(text: str) -> None:
    assert same_as_tree("al", SourceFile("<t>", text)) is None


@pytest.mark.parametrize("text", [
    "x = 1; y = <1, 2> ; IF x LT 2 THEN x = 3; ELSE x = 4;\n",
    "s: SUBR(a, b); RETURN(a); END;\n-- comment\nz = s(1, 2) + $q;",
    "x = IF a GT b THEN 1 ELSE 2; y = <>; z = (a <> b) ;",
    "x = ;",
])
def test_aml_snippets_parse_as_lark_parses_them(text: str) -> None:
    assert same_as_tree("aml", SourceFile("<t>", text)) is None


def test_syntax_errors_are_lark_s() -> None:
    """Where the fast path gives way, the diagnostic is the catalogue's, with Lark's position."""
    checked = check_text("x ← 1 y ← 2", "<t>")
    assert [d.code for d in checked.diagnostics] == ["E110"]
    assert (checked.diagnostics[0].span.line, checked.diagnostics[0].span.column) == (1, 7)
    checked = check_text("x ← 1 < 2 < 3;\nMOVE barm a", "<t>")
    assert [d.code for d in checked.diagnostics] == ["E111"]
    checked = check_text("x ← 'a'", "<t>")
    assert [d.code for d in checked.diagnostics] == ["E103"]
    checked = aml.check_text("x = 1 y = 2;", "<t>")
    assert checked.diagnostics and checked.diagnostics[0].code.startswith("E1")


def test_a_chained_comparison_alone_is_e132() -> None:
    with pytest.raises(RobolangError) as info:
        parse_program(SourceFile("<t>", "x ← 1 < 2 < 3"))
    assert [d.code for d in info.value.diagnostics] == ["E132"]


def test_stale_tables_fall_back_to_lark_s(monkeypatch: pytest.MonkeyPatch) -> None:
    """With tables that do not match, the fast parser runs on the tables of Lark's parser."""
    monkeypatch.setattr(lalr, "shipped_tables", lambda name: None)
    fast_parser.cache_clear()
    import robolang.al.parser as al_parser_module

    monkeypatch.setattr(al_parser_module, "shipped_tables", lambda name: None)
    try:
        text = "x ← 2*inches; MOVE barm TO ⊗; WITH DURATION = 1*s"
        program, warnings = parse_program(SourceFile("<t>", text))
        assert len(program.body) == 2 and [w.code for w in warnings] == ["W101"]
    finally:
        fast_parser.cache_clear()
