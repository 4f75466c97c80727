"""The executor on the kinematic backend: values, timing, monitors, affixment, tasks, errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from robolang.units import INCH, OUNCE_FORCE
from tests.helpers import run_program_text

DT = 1 / 240
OVER = "FRAME(ROT(xhat, 180*deg), VECTOR(25, 20, 3)*inches)"


def prints(result) -> list[str]:  # type: ignore[no-untyped-def]
    return [e.text for e in result.events if e.kind == "print"]


def tool(result, arm: str = "barm") -> np.ndarray:  # type: ignore[no-untyped-def]
    return np.asarray(result.arms[arm]["tool_frame"])


def run(body: str, **kw: object):  # type: ignore[no-untyped-def]
    return run_program_text(f"BEGIN\n{body}\nEND\n", **kw)


def plane_cell(tmp_path: Path, height_in: float, stiffness: float = 20.0) -> str:
    cell = tmp_path / "plane.toml"
    cell.write_text(
        'name = "plane"\nlength_unit = "in"\nangle_unit = "deg"\n'
        '[[arm]]\nname = "barm"\nrobot = "puma560"\nbase = { xyz = [20, 0, 15] }\n'
        'tool = { xyz = [0, 0, 5] }\nstart = "ready"\n'
        f'[[surface]]\nname = "plate"\nheight = {height_in}\nstiffness_N_per_mm = {stiffness}\n',
        encoding="utf-8",
    )
    return str(cell)


# ---- values and motion -----------------------------------------------------------------


def test_a_relative_move_goes_exactly_one_inch_down() -> None:
    r = run(f"MOVE barm TO {OVER}; MOVE barm TO ⊗ - 1*zhat*inches;")
    assert r.status == "ok", r.message
    t = tool(r)
    np.testing.assert_allclose(t[:3, 3], np.array([25, 20, 2]) * INCH, atol=1e-9)
    np.testing.assert_allclose(t[:3, :3], np.diag([1.0, -1.0, -1.0]), atol=1e-9)


def test_duration_is_honoured_to_one_tick() -> None:
    r = run(f"MOVE barm TO {OVER}; PRINT(\"t0\"); MOVE barm TO ⊗ + 2*zhat*inches WITH DURATION = 2*seconds;")
    t0 = next(e.t_s for e in r.events if e.text == "t0")
    assert 2.0 - 1e-6 <= r.sim_time - t0 < 2.0 + DT + 1e-6


def test_speed_factor_multiplies_the_duration() -> None:
    base = run(f"MOVE barm TO {OVER}; PRINT(\"t0\"); MOVE barm TO ⊗ + 4*zhat*inches;")
    slow = run(f"MOVE barm TO {OVER}; PRINT(\"t0\"); SPEED_FACTOR ← 2; MOVE barm TO ⊗ + 4*zhat*inches;")
    t_base = base.sim_time - next(e.t_s for e in base.events if e.text == "t0")
    t_slow = slow.sim_time - next(e.t_s for e in slow.events if e.text == "t0")
    assert t_slow == pytest.approx(2 * t_base, abs=2 * DT)


def test_a_speed_factor_below_one_is_refused() -> None:
    r = run("MOVE barm TO ⊗ + 4*zhat*inches WITH SPEED_FACTOR = 0.5;")
    assert r.status == "error" and r.diagnostics[0].code == "E703"
    assert "faster than the joint limits" in r.message


def test_an_impossible_duration_names_the_feasible_one() -> None:
    r = run(f"MOVE barm TO {OVER} WITH DURATION = 0.1*seconds;")
    assert r.diagnostics[0].code == "E703"
    assert "too short" in r.message and r.diagnostics[0].span.line == 2


def test_an_unreachable_target_is_a_runtime_error_at_the_target() -> None:
    r = run("MOVE barm TO FRAME(ROT(xhat, 180*deg), VECTOR(100, 20, 3)*inches);")
    assert r.status == "error" and r.exit_code == 3
    d = r.diagnostics[0]
    assert d.code == "E701" and "reach" in d.message and (d.span.line, d.span.column) == (2, 14)


def test_a_straight_move_stays_on_the_line() -> None:
    r = run(f"MOVE barm TO {OVER}; MOVE barm TO ⊗ + VECTOR(4, -3, 2)*inches WITH STRAIGHT;")
    assert r.status == "ok", r.message
    np.testing.assert_allclose(tool(r)[:3, 3], np.array([29, 17, 5]) * INCH, atol=1e-9)


def test_a_straight_line_out_of_reach_fails_before_moving() -> None:
    r = run(f"MOVE barm TO {OVER}; PRINT(\"t0\"); MOVE barm TO ⊗ + VECTOR(40, 0, 0)*inches WITH STRAIGHT;")
    assert r.diagnostics[0].code == "E704" and "% along the straight line" in r.message
    t0 = next(e.t_s for e in r.events if e.text == "t0")
    assert r.sim_time == pytest.approx(t0, abs=1e-6)  # pre-flight: the arm never started
    np.testing.assert_allclose(tool(r)[:3, 3], np.array([25, 20, 3]) * INCH, atol=1e-9)


def test_approach_and_departure_points_are_passed() -> None:
    r = run(f"""
      FRAME a, b;
      a ← {OVER};
      b ← FRAME(ROT(xhat, 180*deg), VECTOR(30, 20, 3)*inches);
      MOVE barm TO a;
      MOVE barm TO b WITH DEPARTURE = 2*zhat*inches WITH APPROACH = 3*zhat*inches;""")
    assert r.status == "ok", r.message
    np.testing.assert_allclose(tool(r)[:3, 3], np.array([30, 20, 3]) * INCH, atol=1e-9)


def test_print_shows_mm_degrees_and_newtons() -> None:
    r = run('PRINT(1*inches, " ", 90*deg, " ", 1*lbs, " ", VECTOR(1, 0, 0)*inches);')
    assert prints(r) == ["25.4 mm 90° 4.4482 N (25.4, 0, 0) mm"]


def test_bpark_is_the_park_posture() -> None:
    r = run("MOVE barm TO bpark;")
    np.testing.assert_allclose(r.arms["barm"]["robot"].to_display(r.arms["barm"]["joints"]),
                               [0, -135, 180, 0, 45, 0], atol=1e-9)


# ---- monitors --------------------------------------------------------------------------


def test_a_time_monitor_trips_on_the_first_tick_after_its_limit() -> None:
    r = run(f"""MOVE barm TO {OVER};
      PRINT("start");
      MOVE barm TO ⊗ + 6*zhat*inches WITH DURATION = 4*seconds ON DURATION > 1.5*seconds DO STOP barm;
      PRINT("after");""")
    start = next(e.t_s for e in r.events if e.text == "start")
    trip = next(e.t_s for e in r.events if e.kind == "monitor")
    assert trip == pytest.approx(start + 361 * DT, abs=1e-6)
    after = next(e.t_s for e in r.events if e.text == "after")
    assert trip < after < start + 4.0  # STOP braked and ended the MOVE early
    z = tool(r)[2, 3] / INCH
    assert 3 < z < 9


def test_a_force_monitor_trips_when_the_plate_pushes_back(tmp_path: Path) -> None:
    cell = plane_cell(tmp_path, height_in=2.0, stiffness=20.0)
    r = run(f"""MOVE barm TO {OVER};
      MOVE barm TO ⊗ - 2*zhat*inches WITH DURATION = 4*seconds
           ON FORCE(zhat) > 10*ounces DO BEGIN STOP barm; PRINT(FORCE(zhat)) END;""", cell=cell)
    assert r.status == "ok", r.message
    force = float(prints(r)[0].split()[0])
    threshold = 10 * OUNCE_FORCE
    # the first tick above the threshold: over it by less than one tick of travel (≤ 20 mm/s here)
    assert threshold < force < threshold + 20000.0 * 0.020 * DT
    # braking continues into the plate only a little
    z = tool(r)[2, 3] / INCH
    assert 1.9 < z < 2.0
    # the report's peak: the plate's push at the deepest point braking reached (20 N/mm), no torque
    peak_force, peak_torque = r.arms["barm"]["peak_wrench"]
    assert peak_force >= force
    assert peak_force == pytest.approx(20000.0 * (2.0 - z) * INCH, rel=1e-6)
    assert peak_torque == pytest.approx(0.0, abs=1e-9)


def test_a_monitor_abort_ends_the_program_with_exit_3(tmp_path: Path) -> None:
    cell = plane_cell(tmp_path, height_in=2.5)
    r = run(f"""MOVE barm TO {OVER};
      MOVE barm TO ⊗ - 1*zhat*inches ON FORCE(zhat) > 10*ounces DO ABORT("No hay agujero");
      PRINT("not reached");""", cell=cell)
    assert r.status == "aborted" and r.exit_code == 3 and r.message == "No hay agujero"
    assert "not reached" not in prints(r)


def test_a_deferred_monitor_watches_only_while_enabled(tmp_path: Path) -> None:
    cell = plane_cell(tmp_path, height_in=2.5)
    r = run(f"""MOVE barm TO {OVER};
      bump: DEFER ON FORCE(zhat) > 10*ounces DO PRINT("bump");
      MOVE barm TO ⊗ - 1*zhat*inches;
      MOVE barm TO ⊗ + 1*zhat*inches;
      ENABLE bump;
      MOVE barm TO ⊗ - 1*zhat*inches;
      DISABLE bump;""", cell=cell)
    assert prints(r) == ["bump"]


def test_force_control_presses_with_the_requested_force(tmp_path: Path) -> None:
    cell = plane_cell(tmp_path, height_in=2.5, stiffness=20.0)
    r = run(f"""MOVE barm TO {OVER};
      MOVE barm TO ⊗ - 1*zhat*inches WITH FORCE(zhat) = -10*ounces WITH DURATION = 3*seconds;
      PRINT(FORCE(zhat));""", cell=cell)
    assert r.status == "ok", r.message
    force = float(prints(r)[0].split()[0])
    assert force == pytest.approx(10 * OUNCE_FORCE, rel=0.10)


# ---- affixment -------------------------------------------------------------------------


def test_a_rigidly_affixed_frame_moves_with_the_arm_and_can_be_moved() -> None:
    r = run(f"""FRAME tip;
      MOVE barm TO {OVER};
      tip ← barm * TRANS(nilrot, 2*zhat*inches);
      AFFIX tip TO barm RIGIDLY;
      MOVE barm TO ⊗ + 1*xhat*inches;
      PRINT(POS(tip));
      MOVE tip TO FRAME(ROT(xhat, 180*deg), VECTOR(22, 18, 1)*inches);
      PRINT(POS(tip), " ", POS(barm));""")
    assert r.status == "ok", r.message
    # the tip is 2 in further along the hand's z (down) than the tool point
    assert prints(r) == ["(660.4, 508, 25.4) mm", "(558.8, 457.2, 25.4) mm (558.8, 457.2, 76.2) mm"]


def test_assigning_a_rigidly_affixed_frame_is_an_error() -> None:
    r = run("FRAME f; f ← barm; AFFIX f TO barm RIGIDLY; f ← f + 1*zhat*inches;")
    assert r.diagnostics[0].code == "E714" and "moves with the arm" in r.message


def test_a_nonrigid_frame_follows_but_can_be_reassigned() -> None:
    r = run(f"""FRAME f;
      MOVE barm TO {OVER};
      f ← barm;
      AFFIX f TO barm NONRIGIDLY;
      f ← f + 1*zhat*inches;
      MOVE barm TO ⊗ + 1*xhat*inches;
      PRINT(POS(f));""")
    assert prints(r) == ["(660.4, 508, 101.6) mm"]


def test_rigid_frames_move_each_other() -> None:
    r = run("""FRAME a, b;
      a ← FRAME(nilrot, VECTOR(1, 0, 0)*inches);
      b ← FRAME(nilrot, VECTOR(2, 0, 0)*inches);
      AFFIX b TO a RIGIDLY;
      b ← FRAME(nilrot, VECTOR(5, 0, 0)*inches);
      PRINT(POS(a));
      a ← FRAME(nilrot, nilvect);
      PRINT(POS(b));
      UNFIX b FROM a;
      a ← FRAME(nilrot, VECTOR(9, 9, 9)*inches);
      PRINT(POS(b));""")
    assert prints(r) == ["(101.6, 0, 0) mm", "(25.4, 0, 0) mm", "(25.4, 0, 0) mm"]


def test_moving_a_frame_that_is_not_affixed_is_an_error() -> None:
    r = run(f"FRAME f; f ← {OVER}; MOVE f TO f + 1*zhat*inches;")
    assert r.diagnostics[0].code == "E714" and "not affixed to an arm" in r.message


def test_unfix_of_a_frame_that_is_not_affixed_is_an_error() -> None:
    r = run("FRAME f; f ← barm; UNFIX f FROM barm;")
    assert r.diagnostics[0].code == "E714"


# ---- tasks and events ------------------------------------------------------------------


def test_cobegin_branches_move_two_arms_at_once() -> None:
    one = run("MOVE barm TO bpark;")
    both = run("COBEGIN MOVE barm TO bpark; MOVE yarm TO ypark; COEND;")
    assert both.status == "ok", both.message
    assert both.sim_time == pytest.approx(one.sim_time, abs=DT)


def test_two_branches_moving_one_arm_is_an_error() -> None:
    r = run("COBEGIN MOVE barm TO bpark; MOVE barm TO ⊗ + 1*zhat*inches; COEND;")
    assert r.diagnostics[0].code == "E710" and "already moving" in r.message


def test_events_count_and_order_branches() -> None:
    r = run("""EVENT e;
      COBEGIN
        BEGIN WAIT e; WAIT e; PRINT("got two") END;
        BEGIN PAUSE 1*seconds; SIGNAL e; PRINT("one"); PAUSE 1*seconds; SIGNAL e END;
      COEND;""")
    assert prints(r) == ["one", "got two"]
    assert next(e.t_s for e in r.events if e.text == "got two") == pytest.approx(2.0, abs=1e-9)


def test_a_deadlock_names_the_event() -> None:
    r = run("EVENT never; COBEGIN WAIT never; PAUSE 1*seconds; COEND;")
    assert r.diagnostics[0].code == "E709" and "'never'" in r.message


# ---- procedures, control flow, limits ----------------------------------------------------


def test_reference_parameters_and_recursion() -> None:
    r = run("""SCALAR n;
      SCALAR PROCEDURE fact (SCALAR k);
        IF k ≤ 1 THEN RETURN(1) ELSE RETURN(k * fact(k - 1));
      PROCEDURE bump (REFERENCE SCALAR x);
        x ← x + 1;
      n ← fact(5);
      bump(n);
      PRINT(n);""")
    assert prints(r) == ["121"]


def test_endless_recursion_hits_the_depth_limit() -> None:
    r = run("""PROCEDURE down (SCALAR k); down(k + 1);
      down(0);""", max_depth=50)
    assert r.diagnostics[0].code == "E708"


def test_case_without_a_matching_arm_is_an_error() -> None:
    r = run('SCALAR k; k ← 7; CASE k OF BEGIN PRINT("zero"); PRINT("one") END;')
    assert r.diagnostics[0].code == "E707" and "7" in r.message


def test_case_counts_from_zero() -> None:
    r = run('SCALAR k; k ← 1; CASE k OF BEGIN PRINT("zero"); PRINT("one") END;')
    assert prints(r) == ["one"]


def test_an_endless_loop_hits_the_statement_budget() -> None:
    r = run("SCALAR i; i ← 0; WHILE TRUE DO i ← i + 1;", max_statements=5000)
    assert r.diagnostics[0].code == "E711" and r.exit_code == 3


def test_an_endless_pause_loop_hits_the_sim_time_limit() -> None:
    r = run("WHILE TRUE DO PAUSE 1*seconds;", max_sim_time=30.0)
    assert r.diagnostics[0].code == "E711" and 30.0 < r.sim_time <= 31.0


def test_prompt_is_an_error_headless_unless_answered() -> None:
    r = run('PROMPT("press return");')
    assert r.diagnostics[0].code == "E712"
    ok = run('PROMPT("press return"); PRINT("on");', answers=("",))
    assert ok.status == "ok" and prints(ok) == ["on"]


def test_reading_a_variable_before_assigning_it_is_an_error() -> None:
    r = run("SCALAR a, b; b ← a + 1;")
    assert r.diagnostics[0].code == "E706" and "'a'" in r.message


def test_division_by_zero_is_a_runtime_error() -> None:
    r = run("SCALAR a; a ← 0; a ← 1/a;")
    assert r.diagnostics[0].code == "E705"


def test_the_hand_reports_the_commanded_opening() -> None:
    r = run('OPEN bhand TO 2*inches; PRINT(bhand); CLOSE bhand TO 0.5*inches; PRINT(bhand); CLOSE bhand;'
            ' PRINT(bhand);')
    assert prints(r) == ["50.8 mm", "12.7 mm", "0 mm"]
    # 4 in open → 2 → 0.5 → 0 at 4 in/s
    assert r.sim_time == pytest.approx(1.0, abs=2 * DT)


# ---- AML -------------------------------------------------------------------------------


def test_aml_joint_moves_and_qposition() -> None:
    r = run_program_text("MOVE(<1,2,3>, <10, 12, 5>);\nDMOVE(3, -1);\nPRINT(QPOSITION(3), ' ', WHERE());\n",
                         dialect="aml")
    assert r.status == "ok", r.message
    assert prints(r) == ["4 <10, 12, 4, 0, 0, 0>"]
    np.testing.assert_allclose(tool(r)[:3, 3], np.array([10, 12, 4]) * INCH, atol=1e-9)


def test_aml_speed_slows_motion() -> None:
    fast = run_program_text("MOVE(1, 30);\n", dialect="aml")
    slow = run_program_text("SPEED(0.5);\nMOVE(1, 30);\n", dialect="aml")
    # velocity, acceleration and jerk limits all halved: a long move takes about twice as long
    assert 1.5 * fast.sim_time < slow.sim_time < 2.5 * fast.sim_time


def test_aml_speed_profile_sets_the_joint_speed() -> None:
    r = run_program_text("MOVE(<1>, <30>, <1, 10, 10>);\n", dialect="aml")
    # ready posture has x = 20 in: 10 in at 1 in/s, plus v/a = 0.1 s of accelerating at
    # 10 in/s², plus a/j = 0.05 s of jerk ramps (joint 1's jerk limit is 200 in/s³)
    assert r.sim_time == pytest.approx(10 + 0.1 + 0.05, abs=DT)


def test_aml_monitor_stops_the_motion_and_qmonitor_says_so(tmp_path: Path) -> None:
    cell = tmp_path / "rs1plate.toml"
    cell.write_text(
        'name = "rs1plate"\nlength_unit = "in"\nangle_unit = "deg"\n'
        '[[arm]]\nname = "barm"\nrobot = "rs1"\nstart = "ready"\n'
        '[[surface]]\nheight = 6\nstiffness_N_per_mm = 20\n', encoding="utf-8")
    r = run_program_text(
        "M = MONITOR(<FZ>, 1, -10, 10);\nMOVE(3, 8);\nSPEED(0.1);\nDMOVE(3, -4, M);\n"
        "PRINT(QMONITOR(M), ' ', QPOSITION(3));\n",
        dialect="aml", cell=str(cell))
    assert r.status == "ok", r.message
    tripped, z = prints(r)[0].split()
    # at 1 in/s and 2 in/s² the arm brakes within v²/2a = 0.25 in (plus the jerk ramps)
    assert tripped == "1" and 5.6 < float(z) < 6.0


def test_aml_joint_limit_is_reported_with_the_range() -> None:
    r = run_program_text("DMOVE(3, 30);\n", dialect="aml")
    assert r.diagnostics[0].code == "E701"
    assert "joint 3 would reach 1016.0 mm, range is 0…508.0 mm" in r.message


def test_aml_apply_calls_a_subroutine_with_an_aggregate_of_arguments() -> None:
    r = run_program_text("SQ: SUBR(X, Y); RETURN(X*X + Y); END;\nPRINT(APPLY($ SQ, <3, 1>));\n",
                         dialect="aml")
    assert prints(r) == ["10"]
