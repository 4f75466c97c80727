"""The REPL's engine: inputs run against a live cell, errors keep the session, teach and save round-trip."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from robolang.app import run_file
from robolang.runtime.executor import RunOptions
from robolang.session.session import Session, SessionError
from tests.helpers import assert_pose_close


@pytest.fixture
def session() -> Session:
    s = Session("al", "default", "kinematic")
    yield s
    s.close()


def _tool(s: Session) -> np.ndarray:
    return s.where()[0].frame


def test_statements_run_at_once_and_barm_is_live(session: Session) -> None:
    start = _tool(session)
    assert session.submit("FRAME a; a ← barm;").exit_code == 0
    out = session.submit("MOVE barm TO a*TRANS(nilrot, VECTOR(0, 0, 30)*mm);")
    assert out.status == "ok", out.diagnostics
    moved = _tool(session)
    expected = start @ np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.03], [0, 0, 0, 1.0]])
    assert_pose_close(moved, expected, 1e-9)
    printed = session.submit("PRINT(POS(barm) - POS(a));")
    assert [e.text for e in printed.events if e.kind == "print"] == ["(0, 0, -30) mm"]


def test_a_check_error_keeps_the_session_and_its_variables(session: Session) -> None:
    session.submit("DISTANCE SCALAR d; d ← 5*mm;")
    bad = session.submit("d ← 3*seconds;")
    assert bad.status == "error" and bad.exit_code == 1
    assert [d.code[:2] for d in bad.diagnostics if d.is_error] == ["E3"]  # a dimension error
    good = session.submit("PRINT(d);")
    assert [e.text for e in good.events if e.kind == "print"] == ["5 mm"]


def test_a_runtime_error_leaves_a_consistent_simulation(session: Session) -> None:
    before = session.where()[0].joints.copy()
    far = session.submit("MOVE barm TO FRAME(nilrot, VECTOR(5000, 0, 0)*mm);")
    assert far.status == "failed" and far.exit_code == 3
    assert far.diagnostics[0].code.startswith("E7")
    np.testing.assert_allclose(session.where()[0].joints, before, atol=1e-12)
    assert session.executor.motions == []
    again = session.submit("MOVE barm TO barm*TRANS(nilrot, VECTOR(0, 0, 10)*mm);")
    assert again.status == "ok", again.diagnostics


def test_abort_is_reported_and_the_session_goes_on(session: Session) -> None:
    out = session.submit('ABORT("stop here");')
    assert out.status == "aborted" and out.exit_code == 3 and "stop here" in out.message
    assert session.submit("PRINT(1);").exit_code == 0


def test_monitors_armed_at_the_top_level_persist(session: Session) -> None:
    session.submit("EVENT e;")
    session.submit("ON DURATION > 0.1*seconds DO SIGNAL e;")
    out = session.submit("MOVE barm TO barm*TRANS(nilrot, VECTOR(0, 0, 20)*mm) WITH DURATION = 1*seconds;")
    assert out.status == "ok"
    assert [ev.kind for ev in out.events].count("monitor") == 1


def test_ctrl_c_decelerates_to_rest_part_way(tmp_path: Path) -> None:
    stop_at = [1.0]

    def progress(t: float, _span: object) -> None:
        if t >= stop_at[0]:
            stop_at[0] = math.inf
            raise KeyboardInterrupt

    s = Session("al", "default", "kinematic", options=RunOptions(progress=progress, pace=50.0))
    try:
        z0 = _tool(s)[2, 3]
        out = s.submit("MOVE barm TO barm*TRANS(nilrot, VECTOR(0, 0, 100)*mm) WITH DURATION = 10*seconds;")
        assert out.status == "interrupted" and out.exit_code == 130
        travelled = z0 - _tool(s)[2, 3]
        assert 0.0005 < travelled < 0.05  # stopped part-way, not at the start or the goal
        assert s.executor.motions == []
        q = s.where()[0].joints.copy()
        s.executor.step_idle(0.5)  # at rest: nothing moves on
        np.testing.assert_allclose(s.where()[0].joints, q, atol=1e-12)
        assert s.submit("PRINT(1);").exit_code == 0
    finally:
        s.close()


def test_here_and_input_teach_points(session: Session) -> None:
    assert session.submit("HERE p1").exit_code == 0
    session.submit("MOVE barm TO barm*TRANS(nilrot, VECTOR(0, 20, 0)*mm);")
    assert session.submit("p2 ← INPUT(barm);").exit_code == 0
    assert [p.name for p in session.taught] == ["p1", "p2"]
    assert_pose_close(session.taught[1].frame, _tool(session), 1e-12)
    values = dict((v.name, val) for v, val in session.variables())
    assert_pose_close(values["p1"], session.taught[0].frame, 1e-12)


def test_a_taught_program_replays_to_the_same_poses(session: Session, tmp_path: Path) -> None:
    session.submit("HERE p1")
    session.jog_by("1", 20.0)
    session.jog_by("z", -40.0, "station")
    session.submit("HERE p2")
    session.jog_by("rz", 15.0, "hand")
    session.submit("HERE p3")
    taught = [p.frame for p in session.taught]
    path = tmp_path / "taught.al"
    session.teach_save(path, speed=0.5)
    assert "SPEED_FACTOR ← 2;" in path.read_text(encoding="utf-8")
    result = run_file(path, "default")
    assert result.status == "ok", result.message
    assert_pose_close(result.arms["barm"]["tool_frame"], taught[-1], 1e-9)
    # and replayed inside the session, from elsewhere, it passes the same points
    session.jog_by("2", 10.0)
    out = session.replay()
    assert out.status == "ok"
    assert_pose_close(_tool(session), taught[-1], 1e-9)


def test_a_taught_aml_program_runs_unchanged(tmp_path: Path) -> None:
    s = Session("aml", "rs1", "kinematic")
    try:
        s.jog_by("1", 50.0)  # mm: the RS-1's first joint is a slide
        s.submit("HERE a")
        s.jog_by("4", 30.0)
        s.submit("HERE b")
        path = tmp_path / "taught.aml"
        s.teach_save(path)
        expected = s.taught[-1].joints
        result = run_file(path, "rs1")
        assert result.status == "ok", result.message
        np.testing.assert_allclose(result.arms["barm"]["joints"], expected, atol=1e-9)
    finally:
        s.close()


def test_saved_session_is_required_back_to_the_same_frames(session: Session, tmp_path: Path) -> None:
    session.submit("FRAME f, g; f ← FRAME(ROT(Z, 30*deg), VECTOR(400, 100, 50)*mm);")
    session.submit("g ← f*TRANS(ROT(X, 90*deg), VECTOR(0, 0, 20)*mm);")
    session.submit("AFFIX g TO f RIGIDLY;")
    session.submit("DISTANCE SCALAR gap; gap ← 2.5*inches; ANGLE SCALAR tilt; tilt ← 12*deg;")
    saved = tmp_path / "session.al"
    session.save(saved)
    text = saved.read_text(encoding="utf-8")
    assert "AFFIX g TO f AT TRANS(" in text and "RIGIDLY" in text
    program = tmp_path / "use.al"
    program.write_text('REQUIRE "session.al";\nf ← f*TRANS(nilrot, VECTOR(10, 0, 0)*mm);\n'
                       "PRINT(POS(g)); PRINT(gap); PRINT(tilt);\n", encoding="utf-8")
    result = run_file(program, "default")
    assert result.status == "ok", result.message
    g_expected = session.executor.read_global(
        next(v.uid for v, _ in session.variables() if v.name == "g"), "g")
    shifted = g_expected[:3, 3] + session.executor.read_global(
        next(v.uid for v, _ in session.variables() if v.name == "f"), "f")[:3, :3] @ np.array([0.01, 0, 0])
    printed = [e.text for e in result.events if e.kind == "print"]
    want = "(" + ", ".join(f"{x * 1000:.4f}".rstrip("0").rstrip(".") for x in shifted) + ") mm"
    assert printed == [want, "63.5 mm", "12°"]


def test_jog_limits_are_enforced_with_the_range(session: Session) -> None:
    q = session.where()[0].joints.copy()
    with pytest.raises(SessionError, match=r"joint 2 would reach .*°, its range is .*° to .*°"):
        session.jog_by("2", -400.0)
    np.testing.assert_allclose(session.where()[0].joints, q, atol=1e-12)
    moved = session.jog_by("3", -12.5)
    assert math.isclose(math.degrees(moved[2] - q[2]), -12.5, abs_tol=1e-9)
    with pytest.raises(SessionError, match="joints 1 to 6"):
        session.jog_by("7", 1.0)


def test_cartesian_jogs_move_the_tool_exactly(session: Session) -> None:
    before = _tool(session)
    session.jog_by("y", 25.0, "station")
    after = _tool(session)
    np.testing.assert_allclose(after[:3, 3] - before[:3, 3], [0, 0.025, 0], atol=1e-9)
    np.testing.assert_allclose(after[:3, :3], before[:3, :3], atol=1e-9)
    session.jog_by("x", 10.0, "hand")  # along the hand's own x axis
    hand = _tool(session)
    np.testing.assert_allclose(hand[:3, 3] - after[:3, 3], after[:3, 0] * 0.01, atol=1e-9)


def test_guide_restricts_the_jog_to_its_joints(session: Session) -> None:
    session.guide_joints((1, 2))
    with pytest.raises(SessionError, match="GUIDE lets joints 1, 2 move"):
        session.jog_by("4", 5.0)
    session.jog_by("2", 5.0)
    session.guide_joints(())
    session.jog_by("4", 5.0)


def test_guide_in_aml_calls_the_operator(tmp_path: Path) -> None:
    calls: list[tuple[str, tuple[int, ...]]] = []
    s = Session("aml", "rs1", "kinematic", options=RunOptions(guide=lambda arm, j: calls.append((arm, j))))
    try:
        out = s.submit("GUIDE(<1, 2>);")
        assert out.status == "ok" and calls == [("barm", (1, 2))]
    finally:
        s.close()
    headless = Session("aml", "rs1", "kinematic")
    try:
        assert headless.submit("GUIDE(<1, 2>);").diagnostics[0].code == "E712"
    finally:
        headless.close()


def test_record_writes_a_readable_recording(session: Session, tmp_path: Path) -> None:
    from robolang.recording.reader import read

    path = tmp_path / "s.rrd"
    session.record(path)
    session.submit("MOVE barm TO barm*TRANS(nilrot, VECTOR(0, 0, 30)*mm);")
    assert session.record_off() == path
    t, q = read(path).series("/series/barm/q_actual")
    assert len(t) >= 10 and t[0] == pytest.approx(0.0)
    np.testing.assert_allclose(q[-1], session.where()[0].joints, atol=1e-6)
    with pytest.raises(SessionError, match="does not exist"):
        session.record(tmp_path / "missing" / "x.rrd")


def test_reset_and_dialect_switch(session: Session) -> None:
    session.submit("FRAME a; a ← barm;")
    session.jog_by("1", 10.0)
    q = session.where()[0].joints.copy()
    session.switch_dialect("aml")
    np.testing.assert_allclose(session.where()[0].joints, q)  # the arm stays
    out = session.submit("p: NEW WHERE(); PRINT(p);")
    assert out.status == "ok"
    assert next(e.text for e in out.events if e.kind == "print").startswith("<10, -45")
    session.reset()
    assert session.variables() == [] or all(v.from_cell for v, _ in session.variables())
    assert not np.allclose(session.where()[0].joints, q)


def test_bad_teach_requests(session: Session, tmp_path: Path) -> None:
    with pytest.raises(SessionError, match="nothing taught"):
        session.teach_program()
    session.submit("HERE p")
    with pytest.raises(SessionError, match=r"\(0, 1\]"):
        session.teach_program(speed=2.0)
    with pytest.raises(SessionError, match="extension"):
        session.teach_save(tmp_path / "x.txt")
    with pytest.raises(SessionError, match="no taught point 'q'"):
        session.forget("q")


def test_save_writes_only_a_file_of_the_sessions_dialect(session: Session, tmp_path: Path) -> None:
    from robolang.session.session import SessionError

    session.submit("FRAME a; a ← barm;")
    with pytest.raises(SessionError, match=r"the session is AL: save it to a \.al file"):
        session.save(tmp_path / "notes.txt")
    with pytest.raises(SessionError, match=r"a recording is a \.rrd file"):
        session.record(tmp_path / "run.al")
    session.save(tmp_path / "s.al")
    session.save(tmp_path / "s.al")  # the REPL's own file may be written again
    assert (tmp_path / "s.al").read_text(encoding="utf-8").startswith("{ robolang REPL session")


def test_save_does_not_overwrite_a_file_the_repl_did_not_write(session: Session, tmp_path: Path) -> None:
    from robolang.session.session import SessionError

    mine = tmp_path / "program.al"
    mine.write_text("{ my program }\nMOVE barm TO bpark;\n", encoding="utf-8")
    with pytest.raises(SessionError, match="exists and was not written by the REPL"):
        session.save(mine)
    session.submit("HERE p1;")
    with pytest.raises(SessionError, match="exists and was not written by the REPL"):
        session.teach_save(mine)
    assert mine.read_text(encoding="utf-8") == "{ my program }\nMOVE barm TO bpark;\n"
