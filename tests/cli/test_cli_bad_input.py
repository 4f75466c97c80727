"""Bad input found by fuzzing, through the real CLI: each ends in a message and a documented exit code."""

from __future__ import annotations

import json
import os
import stat
import subprocess
import sys
import tracemalloc
from pathlib import Path

import pytest

from tests.cli.conftest import Run
from tests.conftest import REPO

TRANSFER = str(REPO / "programs" / "al" / "transfer.al")


def strict_json(text: str) -> object:
    """``json.loads`` that rejects NaN and Infinity, as strict (RFC 8259) readers do."""
    def reject(token: str) -> object:
        raise ValueError(f"not strict JSON: {token}")

    return json.loads(text, parse_constant=reject)


def write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


# ---- files that are not program files --------------------------------------------------------

def test_a_device_is_not_read_as_a_program(run_cli: Run) -> None:
    proc = run_cli("check", "/dev/zero", "--dialect", "al", expect=2)
    assert "cannot read /dev/zero: it is not a regular file" in proc.stderr


def test_a_fifo_does_not_block(run_cli: Run, tmp_path: Path) -> None:
    fifo = tmp_path / "pipe.al"
    os.mkfifo(fifo)
    proc = run_cli("check", str(fifo), expect=2)  # run_cli's timeout would catch a hang
    assert "it is not a regular file" in proc.stderr


def test_a_fifo_as_a_required_file_is_a_diagnostic(run_cli: Run, tmp_path: Path) -> None:
    os.mkfifo(tmp_path / "pipe.al")
    prog = write(tmp_path, "main.al", 'REQUIRE "pipe.al";\nx ← 1;\n')
    proc = run_cli("check", str(prog), expect=1)
    assert "error[E505]: cannot read the REQUIRE'd file 'pipe.al': it is not a regular file" in proc.stderr


def test_a_required_name_with_a_nul_byte(run_cli: Run, tmp_path: Path) -> None:
    prog = tmp_path / "nul.al"
    prog.write_bytes(b'REQUIRE "a\x00b";\nx <- 1;\n')
    proc = run_cli("check", str(prog), expect=1)
    assert "nul.al:1:1: error[E504]" in proc.stderr and "control characters" in proc.stderr


def test_a_file_too_large_is_refused(run_cli: Run, tmp_path: Path) -> None:
    from robolang.source import MAX_SOURCE_BYTES

    big = tmp_path / "big.al"
    with big.open("wb") as f:
        f.truncate(MAX_SOURCE_BYTES + 1)  # sparse: no disk used
    proc = run_cli("check", str(big), expect=2)
    assert "larger than 16 MiB" in proc.stderr


# ---- programs that overflow ----------------------------------------------------------------

@pytest.mark.parametrize(("name", "text"), [("big.al", "x ← 1e999;\n"), ("big.aml", "x = 1e999;\n")])
def test_a_literal_too_large_for_a_float(run_cli: Run, tmp_path: Path, name: str, text: str) -> None:
    prog = write(tmp_path, name, text)
    proc = run_cli("check", str(prog), expect=1)
    assert f"{name}:1:5: error[E106]: the number 1e999 is too large" in proc.stderr
    assert "^^^^^" in proc.stderr


@pytest.mark.parametrize(("name", "text"), [
    ("if.al", "x ← 0;\n" + "IF x = 0 THEN " * 5000 + "x ← 1;\n"),
    ("if.aml", "x = 0;\n" + "IF x EQ 0 THEN " * 5000 + "x = 1;\n"),
    ("paren.al", "x ← " + "(" * 5000 + "1" + ")" * 5000 + ";\n"),
    ("neg.aml", "x = " + "- " * 20000 + "1;\n"),
])
def test_deep_nesting_is_a_diagnostic(run_cli: Run, tmp_path: Path, name: str, text: str) -> None:
    prog = write(tmp_path, name, text)
    proc = run_cli("check", str(prog), expect=1)
    assert "error[E190]: the program is nested too deeply to check" in proc.stderr


def test_a_40_kb_name_checks_in_bounded_memory() -> None:
    """The typo index kept every one-character deletion: 1.6 GB for one 40 KB name."""
    from robolang.al import check_text

    name = "a" * 40_000
    text = f"{name} ← 1;\n{name[:-1]}b ← 2;\n{name}c ← 3;\n"
    tracemalloc.start()
    checked = check_text(text, "long.al")
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert peak < 50_000_000, f"{peak / 1e6:.0f} MB"
    # the typo check still works for long names: one substitution, one insertion
    assert [d.code for d in checked.diagnostics] == ["W202", "W202"]


def test_a_long_line_is_shown_round_the_caret(run_cli: Run, tmp_path: Path) -> None:
    prog = write(tmp_path, "wide.al", "x ← 1" + " + 1" * 2000 + " + 1*seconds;\n")
    proc = run_cli("check", str(prog), expect=1)
    excerpt = [line for line in proc.stderr.splitlines() if line.startswith("1 | ")]
    assert excerpt and all(len(line) < 200 and "…" in line for line in excerpt)


# ---- exit codes ------------------------------------------------------------------------------

def test_a_closed_pipe_keeps_the_exit_code(tmp_path: Path) -> None:
    """``robolang check bad.al 2>&1 | head -1``: the reader goes away, the check still exits 1."""
    prog = write(tmp_path, "bad.al", "x ← ;\n" * 3000)  # far more than a pipe's buffer of errors
    proc = subprocess.Popen([sys.executable, "-m", "robolang", "check", str(prog)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    assert proc.stderr is not None
    assert proc.stderr.read(100)  # read a little, then close the pipe like head -1
    proc.stderr.close()
    assert proc.wait(timeout=120) == 1


def test_an_unwritable_report_is_refused_before_the_run(run_cli: Run) -> None:
    proc = run_cli("run", TRANSFER, "--backend", "kinematic", "--report", "/proc/robolang.json", expect=2)
    assert "--report /proc/robolang.json: cannot write there" in proc.stderr
    assert "simulated" not in proc.stderr  # it did not run


@pytest.mark.parametrize("option", ["--trajectory", "--save"])
def test_an_unwritable_output_is_refused_before_the_run(run_cli: Run, option: str) -> None:
    suffix = {"--trajectory": ".csv", "--save": ".rrd"}[option]
    proc = run_cli("run", TRANSFER, "--backend", "kinematic", option, f"/proc/x{suffix}", expect=2)
    assert f"{option} /proc/x{suffix}: cannot write there" in proc.stderr


def test_a_full_disk_is_exit_74_with_the_file_named(run_cli: Run, tmp_path: Path) -> None:
    """The run happens, the report cannot be written (no space left): exit 74, not 0."""
    report = tmp_path / "r.json"
    report.symlink_to("/dev/full")  # writes to /dev/full fail with ENOSPC
    proc = run_cli("run", TRANSFER, "--backend", "kinematic", "--report", str(report), expect=74)
    assert "transfer.al: ok" in proc.stderr
    assert f"robolang: error: cannot write --report {report}: No space left on device" in proc.stderr


def test_model_obj_into_a_full_disk(run_cli: Run, tmp_path: Path) -> None:
    folder = tmp_path / "objs"
    folder.mkdir()
    (folder / "Bloque1.obj").symlink_to("/dev/full")
    proc = run_cli("model", str(REPO / "programs" / "gdp" / "bloques.gdp"), "--obj", str(folder), expect=74)
    assert "cannot write" in proc.stderr and "No space left on device" in proc.stderr


# ---- the report is written on every path ---------------------------------------------------

@pytest.mark.parametrize(("case", "code", "message"), [
    ("missing", 2, "no such file"),
    ("not-utf8", 2, "not UTF-8 text"),
    ("bad-cell", 2, "unknown cell 'no_such_cell'"),
    ("check-error", 1, "1 error(s) before running"),
])
def test_the_report_is_written_when_the_run_does_not_start(
    run_cli: Run, tmp_path: Path, case: str, code: int, message: str
) -> None:
    prog = tmp_path / "p.al"
    cell = "default"
    if case == "not-utf8":
        prog.write_bytes(b"\xff\xfe x")
    elif case == "bad-cell":
        prog.write_text("x ← 1;\n", encoding="utf-8")
        cell = "no_such_cell"
    elif case == "check-error":
        prog.write_text("DISTANCE SCALAR d;\nd ← 1*seconds;\n", encoding="utf-8")
    out = tmp_path / "r.json"
    run_cli("run", str(prog), "--backend", "kinematic", "--cell", cell, "--report", str(out), expect=code)
    doc = strict_json(out.read_text(encoding="utf-8"))
    assert isinstance(doc, dict)
    assert doc["status"] == "error" and doc["exit_code"] == code and message in doc["message"]
    assert doc["sim_time_s"] == 0.0 and doc["program"] == str(prog)


@pytest.mark.parametrize(("signum", "code"), [(15, 143), (2, 130)])
def test_a_signal_during_world_set_up_still_writes_the_report(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str],
    signum: int, code: int,
) -> None:
    """A signal while the backend is being built, before the executor exists.

    SIGTERM's handler raises Interrupted and SIGINT KeyboardInterrupt wherever the run is; the
    test raises them where a signal would (deterministic, unlike timing a real one).
    """
    from robolang import cli
    from robolang.runtime import run
    from robolang.runtime.errors import Interrupted

    def interrupted(*_args: object, **_kw: object) -> object:
        raise Interrupted(signum) if signum == 15 else KeyboardInterrupt

    monkeypatch.setattr(run, "make_backend", interrupted)  # robolang.runtime.run's, which execute() calls
    out = tmp_path / "r.json"
    assert cli.main(["run", TRANSFER, "--backend", "kinematic", "--report", str(out)]) == code
    doc = strict_json(out.read_text(encoding="utf-8"))
    assert isinstance(doc, dict)
    assert doc["status"] == "interrupted" and doc["exit_code"] == code
    assert "interrupted by SIG" in capsys.readouterr().err


def test_a_task_run_leaves_no_temporary_folder(tmp_path: Path) -> None:
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    env = {**os.environ, "TMPDIR": str(tmp)}
    task = str(REPO / "programs" / "task" / "bloques.task")
    proc = subprocess.run([sys.executable, "-m", "robolang", "run", task],
                          capture_output=True, text=True, env=env, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert "3 of 3 task relations hold" in proc.stderr
    assert sorted(p.name for p in tmp.iterdir() if p.name.startswith("robolang-")) == []


def test_a_killed_bullet_run_leaves_no_temporary_folder(tmp_path: Path) -> None:
    import signal

    tmp = tmp_path / "tmp"
    tmp.mkdir()
    prog = write(tmp_path, "long.al", 'BEGIN\n  PRINT("start");\n  PAUSE 1000*seconds;\nEND\n')
    env = {**os.environ, "TMPDIR": str(tmp)}
    cmd = [sys.executable, "-m", "robolang", "run", str(prog), "--save", str(tmp_path / "r.rrd")]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    assert proc.stdout is not None
    assert proc.stdout.readline() == "start\n"  # the world is built and the program runs
    proc.send_signal(signal.SIGTERM)
    proc.communicate(timeout=120)
    assert proc.returncode == 143
    assert sorted(p.name for p in tmp.iterdir() if p.name.startswith("robolang-")) == []


# ---- the parse tables' cache -------------------------------------------------------------

def test_the_parse_table_cache_is_private(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Lark's default cache is a pickle at a predictable path in the shared temp folder."""
    import lark

    from robolang import frontend

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    seen: dict[str, object] = {}
    real_open = lark.Lark.open

    def spy(*args: object, **kw: object) -> object:
        seen.update(kw)
        return real_open(*args, **kw)  # type: ignore[arg-type]

    monkeypatch.setattr(frontend.Lark, "open", spy)
    frontend.load_grammar("task", frozenset(), ("start",))
    cache = Path(str(seen["cache"]))
    assert cache.parent == tmp_path / "cache" / "robolang" and cache.is_file()
    assert stat.S_IMODE(cache.parent.stat().st_mode) == 0o700


def test_an_unsafe_cache_is_not_read(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from robolang import resources

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    folder = resources.private_cache_dir()
    assert folder is not None
    planted = folder / "al.cache"
    planted.write_bytes(b"not a table")
    planted.chmod(0o666)  # anyone could have written it
    assert resources.private_cache_file("al.cache") is None
    assert resources.private_cache_file("fresh.cache") == folder / "fresh.cache"
    folder.chmod(0o777)  # a folder others can write is no place for it either
    assert resources.private_cache_dir() is None
    assert resources.private_cache_file("fresh.cache") is None


def test_arguments_that_do_not_parse_still_write_the_report(run_cli: Run, tmp_path: Path) -> None:
    out = tmp_path / "r.json"
    proc = run_cli("run", TRANSFER, "--backend", "kinematic", "--report", str(out), "--max-sim-time", "-inf",
                   expect=2)
    assert "argument --max-sim-time: expected one argument" in proc.stderr
    doc = strict_json(out.read_text(encoding="utf-8"))
    assert isinstance(doc, dict)
    assert doc["status"] == "error" and doc["exit_code"] == 2 and doc["program"] == TRANSFER
    assert doc["backend"] == "kinematic" and "--max-sim-time" in doc["message"]


def test_replay_of_a_folder_is_bad_input_with_its_report(run_cli: Run, tmp_path: Path) -> None:
    out = tmp_path / "r.json"
    proc = run_cli("replay", str(tmp_path), "--backend", "kinematic", "--report", str(out), expect=2)
    assert "it is a folder" in proc.stderr
    doc = strict_json(out.read_text(encoding="utf-8"))
    assert isinstance(doc, dict) and doc["status"] == "error" and "it is a folder" in doc["message"]


@pytest.mark.parametrize(("option", "name"), [("--trajectory", "t.csv"), ("--save", "r.rrd")])
def test_a_recording_on_a_full_disk_is_exit_74(run_cli: Run, tmp_path: Path, option: str, name: str) -> None:
    out = tmp_path / name
    out.symlink_to("/dev/full")
    report = tmp_path / "r.json"
    proc = run_cli("run", TRANSFER, "--backend", "kinematic", option, str(out), "--report", str(report),
                   expect=74)
    assert f"cannot write {out}" in proc.stderr and "No space left on device" in proc.stderr
    doc = strict_json(report.read_text(encoding="utf-8"))
    assert isinstance(doc, dict) and doc["exit_code"] == 74 and str(out) in doc["message"]
