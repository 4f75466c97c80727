"""The failures of a command that are the user's to fix, each with its documented exit code."""

from __future__ import annotations

#: The exit codes (docs/pages/cli.md). 3 is also IK's "no solution" and an aborted run.
EXIT_OK = 0
EXIT_PROGRAM_ERROR = 1
EXIT_USAGE = 2
EXIT_RUN_FAILED = 3
EXIT_INTERNAL = 70
EXIT_OUTPUT = 74  # sysexits' EX_IOERR: an output file could not be written (disk full, permissions)


class CommandError(Exception):
    """A user's mistake that stops a command: a one-line message and an exit code."""

    exit_code = EXIT_USAGE


class BadInput(CommandError):
    """A bad argument or input file (a program, cell, log that cannot be used): exit 2."""

    exit_code = EXIT_USAGE


class OutputFailure(CommandError):
    """An output file could not be written (disk full, no permission): exit 74."""

    exit_code = EXIT_OUTPUT
