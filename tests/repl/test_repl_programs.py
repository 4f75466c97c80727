"""Golden tests of the REPL scripts in programs/repl/: their whole output, and what they write runs."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import REPO
from tests.helpers import assert_matches_golden

SCRIPTS = sorted((REPO / "programs" / "repl").glob("*.repl"))
GOLDEN = Path(__file__).parent / "golden"


def test_there_are_scripts() -> None:
    assert {p.name for p in SCRIPTS} >= {"teach_and_replay.repl", "frames_and_save.repl", "aml_session.repl"}


@pytest.mark.parametrize("script", SCRIPTS, ids=[p.name for p in SCRIPTS])
def test_repl_script_output_matches_golden(script: Path, tmp_path: Path) -> None:
    shutil.copy(script, tmp_path / script.name)
    proc = subprocess.run([sys.executable, "-m", "robolang", "repl", "--backend", "kinematic", script.name],
                          capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert proc.stderr == ""
    assert_matches_golden(proc.stdout, GOLDEN / f"{script.stem}.out")
    for written in sorted(tmp_path.glob("*.al")) + sorted(tmp_path.glob("*.aml")):
        if written.name.startswith("box_and_lid"):  # a REQUIRE file: it declares and assigns only
            checked = subprocess.run([sys.executable, "-m", "robolang", "check", written.name],
                                     capture_output=True, text=True, timeout=120, cwd=tmp_path)
            assert checked.returncode == 0, checked.stdout + checked.stderr
            continue
        cell = "rs1" if written.suffix == ".aml" else "default"
        argv = ["run", "--backend", "kinematic", "--cell", cell, written.name]
        run = subprocess.run([sys.executable, "-m", "robolang", *argv], capture_output=True, text=True,
                             timeout=120, cwd=tmp_path)
        assert run.returncode == 0, run.stdout + run.stderr
