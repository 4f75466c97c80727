"""Stopping like a real controller: stop limits, braking as the world steps, stop events, W303."""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Mapping
from pathlib import Path

import numpy as np
import pytest

from robolang.al.check import moves as al_moves
from robolang.app import check_for_run
from robolang.ir import nodes as ir
from robolang.kinematics.robot import (
    STOP_ACCELERATION_FACTOR,
    STOP_JERK_TIME,
    RobotModelError,
    available_robots,
    load_robot_file,
    robot,
)
from robolang.motion import trajectory as traj_mod
from robolang.recording.protocol import ArmSample, Recorder
from robolang.runtime.executor import Executor, RunEvent, RunOptions, RunResult, planning
from robolang.runtime.run import execute, make_backend
from robolang.source import SourceFile
from robolang.units import INCH
from robolang.workcell.cell import Cell, load_cell

STOPPED = re.compile(r"^barm stopped in (\d+\.\d) mm \(peak force (\d+\.\d) N\)$")


def _program(text: str, tmp_path: Path, suffix: str = "al") -> tuple[ir.Program, dict[str, SourceFile]]:
    path = tmp_path / f"prog.{suffix}"
    path.write_text(text, encoding="utf-8")
    program, diagnostics, sources = check_for_run(path, suffix, None)
    assert isinstance(program, ir.Program) and not any(d.is_error for d in diagnostics), diagnostics
    return program, sources


def run(text: str, tmp_path: Path, cell: str = "tornillo", backend: str = "kinematic", suffix: str = "al",
        on_event: Callable[[RunEvent], None] | None = None, recorder: Recorder | None = None) -> RunResult:
    program, sources = _program(text, tmp_path, suffix)
    if recorder is None:
        return execute(program, load_cell(cell), backend, RunOptions(), on_event=on_event, sources=sources)
    c = load_cell(cell)
    world = make_backend(c, backend)
    try:
        return Executor(program, world, c, RunOptions(), on_event, dict(sources), recorder).run()
    finally:
        world.close()


def stops(result: RunResult) -> list[tuple[float, float]]:
    """(distance mm, peak force N) of every stop event."""
    out = []
    for e in result.events:
        if e.kind == "stop":
            m = STOPPED.match(e.text)
            assert m is not None, e.text
            out.append((float(m.group(1)), float(m.group(2))))
    return out


def tool(result: RunResult) -> np.ndarray:
    return np.asarray(result.arms["barm"]["tool_frame"])[:3, 3]


# ---- the robot models' stop limits -----------------------------------------------------------------
@pytest.mark.parametrize("name", available_robots())
def test_every_shipped_robot_brakes_at_its_documented_stop_limits(name: str) -> None:
    for j in robot(name).joints:
        assert j.stop_acceleration == pytest.approx(STOP_ACCELERATION_FACTOR * j.max_acceleration)
        assert j.stop_jerk == pytest.approx(j.stop_acceleration / STOP_JERK_TIME)
        assert j.stop_jerk >= j.max_jerk


MODEL = """\
name = "arm"
length_unit = "mm"
angle_unit = "deg"
[[joint]]
type = "revolute"
theta = 0
alpha = 0
a = 500
d = 0
range = [-90, 90]
max_acceleration = 180
max_jerk = 1800
{extra}
"""


def test_a_model_without_stop_limits_gets_the_default_one_below_planning_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "arm.toml"
    path.write_text(MODEL.format(extra=""), encoding="utf-8")
    j = load_robot_file(path).joints[0]
    assert j.stop_acceleration == pytest.approx(math.radians(450))
    assert j.stop_jerk == pytest.approx(math.radians(45000))
    path.write_text(MODEL.format(extra="stop_acceleration = 900\nstop_jerk = 20000"), encoding="utf-8")
    j = load_robot_file(path).joints[0]
    assert (j.stop_acceleration, j.stop_jerk) == pytest.approx((math.radians(900), math.radians(20000)))
    path.write_text(MODEL.format(extra="stop_acceleration = 100"), encoding="utf-8")
    with pytest.raises(RobotModelError, match=re.escape(
            f"{path}:4: joint 1: stop_acceleration must be at least max_acceleration (100 < 180 deg/s²)")):
        load_robot_file(path)


def test_stop_limits_keep_the_velocity_limits_and_brake_harder() -> None:
    arm = robot("puma560")
    plan_limits, stop_limits = traj_mod.limits_of(arm), traj_mod.stop_limits_of(arm)
    np.testing.assert_array_equal(stop_limits.velocity, plan_limits.velocity)
    np.testing.assert_allclose(stop_limits.acceleration, 2.5 * plan_limits.acceleration)


# ---- STOP: v²/(2·a_stop) on the kinematic backend --------------------------------------------------
STOP_AT_CRUISE = """BEGIN
  COBEGIN
    MOVE barm TO ⊗ + 15*xhat*inches WITH SPEED_FACTOR = 1;
    BEGIN PAUSE 1*seconds; STOP barm END;
  COEND;
END
"""


def test_stop_brakes_in_v_squared_over_twice_the_stop_deceleration(tmp_path: Path) -> None:
    # the RS-1's x axis cruises at 10 in/s from 0.6 s to 1.5 s of this 15 in move; STOP at 1 s
    r = run(STOP_AT_CRUISE, tmp_path, cell="rs1")
    assert r.status == "ok", r.message
    ((distance, force),) = stops(r)
    v, a, j = 10 * INCH, 50 * INCH, 5000 * INCH  # the RS-1's x: 10 in/s, stop 50 in/s², 5000 in/s³
    exact = v * v / (2 * a) + v * a / (2 * j)  # the jerk ramps add v·a/(2j) = 1.27 mm
    assert distance == pytest.approx(exact * 1000, abs=0.06)
    assert distance == pytest.approx(v * v / (2 * a) * 1000, rel=0.06)
    assert force == 0.0
    x = tool(r)[0]
    start_x = float(np.asarray(load_cell("rs1").arms["barm"].robot.fk(
        load_cell("rs1").arms["barm"].robot.posture("ready")))[0, 3])
    # 1 s at 10 in/s after the 0.6 s ramp (3 in), then the brake: far short of the 15 in target
    assert x - start_x == pytest.approx(3 * INCH + 0.4 * v + exact, abs=2e-3)
    stop_event = next(e for e in r.events if e.kind == "stop")
    assert stop_event.t_s == pytest.approx(1.0 + v / a + a / j, abs=1 / 240 + 1e-9)


# ---- a guarded move at full speed onto the table ---------------------------------------------------
FULL_SPEED = """BEGIN
  MOVE barm TO FRAME(ROT(xhat, 180*deg), VECTOR(29, 16, 2)*inches);
  MOVE barm TO ⊗ - 10*zhat*inches WITH SPEED_FACTOR = 1 ON FORCE(zhat) > 10*ounces DO STOP barm;
END
"""


def test_a_guarded_move_at_full_speed_stops_within_its_stop_distance(tmp_path: Path) -> None:
    r = run(FULL_SPEED, tmp_path)
    assert r.status == "ok", r.message
    ((distance, force),) = stops(r)
    predicted = float(re.search(r"travel (\d+\.\d) mm", r.diagnostics[0].message).group(1))  # type: ignore[union-attr]
    z = tool(r)[2] * 1000
    # the monitor trips at 0.14 mm deep (10 oz on the 20 N/mm table), within a tick (≤ 3.4 mm at
    # the contact speed); then the brake: the tool ends that much below the table, far above
    # where the unguarded move ends (-203 mm)
    assert distance + 0.1 <= -z <= distance + 0.14 + 3.5
    assert 5 < distance < predicted
    # the table's scripted force at the end: 20 N/mm × the depth
    assert force == pytest.approx(20 * -z, rel=0.01)


# ---- ABORT, a run-time error and Ctrl-C brake every moving arm -------------------------------------
ABORT_MID_MOVE = """BEGIN
  COBEGIN
    MOVE barm TO FRAME(ROT(xhat, 180*deg), VECTOR(29, 16, 8)*inches) WITH DURATION = 2*seconds;
    BEGIN PAUSE 1*seconds; {what} END;
  COEND;
END
"""


@pytest.mark.parametrize(("what", "status", "code"), [
    ('ABORT("halt")', "aborted", 3),
    ("PRINT(1/0)", "error", 3),
])
def test_abort_and_errors_brake_the_arm_to_rest(tmp_path: Path, what: str, status: str, code: int) -> None:
    r = run(ABORT_MID_MOVE.format(what=what), tmp_path)
    assert (r.status, r.exit_code) == (status, code)
    ((distance, _),) = stops(r)
    ended = next(e for e in r.events if e.kind in ("abort", "error"))
    stop_event = next(e for e in r.events if e.kind == "stop")
    assert ended.t_s == pytest.approx(1.0)
    # the brake takes time and distance: the world kept stepping after the ABORT
    assert stop_event.t_s > ended.t_s and r.sim_time == stop_event.t_s
    assert distance > 1.0
    target = np.array([29, 16, 8]) * INCH
    assert np.linalg.norm(tool(r) - target) > 0.01  # stopped short of the target


def test_ctrl_c_brakes_the_arm_to_rest(tmp_path: Path) -> None:
    def interrupt(event: RunEvent) -> None:
        if event.kind == "print":
            raise KeyboardInterrupt

    r = run(ABORT_MID_MOVE.format(what='PRINT("now")'), tmp_path, on_event=interrupt)
    assert (r.status, r.exit_code) == ("interrupted", 130)
    ((distance, _),) = stops(r)
    assert distance > 1.0 and r.sim_time > 1.0


# ---- the guarded speed -----------------------------------------------------------------------------
class ToolTrack:
    """A recorder that keeps the arm's joints at every sample."""

    def __init__(self) -> None:
        self.times: list[float] = []
        self.joints: list[np.ndarray] = []

    def sample(self, t: float, step: int, arms: Mapping[str, ArmSample], objects: object) -> None:
        self.times.append(t)
        self.joints.append(np.array(arms["barm"].joints))

    def event(self, event: object) -> None:
        pass

    def monitors(self, t: float, values: object) -> None:
        pass

    def close(self) -> None:
        pass

    def peak_speed(self, cell: Cell, t0: float = 0.0) -> float:
        keep = [i for i, t in enumerate(self.times) if t >= t0]
        points = cell.arms["barm"].robot.fk(np.array([self.joints[i] for i in keep]))[:, :3, 3]
        times = np.array([self.times[i] for i in keep])
        return float(np.max(np.linalg.norm(np.diff(points, axis=0), axis=1) / np.diff(times)))


GUARDED = """BEGIN
  MOVE barm TO FRAME(ROT(xhat, 180*deg), VECTOR(29, 16, 4)*inches);
  MOVE barm TO ⊗ - 2*zhat*inches {clause} ON FORCE(zhat) > 10*ounces DO STOP barm;
  PRINT("done");
END
"""


def test_a_guarded_move_without_a_speed_clause_moves_at_the_guarded_speed(tmp_path: Path) -> None:
    start = _first_move_time(tmp_path)
    track = ToolTrack()
    r = run(GUARDED.format(clause=""), tmp_path, recorder=track)
    assert r.status == "ok" and not stops(r) and not r.diagnostics
    assert planning.GUARDED_SPEED == 0.005
    peak = track.peak_speed(load_cell("tornillo"), start + 0.02)
    assert 0.00475 <= peak <= 0.00508
    # 2 in (50.8 mm) at no more than 5 mm/s: at least 10.16 s
    assert r.sim_time - start >= 10.16


def _first_move_time(tmp_path: Path) -> float:
    r = run("BEGIN\n  MOVE barm TO FRAME(ROT(xhat, 180*deg), VECTOR(29, 16, 4)*inches);\nEND\n", tmp_path)
    return r.sim_time


def test_a_speed_clause_keeps_its_speed_and_the_cap_holds_for_aml_guards(tmp_path: Path) -> None:
    fast = run(GUARDED.format(clause="WITH DURATION = 0.5*seconds"), tmp_path)
    assert fast.sim_time - _first_move_time(tmp_path) == pytest.approx(0.5, abs=1 / 240 + 1e-9)
    # the RS-1 at SPEED(1) would go 1 in down at 10 in/s; the pinch guard caps it at 5 mm/s
    aml = "M = MONITOR(<SLP>, 1, 0, 100);\nDMOVE(3, -1, M);\n"
    plain = "DMOVE(3, -1);\n"
    guarded = run(aml, tmp_path, cell="rs1", suffix="aml").sim_time
    unguarded = run(plain, tmp_path, cell="rs1", suffix="aml").sim_time
    assert unguarded < 0.6 and INCH / planning.GUARDED_SPEED <= guarded < 6.0


def test_the_guarded_speed_stops_within_a_millimetre_on_every_shipped_cartesian_axis() -> None:
    # the derivation of GUARDED_SPEED: latency at 240 Hz + the filter, then the RS-1's brake
    arm = robot("rs1")
    v = planning.GUARDED_SPEED
    q, qd = arm.posture("ready"), np.array([0, 0, v, 0, 0, 0])
    braked = traj_mod.brake(q, qd, np.zeros(6), traj_mod.stop_limits_of(arm))
    brake = abs(braked.end[2] - q[2])
    total = v * (1 / 240 + planning.SENSOR_FILTER_TIME) + brake
    # at most the estimate v²/(2a) + v·t_jerk/2 (this slow, the brake ends before the stop
    # deceleration has fully built up, so a little less)
    assert 0.5 * (v * v / (2 * 50 * INCH) + v * 0.01 / 2) < brake <= v * v / (2 * 50 * INCH) + v * 0.01 / 2
    assert total < 0.6e-3


# ---- W303 --------------------------------------------------------------------------------------
STATIC = """BEGIN
  MOVE barm TO FRAME(ROT(xhat, 180*deg), VECTOR(25, 20, 12)*inches);
  MOVE barm TO ⊗ - 10*zhat*inches WITH DURATION = 1*seconds ON FORCE(zhat) > 10*ounces DO STOP barm;
  MOVE barm TO ⊗ + 1*zhat*inches WITH DURATION = 1*seconds ON FORCE(zhat) > 10*ounces DO STOP barm;
  MOVE barm TO ⊗ - 10*zhat*inches WITH DURATION = 1*seconds;
END
"""


def test_w303_is_reported_by_the_checker_where_the_speed_is_literal(tmp_path: Path) -> None:
    from robolang.al import check_file
    from robolang.diagnostics import render_all

    path = tmp_path / "fast.al"
    path.write_text(STATIC, encoding="utf-8")
    checked = check_file(path)
    (w,) = checked.diagnostics
    assert (w.code, w.is_error, w.span.line, w.span.column) == ("W303", False, 3, 35)
    assert w.message == ("this guarded MOVE goes 254 mm in 1 s: at 254 mm/s its tool would travel at least "
                         "5.2 mm after a contact before it stops (more than 3 mm)")
    shown = render_all(checked.diagnostics, checked.sources)
    assert f"{path}:3:35: warning[W303]: this guarded MOVE goes 254 mm" in shown
    assert "\n  |                                   ^^^^^^^^^^^^^^^^^^^^^^^^^\n" in shown


def test_the_checker_s_estimate_agrees_with_the_run_time_one(tmp_path: Path) -> None:
    assert al_moves.STOP_WARNING_DISTANCE == planning.STOP_WARNING_DISTANCE
    assert al_moves.STATIC_LATENCY == pytest.approx(1 / 240 + planning.SENSOR_FILTER_TIME)
    # the static estimate is a lower bound of the run-time one (which knows the arm)
    r = run(STATIC, tmp_path)
    (w,) = r.diagnostics
    assert w.code == "W303" and w.span.line == 3
    assert float(re.search(r"travel (\d+\.\d) mm", w.message).group(1)) > 5.2  # type: ignore[union-attr]


def test_w303_at_run_time_names_the_speed_and_the_distance(tmp_path: Path) -> None:
    r = run(FULL_SPEED, tmp_path)
    (w,) = r.diagnostics
    assert (w.code, w.is_error, w.span.line, w.span.column) == ("W303", False, 3, 3)
    m = re.fullmatch(r"this guarded MOVE reaches (\d+) mm/s: after a contact its tool would travel "
                     r"(\d+\.\d) mm before it stops \(more than 3 mm\)", w.message)
    assert m is not None, w.message
    speed, distance = int(m.group(1)), float(m.group(2))
    assert 700 < speed < 1000 and distance > 20
    (event,) = [e for e in r.events if e.kind == "warning"]
    assert event.text == f"warning[W303]: {w.message}" and event.line == 3
    assert w.hint is not None and "guarded speed (5 mm/s)" in w.hint


def test_no_w303_at_the_guarded_speed_or_without_a_force_monitor(tmp_path: Path) -> None:
    assert not run(GUARDED.format(clause=""), tmp_path).diagnostics
    assert not run(FULL_SPEED.replace(" ON FORCE(zhat) > 10*ounces DO STOP barm", ""), tmp_path).diagnostics


# ---- PyBullet ------------------------------------------------------------------------------------
BLOCK_TOP = 3 * INCH


def test_bullet_a_guarded_move_stops_on_the_block_within_a_millimetre(tmp_path: Path) -> None:
    r = run("""BEGIN
      MOVE barm TO FRAME(ROT(xhat, 180*deg), VECTOR(17, 15, 4.5)*inches);
      MOVE barm TO ⊗ - 3*zhat*inches ON FORCE(zhat) > 10*ounces DO STOP barm;
    END
    """, tmp_path, backend="bullet")
    # physical only (the contact model is being tuned): the status is not asserted, since a
    # stiff contact's first impulse can overload the wrist sensor (E719) at any guarded speed
    ((distance, force),) = stops(r)
    assert distance <= 1.0
    assert force > 10 * 0.278  # the contact force at least reached the monitor's threshold
    assert abs(tool(r)[2] - BLOCK_TOP) < 1e-3  # on the block's top (3 in), within 1 mm


def test_bullet_abort_brakes_the_arm_to_rest_with_the_physics_running(tmp_path: Path) -> None:
    program, sources = _program(ABORT_MID_MOVE.format(what='ABORT("halt")'), tmp_path)
    cell = load_cell("tornillo")
    world = make_backend(cell, "bullet")
    arm = cell.arms["barm"].robot
    at_abort: list[np.ndarray] = []

    def watch(event: RunEvent) -> None:
        if event.kind == "abort":
            at_abort.append(arm.fk(world.joint_positions("barm"))[:3, 3])

    try:
        r = Executor(program, world, cell, RunOptions(), watch, dict(sources)).run()
        q1 = world.joint_positions("barm")
        world.step(1 / 240)
        velocity = (world.joint_positions("barm") - q1) * 240
    finally:
        world.close()
    assert (r.status, r.exit_code, r.message) == ("aborted", 3, "halt")
    ((distance, _),) = stops(r)
    np.testing.assert_allclose(velocity, 0.0, atol=5e-3)  # at rest (rad/s)
    moved = float(np.linalg.norm(tool(r) - at_abort[0])) * 1000
    assert moved > 1.0  # the tool went on a little after the ABORT, braking
    assert moved == pytest.approx(distance, abs=1.0)
    assert r.sim_time > 1.0 + 0.02
