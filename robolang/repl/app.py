"""``robolang repl``: the prompt_toolkit terminal, the jog mode, and the piped (script) mode.

On a terminal the REPL is a prompt_toolkit session: multi-line input (Enter runs a complete
statement and continues an unfinished one), persistent history, completion and highlighting.
With piped input (``robolang repl < script.al``) it reads the script line by line with no UI
and stops at the first entry that fails, exiting with that entry's code, as ``robolang run``
would.
"""

from __future__ import annotations

import os
import re
import sys
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Any, TextIO

from prompt_toolkit.completion import Completer, Completion, PathCompleter
from prompt_toolkit.document import Document

from robolang.repl.core import META_COMMANDS, Repl, Reply
from robolang.session.session import STEPS_DEG, STEPS_MM, Session, SessionError
from robolang.source import SourceFile

_WORD = re.compile(r"[A-Za-z_][A-Za-z_0-9]*$")


# ---- piped input -------------------------------------------------------------------------
#: A line that starts with one of these goes on with the statement before it (piped input).
_CONTINUES = re.compile(r"^\s*(WITH|VIA|THEN|ELSE|DO|STEP|UNTIL|WHERE|WRT|AND|OR|ON|DIRECTLY)\b|^\s*[-+*/]",
                        re.IGNORECASE)


def run_piped(repl: Repl, lines: Iterable[str], name: str = "<stdin>", keep_going: bool = False) -> int:
    """Run a script: an entry ends where a statement is complete (or at an empty line).

    A complete statement still goes on when the next line starts with a clause word (WITH,
    VIA, THEN, ELSE, DO, …), as a MOVE's clauses often do. Diagnostics point into the script
    itself (``<stdin>:12:5``). Returns 0, or the code of the first entry that failed (1 check
    error, 2 meta command, 3 run-time error or ABORT, 130 interrupted). With ``keep_going``
    a failed entry does not stop the script (the REPL's behaviour on a terminal); the exit
    code is still that of the first failure.
    """
    first_failure = 0
    session = repl.session
    seen: list[str] = []
    buffer: list[str] = []
    start = 1
    source = iter(lines)
    pending: list[str] = []

    def next_line() -> str | None:
        if pending:
            return pending.pop()
        return next(source, None)

    def peek() -> str | None:
        if not pending:
            line = next(source, None)
            if line is None:
                return None
            pending.append(line)
        return pending[-1]

    while (line := next_line()) is not None:
        seen.append(line)
        if not buffer and line.strip().startswith(":"):
            reply = repl.entry(line)
            start = len(seen) + 1
        else:
            buffer.append(line)
            text = "".join(buffer)
            if line.strip() and session.needs_more(text):
                continue
            following = peek() if line.strip() else None
            if following is not None and _CONTINUES.match(following):
                continue
            reply = _script_entry(repl, text, name, start, seen)
            buffer, start = [], len(seen) + 1
        if reply.leave:
            return first_failure
        if reply.code:
            if not keep_going or reply.code >= 128:
                return reply.code
            first_failure = first_failure or reply.code
    if buffer and "".join(buffer).strip():
        reply = _script_entry(repl, "".join(buffer), name, start, seen)
        first_failure = first_failure or reply.code
    return first_failure


def _script_entry(repl: Repl, text: str, name: str, first_line: int, seen: list[str]) -> Reply:
    padded = "\n" * (first_line - 1) + text  # spans then count lines of the whole script
    whole = SourceFile(name, "".join(seen))
    return repl.entry(padded, name=name, shown=whole)


# ---- the terminal ------------------------------------------------------------------------
def history_file() -> Path:
    """Where the input history is kept: $ROBOLANG_HISTORY, else ~/.robolang_history."""
    env = os.environ.get("ROBOLANG_HISTORY")
    return Path(env) if env else Path.home() / ".robolang_history"


def run_interactive(repl: Repl) -> int:
    """The prompt_toolkit REPL; returns 0 when the user leaves (Ctrl-D or :quit)."""
    from prompt_toolkit import PromptSession
    from prompt_toolkit.history import FileHistory, InMemoryHistory
    from prompt_toolkit.key_binding import KeyBindings
    from prompt_toolkit.lexers import DynamicLexer, PygmentsLexer

    from robolang.repl.lexers import AlLexer, AmlLexer

    session = repl.session
    keys = KeyBindings()

    @keys.add("enter")
    def _enter(event: Any) -> None:
        buf = event.current_buffer
        text = buf.document.text
        if text.lstrip().startswith(":") or text.endswith("\n") or not session.needs_more(text):
            buf.validate_and_handle()
        else:
            buf.insert_text("\n")

    @keys.add("escape", "enter")
    def _force(event: Any) -> None:  # Alt-Enter (Esc Enter): run it as it is
        event.current_buffer.validate_and_handle()

    lexers = {"al": PygmentsLexer(AlLexer), "aml": PygmentsLexer(AmlLexer)}
    try:
        history: Any = FileHistory(str(history_file()))
        history.load_history_strings  # noqa: B018  (the file is opened lazily; fail here, not later)
    except OSError:
        history = InMemoryHistory()

    def toolbar() -> str:
        rec = f"  recording {session.recording}" if session.recording else ""
        return (f" {session.dialect.upper()}  cell {session.cell.name}  {session.backend_name}  "
                f"arm {session.arm}  t = {session.time:.2f} s{rec}   :help  Ctrl-D quits")

    prompt: Any = PromptSession(
        history=history,
        lexer=DynamicLexer(lambda: lexers[session.dialect]),
        completer=SessionCompleter(session),
        multiline=True,
        key_bindings=keys,
        prompt_continuation=lambda width, _n, _soft: "." * (width - 1) + " ",
        bottom_toolbar=toolbar,
        complete_while_typing=False,
    )
    while True:
        try:
            text = prompt.prompt(f"{session.dialect}> ")
        except KeyboardInterrupt as exc:
            if getattr(exc, "signum", 2) != 2:
                raise  # SIGTERM: the session ends
            continue  # Ctrl-C at the prompt drops the line
        except EOFError:
            break
        reply = repl.entry(text)
        if reply.leave:
            break
    return 0


class SessionCompleter(Completer):
    """Completes keywords, built-ins, units, devices and the session's names; meta commands after ':'."""

    def __init__(self, session: Session) -> None:
        self.session = session

    def get_completions(self, document: Any, complete_event: Any) -> Iterator[Any]:
        """Words that start with the one before the cursor (any case)."""
        before = document.text_before_cursor
        if before.lstrip().startswith(":"):
            parts = before.lstrip()[1:].split(" ")
            if len(parts) == 1:
                for cmd in META_COMMANDS:
                    if cmd.startswith(parts[0].lower()):
                        yield Completion(cmd, -len(parts[0]))
            elif parts[0].lower() in ("load", "save", "record", "teach"):
                yield from PathCompleter().get_completions(
                    Document(parts[-1], len(parts[-1])), complete_event)
            return
        match = _WORD.search(before)
        if match is None:
            return
        word = match.group(0)
        for w in self.session.words():
            if w.lower().startswith(word.lower()) and w.lower() != word.lower():
                yield Completion(w, -len(word))


# ---- jog mode ----------------------------------------------------------------------------
def jog_mode(session: Session) -> None:
    """Jog the arm with keys until Enter (or q / Esc): see docs/pages/repl.md for the keys."""
    from prompt_toolkit.application import Application
    from prompt_toolkit.layout import HSplit, Layout, Window
    from prompt_toolkit.layout.controls import FormattedTextControl

    from robolang.repl.show import jog_status

    jog = _Jog(session)
    control = FormattedTextControl(lambda: jog_status(session, jog.state, jog.message))
    app: Any = Application(layout=Layout(HSplit([Window(control)])), key_bindings=_jog_keys(jog),
                           full_screen=False)
    app.run()


class _Jog:
    """What jog mode's keys do: select an axis, move along it, change the mode or the step, teach."""

    def __init__(self, session: Session) -> None:
        self.session = session
        self.state = session.jog
        self.message = ""  # the status line's last word (an error starts with "!")

    def move(self, sign: float) -> None:
        state = self.state
        rotary = (state.mode == "joint" and _rotary(self.session, state.axis)) or state.axis.startswith("r")
        amount = sign * (state.step_deg if rotary else state.step_mm)
        try:
            self.session.jog_by(state.axis, amount, state.mode)
            self.message = ""
        except SessionError as exc:
            self.message = f"! {exc}"

    def select(self, axis: str) -> None:
        if axis.isdigit():
            self.state.mode, self.state.axis = "joint", axis
        else:
            if self.state.mode == "joint":
                self.state.mode = "station"
            self.state.axis = axis
        self.message = ""

    def next_mode(self) -> None:
        state = self.state
        order = ("joint", "station", "hand")
        state.mode = order[(order.index(state.mode) + 1) % 3]
        if state.mode == "joint" and not state.axis.isdigit():
            state.axis = "1"
        elif state.mode != "joint" and state.axis.isdigit():
            state.axis = "x"

    def resize(self, direction: int) -> None:
        i = min(len(STEPS_MM) - 1, max(0, _nearest(STEPS_MM, self.state.step_mm) + direction))
        self.state.step_mm, self.state.step_deg = STEPS_MM[i], STEPS_DEG[i]

    def here(self) -> None:
        name = f"p{len(self.session.taught) + 1}"
        outcome = self.session.here(name)
        self.message = f"taught {name}" if outcome.exit_code == 0 else f"! {outcome.message}"


def _jog_keys(jog: _Jog) -> Any:
    """Jog mode's key bindings (prompt_toolkit ``KeyBindings``)."""
    from prompt_toolkit.key_binding import KeyBindings

    keys = KeyBindings()
    for digit in "123456789":
        keys.add(digit)(lambda _e, d=digit: jog.select(d))
    for key, axis in (("x", "x"), ("y", "y"), ("z", "z"), ("a", "rx"), ("b", "ry"), ("c", "rz")):
        keys.add(key)(lambda _e, a=axis: jog.select(a))
    for key in ("+", "=", "right", "up"):
        keys.add(key)(lambda _e: jog.move(+1.0))
    for key in ("-", "left", "down"):
        keys.add(key)(lambda _e: jog.move(-1.0))
    keys.add("m")(lambda _e: jog.next_mode())
    keys.add("[")(lambda _e: jog.resize(-1))
    keys.add("]")(lambda _e: jog.resize(+1))
    keys.add("h")(lambda _e: jog.here())
    for key in ("enter", "q", "escape", "c-c", "c-d"):
        keys.add(key)(lambda event: event.app.exit())
    return keys


def _rotary(session: Session, axis: str) -> bool:
    robot = session.cell.arms[session.arm].robot
    return axis.isdigit() and 1 <= int(axis) <= robot.dof and bool(robot.revolute[int(axis) - 1])


def _nearest(values: tuple[float, ...], value: float) -> int:
    return min(range(len(values)), key=lambda i: abs(values[i] - value))


def is_terminal(stream: TextIO) -> bool:
    """True when ``stream`` is an interactive terminal."""
    try:
        return stream.isatty()
    except (AttributeError, ValueError):
        return False


def stdin_lines() -> Iterator[str]:
    """Lines of standard input, read as they come (so a pipe from a live process works)."""
    while True:
        line = sys.stdin.readline()
        if not line:
            return
        yield line
