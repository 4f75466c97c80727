"""The application layer: the work of a command, whoever asks for it (CLI, REPL session, tests).

Check-then-run of a program file, synthesis-then-run of a task file, replay of a joint log,
and the run report written on every path. Nothing here prints: the caller passes a
:class:`~robolang.app.running.RunView` that shows diagnostics, events and the closing line.
"""

from __future__ import annotations

from robolang.app.errors import BadInput, CommandError, OutputFailure
from robolang.app.programs import DEFAULT_CELLS, ProgramErrors, check_for_run, run_file, with_robot

__all__ = [
    "DEFAULT_CELLS",
    "BadInput",
    "CommandError",
    "OutputFailure",
    "ProgramErrors",
    "check_for_run",
    "run_file",
    "with_robot",
]
