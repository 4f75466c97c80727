"""robolang.runtime.evaluate on the IR of AML expressions: aggregates, items, DOT, frames.

Aggregates evaluate to tuples; arithmetic is element-wise on aggregates of equal size with a
number broadcast over an aggregate (recursively, for nested aggregates); items are 1-based.
Expressions come from the checker (``value_of``), so these tests cover the IR it emits.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from robolang.ir import nodes as ir, types as t
from robolang.runtime.evaluate import EvaluationError, NeedsRobot, assignments, evaluate
from tests.aml.util import INCH, check_ok, const, value_of


def run(text: str) -> dict[str, object]:
    """Evaluate every top-level assignment of a program in order (errors propagate, unlike assignments)."""
    env: dict[int, object] = {}
    names: dict[str, object] = {}
    for stmt in check_ok(text).body:
        if isinstance(stmt, ir.Assign) and isinstance(stmt.target, ir.Var):
            env[stmt.target.uid] = names[stmt.target.name] = evaluate(stmt.value, env)
    return names


def ev(expr: str, setup: str = "") -> object:
    return run(f"{setup}\nresult__ = {expr};")["result__"]


# ---- element-wise arithmetic -------------------------------------------------------------


@pytest.mark.parametrize(
    ("expr", "value"),
    [
        ("1 + 2 * 3", 7.0),
        ("<1, 2> + <10, 20>", (11.0, 22.0)),
        ("<10, 20> - <1, 2>", (9.0, 18.0)),
        ("<1, 2> * <3, 4>", (3.0, 8.0)),
        ("<4, 6> / <2, 3>", (2.0, 2.0)),
        ("<1, 2> * 3", (3.0, 6.0)),
        ("3 * <1, 2>", (3.0, 6.0)),
        ("<1, 2> + 0.5", (1.5, 2.5)),
        ("12 / <2, 3, 4>", (6.0, 4.0, 3.0)),
        ("2 - <1, <2, 3>>", (1.0, (0.0, -1.0))),
        ("<<1, 2>, 3> + <<10, 20>, 30>", ((11.0, 22.0), 33.0)),
        ("<<1, 2>, 3> * <2, 10>", ((2.0, 4.0), 30.0)),
        ("<> + <>", ()),
        ("<> * 3", ()),
        ("(<1, 2> + 1) * 2", (4.0, 6.0)),
    ],
)
def test_element_wise_arithmetic_with_broadcasting(expr: str, value: object) -> None:
    assert ev(expr) == value


def test_the_peg_in_hole_goal_arithmetic() -> None:
    values = run("PEG = <0.5, 1.0, <20, 30, 0>, 16, 10>;\nGOAL = PEG(3) + <0, 0, 1>;\nW = PEG(1) + 0.2;")
    assert values["GOAL"] == (20.0, 30.0, 1.0)
    assert values["W"] == pytest.approx(0.7)


@pytest.mark.parametrize(
    "expr", ["<1, 2> + <1, 2, 3>", "<1, 2, 3> * <1, 2>", "<<1, 2>, 3> - <<1>, 3>", "<1> / <>"]
)
def test_aggregates_of_different_sizes_do_not_combine(expr: str) -> None:
    value = value_of(expr)
    with pytest.raises(EvaluationError, match="aggregates of"):
        evaluate(value)


def test_the_size_mismatch_message_names_both_sizes() -> None:
    with pytest.raises(EvaluationError, match=r"^aggregates of 2 and 3 elements$"):
        evaluate(value_of("<1, 2> + <1, 2, 3>"))


def test_unary_minus_negates_every_element() -> None:
    assert run("a = <1, <2, 3>>; b = -a;")["b"] == (-1.0, (-2.0, -3.0))
    assert run("a = 2; b = -a;")["b"] == -2.0


def test_division_by_zero_is_an_evaluation_error() -> None:
    with pytest.raises(EvaluationError):
        evaluate(value_of("<1, 2> / 0"))


# ---- items (1-based) ------------------------------------------------------------------------


def test_items_are_one_based() -> None:
    values = run("a = <10, 20, 30>; b = a(1); c = a(3); n = <<1, 2>, <3, 4>>; d = n(2, 1); e = n(1);")
    assert (values["b"], values["c"], values["d"], values["e"]) == (10.0, 30.0, 3.0, (1.0, 2.0))


def test_an_item_index_is_truncated_to_a_whole_number() -> None:
    assert ev("a(2.9)", "a = <10, 20, 30>;") == 20.0


@pytest.mark.parametrize(("index", "shown"), [("0", "0"), ("4", "4"), ("-1", "-1")])
def test_an_item_outside_the_aggregate(index: str, shown: str) -> None:
    value = value_of(f"a({index})", "a = <10, 20, 30>;")
    program = check_ok(f"a = <10, 20, 30>;\nresult__ = a({index});")
    a = next(s.target for s in program.body if isinstance(s, ir.Assign) and s.target.name == "a")
    assert isinstance(value, ir.Apply) and value.fn == "aml.item"
    with pytest.raises(EvaluationError, match=f"^index {shown} outside the aggregate$"):
        evaluate(value, {a.uid: (10.0, 20.0, 30.0)})  # type: ignore[union-attr]


def test_an_item_of_a_number_is_an_error() -> None:
    item = ir.Apply("aml.item", (const(5.0), const(1.0)), t.DYNAMIC)
    with pytest.raises(EvaluationError, match="index 1 outside the aggregate"):
        evaluate(item)


def test_assignments_apply_an_element_assignment() -> None:
    # a(2) = 5 is an assignment too: what is read afterwards sees the new element.
    assert assignments(check_ok("a = <1, 2, 3>;\na(2) = 5;\nb = a;"))["b"] == (1.0, 5.0, 3.0)


def test_a_computed_goal_splits_into_items() -> None:
    program = check_ok("MOVE(<1, 4>, <10, 20> + <1, 1>);")
    declare, assign, stmt = program.body
    assert isinstance(declare, ir.Declare) and isinstance(assign, ir.Assign) and isinstance(stmt, ir.MoveStmt)
    env = {declare.var.uid: evaluate(assign.value)}
    assert isinstance(stmt.move.target, ir.JointTarget)
    values = [evaluate(v, env) for v in stmt.move.target.values]
    assert values == [pytest.approx(11 * INCH, abs=1e-15), pytest.approx(math.radians(21), abs=1e-15)]


# ---- DOT -----------------------------------------------------------------------------------


def test_dot_of_two_aggregates_is_their_scalar_product() -> None:
    assert ev("DOT(<1, 2, 3>, <4, 5, 6>)") == 32.0
    assert ev("DOT(<>, <>)") == 0.0
    assert ev("DOT(<0.5>, <4>)") == 2.0


def test_dot_of_two_frames_composes_them() -> None:
    values = run(
        "a = <<1, 0, 0>, EULERROT(<0, 0, 90>)>;\nb = <<2, 0, 0>, EULERROT(<90, 0, 0>)>;\n"
        "ab = DOT(a, b);\nba = DOT(b, a);"
    )
    a, b = np.asarray(values["a"]), np.asarray(values["b"])
    np.testing.assert_allclose(values["ab"], a @ b, atol=1e-15)
    np.testing.assert_allclose(values["ba"], b @ a, atol=1e-15)
    # a's x axis is the world's y: b's 2 inches along it land at (1, 2, 0) inches
    np.testing.assert_allclose(np.asarray(values["ab"])[:3, 3], np.array([1, 2, 0]) * INCH, atol=1e-15)
    assert not np.allclose(values["ab"], values["ba"])


def test_dot_of_the_identity_frame_changes_nothing() -> None:
    values = run(
        "f = <<1, 2, 3>, EULERROT(<10, 20, 30>)>;\nI = <<0, 0, 0>, EULERROT(<0, 0, 0>)>;\n"
        "g = DOT(f, I);\nh = DOT(I, f);"
    )
    np.testing.assert_allclose(values["g"], values["f"], atol=1e-15)
    np.testing.assert_allclose(values["h"], values["f"], atol=1e-15)


@pytest.mark.parametrize(
    "expr",
    [
        "DOT(1, 2)",
        "DOT(<1, 2>, 3)",
        "DOT(<1, 2>, <1, 2, 3>)",
        "DOT(<<1, 2, 3>, EULERROT(<0, 0, 0>)>, <1, 2, 3>)",
    ],
)
def test_dot_of_other_values_is_an_evaluation_error(expr: str) -> None:
    with pytest.raises(EvaluationError):
        evaluate(value_of(expr))


# ---- frames at run time -----------------------------------------------------------------------


def test_a_frame_from_variables() -> None:
    values = run("p = <1, 2, 3>;\nf = <p, EULERROT(<0, 0, 0>)>;")
    expected = np.eye(4)
    expected[:3, 3] = np.array([1, 2, 3]) * INCH
    np.testing.assert_allclose(values["f"], expected, atol=1e-15)


@pytest.mark.parametrize("position", ["<1, 2>", "<1, 2, 3, 4>", "5"])
def test_a_frame_position_of_the_wrong_size_at_run_time(position: str) -> None:
    program = check_ok(f"p = {position};\nf = <p, EULERROT(<0, 0, 0>)>;")
    assign = program.body[-1]
    assert isinstance(assign, ir.Assign)
    env = {program.body[-2].target.uid: evaluate(program.body[-2].value)}  # type: ignore[union-attr]
    with pytest.raises(EvaluationError, match="three coordinates"):
        evaluate(assign.value, env)


# ---- other built-ins ----------------------------------------------------------------------


def test_the_if_expression_evaluates_only_the_chosen_branch() -> None:
    values = run("a = <1>;\nb = IF 1 THEN 5 ELSE a(9);\nc = IF 0 THEN a(9) ELSE <6>;")
    assert (values["b"], values["c"]) == (5.0, (6.0,))


@pytest.mark.parametrize(
    ("expr", "value"),
    [
        ("SQRT(16)", 4.0),
        ("ABS(-3)", 3.0),
        ("SIN(30)", 0.5),  # AML angles are degrees
        ("COS(60)", 0.5),
        ("TAN(45)", 1.0),
        ("ATAN2(1, 1)", 45.0),
        ("SIZE(<1, <2, 3>, 4>)", 3.0),
    ],
)
def test_numeric_routines_need_no_robot(expr: str, value: float) -> None:
    assert evaluate(value_of(expr)) == pytest.approx(value, abs=1e-12)


def test_relations_need_no_robot() -> None:
    cases = {"1 < 2": True, "2 LE 1": False, "1 = 1": True, "1 <> 1": False, "1 GE 1": True, "2 GT 3": False}
    assert {expr: bool(evaluate(value_of(expr))) for expr in cases} == cases


@pytest.mark.parametrize(
    ("expr", "fn"),
    [
        ("QPOSITION(<1, 2>)", "aml.qposition"),
        ("WHERE()", "aml.where"),
        ("WHERE(ARM)", "aml.where_frame"),
        ("QMONITOR(MONITOR(<FZ>, 1, 0, 1))", "aml.qmonitor"),
    ],
)
def test_reading_the_robot_needs_the_robot(expr: str, fn: str) -> None:
    with pytest.raises(NeedsRobot, match=fn):
        evaluate(value_of(expr))


def test_assignments_skip_what_needs_the_robot_and_keep_the_rest() -> None:
    values = assignments(check_ok("w = WHERE();\nx = <1, 2>;\nq = QPOSITION(3) + 1;\ny = x * 2;"))
    assert values == {"x": (1.0, 2.0), "y": (2.0, 4.0)}


def test_assignments_run_blocks_but_not_subrs() -> None:
    values = assignments(check_ok("F: SUBR; z = 9; END;\nBEGIN a = 1; b = a + 1; END;"))
    assert values == {"a": 1.0, "b": 2.0}


def test_evaluate_an_aggregate_literal_left_to_right() -> None:
    agg = ir.Aggregate((const(1.0), const("x"), ir.Aggregate((), t.AggregateType(0))), t.AggregateType(3))
    assert evaluate(agg) == (1.0, "x", ())
