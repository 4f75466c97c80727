"""Run-time failures (a diagnostic at the statement's span) and the exceptions that end a run.

Codes E701–E799 are run-time errors; docs/pages/execution.md lists them.
"""

from __future__ import annotations

from robolang.diagnostics import Diagnostic, error
from robolang.source import Span

#: code → one-line meaning (the docs page is checked against this table).
RUNTIME_CODES: dict[str, str] = {
    "E701": "a motion target cannot be reached (out of reach, no solution in the joint ranges)",
    "E702": "a motion target lies at a singularity",
    "E703": "the requested duration, speed or via timing cannot be met within the joint limits",
    "E704": "a straight-line or force-controlled path leaves the workspace, a joint range or the "
    "configuration",
    "E705": "a value the operation cannot take (division by zero, an index outside an array …)",
    "E706": "a variable is read before it has a value",
    "E707": "no CASE arm matches the selector",
    "E708": "procedure calls nested deeper than the recursion limit",
    "E709": "deadlock: every task waits for an event that nobody will signal",
    "E710": "two tasks command the same arm at once",
    "E711": "the run exceeded --max-sim-time or the statement budget",
    "E712": "PROMPT or GUIDE needs an operator, and the run is headless",
    "E713": "the program names an arm or hand the workcell does not have",
    "E714": "an affixment error (moving or assigning a frame that is not free to move)",
    "E715": "an AML monitor or motion argument of the wrong kind",
    "E716": "an arm link collides with the cell, or the hand does during a move with no force monitor",
    "E717": "a statement nests expressions more deeply than the executor can follow",
    "E718": "one body is pushed inside another, deeper than a solid contact allows",
    "E719": "the wrist force or torque exceeds the sensor's rating",
}


class RuntimeFailure(Exception):
    """A run-time error of the program; ends the run with exit code 3."""

    def __init__(self, code: str, message: str, span: Span, hint: str | None = None) -> None:
        super().__init__(message)
        self.code = code
        self.message = message
        self.span = span
        self.hint = hint

    def diagnostic(self) -> Diagnostic:
        """The failure as a diagnostic."""
        return error(self.code, self.message, self.span, self.hint)


class Interrupted(KeyboardInterrupt):
    """The run was interrupted by a signal (SIGINT raises KeyboardInterrupt, SIGTERM this)."""

    def __init__(self, signum: int) -> None:
        super().__init__(signum)
        self.signum = signum


class ProgramAborted(Exception):
    """ABORT ran: the program ends with its message (exit code 3)."""

    def __init__(self, message: str, span: Span) -> None:
        super().__init__(message)
        self.message = message
        self.span = span
