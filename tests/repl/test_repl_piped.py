"""``robolang repl`` with piped input and script files, through a real subprocess."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path


def _repl(*args: str, stdin: str = "", cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    proc = subprocess.run([sys.executable, "-m", "robolang", "repl", *args], input=stdin,
                          capture_output=True, text=True, timeout=120, cwd=cwd)
    assert "Traceback" not in proc.stdout + proc.stderr
    return proc


def test_statements_and_meta_commands_run_in_order(tmp_path: Path) -> None:
    script = (
        "FRAME a;\n"
        "a ← barm;\n"
        "MOVE barm TO a*TRANS(nilrot, VECTOR(0, 0, 25)*mm)\n"
        "  WITH DURATION = 1*seconds;\n"  # a clause on the next line continues the MOVE
        "PRINT(POS(a) - POS(barm));\n"
        ":jog 1 5\n"
        "HERE p\n"
        ":teach save taught.al\n"
        ":save session.al\n"
    )
    proc = _repl("--backend", "kinematic", stdin=script, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr + proc.stdout
    lines = proc.stdout.splitlines()
    assert lines[0] == "(0, 0, 25) mm"
    assert lines[1].startswith("J1 5.0°")
    assert "MOVE barm TO p;" in (tmp_path / "taught.al").read_text(encoding="utf-8")
    assert "FRAME a, p;" in (tmp_path / "session.al").read_text(encoding="utf-8")
    rerun = subprocess.run([sys.executable, "-m", "robolang", "run", "--backend", "kinematic", "taught.al"],
                           capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert rerun.returncode == 0, rerun.stderr


def test_a_check_error_stops_the_script_with_exit_1_and_points_into_it() -> None:
    proc = _repl("--backend", "kinematic", stdin='PRINT("one");\n\nPRINT(nosuch);\nPRINT("never");\n')
    assert proc.returncode == 1
    assert proc.stdout.splitlines()[0] == "one"
    assert "<stdin>:3:7: error[E202]: unknown name 'nosuch'" in proc.stdout
    assert "3 | PRINT(nosuch);" in proc.stdout
    assert "never" not in proc.stdout


def test_a_runtime_error_exits_3_and_abort_too() -> None:
    far = _repl("--backend", "kinematic", stdin="MOVE barm TO FRAME(nilrot, VECTOR(5000, 0, 0)*mm);\n")
    assert far.returncode == 3 and "error[E7" in far.stdout
    aborted = _repl("--backend", "kinematic", stdin='ABORT("enough");\nPRINT(1);\n')
    assert aborted.returncode == 3 and "aborted: enough" in aborted.stdout


def test_a_bad_meta_command_exits_2_with_a_message() -> None:
    proc = _repl("--backend", "kinematic", stdin=":jog 2 -500\n")
    assert proc.returncode == 2
    assert "error: joint 2 would reach" in proc.stdout and "its range is" in proc.stdout
    assert _repl("--backend", "kinematic", stdin=":frobnicate\n").returncode == 2
    missing = _repl("--backend", "kinematic", stdin=":load nowhere.al\n")
    assert missing.returncode == 2 and "no such file" in missing.stdout


def test_quit_ends_the_script_early() -> None:
    proc = _repl("--backend", "kinematic", stdin='PRINT("a");\n:quit\nPRINT("b");\n')
    assert proc.returncode == 0 and proc.stdout.split() == ["a"]


def test_script_argument_and_aml_dialect(tmp_path: Path) -> None:
    script = tmp_path / "s.repl"
    script.write_text("x: NEW 2;\nPRINT(x * 21);\n:where\n", encoding="utf-8")
    proc = _repl("--dialect", "aml", "--backend", "kinematic", str(script))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert proc.stdout.splitlines()[0] == "42"
    assert "barm: rs1" in proc.stdout


def test_load_runs_a_program_into_the_session(tmp_path: Path) -> None:
    (tmp_path / "lib.al").write_text("FRAME home; home ← barm;\nPROCEDURE hi; PRINT(\"hi\");\n",
                                     encoding="utf-8")
    proc = _repl("--backend", "kinematic", stdin=":load lib.al\nhi;\nPRINT(POS(home));\n:vars\n",
                 cwd=tmp_path)
    assert proc.returncode == 0, proc.stdout
    assert proc.stdout.splitlines()[0] == "hi"
    assert "home" in proc.stdout and "PROCEDURE" in proc.stdout


def test_record_on_the_command_line_is_closed_at_the_end(tmp_path: Path) -> None:
    from robolang.recording.reader import read

    out = tmp_path / "session.rrd"
    proc = _repl("--backend", "kinematic", "--record", str(out),
                 stdin="MOVE barm TO barm*TRANS(nilrot, VECTOR(0, 0, 25)*mm);\n")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    t, _ = read(out).series("/series/barm/q_actual")
    assert t[-1] > 0.1


def test_bad_arguments_exit_2() -> None:
    assert _repl("--pace", "-1", stdin="").returncode == 2
    missing = _repl("no_such_script.repl")
    assert missing.returncode == 2 and "cannot read no_such_script.repl" in missing.stderr
    assert _repl("--cell", "no_such_cell", stdin="").returncode == 2
    assert _repl("--dialect", "cobol", stdin="").returncode == 2
