"""The wheel carries the top-level grammars/ as robolang/grammars/, and they resolve there."""

import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from tests.conftest import REPO


@pytest.mark.slow
def test_wheel_ships_grammars_and_models(tmp_path: Path) -> None:
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
         "-w", str(tmp_path), str(REPO)],
        check=True, capture_output=True, text=True, timeout=300,
    )
    (wheel,) = tmp_path.glob("robolang-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    grammars = sorted(p.name for p in (REPO / "grammars").glob("*.lark"))
    assert grammars, "the repository has grammars"
    for g in grammars:
        assert f"robolang/grammars/{g}" in names
    assert "robolang/kinematics/models/puma560.toml" in names
    assert "robolang/py.typed" in names
    # the parse tables of the fast path ship too (robolang.checking.lalr)
    assert {"robolang/grammar_tables/al.json", "robolang/grammar_tables/aml.json"} <= names
    # installed from the wheel (unpacked as site-packages would hold it), the resolver
    # finds the packaged copy, not the repository's
    site = tmp_path / "site"
    zipfile.ZipFile(wheel).extractall(site)
    probe = ("import robolang.resources as r; print(r.grammar_path('common'));"
             "print(r.models_dir())")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         check=True, cwd=tmp_path, env={"PYTHONPATH": str(site)})
    grammar, models = out.stdout.split()
    assert Path(grammar) == site / "robolang" / "grammars" / "common.lark"
    assert Path(models) == site / "robolang" / "kinematics" / "models"
    # and both front ends parse with the packaged grammars (al.lark and aml.lark %import common)
    probe = ("import robolang, robolang.al as al, robolang.aml as aml;"
             "from robolang.checking.lalr import shipped_tables;"
             "print(robolang.__file__);"
             "print(al.check_text('x ← 2*inches').ok, aml.check_text('MOVE(<1, 4>, <10, 20>);').ok,"
             " shipped_tables('al') is not None and shipped_tables('aml') is not None)")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         check=True, cwd=tmp_path, env={"PYTHONPATH": str(site)})
    package, verdicts = out.stdout.splitlines()
    assert Path(package).is_relative_to(site)
    assert verdicts == "True True True"


def test_source_checkout_resolves_top_level_grammars() -> None:
    from robolang.resources import grammar_path, grammars_dir

    assert grammars_dir() == REPO / "grammars"
    assert grammar_path("common").read_text(encoding="utf-8").startswith("//")
