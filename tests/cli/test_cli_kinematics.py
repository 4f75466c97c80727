import json
from pathlib import Path

import numpy as np
import pytest

import robolang
from tests.cli.conftest import Run


def test_robots_lists_every_model(run_cli: Run) -> None:
    out = run_cli("robots").stdout
    lines = out.splitlines()
    assert lines[0].split() == ["name", "dof", "joints", "description"]
    rows = {line.split()[0]: line.split()[1:3] for line in lines[1:]}
    assert rows == {"cylindrical": ["3", "RPP"], "planar2": ["2", "RR"],
                    "puma560": ["6", "RRRRRR"], "rs1": ["6", "PPPRRR"],
                    "stanford": ["6", "RRPRRR"]}
    doc = json.loads(run_cli("robots", "--json").stdout)
    assert [d["name"] for d in doc] == sorted(rows)


def test_fk_text(run_cli: Run) -> None:
    out = run_cli("fk", "puma560", "90", "0", "90", "0", "0", "0").stdout
    assert out.splitlines()[1].startswith("0T6")
    last_col = [float(line.split()[-2]) for line in out.splitlines()[2:6]]
    assert np.allclose(last_col, [-149.09, 921.12, 20.32, 1.0])


def test_fk_json_in_mm_and_degrees(run_cli: Run) -> None:
    doc = json.loads(run_cli("fk", "puma560", "10", "-45", "180", "20", "45", "30", "--json").stdout)
    assert doc["robot"] == "puma560" and doc["length_unit"] == "mm"
    assert doc["joint_units"] == ["deg"] * 6
    q = np.radians([10, -45, 180, 20, 45, 30])
    expected = robolang.robot("puma560").fk(q)
    expected[:3, 3] *= 1000
    assert np.allclose(doc["T"], expected, atol=1e-6)


def test_fk_frames(run_cli: Run) -> None:
    doc = json.loads(run_cli("fk", "stanford", "0", "0", "500", "0", "0", "0", "--frames",
                             "--json").stdout)
    assert list(doc["frames"]) == [f"0T{i}" for i in range(1, 7)]
    assert doc["frames"]["0T1"][2][3] == pytest.approx(412.0)
    assert doc["frames"]["0T6"] == doc["T"]
    text = run_cli("fk", "planar2", "30", "60", "--frames").stdout
    assert "0T1" in text and "0T2" in text


@pytest.mark.parametrize(("args", "message"), [
    (("fk", "puma56", "0"), "unknown robot 'puma56'; did you mean puma560?"),
    (("fk", "puma560", "0", "0"), "puma560 has 6 joints (RRRRRR), got 2 values"),
    (("fk", "puma560", "0", "0", "0", "0", "0", "abc"), "Q6: 'abc' is not a number"),
    (("fk", "puma560", "0", "60", "0", "0", "0", "0"),
     "joint 2 (shoulder) = 60 deg is outside its range -225 … 45 deg"),
    (("fk",), "the following arguments are required"),
    (("fly",), "invalid choice: 'fly'"),
    (("urdf", "puma560", "-o", "/nonexistent/dir/x.urdf"), "cannot write /nonexistent/dir/x.urdf"),
])
def test_bad_input_is_one_line_exit_2(run_cli: Run, args: tuple[str, ...], message: str) -> None:
    proc = run_cli(*args, expect=2)
    assert proc.stderr.count("\n") == 1, proc.stderr
    assert proc.stderr.startswith("robolang: error: ")
    assert message in proc.stderr


def test_out_of_range_can_be_allowed(run_cli: Run) -> None:
    proc = run_cli("fk", "puma560", "0", "60", "0", "0", "0", "0", "--allow-out-of-range")
    assert "warning: joint 2 (shoulder) = 60 deg is outside" in proc.stderr
    assert "0T6" in proc.stdout


def test_urdf_to_stdout_and_file(run_cli: Run, tmp_path: Path) -> None:
    text = run_cli("urdf", "puma560").stdout
    assert text.startswith('<?xml version="1.0"?>\n<robot name="puma560">')
    out = tmp_path / "p.urdf"
    run_cli("urdf", "puma560", "-o", str(out))
    assert out.read_text(encoding="utf-8") == text


def test_version_and_help(run_cli: Run) -> None:
    assert run_cli("--version").stdout.strip() == f"robolang {robolang.__version__}"
    assert "fk" in run_cli("--help").stdout


def test_ik_json_round_trip(run_cli: Run) -> None:
    puma = robolang.robot("puma560")
    q = np.radians([10, -40, 170, 20, 50, 30])
    t = puma.fk(q)
    t[:3, 3] *= 1000
    doc = json.loads(run_cli("ik", "puma560", "--matrix", *[repr(float(v)) for v in t.ravel()],
                             "--config", "LEFTY,ABOVE,NOFLIP", "--json").stdout)
    assert doc["status"] == "ok" and doc["angle_unit"] == "deg" and doc["length_unit"] == "mm"
    (sol,) = doc["solutions"]
    assert sol["config"] == {"arm": "LEFTY", "elbow": "ABOVE", "wrist": "NOFLIP"}
    assert sol["within_limits"] and sol["chosen"]
    assert np.allclose(sol["q"], [10, -40, 170, 20, 50, 30], atol=1e-6)


def test_ik_all_lists_eight(run_cli: Run) -> None:
    doc = json.loads(run_cli("ik", "puma560", "--pose", "625.9", "149.09", "-42.8", "0", "180",
                             "0", "--all", "--json").stdout)
    assert len(doc["solutions"]) == 8
    assert sum(s["chosen"] for s in doc["solutions"]) == 1
    assert sum(s["within_limits"] for s in doc["solutions"]) == 2


def test_ik_no_solution_exit_3(run_cli: Run) -> None:
    proc = run_cli("ik", "puma560", "--pose", "1500", "0", "0", "0", "0", "0", "--json", expect=3)
    doc = json.loads(proc.stdout)
    assert doc["status"] == "unreachable" and doc["solutions"] == []
    assert "reach is 865 mm" in doc["message"]


def test_ik_near_picks_the_current_branch(run_cli: Run) -> None:
    out = run_cli("ik", "puma560", "--pose", "625.9", "149.09", "-42.8", "0", "180", "0",
                  "--near", "-150", "-130", "5", "0", "-50", "-150", "--json").stdout
    (sol,) = json.loads(out)["solutions"]
    assert sol["config"] == {"arm": "RIGHTY", "elbow": "ABOVE", "wrist": "FLIP"}


@pytest.mark.parametrize(("args", "message"), [
    (("ik", "puma560"), "one of the arguments --matrix --pose --euler is required"),
    (("ik", "puma560", "--pose", "1", "2", "3", "4", "5", "x"), "--pose value 6: 'x' is not a number"),
    (("ik", "puma560", "--pose", "0", "0", "0", "0", "0", "0", "--config", "UPSIDE"),
     "--config: unknown configuration word 'UPSIDE'"),
    (("ik", "rs1", "--pose", "0", "0", "0", "0", "0", "0", "--config", "ABOVE"),
     "rs1 has no ELBOW (ABOVE/BELOW) indicator"),
    (("ik", "puma560", "--matrix", *["1"] * 16), "--matrix: the rotation is not orthonormal"),
    (("ik", "puma560", "--pose", "0", "0", "0", "0", "0", "0", "--near", "1", "2"),
     "puma560 has 6 joints (RRRRRR), got 2 values"),
])
def test_ik_bad_arguments(run_cli: Run, args: tuple[str, ...], message: str) -> None:
    proc = run_cli(*args, expect=2)
    assert proc.stderr.count("\n") == 1 and message in proc.stderr, proc.stderr
