"""The grammars' %declare'd keywords and the tables that retype names into keywords agree.

A keyword missing from a table would be lexed as a NAME.
"""

from __future__ import annotations

import re

import pytest

from robolang.al.keywords import KEYWORDS as AL_KEYWORDS
from robolang.aml.parser import KEYWORDS as AML_KEYWORDS
from robolang.resources import grammar_path


def _declared(name: str) -> set[str]:
    text = grammar_path(name).read_text(encoding="utf-8")
    words: set[str] = set()
    for line in re.findall(r"^%declare (.*)$", text, re.MULTILINE):
        words |= set(line.split())
    return words


@pytest.mark.parametrize(("grammar", "table"), [("al", AL_KEYWORDS), ("aml", AML_KEYWORDS)])
def test_declared_keywords_are_the_retyped_ones(grammar: str, table: frozenset[str]) -> None:
    assert _declared(grammar) == set(table)


def test_every_al_keyword_is_in_the_reference_list_of_the_docs() -> None:
    from tests.conftest import REPO

    page = (REPO / "docs" / "pages" / "al-language.md").read_text(encoding="utf-8")
    found = re.search(r"Reserved words \(they cannot be names\): `([^`]*)`", page, re.S)
    assert found is not None
    assert set(found.group(1).split()) == set(AL_KEYWORDS)
