"""robolang: an interpreter for the robot languages AL and AML on real kinematics.

The public Python API works in SI units (m, rad, s, N). Heavy libraries (pinocchio,
pybullet, rerun) are imported only when a feature needs them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

__version__ = "0.1.0"

if TYPE_CHECKING:
    from pathlib import Path

    from robolang.kinematics.robot import Robot
    from robolang.runtime.executor import RunResult


def robot(name: str) -> Robot:
    """A robot model by name, or by the path of a model file ending in ``.toml``.

    Shipped models: ``puma560``, ``stanford``, ``rs1``, ``cylindrical``, ``planar2``.
    """
    from robolang.kinematics.robot import robot as _robot

    return _robot(name)


def robots() -> list[str]:
    """Names of the shipped robot models."""
    from robolang.kinematics.robot import available_robots

    return available_robots()


def run_file(path: str | Path, cell: str | None = None, **options: object) -> RunResult:
    """Check and run an AL or AML program file on the kinematic backend; SI results.

    ``cell`` is a workcell name or ``.toml`` file (default ``default`` for AL, ``rs1`` for
    AML); ``options`` are :class:`robolang.runtime.executor.RunOptions` fields (``tick_hz``,
    ``max_sim_time``, ``answers`` …). Raises :class:`robolang.app.ProgramErrors`
    when the program does not check.
    """
    from robolang.app.programs import run_file as _run_file
    from robolang.runtime.executor import RunOptions

    return _run_file(path, cell, "kinematic", RunOptions(**options))  # type: ignore[arg-type]


__all__ = ["__version__", "robot", "robots", "run_file"]
