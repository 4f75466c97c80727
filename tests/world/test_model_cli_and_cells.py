"""robolang model through a subprocess, and GDP bodies in cells: errors, mass, resting poses."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from robolang.workcell.cell import CellError, load_cell, load_cell_file
from tests.conftest import REPO


def _model(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "robolang", "model", *args], capture_output=True, text=True,
                          timeout=120)


def test_model_json_and_obj(tmp_path: Path) -> None:
    proc = _model(str(REPO / "programs" / "gdp" / "bloque_taladrado.gdp"), "--faces", "--json", "--obj",
                  str(tmp_path))
    assert proc.returncode == 0, proc.stderr
    doc = json.loads(proc.stdout)
    (solid,) = doc["solids"]
    assert doc["length_unit"] == "mm" and solid["name"] == "Bloque"
    assert solid["volume_mm3"] == pytest.approx(142481.2, abs=0.1)
    faces = {f["name"]: f for f in solid["face_list"]}
    assert faces["Taladro_cara1"]["centroid_mm"] == pytest.approx([0, 0, 15], abs=1e-6)
    assert "Bloque_cara3" in faces["Bloque_cara2"]["adjacent"]
    obj = (tmp_path / "Bloque.obj").read_text(encoding="utf-8").splitlines()
    assert sum(line.startswith("f ") for line in obj) > 12


@pytest.mark.parametrize(("args", "code", "words"), [
    (["nowhere.gdp"], 2, "cannot read nowhere.gdp: no such file"),
    ([str(REPO / "programs" / "gdp" / "bloques.gdp"), "--obj", "no/such/dir"], 2, "--obj no/such/dir"),
])
def test_model_usage_errors(args: list[str], code: int, words: str) -> None:
    proc = _model(*args)
    assert proc.returncode == code and words in proc.stderr and "Traceback" not in proc.stderr


def _cell(tmp_path: Path, body: str) -> Path:
    (tmp_path / "m.gdp").write_text("CALL SOLID(CUBO, <<Caja>>, 40, 40, 40);\n", encoding="utf-8")
    path = tmp_path / "c.toml"
    path.write_text('name = "c"\nlength_unit = "mm"\ntable_height = 0\n[[arm]]\nname = "barm"\n'
                    'robot = "puma560"\ntool = { xyz = [0, 0, 127] }\n[[body]]\nname = "caja"\n' + body,
                    encoding="utf-8")
    return path


@pytest.mark.parametrize(("body", "words"), [
    ('shape = "gdp"\nfile = "m.gdp"\nsolid = "Nope"\n', "no solid <<Nope>>"),
    ('shape = "gdp"\nfile = "missing.gdp"\nsolid = "Caja"\n', "does not exist"),
    ('shape = "gdp"\nsolid = "Caja"\n', "needs file"),
    ('shape = "gdp"\nfile = "m.gdp"\nsolid = "Caja"\nmass = 1\ndensity = 2\n', "not both"),
])
def test_bad_gdp_bodies_are_cell_errors(tmp_path: Path, body: str, words: str) -> None:
    with pytest.raises(CellError, match=words):
        load_cell_file(_cell(tmp_path, body))


def test_a_gdp_error_names_its_line(tmp_path: Path) -> None:
    path = _cell(tmp_path, 'shape = "gdp"\nfile = "m.gdp"\nsolid = "Caja"\n')
    (tmp_path / "m.gdp").write_text("CALL SOLID(CUBO, <<Caja>>, 40, 40);\n", encoding="utf-8")
    with pytest.raises(CellError, match=r"m\.gdp:1:1: a cuboid takes 3 dimensions"):
        load_cell_file(path)


def test_gdp_bodies_rest_on_the_table_at_their_own_frames(tmp_path: Path) -> None:
    from robolang.backends.bullet import BulletBackend

    cell = load_cell_file(_cell(tmp_path, 'shape = "gdp"\nfile = "m.gdp"\nsolid = "Caja"\ndensity = 1000\n'
                                          'at = { xyz = [600, 100, 0] }\n'))
    (body,) = cell.bodies
    assert body.mass == pytest.approx(0.064) and body.com == pytest.approx((0, 0, 0.02))
    world = BulletBackend(cell)
    try:
        world.step(1.0)
        pose = world.object_poses()["caja"]
    finally:
        world.close()
    assert pose[:3, 3] == pytest.approx([0.6, 0.1, 0.0], abs=3e-4)  # the solid's frame: its bottom
    np.testing.assert_allclose(pose[:3, :3], np.eye(3), atol=1e-3)


def test_the_shipped_gdp_cells_load() -> None:
    for name in ("bloques", "bloques_muro", "tornillo_tarea", "tornillo_tarea_muro"):
        cell = load_cell(name)
        assert any(b.shape == "gdp" for b in cell.bodies)
    threaded = next(b for b in load_cell("tornillo_tarea").bodies if b.thread is not None)
    assert threaded.name == "bloque" and threaded.thread[4] == pytest.approx(0.03)  # type: ignore[index]
