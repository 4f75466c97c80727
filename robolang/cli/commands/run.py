"""``robolang run FILE``: check and run a program (or a task file) in a workcell; print as it runs."""

from __future__ import annotations

import argparse
import signal
import sys
import time
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

from robolang.cli.common import gui_wanted, operator_line

if TYPE_CHECKING:
    from robolang.diagnostics import Diagnostic
    from robolang.runtime.executor import RunEvent
    from robolang.source import SourceFile, Span


#: Events --trace shows marked ``**`` between the statements: a monitor's trip, an arm braked to
#: rest, and what the physics reports (a part slipping in a hand, a part thrown). Warnings,
#: the ABORT and errors are shown after the run, as diagnostics and the closing line.
MARKED = ("monitor", "stop", "slip", "moving")


class TerminalView:
    """A run shown on the terminal: PRINT and PROMPT on stdout, the rest on stderr."""

    def __init__(self, trace: bool = False, progress: bool = False) -> None:
        self.trace = trace
        self.live = progress  # the progress line: long runs on a terminal only
        self.started = time.monotonic()
        self.shown = False

    def diagnostics(self, diagnostics: Sequence[Diagnostic], sources: Mapping[str, SourceFile],
                    separate: bool = True) -> None:
        """Render them on stderr (``separate``: a blank line after them, as after a check's)."""
        from robolang.diagnostics import render_all

        self._clear()
        print(render_all(diagnostics, sources), file=sys.stderr)
        if separate:
            print(file=sys.stderr)

    def event(self, event: RunEvent) -> None:
        """PRINT and PROMPT text; with --trace, statements, monitors, stops and the physics' events."""
        if event.kind in ("print", "prompt"):
            print(event.text, flush=True)
        elif event.kind == "trace" and self.trace:
            print(f"{event.t_s:9.3f} s  {event.file}:{event.line}  {event.text}", flush=True)
        elif event.kind in MARKED and self.trace:
            print(f"{event.t_s:9.3f} s  {event.file}:{event.line}  ** {event.text}", flush=True)

    def line(self, text: str) -> None:
        """A status line on stderr."""
        self._clear()
        print(text, file=sys.stderr)

    def progress(self, t: float, span: Span) -> None:
        """Where a long run is, redrawn in place after the first two seconds."""
        wall = time.monotonic() - self.started
        if wall < 2.0:
            return
        text = f"  {t:8.1f} s  {span.file}:{span.line}  ({t / wall:.0f}x real time)"
        print("\r" + text[:100].ljust(100), end="", file=sys.stderr, flush=True)
        self.shown = True

    def _clear(self) -> None:
        if self.shown:
            print("\r" + " " * 100 + "\r", end="", file=sys.stderr, flush=True)
            self.shown = False


def run(args: argparse.Namespace) -> int:
    """``robolang run``: the application layer does the work; SIGTERM ends it like Ctrl-C."""
    from robolang.app.running import RunRequest, run_program
    from robolang.runtime.errors import Interrupted
    from robolang.runtime.executor import RunOptions

    view = TerminalView(args.trace, sys.stderr.isatty() and not args.quiet and not args.trace)
    interactive = sys.stdin.isatty() and not args.answer  # PROMPT reads the operator's line
    options = RunOptions(tick_hz=args.tick_hz, max_sim_time=args.max_sim_time, trace=args.trace,
                         answers=tuple(args.answer or ()), read_line=operator_line if interactive else None,
                         progress=view.progress if view.live else None)
    camera = (args.camera[0], args.camera[1], args.camera[2] / 1000) if args.camera else None
    request = RunRequest(
        file=args.file, dialect=args.dialect, cell=args.cell, robot=args.robot, backend=args.backend,
        without=tuple(args.without or ()), options=options, gui=gui_wanted(args), report=args.report,
        save=args.save, snapshot=args.snapshot, video=args.video, fps=args.fps, trajectory=args.trajectory,
        camera=camera)

    def terminate(signum: int, _frame: object) -> None:
        raise Interrupted(signum)

    previous = signal.signal(signal.SIGTERM, terminate)
    try:
        return run_program(request, view)
    finally:
        signal.signal(signal.SIGTERM, previous)
