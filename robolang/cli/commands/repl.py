"""``robolang repl [SCRIPT]``: the interactive session on a terminal, or a script piped through it."""

from __future__ import annotations

import argparse
import signal
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from robolang import __version__
from robolang.cli.common import UsageError, gui_wanted, operator_line

if TYPE_CHECKING:
    from robolang.repl.core import Repl
    from robolang.session.session import Session


def run(args: argparse.Namespace) -> int:
    """Build the session, then run the terminal UI, the SCRIPT, or the piped input."""
    from robolang.repl.app import is_terminal
    from robolang.runtime.errors import Interrupted

    interactive = is_terminal(sys.stdin) and not args.script
    if args.pace is not None and args.pace < 0:
        raise UsageError("--pace must be 0 (as fast as possible) or positive")
    repl = _repl(args, interactive)

    def terminate(signum: int, _frame: object) -> None:
        raise Interrupted(signum)

    previous = signal.signal(signal.SIGTERM, terminate)
    try:
        return _drive(args, repl, interactive)
    except Interrupted as exc:
        return 128 + exc.signum
    finally:
        signal.signal(signal.SIGTERM, previous)
        repl.session.close()


def _repl(args: argparse.Namespace, interactive: bool) -> Repl:
    """The REPL on a new session in the asked-for cell; mistakes in the options are UsageErrors."""
    from robolang.app.running import load_run_cell
    from robolang.repl.app import jog_mode
    from robolang.repl.core import Repl
    from robolang.runtime.executor import RunOptions
    from robolang.session.session import Session, SessionError

    cell = load_run_cell(args.cell, args.dialect, args.robot)
    holder: list[Repl] = []

    def guide(arm: str, joints: tuple[int, ...]) -> None:  # AML GUIDE: jog those joints, Enter confirms
        _guide(holder[0].session, arm, joints)

    pace = args.pace if args.pace is not None else (1.0 if interactive else 0.0)
    options = RunOptions(pace=pace, answers=tuple(args.answer or ()), max_sim_time=args.max_sim_time,
                         read_line=operator_line if interactive and not args.answer else None,
                         guide=guide if interactive else None)
    try:
        session = Session(args.dialect, cell, args.backend, gui_wanted(args), options,
                          on_event=lambda ev: holder[0].on_event(ev))
    except SessionError as exc:
        raise UsageError(str(exc)) from None
    holder.append(Repl(session, _write, jog_mode if interactive else None))
    return holder[0]


def _write(text: str) -> None:
    print(text, flush=True)


def _guide(session: Session, arm: str, joints: tuple[int, ...]) -> None:
    from robolang.repl.app import jog_mode

    previous = session.arm
    session.arm = arm
    session.guide_joints(joints)
    try:
        jog_mode(session)
    finally:
        session.guide_joints(())
        session.arm = previous


def _drive(args: argparse.Namespace, repl: Repl, interactive: bool) -> int:
    from robolang.repl.app import run_interactive, run_piped, stdin_lines
    from robolang.session.session import SessionError
    from robolang.source import read_text_file

    if args.record:
        try:
            repl.session.record(Path(args.record))
        except SessionError as exc:
            raise UsageError(str(exc)) from None
    if args.script:
        try:
            text = read_text_file(Path(args.script))
        except (OSError, UnicodeDecodeError) as exc:
            why = getattr(exc, "strerror", None) or exc
            raise UsageError(f"cannot read {args.script}: {why}") from None
        return run_piped(repl, text.splitlines(keepends=True), args.script, args.keep_going)
    if interactive:
        _write(f"robolang {__version__} REPL: {args.dialect.upper()} in the cell '{repl.session.cell.name}' "
               f"({args.backend}); :help for help, Ctrl-D to leave")
        return run_interactive(repl)
    return run_piped(repl, stdin_lines(), keep_going=args.keep_going)
