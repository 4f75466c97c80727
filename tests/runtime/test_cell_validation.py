"""Every value a cell file can hold is range-checked: a bad one is a CellError at its line, exit 2."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from robolang.units import INCH
from robolang.workcell.cell import NUMBERS, Body, CellError, available_cells, load_cell, load_cell_file

#: A cell that holds every kind of value once; ``@name@`` marks a value the tests replace.
TEMPLATE = """\
length_unit = "in"
angle_unit = "deg"
table_height = @table_height@
table_stiffness_N_per_mm = @table_stiffness@
table_damping_N_s_per_mm = @table_damping@

[[arm]]
name = "barm"
robot = "puma560"
base = { xyz = [20, 0, @base_z@], rotations = [["z", @base_turn@]] }
tool = { xyz = [0, 0, @tool_z@] }
hand_opening = [0, @opening@]
finger_speed = @finger_speed@
sensor_force_N = @sensor_force@
sensor_torque_N_m = @sensor_torque@

[[surface]]
name = "table"
height = @surface_height@
stiffness_N_per_mm = @surface_stiffness@
region = [0, @region@, 0, 40]
holes = [[25, 20, @hole_radius@]]

[[body]]
name = "caja"
shape = "box"
size = [1, 1, @box_z@]
at = { xyz = [30, 20, @box_at_z@] }
mass = @mass@
friction = @friction@
stiffness_N_per_mm = @stiffness@
damping_N_s_per_mm = @damping@
color = [0.5, @green@, 0.5]

[[body]]
name = "perno"
shape = "cylinder"
size = [0.5, @cylinder_length@]
head = { diameter = @head_diameter@, length = @head_length@ }
at = { xyz = [25, 20, 0.5] }
mass = 0.03

[[body]]
name = "bola"
shape = "sphere"
size = [@sphere@]
at = { xyz = [10, 10, 1] }

[[body]]
name = "bloque"
shape = "block_with_hole"
size = [3, 3, 3]
hole = { diameter = @hole_diameter@, depth = @hole_depth@, at = [@hole_x@, 0] }
at = { xyz = [18, 15, 1.5] }

[[body]]
name = "pieza"
shape = "mesh"
file = "cube.obj"
scale = @scale@
at = { xyz = [10, 20, 0] }

[[body]]
name = "tuerca"
shape = "gdp"
file = "m.gdp"
solid = "Caja"
density = @density@
thread = { at = [@tx@, 0], top = @top@, diameter = @tdia@, torque_N_m_per_deg = @rate@ }
at = { xyz = [5, 30, 0] }

[frames]
sobre = { xyz = [20, 15, @frame_z@] }
"""

#: Each marked value: its good value, the key the message names, and whether it must be positive.
VALUES: dict[str, tuple[str, str, bool]] = {
    "table_height": ("0", "table_height", False),
    "table_stiffness": ("2.5", "table_stiffness_N_per_mm", True),
    "table_damping": ("0.025", "table_damping_N_s_per_mm", False),
    "base_z": ("15", "base.xyz", False),
    "base_turn": ("0", "base.rotations angle", False),
    "tool_z": ("5", "tool.xyz", False),
    "opening": ("2", "hand_opening", True),
    "finger_speed": ("2", "finger_speed", True),
    "sensor_force": ("130", "sensor_force_N", True),
    "sensor_torque": ("10", "sensor_torque_N_m", True),
    "surface_height": ("0", "height", False),
    "surface_stiffness": ("20", "stiffness_N_per_mm", True),
    "region": ("40", "region", False),
    "hole_radius": ("0.3", "a hole's radius", True),
    "box_z": ("1", "size", True),
    "box_at_z": ("0.5", "at.xyz", False),
    "mass": ("0.1", "mass", False),
    "friction": ("0.5", "friction", False),
    "stiffness": ("10", "stiffness_N_per_mm", True),
    "damping": ("0.1", "damping_N_s_per_mm", False),
    "green": ("0.5", "color", False),
    "cylinder_length": ("1", "size", True),
    "head_diameter": ("0.75", "head.diameter", True),
    "head_length": ("0.5", "head.length", True),
    "sphere": ("1", "size", True),
    "hole_diameter": ("0.6", "hole.diameter", True),
    "hole_depth": ("1.5", "hole.depth", True),
    "hole_x": ("0", "hole.at", False),
    "scale": ("1", "scale", True),
    "density": ("700", "density", True),
    "tx": ("0", "thread.at", False),
    "top": ("1", "thread.top", False),
    "tdia": ("0.3", "thread.diameter", True),
    "rate": ("0.03", "thread.torque_N_m_per_deg", True),
    "frame_z": ("3", "frames.sobre.xyz", False),
}
CUBE_OBJ = ("v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\nv -0.5 -0.5 1\nv 0.5 -0.5 1\n"
            "v 0.5 0.5 1\nv -0.5 0.5 1\nf 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
            "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n")


def _write(folder: Path, text: str, name: str = "c.toml") -> Path:
    (folder / "cube.obj").write_text(CUBE_OBJ, encoding="utf-8")
    (folder / "m.gdp").write_text("CALL SOLID(CUBO, <<Caja>>, 20, 20, 20);\n", encoding="utf-8")
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


def _cell(folder: Path, **values: str) -> tuple[Path, str]:
    text = TEMPLATE
    for key, (good, _, _) in VALUES.items():
        text = text.replace(f"@{key}@", values.get(key, good))
    return _write(folder, text), text


def _line_of(key: str) -> int:
    return next(n for n, line in enumerate(TEMPLATE.splitlines(), 1) if f"@{key}@" in line)


def test_the_full_cell_loads_with_its_values_in_si(tmp_path: Path) -> None:
    path, _ = _cell(tmp_path)
    cell = load_cell_file(path)
    bodies = {b.name: b for b in cell.bodies}
    assert cell.table_contact == pytest.approx((2500.0, 25.0))
    assert bodies["caja"].stiffness == pytest.approx(10_000.0) and bodies["caja"].mass == 0.1
    assert bodies["perno"].head == pytest.approx((0.75 * INCH, 0.5 * INCH))
    assert bodies["bloque"].hole == pytest.approx((0.6 * INCH, 1.5 * INCH, 0.0, 0.0))
    assert bodies["tuerca"].thread == pytest.approx((0.0, 0.0, INCH, 0.15 * INCH, 0.03))
    assert bodies["tuerca"].mass == pytest.approx(700 * 0.02**3)
    assert cell.arms["barm"].finger_speed == pytest.approx(2 * INCH)
    assert cell.frames["sobre"][2, 3] == pytest.approx(3 * INCH)


def test_the_template_marks_every_kind_of_number() -> None:
    """The table of ranges and the template agree: no kind of number goes untested."""
    named = {VALUES[k][1] for k in VALUES}
    for spec in NUMBERS:
        key = spec.split(".", 1)[1]
        shown = {"holes": "holes", "holes.radius": "a hole's radius"}.get(key, key)
        assert shown in named or key == "holes", spec


CASES = [(key, bad) for key in VALUES for bad in ("nan", "inf", "-inf", "1e400", '"text"', "true")]
CASES += [(key, "-1") for key, (_, _, positive) in VALUES.items() if positive]
CASES += [(key, "0") for key, (_, _, positive) in VALUES.items() if positive and key != "opening"]
CASES += [(key, "1e300") for key in VALUES if key not in ("green",)]


@pytest.mark.parametrize(("key", "bad"), CASES)
def test_a_bad_value_is_an_error_at_its_line(tmp_path: Path, key: str, bad: str) -> None:
    path, _ = _cell(tmp_path, **{key: bad})
    with pytest.raises(CellError) as err:
        load_cell_file(path)
    message = str(err.value)
    assert message.startswith(f"{path}:{_line_of(key)}: "), message
    assert VALUES[key][1] in message, message
    assert "got" in message or "must" in message, message


@pytest.mark.parametrize(("key", "bad", "words"), [
    ("mass", "1e-9", "mass must be 0 (static) or at least 1 mg"),
    ("friction", "11", "a friction coefficient from 0 to 10"),
    ("green", "2", "a colour component from 0 to 1"),
    ("hole_diameter", "3.5", "the hole must fit inside the block"),
    ("hole_x", "1.4", "the hole must fit inside the block"),
    ("region", "-1", "xmin < xmax"),
    ("density", "1e-320", "a density from 0.001"),
    ("rate", "1e-320", "a rate from 1e-6"),
    ("finger_speed", "1e-320", "a speed from 0.1 mm/s"),
])
def test_values_out_of_their_physical_range(tmp_path: Path, key: str, bad: str, words: str) -> None:
    path, _ = _cell(tmp_path, **{key: bad})
    with pytest.raises(CellError, match=re.escape(words)) as err:
        load_cell_file(path)
    assert str(err.value).startswith(f"{path}:{_line_of(key)}: ")


ARM = 'length_unit = "in"\n[[arm]]\nname = "barm"\nrobot = "puma560"\ntool = { xyz = [0, 0, 5] }\n'


@pytest.mark.parametrize(("extra", "line", "words"), [
    ('[[body]]\nname = "b"\nshape = "box"\nsize = [1, 1, 1]\ncolor = ["red", "green", "blue"]\n', 10,
     "color must be a number, got 'red'"),
    ('[[body]]\nname = "b"\nshape = "box"\nsize = [1, 1, 1]\ncolor = [1]\n', 10, "color is [r, g, b]"),
    ('[[body]]\nname = "b"\nshape = "block_with_hole"\nsize = [3, 3, 3]\n'
     'hole = { diameter = 0.6, depth = 1.5, at = [0] }\n', 10, "hole.at is [x, y]"),
    ('[[body]]\nname = "b"\nshape = "block_with_hole"\nsize = [3, 3, 3]\n'
     'hole = { diameter = 0.6, depth = 1.5, at = ["a", "b"] }\n', 10, "hole.at must be a number"),
    ('[[body]]\nname = "b"\nshape = "box"\nsize = [1, 1]\n', 9, "size is [x, y, z] for a box"),
    ('[[body]]\nname = "b"\nshape = "box"\nsize = [1, 1, 1]\nfrition = 0.5\n', 10,
     "a box body has no key 'frition' (did you mean 'friction'?)"),
    ('[[body]]\nname = "b"\nshape = "box"\nsize = [1, 1, 1]\nhead = { diameter = 1, length = 1 }\n', 10,
     "a box body has no key 'head'"),
    ('[[body]]\nname = "b"\nshape = "box"\nsize = [1, 1, 1]\ndamping_N_s_per_mm = 0.1\n', 10,
     "damping_N_s_per_mm goes with stiffness_N_per_mm"),
    ('[[body]]\nname = "b"\nshape = "block_with_hole"\nsize = [3, 3, 3]\n'
     'hole = { diameter = 0.6, depth = 1.5 }\nmass = 1\n', 11, "a block_with_hole is static"),
    ('[[body]]\nname = "b"\nshape = "box"\nsize = [1, 1, 1]\n'
     'at = { xyz = [1, 2, 3], rotations = [["w", 9]] }\n', 10, 'at.rotations entries look like ["z", 90]'),
    ('[[body]]\nname = "b"\nshape = "box"\nsize = [1, 1, 1]\nat = { xyz = "here" }\n', 10,
     "at.xyz must have 3 numbers"),
    ('[[body]]\nname = "b"\nshape = "box"\nsize = [1, 1, 1]\nat = { xzy = [1, 2, 3] }\n', 10,
     "at has no key 'xzy'"),
    ('[[body]]\nname = "2b"\nshape = "box"\nsize = [1, 1, 1]\n', 7, "is not a program name"),
    ('[[body]]\nname = 5\nshape = "box"\nsize = [1, 1, 1]\n', 7, "name must be a string, got 5"),
    ('[[surface]]\nheight = 0\nstiffness_N_per_mm = 20\nholes = [[1, 2]]\n', 9,
     "each hole is [x, y, radius]"),
    ('[[surface]]\nheight = 0\nstiffness_N_per_mm = 20\n[[surface]]\nheight = 1\nstiffness_N_per_mm = 20\n',
     9, "a second surface called 'surface'"),
    ("hand_opening = [0, inf]\n", 6, "hand_opening must be an opening from 0 to 1 m, got inf in"),
    ("hand_opening = [2, 1]\n", 6, "0 ≤ closed < open"),
    ("finger_speed = nan\n", 6, "finger_speed must be a speed from 0.1 mm/s to 10 m/s, got nan in/s"),
    ('start = 3\n', 6, "start must be a string"),
    ('hand = "bhand"\nwrist = 1\n', 7, "an [[arm]] has no key 'wrist'"),
    ('[frames]\nsobre = { xyz = [nan, 0, 0] }\n', 7, "frames.sobre.xyz must be a finite coordinate"),
    ('colour = "red"\n', 6, "an [[arm]] has no key 'colour' (known: name, hand, robot"),
])
def test_bad_tables(tmp_path: Path, extra: str, line: int, words: str) -> None:
    path = _write(tmp_path, ARM + extra)
    with pytest.raises(CellError, match=re.escape(words)) as err:
        load_cell_file(path)
    assert str(err.value).startswith(f"{path}:{line}: "), str(err.value)


@pytest.mark.parametrize(("extra", "words"), [
    ('[[arm]]\nname = "yarm"\nhand = "bhand"\nrobot = "puma560"\n',
     "the hand 'bhand' has the name of the hand 'bhand' (line 3)"),
    ('[[arm]]\nname = "barm"\nhand = "yhand"\nrobot = "puma560"\n', "the arm 'barm' has the name of the arm"),
    ('[frames]\nbarm = { xyz = [1, 2, 3] }\n',
     "frame name 'barm' is a predeclared name of AL or AML (a device)"),
    ('[frames]\nbhand = { xyz = [1, 2, 3] }\n', "(a device)"),
    ('[frames]\ninches = { xyz = [1, 2, 3] }\n', "(a unit)"),
    ('[frames]\nBegin = { xyz = [1, 2, 3] }\n', "(a reserved word"),
    ('[frames]\na = { xyz = [1, 2, 3] }\nA = { xyz = [1, 2, 3] }\n',
     "the frame 'A' has the name of the frame 'a'"),
    ('[[body]]\nname = "barm"\nshape = "box"\nsize = [1, 1, 1]\n', "the body 'barm' has the name of the arm"),
    ('[[body]]\nname = "bhand"\nshape = "box"\nsize = [1, 1, 1]\n',
     "the body 'bhand' has the name of the hand"),
    ('[[body]]\nname = "b"\nshape = "box"\nsize = [1, 1, 1]\n'
     '[[body]]\nname = "B"\nshape = "box"\nsize = [1, 1, 1]\n', "the body 'b' has the name of the body 'b'"),
    ('table_height = 0\n[[body]]\nname = "table"\nshape = "box"\nsize = [1, 1, 1]\n',
     "the body 'table' has the name of the table (table_height)"),
])
def test_names_are_unique_across_arms_hands_bodies_and_frames(tmp_path: Path, extra: str, words: str) -> None:
    if extra.startswith("table_height"):
        text = 'length_unit = "in"\ntable_height = 0\n' + ARM.split("\n", 1)[1] + extra.split("\n", 1)[1]
    else:
        text = ARM + extra
    path = _write(tmp_path, text)
    with pytest.raises(CellError, match=re.escape(words)):
        load_cell_file(path)


def test_a_frame_may_be_named_after_a_body(tmp_path: Path) -> None:
    path = _write(tmp_path, ARM + '[[body]]\nname = "bloque"\nshape = "box"\nsize = [1, 1, 1]\n'
                  '[frames]\nbloque = { xyz = [1, 2, 3] }\n')
    cell = load_cell_file(path)
    assert cell.frames["bloque"][:3, 3] == pytest.approx(np.array([1, 2, 3]) * INCH)


def test_an_unknown_top_level_key(tmp_path: Path) -> None:
    path = _write(tmp_path, 'colour = "red"\n' + ARM)
    words = f"{path}:1: a cell file has no key 'colour' (known: name,"
    with pytest.raises(CellError, match=re.escape(words)):
        load_cell_file(path)


def test_every_shipped_cell_loads() -> None:
    assert {c: len(load_cell(c).arms) for c in available_cells()}["default"] == 2


def test_invalid_utf8_names_its_line(tmp_path: Path) -> None:
    path = tmp_path / "c.toml"
    path.write_bytes(ARM.encode() + b'title = "\xff"\n')
    with pytest.raises(CellError, match=r"c\.toml:6: the cell file is not UTF-8 text"):
        load_cell_file(path)


def test_unreadable_cell_files(tmp_path: Path) -> None:
    with pytest.raises(CellError, match="no such cell file"):
        load_cell_file(tmp_path / "none.toml")
    (tmp_path / "d.toml").mkdir()
    with pytest.raises(CellError, match="it is a folder"):
        load_cell_file(tmp_path / "d.toml")


# ---- files a cell names: only in its folder ------------------------------------------------


def _outside(tmp_path: Path) -> tuple[Path, Path]:
    outside = tmp_path / "outside"
    outside.mkdir()
    secret = outside / "secret.gdp"
    secret.write_text("SECRET CONTENTS ( ;\n", encoding="utf-8")
    (outside / "x.obj").write_text(CUBE_OBJ, encoding="utf-8")
    folder = tmp_path / "cell"
    folder.mkdir()
    return folder, outside


@pytest.mark.parametrize("file", ["../outside/x.obj", "ABSOLUTE/x.obj", "link.obj",
                                  "sub/../../outside/x.obj"])
def test_a_mesh_outside_the_cell_s_folder_is_refused(tmp_path: Path, file: str) -> None:
    folder, outside = _outside(tmp_path)
    (folder / "link.obj").symlink_to(outside / "x.obj")
    file = file.replace("ABSOLUTE", str(outside))
    path = _write(folder, ARM + f'[[body]]\nname = "m"\nshape = "mesh"\nfile = "{file}"\n')
    with pytest.raises(CellError, match=r"c\.toml:9: body m: the mesh file .* is outside the cell's folder"):
        load_cell_file(path)


@pytest.mark.parametrize("file", ["../outside/secret.gdp", "ABSOLUTE/secret.gdp", "link.gdp"])
def test_a_gdp_file_outside_the_cell_s_folder_is_neither_read_nor_quoted(tmp_path: Path, file: str) -> None:
    folder, outside = _outside(tmp_path)
    (folder / "link.gdp").symlink_to(outside / "secret.gdp")
    file = file.replace("ABSOLUTE", str(outside))
    path = _write(folder, ARM + f'[[body]]\nname = "g"\nshape = "gdp"\nfile = "{file}"\nsolid = "X"\n')
    with pytest.raises(CellError, match="is outside the cell's folder") as err:
        load_cell_file(path)
    assert "SECRET" not in str(err.value)


def test_meshes_in_a_subfolder_and_links_inside_are_fine(tmp_path: Path) -> None:
    (tmp_path / "meshes").mkdir()
    (tmp_path / "meshes" / "part.obj").write_text(CUBE_OBJ, encoding="utf-8")
    (tmp_path / "alias.obj").symlink_to(tmp_path / "meshes" / "part.obj")
    path = _write(tmp_path, ARM + '[[body]]\nname = "a"\nshape = "mesh"\nfile = "meshes/part.obj"\n'
                  '[[body]]\nname = "b"\nshape = "mesh"\nfile = "alias.obj"\n')
    a, b = load_cell_file(path).bodies
    assert a.mesh == b.mesh == str((tmp_path / "meshes" / "part.obj").resolve())


@pytest.mark.parametrize(("vertex", "words"), [
    ("v nan 0 0", "a vertex must be 3 finite numbers"),
    ("v 1e400 0 0", "a vertex must be 3 finite numbers"),
    ("v 1e6 0 0", "within ±1000 m once scaled"),
    ("v 1 2", "a vertex must be 3 finite numbers"),
])
def test_a_mesh_with_bad_vertices(tmp_path: Path, vertex: str, words: str) -> None:
    (tmp_path / "bad.obj").write_text(CUBE_OBJ + vertex + "\n", encoding="utf-8")
    path = _write(tmp_path, ARM + '[[body]]\nname = "m"\nshape = "mesh"\nfile = "bad.obj"\n')
    with pytest.raises(CellError, match=re.escape(words)) as err:
        load_cell_file(path)
    assert "bad.obj:21:" in str(err.value)


def test_a_moving_concave_mesh_is_refused(tmp_path: Path) -> None:
    path = _write(tmp_path, ARM + '[[body]]\nname = "m"\nshape = "mesh"\nfile = "cube.obj"\nmass = 1\n'
                  'concave = true\n')
    with pytest.raises(CellError, match=r"c\.toml:11: body m: concave = true is for a static mesh"):
        load_cell_file(path)


@pytest.mark.parametrize(("gdp", "words"), [
    (b"CALL SOLID(CUBO, <<Caja>>, 1e308, 1, 1);\n", "dimension 1 must be at most 1000000"),
    (b"CALL SOLID(CUBO, <<Caja>>, 1, 1, \xff);\n", "not UTF-8 text"),
])
def test_gdp_bodies_with_bad_models(tmp_path: Path, gdp: bytes, words: str) -> None:
    path = _write(tmp_path, ARM + '[[body]]\nname = "g"\nshape = "gdp"\nfile = "m.gdp"\nsolid = "Caja"\n')
    (tmp_path / "m.gdp").write_bytes(gdp)
    with pytest.raises(CellError, match=re.escape(words)):
        load_cell_file(path)


# ---- the last line of defence, and the command line -----------------------------------------


@pytest.mark.parametrize(("field", "value"), [
    ("head", (-1.0, 0.5)), ("head", (float("nan"), 0.5)), ("size", (0.1, float("inf"), 0.1)),
    ("mass", -1.0), ("friction", float("nan")), ("color", (2.0, 0.0, 0.0, 1.0)), ("stiffness", 0.0),
])
def test_a_body_with_impossible_values_cannot_be_made(field: str, value: object) -> None:
    good: dict[str, object] = {"name": "b", "shape": "cylinder", "size": (0.1, 0.1, 0.2), "pose": np.eye(4)}
    with pytest.raises(CellError, match=f"body b: {field} "):
        Body(**{**good, field: value})  # type: ignore[arg-type]
    assert Body(**good).mass == 0.0  # type: ignore[arg-type]


def _robolang(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "robolang", *args], capture_output=True, text=True,
                          timeout=120, cwd=cwd)


@pytest.mark.parametrize("value", ["-1", "nan"])
def test_a_bolt_with_a_bad_head_is_exit_2_not_a_crash(tmp_path: Path, value: str) -> None:
    """The fuzzer's segfault: PyBullet was handed a negative (or NaN) cylinder radius."""
    path = _write(tmp_path, 'length_unit = "in"\ntable_height = 0\n[[arm]]\nname = "barm"\n'
                  'robot = "puma560"\nbase = { xyz = [20, 0, 15] }\ntool = { xyz = [0, 0, 5] }\n'
                  '[[body]]\nname = "bolt"\nshape = "cylinder"\nsize = [0.5, 1.0]\n'
                  f"head = {{ diameter = {value}, length = 0.5 }}\n"
                  "at = { xyz = [25, 20, 0.5] }\nmass = 0.03\n")
    (tmp_path / "p.al").write_text('BEGIN\n  PRINT("hi");\nEND\n', encoding="utf-8")
    proc = _robolang("run", "p.al", "--cell", str(path), "--backend", "bullet", "--report", "r.json",
                     cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    assert f"{path}:12: body bolt: head.diameter must be a size from 0.1 mm to 1000 m, got {value} in" \
        in proc.stderr
    assert "Traceback" not in proc.stderr


def test_replay_with_a_bad_cell_is_exit_2(tmp_path: Path) -> None:
    path = _write(tmp_path, ARM.replace("[0, 0, 5]", "[0, 0, inf]"))
    (tmp_path / "t.csv").write_text("t_s\n0\n", encoding="utf-8")
    proc = _robolang("replay", "t.csv", "--cell", str(path), cwd=tmp_path)
    assert proc.returncode == 2 and f"{path}:5: arm barm: tool.xyz must be a finite coordinate" in proc.stderr


def test_a_robot_model_file_is_found_next_to_the_cell(tmp_path: Path,
                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    from robolang.resources import models_dir

    folder, outside = _outside(tmp_path)
    (folder / "mine.toml").write_text((models_dir() / "puma560.toml").read_text(encoding="utf-8"),
                                      encoding="utf-8")
    (outside / "theirs.toml").write_text((models_dir() / "puma560.toml").read_text(encoding="utf-8"),
                                         encoding="utf-8")
    monkeypatch.chdir(outside)  # not where the cell is: the cell's folder counts
    path = _write(folder, ARM.replace('robot = "puma560"', 'robot = "mine.toml"'))
    assert load_cell_file(path).arms["barm"].robot.dof == 6
    path = _write(folder, ARM.replace('robot = "puma560"', 'robot = "../outside/theirs.toml"'))
    with pytest.raises(CellError, match=r"the robot model file .* is outside the cell's folder"):
        load_cell_file(path)
