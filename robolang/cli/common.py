"""What the commands share: the usage error, number arguments, robots, warnings (exit codes: app.errors)."""

from __future__ import annotations

import argparse
import math
import os
import sys
from typing import TYPE_CHECKING

from robolang.app.errors import EXIT_RUN_FAILED, BadInput

if TYPE_CHECKING:
    from robolang.kinematics.robot import Robot

#: A bad argument or input file: one line on stderr, exit 2 (the application layer's BadInput).
UsageError = BadInput
EXIT_NO_SOLUTION = EXIT_RUN_FAILED  # ik: no solution

__all__ = ["EXIT_NO_SOLUTION", "UsageError", "gui_wanted", "load_robot", "number", "operator_line",
           "positive_float", "warn"]


def number(text: str, what: str) -> float:
    """A finite number argument (the Unicode minus accepted); UsageError names ``what``."""
    try:
        value = float(text.replace("−", "-"))
    except ValueError:
        raise UsageError(f"{what}: {text!r} is not a number") from None
    if not math.isfinite(value):
        raise UsageError(f"{what}: {text!r} is not a finite number")
    return value


def positive_float(text: str) -> float:
    """Argparse type: a finite positive number."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value) or value <= 0:
        raise argparse.ArgumentTypeError(f"must be a positive number, not {text}")
    return value


def load_robot(name: str) -> Robot:
    """A robot model by name or file; an unknown one is a UsageError."""
    from robolang.kinematics.robot import RobotModelError, robot

    try:
        return robot(name)
    except RobotModelError as exc:
        raise UsageError(str(exc)) from None


def warn(message: str) -> None:
    """A warning line on stderr."""
    print(f"robolang: warning: {message}", file=sys.stderr)


def operator_line(_prompt: str) -> str:
    """The operator's answer to a PROMPT, read from the terminal (empty at end of input)."""
    try:
        return input()
    except EOFError:
        return ""


def gui_wanted(args: argparse.Namespace) -> bool:
    """--gui with the PyBullet backend where there is a display (else a note, and headless)."""
    if not args.gui:
        return False
    if os.environ.get("DISPLAY") or sys.platform in ("darwin", "win32"):
        return bool(args.backend == "bullet")
    print("robolang: no display here; running headless", file=sys.stderr)
    return False
