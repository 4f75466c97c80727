"""``robolang replay FILE.csv``: play a joint log written by ``run --trajectory`` back on the arms."""

from __future__ import annotations

import argparse


def run(args: argparse.Namespace) -> int:
    """The application layer replays; the closing line goes to stderr."""
    from robolang.app.running import ReplayRequest, replay_log
    from robolang.cli.commands.run import TerminalView

    request = ReplayRequest(file=args.file, cell=args.cell, backend=args.backend, save=args.save,
                            trajectory=args.trajectory, report=args.report)
    return replay_log(request, TerminalView())
