"""``robolang synth FILE.task``: the AL program of a task file (decisions on stderr)."""

from __future__ import annotations

import argparse
import sys

from robolang.app.errors import EXIT_OK, EXIT_PROGRAM_ERROR
from robolang.app.outputs import check_writable, write_output


def run(args: argparse.Namespace) -> int:
    """Synthesise; the program goes to stdout or to ``-o OUT.al``."""
    from robolang.app.running import synthesize_file
    from robolang.cli.commands.run import TerminalView

    if args.output:
        check_writable(args.output)  # before the synthesis, which can take seconds
    result = synthesize_file(args.file, args.cell, TerminalView())
    if result is None:
        return EXIT_PROGRAM_ERROR
    for line in result.decisions:
        print(f"  {line}", file=sys.stderr)
    cell = result.cell.name if result.cell is not None else "?"
    print(f"{args.file}: synthesised for the cell '{cell}'", file=sys.stderr)
    if args.output:
        write_output(args.output, result.program, "--output")
    else:
        print(result.program, end="")
    return EXIT_OK
