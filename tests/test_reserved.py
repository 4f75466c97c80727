"""robolang.reserved: its word lists equal the front ends' own tables."""

from __future__ import annotations

from robolang import reserved
from robolang.al import prelude
from robolang.al.keywords import KEYWORDS
from robolang.aml.parser import KEYWORDS as AML_KEYWORDS
from robolang.units import NAMED_DIMENSIONS


def test_lists_equal_the_front_ends() -> None:
    assert reserved.unit_names() == frozenset(prelude.UNIT_NAMES)
    assert frozenset(NAMED_DIMENSIONS) == frozenset(prelude.DIMENSION_WORDS)
    assert reserved.VARIABLES == frozenset(prelude.VARIABLES)
    assert reserved.CONSTANTS == frozenset(prelude.CONSTANTS)
    assert reserved.DEVICES == frozenset(prelude.DEVICES)
    assert reserved.FUNCTIONS == frozenset(prelude.FUNCTIONS)
    assert reserved.AL_KEYWORDS == KEYWORDS
    assert reserved.AML_KEYWORDS == AML_KEYWORDS


def test_predeclared_names_what_each_word_is() -> None:
    words = reserved.predeclared()
    assert words["barm"] == "a device"
    assert words["nilrot"] == "a constant"
    assert words["sqrt"] == "a function"
    assert words["mm"] == "a unit"
    assert words["distance"] == "a dimension"
    assert words["cobegin"] == "a reserved word"
    assert words["and"] == "a reserved word of AML"  # in both dialects: the later group names it
    assert "n*m" not in words
    assert all(w == w.lower() for w in words)
