"""MOVE: the IR of every clause (via, deproaches, duration, forces, config, monitors) and its errors."""

from __future__ import annotations

import pytest

from robolang.al import check_text
from robolang.ir import nodes as ir, types as t
from robolang.units import DIMENSIONLESS, FORCE, LENGTH, TIME, TORQUE, VELOCITY
from tests.al.util import errors_of, the_move, walk

S, V = t.ScalarType, t.VectorType


def test_a_plain_move() -> None:
    move = the_move("MOVE barm TO bpark")
    assert move.subject == ir.Device("barm", "arm", t.FRAME)
    assert move.target == ir.FrameTarget(ir.Global("bpark", t.FRAME))
    assert (move.via, move.approach, move.departure, move.directly, move.duration) == (
        (),
        None,
        None,
        False,
        None,
    )
    assert (move.speed_factor, move.force_frame, move.force_frame_mode) == (None, None, None)
    assert (move.forces, move.stiffness, move.config, move.path, move.monitors) == ((), (), (), "joint", ())


def test_an_affixed_frame_can_be_moved() -> None:
    move = the_move("MOVE bolt TO bpark", setup="FRAME bolt; AFFIX bolt TO barm RIGIDLY;")
    assert isinstance(move.subject, ir.Var) and move.subject.name == "bolt" and move.subject.type == t.FRAME


def test_destination_relative_to_the_current_location() -> None:
    move = the_move("MOVE yarm TO ⊗ - 1*zhat*inches")
    assert move.subject.name == "yarm"  # type: ignore[union-attr]
    pose = move.target.pose  # type: ignore[union-attr]
    assert isinstance(pose, ir.Apply) and pose.fn == "pose_sub_v" and pose.type == t.FRAME
    assert pose.args[0] == ir.CurrentLocation(t.FRAME)


def test_current_location_is_allowed_in_every_part_of_a_move() -> None:
    move = the_move("MOVE barm TO ⊗ VIA ⊗ + 1*zhat*inches WITH APPROACH = ⊗ ON POS(⊗) = nilvect DO STOP")
    currents = [x for x in walk(move) if isinstance(x, ir.CurrentLocation)]
    assert len(currents) == 4


def test_via_points() -> None:
    move = the_move(
        "MOVE barm TO bpark VIA f WHERE DURATION = 1*seconds, g WHERE VELOCITY = 2*zhat*inches/seconds"
        " VIA station WHERE DURATION = 2*seconds AND VELOCITY = nilvect",
        setup="FRAME f, g;",
    )
    assert [(type(v.pose).__name__, getattr(v.pose, "name", None)) for v in move.via] == [
        ("Var", "f"),
        ("Var", "g"),
        ("Global", "station"),
    ]
    first, second, third = move.via
    assert first.duration is not None and first.duration.type == S(TIME) and first.velocity is None
    assert second.duration is None and second.velocity is not None and second.velocity.type == V(VELOCITY)
    assert third.duration is not None and third.velocity is not None


@pytest.mark.parametrize(
    ("value", "kind", "ty"),
    [
        ("3*zhat*inches", "offset", V(LENGTH)),
        ("VECTOR(0, 0, 2)*cm", "offset", V(LENGTH)),
        ("nilvect", "offset", V(None)),
        ("zhat", "direction", V(DIMENSIONLESS)),
        ("Z WRT bpark", "direction", V(DIMENSIONLESS)),
        ("-3*zhat*inches WRT bpark", "offset", V(LENGTH)),
        ("ypark", "frame", t.FRAME),
        ("bpark * niltrans", "frame", t.FRAME),
        ("niltrans", "frame", t.TRANS),
    ],
)
def test_approach_and_departure_kinds(value: str, kind: str, ty: t.Type) -> None:
    move = the_move(f"MOVE barm TO bpark WITH APPROACH = {value} WITH DEPARTURE = {value}")
    for dep in (move.approach, move.departure):
        assert dep is not None
        assert (dep.kind, dep.value.type) == (kind, ty)


@pytest.mark.parametrize(
    ("op", "relation"),
    [("=", "exactly"), (">=", "at_least"), ("≥", "at_least"), ("<=", "at_most"), ("≤", "at_most")],
)
def test_duration_relations(op: str, relation: str) -> None:
    move = the_move(f"MOVE barm TO bpark WITH DURATION {op} 3*seconds")
    assert move.duration is not None
    assert move.duration.relation == relation
    assert move.duration.value.type == S(TIME)


def test_forces_and_force_frame() -> None:
    move = the_move(
        "MOVE barm TO bpark WITH FORCE_FRAME = station IN HAND WITH FORCE(zhat) = -10*ounces"
        " WITH FORCE(xhat) = 0 WITH TORQUE(Z) = 2*in_oz"
    )
    assert move.force_frame == ir.Global("station", t.FRAME) and move.force_frame_mode == "hand"
    assert [(f.kind, f.axis, f.value.type) for f in move.forces] == [
        ("force", ir.Global("zhat", V(DIMENSIONLESS)), S(FORCE)),
        ("force", ir.Global("xhat", V(DIMENSIONLESS)), S(None)),
        ("torque", ir.Global("zhat", V(DIMENSIONLESS)), S(TORQUE)),
    ]


def test_force_frame_defaults_to_world() -> None:
    move = the_move("MOVE barm TO bpark WITH FORCE_FRAME = bpark")
    assert move.force_frame_mode == "world"
    assert the_move("MOVE barm TO bpark WITH FORCE_FRAME = bpark IN world").force_frame_mode == "world"


def test_speed_factor_stiffness_straight_directly() -> None:
    move = the_move(
        "MOVE barm TO bpark WITH SPEED_FACTOR = 0.5 WITH STIFFNESS = 10*ounces/inches, 10*ounces/inches,"
        " 20*ounces/inches, 1*in_oz/deg WITH STRAIGHT DIRECTLY"
    )
    assert move.speed_factor == ir.Const(0.5, S(DIMENSIONLESS), "0.5")
    assert len(move.stiffness) == 4
    assert move.path == "straight" and move.directly is True


@pytest.mark.parametrize(
    ("words", "config"),
    [
        ("LEFTY, ABOVE, NOFLIP", ("LEFTY", "ABOVE", "NOFLIP")),
        ("noflip, righty", ("RIGHTY", "NOFLIP")),
        ("below", ("BELOW",)),
        ("Flip, Below, Lefty", ("LEFTY", "BELOW", "FLIP")),
    ],
)
def test_config_words_are_normalised(words: str, config: tuple[str, ...]) -> None:
    assert the_move(f"MOVE barm TO bpark WITH CONFIG = {words}").config == config


def test_move_monitors() -> None:
    move = the_move(
        "MOVE barm TO bpark ON FORCE(zhat) > 10*ounces DO STOP"
        ' ON bhand < 1*inches DO BEGIN STOP barm; ABORT("x") END'
    )
    first, second = move.monitors
    assert first.uid != second.uid and first.label is None and not first.deferred
    assert isinstance(first.condition, ir.Apply) and first.condition.fn == "gt"
    assert [type(s) for s in first.action] == [ir.Stop]
    [block] = second.action
    assert isinstance(block, ir.Block) and [type(s) for s in block.body] == [ir.Stop, ir.Abort]


def test_move_monitor_with_the_seed_layout() -> None:
    checked = check_text("MOVE barm TO bpark ON FORCE(zhat) > 10*ounces;\nDO STOP")
    assert checked.ok and [d.code for d in checked.diagnostics] == ["W101"]
    assert checked.program is not None
    [stmt] = checked.program.body
    assert isinstance(stmt, ir.MoveStmt) and len(stmt.move.monitors) == 1


def test_continued_with_clauses_belong_to_the_move() -> None:
    checked = check_text("MOVE barm TO bpark;\nWITH DEPARTURE = Z WRT bpark;\nWITH DURATION = 5 * segundos;")
    assert [(d.code, d.span.line) for d in checked.diagnostics] == [("W101", 1), ("W101", 2)]
    assert checked.program is not None
    [stmt] = checked.program.body
    assert isinstance(stmt, ir.MoveStmt)
    assert stmt.move.departure is not None and stmt.move.departure.kind == "direction"
    assert stmt.move.duration is not None and stmt.move.duration.relation == "exactly"


@pytest.mark.parametrize(
    ("clauses", "code", "message"),
    [
        ("WITH SPEEED_FACTOR = 2", "E403", "'SPEEED_FACTOR' is not a MOVE clause"),
        ("WITH BOGUS", "E403", "not a MOVE clause; expected WITH name = value"),
        ("WITH 3", "E403", None),
        (
            "WITH DURATION = 3*seconds, 4*seconds",
            "E403",
            "DURATION takes one value; start another clause with WITH",
        ),
        ("WITH SPEED_FACTOR >= 2", "E403", "SPEED_FACTOR takes '=', not '>='"),
        (
            "WITH DURATION = 2*seconds WITH DURATION = 3*seconds",
            "E406",
            "DURATION is given twice in one MOVE",
        ),
        ("WITH APPROACH = Z WITH APPROACH = Z", "E406", None),
        ("DIRECTLY DIRECTLY", "E406", "DIRECTLY is given twice in one MOVE"),
        ("WITH STRAIGHT WITH STRAIGHT", "E406", None),
        ("DIRECTLY WITH APPROACH = Z", "E408", "DIRECTLY means no approach or departure, but one is given"),
        ("WITH DEPARTURE = Z DIRECTLY", "E408", None),
        (
            "WITH DURATION = 3*seconds IN HAND",
            "E407",
            "IN WORLD / IN HAND belongs to WITH FORCE_FRAME = frame",
        ),
        ("WITH FORCE_FRAME = station IN SPACE", "E407", "after IN comes WORLD or HAND, not 'SPACE'"),
        ("WITH CONFIG = LEFTY, RIGHTY", "E417", "CONFIG names the arm twice (LEFTY and RIGHTY)"),
        ("WITH CONFIG = FLOP", "E417", "CONFIG takes LEFTY/RIGHTY, ABOVE/BELOW, FLIP/NOFLIP"),
        ("WITH CONFIG = 3", "E417", None),
        ("VIA ypark WHERE SPEED = 3", "E403", "a WHERE item is DURATION = time or VELOCITY = vector"),
        ("VIA ypark WHERE DURATION = 3*inches", "E301", "WHERE DURATION needs a time, not a distance"),
        ("VIA ypark WHERE VELOCITY = Z", "E302", None),
        ("VIA 3", "E402", "a VIA point must be a FRAME or TRANS, not a dimensionless SCALAR"),
        ("WITH DURATION = 3", "E301", "DURATION needs a time, not a plain number"),
        ("WITH DURATION = bpark", "E302", None),
        ("WITH FORCE(Z) = 3*inches", "E301", "WITH FORCE(…) = needs a force, not a distance"),
        ("WITH TORQUE(X) = 3*ounces", "E301", "WITH TORQUE(…) = needs a torque, not a force"),
        ("WITH FORCE(3) = 3*ounces", "E302", None),
        ("WITH FORCE(X, Y) = 3*ounces", "E313", "FORCE(axis) takes one axis vector"),
        ("WITH FORCE_FRAME = 3", "E304", None),
        ("WITH SPEED_FACTOR = 2*inches", "E301", "SPEED_FACTOR needs a plain number, not a distance"),
        ("WITH STIFFNESS = 1*ounces/inches, 2", "E301", None),
        ("WITH APPROACH = 3*Z*deg", "E302", None),
        ("WITH APPROACH = 3*inches", "E302", None),
        ("ON 3*inches DO STOP", "E306", None),
        ("ON FORCE(Z) > 3 DO STOP", "E301", None),
    ],
)
def test_move_clause_errors(clauses: str, code: str, message: str | None) -> None:
    [d] = errors_of(f"MOVE barm TO bpark {clauses}")
    assert d.code == code, d
    if message is not None:
        assert d.message == message


def test_more_than_six_stiffness_values() -> None:
    errors = errors_of(
        "MOVE barm TO bpark WITH STIFFNESS = " + ", ".join(["1*ounces/inches"] * 3 + ["1*in_oz/deg"] * 4)
    )
    assert [d.code for d in errors] == ["E403"]
    assert errors[0].message == "STIFFNESS takes at most six values (three translational, three rotational)"


def test_duplicate_clause_note_points_at_the_first() -> None:
    [d] = errors_of("MOVE barm TO bpark\n  WITH DURATION = 2*seconds\n  WITH DURATION = 3*seconds")
    assert (d.span.line, d.span.column) == (3, 3)
    assert [(s.line, s.column, m) for s, m in d.notes] == [(2, 3, "first here")]


@pytest.mark.parametrize(
    ("text", "code"),
    [
        ("MOVE barm TO 3*inches", "E402"),
        ("MOVE barm TO Z", "E402"),
        ("MOVE bhand TO bpark", "E401"),
        ("MOVE bpark TO ypark", "E416"),
        ("MOVE nosuch TO ypark", "E202"),
        ("SCALAR s; MOVE s TO ypark", "E416"),
    ],
)
def test_bad_subject_or_destination(text: str, code: str) -> None:
    assert [d.code for d in errors_of(text)] == [code]


def test_move_of_a_hand_message() -> None:
    [d] = errors_of("MOVE bhand TO bpark")
    assert d.message == "a hand is not moved with MOVE: write OPEN bhand TO width or CLOSE bhand"
    assert (d.span.column, d.span.end_column) == (6, 11)


def test_errors_in_several_clauses_are_all_reported() -> None:
    errors = errors_of(
        "MOVE barm TO bpark WITH DURATION = 3 WITH APPROACH = 3*inches WITH DURATON = 1*seconds"
        " ON FORCE(Z) > 3 DO STOP"
    )
    assert [d.code for d in errors] == ["E301", "E302", "E403", "E301"]
