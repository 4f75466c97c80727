"""The AL and AML Pygments lexers: found by name through the plugin entry point, right on real programs."""

from __future__ import annotations

from pathlib import Path

import pytest
from pygments.lexers import get_lexer_by_name, get_lexer_for_filename
from pygments.token import Comment, Error, Keyword, Name, Number, String

from robolang.repl.lexers import AlLexer, AmlLexer
from tests.conftest import REPO


def test_pygments_finds_them_by_name_and_file_name() -> None:
    assert isinstance(get_lexer_by_name("al"), AlLexer)
    assert isinstance(get_lexer_by_name("aml"), AmlLexer)
    assert isinstance(get_lexer_for_filename("tornillo.al"), AlLexer)
    assert isinstance(get_lexer_for_filename("peg.aml"), AmlLexer)


def _tokens(lexer: object, text: str) -> list[tuple[object, str]]:
    return [(tok, value) for tok, value in lexer.get_tokens(text) if value.strip()]  # type: ignore[attr-defined]


def test_al_tokens() -> None:
    text = '{ aprox } MOVE barm TO blue WITH DURATION = 3*segundos; PRINT("ok", FORCE(Z));'
    toks = _tokens(AlLexer(), text)
    assert toks[0] == (Comment.Multiline, "{ aprox }")
    assert (Keyword, "MOVE") in toks and (Keyword, "WITH") in toks
    assert (Name.Constant, "barm") in toks and (Name, "blue") in toks
    assert (Keyword.Type, "segundos") in toks and (Number, "3") in toks
    assert (String.Double, '"ok"') in toks and (Name.Builtin, "FORCE") in toks


def test_aml_tokens() -> None:
    toks = _tokens(AmlLexer(), "-- pick\nP: NEW WHERE(); IF X LT 1 THEN MOVE(GRIPPER, 0.5); PRINT('a''b');")
    assert toks[0] == (Comment.Single, "-- pick")
    assert (Keyword, "NEW") in toks and (Keyword, "LT") in toks and (Keyword, "THEN") in toks
    assert (Name.Builtin, "WHERE") in toks and (Name.Builtin, "MOVE") in toks
    assert (String.Single, "'a''b'") in toks


PROGRAMS = sorted([*(REPO / "programs").rglob("*.al"), *(REPO / "programs").rglob("*.aml")])


@pytest.mark.parametrize("path", PROGRAMS, ids=[str(p.relative_to(REPO)) for p in PROGRAMS])
def test_every_shipped_program_lexes_without_errors(path: Path) -> None:
    lexer = AmlLexer() if path.suffix == ".aml" else AlLexer()
    text = path.read_text(encoding="utf-8")
    tokens = list(lexer.get_tokens(text))
    assert not [v for t, v in tokens if t is Error]
    assert "".join(v for _, v in tokens).rstrip("\n") == text.rstrip("\n")
    assert any(t in Keyword or t in Name.Builtin for t, _ in tokens)
