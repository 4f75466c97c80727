"""Every program in programs/ runs on the kinematic backend and its trace matches a reviewed golden.

The golden is the run's event log (every executed statement with its simulated time, PRINTs,
monitor trips, the ABORT or error) and where the arms ended. Set ROBOLANG_UPDATE_GOLDEN=1 to
rewrite tests/programs/golden_runs/*.trace, then review the diff.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from robolang.app import DEFAULT_CELLS, check_for_run
from robolang.runtime.executor import RunOptions, RunResult
from robolang.runtime.run import execute
from robolang.workcell.cell import load_cell
from tests.conftest import REPO
from tests.helpers import assert_matches_golden

PROGRAMS = sorted([*(REPO / "programs" / "al").rglob("*.al"), *(REPO / "programs" / "aml").rglob("*.aml")])
GOLDEN = Path(__file__).parent / "golden_runs"
#: Programs that must end with exit 0 on the kinematic backend; the others' outcome is in the
#: golden (the seed's slides 02-04 ask for the hand to point up at the table, which no PUMA
#: can do — they fail with E701 and a hint; peg_in_hole.al grasps nothing without bodies and
#: aborts, as it should; so do tornillo.al and peg_in_hole.aml, whose grippers close on
#: nothing here — tests/runtime/test_bullet.py runs them in their cells on PyBullet).
#: The cell each program is written for (default: the dialect's).
CELLS = {"al/tornillo.al": "tornillo", "aml/peg_in_hole.aml": "peg_in_hole",
         # tests/benchmarks/robustness.py's crashes: ok here (no physics), exit 3 on PyBullet
         "al/crash/mesa.al": "tornillo", "al/crash/bloque.al": "tornillo", "al/crash/barrido.al": "tornillo"}
MUST_SUCCEED = {
    "al/bolt_insertion.al", "al/foo.al", "al/hand_over.al", "al/language_tour.al", "al/palletize.al",
    "al/transfer.al", "al/seed/01_posicion_y_lugar_de_trabajo.al", "al/seed/punto_A.al",
    "aml/seed/01_posicion_y_lugar_de_trabajo.aml",
    "aml/seed/02_especificacion_de_movimiento.aml", "aml/seed/03_sentencias_de_movimiento.aml",
    "aml/seed/04_sensores_y_flujo_de_control.aml",
}


def _run(path: Path, monkeypatch: pytest.MonkeyPatch) -> RunResult:
    monkeypatch.chdir(REPO)
    rel = path.relative_to(REPO)
    dialect = path.suffix.lstrip(".")
    program, diagnostics, sources = check_for_run(rel, dialect, None)
    assert program is not None and not any(d.is_error for d in diagnostics)
    cell = CELLS.get(str(path.relative_to(REPO / "programs")), DEFAULT_CELLS[dialect])
    return execute(program, load_cell(cell), "kinematic", RunOptions(trace=True), sources=sources)


def trace_text(result: RunResult) -> str:
    lines = [f"{e.t_s:10.4f}  {e.kind:<7} {e.file}:{e.line}  {e.text}" for e in result.events]
    lines.append(f"status {result.status} exit {result.exit_code}: {result.message}")
    lines.append(f"sim time {result.sim_time:.4f} s, {result.statements} statements")
    for name, arm in result.arms.items():
        robot = arm["robot"]
        joints = " ".join(f"{v:.2f}" for v in robot.to_display(arm["joints"]))
        pos = " ".join(f"{v:.2f}" for v in np.asarray(arm["tool_frame"])[:3, 3] * 1000)
        lines.append(f"{name} joints [{joints}] tool at ({pos}) mm, hand {arm['gripper'] * 1000:.2f} mm")
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("path", PROGRAMS, ids=lambda p: str(p.relative_to(REPO / "programs")))
def test_program_run_matches_golden(path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    result = _run(path, monkeypatch)
    if str(path.relative_to(REPO / "programs")) in MUST_SUCCEED:
        assert result.status == "ok", result.message
    golden = GOLDEN / (str(path.relative_to(REPO / "programs")).replace("/", "__") + ".trace")
    assert_matches_golden(trace_text(result), golden)


def test_every_program_has_a_run_golden() -> None:
    names = {str(p.relative_to(REPO / "programs")).replace("/", "__") + ".trace" for p in PROGRAMS}
    assert names == {p.name for p in GOLDEN.glob("*.trace")}
