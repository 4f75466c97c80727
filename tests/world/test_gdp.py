"""GDP programs: the seed's procedure as written, the shipped models, and a diagnostic per mistake."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from robolang.diagnostics import RobolangError
from robolang.gdp.brep import brep
from robolang.gdp.gdp import build_file, build_text
from tests.conftest import REPO

SEED_TORNILLO = """Tornillo: PROCEDURE(long_punta, radio_punta,ncaras_punta, longitud_cabeza, radio_cabeza,
ncaras_cabeza);
/* definir parámetros */
DECLARE
    long_punta, long_cabeza, radio_punta, radio_cabeza, ncaras_punta, ncaras_cabeza, FLOAT;
/*define la forma de la punta */
CALL SOLID(CYLIND, <<Punta>>, long_punta, radio_punta, ncaras_punta);
/*definir la forma de la cabeza*/
CALL SOLID(CYLIND, <<Cabeza>>, long_cabeza, radio_cabeza, ncaras_cabeza);
/*Establecer la unión ambos para obtener el tornillo */
CALL MERGE(<<Punta>>, <<Cabeza>>, union);
END Tornillo;
"""


def _area(r: float, n: int) -> float:
    return 0.5 * n * r * r * math.sin(2 * math.pi / n)


def test_the_seed_procedure_reads_as_written_and_its_typo_is_reported() -> None:
    assert build_text(SEED_TORNILLO).procedures == ("Tornillo",)
    # the slide's parameter is longitud_cabeza, but the body uses long_cabeza (DECLAREd, no value)
    with pytest.raises(RobolangError) as exc:
        build_text(SEED_TORNILLO + "CALL Tornillo(20, 4, 16, 6, 6.5, 6);\n", "seed.gdp")
    d = exc.value.diagnostics[0]
    assert (d.code, d.span.line, d.span.column) == ("E901", 9, 32)
    assert d.message.startswith("'long_cabeza' is declared but has no value")
    assert d.hint == "did you mean 'longitud_cabeza'?"
    fixed = SEED_TORNILLO.replace("longitud_cabeza, radio_cabeza,\n", "long_cabeza, radio_cabeza,\n")
    model = build_text(fixed + "CALL Tornillo(20, 4, 16, 6, 6.5, 6);\n")
    assert list(model.solids) == ["Punta"]
    # as on the slide, both cylinders start at z = 0: the head overlaps the shank
    shank, head = 0.02 * _area(0.004, 16), 0.006 * _area(0.0065, 6)
    assert shank < model.solid("punta").volume < shank + head


def test_shipped_models() -> None:
    bolt = build_file(REPO / "programs" / "gdp" / "tornillo.gdp").solid("Punta")
    assert bolt.volume == pytest.approx(0.02 * _area(0.004, 16) + 0.006 * _area(0.0065, 6), rel=1e-9)
    assert bolt.bounds()[1][2] == pytest.approx(0.026)
    blocks = build_file(REPO / "programs" / "gdp" / "bloques.gdp")
    assert list(blocks.solids) == ["Bloque1", "Bloque2", "Bloque3", "Mesa"]
    assert brep(blocks.solid("Mesa"), "Mesa").faces["Mesa_cara3"].centroid[2] == pytest.approx(0.0)
    drilled = build_file(REPO / "programs" / "gdp" / "bloque_taladrado.gdp").solid("Bloque")
    assert drilled.volume == pytest.approx(0.06 * 0.06 * 0.04 - 0.025 * _area(0.0045, 12), rel=1e-9)


def test_motions_and_scale() -> None:
    model = build_text("""
        CALL SOLID(CUBO, <<b>>, 10, 20, 30);
        CALL ROTATE(<<b>>, Z, 90);
        CALL TRANSLATE(<<b>>, 100, 0, 0);
        CALL SCALE(<<b>>, 2);
        CALL SOLID(CUBE, <<c>>, 10);
        CALL SOLID(SPHERE, <<s>>, 5, 32);
        CALL SOLID(WEDGE, <<w>>, 10, 10, 10);
        CALL SOLID(CONE, <<k>>, 10, 5, 12, 2);
        x = 2 * (3 + 4) - 1;
        CALL SOLID(CILINDRO, <<z>>, x, 1);
    """)
    lo, hi = model.solid("b").bounds()
    assert lo == pytest.approx([0.18, -0.01, 0.0]) and hi == pytest.approx([0.22, 0.01, 0.06])
    assert model.solid("c").volume == pytest.approx(1e-6)
    assert model.solid("z").bounds()[1][2] == pytest.approx(0.013)


def test_complement_makes_a_difference_and_union_with_it_is_refused() -> None:
    model = build_text("""
        CALL SOLID(CUBO, <<a>>, 10, 10, 10);
        CALL SOLID(CUBO, <<b>>, 5, 5, 20);
        CALL COMPLEMENT(<<b>>);
        CALL MERGE(<<a>>, <<b>>, intersection);
    """)
    assert model.solid("a").volume == pytest.approx((1000 - 250) * 1e-9)
    with pytest.raises(RobolangError) as exc:
        build_text("CALL SOLID(CUBO, <<a>>, 10, 10, 10);\nCALL SOLID(CUBO, <<b>>, 5, 5, 5);\n"
                   "CALL COMPLEMENT(<<b>>);\nCALL MERGE(<<a>>, <<b>>, union);\n")
    d = exc.value.diagnostics[0]
    assert (d.code, d.span.line) == ("E907", 4) and "unbounded" in d.message


@pytest.mark.parametrize(("text", "code", "line", "col", "words"), [
    ("CALL SOLID(CYLIND, <<a>>, 10, 2)\n", "E900", 1, 33, "ends in the middle"),
    ("CALL SOLID(CYLIND, <<a>>, 10, 2);\nCALL MERGE(<<a>>, <<b>>, union);\n", "E905", 2, 19,
     "no solid <<b>>"),
    ("CALL SOLID(CYLIND, <<a>>, lenght, 2);\n", "E901", 1, 27, "unknown name 'lenght'"),
    ("CALL SOLIDO(CYLNDR, <<a>>, 10, 2);\n", "E904", 1, 13, "unknown kind of solid CYLNDR"),
    ("CALL MERJE(<<a>>);\n", "E902", 1, 6, "unknown procedure 'MERJE'"),
    ("CALL SOLID(CUBO, <<a>>, 10, 10);\n", "E903", 1, 1, "takes 3 dimensions"),
    ("CALL SOLID(CUBO, <<a>>, 10, 0, 10);\n", "E906", 1, 1, "must be positive"),
    ("CALL SOLID(CUBO, <<a>>, 10, 10, 10);\nCALL SOLID(CUBO, <<b>>, 1, 1, 1);\n"
     "CALL TRANSLATE(<<b>>, 50, 0, 0);\n"
     "CALL MERGE(<<a>>, <<b>>, intersection);\n", "E906", 4, 1, "empty"),
    ("CALL SOLID(CUBO, a, 10, 10, 10);\n", "E904", 1, 18, "must be a solid written <<name>>"),
    ("P: PROCEDURE(x);\nEND Q;\n", "E909", 2, 5, "END Q closes the procedure P"),
    ("P: PROCEDURE(x);\nEND P;\nCALL P(1, 2);\n", "E903", 3, 1, "P takes 1 argument"),
    ("P: PROCEDURE;\nCALL P;\nEND P;\nCALL P;\n", "E908", 2, 1, "more than 100 deep"),
    ("CALL SOLID(CUBO, <<a>>, 1, 1, 1);\nCALL ROTATE(<<a>>, W, 90);\n", "E904", 2, 20,
     "the axis must be one of X, Y, Z"),
    ("{ an AL comment }\n", "E900", 1, 1, "unexpected character '{'"),
])
def test_mistakes_have_a_code_and_a_place(text: str, code: str, line: int, col: int, words: str) -> None:
    with pytest.raises(RobolangError) as exc:
        build_text(text, "m.gdp")
    d = exc.value.diagnostics[0]
    assert (d.code, d.span.file, d.span.line, d.span.column) == (code, "m.gdp", line, col), d
    assert words in d.message


def test_every_shipped_model_builds(tmp_path: Path) -> None:
    models = sorted((REPO / "programs" / "gdp").glob("*.gdp"))
    assert len(models) >= 3
    for path in models:
        assert build_file(path).solids
