"""Record and replay: run --trajectory writes the joint log, robolang replay plays it back."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np

PROGRAM = """BEGIN
  OPEN bhand TO 2*inches;
  MOVE barm TO FRAME(ROT(xhat, 180*deg), VECTOR(25, 20, 3)*inches) WITH APPROACH = 2*zhat*inches;
  CLOSE bhand TO 1*inches;
  COBEGIN MOVE barm TO bpark; MOVE yarm TO ypark; COEND;
END
"""


def robolang(*args: str, expect: int = 0) -> subprocess.CompletedProcess[str]:
    proc = subprocess.run([sys.executable, "-m", "robolang", *args], capture_output=True, text=True,
                          timeout=180)
    assert proc.returncode == expect, proc.stderr
    assert "Traceback" not in proc.stderr
    return proc


def load(path: Path) -> tuple[list[str], np.ndarray]:
    lines = path.read_text(encoding="utf-8").splitlines()
    return lines[0].split(","), np.array([[float(v) for v in line.split(",")] for line in lines[1:]])


def test_replay_reproduces_the_recorded_joint_path(tmp_path: Path) -> None:
    prog = tmp_path / "pick.al"
    prog.write_text(PROGRAM, encoding="utf-8")
    first, again = tmp_path / "first.csv", tmp_path / "again.csv"
    robolang("run", str(prog), "--backend", "kinematic", "--trajectory", str(first))
    proc = robolang("replay", str(first), "--backend", "kinematic", "--trajectory", str(again))
    assert "replayed" in proc.stderr
    header, a = load(first)
    header_again, b = load(again)
    assert header == header_again and header[:3] == ["t_s", "barm.q1_rad", "barm.q2_rad"]
    n = min(len(a), len(b))
    assert n > 0.95 * len(a)
    np.testing.assert_allclose(b[:n, 0], a[:n, 0], atol=1e-12)  # the same sample times
    joints = [i for i, name in enumerate(header) if ".q" in name]
    assert np.max(np.abs(a[:n, joints] - b[:n, joints])) < 1e-6  # the same joint path


def test_replay_on_pybullet_and_bad_files(tmp_path: Path) -> None:
    prog = tmp_path / "pick.al"
    prog.write_text(PROGRAM, encoding="utf-8")
    log = tmp_path / "log.csv"
    robolang("run", str(prog), "--backend", "kinematic", "--trajectory", str(log))
    robolang("replay", str(log), "--save", str(tmp_path / "replay.rrd"))
    assert (tmp_path / "replay.rrd").stat().st_size > 1000
    bad = tmp_path / "bad.csv"
    bad.write_text("t_s,x\n0,1\n", encoding="utf-8")
    proc = robolang("replay", str(bad), expect=2)
    assert f"{bad}:1: the columns are not those of the cell 'default'" in proc.stderr
    header, rows = load(log)
    rows[3, 2] = 10.0  # far outside barm's joint 2 range
    broken = tmp_path / "broken.csv"
    broken.write_text(",".join(header) + "\n" + "\n".join(",".join(repr(float(v)) for v in r) for r in rows)
                      + "\n",
                      encoding="utf-8")
    proc = robolang("replay", str(broken), expect=2)
    assert f"{broken}:5: barm joint 2 is outside its range" in proc.stderr
