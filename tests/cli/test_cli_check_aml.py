"""``robolang check`` on AML files in a real subprocess: exit codes, diagnostics, --ir, --json, --robot."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from tests.cli.conftest import Run

CLEAN = "-- the seed's motion\nMOVE(<1, 4>, <10, 20>);\nDMOVE(<1,3,6>, <1,2,5>);\n"
ERRORS = "MOVE(7, 1);\nx = widht;\n"
WARN_ONLY = "MOVE: SUBR(A);\nEND;\n"
SLIDE = "-- Abrir la mano 2,5 pulgadas\nMOVE(PINZA, 2,5);\n"
IMPLICIT = "lift = 2;\nMOVE(GRIPPER, lift);\n"


@pytest.fixture
def files(tmp_path: Path) -> dict[str, Path]:
    out = {}
    for name, text in (
        ("clean", CLEAN),
        ("errors", ERRORS),
        ("warn", WARN_ONLY),
        ("slide", SLIDE),
        ("implicit", IMPLICIT),
    ):
        path = tmp_path / f"{name}.aml"
        path.write_text(text, encoding="utf-8")
        out[name] = path
    return out


def test_a_clean_aml_file_exit_0(run_cli: Run, files: dict[str, Path]) -> None:
    proc = run_cli("check", str(files["clean"]))
    assert proc.stdout == ""
    assert proc.stderr == f"{files['clean']}: ok\n"


def test_warnings_only_exit_0(run_cli: Run, files: dict[str, Path]) -> None:
    path = files["warn"]
    proc = run_cli("check", str(path))
    assert proc.stderr.splitlines() == [
        f"{path}:1:1: warning[W601]: the SUBR 'MOVE' hides AML's built-in MOVE",
        "1 | MOVE: SUBR(A);",
        "  | ^^^^",
        "",
        f"{path}: ok, 1 warning",
    ]


def test_errors_exit_1_with_rendered_diagnostics(run_cli: Run, files: dict[str, Path]) -> None:
    path = files["errors"]
    proc = run_cli("check", str(path), expect=1)
    assert proc.stdout == ""
    assert proc.stderr.splitlines() == [
        f"{path}:1:6: error[E601]: the rs1 has joints 1 to 6, not 7",
        "1 | MOVE(7, 1);",
        "  |      ^",
        "  hint: the gripper is GRIPPER (or PINZA)",
        "",
        f"{path}:2:5: error[E202]: unknown name 'widht'",
        "2 | x = widht;",
        "  |     ^^^^^",
        "  hint: give it a value first: widht = …; (or widht: NEW …;)",
        "",
        f"{path}: 2 errors",
    ]


def test_the_seed_decimal_comma_as_written(run_cli: Run, files: dict[str, Path]) -> None:
    path = files["slide"]
    proc = run_cli("check", str(path), expect=1)
    assert proc.stderr.splitlines() == [
        f"{path}:2:13: error[E102]: '2,5' is not a number: decimals are written with a point",
        "2 | MOVE(PINZA, 2,5);",
        "  |             ^^^",
        "  hint: write 2.5",
        "",
        f"{path}: 1 error",
    ]


def test_ir_output(run_cli: Run, files: dict[str, Path]) -> None:
    path = files["clean"]
    proc = run_cli("check", "--ir", str(path))
    assert proc.stderr == f"{path}: ok\n"
    assert proc.stdout.splitlines() == [
        f"program (aml) from {path}",
        "  main",
        f"    move barm  @{path}:2:1",
        "      joints to j1=mul(10, inches), j4=mul(20, deg)",
        f"    move barm  @{path}:3:1",
        "      joints by j1=mul(1, inches), j3=mul(2, inches), j6=mul(5, deg)",
    ]


def test_robot_puma560_changes_the_units_in_the_ir(run_cli: Run, files: dict[str, Path]) -> None:
    path = files["clean"]
    proc = run_cli("check", "--ir", "--robot", "puma560", str(path))
    lines = [line.strip() for line in proc.stdout.splitlines()]
    assert "joints to j1=mul(10, deg), j4=mul(20, deg)" in lines
    assert "joints by j1=mul(1, deg), j3=mul(2, deg), j6=mul(5, deg)" in lines
    assert "inches" not in proc.stdout
    rs1 = run_cli("check", "--ir", "--robot", "rs1", str(path))
    assert "joints to j1=mul(10, inches), j4=mul(20, deg)" in rs1.stdout  # as the default (test_ir_output)


def test_robot_puma560_in_the_messages(run_cli: Run, files: dict[str, Path]) -> None:
    proc = run_cli("check", "--robot", "puma560", str(files["errors"]), expect=1)
    assert "error[E601]: the puma560 has joints 1 to 6, not 7" in proc.stderr


def test_the_gripper_stays_in_inches_on_the_puma(run_cli: Run, files: dict[str, Path]) -> None:
    proc = run_cli("check", "--ir", "--robot", "puma560", str(files["implicit"]))
    assert "move bhand to mul(lift, inches)" in proc.stdout


@pytest.mark.parametrize("robot", ["nope", "PUMA"])
def test_an_unknown_robot_exits_2_before_any_file_is_read(
    run_cli: Run, files: dict[str, Path], robot: str
) -> None:
    proc = run_cli(
        "check", "--robot", robot, str(files["clean"]), str(files["clean"].parent / "missing.aml"), expect=2
    )
    assert proc.stdout == ""
    assert proc.stderr.startswith("robolang: error: ")
    assert proc.stderr.count("\n") == 1
    assert f"unknown robot '{robot}'" in proc.stderr
    assert "puma560" in proc.stderr and "rs1" in proc.stderr  # it lists the known models
    assert ": ok" not in proc.stderr and "missing.aml" not in proc.stderr


def test_json_output(run_cli: Run, files: dict[str, Path]) -> None:
    proc = run_cli("check", "--json", str(files["errors"]), str(files["warn"]), str(files["clean"]), expect=1)
    assert proc.stderr == ""
    doc = json.loads(proc.stdout)
    assert [(d["severity"], d["code"], d["file"], d["line"], d["column"], d["end_column"]) for d in doc] == [
        ("error", "E601", str(files["errors"]), 1, 6, 7),
        ("error", "E202", str(files["errors"]), 2, 5, 10),
        ("warning", "W601", str(files["warn"]), 1, 1, 5),
    ]
    assert doc[0]["message"] == "the rs1 has joints 1 to 6, not 7"
    assert doc[0]["hint"] == "the gripper is GRIPPER (or PINZA)"
    assert doc[1]["notes"] == []


def test_json_notes(run_cli: Run, tmp_path: Path) -> None:
    path = tmp_path / "twice.aml"
    path.write_text("F: SUBR; END;\nF: SUBR; END;\n", encoding="utf-8")
    [d] = json.loads(run_cli("check", "--json", str(path), expect=1).stdout)
    assert (d["code"], d["line"], d["column"]) == ("E209", 2, 1)
    assert d["notes"] == [{"file": str(path), "line": 1, "column": 1, "message": "first here"}]


def test_json_of_a_clean_file_is_an_empty_list(run_cli: Run, files: dict[str, Path]) -> None:
    assert json.loads(run_cli("check", "--json", str(files["clean"])).stdout) == []


def test_ir_is_not_printed_for_a_program_with_errors(run_cli: Run, files: dict[str, Path]) -> None:
    proc = run_cli("check", "--ir", str(files["errors"]), expect=1)
    assert proc.stdout == ""


def test_strict(run_cli: Run, files: dict[str, Path]) -> None:
    path = files["implicit"]
    assert run_cli("check", str(path)).stderr == f"{path}: ok\n"
    proc = run_cli("check", "--strict", str(path), expect=1)
    assert proc.stderr.splitlines()[0] == f"{path}:1:1: error[E201]: 'lift' is not declared (--strict)"
    assert "  hint: declare it: lift: NEW value;" in proc.stderr.splitlines()


def test_dialect_aml_on_a_txt_file(run_cli: Run, tmp_path: Path) -> None:
    path = tmp_path / "program.txt"
    path.write_text(CLEAN, encoding="utf-8")
    proc = run_cli("check", "--dialect", "aml", "--ir", str(path))
    assert proc.stderr == f"{path}: ok\n"
    assert proc.stdout.splitlines()[0] == f"program (aml) from {path}"
    proc = run_cli("check", str(path), expect=2)
    assert "cannot tell the language from the extension" in proc.stderr


def test_dialect_overrides_the_aml_extension(run_cli: Run, files: dict[str, Path]) -> None:
    proc = run_cli("check", "--dialect", "al", str(files["clean"]), expect=1)
    assert "error[E" in proc.stderr  # AML's '--' comment is not AL


def test_the_extension_is_case_insensitive(run_cli: Run, tmp_path: Path) -> None:
    path = tmp_path / "SEED.AML"
    path.write_text(CLEAN, encoding="utf-8")
    assert run_cli("check", str(path)).stderr == f"{path}: ok\n"


def test_al_and_aml_files_in_one_command(run_cli: Run, files: dict[str, Path], tmp_path: Path) -> None:
    al = tmp_path / "frame.al"
    al.write_text("FRAME f;\nf ← FRAME(nilrot, VECTOR(1, 2, 3)*inches)\n", encoding="utf-8")
    proc = run_cli("check", "--ir", str(al), str(files["clean"]))
    assert f"program (al) from {al}" in proc.stdout
    assert f"program (aml) from {files['clean']}" in proc.stdout
    assert proc.stderr == f"{al}: ok\n{files['clean']}: ok\n"


def test_a_missing_aml_file_exit_2(run_cli: Run, tmp_path: Path) -> None:
    path = tmp_path / "missing.aml"
    proc = run_cli("check", str(path), expect=2)
    assert proc.stderr == f"robolang: error: cannot read {path}: no such file\n"


def test_checking_aml_does_not_import_the_simulation_stack(files: dict[str, Path]) -> None:
    probe = (
        "import sys, robolang.cli as c\n"
        f"code = c.main(['check', '--ir', '--robot', 'puma560', {str(files['clean'])!r}])\n"
        "print('MODULES', code, ' '.join(sorted(sys.modules)))\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, check=True, timeout=120
    )
    line = next(x for x in out.stdout.splitlines() if x.startswith("MODULES"))
    _, code, *modules = line.split()
    assert code == "0"
    assert "robolang.aml.check" in modules  # the probe really ran the AML checker
    heavy = [m for m in modules if m.split(".")[0] in ("pybullet", "pinocchio", "rerun")]
    assert not heavy
