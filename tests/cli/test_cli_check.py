"""``robolang check`` through a real subprocess: exit codes, rendered diagnostics, --json, --ir, --strict."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from tests.cli.conftest import Run

WARN_ONLY = "MOVE barm TO bpark;\nWITH DURATION = 2*seconds\n"
ERROR = "DISTANCE SCALAR d;\nd ← 2*inches + 3*deg\n"
CLEAN = "FRAME f;\nf ← FRAME(nilrot, VECTOR(1, 2, 3)*inches);\nMOVE barm TO f WITH DURATION = 2*seconds\n"
IMPLICIT = "lift ← 2*inches;\nOPEN bhand TO lift\n"


@pytest.fixture
def files(tmp_path: Path) -> dict[str, Path]:
    out = {}
    for name, text in (("warn", WARN_ONLY), ("error", ERROR), ("clean", CLEAN), ("implicit", IMPLICIT)):
        path = tmp_path / f"{name}.al"
        path.write_text(text, encoding="utf-8")
        out[name] = path
    return out


def test_clean_file_exit_0(run_cli: Run, files: dict[str, Path]) -> None:
    proc = run_cli("check", str(files["clean"]))
    assert proc.stdout == ""
    assert proc.stderr == f"{files['clean']}: ok\n"  # the one-line summary goes to stderr


def test_warnings_only_exit_0(run_cli: Run, files: dict[str, Path]) -> None:
    path = files["warn"]
    proc = run_cli("check", str(path))
    assert proc.stdout == ""
    lines = proc.stderr.splitlines()
    assert lines[-1] == f"{path}: ok, 1 warning"
    assert (
        lines[0] == f"{path}:1:19: warning[W101]: ';' before WITH continues the statement (the seed's layout)"
    )
    assert lines[1:3] == ["1 | MOVE barm TO bpark;", "  |                   ^"]


def test_errors_exit_1_with_the_rendered_diagnostic(run_cli: Run, files: dict[str, Path]) -> None:
    path = files["error"]
    proc = run_cli("check", str(path), expect=1)
    assert proc.stderr.splitlines()[-1] == f"{path}: 1 error"
    assert proc.stderr.splitlines()[:3] == [
        f"{path}:2:14: error[E301]: cannot add a distance and an angle",
        "2 | d ← 2*inches + 3*deg",
        "  |              ^",
    ]


def test_a_syntax_error_exit_1(run_cli: Run, tmp_path: Path) -> None:
    path = tmp_path / "seed.al"
    path.write_text("{Abrir la mano}\nOPEN bhand TO 2,5 * pulgadas;\n", encoding="utf-8")
    proc = run_cli("check", str(path), expect=1)
    assert proc.stderr.splitlines() == [
        f"{path}:2:15: error[E102]: '2,5' is not a number: decimals are written with a point",
        "2 | OPEN bhand TO 2,5 * pulgadas;",
        "  |               ^^^",
        "  hint: write 2.5",
        "",
        f"{path}: 1 error",
    ]


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda d: ["check", str(d / "missing.al")], "no such file"),
        (lambda d: ["check", str(d)], "folder"),
        (lambda d: ["check", str(d / "dir.al")], "it is a folder"),
        (lambda d: ["check", str(d / "notes.txt")], "cannot tell the language from the extension"),
        (lambda d: ["check", "--bogus", str(d / "clean.al")], "unrecognized arguments: --bogus"),
        (lambda d: ["check"], "the following arguments are required: FILE"),
        (lambda d: ["check", str(d / "latin1.al")], "cannot read"),
    ],
    ids=["missing", "folder", "folder.al", "extension", "flag", "no-file", "not-utf8"],
)
def test_usage_errors_exit_2(run_cli: Run, files: dict[str, Path], make, message: str) -> None:  # type: ignore[no-untyped-def]
    folder = files["clean"].parent
    (folder / "dir.al").mkdir()
    (folder / "notes.txt").write_text(CLEAN, encoding="utf-8")
    (folder / "latin1.al").write_bytes('PRINT("año")'.encode("latin-1"))
    proc = run_cli(*make(folder), expect=2)
    assert proc.stderr.startswith("robolang: error: ")
    assert proc.stderr.count("\n") == 1
    assert message in proc.stderr


def test_dialect_flag_overrides_the_extension(run_cli: Run, tmp_path: Path) -> None:
    path = tmp_path / "program.txt"
    path.write_text(CLEAN, encoding="utf-8")
    assert run_cli("check", "--dialect", "al", str(path)).stderr == f"{path}: ok\n"


def test_json_output(run_cli: Run, files: dict[str, Path]) -> None:
    proc = run_cli("check", "--json", str(files["error"]), str(files["warn"]), str(files["clean"]), expect=1)
    assert proc.stderr == ""
    doc = json.loads(proc.stdout)
    assert [(d["severity"], d["code"], d["file"], d["line"], d["column"]) for d in doc] == [
        ("error", "E301", str(files["error"]), 2, 14),
        ("warning", "W101", str(files["warn"]), 1, 19),
    ]
    first = doc[0]
    assert first["message"] == "cannot add a distance and an angle"
    assert (first["end_line"], first["end_column"], first["notes"], first["hint"]) == (2, 15, [], None)
    assert doc[1]["hint"].startswith("drop this ';'")


def test_json_notes(run_cli: Run, tmp_path: Path) -> None:
    path = tmp_path / "notes.al"
    path.write_text("DISTANCE SCALAR d;\nd ← 3*deg\n", encoding="utf-8")
    [d] = json.loads(run_cli("check", "--json", str(path), expect=1).stdout)
    assert d["notes"] == [{"file": str(path), "line": 1, "column": 17, "message": "'d' declared here"}]


def test_json_of_a_clean_file_is_an_empty_list(run_cli: Run, files: dict[str, Path]) -> None:
    proc = run_cli("check", "--json", str(files["clean"]))
    assert json.loads(proc.stdout) == []


def test_ir_output(run_cli: Run, files: dict[str, Path]) -> None:
    path = files["clean"]
    proc = run_cli("check", "--ir", str(path))
    assert proc.stderr == f"{path}: ok\n"  # the summary still goes to stderr (docs/pages/cli.md)
    lines = proc.stdout.splitlines()
    assert lines[0] == f"program (al) from {path}"
    assert "  main" in lines
    stripped = [line.strip() for line in lines]
    assert any(re.fullmatch(rf"declare f#\d+: FRAME  @{re.escape(str(path))}:1:1", s) for s in stripped)
    assert f"move barm  @{path}:3:1" in stripped
    assert "to f" in stripped
    assert "duration exactly mul(2, seconds)" in stripped


def test_ir_is_not_printed_for_a_program_with_errors(run_cli: Run, files: dict[str, Path]) -> None:
    proc = run_cli("check", "--ir", str(files["error"]), expect=1)
    assert "program (al)" not in proc.stdout
    assert "error[E301]" in proc.stderr


def test_strict(run_cli: Run, files: dict[str, Path]) -> None:
    path = files["implicit"]
    assert run_cli("check", str(path)).stderr == f"{path}: ok\n"
    proc = run_cli("check", "--strict", str(path), expect=1)
    assert proc.stderr.splitlines()[0] == (
        f"{path}:1:1: error[E201]: 'lift' is not declared (--strict forbids declaring by assignment)"
    )
    assert "  hint: declare it first, e.g. DISTANCE SCALAR lift" in proc.stderr.splitlines()


@pytest.mark.parametrize(
    ("names", "code"),
    [
        (["clean", "warn"], 0),
        (["clean", "error", "warn"], 1),
        (["error", "missing"], 2),
        (["missing", "error"], 2),
        (["warn", "missing", "clean"], 2),
    ],
)
def test_several_files_worst_exit_code_wins(
    run_cli: Run, files: dict[str, Path], names: list[str], code: int
) -> None:
    paths = [str(files[n]) if n in files else str(files["clean"].parent / f"{n}.al") for n in names]
    proc = run_cli("check", *paths, expect=code)
    for name, path in zip(names, paths, strict=True):
        if name == "missing":
            assert f"robolang: error: cannot read {path}: no such file" in proc.stderr
        else:
            assert f"\n{path}: " in "\n" + proc.stderr  # every readable file is still checked


def test_check_does_not_import_the_simulation_stack(files: dict[str, Path]) -> None:
    probe = (
        "import sys, robolang.cli as c\n"
        f"code = c.main(['check', '--ir', {str(files['clean'])!r}])\n"
        "print('MODULES', code, ' '.join(sorted(sys.modules)))\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, check=True, timeout=120
    )
    line = next(x for x in out.stdout.splitlines() if x.startswith("MODULES"))
    _, code, *modules = line.split()
    assert code == "0"
    assert "robolang.al.check" in modules  # the probe really ran the checker
    heavy = [m for m in modules if m.split(".")[0] in ("pybullet", "pinocchio", "rerun")]
    assert not heavy


def test_a_file_with_an_unknown_extension_does_not_hide_the_others(
    run_cli: Run, files: dict[str, Path]
) -> None:
    notes = files["clean"].parent / "notes.txt"
    notes.write_text(CLEAN, encoding="utf-8")
    proc = run_cli("check", str(files["clean"]), str(notes), str(files["error"]), expect=2)
    assert f"robolang: error: {notes}: cannot tell the language from the extension" in proc.stderr
    # Either the arguments are all validated before any file is checked, or every readable file
    # is checked (as for a missing file); checking the files before the bad one only is neither.
    checked_first = f"{files['clean']}: ok" in proc.stderr
    checked_last = "error[E301]" in proc.stderr
    assert checked_first == checked_last, proc.stderr


def test_allow_outside(run_cli: Run, tmp_path: Path) -> None:
    (tmp_path / "world.al").write_text("DISTANCE SCALAR width;\nwidth ← 2*inches\n", encoding="utf-8")
    main = tmp_path / "prog" / "main.al"
    main.parent.mkdir()
    main.write_text('REQUIRE "../world.al";\nOPEN bhand TO width\n', encoding="utf-8")
    proc = run_cli("check", str(main), expect=1)
    assert "error[E501]" in proc.stderr and "--allow-outside" in proc.stderr
    assert run_cli("check", "--allow-outside", str(main)).stderr == f"{main}: ok\n"
