"""The kinematic backend: exact tracking, finger motion, the scripted wrench of the cell's surfaces."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from robolang.backends.kinematic import KinematicBackend
from robolang.spatial import rot_x
from robolang.spatial.homogeneous import homogeneous
from robolang.units import INCH, OUNCE_FORCE
from robolang.workcell.cell import CellError, load_cell, load_cell_file
from tests.helpers import run_program_text

CELL = load_cell("default")
ARM = CELL.arms["barm"].robot


def at(x: float, y: float, z: float) -> np.ndarray:
    q = ARM.ik(homogeneous(rot_x(np.pi), np.array([x, y, z]) * INCH), near=ARM.posture("ready")).q
    assert q is not None
    return q


def test_commands_are_tracked_exactly_at_the_next_step() -> None:
    b = KinematicBackend(CELL)
    q = at(25, 20, 3)
    b.command("barm", q)
    assert not np.allclose(b.joint_positions("barm"), q)
    b.step(1 / 240)
    np.testing.assert_array_equal(b.joint_positions("barm"), q)


def test_fingers_move_at_their_speed_and_clamp_to_the_range() -> None:
    b = KinematicBackend(CELL)
    b.command_gripper("barm", 0.0)
    b.step(0.25)  # 4 in/s for a quarter second
    opening, moving = b.gripper("barm")
    assert opening == pytest.approx(3 * INCH) and moving
    b.step(1.0)
    assert b.gripper("barm") == (0.0, False)
    b.command_gripper("barm", 10.0)  # beyond the hand's 4 in
    b.step(2.0)
    assert b.gripper("barm")[0] == pytest.approx(4 * INCH)


def test_the_table_pushes_up_with_its_stiffness_and_torque_about_the_tool() -> None:
    b = KinematicBackend(CELL)
    b.command("barm", at(25, 20, 1))
    b.step(1 / 240)
    np.testing.assert_array_equal(b.wrench("barm"), np.zeros(6))  # 1 in above the table
    # a payload point 1.5 in below and 1 in to the side of the tool point: 0.5 in into the table
    rel = homogeneous(np.eye(3), [1 * INCH, 0.0, 1.5 * INCH])  # in the tool frame (z down)
    b.attach("barm", "tip", rel)
    w = b.wrench("barm")
    tool = ARM.fk(b.joint_positions("barm"))
    r = (tool @ rel)[:3, 3] - tool[:3, 3]
    f = np.array([0.0, 0.0, 20000.0 * 0.5 * INCH])
    np.testing.assert_allclose(w[:3], f, atol=1e-9)
    np.testing.assert_allclose(w[3:], np.cross(r, f), atol=1e-9)
    b.detach("tip")
    np.testing.assert_array_equal(b.wrench("barm"), np.zeros(6))


def test_surfaces_have_regions_and_holes(tmp_path: Path) -> None:
    path = tmp_path / "c.toml"
    path.write_text('length_unit = "in"\n[[arm]]\nname = "barm"\nrobot = "puma560"\n'
                    'base = { xyz = [20, 0, 15] }\ntool = { xyz = [0, 0, 5] }\n'
                    '[[surface]]\nheight = 2\nstiffness_N_per_mm = 10\nregion = [20, 30, 15, 25]\n'
                    'holes = [[25, 20, 0.3]]\n', encoding="utf-8")
    cell = load_cell_file(path)
    plate = cell.surfaces[0]
    assert plate.contains(21 * INCH, 16 * INCH)
    assert not plate.contains(25 * INCH, 20.1 * INCH)  # in the hole
    assert not plate.contains(19 * INCH, 16 * INCH)  # off the plate


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("[[arm]]\nname = 'barm'\n", "needs 'robot'"),
        ("x = 1\n", "at least one [[arm]]"),
        ("[[arm]]\nname = 'barm'\nrobot = 'puma560'\nstart = 'sideways'\n", "no posture 'sideways'"),
        ("[[arm]]\nname = 'barm'\nrobot = 'puma560'\n[[surface]]\nheight = 1\n", "stiffness_N_per_mm"),
        ("[[arm\n", "invalid TOML"),
    ],
)
def test_bad_cell_files_name_file_and_line(tmp_path: Path, text: str, message: str) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(CellError, match=re.escape(message)) as err:
        load_cell_file(path)
    assert str(err.value).startswith(str(path))


def test_force_frame_in_hand_turns_with_the_hand(tmp_path: Path) -> None:
    cell = tmp_path / "plate.toml"
    cell.write_text('length_unit = "in"\n[[arm]]\nname = "barm"\nrobot = "puma560"\n'
                    'base = { xyz = [20, 0, 15] }\ntool = { xyz = [0, 0, 5] }\nstart = "ready"\n'
                    '[[surface]]\nheight = 2.5\nstiffness_N_per_mm = 20\n', encoding="utf-8")
    # the hand points down, so pushing along the hand's own +z presses on the plate
    r = run_program_text("""BEGIN
      MOVE barm TO FRAME(ROT(xhat, 180*deg), VECTOR(25, 20, 3)*inches);
      MOVE barm TO ⊗ - 1*zhat*inches WITH FORCE_FRAME = niltrans IN HAND
           WITH FORCE(zhat) = 10*ounces WITH DURATION = 3*seconds;
      PRINT(FORCE(zhat));
    END""", cell=str(cell))
    assert r.status == "ok", r.message
    force = float(next(e.text for e in r.events if e.kind == "print").split()[0])
    assert force == pytest.approx(10 * OUNCE_FORCE, rel=0.10)


def test_a_cell_s_named_frames_are_predeclared_frame_variables(tmp_path: Path) -> None:
    from robolang.app import check_for_run
    from robolang.runtime.executor import RunOptions
    from robolang.runtime.run import execute

    cell = load_cell("tornillo")
    np.testing.assert_allclose(cell.frames["taladro_bloque"][:3, 3], np.array([18, 15, 3]) * INCH)
    al = tmp_path / "f.al"
    al.write_text("BEGIN PRINT(POS(taladro_bloque)); taladro_bloque ← taladro_bloque + 1*Z*pulgadas;"
                  " PRINT(POS(taladro_bloque)) END\n", encoding="utf-8")
    program, diagnostics, _ = check_for_run(al, "al", None, cell)
    assert program is not None and not diagnostics
    r = execute(program, cell, "kinematic", RunOptions())
    shown = [e.text for e in r.events if e.kind == "print"]
    assert shown == ["(457.2, 381, 76.2) mm", "(457.2, 381, 101.6) mm"]
    # without the cell the name is unknown
    _, diagnostics, _ = check_for_run(al, "al", None)
    assert {d.code for d in diagnostics} == {"E202"}
    aml = tmp_path / "f.aml"
    aml.write_text("PRINT(DOT(taladro_bloque, <<0, 0, 1>, EULERROT(<0, 0, 0>)>));\n", encoding="utf-8")
    program, diagnostics, _ = check_for_run(aml, "aml", None, cell)
    assert program is not None and not diagnostics
    r = execute(program, cell, "kinematic", RunOptions())
    assert r.status == "ok" and "(457.2, 381, 101.6) mm" in r.events[0].text


def test_bad_frames_table(tmp_path: Path) -> None:
    path = tmp_path / "c.toml"
    path.write_text('[[arm]]\nname = "barm"\nrobot = "puma560"\n[frames]\n"2nd" = { xyz = [0, 0, 0] }\n',
                    encoding="utf-8")
    with pytest.raises(CellError, match="is not a program name"):
        load_cell_file(path)
