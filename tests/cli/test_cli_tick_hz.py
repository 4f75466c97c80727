"""``run --tick-hz``: on PyBullet a divisor of the physics rate or a usage error; kinematic 1 … 10000."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from robolang.app.running import tick_divisors
from tests.cli.conftest import Run

DIVISORS_240 = "1, 2, 3, 4, 5, 6, 8, 10, 12, 15, 16, 20, 24, 30, 40, 48, 60, 80, 120, 240"
PROGRAM = "BEGIN\n  PAUSE 0.5*seconds;\n  PRINT(\"done\");\nEND\n"


@pytest.fixture
def program(tmp_path: Path) -> Path:
    path = tmp_path / "pause.al"
    path.write_text(PROGRAM, encoding="utf-8")
    return path


def test_the_divisors_of_a_rate_are_computed() -> None:
    assert ", ".join(map(str, tick_divisors(240))) == DIVISORS_240
    assert tick_divisors(1) == [1]
    assert tick_divisors(7) == [1, 7]


@pytest.mark.parametrize("hz", ["480", "7", "2.5", "0.5", "1e9"])
def test_bullet_refuses_a_tick_that_does_not_divide_the_physics_rate(
        run_cli: Run, program: Path, tmp_path: Path, hz: str) -> None:
    report = tmp_path / "r.json"
    proc = run_cli("run", str(program), "--backend", "bullet", "--tick-hz", hz, "--report", str(report),
                   expect=2)
    shown = f"{float(hz):g}"
    message = (f"--tick-hz {shown} does not divide the physics rate of 240 Hz (--backend bullet): "
               f"use one of {DIVISORS_240}")
    assert proc.stderr == f"robolang: error: {message}\n"
    assert proc.stdout == ""
    doc = json.loads(report.read_text(encoding="utf-8"))
    assert (doc["status"], doc["exit_code"], doc["message"]) == ("error", 2, message)
    assert doc["statements_executed"] == 0


@pytest.mark.parametrize("hz", ["16", "120.0"])
def test_bullet_runs_with_a_divisor_and_keeps_the_clock(
        run_cli: Run, program: Path, tmp_path: Path, hz: str) -> None:
    report = tmp_path / "r.json"
    proc = run_cli("run", str(program), "--backend", "bullet", "--tick-hz", hz, "--report", str(report))
    assert proc.stdout == "done\n"
    doc = json.loads(report.read_text(encoding="utf-8"))
    assert (doc["status"], doc["exit_code"]) == ("ok", 0)
    assert doc["sim_time_s"] == pytest.approx(0.5, abs=1e-9)


def test_kinematic_keeps_its_range(run_cli: Run, program: Path) -> None:
    proc = run_cli("run", str(program), "--backend", "kinematic", "--tick-hz", "480")
    assert proc.stdout == "done\n"
    assert "ok (0.500 s simulated" in proc.stderr
    proc = run_cli("run", str(program), "--backend", "kinematic", "--tick-hz", "20000", expect=2)
    assert proc.stderr == "robolang: error: --tick-hz must be between 1 and 10000\n"
