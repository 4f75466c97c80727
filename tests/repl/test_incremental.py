"""The REPL's incremental front end: complete or not, names across inputs, failed inputs leave no trace."""

from __future__ import annotations

import pytest

from robolang.ir import nodes as ir
from robolang.session.incremental import IncrementalFrontEnd


@pytest.fixture
def al() -> IncrementalFrontEnd:
    return IncrementalFrontEnd("al", "puma560", ("blue",))


@pytest.fixture
def aml() -> IncrementalFrontEnd:
    return IncrementalFrontEnd("aml", "rs1")


@pytest.mark.parametrize(("text", "more"), [
    ("BEGIN", True),
    ("BEGIN\n  PRINT(1);", True),
    ("BEGIN\n  PRINT(1);\nEND", False),
    ("MOVE barm TO blue WITH", True),
    ("MOVE barm TO blue", False),
    ("PRINT(\"open string", True),
    ("{ an open comment", True),
    ("x ← 3 +", True),
    ("IF TRUE THEN", True),
    ("PRINT(1));", False),  # a real syntax error: complete, and reported
    ("", False),
])
def test_al_needs_more(al: IncrementalFrontEnd, text: str, more: bool) -> None:
    assert al.needs_more(text) is more


@pytest.mark.parametrize(("text", "more"), [
    ("S: SUBR(A);", True),
    ("S: SUBR(A);\n  RETURN(A);\nEND;", False),
    ("MOVE(<1,2,3>,", True),
    ("X: NEW 3;", False),
    ("PRINT('open", True),
])
def test_aml_needs_more(aml: IncrementalFrontEnd, text: str, more: bool) -> None:
    assert aml.needs_more(text) is more


def test_declarations_persist_and_uids_do_not_collide(al: IncrementalFrontEnd) -> None:
    first = al.check("FRAME a; a ← blue;")
    second = al.check("PRINT(a);")
    assert first.ok and second.ok
    declared = next(s for s in first.body if isinstance(s, ir.Declare))
    printed = second.body[0]
    assert isinstance(printed, ir.Print)
    used = printed.items[0]
    assert isinstance(used, ir.Var) and used.uid == declared.var.uid


def test_a_failed_input_leaves_no_trace(al: IncrementalFrontEnd) -> None:
    bad = al.check("FRAME b; b ← nosuch;")
    assert not bad.ok and bad.body == ()
    assert [d.code for d in bad.diagnostics if d.is_error] == ["E202"]
    after = al.check("PRINT(b);")
    assert [d.code for d in after.diagnostics if d.is_error] == ["E202"]  # b was never declared
    assert "b" not in {v.name for v in al.variables()}


def test_declaring_again_replaces_the_variable(al: IncrementalFrontEnd) -> None:
    assert al.check("SCALAR n; n ← 2;").ok
    again = al.check("FRAME n;")
    assert again.ok, again.diagnostics
    (var,) = [v for v in al.variables() if v.name == "n"]
    assert str(var.type) != "SCALAR" and var.type.__class__.__name__ == "FrameType"
    twice = al.check("FRAME m; FRAME m;")  # twice in one input is still an error
    assert [d.code for d in twice.diagnostics if d.is_error] == ["E209"]


def test_implicit_declarations_are_emitted_with_their_input(al: IncrementalFrontEnd) -> None:
    inc = al.check("k ← 3*mm;")
    assert inc.ok
    assert isinstance(inc.body[0], ir.Declare) and inc.body[0].var.name == "k"
    assert not any(isinstance(s, ir.Declare) for s in al.check("k ← 4*mm;").body)


def test_a_procedure_defined_in_one_input_is_called_in_the_next(al: IncrementalFrontEnd) -> None:
    proc = al.check("PROCEDURE hello; BEGIN PRINT(\"hi\"); END;")
    assert proc.ok and [p.name for p in proc.procedures] == ["hello"]
    call = al.check("hello;")
    assert call.ok and call.procedures == ()
    assert isinstance(call.body[0], ir.CallProc) and call.body[0].proc == proc.procedures[0].uid
    assert al.procedures() == ["hello"]


def test_aml_subrs_and_globals_across_inputs(aml: IncrementalFrontEnd) -> None:
    assert aml.check("TWICE: SUBR(A);\n  RETURN(2*A);\nEND;").ok
    assert aml.check("X: NEW TWICE(3);").ok
    redefined = aml.check("TWICE: SUBR(A);\n  RETURN(3*A);\nEND;")
    assert redefined.ok and len(redefined.procedures) == 1
    assert aml.check("X: NEW 1;").ok  # a NEW again at the REPL replaces it
    assert [d.code for d in aml.check("Y = NOSUCH;").diagnostics if d.is_error] == ["E202"]


def test_words_include_the_session_names(al: IncrementalFrontEnd) -> None:
    al.check("FRAME pick_up;")
    words = al.words()
    assert {"pick_up", "MOVE", "pulgadas", "barm", "INPUT", "HERE"} <= set(words)
