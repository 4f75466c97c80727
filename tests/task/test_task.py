"""Task-level programming: the language, goal diagnostics, decomposition, and synthesis that runs."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from robolang.diagnostics import RobolangError
from robolang.runtime.run import execute
from robolang.source import SourceFile
from robolang.task import planner
from robolang.task.language import parse
from robolang.task.synth import check_state, synthesize, verify
from robolang.task.world import World
from robolang.workcell.cell import load_cell
from tests.conftest import REPO

HEADER = 'WORLD "bloques";\n'
STATE_A = ("STATE A: (Bloque1_cara1 AGAINST Mesa) (Bloque1_cara3 AGAINST Bloque2_cara1) "
           "(Bloque3_cara1 AGAINST Mesa);\n")


def _task(body: str, name: str = "t.task") -> object:
    return parse(SourceFile(name, HEADER + body))


def _errors(body: str) -> list[tuple[str, int, int, str]]:
    with pytest.raises(RobolangError) as exc:
        synthesize(_task(body))  # type: ignore[arg-type]
    return [(d.code, d.span.line, d.span.column, d.message) for d in exc.value.diagnostics]


@pytest.fixture(scope="module")
def world() -> World:
    return World(load_cell("bloques"))


def test_the_world_reads_the_seeds_state_a(world: World) -> None:
    assert set(world.objects) == {"mesa", "bloque1", "bloque2", "bloque3"}
    assert planner.current_supports(world, world.start) == {"bloque1": "mesa", "bloque2": "bloque1",
                                                            "bloque3": "mesa"}
    state = _task(STATE_A).states["a"]  # type: ignore[attr-defined]
    assert [why for _, why in check_state(world, state, world.start)] == [None, None, None]


def test_syntax_errors_have_places() -> None:
    with pytest.raises(RobolangError) as exc:
        parse(SourceFile("t.task", 'WORLD "bloques";\nSTATE B: (Bloque1_cara1 AGAINST);\n'))
    d = exc.value.diagnostics[0]
    assert (d.code, d.span.line, d.span.column) == ("E920", 2, 32)
    drive = parse(SourceFile("t.task", "DRIVE IN tornillo AT cabeza SUCH THAT TORQUE IS EQ 12,0 IN_LBS "
                                        "USING destornillador;\n"))
    assert drive.statements[0].torque == 12.0  # type: ignore[attr-defined]
    assert [w.code for w in drive.warnings] == ["W920"]  # the seed's decimal comma


@pytest.mark.parametrize(("body", "code", "line", "words"), [
    ("STATE B: (Bloque3_cara1 AGAINST Bloque2_cara3) (Bloque3_cara1 AGAINST Mesa);\nACHIEVE B;\n",
     "E924", 2, "cannot rest on both"),
    ("STATE B: (Bloque3_cara1 AGAINST Bloque1_cara3) (Bloque2_cara1 AGAINST Bloque1_cara3);\nACHIEVE B;\n",
     "E924", 2, "would both rest on Bloque1"),
    ("STATE B: (Bloque1 ON Bloque2) (Bloque2 ON Bloque1);\nACHIEVE B;\n", "E924", 2, "in a circle"),
    ("STATE B: (Bloque3_cara9 AGAINST Mesa);\nACHIEVE B;\n", "E922", 2, "no object or face 'Bloque3_cara9'"),
    ("STATE B: (Bloque3_cara2 AGAINST Mesa);\nACHIEVE B;\n", "E925", 2, "faces sideways"),
    ("STATE B: (Mesa_cara3 AGAINST Bloque3_cara3);\nACHIEVE B;\n", "E925", 2, "cannot touch"),
    ("STATE B: (Bloque3_cara1 ON Mesa);\nACHIEVE B;\n", "E923", 2, "ON relates two objects"),
    ("ACHIEVE C;\n", "E922", 2, "no STATE C"),
    (STATE_A.replace("Bloque3_cara1 AGAINST Mesa", "Bloque3_cara1 AGAINST Bloque2_cara3")
     + "ACHIEVE A FROM A;\n", "E926", 2, "does not start in state A"),
    ("DRIVE IN Bloque1 AT Bloque1_cara3 SUCH THAT TORQUE IS EQ 1 N_m USING mano;\n", "E929", 2,
     "N_m is not a unit of torque"),
    ("DRIVE IN Bloque1 AT Bloque1_cara3 SUCH THAT TORQUE IS EQ 1 newton_meters USING mano;\n", "E927", 2,
     "not in a threaded hole"),
    ("DRIVE IN Bloque1 AT Bloque2_cara3 SUCH THAT TORQUE IS EQ 1 newton_meters USING mano;\n", "E922", 2,
     "not a face of Bloque1"),
])
def test_bad_goals_say_which_relation_fails(body: str, code: str, line: int, words: str) -> None:
    errors = _errors(body)
    assert errors[0][0] == code and errors[0][1] == line, errors
    assert words in errors[0][3]


def test_decomposition_finds_the_fewest_moves(world: World) -> None:
    def moves(state: str) -> list[tuple[str, str]]:
        st = _task(state).states["g"]  # type: ignore[attr-defined]
        goals = planner.support_goals(world, st, world.start)
        plan = planner.plan_moves(world, planner.current_supports(world, world.start), goals, st.span)
        return [(m.obj, m.support) for m in plan]

    assert moves("STATE g: (Bloque2_cara3 AGAINST Bloque3_cara1);\n") == [("bloque3", "bloque2")]
    assert moves("STATE g: (Bloque2_cara1 AGAINST Mesa) (Bloque1_cara1 AGAINST Bloque2_cara3) "
                 "(Bloque3_cara1 AGAINST Bloque1_cara3);\n") == [
        ("bloque2", "mesa"), ("bloque1", "bloque2"), ("bloque3", "bloque1")]
    assert moves("STATE g: (Bloque1_cara1 AGAINST Mesa);\n") == []  # already so


def test_the_seeds_a_to_b_runs_and_every_goal_relation_holds() -> None:
    task = parse(SourceFile.read(REPO / "programs" / "task" / "bloques.task"))
    result = synthesize(task)
    assert "{ ACHIEVE B (" in result.program and "grasp: Bloque3_cara2 / Bloque3_cara4" in result.program
    from robolang.al import check_text

    checked = check_text(result.program, "bloques.al")
    assert checked.ok, checked.diagnostics
    assert result.cell is not None
    run = execute(checked.program, result.cell, "bullet", sources=checked.sources)  # type: ignore[arg-type]
    assert run.status == "ok", run.message  # an unexpected collision would be E716
    world = World(result.cell)
    poses = {**world.start, **run.objects}
    assert [why for _, why in check_state(world, result.goals[0], poses)] == [None, None, None]
    assert run.objects["bloque3"][2, 3] == pytest.approx(0.080, abs=0.002)


def test_the_wall_makes_the_planner_go_around_it_and_the_run_touches_nothing() -> None:
    task = parse(SourceFile.read(REPO / "programs" / "task" / "muro.task"))
    result = synthesize(task)
    assert "free motion: RRT-Connect" in result.program and "VIA via1_1" in result.program
    assert result.planning_seconds < 10.0  # the target (2 s) is a benchmark's, not a test's
    from robolang.al import check_text

    checked = check_text(result.program, "muro.al")
    run = execute(checked.program, result.cell, "bullet", sources=checked.sources)  # type: ignore[arg-type]
    assert run.status == "ok", run.message
    world = World(result.cell)  # type: ignore[arg-type]
    poses = {**world.start, **run.objects}
    assert all(why is None for _, why in check_state(world, result.goals[0], poses))


def test_three_moves_and_a_free_spot_on_the_table() -> None:
    task = parse(SourceFile.read(REPO / "programs" / "task" / "torre.task"))
    result = synthesize(task)
    assert result.program.count("{ move ") == 3
    from robolang.al import check_text

    checked = check_text(result.program, "torre.al")
    run = execute(checked.program, result.cell, "bullet", sources=checked.sources)  # type: ignore[arg-type]
    assert run.status == "ok", run.message
    world = World(result.cell)  # type: ignore[arg-type]
    poses = {**world.start, **run.objects}
    assert all(why is None for _, why in check_state(world, result.goals[0], poses))
    b1, b2 = poses["bloque1"][:3, 3], poses["bloque2"][:3, 3]
    assert np.linalg.norm(b1[:2] - b2[:2]) < 0.003 and b1[2] - b2[2] == pytest.approx(0.04, abs=0.002)


def test_cli_synth_and_run(tmp_path: Path) -> None:
    out = tmp_path / "b.al"
    task = str(REPO / "programs" / "task" / "bloques.task")
    synth = subprocess.run([sys.executable, "-m", "robolang", "synth", task, "-o", str(out)],
                           capture_output=True, text=True, timeout=120)
    assert synth.returncode == 0, synth.stderr
    assert out.read_text(encoding="utf-8").startswith("{ Synthesised by robolang")
    run = subprocess.run([sys.executable, "-m", "robolang", "run", task], capture_output=True, text=True,
                         timeout=300)
    assert run.returncode == 0, run.stderr
    assert "bloques.task: 3 of 3 task relations hold at the end" in run.stderr
    bad = tmp_path / "bad.task"
    bad.write_text('WORLD "bloques";\nSTATE B: (Bloque3_cara7 AGAINST Mesa);\nACHIEVE B;\n', encoding="utf-8")
    failed = subprocess.run([sys.executable, "-m", "robolang", "synth", str(bad)], capture_output=True,
                            text=True, timeout=120)
    assert failed.returncode == 1 and f"{bad}:2:11: error[E922]" in failed.stderr
    assert "Traceback" not in failed.stderr


def _run_watching(program: str, cell: object, watched: str) -> tuple[object, list[tuple[str, str]]]:
    """Run AL in PyBullet, recording every contact of the body ``watched`` with anything."""
    import pybullet as p

    from robolang.al import check_text
    from robolang.backends.bullet import BulletBackend
    from robolang.runtime.executor import Executor

    checked = check_text(program, "task.al")
    assert checked.ok, checked.diagnostics
    world = BulletBackend(cell)  # type: ignore[arg-type]
    touched: list[tuple[str, str]] = []
    step = world._step_once

    def watching() -> None:
        step()
        for cp in p.getContactPoints(bodyA=world.bodies[watched], physicsClientId=world.client):
            touched.append((watched, world.names.get(cp[2], str(cp[2]))))

    world._step_once = watching  # type: ignore[method-assign]
    try:
        run = Executor(checked.program, world, cell, sources=checked.sources).run()  # type: ignore[arg-type]
    finally:
        world.close()
    return run, sorted(set(touched))


def test_the_seeds_bolt_task_seats_the_bolt_and_reaches_the_torque() -> None:
    task = parse(SourceFile.read(REPO / "programs" / "task" / "tornillo.task"))
    assert [w.code for w in task.warnings] == ["W920"]  # "12,0 IN_LBS", as on the slide
    result = synthesize(task)
    assert "{ PLACE tornillo ON bloque (" in result.program and "{ DRIVE IN tornillo AT" in result.program
    assert "ON ABS(TORQUE(Z)) > 12*in_lbs DO STOP" in result.program
    run, _ = _run_watching(result.program, result.cell, "bloque")
    assert run.status == "ok", run.message  # it aborts when the torque is not reached
    printed = [e.text for e in run.events if e.kind == "print"]
    torque = float(printed[-1].split()[1])
    limit = 12 * 0.0254 * 4.4482216152605  # 12 in·lb = 1.356 N·m
    # read after the stop, the torque is chaotic across CPU paths (docs/pages/reproducibility.md):
    # from the program's own floor (90 %) to a little past the limit, never far past it
    assert 0.9 * limit <= torque <= limit + 0.1
    tip = run.objects["tornillo"][:3, 3]
    assert tip == pytest.approx([18 * 0.0254, 15 * 0.0254, 2 * 0.0254], abs=0.001)  # 1 in down the hole
    assert all(why is None for _, why in verify(result, dict(run.objects)))


def test_free_motion_around_the_wall_between_feeder_and_block_touches_nothing() -> None:
    task = parse(SourceFile.read(REPO / "programs" / "task" / "tornillo_muro.task"))
    result = synthesize(task)
    assert "free motion: RRT-Connect" in result.program
    run, touched = _run_watching(result.program, result.cell, "muro")
    assert run.status == "ok", run.message
    assert touched == []  # nothing — arm, hand or bolt — touched the wall
    assert all(why is None for _, why in verify(result, dict(run.objects)))


TASKS = sorted((REPO / "programs" / "task").glob("*.task"))


@pytest.mark.parametrize("path", TASKS, ids=[p.name for p in TASKS])
def test_every_shipped_task_synthesises_to_a_program_that_checks(path: Path) -> None:
    from robolang.al import check_text

    result = synthesize(parse(SourceFile.read(path)))
    checked = check_text(result.program, path.stem + ".al")
    assert checked.ok and not checked.diagnostics, checked.diagnostics
