"""The REPL's loop body, shared by the terminal UI and piped input: run an input, do a meta command.

Statements go to the :class:`~robolang.session.session.Session`; lines starting with ``:``
are meta commands (``:help`` lists them). Output goes through ``write`` (the REPL and the CLI
are the only places that print).
"""

from __future__ import annotations

import shlex
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from robolang.diagnostics import render_all
from robolang.runtime.executor import RunEvent
from robolang.session.session import JOG_AXES, Outcome, Session, SessionError
from robolang.source import SourceFile

HELP = """\
Type AL (or AML) statements; each runs as soon as it is complete. An unfinished statement
(an open BEGIN, a MOVE cut after WITH) continues on the next line; an empty line ends it.
  HERE name              record the arm's pose now in the FRAME variable name (a taught point)
  name ← INPUT(barm)     the same, written as an AL assignment
Meta commands:
  :help                  this text
  :where                 joints and tool frame of every arm (mm, degrees)
  :vars                  the session's variables and procedures with their values
  :load FILE             run a program file into the session (its declarations stay)
  :save FILE             write the variables and affixments as source a program can REQUIRE
  :record FILE.rrd       record the session from now on (rerun); :record off closes it
  :dialect [al|aml]      show or change the language (variables are dropped, the arms stay)
  :arm [NAME]            show or change the arm that HERE and jogging use
  :cell [NAME|FILE]      show or change the workcell (a fresh simulation, as :reset)
  :jog                   jog mode: move joints or the tool with keys (terminal only)
  :jog AXIS AMOUNT [station|hand]   one jog step: AXIS is a joint number (degrees or mm)
                         or x y z (mm) / rx ry rz (degrees) in the station or hand frame
  :teach                 the taught points; :teach forget [NAME] drops one (or all)
  :teach replay [SPEED]  move through the taught points (SPEED: fraction of full, default 1)
  :teach save FILE.al|FILE.aml [SPEED]   write them as a program for robolang run
  :reset                 a fresh simulation, no variables, no taught points
  :quit                  leave (Ctrl-D too); Ctrl-C stops a motion, decelerating
"""

META_COMMANDS = ("help", "where", "vars", "load", "save", "record", "dialect", "arm", "cell", "jog", "teach",
                 "reset", "quit", "exit")


@dataclass(frozen=True)
class Reply:
    """What one REPL entry did: the exit code it stands for and whether to leave."""

    code: int = 0
    leave: bool = False


class Repl:
    """Runs REPL entries against a session; ``write`` prints, ``jog_ui`` runs the key-driven jog mode."""

    def __init__(self, session: Session, write: Callable[[str], None],
                 jog_ui: Callable[[Session], None] | None = None) -> None:
        self.session = session
        self.write = write
        self.jog_ui = jog_ui

    # ---- events as they happen -------------------------------------------------------
    def on_event(self, event: RunEvent) -> None:
        """Show PRINT output, PROMPT text, monitor trips, stops, slips and loose parts as they come."""
        if event.kind in ("print", "prompt"):
            self.write(event.text)
        elif event.kind in ("monitor", "stop", "slip", "moving"):
            self.write(f"** {event.text}")

    # ---- one entry -------------------------------------------------------------------
    def entry(self, text: str, name: str | None = None, shown: SourceFile | None = None) -> Reply:
        """Run one complete entry: a meta command or statements.

        ``name`` names the input in diagnostics; ``shown`` is the text they quote for it
        (a script's whole text, when ``text`` is one entry of it padded to its line).
        """
        stripped = text.strip()
        if not stripped:
            return Reply()
        if stripped.startswith(":"):
            try:
                return self.meta(stripped[1:])
            except SessionError as exc:
                self.write(f"error: {exc}")
                return Reply(2)
        try:
            outcome = self.session.submit(text, name)
        except KeyboardInterrupt as exc:
            if getattr(exc, "signum", 2) != 2:
                raise  # SIGTERM: the session ends
            self.write("interrupted")
            return Reply(130)
        if shown is not None:
            self.session.sources[shown.name] = shown
        return self.report(outcome)

    def report(self, outcome: Outcome) -> Reply:
        """Show an outcome's diagnostics and failure; its exit code."""
        if outcome.diagnostics:
            self.write(render_all(outcome.diagnostics, self.session.sources))
        if outcome.status == "aborted":
            self.write(f"aborted: {outcome.message}")
        elif outcome.status == "interrupted":
            self.write(outcome.message)
        return Reply(outcome.exit_code)

    # ---- meta commands ---------------------------------------------------------------
    def meta(self, line: str) -> Reply:
        """Do one meta command (the text after ':')."""
        try:
            words = shlex.split(line)
        except ValueError as exc:
            raise SessionError(f"cannot read the command: {exc}") from None
        if not words:
            raise SessionError("a ':' alone is no command; :help lists them")
        name, args = words[0].lower(), words[1:]
        command = _META.get(name)
        if command is None:
            raise SessionError(f"unknown command ':{name}' (:help lists them)")
        return command(self, args)

    def _quit(self, _args: list[str]) -> Reply:
        return Reply(0, leave=True)

    def _help(self, _args: list[str]) -> Reply:
        self.write(HELP.rstrip())
        return Reply()

    def _where(self, _args: list[str]) -> Reply:
        from robolang.repl.show import where_text

        self.write(where_text(self.session.where(), self.session.arm))
        return Reply()

    def _vars(self, _args: list[str]) -> Reply:
        from robolang.repl.show import vars_text

        self.write(vars_text(self.session))
        return Reply()

    def _load(self, args: list[str]) -> Reply:
        path = Path(self._one(args, ":load FILE"))
        if not path.is_file():
            raise SessionError(f"cannot read {path}: no such file")
        try:
            outcome = self.session.load(path)
        except UnicodeDecodeError as exc:
            raise SessionError(f"cannot read {path}: it is not UTF-8 text ({exc.reason})") from None
        except OSError as exc:
            raise SessionError(f"cannot read {path}: {exc.strerror or exc}") from None
        return self.report(outcome)

    def _save(self, args: list[str]) -> Reply:
        path = Path(self._one(args, ":save FILE"))
        self.session.save(path)
        self.write(f"saved {len(self.session.variables())} variable(s) to {path}")
        return Reply()

    def _record(self, args: list[str]) -> Reply:
        what = self._one(args, ":record FILE.rrd | :record off")
        if what.lower() == "off":
            closed = self.session.record_off()
            self.write(f"recording closed: {closed}" if closed else "not recording")
        else:
            self.session.record(Path(what))
            self.write(f"recording to {what}")
        return Reply()

    def _dialect(self, args: list[str]) -> Reply:
        if args:
            self.session.switch_dialect(args[0].lower())
        self.write(f"dialect: {self.session.dialect}")
        return Reply()

    def _arm(self, args: list[str]) -> Reply:
        s = self.session
        if args:
            arm = args[0].lower()
            if arm not in s.cell.arms:
                raise SessionError(f"the cell '{s.cell.name}' has no arm {arm!r} "
                                   f"(it has: {', '.join(s.cell.arms)})")
            s.arm = arm
        self.write(f"arm: {s.arm}")
        return Reply()

    def _cell(self, args: list[str]) -> Reply:
        s = self.session
        if args:
            s.switch_cell(self._one(args, ":cell NAME|FILE"))
        self.write(f"cell: {s.cell.name} (arms: {', '.join(s.cell.arms)})")
        return Reply()

    def _reset(self, _args: list[str]) -> Reply:
        self.session.reset()
        self.write("reset: a fresh simulation")
        return Reply()

    def _one(self, args: list[str], usage: str) -> str:
        if len(args) != 1:
            raise SessionError(f"usage: {usage}")
        return args[0]

    def _jog(self, args: list[str]) -> Reply:
        s = self.session
        if not args:
            if self.jog_ui is None:
                raise SessionError("jog mode needs a terminal; use :jog AXIS AMOUNT [station|hand]")
            self.jog_ui(s)
            return Reply()
        if len(args) not in (2, 3):
            raise SessionError("usage: :jog AXIS AMOUNT [station|hand]")
        axis = args[0].lower().lstrip("j")
        if not (axis.isdigit() or axis in JOG_AXES):
            raise SessionError(f"jog axis {args[0]!r}: a joint number (J1 …) or one of {', '.join(JOG_AXES)}")
        try:
            amount = float(args[1])
        except ValueError:
            raise SessionError(f"jog amount {args[1]!r} is not a number") from None
        mode = args[2].lower() if len(args) == 3 else ("joint" if axis.isdigit() else "station")
        s.jog_by(axis, amount, mode)
        from robolang.repl.show import joint_text

        self.write(joint_text(s.cell.arms[s.arm].robot, s.executor.backend.joint_positions(s.arm)))
        return Reply()

    def _teach(self, args: list[str]) -> Reply:
        s = self.session
        from robolang.repl.show import taught_text

        if not args:
            self.write(taught_text(s.taught, s))
            return Reply()
        what, rest = args[0].lower(), args[1:]
        if what == "forget":
            s.forget(rest[0] if rest else None)
            self.write(f"{len(s.taught)} point(s) taught")
            return Reply()
        if what == "replay":
            outcome = s.replay(self._speed(rest[0]) if rest else 1.0)
            reply = self.report(outcome)
            if reply.code == 0:
                self.write(f"replayed {len(s.taught)} point(s)")
            return reply
        if what == "save":
            if not rest or len(rest) > 2:
                raise SessionError("usage: :teach save FILE.al|FILE.aml [SPEED]")
            path = Path(rest[0])
            lang = s.teach_save(path, self._speed(rest[1]) if len(rest) == 2 else 1.0)
            self.write(f"wrote {len(s.taught)} taught point(s) to {path} ({lang.upper()})")
            return Reply()
        raise SessionError(f"unknown :teach command {what!r}: use replay, save or forget")

    def _speed(self, text: str) -> float:
        try:
            return float(text)
        except ValueError:
            raise SessionError(f"speed {text!r} is not a number") from None


#: The meta commands by name (``:q`` is ``:quit``); a test checks it covers META_COMMANDS.
_META: dict[str, Callable[[Repl, list[str]], Reply]] = {
    "help": Repl._help,
    "where": Repl._where,
    "vars": Repl._vars,
    "load": Repl._load,
    "save": Repl._save,
    "record": Repl._record,
    "dialect": Repl._dialect,
    "arm": Repl._arm,
    "cell": Repl._cell,
    "jog": Repl._jog,
    "teach": Repl._teach,
    "reset": Repl._reset,
    "quit": Repl._quit,
    "exit": Repl._quit,
    "q": Repl._quit,
}
