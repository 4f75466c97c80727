"""Command-line interface: ``robolang check | run | repl | …``; the only package that prints.

Numbers on the command line are the seed's convention: degrees and millimetres in and out
(prismatic joints in millimetres). Exit codes: 0 success, 1 the program has errors
(``check``), 2 bad arguments or an unreadable file (one-line message, never a traceback),
3 no IK solution or a run-time error, 70 internal error, 74 an output file that could not be
written, 130/143 SIGINT/SIGTERM.

Layout (as pip's): :mod:`robolang.cli.parser` declares every option; each command is a module
of :mod:`robolang.cli.commands` with ``run(args) -> int``, imported only when it is called;
the work behind ``run`` and ``replay`` is the application layer's (:mod:`robolang.app`).
"""

from __future__ import annotations

import importlib
import os
import sys
import traceback
from collections.abc import Sequence

from robolang.app.errors import EXIT_INTERNAL, EXIT_USAGE, CommandError
from robolang.cli.parser import build_parser
from robolang.cli.streams import pipe_safe_output

#: Each command's module (its ``run(args) -> int``), imported when the command is called.
COMMANDS = {
    "check": "robolang.cli.commands.check",
    "run": "robolang.cli.commands.run",
    "repl": "robolang.cli.commands.repl",
    "model": "robolang.cli.commands.model",
    "synth": "robolang.cli.commands.synth",
    "replay": "robolang.cli.commands.replay",
    "sweep": "robolang.cli.commands.sweep",
    "lsp": "robolang.cli.commands.lsp",
    "robots": "robolang.cli.commands.kinematics",
    "fk": "robolang.cli.commands.kinematics",
    "ik": "robolang.cli.commands.kinematics",
    "urdf": "robolang.cli.commands.kinematics",
}


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI with ``argv`` (default ``sys.argv[1:]``) and return the exit code."""
    with pipe_safe_output():
        return _main(argv)


def _main(argv: Sequence[str] | None) -> int:
    parser = build_parser()
    words = list(sys.argv[1:] if argv is None else argv)
    try:
        try:
            args = parser.parse_args(words)
        except CommandError as exc:
            _report_bad_arguments(words, str(exc))
            raise
        if getattr(args, "command", None) is None:
            parser.print_help()
            return EXIT_USAGE
        module = importlib.import_module(COMMANDS[args.command])
        return int(module.run(args))
    except CommandError as exc:  # a bad argument or input (2), an unwritable output (74)
        print(f"robolang: error: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print("robolang: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # an interpreter bug, never a user mistake
        print(f"robolang: internal error, please report: {type(exc).__name__}: {exc}", file=sys.stderr)
        if os.environ.get("ROBOLANG_DEBUG"):
            traceback.print_exc()
        else:
            print("  (set ROBOLANG_DEBUG=1 for the traceback)", file=sys.stderr)
        return EXIT_INTERNAL


def _report_bad_arguments(words: list[str], message: str) -> None:
    """``run``/``replay`` arguments that do not parse: still the report, if ``--report`` names one."""
    from robolang.app.errors import EXIT_USAGE as CODE
    from robolang.app.running import ReportSink

    if not words or words[0] not in ("run", "replay"):
        return
    report = next((w.split("=", 1)[1] for w in words if w.startswith("--report=")), None)
    if report is None and "--report" in words[:-1]:
        report = words[words.index("--report") + 1]
    program = next((w for w in words[1:] if w.lower().endswith((".al", ".aml", ".task", ".csv"))), "")
    backend = words[words.index("--backend") + 1] if "--backend" in words[:-1] else "bullet"
    if report is None or not report.lower().endswith(".json"):
        return
    from robolang.app.outputs import check_output

    try:
        check_output("report", report)
    except CommandError:
        return
    ReportSink(report, program, backend, None).failed("error", message, CODE)


__all__ = ["COMMANDS", "build_parser", "main"]
