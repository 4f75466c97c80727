"""Editor files: the TextMate grammars parse and cover the dialects' word tables; the manifest is whole."""

from __future__ import annotations

import json
import re

import pytest

from tests.conftest import REPO

VSCODE = REPO / "editors" / "vscode"


def _grammar(name: str) -> dict[str, object]:
    data = json.loads((VSCODE / "syntaxes" / f"{name}.tmLanguage.json").read_text(encoding="utf-8"))
    assert isinstance(data, dict)
    return data


def _words(grammar: dict[str, object], rule: str) -> set[str]:
    repository = grammar["repository"]
    assert isinstance(repository, dict)
    match = repository[rule]["match"]
    found = re.search(r"\\b\((.*?)\)", match)
    assert found is not None
    return {w.upper() for w in found.group(1).split("|")}


def test_al_grammar_covers_every_keyword_builtin_constant_and_unit() -> None:
    from robolang.al.keywords import KEYWORDS
    from robolang.al.prelude import CONSTANTS, DEVICES, FUNCTIONS, UNIT_NAMES

    al = _grammar("al")
    assert al["scopeName"] == "source.al"
    assert _words(al, "keyword") == set(KEYWORDS)
    assert _words(al, "function") == set(FUNCTIONS)
    assert _words(al, "unit") == {u.upper() for u in UNIT_NAMES}
    assert _words(al, "constant") >= {c.upper() for c in (*CONSTANTS, *DEVICES)}


def test_aml_grammar_covers_every_keyword_and_routine() -> None:
    from robolang.aml.parser import KEYWORDS
    from robolang.aml.prelude import ROUTINES

    aml = _grammar("aml")
    assert _words(aml, "keyword") == set(KEYWORDS)
    assert _words(aml, "routine") == set(ROUTINES)


@pytest.mark.parametrize(
    ("name", "sample", "rule"),
    [
        ("al", "MOVE barm TO ⊗ - 1*Z*pulgadas;", "keyword"),
        ("al", "{ a comment }", "comment"),
        ("aml", "DMOVE(<3>, <1>, fmons);", "routine"),
    ],
)
def test_grammar_rules_are_valid_regular_expressions(name: str, sample: str, rule: str) -> None:
    grammar = _grammar(name)
    repository = grammar["repository"]
    assert isinstance(repository, dict)
    entry = repository[rule]
    patterns = entry.get("patterns", [entry])
    texts = [p.get("match") or p.get("begin") for p in patterns]
    assert any(re.search(t.replace("(?i)", ""), sample, re.IGNORECASE) for t in texts)


def test_manifest_names_the_grammars_and_configurations() -> None:
    manifest = json.loads((VSCODE / "package.json").read_text(encoding="utf-8"))
    languages = {lang["id"]: lang for lang in manifest["contributes"]["languages"]}
    assert set(languages) == {"al", "aml", "task", "gdp"}
    for lang in ("al", "aml"):
        assert (VSCODE / languages[lang]["configuration"]).is_file()
        json.loads((VSCODE / languages[lang]["configuration"]).read_text(encoding="utf-8"))
    for grammar in manifest["contributes"]["grammars"]:
        assert (VSCODE / grammar["path"]).is_file()


def test_every_word_has_its_one_line_doc() -> None:
    from robolang.al.keywords import KEYWORDS
    from robolang.al.prelude import CONSTANTS, FUNCTIONS
    from robolang.aml.parser import KEYWORDS as AML_KEYWORDS
    from robolang.aml.prelude import ROUTINES
    from robolang.lsp import words

    assert set(words.AL_KEYWORD_DOCS) == set(KEYWORDS)
    assert set(words.AML_KEYWORD_DOCS) == set(AML_KEYWORDS)
    assert set(words.AL_FUNCTION_DOCS) == set(FUNCTIONS)
    assert set(words.AML_ROUTINE_DOCS) == set(ROUTINES)
    assert set(words.AL_CONSTANT_DOCS) == set(CONSTANTS)
