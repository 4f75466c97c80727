"""The AML checker: the IR of motions, sensing and routines, scopes and SUBRs, and every error code.

Joint goals are in the robot's units in the source (inches for a prismatic joint, degrees for a
revolute one) and SI in the IR: each goal is ``mul(value, inches|deg)``, the unit chosen per joint
from the robot model (rs1: joints 1-3 prismatic; puma560: all revolute; stanford: joint 3).
"""

from __future__ import annotations

import numpy as np
import pytest

from robolang.ir import nodes as ir, types as t
from robolang.runtime.evaluate import evaluate
from robolang.source import Span
from robolang.units import LENGTH
from tests.al.util import walk
from tests.aml.util import (
    DEG,
    INCH,
    check,
    check_ok,
    codes,
    col,
    const,
    diagnostics_of,
    hands,
    moves,
    report,
    the_move,
    value_of,
    where,
)

ARM = ir.Device("barm", "arm", t.FRAME)
HAND = ir.Device("bhand", "hand", t.ScalarType(LENGTH))


def goals(move: ir.Move) -> list[tuple[int, ir.Expr, str, float]]:
    """(joint, the goal as written, unit label, unit factor) for each joint of a joint move."""
    target = move.target
    assert isinstance(target, ir.JointTarget)
    out = []
    for joint, value in zip(target.joints, target.values, strict=True):
        assert isinstance(value, ir.Apply) and value.fn == "mul" and value.type == t.TRUTH
        raw, unit = value.args
        assert isinstance(unit, ir.Const) and isinstance(unit.value, float)
        out.append((joint, raw, unit.label, unit.value))
    return out


def literal_goals(move: ir.Move) -> list[tuple[int, float, str]]:
    """(joint, number as written, unit label) for a move whose goals are literal numbers."""
    out = []
    for joint, raw, label, factor in goals(move):
        assert isinstance(raw, ir.Const)
        assert factor == pytest.approx(INCH if label == "inches" else DEG, rel=1e-15)
        out.append((joint, raw.value, label))
    return out  # type: ignore[return-value]


def var_named(program: ir.Program, name: str) -> ir.Var:
    found = {v.uid: v for v in walk(program) if isinstance(v, ir.Var) and v.name == name}
    assert len(found) == 1, found
    return next(iter(found.values()))


def only(diagnostics: list, code: str):  # type: ignore[no-untyped-def]
    assert [d.code for d in diagnostics] == [code], diagnostics
    return diagnostics[0]


# ---- MOVE / DMOVE: selectors and units ------------------------------------------------------

IN, DG = "inches", "deg"
SELECTOR = "a joint selector is a joint number, a joint name, GRIPPER, ARM, or an aggregate of joint numbers"


@pytest.mark.parametrize(
    ("robot", "text", "expected"),
    [
        ("rs1", "MOVE(1, 10);", [(1, 10.0, IN)]),
        ("rs1", "MOVE(3, -1.0);", [(3, -1.0, IN)]),
        ("rs1", "MOVE(4, 20);", [(4, 20.0, DG)]),
        ("rs1", "MOVE(<1, 4>, <10, 20>);", [(1, 10.0, IN), (4, 20.0, DG)]),
        ("rs1", "MOVE(<6, 1>, <5, 2>);", [(6, 5.0, DG), (1, 2.0, IN)]),
        (
            "rs1",
            "MOVE(<1,2,3,4,5,6>, <1,2,3,4,5,6>);",
            [(1, 1.0, IN), (2, 2.0, IN), (3, 3.0, IN), (4, 4.0, DG), (5, 5.0, DG), (6, 6.0, DG)],
        ),
        ("rs1", "MOVE(JX, 1);", [(1, 1.0, IN)]),
        (
            "rs1",
            "MOVE(<JY, JZ, JYAW, JP, JR>, <2, 3, 4, 5, 6>);",
            [(2, 2.0, IN), (3, 3.0, IN), (4, 4.0, DG), (5, 5.0, DG), (6, 6.0, DG)],
        ),
        ("rs1", "move(<jyaw, jz>, <1, 2>);", [(4, 1.0, DG), (3, 2.0, IN)]),
        ("rs1", "MOVE(J5, 3);", [(5, 3.0, DG)]),
        ("rs1", "MOVE(<J1, J6>, <1, 2>);", [(1, 1.0, IN), (6, 2.0, DG)]),
        ("rs1", "MOVE(<1, JZ, J5>, <1, 2, 3>);", [(1, 1.0, IN), (3, 2.0, IN), (5, 3.0, DG)]),
        ("rs1", "MOVE(<3>, <1>);", [(3, 1.0, IN)]),
        ("puma560", "MOVE(1, 10);", [(1, 10.0, DG)]),
        ("puma560", "MOVE(<1, 4>, <10, 20>);", [(1, 10.0, DG), (4, 20.0, DG)]),
        (
            "puma560",
            "MOVE(<1,2,3,4,5,6>, <1,2,3,4,5,6>);",
            [(1, 1.0, DG), (2, 2.0, DG), (3, 3.0, DG), (4, 4.0, DG), (5, 5.0, DG), (6, 6.0, DG)],
        ),
        ("puma560", "MOVE(<J2, J3>, <-45, 90>);", [(2, -45.0, DG), (3, 90.0, DG)]),
        ("stanford", "MOVE(<1, 3>, <10, 5>);", [(1, 10.0, DG), (3, 5.0, IN)]),
        ("planar2", "MOVE(<J1, 2>, <30, 60>);", [(1, 30.0, DG), (2, 60.0, DG)]),
    ],
)
def test_move_selectors_and_units(robot: str, text: str, expected: list[tuple[int, float, str]]) -> None:
    for word, relative in (("MOVE", False), ("DMOVE", True)):
        source = text.replace("MOVE", word).replace("move", word.lower())
        move = the_move(source, robot)
        assert move.subject == ARM
        assert isinstance(move.target, ir.JointTarget)
        assert move.target.relative is relative
        assert literal_goals(move) == expected
        assert (move.guards, move.profile, move.via, move.monitors) == ((), None, (), ())


def test_the_joint_goals_become_si() -> None:
    move = the_move("MOVE(<1, 4>, <10, 20>);")
    assert isinstance(move.target, ir.JointTarget)
    si = [evaluate(v) for v in move.target.values]
    assert si == [pytest.approx(10 * 0.0254, abs=1e-15), pytest.approx(np.radians(20), abs=1e-15)]
    puma = the_move("MOVE(<1, 4>, <10, 20>);", "puma560")
    assert isinstance(puma.target, ir.JointTarget)
    assert [evaluate(v) for v in puma.target.values] == pytest.approx(np.radians([10, 20]), abs=1e-15)


def test_the_seed_motions() -> None:
    program = check_ok("MOVE(<1, 4>, <10, 20>);\nDMOVE(<1,3,6>, <1,2,5>);")
    absolute, relative = moves(program)
    assert literal_goals(absolute) == [(1, 10.0, IN), (4, 20.0, DG)]
    assert isinstance(relative.target, ir.JointTarget) and relative.target.relative
    assert literal_goals(relative) == [(1, 1.0, IN), (3, 2.0, IN), (6, 5.0, DG)]
    assert [type(s).__name__ for s in program.body] == ["MoveStmt", "MoveStmt"]


def test_the_move_statement_and_its_parts_carry_the_call_span() -> None:
    text = "x = 1; MOVE(<1, 4>, <10, 20>);"
    [stmt] = [s for s in check_ok(text).body if isinstance(s, ir.MoveStmt)]
    assert where(stmt.span) == (1, col(text, "MOVE"), 1, len(text))
    assert stmt.move.span == stmt.span
    assert stmt.move.target.span == stmt.span


def test_a_joint_selector_in_command_form() -> None:
    move = the_move("(DMOVE <1, 4> <2, 3>);")
    assert isinstance(move.target, ir.JointTarget) and move.target.relative
    assert literal_goals(move) == [(1, 2.0, IN), (4, 3.0, DG)]


# ---- the gripper ----------------------------------------------------------------------------


def _width(value: float) -> ir.Apply:
    return ir.Apply(
        "mul",
        (const(value, str(value)), ir.Const(INCH, t.ScalarType(LENGTH), "inches")),
        t.ScalarType(LENGTH),
    )


@pytest.mark.parametrize("name", ["GRIPPER", "gripper", "PINZA", "pinza", "JAW", "HAND", "MANO", "<GRIPPER>"])
@pytest.mark.parametrize("robot", ["rs1", "puma560"])
def test_gripper_moves_are_hand_statements_in_inches(name: str, robot: str) -> None:
    program = check_ok(f"MOVE({name}, 2.5);\nDMOVE({name}, 1);", robot)
    assert program.body == (
        ir.Hand("move", HAND, ir.Apply("mul", (const(2.5, "2.5"), _width(0).args[1]), t.ScalarType(LENGTH))),
        ir.Hand("move_by", HAND, ir.Apply("mul", (const(1.0, "1"), _width(0).args[1]), t.ScalarType(LENGTH))),
    )
    assert not moves(program)
    [first, _] = hands(program)
    assert first.width is not None and evaluate(first.width) == pytest.approx(2.5 * INCH, abs=1e-15)


def test_gripper_goal_can_be_computed() -> None:
    program = check_ok("w = 1; MOVE(GRIPPER, w + 0.2);")
    [hand] = hands(program)
    assert hand.width is not None and isinstance(hand.width, ir.Apply)
    inner, unit = hand.width.args
    assert isinstance(inner, ir.Apply) and inner.fn == "aml.add"
    assert inner.args == (var_named(program, "w"), const(0.2, "0.2"))
    assert unit == ir.Const(INCH, t.ScalarType(LENGTH), "inches")


def test_gripper_move_with_a_monitor() -> None:
    program = check_ok("m = MONITOR(<SLP, SLR>, 1, 0, 16);\nMOVE(GRIPPER, 0, m);")
    [hand] = hands(program)
    assert hand.op == "move"
    assert hand.guards == (var_named(program, "m"),)


def test_gripper_takes_one_goal() -> None:
    text = "MOVE(GRIPPER, <1, 2>);"
    d = only(diagnostics_of(text), "E605")
    assert d.message == "MOVE selects 1 joint(s) but gives 2 goal(s)"
    assert where(d.span) == (1, col(text, "<1"), 1, col(text, ");"))


def test_a_speed_profile_on_a_gripper_move_is_not_dropped_silently() -> None:
    # ir.Hand has no profile: a <speed, accel, decel> on the gripper must be an error, not vanish.
    text = "MOVE(GRIPPER, 1, <1, 2, 3>);"
    d = only(diagnostics_of(text), "E604")
    assert d.span.column == col(text, "<1, 2")


# ---- the whole arm: frame goals ---------------------------------------------------------------


def _rz(deg: float) -> np.ndarray:
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


@pytest.mark.parametrize("arm", ["ARM", "arm", "BRAZO"])
@pytest.mark.parametrize("robot", ["rs1", "puma560"])
def test_move_arm_to_a_frame_literal(arm: str, robot: str) -> None:
    move = the_move(f"MOVE({arm}, <<1, 2, 3>, EULERROT(<0, 0, 90>)>);", robot)
    assert move.subject == ARM
    assert isinstance(move.target, ir.FrameTarget)
    pose = move.target.pose
    assert isinstance(pose, ir.Apply) and (pose.fn, pose.type) == ("frame", t.FRAME)
    rot, pos = pose.args
    assert rot == ir.Apply(
        "aml.eulerrot",
        (ir.Aggregate(tuple(const(float(v), str(v)) for v in (0, 0, 90)), t.AggregateType(3)),),
        t.ROT,
    )
    assert isinstance(pos, ir.Apply) and pos.fn == "aml.vector"
    assert pos.args[1] == ir.Const(INCH, t.ScalarType(LENGTH), "inches")
    matrix = evaluate(pose)
    expected = np.eye(4)
    expected[:3, :3] = _rz(90)
    expected[:3, 3] = np.array([1, 2, 3]) * INCH
    np.testing.assert_allclose(matrix, expected, atol=1e-12)


def test_move_arm_to_a_computed_frame() -> None:
    program = check_ok("f = <<1, 2, 3>, EULERROT(<0, 0, 0>)>;\nMOVE(ARM, f);\nMOVE(ARM, DOT(WHERE(ARM), f));")
    first, second = moves(program)
    assert first.target == ir.FrameTarget(var_named(program, "f"))
    assert isinstance(second.target, ir.FrameTarget)
    dot = second.target.pose
    assert isinstance(dot, ir.Apply) and dot.fn == "aml.dot"
    assert dot.args == (ir.Apply("aml.where_frame", (), t.FRAME), var_named(program, "f"))


def test_move_arm_with_a_profile_and_with_monitors() -> None:
    frame = "<<1, 2, 3>, EULERROT(<0, 0, 0>)>"
    move = the_move(f"MOVE(ARM, {frame}, <1, 2, 3>);")
    assert move.profile == ir.MotionProfile(const(1.0, "1"), const(2.0, "2"), const(3.0, "3"))
    program = check_ok(f"m = MONITOR(<FZ>, 1, -5, 5);\nMOVE(ARM, {frame}, m);")
    [move] = moves(program)
    assert move.guards == (var_named(program, "m"),) and move.profile is None


@pytest.mark.parametrize(
    ("text", "fragment", "message"),
    [
        (
            "DMOVE(ARM, <<1,2,3>, EULERROT(<0,0,90>)>);",
            "ARM",
            "DMOVE moves joints; move the arm relative to where it is with "
            "MOVE(ARM, DOT(WHERE(ARM), offset))",
        ),
        ("MOVE(ARM, 3);", "3", "MOVE(ARM, …) needs a frame, not a dimensionless SCALAR"),
        ("MOVE(ARM, <1, 2, 3>);", "<1, 2, 3>", "MOVE(ARM, …) needs a frame, not an aggregate of 3"),
        ("MOVE(ARM, 'home');", "'home'", "MOVE(ARM, …) needs a frame, not a string"),
        ("MOVE(ARM, EULERROT(<0, 0, 0>));", "EULERROT(<0, 0, 0>)", "MOVE(ARM, …) needs a frame, not a ROT"),
    ],
)
def test_e603_arm_moves(text: str, fragment: str, message: str) -> None:
    d = only(diagnostics_of(text), "E603")
    assert d.message == message
    assert where(d.span) == (1, col(text, fragment), 1, col(text, fragment) + len(fragment))


def test_e603_hint_shows_a_frame() -> None:
    d = only(diagnostics_of("MOVE(ARM, 3);"), "E603")
    assert d.hint == "a frame is <<x, y, z>, EULERROT(<a, b, c>)>"


# ---- profiles and guards -------------------------------------------------------------------


def test_the_seed_profile() -> None:
    text = "MOVE(<1, 4>, <10, 20>, <1,1,1>);"
    move = the_move(text)
    assert literal_goals(move) == [(1, 10.0, IN), (4, 20.0, DG)]
    one = const(1.0, "1")
    assert move.profile == ir.MotionProfile(one, one, one)
    assert move.profile.span.column == col(text, "<1,1,1>")
    assert move.guards == ()


def test_a_profile_keeps_its_three_values_in_order_unscaled() -> None:
    move = the_move("DMOVE(3, 1, <0.5, 2, 3>);")
    assert move.profile is not None
    assert [
        evaluate(v) for v in (move.profile.speed, move.profile.acceleration, move.profile.deceleration)
    ] == [0.5, 2.0, 3.0]


def test_a_profile_written_with_arithmetic_is_a_profile() -> None:
    # Three plain numbers are a <speed, accel, decel>, literal or not; they are not three monitors.
    move = the_move("MOVE(1, 1, <0.5*2, 1, 1>);")
    assert move.profile is not None and move.guards == ()
    assert evaluate(move.profile.speed) == 1.0


def test_the_seed_guarded_move() -> None:
    program = check_ok("F = 10;\nfmons=MONITOR(<SLP,SLR>, 1,0,F);\nDMOVE(<3>,<1>,fmons);")
    [move] = moves(program)
    assert isinstance(move.target, ir.JointTarget) and move.target.relative
    assert literal_goals(move) == [(3, 1.0, IN)]
    assert move.guards == (var_named(program, "fmons"),)
    assert move.profile is None


def test_an_aggregate_of_monitors_and_a_monitor_expression_guard_a_move() -> None:
    program = check_ok("m = MONITOR(<FZ>, 1, 0, 1);\nn = MONITOR(<TX>, 0, 0, 1);\nMOVE(1, 1, <m, n>);")
    [move] = moves(program)
    assert move.guards == (var_named(program, "m"), var_named(program, "n"))
    move = the_move("MOVE(1, 1, MONITOR(<FZ>, 1, 0, 5));")
    [guard] = move.guards
    assert isinstance(guard, ir.Apply) and (guard.fn, guard.type) == ("aml.monitor", t.MONITOR)


@pytest.mark.parametrize(
    ("text", "fragment", "message"),
    [
        (
            "MOVE(1, 1, 2);",
            "2)",
            "the third argument of MOVE is <speed, acceleration, deceleration> or a monitor",
        ),
        (
            "DMOVE(1, 1, 7);",
            "7",
            "the third argument of DMOVE is <speed, acceleration, deceleration> or a monitor",
        ),
        ("MOVE(1, 1, 'x');", "'x'", "MOVE stops on monitors; this is a string"),
        ("MOVE(1, 1, <1, 2, 3, 4>);", "1, 2, 3, 4", "MOVE stops on monitors; this is a dimensionless SCALAR"),
    ],
)
def test_e604_bad_third_argument(text: str, fragment: str, message: str) -> None:
    ds = diagnostics_of(text)
    assert {d.code for d in ds} == {"E604"}
    assert ds[0].message == message
    assert ds[0].span.column == col(text, fragment)


# ---- computed goals -------------------------------------------------------------------------


def test_a_computed_goal_is_evaluated_once_into_a_temporary() -> None:
    text = "MOVE(<1, 4>, <10, 20> + 1);"
    program = check_ok(text)
    declare, assign, stmt = program.body
    assert isinstance(declare, ir.Declare) and isinstance(assign, ir.Assign) and isinstance(stmt, ir.MoveStmt)
    temp = declare.var
    where_goal = col(text, "<10")
    assert (temp.name, temp.type, temp.owner) == (f"goal@1:{where_goal}", t.DYNAMIC, 0)
    assert assign.target == temp
    assert isinstance(assign.value, ir.Apply) and assign.value.fn == "aml.add"
    items = [raw for _, raw, _, _ in goals(stmt.move)]
    assert items == [ir.Apply("aml.item", (temp, const(float(i), str(i))), t.DYNAMIC) for i in (1, 2)]
    assert [label for _, _, label, _ in goals(stmt.move)] == [IN, DG]
    # run it: the temporary holds <11, 21>; the joints take its items in SI
    env = {temp.uid: evaluate(assign.value)}
    assert env[temp.uid] == (11.0, 21.0)
    assert isinstance(stmt.move.target, ir.JointTarget)
    values = [evaluate(v, env) for v in stmt.move.target.values]
    assert values == [pytest.approx(11 * INCH, abs=1e-15), pytest.approx(np.radians(21), abs=1e-15)]


def test_two_computed_goals_get_two_temporaries() -> None:
    program = check_ok("a = <1, 2>;\nMOVE(<1, 2>, a + 1);\nDMOVE(<1, 2>, a * 2);")
    temps = [s.var for s in program.body if isinstance(s, ir.Declare) and s.var.name.startswith("goal@")]
    assert [v.name for v in temps] == ["goal@2:14", "goal@3:15"]
    assert temps[0].uid != temps[1].uid


def test_a_goal_that_is_a_variable_is_read_directly() -> None:
    program = check_ok("a = <1, 2>;\nMOVE(<1, 2>, a);")
    a = var_named(program, "a")
    assert not [v for v in walk(program) if isinstance(v, ir.Var) and v.name.startswith("goal@")]
    [move] = moves(program)
    assert [raw for _, raw, _, _ in goals(move)] == [
        ir.Apply("aml.item", (a, const(float(i), str(i))), t.DYNAMIC) for i in (1, 2)
    ]


def test_a_single_joint_takes_a_computed_goal_whole() -> None:
    program = check_ok("HOLE = <25, 35, 0>;\nMOVE(3, HOLE(3) + 1);")
    [move] = moves(program)
    [(joint, raw, label, _)] = goals(move)
    assert (joint, label) == (3, IN)
    assert raw == ir.Apply(
        "aml.add",
        (ir.Apply("aml.item", (var_named(program, "HOLE"), const(3.0, "3")), t.DYNAMIC), const(1.0, "1")),
        t.DYNAMIC,
    )
    assert not [v for v in walk(program) if isinstance(v, ir.Var) and v.name.startswith("goal@")]


def test_a_computed_goal_inside_a_subr_belongs_to_its_activation() -> None:
    program = check_ok("P: SUBR(G);\n  MOVE(<1, 2, 3>, G + <0, 0, 1>);\nEND;")
    [proc] = program.procedures
    declare = proc.body[0]
    assert isinstance(declare, ir.Declare)
    assert (declare.var.name, declare.var.owner) == ("goal@2:19", proc.uid)


# ---- sensing and other built-ins -------------------------------------------------------------

SLP, SLR = const("SLP"), const("SLR")


def test_monitor() -> None:
    program = check_ok("F = 10;\nfmons = MONITOR(<SLP, SLR>, 1, 0, F);")
    value = value_of("MONITOR(<SLP, SLR>, 1, 0, F)", "F = 10;")
    assert value == ir.Apply(
        "aml.monitor",
        (
            ir.Aggregate((SLP, SLR), t.AggregateType(2)),
            const(1.0, "1"),
            const(0.0, "0"),
            var_named(program, "F"),
        ),
        t.MONITOR,
    )


def test_monitor_sensor_names() -> None:
    value = value_of("MONITOR(<fx, FY, Fz, TX, ty, TZ, slp, SLR>, 0, -1, 1)")
    assert isinstance(value, ir.Apply)
    sensors = value.args[0]
    assert isinstance(sensors, ir.Aggregate)
    assert [s.value for s in sensors.items] == ["FX", "FY", "FZ", "TX", "TY", "TZ", "SLP", "SLR"]  # type: ignore[union-attr]
    single = value_of("MONITOR(FZ, 1, 0, 5)")
    assert isinstance(single, ir.Apply) and single.args[0] == ir.Aggregate((const("FZ"),), t.AggregateType(1))


def test_monitor_type_may_be_computed() -> None:
    assert value_of("MONITOR(<FZ>, k, 0, 5)", "k = 1;").type == t.MONITOR


def test_e610_unknown_sensor() -> None:
    text = "m = MONITOR(<SLP, SLX>, 1, 0, 1);"
    d = only(diagnostics_of(text), "E610")
    assert (d.message, where(d.span)) == (
        "unknown sensor 'SLX'",
        (1, col(text, "SLX"), 1, col(text, "SLX") + 3),
    )
    assert d.hint == "sensors: SLP, SLR, FX, FY, FZ, TX, TY, TZ"
    text = "m = MONITOR(<3>, 1, 0, 1);"
    d = only(diagnostics_of(text), "E610")
    assert (d.message, d.span.column) == (
        "MONITOR's first argument names sensors: <SLP, SLR>",
        col(text, "3"),
    )


@pytest.mark.parametrize("kind", ["2", "-1", "0.5"])
def test_e609_monitor_type_is_0_or_1(kind: str) -> None:
    text = f"m = MONITOR(<SLP>, {kind}, 0, 1);"
    d = only(diagnostics_of(text), "E609")
    assert d.message == "the type of a MONITOR is 1 (trip outside the range) or 0 (trip inside it)"
    assert d.span.column == col(text, kind + ",")


def test_qmonitor_qposition_where() -> None:
    setup = "m = MONITOR(<FZ>, 1, 0, 1);"
    q = value_of("QMONITOR(m)", setup)
    assert isinstance(q, ir.Apply) and (q.fn, q.type) == ("aml.qmonitor", t.TRUTH)
    [m] = q.args
    assert isinstance(m, ir.Var) and m.name == "m"
    assert value_of("QPOSITION(<1, 2>)") == ir.Apply(
        "aml.qposition", (const(1.0, "1"), const(2.0, "2")), t.AggregateType(2)
    )
    assert value_of("QPOSITION(JZ)") == ir.Apply("aml.qposition", (const(3.0, "3"),), t.TRUTH)
    assert value_of("QPOSITION(3)") == ir.Apply("aml.qposition", (const(3.0, "3"),), t.TRUTH)
    assert value_of("QPOSITION(GRIPPER)") == ir.Apply("aml.qposition", (const("GRIPPER"),), t.TRUTH)
    assert value_of("QPOSITION(ARM)") == ir.Apply("aml.where_frame", (), t.FRAME)
    assert value_of("WHERE()") == ir.Apply("aml.where", (), t.AggregateType(6))
    assert value_of("WHERE()", robot="planar2") == ir.Apply("aml.where", (), t.AggregateType(2))
    assert value_of("WHERE(ARM)") == ir.Apply("aml.where_frame", (), t.FRAME)
    assert value_of("WHERE(<1, 4>)") == ir.Apply(
        "aml.qposition", (const(1.0, "1"), const(4.0, "4")), t.AggregateType(2)
    )


def test_queries_check_their_joints() -> None:
    text = "q = QPOSITION(9);"
    d = only(diagnostics_of(text), "E601")
    assert (d.message, d.span.column) == ("the rs1 has joints 1 to 6, not 9", col(text, "9"))
    assert only(diagnostics_of("q = QPOSITION(JX);", "puma560"), "E602").span.column == 15


def test_speed_and_guide_are_effects() -> None:
    program = check_ok("SPEED(0.5);\nGUIDE(<1, 2>);\nGUIDE(GRIPPER);\nGUIDE(JR);")
    assert program.body == (
        ir.Effect("speed", (const(0.5, "0.5"),)),
        ir.Effect("guide", (const(1.0, "1"), const(2.0, "2"))),
        ir.Effect("guide", (const("GRIPPER"),)),
        ir.Effect("guide", (const(6.0, "6"),)),
    )
    assert [s.span.line for s in program.body] == [1, 2, 3, 4]


def test_guide_checks_its_joints() -> None:
    d = only(diagnostics_of("GUIDE(7);"), "E601")
    assert d.span.column == 7


def test_print_and_display() -> None:
    program = check_ok("PRINT('it''s', 1, <1, 2>);\nDISPLAY();")
    assert program.body == (
        ir.Print(
            (
                const("it's"),
                const(1.0, "1"),
                ir.Aggregate((const(1.0, "1"), const(2.0, "2")), t.AggregateType(2)),
            )
        ),
        ir.Print(()),
    )


def test_apply() -> None:
    value = value_of("APPLY($ MONITOR, <<SLP>, 1, 0, 1>)")
    assert isinstance(value, ir.Apply) and (value.fn, value.type) == ("aml.apply", t.MONITOR)
    assert value.args[0] == const("MONITOR")
    inner = value.args[1]
    assert isinstance(inner, ir.Aggregate) and inner.type == t.AggregateType(4)
    assert inner.items[0] == ir.Aggregate((ir.Const("SLP", t.STRING, "sensor"),), t.AggregateType(1))
    assert value_of("APPLY($ monitor, <<SLP>, 1, 0, 1>)").args[0] == const("MONITOR")  # type: ignore[union-attr]
    sub = value_of("APPLY($ f, <1>)", "F: SUBR(A); RETURN(A); END;")
    assert isinstance(sub, ir.Apply) and sub.args[0] == const("F") and sub.type == t.DYNAMIC


def test_the_peg_in_hole_monitor_is_built_with_apply() -> None:
    program = check_ok(
        "PINCH_FORCE: SUBR(P); RETURN(<<SLP, SLR>, 1, 0, P(4)>); END;\n"
        "G: SUBR(P);\n  FMONS: NEW APPLY($ MONITOR, PINCH_FORCE(P));\n  MOVE(GRIPPER, 0, FMONS);\nEND;"
    )
    grasp = program.procedures[1]
    declare, assign, hand = grasp.body
    assert isinstance(declare, ir.Declare) and declare.var.owner == grasp.uid
    assert isinstance(assign, ir.Assign) and assign.value.type == t.MONITOR
    assert isinstance(hand, ir.Hand) and hand.guards == (declare.var,)


@pytest.mark.parametrize(
    ("text", "fragment", "message"),
    [
        (
            "m = APPLY(MONITOR, <<SLP>, 1, 0, 1>);",
            "MONITOR",
            "APPLY's first argument is a quoted routine name: $NAME",
        ),
        ("x = $ F;", "$ F", "$NAME only names a routine for APPLY"),
        ("x = <1, $ F>;", "$ F", "$NAME only names a routine for APPLY"),
    ],
)
def test_e607_quoting(text: str, fragment: str, message: str) -> None:
    d = only(diagnostics_of(text), "E607")
    assert d.message == message
    assert where(d.span) == (1, col(text, fragment), 1, col(text, fragment) + len(fragment))


def test_apply_of_an_unknown_routine() -> None:
    text = "m = APPLY($ MONITR, <1>);"
    d = only(diagnostics_of(text), "E202")
    assert (d.message, d.span.column, d.hint) == (
        "unknown routine 'MONITR'",
        col(text, "$"),
        "did you mean 'MONITOR' or 'QMONITOR'?",
    )


@pytest.mark.parametrize(
    ("expr", "fn"),
    [
        ("SQRT(4)", "aml.sqrt"),
        ("ABS(-3)", "aml.abs"),
        ("SIN(30)", "aml.sin"),
        ("COS(60)", "aml.cos"),
        ("TAN(45)", "aml.tan"),
        ("ATAN2(1, 1)", "aml.atan2"),
        ("SIZE(<1, 2, 3>)", "aml.size"),
    ],
)
def test_numeric_routines(expr: str, fn: str) -> None:
    value = value_of(expr)
    assert isinstance(value, ir.Apply) and (value.fn, value.type) == (fn, t.DYNAMIC)


def test_eulerrot_and_dot() -> None:
    rot = value_of("EULERROT(<1, 2, 3>)")
    assert rot == ir.Apply(
        "aml.eulerrot",
        (ir.Aggregate(tuple(const(float(v), str(v)) for v in (1, 2, 3)), t.AggregateType(3)),),
        t.ROT,
    )
    frame = "<<1, 2, 3>, EULERROT(<0, 0, 0>)>"
    dot = value_of(f"DOT({frame}, {frame})")
    assert isinstance(dot, ir.Apply) and (dot.fn, dot.type) == ("aml.dot", t.FRAME)
    assert value_of("DOT(a, a)", "a = <1, 2>;").type == t.DYNAMIC


@pytest.mark.parametrize(
    ("text", "fragment", "message"),
    [
        (
            "r = EULERROT(<1, 2>);",
            "<1, 2>",
            "EULERROT takes three angles <about x, about y, about z> in degrees",
        ),
        (
            "f = <<1, 2>, EULERROT(<0, 0, 0>)>;",
            "<1, 2>",
            "a frame's position has three coordinates <x, y, z>",
        ),
        (
            "MOVE(ARM, <<1, 2, 3, 4>, EULERROT(<0, 0, 0>)>);",
            "<1, 2, 3, 4>",
            "a frame's position has three coordinates <x, y, z>",
        ),
        (
            "MOVE(ARM, <<1, 2, 3>, EULERROT(<0, 0>)>);",
            "<0, 0>",
            "EULERROT takes three angles <about x, about y, about z> in degrees",
        ),
        ("MOVE(<1, 2>, <1, 2, 3>);", "<1, 2, 3>", "MOVE selects 2 joint(s) but gives 3 goal(s)"),
        ("DMOVE(<1, 2, 3>, <1>);", "<1>", "DMOVE selects 3 joint(s) but gives 1 goal(s)"),
    ],
)
def test_e605_shapes(text: str, fragment: str, message: str) -> None:
    d = only(diagnostics_of(text), "E605")
    assert d.message == message
    assert where(d.span) == (1, col(text, fragment), 1, col(text, fragment) + len(fragment))


# ---- joint selector errors ------------------------------------------------------------------


@pytest.mark.parametrize(
    ("robot", "text", "fragment", "message"),
    [
        ("rs1", "MOVE(7, 1);", "7", "the rs1 has joints 1 to 6, not 7"),
        ("rs1", "MOVE(0, 1);", "0", "the rs1 has joints 1 to 6, not 0"),
        ("rs1", "MOVE(1.5, 1);", "1.5", "the rs1 has joints 1 to 6, not 1.5"),
        ("rs1", "MOVE(<1, 9>, <1, 2>);", "9", "the rs1 has joints 1 to 6, not 9"),
        ("rs1", "MOVE(J7, 1);", "J7", "the rs1 has joints J1 to J6"),
        ("puma560", "DMOVE(7, 1);", "7", "the puma560 has joints 1 to 6, not 7"),
        ("planar2", "MOVE(3, 1);", "3", "the planar2 has joints 1 to 2, not 3"),
        ("planar2", "MOVE(J3, 1);", "J3", "the planar2 has joints J1 to J2"),
    ],
)
def test_e601_joint_outside_the_robot(robot: str, text: str, fragment: str, message: str) -> None:
    ds = diagnostics_of(text, robot)
    assert ds[0].code == "E601"
    assert ds[0].message == message
    assert where(ds[0].span) == (1, col(text, fragment), 1, col(text, fragment) + len(fragment))


def test_e601_on_a_literal_joint_number_says_where_the_gripper_is() -> None:
    d = diagnostics_of("MOVE(7, 1);")[0]
    assert d.hint == "the gripper is GRIPPER (or PINZA)"


@pytest.mark.parametrize(
    ("robot", "text", "fragment", "message"),
    [
        (
            "rs1",
            "MOVE(FOO, 1);",
            "FOO",
            SELECTOR,
        ),
        (
            "puma560",
            "MOVE(JX, 1);",
            "JX",
            SELECTOR,
        ),
        (
            "rs1",
            "MOVE(<ARM>, 1);",
            "ARM",
            SELECTOR,
        ),
        (
            "rs1",
            "MOVE('x', 1);",
            "'x'",
            SELECTOR,
        ),
        ("rs1", "MOVE(<1, 1>, <1, 2>);", "<1, 1>", "a joint appears twice in the selector"),
        ("rs1", "MOVE(<JX, 1>, <1, 2>);", "<JX, 1>", "a joint appears twice in the selector"),
        ("rs1", "MOVE(<GRIPPER, 2>, 1);", "<GRIPPER, 2>", "move the gripper in its own MOVE"),
    ],
)
def test_e602_bad_selector(robot: str, text: str, fragment: str, message: str) -> None:
    d = only(diagnostics_of(text, robot), "E602")
    assert d.message == message
    assert where(d.span) == (1, col(text, fragment), 1, col(text, fragment) + len(fragment))


def test_e602_hints() -> None:
    assert (
        diagnostics_of("MOVE(FOO, 1);")[0].hint == "for example MOVE(<1, 4>, <10, 20>) or MOVE(GRIPPER, 2.5)"
    )
    assert (
        diagnostics_of("MOVE(<GRIPPER, 2>, 1);")[0].hint == "MOVE(GRIPPER, opening); then MOVE(joints, goals)"
    )


@pytest.mark.parametrize(
    ("text", "code"),
    [
        ("MOVE(<1, GRIPPER>, <1, 2>);", "E602"),  # not also E605 "selects 1 joint(s) but gives 2 goal(s)"
        ("MOVE(<1, 7>, <10, 20>);", "E601"),
        ("MOVE(<1, FOO>, <10, 20>);", "E602"),
        ("MOVE(<1, J8>, <10, 20>);", "E601"),
    ],
)
def test_a_bad_selector_item_is_one_error_not_a_cascade(text: str, code: str) -> None:
    only(diagnostics_of(text), code)


def test_an_empty_selector_is_e602() -> None:
    # MOVE(<>, <>) moves nothing: it must not check clean and vanish from the IR.
    d = only(diagnostics_of("MOVE(<>, <>);"), "E602")
    assert d.span.column == 6


def test_e608_gripper_or_arm_as_a_value() -> None:
    for text, word in (("x = GRIPPER;", "GRIPPER"), ("x = ARM + 1;", "ARM"), ("PRINT(pinza);", "pinza")):
        d = only(diagnostics_of(text), "E608")
        assert d.message == f"'{word}' names the gripper or the arm; it is not a value here"
        assert where(d.span) == (1, col(text, word), 1, col(text, word) + len(word))
        assert d.hint == "use it as a MOVE or QPOSITION argument"


# ---- arity and the decimal comma -------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("MOVE(1);", "MOVE takes 2 to 3 argument(s), got 1"),
        ("DMOVE(1, 2, 3, 4);", "DMOVE takes 2 to 3 argument(s), got 4"),
        ("x = MONITOR(<SLP>, 1, 0);", "MONITOR takes 4 argument(s), got 3"),
        ("SPEED();", "SPEED takes 1 argument(s), got 0"),
        ("x = ATAN2(1);", "ATAN2 takes 2 argument(s), got 1"),
        ("x = SIZE(<1, 2>, 1);", "SIZE takes 1 argument(s), got 2"),
        ("x = QPOSITION();", "QPOSITION takes 1 argument(s), got 0"),
        ("x = DOT(1);", "DOT takes 2 argument(s), got 1"),
    ],
)
def test_e313_builtin_arity(text: str, message: str) -> None:
    d = only(diagnostics_of(text), "E313")
    assert d.message == message
    start = text.index("= ") + 3 if "= " in text else 1
    assert where(d.span) == (1, start, 1, len(text))


@pytest.mark.parametrize(
    ("text", "number"),
    [
        ("MOVE(PINZA, 2,5);", "2,5"),
        ("MOVE(<1, 4>, 1, 2,5, m);", "2,5"),
        ("SPEED(0,5);", "0,5"),
        ("x = SQRT(2,25);", "2,25"),
    ],
)
def test_e102_decimal_comma(text: str, number: str) -> None:
    d = only(diagnostics_of(text), "E102")
    assert d.message == f"'{number}' is not a number: decimals are written with a point"
    assert d.hint == f"write {number.replace(',', '.')}"
    assert where(d.span) == (1, col(text, number), 1, col(text, number) + len(number))


def test_a_comma_with_a_space_is_an_argument_separator() -> None:
    d = only(diagnostics_of("MOVE(PINZA, 2, 5);"), "E604")
    assert d.span.column == 16


# ---- SUBRs -------------------------------------------------------------------------------


def test_subrs_are_hoisted_and_may_recurse() -> None:
    program = check_ok("x = F(2);\nF: SUBR(N);\n  IF N LE 1 THEN RETURN(1);\n  RETURN(N * F(N - 1));\nEND;")
    [proc] = program.procedures
    n = var_named(program, "N")
    assert (proc.name, proc.params, proc.result) == ("F", (ir.Param(n, False),), t.DYNAMIC)
    assert n.owner == proc.uid
    assert proc.span.line == 2
    first, second = proc.body
    assert isinstance(first, ir.If) and first.then == (ir.Return(const(1.0, "1")),)
    assert isinstance(second, ir.Return) and isinstance(second.value, ir.Apply)
    recursive = second.value.args[1]
    assert isinstance(recursive, ir.CallValue) and recursive.proc == proc.uid
    call = program.body[-1]
    assert isinstance(call, ir.Assign) and call.value == ir.CallValue(
        proc.uid, "F", (const(2.0, "2"),), t.DYNAMIC
    )


def test_procedures_are_listed_by_uid_in_definition_order() -> None:
    program = check_ok("B: SUBR; END;\nA: SUBR(X, Y); END;\nC: SUBR; END;")
    assert [p.name for p in program.procedures] == ["B", "A", "C"]
    assert [p.uid for p in program.procedures] == sorted(p.uid for p in program.procedures)
    assert [len(p.params) for p in program.procedures] == [0, 2, 0]


def test_subr_calls_as_statements_and_values() -> None:
    program = check_ok(
        "G: SUBR(A, B); END;\nH: SUBR; RETURN(1); END;\nG(1, <2, 3>);\n(G 1 2);\nx = H;\ny = H();"
    )
    g, h = program.procedures
    stmts = [s for s in program.body if not isinstance(s, ir.Declare)]
    assert stmts[0] == ir.CallProc(
        g.uid, "G", (const(1.0, "1"), ir.Aggregate((const(2.0, "2"), const(3.0, "3")), t.AggregateType(2)))
    )
    assert stmts[1] == ir.CallProc(g.uid, "G", (const(1.0, "1"), const(2.0, "2")))
    assert isinstance(stmts[2], ir.Assign) and stmts[2].value == ir.CallValue(h.uid, "H", (), t.DYNAMIC)
    assert isinstance(stmts[3], ir.Assign) and stmts[3].value == ir.CallValue(h.uid, "H", (), t.DYNAMIC)


def test_subr_names_are_case_insensitive() -> None:
    program = check_ok("Pickup: SUBR(A); END;\nPICKUP(1);\n(pickup 2);")
    [proc] = program.procedures
    assert [s.proc for s in program.body if isinstance(s, ir.CallProc)] == [proc.uid, proc.uid]


@pytest.mark.parametrize(
    ("text", "fragment", "message"),
    [
        ("F: SUBR(A, B); RETURN(A); END; x = F(1);", "F(1)", "'F' takes 2 argument(s), got 1"),
        ("F: SUBR; END; F(1);", "F(1)", "'F' takes 0 argument(s), got 1"),
        ("F: SUBR(A); END; (F 1 2);", "(F 1 2)", "'F' takes 1 argument(s), got 2"),
    ],
)
def test_e313_subr_arity_with_a_note(text: str, fragment: str, message: str) -> None:
    d = only(diagnostics_of(text), "E313")
    assert d.message == message
    assert where(d.span) == (1, col(text, fragment), 1, col(text, fragment) + len(fragment))
    assert [(where(s), m) for s, m in d.notes] == [((1, 1, 1, 2), "defined here")]


def test_e313_a_subr_with_parameters_named_without_arguments() -> None:
    text = "F: SUBR(A); END; x = F;"
    d = only(diagnostics_of(text), "E313")
    assert (d.message, d.span.column) == ("'F' needs arguments: F(…)", col(text, "F;"))


def test_e209_duplicates() -> None:
    d = only(diagnostics_of("F: SUBR; END;\nF: SUBR(); END;"), "E209")
    assert (d.message, where(d.span)) == ("the SUBR 'F' is defined twice", (2, 1, 2, 2))
    assert [(where(s), m) for s, m in d.notes] == [((1, 1, 1, 2), "first here")]
    d = only(diagnostics_of("a: NEW 1; a: NEW 2;"), "E209")
    assert (d.message, d.span.column, d.notes[0][0].column) == ("'a' is declared twice", 11, 1)
    d = only(diagnostics_of("F: SUBR(A, a); END;"), "E209")
    assert (d.message, d.span.column, d.notes[0][0].column) == ("'a' is declared twice", 12, 9)
    d = only(diagnostics_of("F: SUBR(A); A: NEW 1; END;"), "E209")
    assert (d.span.column, d.notes[0][0].column) == (13, 9)


def test_w601_a_subr_that_hides_a_builtin_is_called_instead() -> None:
    checked = check("MOVE: SUBR(A); END;\nMOVE(1);")
    assert codes(checked) == ["W601"]
    d = checked.diagnostics[0]
    assert (d.message, where(d.span)) == ("the SUBR 'MOVE' hides AML's built-in MOVE", (1, 1, 1, 5))
    assert checked.program is not None
    [proc] = checked.program.procedures
    assert checked.program.body == (ir.CallProc(proc.uid, "MOVE", (const(1.0, "1"),)),)


def test_e606_nested_subr() -> None:
    text = "F: SUBR; G: SUBR; END; END;"
    d = only(diagnostics_of(text), "E606")
    assert d.message == "a SUBR must be defined at the top level of the file"
    assert where(d.span) == (1, 10, 1, 11)
    assert d.hint == "move it out of the SUBR, block or loop it is in"


@pytest.mark.parametrize(
    "text", ["BEGIN F: SUBR; END; END;", "IF 1 THEN F: SUBR; END;", "WHILE 0 DO F: SUBR; END;"]
)
def test_a_subr_inside_a_top_level_block_is_not_dropped_silently(text: str) -> None:
    d = only(diagnostics_of(text), "E606")
    assert d.span.column == col(text, "F:")


@pytest.mark.parametrize(
    "text",
    [
        "RETURN(1);",
        "RETURN;",
        "IF 1 THEN RETURN;",
        "WHILE 1 DO BEGIN RETURN; END;",
        "REPEAT RETURN; UNTIL 1;",
    ],
)
def test_e413_return_outside_a_subr(text: str) -> None:
    d = only(diagnostics_of(text), "E413")
    assert (d.message, d.span.column) == ("RETURN outside a SUBR", col(text, "RETURN"))
    assert d.span.end_column == text.index(";", text.index("RETURN")) + 2


def test_w401_unreachable_after_return() -> None:
    text = "F: SUBR; RETURN(1); x = 2; y = 3; END;"
    checked = check(text)
    assert codes(checked) == ["W401"]
    d = checked.diagnostics[0]
    assert d.message == "unreachable: the RETURN before this leaves the SUBR"
    assert where(d.span) == (1, col(text, "x ="), 1, col(text, "x = 2;") + len("x = 2;"))
    assert checked.ok
    text = "F: SUBR; BEGIN RETURN; x = 1; END; END;"
    assert [(d.code, d.span.column) for d in check(text).diagnostics] == [("W401", col(text, "x ="))]


def test_a_subr_can_read_a_global_that_the_program_sets_before_calling_it() -> None:
    # SUBRs come first in a classic AML file and the program's data (PEG: NEW …) last.
    program = check_ok("F: SUBR; RETURN(G + 1); END;\nG: NEW 1;\nx = F;")
    [proc] = program.procedures
    [ret] = proc.body
    assert isinstance(ret, ir.Return) and isinstance(ret.value, ir.Apply)
    assert ret.value.args[0] == var_named(program, "G")


# ---- variables: NEW, STATIC, implicit, strict ------------------------------------------------


def test_new_and_static() -> None:
    program = check_ok("g: NEW 5;\nF: SUBR(A);\n  c: NEW 1;\n  s: STATIC 2;\n  RETURN(c + s);\nEND;")
    [proc] = program.procedures
    g, c, s = (var_named(program, v) for v in "gcs")
    assert (g.owner, c.owner, s.owner) == (0, proc.uid, 0)
    # STATIC is initialised once, before the program runs; NEW at every call
    assert program.body == (ir.Declare(s), ir.Assign(s, const(2.0, "2")),
                            ir.Declare(g), ir.Assign(g, const(5.0, "5")))
    assert proc.body[:2] == (ir.Declare(c), ir.Assign(c, const(1.0, "1")))
    assert not [st for st in proc.body if isinstance(st, ir.Declare) and st.var == s]
    assert len({g.uid, c.uid, s.uid, proc.uid}) == 4


def test_implicit_variables_are_declared_at_the_start_of_the_program() -> None:
    program = check_ok("x: NEW 1;\ny = x;\ny = 2;\nz = y;")
    x, y, z = (var_named(program, v) for v in "xyz")
    assert program.body == (
        ir.Declare(y),
        ir.Declare(z),
        ir.Declare(x),
        ir.Assign(x, const(1.0, "1")),
        ir.Assign(y, x),
        ir.Assign(y, const(2.0, "2")),
        ir.Assign(z, y),
    )
    assert (y.owner, y.type) == (0, t.DYNAMIC)


def test_implicit_variables_in_a_subr_are_its_locals() -> None:
    program = check_ok("F: SUBR; d = 3; d = 4; END;")
    [proc] = program.procedures
    d = var_named(program, "d")
    assert d.owner == proc.uid
    assert proc.body == (ir.Declare(d), ir.Assign(d, const(3.0, "3")), ir.Assign(d, const(4.0, "4")))
    assert program.body == ()


def test_a_subr_assigns_a_global_it_can_see() -> None:
    program = check_ok("x = 1;\nF: SUBR; x = 2; END;")
    [proc] = program.procedures
    x = var_named(program, "x")
    assert x.owner == 0 and proc.body == (ir.Assign(x, const(2.0, "2")),)


def test_variable_names_are_case_insensitive() -> None:
    program = check_ok("Width = 1; y = WIDTH + width;")
    [w] = {v.uid: v for v in walk(program) if isinstance(v, ir.Var) and v.name.lower() == "width"}.values()
    assert w.name == "Width"


@pytest.mark.parametrize(
    ("text", "name"),
    [("x = 1;", "x"), ("F: SUBR; y = 1; END;", "y"), ("F: SUBR(A); A = 1; b = A; END;", "b")],
)
def test_e201_strict_mode_forbids_implicit_variables(text: str, name: str) -> None:
    assert check(text).ok
    d = only(diagnostics_of(text, strict=True), "E201")
    assert d.message == f"'{name}' is not declared (--strict)"
    assert d.hint == f"declare it: {name}: NEW value;"
    assert where(d.span) == (1, col(text, f"{name} ="), 1, col(text, f"{name} =") + len(name))


def test_strict_mode_accepts_declared_variables() -> None:
    program = check_ok("x: NEW 1;\nx = 2;\nF: SUBR(A); A = 3; c: STATIC 0; c = c + 1; END;", strict=True)
    assert len(program.procedures) == 1


@pytest.mark.parametrize(
    ("text", "name"), [("F: SUBR; END; F = 2;", "F"), ("SIN = 1;", "SIN"), ("move = 1;", "move")]
)
def test_e203_assign_to_a_routine(text: str, name: str) -> None:
    d = only(diagnostics_of(text), "E203")
    assert d.message == f"cannot assign to '{name}': it is a routine"
    assert where(d.span) == (1, col(text, f"{name} ="), 1, col(text, f"{name} =") + len(name))


def test_assign_to_an_element() -> None:
    program = check_ok("a = <1, 2>;\na(1) = 5;")
    a = var_named(program, "a")
    assert program.body[-1] == ir.Assign(ir.Element(a, (const(1.0, "1"),), t.DYNAMIC), const(5.0, "5"))
    d = only(diagnostics_of("b(1) = 5;"), "E202")
    assert (d.message, d.span.column) == ("unknown name 'b'", 1)


# ---- names and values -------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "fragment", "message", "hint"),
    [
        ("width = 1; y = widht;", "widht", "unknown name 'widht'", "did you mean 'width'?"),
        (
            "y = nothing;",
            "nothing",
            "unknown name 'nothing'",
            "give it a value first: nothing = …; (or nothing: NEW …;)",
        ),
        ("MOEV(1, 1);", "MOEV", "unknown routine 'MOEV'", "did you mean 'MOVE'?"),
        ("x = SQTR(4);", "SQTR", "unknown routine 'SQTR'", "did you mean 'SQRT'?"),
        ("PICKUP: SUBR; END; PICKPU();", "PICKPU", "unknown routine 'PICKPU'", "did you mean 'pickup'?"),
        ("(F 1);", "F", "unknown routine 'F'", "define it: F: SUBR(…); … END;"),
        ("MOVE(<1, 2>, g);", "g", "unknown name 'g'", "give it a value first: g = …; (or g: NEW …;)"),
    ],
)
def test_e202_unknown_names_and_routines(text: str, fragment: str, message: str, hint: str) -> None:
    d = only(diagnostics_of(text), "E202")
    assert (d.message, d.hint) == (message, hint)
    start = col(text, fragment, text.count(fragment) - 1) if fragment in ("g", "F") else col(text, fragment)
    assert where(d.span) == (1, start, 1, start + len(fragment))


@pytest.mark.parametrize(
    ("text", "fragment", "message"),
    [
        ("SQRT(4);", "SQRT(4)", "SQRT(…) computes a value; a statement cannot throw it away"),
        ("QMONITOR(1);", "QMONITOR(1)", "QMONITOR(…) computes a value; a statement cannot throw it away"),
        ("x = MOVE(1, 1);", "MOVE(1, 1)", "MOVE(…) is a statement; it has no value"),
        ("x = PRINT(1);", "PRINT(1)", "PRINT(…) is a statement; it has no value"),
        ("x = SPEED(1);", "SPEED(1)", "SPEED(…) is a statement; it has no value"),
        ("x = 1; x(1);", "x", "'x' is a variable, not a routine"),
    ],
)
def test_e414_values_and_statements(text: str, fragment: str, message: str) -> None:
    d = only(diagnostics_of(text), "E414")
    assert d.message == message
    start = col(text, fragment, 1) if fragment == "x" else col(text, fragment)
    assert where(d.span) == (1, start, 1, start + len(fragment))


def test_a_sensor_name_is_a_string_value() -> None:
    assert value_of("SLP") == ir.Const("SLP", t.STRING, "sensor")
    assert value_of("fz") == ir.Const("FZ", t.STRING, "sensor")


def test_an_element_is_read_with_parentheses() -> None:
    setup = "a = <<1, 2>, 3>;"
    program = check_ok(setup)
    a = var_named(program, "a")
    assert value_of("a(2)", setup) == ir.Apply("aml.item", (a, const(2.0, "2")), t.DYNAMIC)
    assert value_of("a(1, 2)", setup) == ir.Apply(
        "aml.item", (a, const(1.0, "1"), const(2.0, "2")), t.DYNAMIC
    )
    d = only(diagnostics_of("a = 1; b = a();"), "E308")
    assert d.span.column == 12


# ---- expressions ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("expr", "fn", "ty"),
    [
        ("1 + 2", "aml.add", t.TRUTH),
        ("1 - 2", "aml.sub", t.TRUTH),
        ("2 * 3", "aml.mul", t.TRUTH),
        ("2 / 3", "aml.div", t.TRUTH),
        ("<1, 2> + 1", "aml.add", t.DYNAMIC),
        ("2 * <1, 2>", "aml.mul", t.DYNAMIC),
        ("1 < 2", "aml.lt", t.TRUTH),
        ("1 LE 2", "aml.le", t.TRUTH),
        ("1 > 2", "aml.gt", t.TRUTH),
        ("1 GE 2", "aml.ge", t.TRUTH),
        ("1 = 2", "aml.eq", t.TRUTH),
        ("1 EQ 2", "aml.eq", t.TRUTH),
        ("1 <> 2", "aml.ne", t.TRUTH),
        ("1 # 2", "aml.ne", t.TRUTH),
        ("<1, 2> = <1, 2>", "aml.eq", t.TRUTH),
        ("1 AND 0", "and", t.TRUTH),
        ("1 OR 0", "or", t.TRUTH),
        ("NOT 1", "not", t.TRUTH),
    ],
)
def test_operators_become_aml_operations(expr: str, fn: str, ty: t.Type) -> None:
    value = value_of(expr)
    assert isinstance(value, ir.Apply) and (value.fn, value.type) == (fn, ty)


def test_literals() -> None:
    assert value_of("-2") == ir.Const(-2.0, t.TRUTH, "-2")
    assert value_of("+2") == const(2.0, "2")
    assert value_of("'abc'") == const("abc")
    assert value_of("<>") == ir.Aggregate((), t.AggregateType(0))
    assert value_of("<1, <2>>") == ir.Aggregate(
        (const(1.0, "1"), ir.Aggregate((const(2.0, "2"),), t.AggregateType(1))), t.AggregateType(2)
    )
    neg = value_of("-a", "a = 1;")
    assert isinstance(neg, ir.Apply) and neg.fn == "aml.neg"


def test_if_expression_becomes_a_conditional() -> None:
    value = value_of("IF a THEN 1 ELSE 2", "a = 1;")
    assert isinstance(value, ir.Conditional) and value.type == t.TRUTH
    assert (value.then, value.else_) == (const(1.0, "1"), const(2.0, "2"))
    mixed = value_of("IF a THEN 1 ELSE 'x'", "a = 1;")
    assert isinstance(mixed, ir.Conditional) and mixed.type == t.DYNAMIC


def test_statements_become_ir_control_flow() -> None:
    program = check_ok(
        "i: NEW 0;\nWHILE i < 3 DO i = i + 1;\nREPEAT i = i - 1; UNTIL i = 0;\n"
        "IF i THEN PRINT(1); ELSE PRINT(2);\nBEGIN i = 5; END;"
    )
    kinds = [type(s).__name__ for s in program.body]
    assert kinds == ["Declare", "Assign", "While", "DoUntil", "If", "Block"]
    loop = program.body[3]
    assert isinstance(loop, ir.DoUntil) and len(loop.body) == 1
    branch = program.body[4]
    assert isinstance(branch, ir.If) and branch.then == (ir.Print((const(1.0, "1"),)),)
    assert branch.else_ == (ir.Print((const(2.0, "2"),)),)


def test_the_program_records_its_dialect_and_file() -> None:
    checked = check("x = 1;")
    assert checked.program is not None
    assert (checked.program.dialect, checked.program.files) == ("aml", ("<input>",))
    assert isinstance(checked.program.span, Span)


def test_every_error_reports_each_mistake_once() -> None:
    text = "MOVE(7, 1);\nx = yy;\nMOVE(ARM, 3);\nm = MONITOR(<Q>, 2, 0, 1);\nRETURN;"
    assert codes(check(text)) == ["E601", "E202", "E603", "E610", "E609", "E413"], report(check(text))
