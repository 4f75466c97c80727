"""Sweep files (every one of programs/sweeps/ is read and planned) and cell paths applied to a cell's data."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from robolang.app.errors import BadInput
from robolang.sweep.cellpath import CellFile, CellPathError, build, resolve
from robolang.sweep.plan import plan
from robolang.sweep.sweepfile import SweepFileError, read_sweep_file
from tests.conftest import REPO

SWEEPS = sorted((REPO / "programs" / "sweeps").glob("*.toml"))


@pytest.mark.parametrize("path", SWEEPS, ids=[p.name for p in SWEEPS])
def test_every_shipped_sweep_file_plans(path: Path) -> None:
    the_plan = plan(read_sweep_file(str(path)).study)
    assert the_plan.cases and all(Path(c.program).is_file() for c in the_plan.cases)
    assert the_plan.identity["programs"][0][1]  # the program's content is in the identity


def test_the_shipped_studies() -> None:
    tornillo = plan(read_sweep_file(str(REPO / "programs/sweeps/tornillo.toml")).study)
    assert len(tornillo.cases) == 49 and tornillo.study.backend == "bullet"
    assert [v.spec.column for v in tornillo.variables] == ["bloque.at.x [mm]", "bloque.at.y [mm]"]
    assert [v.nominal for v in tornillo.variables] == [0.0, 0.0]
    assert tornillo.cases[0].shown == (("bloque.at.x [mm]", -3.0), ("bloque.at.y [mm]", -3.0))
    blocks = plan(read_sweep_file(str(REPO / "programs/sweeps/bloques.toml")).study)
    assert len(blocks.cases) == 9 and blocks.cases[0].dialect is None  # a task: synthesised per run


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ('program = "x.al"\nprograms = "*.al"\n', "a sweep file names its program"),
        ('program = "nada.al"\n', "cannot read"),
        ('program = "{sube}"\nbackend = "ode"\n', ":2: backend must be one of kinematic, bullet, got 'ode'"),
        (
            'program = "{sube}"\nsampels = 3\n',
            ":2: a sweep file has no key 'sampels' (did you mean 'samples'?)",
        ),
        ('program = "{sube}"\n[vary]\nalto = true\n', ":3: vary alto: write the values as a string"),
        (
            'program = "{sube}"\n[vary]\n"barm.base.z" = "1mm"\nalto = "1s"\n',
            ":4: vary alto: alto is a distance",
        ),
        (
            'program = "{sube}"\n[vary\n',
            "invalid TOML: Expected ']' at the end of a table declaration (at line 2",
        ),
        ('program = "{sube}"\nseed = 1.5\n', ":2: seed must be a whole number, got 1.5"),
    ],
)
def test_sweep_file_mistakes_name_the_file_and_line(text: str, message: str, tmp_path: Path) -> None:
    path = tmp_path / "s.toml"
    path.write_text(text.replace("{sube}", str(Path(__file__).with_name("sube.al"))), encoding="utf-8")
    with pytest.raises(BadInput) as caught:
        plan(read_sweep_file(str(path)).study)
    assert message in str(caught.value)
    assert str(caught.value).startswith(str(path)) or "cannot read" in str(caught.value)


def test_a_sweep_file_with_a_list_and_a_nested_key(tmp_path: Path) -> None:
    path = tmp_path / "s.toml"
    path.write_text('program = "../s.al"\n[vary]\nbloque.friction = [0.3, 0.6]\n', encoding="utf-8")
    study = read_sweep_file(str(path)).study
    assert [(e.name, e.spec, e.where) for e in study.vary] == [
        ("bloque.friction", "0.3,0.6", f"{path}:3: vary bloque.friction")
    ]
    with pytest.raises(SweepFileError):
        read_sweep_file(str(tmp_path / "none.toml"))


TORNILLO = CellFile.of("tornillo")  # in inches and degrees


def _body(cell: object, name: str) -> object:
    return next(b for b in cell.bodies if b.name == name)  # type: ignore[attr-defined]


def test_coordinates_are_offsets_in_the_files_units() -> None:
    x, y = resolve("bloque.at.x", TORNILLO), resolve("bloque.at.y", TORNILLO)
    cell = build(TORNILLO, [(x, 0.001), (y, -0.002)])
    assert _body(cell, "bloque").pose[:3, 3] == pytest.approx(
        [18 * 0.0254 + 0.001, 15 * 0.0254 - 0.002, 0.0381]
    )
    assert _body(cell, "tornillo").pose[:3, 3] == pytest.approx([25 * 0.0254, 20 * 0.0254, 0.5 * 0.0254])
    assert cell.frames["bloque"][:3, 3] == pytest.approx(
        [20 * 0.0254, 15 * 0.0254, 0]
    )  # the program's belief
    turned = build(TORNILLO, [(resolve("bloque.at.rz", TORNILLO), np.radians(10))])
    assert _body(turned, "bloque").pose[:2, 0] == pytest.approx(
        [np.cos(np.radians(100)), np.sin(np.radians(100))]
    )
    base = build(TORNILLO, [(resolve("barm.base.z", TORNILLO), -0.01)])
    assert base.arms["barm"].robot.base[2, 3] == pytest.approx(15 * 0.0254 - 0.01)
    frame = build(TORNILLO, [(resolve("frames.taladro_bloque.z", TORNILLO), 0.005)])
    assert frame.frames["taladro_bloque"][2, 3] == pytest.approx(3 * 0.0254 + 0.005)


def test_properties_are_values() -> None:
    mass, friction = resolve("tornillo.mass", TORNILLO), resolve("tornillo.friction", TORNILLO)
    assert (mass.kind, mass.nominal, friction.nominal) == ("value", 0.03, 0.6)
    cell = build(TORNILLO, [(mass, 0.05), (friction, 1.2), (resolve("tornillo.size.x", TORNILLO), 0.012)])
    bolt = _body(cell, "tornillo")
    assert (bolt.mass, bolt.friction, bolt.size[0]) == (0.05, 1.2, pytest.approx(0.012))  # type: ignore[attr-defined]
    assert resolve("bloque.friction", TORNILLO).nominal == 0.8  # the loader's default
    stiff = resolve("surface.table.stiffness_N_per_mm", TORNILLO)
    assert (stiff.nominal, stiff.scale) == (20000.0, 1000.0)


@pytest.mark.parametrize(
    ("path", "message"),
    [
        (
            "bloqe.at.x",
            "has no body, arm, frame or surface 'bloqe' (did you mean 'bloque'? it has: bloque, tornillo, "
            "alimentador, barm, frames.bloque, frames.alimentador, frames.taladro_bloque, surface.table, "
            "table_height)",
        ),
        ("bloque.at.w", "body 'bloque' ("),
        ("bloque.colour", "has no 'colour' to vary"),
        ("frames.nada.x", "has no frame 'nada' (it has: alimentador, bloque, taladro_bloque)"),
        ("barm.base", "arm 'barm' ("),
        ("surface.mesa.height", "has no surface 'mesa' (it has: table)"),
    ],
)
def test_a_path_that_names_nothing_says_what_there_is(path: str, message: str) -> None:
    with pytest.raises(CellPathError) as caught:
        resolve(path, TORNILLO)
    assert str(caught.value).startswith(f"--vary {path}: ") and message in str(caught.value)
    assert caught.value.exit_code == 2


def test_an_impossible_value_is_refused_before_any_run() -> None:
    from robolang.sweep.plan import Entry, Study

    study = Study(
        programs=(str(REPO / "programs/al/tornillo.al"),),
        cell="tornillo",
        backend="kinematic",
        vary=(Entry("tornillo.friction", "1,20", "--vary tornillo.friction=1,20"),),
    )
    with pytest.raises(BadInput) as caught:
        plan(study)
    assert str(caught.value) == (
        "--vary tornillo.friction=1,20: the value 20 gives an impossible cell: "
        f"{TORNILLO.path}:49: body tornillo: friction must be a friction coefficient from 0 to 10, got 20.0"
    )
