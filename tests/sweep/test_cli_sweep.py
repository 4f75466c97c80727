"""``robolang sweep`` through the real CLI in a subprocess: a LocalCluster, --scheduler, bad input."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from tests.conftest import REPO
from tests.sweep.conftest import SUBE

DASK = Path(sys.executable).parent / "dask"


def _robolang(*args: str, cwd: Path = REPO, timeout: float = 120) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT": "2s"}
    return subprocess.run(
        [sys.executable, "-m", "robolang", "sweep", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=timeout,
        env=env,
    )


def test_a_sweep_file_on_a_local_cluster(tmp_path: Path) -> None:
    import pyarrow.parquet as pq

    out = tmp_path / "out"
    proc = _robolang("programs/sweeps/transfer_kinematic.toml", "--workers", "2", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    assert proc.stdout.splitlines()[:5] == [
        "programs/sweeps/transfer_kinematic.toml: 3 runs on kinematic (3 run now)",
        "  ok         1   33.3 %",
        "  error      2   66.7 %",
        "  barm.base.z: ok at 0 mm only",
        f"  wrote {out}/runs.jsonl",
    ]
    assert "on a local Dask cluster of 2 worker processes" in proc.stderr
    table = pq.read_table(out / "results.parquet").to_pydict()
    assert table["outcome"] == ["error", "ok", "error"]
    assert table["code"] == ["E701", "", "E701"]
    assert table["final.tool_frame.2.3"][1] == pytest.approx(1006.923852)  # its park frame's z


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--vary", "bloqe.at.x=1mm"], "robolang: error: --vary bloqe.at.x=1mm: the cell 'default'"),
        (
            ["--vary", "barm.base.z=1,2"],
            "robolang: error: --vary barm.base.z=1,2: barm.base.z is a distance: give "
            "the values a unit (e.g. mm)",
        ),
        (["--vary", "alto=1s"], "robolang: error: --vary alto=1s: alto is a distance in"),
        (["--set", "bajo=1mm"], "robolang: error: --set bajo=1mm: "),
        (
            ["--vary", "alto=normal(5in, 1in)"],
            "robolang: error: --vary alto is a distribution: say how many runs with --samples N",
        ),
        (["--vary", "alto"], "robolang: error: --vary 'alto': write NAME=VALUES"),
        (["--workers", "0"], "robolang: error: --workers must be at least 1, not 0"),
        (["--measure", "peak"], "robolang: error: --measure peak: the report has no field 'peak'"),
    ],
)
def test_bad_arguments_are_one_line_and_exit_2(args: list[str], message: str) -> None:
    proc = _robolang(str(SUBE), "--backend", "kinematic", *args)
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.startswith(message), proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and "Traceback" not in proc.stderr


def test_a_bad_sweep_file_names_its_line(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text(
        f'program = "{SUBE}"\ncell = "default"\n\n[vary]\nalto = "5in"\nbarm.base.z = "1mm:0mm:1mm"\n',
        encoding="utf-8",
    )
    proc = _robolang(str(bad))
    assert proc.returncode == 2
    assert proc.stderr.strip() == (
        f"robolang: error: {bad}:6: vary barm.base.z: a STEP of 1 never goes from 1 to 0"
    )


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _wait_for(port: int, proc: subprocess.Popen[bytes], seconds: float = 60) -> None:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise AssertionError(f"the dask process ended with {proc.returncode}")
        with socket.socket() as s:
            if s.connect_ex(("127.0.0.1", port)) == 0:
                return
        time.sleep(0.2)
    raise AssertionError(f"nothing listens on port {port}")


@pytest.fixture
def scheduler(tmp_path: Path) -> Iterator[str]:
    """``dask scheduler`` and one ``dask worker`` as separate processes on localhost; stopped after."""
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")])}
    procs: list[subprocess.Popen[bytes]] = []
    try:
        procs.append(
            subprocess.Popen(
                [str(DASK), "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
                cwd=tmp_path,
                env=env,
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
                start_new_session=True,
            )
        )
        _wait_for(port, procs[0])
        procs.append(
            subprocess.Popen(
                [
                    str(DASK),
                    "worker",
                    address,
                    "--nworkers",
                    "1",
                    "--nthreads",
                    "1",
                    "--no-dashboard",
                    "--memory-limit",
                    "0",
                ],
                cwd=tmp_path,
                env=env,
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
                start_new_session=True,
            )
        )
        yield address
    finally:
        for p in reversed(procs):
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGTERM)
        for p in reversed(procs):
            try:
                p.wait(timeout=15)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait(timeout=5)


def test_the_scheduler_path_sends_the_runs_to_an_existing_cluster(scheduler: str, tmp_path: Path) -> None:
    out = tmp_path / "out"
    args = [
        str(SUBE),
        "--backend",
        "kinematic",
        "--vary",
        "alto=5in,12in",
        "--vary",
        "barm.base.z=500mm",
        "--scheduler",
        scheduler,
        "--out",
        str(out),
        "--json",
    ]
    proc = _robolang(*args)
    assert proc.returncode == 0, proc.stderr
    assert '"outcomes": {\n    "aborted": 1,\n    "error": 1\n  }' in proc.stdout
    assert f'"where": "the Dask scheduler at {scheduler}"' in proc.stdout
    lines = (out / "results.csv").read_text(encoding="utf-8").splitlines()
    assert lines[2] == "1,12.0,500.0,aborted,,10,demasiado alto,1.0,9"
    proc = _robolang(*args, "--resume")  # nothing left to run
    assert proc.returncode == 0 and '"ran": 0' in proc.stdout and '"kept": 2' in proc.stdout


def test_an_unreachable_scheduler_is_exit_3() -> None:
    proc = _robolang(
        str(SUBE),
        "--backend",
        "kinematic",
        "--vary",
        "alto=5in",
        "--scheduler",
        f"tcp://127.0.0.1:{_free_port()}",
        "--out",
        "/tmp/never-written",
        timeout=60,
    )
    assert proc.returncode == 3, proc.stderr
    assert proc.stderr.startswith("robolang: error: --scheduler tcp://127.0.0.1:")
    assert "cannot connect" in proc.stderr and "Traceback" not in proc.stderr
