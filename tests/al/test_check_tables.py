"""The checker's registration tables are complete: statements, built-in functions, MOVE clauses."""

from __future__ import annotations

import typing

from robolang.al import nodes as n
from robolang.al.check.builtins import BUILTINS
from robolang.al.check.dispatch import STATEMENTS
from robolang.al.check.moves import CLAUSES
from robolang.al.prelude import FUNCTIONS
from tests.al.util import errors_of


def test_every_statement_node_has_one_handler() -> None:
    assert set(STATEMENTS) == set(typing.get_args(n.Stmt))


def test_builtins_and_prelude_list_the_same_functions() -> None:
    assert set(BUILTINS) == set(FUNCTIONS)


def test_with_clauses_are_the_documented_ones() -> None:
    words = ["APPROACH", "DEPARTURE", "DURATION", "SPEED_FACTOR", "FORCE_FRAME", "STIFFNESS", "CONFIG"]
    assert list(CLAUSES) == words


def test_an_unknown_clause_lists_the_table() -> None:
    found = errors_of("FRAME f; MOVE barm TO f WITH XYZZY = 2;")
    assert [d.code for d in found] == ["E403"]
    assert found[0].hint == "clauses: " + ", ".join(CLAUSES)
