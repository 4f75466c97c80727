"""Bad numbers in task and GDP files are diagnostics with their place, never an internal error or a NaN."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from robolang.diagnostics import RobolangError
from robolang.gdp.gdp import build_text
from robolang.source import SourceFile
from robolang.task.language import parse
from tests.conftest import REPO

DRIVE = 'WORLD "tornillo_tarea";\nDRIVE IN tornillo AT cabeza SUCH THAT TORQUE IS EQ {} IN_LBS USING d;\n'


def _error(text: str, parse_it: object) -> tuple[str, str, int, int]:
    with pytest.raises(RobolangError) as exc:
        parse_it(text)  # type: ignore[operator]
    d = exc.value.diagnostics[0]
    return d.code, d.message, d.span.line, d.span.column


def _task(text: str) -> object:
    return parse(SourceFile("t.task", text))


@pytest.mark.parametrize(("amount", "value"), [("12,0", 12.0), ("12,5", 12.5), ("12,5e1", 125.0)])
def test_a_decimal_comma_is_read_with_w920(amount: str, value: float) -> None:
    task = parse(SourceFile("t.task", DRIVE.format(amount)))
    assert task.statements[0].torque == value  # type: ignore[union-attr]
    assert [(w.code, w.span.line, w.span.column) for w in task.warnings] == [("W920", 2, 52)]


@pytest.mark.parametrize("amount", ["12", "12.5", "1.25e1", "1e3"])
def test_a_decimal_point_needs_no_warning(amount: str) -> None:
    task = parse(SourceFile("t.task", DRIVE.format(amount)))
    assert task.statements[0].torque == float(amount) and not task.warnings  # type: ignore[union-attr]


@pytest.mark.parametrize(("amount", "code", "words"), [
    ("1e3,0", "E920", "'1e3,0' is not a number: a decimal comma goes between the whole number"),
    ("1.5,2", "E920", "'1.5,2' is not a number"),
    ("12,.5", "E920", "'12,.5' is not a number"),
    ("0", "E929", "the torque must be a positive amount up to 1000000, not 0"),
    ("0,0", "E929", "not 0,0"),
    ("1e400", "E929", "not 1e400"),
    ("9" * 400, "E929", "(400 characters)"),
    ("2e6", "E929", "not 2e6"),
])
def test_bad_amounts_are_diagnostics_at_the_amount(amount: str, code: str, words: str) -> None:
    got_code, message, line, column = _error(DRIVE.format(amount), _task)
    assert (got_code, line, column) == (code, 2, 52)
    assert words in message


def test_synth_of_a_bad_amount_is_exit_1(tmp_path: Path) -> None:
    task = (REPO / "programs" / "task" / "tornillo.task").read_text(encoding="utf-8").replace("12,0", "1e3,0")
    path = tmp_path / "t.task"
    path.write_text(task, encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "robolang", "synth", str(path)], capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 1, proc.stderr
    assert "error[E920]: '1e3,0' is not a number" in proc.stderr and "Traceback" not in proc.stderr


# ---- GDP ----------------------------------------------------------------------------------


def _gdp(text: str) -> object:
    return build_text(text, "m.gdp")


CUBE = "CALL SOLID(CUBO, <<A>>, 10, 10, 10);\n"


@pytest.mark.parametrize(("text", "code", "words", "line"), [
    ("CALL SOLID(CYLIND, <<A>>, 10, 5, 1e400);\n", "E904", "the number 1e400 is too large", 1),
    ("CALL SOLID(CYLIND, <<A>>, 10, 5, 10**400);\n", "E904", "cannot compute this", 1),
    ("CALL SOLID(CYLIND, <<A>>, 10, 5, 721);\n", "E904", "a whole number from 3 to 720, not 721", 1),
    ("CALL SOLID(CYLIND, <<A>>, 10, 5, 2);\n", "E904", "a whole number from 3 to 720, not 2", 1),
    ("CALL SOLID(CYLIND, <<A>>, 10, 5, 6.5);\n", "E904", "a whole number from 3 to 720, not 6.5", 1),
    ("CALL SOLID(SPHERE, <<A>>, 10, 1e300);\n", "E904", "must be at most 1000000 in size", 1),
    (CUBE + f"CALL TRANSLATE(<<A>>, 1{'0' * 400}, 0, 0);\n", "E904", "(401 characters) is too large", 2),
    (CUBE + "CALL TRANSLATE(<<A>>, 2e6, 0, 0);\n", "E904", "a displacement must be at most 1000000", 2),
    (CUBE + "CALL TRANSLATE(<<A>>, 999999, 0, 0);\n", "E906", "would reach beyond 1000000 mm", 2),
    ("CALL SOLID(CUBO, <<A>>, 1e308, 1e308, 1e308);\n", "E904", "dimension 1 must be at most 1000000", 1),
    ("CALL SOLID(CUBO, <<A>>, 1e6, 1e6, 1e6);\nCALL TRANSLATE(<<A>>, 0, 0, 1);\n", "E906",
     "<<A>> would reach beyond 1000000 mm", 2),
    ("x = 1e300 * 1e300;\n", "E904", "the result is too large", 1),
    ("x = (-8) ** 0.5;\n", "E904", "(-8) ** 0.5 is not a real number", 1),
    ("x = 1 / 0;\n", "E904", "cannot compute this", 1),
    (CUBE + "CALL SCALE(<<A>>, 1e-9);\n", "E906", "thinner than 0.001 mm", 2),
    (CUBE + "CALL SCALE(<<A>>, 1e7);\n", "E904", "a scale factor must be at most 1000000", 2),
    (CUBE + "CALL SCALE(<<A>>, 0);\n", "E906", "scale factors must be positive", 2),
    (CUBE + "CALL ROTATE(<<A>>, Z, 1e7);\n", "E904", "the angle must be at most 1000000", 2),
    ("CALL SOLID(CONE, <<A>>, 10, 5, 24, 2e6);\n", "E904", "dimension 4 must be at most 1000000", 1),
    ("CALL SOLID(CONE, <<A>>, 10, 5, 24, -1);\n", "E906", "top radius must be from 0", 1),
])
def test_bad_gdp_numbers(text: str, code: str, words: str, line: int) -> None:
    got_code, message, got_line, _ = _error(text, _gdp)
    assert (got_code, got_line) == (code, line), message
    assert words in message


def test_a_kilometre_cube_is_the_largest() -> None:
    """Dimensions up to 1e6 mm: a cube of 1 km standing on the origin is a solid, with a finite volume."""
    solid = build_text("CALL SOLID(CUBO, <<A>>, 1e6, 1e6, 1e6);\n", "m.gdp").solid("A")
    assert math.isfinite(solid.volume) and solid.volume == pytest.approx(1e9)


def test_robolang_model_json_never_holds_nan(tmp_path: Path) -> None:
    path = tmp_path / "m.gdp"
    path.write_text("CALL SOLID(CUBO, <<A>>, 500000, 500000, 500000);\n"
                    "CALL SOLID(CYLIND, <<B>>, 1, 0.001, 720);\n", encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "robolang", "model", str(path), "--json", "--faces"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr

    def refuse(name: str) -> object:
        raise AssertionError(f"{name} in the JSON")

    doc = json.loads(proc.stdout, parse_constant=refuse)
    assert doc["solids"][0]["volume_mm3"] == pytest.approx(1.25e17)


def test_robolang_model_of_bad_numbers_is_exit_1(tmp_path: Path) -> None:
    path = tmp_path / "m.gdp"
    path.write_text("CALL SOLID(CYLIND, <<A>>, 10, 5, 1e400);\n", encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "robolang", "model", str(path)], capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 1 and "m.gdp:1:34: error[E904]: the number 1e400 is too large" in proc.stderr
