"""The PyBullet workcell end to end: the seed's bolt insertion, the AML peg, sensors, grasp, collisions."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from robolang.app import check_for_run
from robolang.runtime.executor import RunOptions, RunResult
from robolang.runtime.run import execute
from robolang.units import INCH, OUNCE_FORCE
from robolang.workcell.cell import Cell, load_cell
from tests.conftest import REPO

TORNILLO = REPO / "programs" / "al" / "tornillo.al"
PEG = REPO / "programs" / "aml" / "peg_in_hole.aml"


def run_file(path: Path, cell: Cell) -> RunResult:
    dialect = path.suffix.lstrip(".")
    program, diagnostics, sources = check_for_run(path, dialect, None)
    assert program is not None and not any(d.is_error for d in diagnostics)
    return execute(program, cell, "bullet", RunOptions(), sources=sources)


def run_text(text: str, cell: str | Cell = "default", tmp_path: Path | None = None) -> RunResult:
    assert tmp_path is not None
    path = tmp_path / "prog.al"
    path.write_text(text, encoding="utf-8")
    return run_file(path, cell if isinstance(cell, Cell) else load_cell(cell))


#: Take the tornillo cell's bolt out of its feeder: open, come down from above, close on the head.
GRASP_BOLT = """
      FRAME grasp;
      grasp ← FRAME(ROT(xhat, 180*deg), VECTOR(25, 20, 1.1)*inches);
      OPEN bhand TO 1.5*inches;
      MOVE barm TO grasp WITH APPROACH = 3*zhat*inches WITH DURATION = 3*seconds;
      CLOSE bhand TO 0.25*inches;
"""


def prints(result: RunResult) -> list[str]:
    return [e.text for e in result.events if e.kind == "print"]


@pytest.fixture(scope="module")
def tornillo() -> RunResult:
    return run_file(TORNILLO, load_cell("tornillo"))


def test_the_bolt_ends_in_the_hole(tornillo: RunResult) -> None:
    assert tornillo.status == "ok" and tornillo.exit_code == 0, tornillo.message
    bolt = tornillo.objects["tornillo"]
    hole_axis = np.array([18, 15]) * INCH  # bloque · (0, 2, 3) in, the block turned 90°
    assert np.linalg.norm(bolt[:2, 3] - hole_axis) < 2e-3
    # upright, and seated: the shaft's centre 0.5 in above its tip, the tip 1 in down the hole
    # (the head on the block's top at 3 in), within the 1 mm contact margin
    assert bolt[2, 2] > math.cos(math.radians(2))
    tip = bolt[2, 3] - 0.5 * INCH
    assert abs(tip - 2 * INCH) < 1.5e-3


def test_the_insertion_pushes_with_ten_ounces(tornillo: RunResult) -> None:
    force = float(next(t for t in prints(tornillo) if t.startswith("empujando")).split()[2])
    assert force == pytest.approx(10 * OUNCE_FORCE, rel=0.10)


def test_the_fingers_stop_on_the_head_and_bhand_reads_the_gap(tornillo: RunResult) -> None:
    gap = float(next(t for t in prints(tornillo) if t.startswith("agarrado")).split()[-2]) / 1000
    # the head is 0.75 in across; under the 20 N grip the soft finger contacts sink in ~1 mm each
    assert 0.65 * INCH < gap < 0.75 * INCH


def test_without_the_hole_the_seed_s_test_aborts() -> None:
    r = run_file(TORNILLO, load_cell("tornillo").without("bloque.hole"))
    assert r.status == "aborted" and r.exit_code == 3 and r.message == "No hay agujero"
    trip = next(e for e in r.events if e.kind == "monitor")
    assert trip.line == 37


def test_the_same_run_gives_the_same_report() -> None:
    a = run_file(PEG, load_cell("peg_in_hole"))
    b = run_file(PEG, load_cell("peg_in_hole"))
    assert a.events == b.events and a.sim_time == b.sim_time
    assert np.array_equal(a.arms["barm"]["joints"], b.arms["barm"]["joints"])
    assert all(np.array_equal(a.objects[k], b.objects[k]) for k in a.objects)


def test_the_aml_peg_goes_into_its_hole() -> None:
    r = run_file(PEG, load_cell("peg_in_hole"))
    assert r.status == "ok", r.message
    assert prints(r) == ["peg inserted"]
    peg = r.objects["peg"]
    assert np.linalg.norm(peg[:2, 3] - np.array([25, 25]) * INCH) < 2e-3
    bottom = peg[2, 3] - 0.5 * INCH
    assert abs(bottom - 0.1 * INCH) < 1.5e-3  # on the bottom of the 0.9 in deep hole


def test_the_aml_peg_without_the_hole_aborts() -> None:
    r = run_file(PEG, load_cell("peg_in_hole").without("bloque.hole"))
    assert r.status == "aborted" and r.message == "NO HOLE"


PRESS = """BEGIN
  MOVE barm TO FRAME(ROT(xhat, 180*deg), VECTOR(25, 20, 0.5)*inches);
  MOVE barm TO ⊗ - 1*zhat*inches WITH DURATION = 6*seconds
       ON FORCE(zhat) > 10*ounces DO BEGIN STOP barm; PRINT(FORCE(zhat)) END;
  MOVE barm TO ⊗ - 0.5*zhat*inches WITH FORCE(zhat) = -10*ounces WITH DURATION = 3*seconds;
  PRINT(FORCE(zhat));
END
"""


def test_guarded_move_trips_with_small_overshoot_and_force_control_holds(tmp_path: Path) -> None:
    r = run_text(PRESS, tmp_path=tmp_path)
    assert r.status == "ok", r.message
    trip, held = (float(t.split()[0]) for t in prints(r))
    threshold = 10 * OUNCE_FORCE
    # moving down onto the (solid) table at ~6 mm/s the force is positive and trips at once; the
    # contact is stiff (~8 × 10⁵ N/m over the fingertips' points), so in the tick it takes the
    # sensor to see it the force overshoots the 2.8 N threshold to some 25 N (measured 27 N)
    assert threshold < trip < 40.0
    # pushing down with 10 oz, the sensor settles at +10 oz
    assert held == pytest.approx(threshold, rel=0.10)


@pytest.mark.parametrize(("low", "high", "trips"), [(-1000, -10, 1), (10, 1000, 0)])
def test_aml_fz_reads_along_the_tool_axis(tmp_path: Path, low: int, high: int, trips: int) -> None:
    # the RS-1's hand points down: pressing on the table pushes it up, against the tool's z. The
    # move ends 0.05 mm inside the (solid) slab: enough to press with well over 10 oz, not so
    # much that the sensor is overloaded when the monitor does not stop it
    cell = tmp_path / "slab.toml"
    cell.write_text((REPO / "programs" / "cells" / "rs1.toml").read_text(encoding="utf-8")
                    + '\n[[body]]\nname = "slab"\nshape = "box"\nsize = [4, 4, 1]\n'
                    'at = { xyz = [20, 15, 0.5] }\n', encoding="utf-8")
    path = tmp_path / "press.aml"
    path.write_text(f"M = MONITOR(<FZ>, 0, {low}, {high});\nMOVE(<1,2,3>, <20, 15, 1.5>);\nSPEED(0.02);\n"
                    "DMOVE(3, -0.502, M);\nPRINT(QMONITOR(M));\n", encoding="utf-8")
    program, _, sources = check_for_run(path, "aml", None)
    assert program is not None
    r = execute(program, load_cell(str(cell)), "bullet", RunOptions(), sources=sources)
    assert r.status == "ok", r.message
    assert prints(r) == [str(trips)]


def test_an_arm_link_hitting_a_body_is_a_collision_error(tmp_path: Path) -> None:
    # sweep the forearm low across the block: the wrist, not the hand, meets it
    r = run_text("""BEGIN
      MOVE barm TO FRAME(ROT(yhat, 90*deg), VECTOR(24, 15, 2)*inches);
    END
    """, cell="tornillo", tmp_path=tmp_path)
    assert r.status == "error" and r.diagnostics[0].code == "E716"
    assert r.message.startswith("collision: barm.link") and " hits bloque at " in r.message


def test_a_grasped_bolt_stays_in_the_hand_through_a_fast_move(tmp_path: Path) -> None:
    # out of the feeder's hole slowly, then across the cell at full speed: the fingers' friction
    # (2 × 20 N × μ 0.9 = 36 N) holds a 30 g bolt without a slip
    r = run_text("BEGIN" + GRASP_BOLT + """
      MOVE barm TO grasp + 6*zhat*inches WITH DURATION = 2*seconds;
      MOVE barm TO FRAME(ROT(xhat, 180*deg), VECTOR(30, 18, 8)*inches);
    END
    """, cell="tornillo", tmp_path=tmp_path)
    assert r.status == "ok", r.message
    assert [e.text for e in r.events if e.kind == "slip"] == []
    tool = np.asarray(r.arms["barm"]["tool_frame"])
    bolt = r.objects["tornillo"]
    # held where it was grasped: the shaft's centre 0.6 in below the fingertips
    np.testing.assert_allclose(bolt[:3, 3], tool[:3, 3] - np.array([0, 0, 0.6 * INCH]), atol=1.5e-3)


def test_center_brings_the_hand_onto_a_fixed_post(tmp_path: Path) -> None:
    cell = tmp_path / "post.toml"
    cell.write_text(
        'length_unit = "in"\nangle_unit = "deg"\ntable_height = 0\n'
        '[[arm]]\nname = "barm"\nrobot = "puma560"\nbase = { xyz = [20, 0, 15] }\n'
        'tool = { xyz = [0, 0, 5] }\n'
        'start = "ready"\nhand_opening = [0, 2]\nfinger_speed = 2\n'
        '[[body]]\nname = "post"\nshape = "cylinder"\nsize = [0.75, 2]\nat = { xyz = [25, 20, 1] }\n',
        encoding="utf-8")
    program = """BEGIN
      OPEN bhand TO 1.5*inches;
      { 0.2 in (5 mm) to the side of the post, along the fingers }
      MOVE barm TO FRAME(ROT(xhat, 180*deg), VECTOR(25, 20.2, 1.5)*inches)
           WITH APPROACH = 3*zhat*inches WITH DURATION = 3*seconds;
      {op} barm;
    END
    """
    centred = run_text(program.replace("{op} barm", "CENTER barm"), load_cell(str(cell)), tmp_path)
    closed = run_text(program.replace("{op} barm", "CLOSE bhand"), load_cell(str(cell)), tmp_path)
    assert centred.status == closed.status == "ok"
    y_centred = np.asarray(centred.arms["barm"]["tool_frame"])[1, 3]
    y_closed = np.asarray(closed.arms["barm"]["tool_frame"])[1, 3]
    assert abs(y_closed - 20.2 * INCH) < 0.5e-3  # CLOSE leaves the hand where it was
    assert abs(y_centred - 20 * INCH) < 1e-3  # CENTER brought it onto the post's axis


def test_a_mesh_body_from_an_obj_file_is_felt(tmp_path: Path) -> None:
    # a 2 in cube as an .obj file, in the cell's inches, standing on the table under the hand
    corners = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (0, 2)]
    faces = [(1, 3, 4, 2), (5, 6, 8, 7), (1, 2, 6, 5), (3, 7, 8, 4), (1, 5, 7, 3), (2, 4, 8, 6)]
    (tmp_path / "cube.obj").write_text(
        "".join(f"v {x} {y} {z}\n" for x, y, z in corners)
        + "".join("f " + " ".join(map(str, f)) + "\n" for f in faces), encoding="utf-8")
    (tmp_path / "cell.toml").write_text(
        'length_unit = "in"\nangle_unit = "deg"\ntable_height = 0\n'
        '[[arm]]\nname = "barm"\nrobot = "puma560"\nbase = { xyz = [20, 0, 15] }\n'
        'tool = { xyz = [0, 0, 5] }\n'
        'start = "ready"\n'
        '[[body]]\nname = "cube"\nshape = "mesh"\nfile = "cube.obj"\nat = { xyz = [25, 20, 0] }\n',
        encoding="utf-8")
    r = run_text("""BEGIN
      CLOSE bhand;  { the fingertips, not the open fingers' gap, come down on the cube }
      MOVE barm TO FRAME(ROT(xhat, 180*deg), VECTOR(25, 20, 2.5)*inches);
      MOVE barm TO ⊗ - 1*zhat*inches WITH DURATION = 6*seconds
           ON FORCE(zhat) > 10*ounces DO STOP barm;
      PRINT(ZCOMP(POS(barm)));
    END
    """, load_cell(str(tmp_path / "cell.toml")), tmp_path)
    assert r.status == "ok", r.message
    z = float(prints(r)[0].split()[0]) / 1000
    assert abs(z - 2 * INCH) < 1.5e-3  # stopped on the cube's top, not 1 in lower


def test_a_mesh_pybullet_cannot_read_is_a_cell_error(tmp_path: Path) -> None:
    from robolang.runtime.run import make_backend
    from robolang.workcell.cell import CellError

    (tmp_path / "bad.obj").write_text("garbage\n", encoding="utf-8")
    (tmp_path / "cell.toml").write_text(
        'length_unit = "in"\n[[arm]]\nname = "barm"\nrobot = "puma560"\ntool = { xyz = [0, 0, 5] }\n\n'
        '[[body]]\nname = "blob"\nshape = "mesh"\nfile = "bad.obj"\n', encoding="utf-8")
    with pytest.raises(CellError, match=r"cell.toml:7: body blob: PyBullet cannot build it"):
        make_backend(load_cell(str(tmp_path / "cell.toml")), "bullet")
