"""A run that says "ok" would have worked on the arm: the key physical outcomes on PyBullet.

The seed's bolt insertion with the block moved (inside and outside the hole's clearance), an
extreme friction, a heavy part slipping out of the grasp, a crash, the wrist sensor at rest,
an overload.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from robolang.runtime.executor import RunResult
from robolang.units import INCH, OUNCE_FORCE
from robolang.workcell.cell import load_cell_file
from tests.conftest import REPO
from tests.runtime.test_bullet import GRASP_BOLT, TORNILLO, prints, run_file, run_text

CELL = (REPO / "programs" / "cells" / "tornillo.toml").read_text(encoding="utf-8")
BLOCK_AT = 'at = { xyz = [18, 15, 1.5], rotations = [["z", 90]] }'
#: The hole's axis (the block's body, in the cell) and the shaft's radial clearance in it.
HOLE = np.array([18.0, 15.0]) * INCH
CLEARANCE = (0.6 - 0.5) / 2 * INCH


def tornillo(tmp_path: Path, dx_mm: float = 0.0, dy_mm: float = 0.0, **body: str) -> RunResult:
    """tornillo.al with the block moved by (dx, dy) mm from where the program believes it is."""
    x, y = 18 + dx_mm / 25.4, 15 + dy_mm / 25.4
    text = CELL.replace(BLOCK_AT, f'at = {{ xyz = [{x!r}, {y!r}, 1.5], rotations = [["z", 90]] }}')
    for old, new in body.items():
        text = text.replace(old, new)
    path = tmp_path / "tornillo.toml"
    path.write_text(text, encoding="utf-8")
    return run_file(TORNILLO, load_cell_file(path))


def assert_seated(r: RunResult, dx_mm: float = 0.0, dy_mm: float = 0.0) -> None:
    assert r.status == "ok", r.message
    bolt = r.objects["tornillo"]
    axis = HOLE + np.array([dx_mm, dy_mm]) / 1000
    # the shaft within the hole (its centre may lean on the wall: the clearance, plus the
    # polygon's corners and a contact's depth), the head resting on the block's top (3 in)
    assert np.linalg.norm(bolt[:2, 3] - axis) < CLEARANCE + 0.5e-3
    assert abs(bolt[2, 3] - 2.5 * INCH) < 1.5e-3
    assert bolt[2, 2] > math.cos(math.radians(6))


def test_a_block_moved_within_the_clearance_still_takes_the_bolt(tmp_path: Path) -> None:
    assert_seated(tornillo(tmp_path, dy_mm=-1.0), dy_mm=-1.0)


def test_a_block_moved_beyond_the_clearance_is_the_seeds_no_hole(tmp_path: Path) -> None:
    r = tornillo(tmp_path, dx_mm=3.0)
    assert (r.status, r.message, r.exit_code) == ("aborted", "No hay agujero", 3)
    # the monitor stopped the arm on the block's top: the bolt did not go in
    assert r.objects["tornillo"][2, 3] > 3 * INCH


def test_high_friction_seats_the_bolt_or_ends_with_a_located_error(tmp_path: Path) -> None:
    r = tornillo(tmp_path, **{"friction = 0.6": "friction = 1.5"})
    if r.status == "ok":
        assert_seated(r)
    else:  # never "ok" with the bolt elsewhere
        assert r.exit_code == 3 and r.diagnostics and r.diagnostics[0].span.line > 0


def test_a_part_heavier_than_the_grip_can_hold_slips_out(tmp_path: Path) -> None:
    # 5 kg: 49 N of weight against 2 × 20 N × μ 0.9 = 36 N of friction
    cell = tmp_path / "heavy.toml"
    cell.write_text(CELL.replace("mass = 0.03", "mass = 5.0"), encoding="utf-8")
    r = run_text("BEGIN" + GRASP_BOLT + """
      PRINT(bhand);
      MOVE barm TO grasp + 4*zhat*inches WITH DURATION = 2*seconds;
      PAUSE 1*seconds;
      PRINT(bhand);
    END
    """, cell=load_cell_file(cell), tmp_path=tmp_path)
    assert r.status == "ok", r.message
    slips = [e.text for e in r.events if e.kind == "slip"]
    assert slips and slips[0].startswith("tornillo slipped in bhand: the hold needed a ")
    # the hand rose 4 in; the bolt did not go with it
    assert r.objects["tornillo"][2, 3] < 1.5 * INCH
    before, after = (float(t.split()[0]) for t in prints(r))
    assert before == pytest.approx(0.75 * INCH * 1000, abs=1.0)  # mm: closed on the head
    assert after < before - 1.0  # the fingers closed further once the head had left them


@pytest.mark.parametrize("where", [
    "bpark",
    "FRAME(ROT(X, 180*grad), VECTOR(25, 15, 10)*pulgadas)",
    "FRAME(ROT(X, 135*grad), VECTOR(24, 12, 10)*pulgadas)",
])
def test_the_wrist_sensor_reads_zero_at_rest_in_any_orientation(tmp_path: Path, where: str) -> None:
    r = run_text(f"""BEGIN
      MOVE barm TO {where} WITH DURATION = 3*segundos;
      PAUSE 1*segundos;
      PRINT(FORCE(X), " ", FORCE(Y), " ", FORCE(Z));
      PRINT(TORQUE(X), " ", TORQUE(Y), " ", TORQUE(Z));
    END
    """, cell="tornillo", tmp_path=tmp_path)
    assert r.status == "ok", r.message
    force, torque = ([float(v) for v in re.findall(r"-?\d+(?:\.\d+)?(?:e-?\d+)?", t)] for t in prints(r))
    assert max(abs(f) for f in force) < 0.2  # N: the hand's weight is compensated
    assert max(abs(t) for t in torque) < 0.02  # N·m


def test_a_fast_guarded_move_onto_the_table_overloads_the_sensor(tmp_path: Path) -> None:
    # 1 in down in 0.4 s: the monitor trips at contact, but at ~100 mm/s a solid contact has
    # reached far more than the sensor's 130 N rating before the arm can stop
    r = run_text("""BEGIN
      MOVE barm TO FRAME(ROT(X, 180*grad), VECTOR(25, 28, 0.5)*pulgadas) WITH DURATION = 3*segundos;
      MOVE barm TO ⊗ - 1*Z*pulgadas WITH DURATION = 0.4*segundos ON FORCE(Z) > 10*onzas DO STOP barm;
    END
    """, cell="tornillo", tmp_path=tmp_path)
    assert r.status == "error" and r.exit_code == 3
    assert r.diagnostics[0].code == "E719" and r.diagnostics[0].span.line == 3
    assert "wrist sensor overloaded" in r.message


def test_the_seeds_force_test_trips_near_its_threshold_at_its_own_speed(tmp_path: Path) -> None:
    # the seed's 1 in in 6 s onto the table: the monitor's reading overshoots the 10 oz by what
    # a solid contact adds in one tick, and the arm stops within a millimetre
    r = run_text("""BEGIN
      MOVE barm TO FRAME(ROT(X, 180*grad), VECTOR(25, 28, 0.5)*pulgadas) WITH DURATION = 3*segundos;
      MOVE barm TO ⊗ - 1*Z*pulgadas WITH DURATION = 6*segundos
           ON FORCE(Z) > 10*onzas DO BEGIN STOP barm; PRINT(FORCE(Z)) END;
    END
    """, cell="tornillo", tmp_path=tmp_path)
    assert r.status == "ok", r.message
    trip = float(prints(r)[0].split()[0])
    assert 10 * OUNCE_FORCE < trip < 40.0
    stop = next(e.text for e in r.events if e.kind == "stop")
    assert float(stop.split(" in ")[1].split()[0]) < 1.0  # mm
    # the report's peak wrist force: at least the reading that tripped, within the rating
    peak_force, _ = r.arms["barm"]["peak_wrench"]
    assert trip <= peak_force < 130.0


def test_the_python_api_refuses_a_tick_that_is_not_a_whole_number_of_physics_steps() -> None:
    from robolang.app import check_for_run
    from robolang.runtime.executor import RunOptions
    from robolang.runtime.run import execute
    from robolang.workcell.cell import load_cell

    program, _, sources = check_for_run(TORNILLO, "al", None, load_cell("tornillo"))
    assert program is not None
    with pytest.raises(ValueError, match="480 Hz is not a whole number of the backend's 240 Hz"):
        execute(program, load_cell("tornillo"), "bullet", RunOptions(tick_hz=480.0), sources=sources)


def test_fingertips_driven_into_the_table_are_a_crash() -> None:
    r = run_file(REPO / "programs" / "al" / "crash" / "mesa.al", load_cell_file(
        REPO / "programs" / "cells" / "tornillo.toml"))
    assert (r.status, r.exit_code) == ("error", 3)
    d = r.diagnostics[0]
    assert (d.code, d.span.line) == ("E716", 13)
    assert re.fullmatch(r"crash: barm\.finger_(left|right) hits table at \d+ mm/s with [\d.]+ N, at t = "
                        r"[\d.]+ s, during a move with no force monitor", r.message), r.message
    speed = float(r.message.split(" at ")[1].split()[0])
    assert speed > 300  # mm/s: it was a crash at speed, not a touch
