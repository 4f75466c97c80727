"""Shared test helpers: pose comparison with a readable failure, joint-vector strategies."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
from hypothesis import strategies as st

from robolang.kinematics.robot import Robot


def assert_pose_close(actual: np.ndarray, expected: np.ndarray, tol: float = 1e-9) -> None:
    err = float(np.max(np.abs(np.asarray(actual) - np.asarray(expected))))
    if err > tol:
        np.set_printoptions(precision=6, suppress=True)
        raise AssertionError(
            f"poses differ by {err:.3g} (tolerance {tol:g})\nactual:\n{actual}\nexpected:\n{expected}"
        )


def joint_vectors(robot: Robot, margin: float = 0.0) -> st.SearchStrategy[np.ndarray]:
    """Joint vectors uniformly inside the robot's limits (shrunk by ``margin`` each side)."""
    return st.tuples(
        *(st.floats(j.lower + margin, j.upper - margin, allow_nan=False) for j in robot.joints)
    ).map(lambda t: np.array(t, dtype=float))


angles = st.floats(-np.pi, np.pi, allow_nan=False)


def assert_matches_golden(text: str, golden: Path) -> None:
    """``text`` equals the reviewed file ``golden``; ROBOLANG_UPDATE_GOLDEN=1 rewrites it first."""
    if os.environ.get("ROBOLANG_UPDATE_GOLDEN"):
        golden.write_text(text, encoding="utf-8")
    assert golden.is_file(), f"no {golden.name}; run with ROBOLANG_UPDATE_GOLDEN=1 and review it"
    assert text == golden.read_text(encoding="utf-8")


def run_program_text(
    text: str,
    dialect: str = "al",
    cell: str | None = None,
    name: str = "<test>",
    **options: object,
):  # type: ignore[no-untyped-def]
    """Check ``text`` (it must be clean of errors) and run it on the kinematic backend."""
    from robolang import aml
    from robolang.al import check_text
    from robolang.app import DEFAULT_CELLS
    from robolang.diagnostics import render_all
    from robolang.runtime.executor import RunOptions
    from robolang.runtime.run import execute
    from robolang.workcell.cell import load_cell

    checked = aml.check_text(text, name) if dialect == "aml" else check_text(text, name)
    errors = [d for d in checked.diagnostics if d.is_error]
    assert not errors and checked.program is not None, render_all(errors, checked.sources)
    opts = RunOptions(**options)  # type: ignore[arg-type]
    return execute(checked.program, load_cell(cell or DEFAULT_CELLS[dialect]), "kinematic", opts,
                   sources=checked.sources)


def default_sigint() -> None:
    """``preexec_fn`` for a child that a test interrupts: SIGINT back to its default action.

    A process started in the background of a non-interactive shell inherits SIGINT ignored, and
    Python then installs no KeyboardInterrupt handler; the test's Ctrl-C would go unheard.
    """
    import signal

    signal.signal(signal.SIGINT, signal.SIG_DFL)
