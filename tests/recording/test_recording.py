"""rerun recordings of runs: complete and verifiable however the run ends, with the right contents."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from robolang.app import check_for_run
from robolang.recording.reader import read
from robolang.runtime.executor import RunOptions
from robolang.runtime.run import execute
from robolang.workcell.cell import load_cell
from tests.helpers import default_sigint

RERUN = Path(sys.executable).parent / "rerun"


def verify(path: Path) -> None:
    proc = subprocess.run([str(RERUN), "rrd", "verify", str(path)], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "verified without error" in proc.stdout + proc.stderr


def record(text: str, tmp_path: Path, backend: str = "kinematic", cell: str = "default"):  # type: ignore[no-untyped-def]
    prog = tmp_path / "prog.al"
    prog.write_text(text, encoding="utf-8")
    the_cell = load_cell(cell)
    program, diagnostics, sources = check_for_run(prog, "al", None, the_cell)
    assert program is not None and not any(d.is_error for d in diagnostics)
    out = tmp_path / "run.rrd"
    result = execute(program, the_cell, backend, RunOptions(), sources=sources, save=out)
    return result, out


def test_a_recording_has_the_series_logs_and_geometry(tmp_path: Path) -> None:
    result, out = record("""BEGIN
      MOVE barm TO ⊗ + 2*zhat*inches WITH DURATION = 2*seconds;
      PRINT("up");
      COBEGIN MOVE barm TO bpark; MOVE yarm TO ypark; COEND;
    END
    """, tmp_path)
    assert result.status == "ok"
    verify(out)
    rec = read(out)
    for entity in ("/series/barm/q_actual", "/series/barm/q_commanded", "/series/barm/wrench",
                   "/series/yarm/gripper", "/tf", "/tf_static", "/log/program", "/log/print", "/cell/table"):
        assert entity in rec.entities, entity
    assert any(e.startswith("/barm/visual_geometries/barm_link2") for e in rec.entities)
    t, q = rec.series("/series/barm/q_actual")
    # 60 samples per simulated second, and the final state
    assert q.shape[1] == 6 and len(t) == pytest.approx(result.sim_time * 60, abs=2)
    assert np.all(np.diff(t) >= 0) and t[-1] == pytest.approx(result.sim_time)
    np.testing.assert_allclose(q[-1], result.arms["barm"]["joints"], atol=1e-12)
    assert rec.texts("/log/print") == [(pytest.approx(2.0 + 1 / 240, abs=0.01), "up")]
    program_lines = [text for _, text in rec.texts("/log/program")]
    assert any("prog.al:2  MOVE barm TO ⊗ + 2*zhat*inches" in line for line in program_lines)


def test_an_aborted_run_still_leaves_a_complete_recording(tmp_path: Path) -> None:
    result, out = record('BEGIN\n  MOVE barm TO ⊗ + 1*zhat*inches;\n  ABORT("stop here");\nEND\n', tmp_path)
    assert result.status == "aborted"
    verify(out)
    assert read(out).texts("/log/diagnostics")[-1][1].endswith("abort: stop here")


def test_a_runtime_error_is_in_the_recording(tmp_path: Path) -> None:
    result, out = record("BEGIN\n  MOVE barm TO FRAME(nilrot, VECTOR(100, 0, 0)*inches);\nEND\n", tmp_path)
    assert result.status == "error"
    verify(out)
    assert any("E701" in text for _, text in read(out).texts("/log/diagnostics"))


def test_a_pybullet_run_records_the_moving_bodies(tmp_path: Path) -> None:
    result, out = record("""BEGIN
      OPEN bhand TO 1.5*inches;
      MOVE barm TO FRAME(ROT(xhat, 180*deg), VECTOR(25, 20, 1.1)*inches)
           WITH APPROACH = 3*zhat*inches WITH DURATION = 3*seconds;
      CLOSE bhand TO 0.25*inches;
      MOVE barm TO ⊗ + 3*zhat*inches;
    END
    """, tmp_path, backend="bullet", cell="tornillo")
    assert result.status == "ok", result.message
    verify(out)
    rec = read(out)
    _, gripper = rec.series("/series/barm/gripper")
    assert gripper[0] > gripper[-1] > 0.015  # opened, then closed on the head
    assert "/cell/tornillo" in rec.entities and "/cell/bloque" in rec.entities


@pytest.mark.parametrize(("sig", "code"), [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_a_signal_still_closes_the_recording(tmp_path: Path, sig: int, code: int) -> None:
    prog = tmp_path / "long.al"
    prog.write_text('BEGIN\n  PRINT("start");\n  PAUSE 1000*seconds;\nEND\n', encoding="utf-8")
    out, report = tmp_path / "run.rrd", tmp_path / "r.json"
    proc = subprocess.Popen([sys.executable, "-m", "robolang", "run", str(prog), "--save", str(out),
                             "--report", str(report)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=default_sigint)
    assert proc.stdout is not None and proc.stdout.readline() == "start\n"
    time.sleep(0.5)
    proc.send_signal(sig)
    proc.communicate(timeout=60)
    assert proc.returncode == code
    verify(out)
    assert json.loads(report.read_text(encoding="utf-8"))["status"] == "interrupted"
    t, _ = read(out).series("/series/barm/q_actual")
    assert len(t) > 10


def test_snapshot_and_video_are_real_pictures_of_the_run(tmp_path: Path) -> None:
    from PIL import Image

    shots = []
    for target in ("VECTOR(25, 20, 3)", "VECTOR(30, 12, 8)"):
        prog = tmp_path / "pose.al"
        prog.write_text(f"BEGIN\n  MOVE barm TO FRAME(ROT(xhat, 180*deg), {target}*inches);\nEND\n",
                        encoding="utf-8")
        png, gif = tmp_path / "end.png", tmp_path / "run.gif"
        proc = subprocess.run([sys.executable, "-m", "robolang", "run", str(prog), "--snapshot", str(png),
                               "--video", str(gif), "--fps", "4"],
                              capture_output=True, text=True, timeout=120)
        assert proc.returncode == 0, proc.stderr
        with Image.open(png) as image:
            assert image.size == (640, 480)
            shots.append(np.asarray(image.convert("RGB"), dtype=float))
        with Image.open(gif) as video:
            assert video.n_frames >= 3
    # two different end poses give different pictures
    assert np.mean(np.abs(shots[0] - shots[1])) > 1.0


def test_pictures_need_the_pybullet_backend(tmp_path: Path) -> None:
    prog = tmp_path / "p.al"
    prog.write_text("BEGIN\n  PAUSE 1*seconds;\nEND\n", encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "robolang", "run", str(prog), "--backend", "kinematic",
                           "--snapshot", str(tmp_path / "x.png")], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and "--backend bullet" in proc.stderr


def test_monitor_values_are_recorded_with_their_threshold(tmp_path: Path) -> None:
    from robolang.units import OUNCE_FORCE

    result, out = record("""BEGIN
      MOVE barm TO FRAME(ROT(xhat, 180*deg), VECTOR(25, 20, 0.5)*inches);
      feel: ON FORCE(zhat) > 10*ounces DO ABORT("touched");
      MOVE barm TO ⊗ - 1*zhat*inches WITH DURATION = 4*seconds;
    END
    """, tmp_path)
    assert result.status == "aborted" and result.message == "touched"
    verify(out)
    t, v = read(out).series("/monitors/feel")
    assert len(t) > 50 and np.all(v[:, 1] == pytest.approx(10 * OUNCE_FORCE))
    # below it until the trip, which the run's last sample shows
    assert v[0, 0] == 0.0 and np.all(v[:-1, 0] <= 10 * OUNCE_FORCE) and v[-1, 0] > 10 * OUNCE_FORCE


def test_the_camera_can_be_chosen_and_check_warnings_are_recorded(tmp_path: Path) -> None:
    from PIL import Image

    prog = tmp_path / "w.al"
    # the seed's layout: a ';' before WITH (warning W101)
    prog.write_text("MOVE barm TO ⊗ + 1*zhat*inches;\nWITH DURATION = 2*seconds;\n", encoding="utf-8")
    pictures = []
    for camera in (["--camera", "40", "-25", "1800"], ["--camera", "200", "-60", "1200"]):
        png, rrd = tmp_path / "c.png", tmp_path / "c.rrd"
        proc = subprocess.run([sys.executable, "-m", "robolang", "run", str(prog), "--snapshot", str(png),
                               "--save", str(rrd), *camera],
                              capture_output=True, text=True, timeout=120)
        assert proc.returncode == 0, proc.stderr
        with Image.open(png) as image:
            pictures.append(np.asarray(image.convert("RGB"), dtype=float))
    assert np.mean(np.abs(pictures[0] - pictures[1])) > 5.0
    logged = [text for _, text in read(rrd).texts("/log/diagnostics")]
    assert any(":1  warning: W101" in text for text in logged)  # the check's warning, at its ";"
