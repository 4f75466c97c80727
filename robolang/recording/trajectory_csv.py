"""Joint trajectories as CSV: written by ``run --trajectory``, played back by ``robolang replay``.

The seed's guided programming in its playback half: what an arm did (or what an operator
taught) is a time-stamped joint log, and replaying it moves the arm along the same path. The
file has one row per sample: ``t_s`` then, for every arm, its joints in SI (``barm.q1_rad``,
``barm.q2_rad`` … or ``…_m`` for prismatic joints) and its opening (``barm.gripper_m``).

Reading checks every value: all finite numbers, times strictly increasing and within
0…:data:`MAX_TIME` seconds; a wrong row is a :class:`TrajectoryError` naming the file's line.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robolang.recording.protocol import ArmSample, Event
from robolang.source import read_text_file
from robolang.spatial.types import FloatArray
from robolang.workcell.cell import Cell

#: The latest time a trajectory file may have (s): a day; a replay ticks through all of it.
MAX_TIME = 86_400.0


class TrajectoryError(ValueError):
    """A trajectory file is wrong (its message names the file and line)."""


def _columns(cell: Cell) -> list[str]:
    names = ["t_s"]
    for arm, spec in cell.arms.items():
        for i, joint in enumerate(spec.robot.joints):
            names.append(f"{arm}.q{i + 1}_{'rad' if joint.joint_type.value == 'revolute' else 'm'}")
        names.append(f"{arm}.gripper_m")
    return names


class CsvRecorder:
    """A recorder writing every sample's joints (commanded: the path the arm was sent along)."""

    def __init__(self, path: Path, cell: Cell) -> None:
        self.path = path
        self.cell = cell
        self.rows: list[list[float]] = []
        self._closed = False

    def sample(self, t: float, step: int, arms: Mapping[str, ArmSample],
               objects: Mapping[str, FloatArray]) -> None:
        """Keep one row."""
        row = [t]
        for arm in self.cell.arms:
            s = arms[arm]
            row += [float(v) for v in s.commanded] + [float(s.gripper)]
        if self.rows and self.rows[-1][0] >= t:  # the run's final sample, at the last tick's time
            self.rows[-1] = row
        else:
            self.rows.append(row)

    def event(self, event: Event) -> None:
        """Only joints."""

    def monitors(self, t: float, values: Mapping[str, tuple[float, ...]]) -> None:
        """Only joints."""

    def close(self) -> None:
        """Write the file."""
        if self._closed:
            return
        self._closed = True
        try:
            with self.path.open("w", newline="", encoding="utf-8") as f:
                out = csv.writer(f)
                out.writerow(_columns(self.cell))
                for row in self.rows:
                    out.writerow([repr(v) for v in row])
        except OSError as exc:  # name the file: a failed write() does not
            raise OSError(exc.errno, exc.strerror or str(exc), str(self.path)) from None


@dataclass(frozen=True)
class JointLog:
    """A read trajectory: times (N,), and per arm its joints (N, n) and openings (N,)."""

    times: FloatArray
    joints: Mapping[str, FloatArray]
    grippers: Mapping[str, FloatArray]


def read_trajectory(path: Path, cell: Cell) -> JointLog:
    """Read a trajectory written for ``cell`` (the same arms and joints)."""
    try:
        text = read_text_file(path)
    except FileNotFoundError:
        raise TrajectoryError(f"{path}: no such file") from None
    except UnicodeDecodeError as exc:
        raise TrajectoryError(f"{path}: it is not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    except OSError as exc:  # a folder, a FIFO, a device, too large
        raise TrajectoryError(f"cannot read {path}: {exc.strerror or exc}") from None
    rows = list(csv.reader(text.splitlines()))
    want = _columns(cell)
    if not rows or rows[0] != want:
        raise TrajectoryError(f"{path}:1: the columns are not those of the cell '{cell.name}' "
                              f"(expected {', '.join(want)})")
    values = []
    previous = -math.inf
    for k, row in enumerate(rows[1:], start=2):
        try:
            numbers = [float(v) for v in row]
        except ValueError:
            raise TrajectoryError(f"{path}:{k}: not a number in {row}") from None
        if len(row) != len(want):
            raise TrajectoryError(f"{path}:{k}: {len(row)} values, the header has {len(want)}")
        for name, v in zip(want, numbers, strict=True):
            if not math.isfinite(v):
                raise TrajectoryError(f"{path}:{k}: {name} is {v}, not a finite number")
        t = numbers[0]
        if not 0.0 <= t <= MAX_TIME:
            raise TrajectoryError(f"{path}:{k}: t_s = {t:g} is outside 0 … {MAX_TIME:g} s")
        if t <= previous:
            raise TrajectoryError(
                f"{path}:{k}: t_s = {t:g} does not come after the previous row's {previous:g} "
                "(the times must increase)")
        previous = t
        values.append(numbers)
    if not values:
        raise TrajectoryError(f"{path}: has no samples (only the header)")
    data = np.array(values, dtype=float).reshape(-1, len(want))
    joints, grippers = {}, {}
    col = 1
    for arm, spec in cell.arms.items():
        joints[arm] = data[:, col:col + spec.robot.dof]
        col += spec.robot.dof
        grippers[arm] = data[:, col]
        col += 1
    return JointLog(data[:, 0], joints, grippers)
