"""``robolang run`` through a real subprocess: exit codes, output, --trace, --report, bad arguments."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.cli.conftest import Run
from tests.conftest import REPO

OK = 'BEGIN\n  MOVE barm TO ⊗ + 1*zhat*inches;\n  PRINT("up ", POS(barm));\nEND\n'
ABORT = 'BEGIN\n  PRINT("start");\n  ABORT("No hay agujero");\nEND\n'
UNREACHABLE = "BEGIN\n  MOVE barm TO FRAME(nilrot, VECTOR(100, 0, 0)*inches);\nEND\n"
CHECK_ERROR = "BEGIN\n  DISTANCE SCALAR d;\n  d ← 1*seconds;\nEND\n"
PROMPT = 'BEGIN\n  PROMPT("ready?");\n  PRINT("go");\nEND\n'
LOOP = "BEGIN\n  WHILE TRUE DO PAUSE 1*seconds;\nEND\n"


def write(tmp_path: Path, name: str, text: str) -> str:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return str(path)


def test_ok_run_prints_and_writes_the_report(run_cli: Run, tmp_path: Path) -> None:
    prog = write(tmp_path, "ok.al", OK)
    out = tmp_path / "report.json"
    proc = run_cli("run", prog, "--backend", "kinematic", "--report", str(out))
    assert proc.stdout.startswith("up (")
    assert proc.stderr.startswith(f"{prog}: ok (")
    doc = json.loads(out.read_text(encoding="utf-8"))
    assert doc["status"] == "ok" and doc["exit_code"] == 0 and doc["backend"] == "kinematic"
    assert doc["final"]["joint_units"] == ["deg"] * 6
    assert len(doc["final"]["joints"]) == 6 and len(doc["final"]["tool_frame"]) == 4
    assert doc["final"]["gripper_mm"] == pytest.approx(101.6)
    assert doc["sim_time_s"] > 0 and doc["statements_executed"] == 3
    assert [e["kind"] for e in doc["events"]] == ["print"]
    assert doc["events"][0]["line"] == 3
    # the tool went up one inch from the ready posture (211.22 mm)
    assert doc["final"]["tool_frame"][2][3] == pytest.approx(211.22 + 25.4, abs=0.01)


def test_abort_exits_3_with_the_message(run_cli: Run, tmp_path: Path) -> None:
    prog = write(tmp_path, "abort.al", ABORT)
    out = tmp_path / "r.json"
    proc = run_cli("run", prog, "--report", str(out), expect=3)
    assert proc.stdout == "start\n"
    assert f"{prog}: aborted at {prog}:3: No hay agujero" in proc.stderr
    doc = json.loads(out.read_text(encoding="utf-8"))
    assert doc["status"] == "aborted" and doc["message"] == "No hay agujero" and doc["exit_code"] == 3


def test_runtime_error_shows_file_line_caret_and_exits_3(run_cli: Run, tmp_path: Path) -> None:
    prog = write(tmp_path, "far.al", UNREACHABLE)
    out = tmp_path / "r.json"
    proc = run_cli("run", prog, "--report", str(out), expect=3)
    assert f"{prog}:2:16: error[E701]: cannot reach" in proc.stderr
    assert "2 |   MOVE barm TO FRAME(nilrot, VECTOR(100, 0, 0)*inches);" in proc.stderr
    assert "^^^^" in proc.stderr
    doc = json.loads(out.read_text(encoding="utf-8"))
    assert doc["status"] == "error" and doc["diagnostics"][0]["code"] == "E701"


def test_check_errors_exit_1_and_still_write_a_report(run_cli: Run, tmp_path: Path) -> None:
    prog = write(tmp_path, "bad.al", CHECK_ERROR)
    out = tmp_path / "r.json"
    proc = run_cli("run", prog, "--report", str(out), expect=1)
    assert "error[E30" in proc.stderr and "not run" in proc.stderr
    doc = json.loads(out.read_text(encoding="utf-8"))
    assert doc["status"] == "error" and doc["exit_code"] == 1 and doc["diagnostics"]


def test_trace_prints_every_statement_with_time_and_line(run_cli: Run, tmp_path: Path) -> None:
    prog = write(tmp_path, "ok.al", OK)
    proc = run_cli("run", prog, "--trace", "--backend", "kinematic")
    lines = proc.stdout.splitlines()
    assert lines[0].split() == ["0.000", "s", f"{prog}:2", "MOVE", "barm", "TO", "⊗", "+",
                                "1*zhat*inches;"]
    assert lines[1].split()[2] == f"{prog}:3" and float(lines[1].split()[0]) > 0


def test_prompt_needs_an_answer_headless(run_cli: Run, tmp_path: Path) -> None:
    prog = write(tmp_path, "prompt.al", PROMPT)
    proc = run_cli("run", prog, expect=3)
    assert "E712" in proc.stderr and "--answer" in proc.stderr
    proc = run_cli("run", prog, "--answer", "")
    assert proc.stdout == "ready?\ngo\n"


def test_max_sim_time_ends_an_endless_loop(run_cli: Run, tmp_path: Path) -> None:
    prog = write(tmp_path, "loop.al", LOOP)
    proc = run_cli("run", prog, "--max-sim-time", "20", "--backend", "kinematic", expect=3)
    assert "E711" in proc.stderr and "20 s of simulated time" in proc.stderr


def test_aml_runs_in_the_rs1_cell(run_cli: Run, tmp_path: Path) -> None:
    prog = write(tmp_path, "m.aml", "MOVE(<1,2,3>, <10, 12, 5>);\nPRINT(WHERE());\n")
    out = tmp_path / "r.json"
    proc = run_cli("run", prog, "--report", str(out), "--backend", "kinematic")
    assert proc.stdout == "<10, 12, 5, 0, 0, 0>\n"
    doc = json.loads(out.read_text(encoding="utf-8"))
    assert doc["cell"] == "rs1" and doc["final"]["joint_units"] == ["mm", "mm", "mm", "deg", "deg", "deg"]
    assert doc["final"]["joints"][:3] == pytest.approx([254.0, 304.8, 127.0])


def test_the_seed_bolt_program_runs(run_cli: Run) -> None:
    proc = run_cli("run", str(REPO / "programs" / "al" / "bolt_insertion.al"))
    assert ": ok (" in proc.stderr


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["run", "missing.al"], "no such file"),
        (["run", "x.txt"], "cannot tell the language"),
        (["run", "{ok}", "--cell", "nowhere"], "unknown cell"),
        (["run", "{ok}", "--without", "anvil"], "has no such body or hole"),
        (["run", "{ok}", "--save", "/nonexistent/run.rrd"], "the folder /nonexistent does not exist"),
        (["run", "{ok}", "--snapshot", "/nonexistent/end.png"], "the folder /nonexistent does not exist"),
        (["run", "{ok}", "--video", "run.mp4"], "--video writes a .gif file"),
        (["run", "{ok}", "--backend", "kinematic", "--snapshot", "x.png"], "use --backend bullet"),
        (["run", "{ok}", "--camera", "0", "0", "-5"], "the distance (mm) must be positive"),
        (["replay", "{ok}", "--report", "/nonexistent/r.json"], "the folder /nonexistent does not exist"),
        (["run", "{ok}", "--max-sim-time", "-3"], "must be a positive number"),
        (["run", "{ok}", "--robot", "pumaa"], "unknown robot"),
        (["run", "{ok}", "--backend", "physics"], "invalid choice"),
    ],
)
def test_bad_arguments_exit_2(run_cli: Run, tmp_path: Path, args: list[str], message: str) -> None:
    prog = write(tmp_path, "ok.al", OK)
    (tmp_path / "x.txt").write_text("x", encoding="utf-8")
    args = [a.replace("{ok}", prog) for a in args]
    args = [str(tmp_path / a) if a.endswith((".al", ".txt")) and "/" not in a else a for a in args]
    proc = run_cli(*args, expect=2)
    assert message in proc.stderr


def test_a_bad_cell_file_names_its_line(run_cli: Run, tmp_path: Path) -> None:
    prog = write(tmp_path, "ok.al", OK)
    cell = write(tmp_path, "cell.toml", 'name = "x"\n\n[[arm]]\nname = "barm"\nrobot = "pumaXL"\n')
    proc = run_cli("run", prog, "--cell", cell, expect=2)
    assert f"{cell}:3:" in proc.stderr and "unknown robot" in proc.stderr


def test_bullet_is_the_default_and_gui_falls_back_to_headless(run_cli: Run, tmp_path: Path) -> None:
    import os

    prog = write(tmp_path, "ok.al", OK)
    out = tmp_path / "r.json"
    env_display = os.environ.pop("DISPLAY", None)
    try:
        proc = run_cli("run", prog, "--gui", "--report", str(out))
    finally:
        if env_display is not None:
            os.environ["DISPLAY"] = env_display
    assert "no display here; running headless" in proc.stderr
    assert "pybullet build time" not in proc.stdout + proc.stderr
    doc = json.loads(out.read_text(encoding="utf-8"))
    assert doc["backend"] == "bullet" and doc["status"] == "ok"
    # PyBullet tracks the set-points closely: the tool went up one inch
    assert doc["final"]["tool_frame"][2][3] == pytest.approx(211.22 + 25.4, abs=0.5)


def test_without_removes_a_hole(run_cli: Run) -> None:
    proc = run_cli("run", str(REPO / "programs" / "al" / "tornillo.al"), "--cell", "tornillo",
                   "--without", "bloque.hole", expect=3)
    assert "No hay agujero" in proc.stderr


@pytest.mark.parametrize(("sig", "code"), [("SIGTERM", 143), ("SIGINT", 130)])
def test_a_signal_ends_the_run_and_still_writes_the_report(tmp_path: Path, sig: str, code: int) -> None:
    import signal
    import subprocess
    import sys
    import time

    prog = write(tmp_path, "long.al", "BEGIN\n  PRINT(\"start\");\n  PAUSE 1000*seconds;\nEND\n")
    out = tmp_path / "r.json"
    from tests.helpers import default_sigint

    proc = subprocess.Popen([sys.executable, "-m", "robolang", "run", prog, "--report", str(out)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=default_sigint)
    assert proc.stdout is not None
    assert proc.stdout.readline() == "start\n"  # it is running
    time.sleep(0.5)
    proc.send_signal(getattr(signal, sig))
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == code, err
    assert "Traceback" not in err and f"interrupted by signal {code - 128}" in err
    doc = json.loads(out.read_text(encoding="utf-8"))
    assert doc["status"] == "interrupted" and doc["exit_code"] == code and doc["sim_time_s"] > 0
