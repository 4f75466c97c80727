"""robolang.ir.format prints every IR statement class through its table."""

from __future__ import annotations

import typing

from robolang.ir import nodes as ir
from robolang.ir.format import STATEMENTS


def test_every_statement_class_has_a_printer() -> None:
    assert set(STATEMENTS) == set(typing.get_args(ir.Stmt))
