"""The application layer: the work of a command, whoever asks for it (CLI, REPL session, tests).

Check-then-run of a program file, synthesis-then-run of a task file, replay of a joint log,
and the run report written on every path. Nothing here prints: the caller passes a
:class:`~robolang.app.running.RunView` that shows diagnostics, events and the closing line.

The names below are imported on first use (PEP 562): ``robolang.app.errors`` is what every
command needs, and importing it must not import the checkers and the runtime behind
``programs`` (start-up time of ``robolang --help`` and ``robolang check``).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from robolang.app.errors import BadInput, CommandError, OutputFailure
    from robolang.app.programs import DEFAULT_CELLS, ProgramErrors, check_for_run, run_file, with_robot

#: each public name → the module that defines it
_WHERE = {
    "BadInput": "errors", "CommandError": "errors", "OutputFailure": "errors",
    "DEFAULT_CELLS": "programs", "ProgramErrors": "programs", "check_for_run": "programs",
    "run_file": "programs", "with_robot": "programs",
}


def __getattr__(name: str) -> Any:
    """Import a public name's module when the name is first asked for."""
    if name not in _WHERE:
        raise AttributeError(f"module 'robolang.app' has no attribute {name!r}")
    return getattr(importlib.import_module(f"robolang.app.{_WHERE[name]}"), name)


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
