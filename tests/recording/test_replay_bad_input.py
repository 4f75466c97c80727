"""Bad trajectory files for ``robolang replay``: each is refused with the file's line (exit 2).

Non-finite or absurd times and joints, times out of order, no samples.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from robolang.recording.protocol import ArmSample
from robolang.recording.trajectory_csv import (
    CsvRecorder,
    TrajectoryError,
    _columns,
    read_trajectory,
)
from robolang.workcell.cell import Cell, load_cell


@pytest.fixture(scope="module")
def cell() -> Cell:
    return load_cell("default")


def _row(cell: Cell, t: str, value: str | None = None) -> list[str]:
    """A row at time ``t`` with every arm at its start posture (``value`` replaces barm's q2)."""
    row = [t]
    for spec in cell.arms.values():
        q = [repr(float(v)) for v in spec.robot.posture(spec.start)]
        row += [*q, repr(spec.hand_range[1])]
    if value is not None:
        row[2] = value
    return row


def _write(path: Path, cell: Cell, rows: list[list[str]]) -> Path:
    lines = [",".join(_columns(cell))] + [",".join(r) for r in rows]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def test_a_good_file_reads(tmp_path: Path, cell: Cell) -> None:
    log = read_trajectory(_write(tmp_path / "ok.csv", cell, [_row(cell, "0"), _row(cell, "0.5")]), cell)
    np.testing.assert_array_equal(log.times, [0.0, 0.5])


@pytest.mark.parametrize(("rows", "message"), [
    ([["0"], ["1e308"]], ":3: t_s = 1e+308 is outside 0 … 86400 s"),
    ([["0"], ["nan"]], ":3: t_s is nan, not a finite number"),
    ([["0"], ["inf"]], ":3: t_s is inf, not a finite number"),
    ([["-1"], ["0"]], ":2: t_s = -1 is outside 0 … 86400 s"),
    ([["0"], ["1"], ["1"]], ":4: t_s = 1 does not come after the previous row's 1 (the times must increase)"),
    ([["0"], ["2"], ["1"]], ":4: t_s = 1 does not come after the previous row's 2"),
    ([["0"], ["1", "nan"]], ":3: barm.q2_rad is nan, not a finite number"),
    ([["0", "1e999"]], ":2: barm.q2_rad is inf, not a finite number"),
    ([], ": has no samples (only the header)"),
])
def test_bad_rows_are_refused_with_their_line(tmp_path: Path, cell: Cell, rows: list[list[str]],
                                              message: str) -> None:
    path = _write(tmp_path / "bad.csv", cell, [_row(cell, *r) for r in rows])
    with pytest.raises(TrajectoryError) as info:
        read_trajectory(path, cell)
    assert str(info.value).startswith(str(path)) and message in str(info.value), str(info.value)


def test_the_writer_keeps_one_row_per_time(tmp_path: Path, cell: Cell) -> None:
    rec = CsvRecorder(tmp_path / "out.csv", cell)
    arms = {name: ArmSample(spec.robot.posture(spec.start), spec.robot.posture(spec.start),
                            np.zeros(6), 0.05)
            for name, spec in cell.arms.items()}
    for t in (0.0, 0.25, 0.25):  # a run's final sample can repeat the last tick's time
        rec.sample(t, 0, arms, {})
    rec.close()
    log = read_trajectory(tmp_path / "out.csv", cell)
    np.testing.assert_array_equal(log.times, [0.0, 0.25])


def test_replay_of_a_bad_file_exits_2_with_the_line(tmp_path: Path, cell: Cell) -> None:
    path = _write(tmp_path / "huge.csv", cell, [_row(cell, "0"), _row(cell, "1e308")])
    proc = subprocess.run([sys.executable, "-m", "robolang", "replay", str(path), "--backend", "kinematic"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2, proc.stderr
    assert f"{path}:3: t_s = 1e+308 is outside 0 … 86400 s" in proc.stderr
    assert "Traceback" not in proc.stderr
