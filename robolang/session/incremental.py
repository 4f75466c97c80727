"""The REPL's front end: one input at a time, checked against everything declared before it.

The dialect's own parser and checker do the work; this module keeps one checker alive for the
session (its program scope stays open), tells a complete input from one that needs more lines,
and makes a failed input leave no trace: each input is checked on a copy of the checker, which
replaces the session's only when the input has no error.
"""

from __future__ import annotations

import copy
import re
from dataclasses import dataclass, field
from typing import Any

from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from robolang.diagnostics import Diagnostic, RobolangError
from robolang.frontend import TooDeep, by_position, front_end_pass, too_deep
from robolang.ir import nodes as ir, types as t
from robolang.source import SourceFile

DIALECTS = ("al", "aml")
#: A line ending in one of these words waits for what follows, even where the grammar would
#: accept an empty statement there.
_OPEN_END = re.compile(r"(?<![\w])(THEN|ELSE|DO|BEGIN|COBEGIN)\s*$", re.IGNORECASE)


@dataclass(frozen=True)
class Increment:
    """One checked input: its IR (empty when it has errors), diagnostics and source files."""

    body: tuple[ir.Stmt, ...]
    procedures: tuple[ir.Procedure, ...]
    diagnostics: tuple[Diagnostic, ...]
    sources: dict[str, SourceFile] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        """True when there is no error (warnings allowed)."""
        return not any(d.is_error for d in self.diagnostics)


@dataclass(frozen=True)
class SessionVariable:
    """A variable the session declared (or the cell predeclared): name, IR uid, type."""

    name: str
    uid: int
    type: t.Type
    from_cell: bool


class IncrementalFrontEnd:
    """Parses and checks REPL inputs of one dialect (see the module doc)."""

    def __init__(self, dialect: str, robot: str, frames: tuple[str, ...] = ()) -> None:
        if dialect not in DIALECTS:
            raise ValueError(f"unknown dialect {dialect!r} (available: al, aml)")
        self.dialect = dialect
        self.robot = robot
        self.frames = frames
        self.inputs = 0
        self._checker: Any
        if dialect == "al":
            from robolang.al.check import Checker

            self._checker = Checker(predeclared=frames)
            self._checker.open_session()
        else:
            from robolang.aml.check import AmlChecker, JointInfo

            self._checker = AmlChecker(JointInfo.of(robot), predeclared=frames)
            self._checker.session = True

    # ---- complete or not -------------------------------------------------------------
    def needs_more(self, text: str) -> bool:
        """True when ``text`` is the start of a statement (the parse ran out of input).

        An unclosed BEGIN, a MOVE clause list cut after WITH, an open string or comment: the
        REPL reads another line. Any other syntax error is complete (and reported).
        """
        if not text.strip():
            return False
        if _OPEN_END.search(text):  # "IF c THEN" parses (an empty statement follows) but is unfinished
            return True
        try:
            self._parser().parse(text, start="start")
        except UnexpectedEOF:
            return True
        except UnexpectedToken as exc:
            return bool(exc.token.type == "$END")
        except UnexpectedCharacters as exc:
            pos = exc.pos_in_stream if exc.pos_in_stream is not None else -1
            opener = text[pos] if 0 <= pos < len(text) else ""
            closer = {'"': '"', "{": "}", "'": "'"}.get(opener)
            return closer is not None and closer not in text[pos + 1:]
        except UnexpectedInput:
            return False
        return False

    def _parser(self) -> Any:
        if self.dialect == "al":
            from robolang.al.parser import al_parser

            return al_parser()
        from robolang.aml.parser import aml_parser

        return aml_parser()

    # ---- checking ----------------------------------------------------------------------
    def check(self, text: str, name: str | None = None) -> Increment:
        """Check one input; on success the session knows what it declared."""
        self.inputs += 1
        source = SourceFile(name or f"<in {self.inputs}>", text)
        trial = self._copy()
        try:
            with front_end_pass():
                body, procedures, diagnostics, sources = self._check_with(trial, source)
        except TooDeep:
            return Increment((), (), (too_deep(source),), {source.name: source})
        result = Increment(body, procedures, by_position(diagnostics), sources)
        if result.ok:
            self._checker = trial
            return result
        return Increment((), (), result.diagnostics, sources)

    def _check_with(
        self, checker: Any, source: SourceFile
    ) -> tuple[tuple[ir.Stmt, ...], tuple[ir.Procedure, ...], list[Diagnostic], dict[str, SourceFile]]:
        if self.dialect == "al":
            from robolang.al.loader import load

            loaded = load(source)
            if loaded.program is None or any(d.is_error for d in loaded.diagnostics):
                return (), (), list(loaded.diagnostics), loaded.sources
            checker.diagnostics = list(loaded.diagnostics)
            body, procedures = checker.check_increment(loaded.program)
            return body, procedures, list(checker.diagnostics), loaded.sources
        from robolang.aml.parser import parse_tree
        from robolang.aml.transform import to_program

        sources = {source.name: source}
        try:
            program = to_program(parse_tree(source), source)
        except RobolangError as exc:
            return (), (), list(exc.diagnostics), sources
        checker.diagnostics = []
        body, procedures = checker.check_increment(program)
        return body, procedures, list(checker.diagnostics), sources

    def _copy(self) -> Any:
        """A deep copy of the session's checker that shares what no input changes.

        The prelude scope (units, constants, devices) and the IR of procedures are never
        mutated, so they are shared; the rest is a few hundred small objects (about a
        millisecond).
        """
        checker = self._checker
        memo: dict[int, Any] = {id(p): p for p in checker.procedures}
        if self.dialect == "al":
            memo[id(checker.scopes[0])] = checker.scopes[0]
        return copy.deepcopy(checker, memo)

    # ---- what the session knows --------------------------------------------------------
    def variables(self) -> list[SessionVariable]:
        """The session's variables in the order they were declared, the cell's frames first."""
        from robolang.checking import VarSym

        out: list[SessionVariable] = []
        if self.dialect == "al":
            scopes = self._checker.scopes
            cell = [s for s in scopes[0].names.values() if isinstance(s, VarSym) and s.span.file == "<cell>"]
            names = list(scopes[-1].names.values())
        else:
            g = self._checker.globals.names.values()
            cell = [s for s in g if isinstance(s, VarSym) and s.span.file == "<cell>"]
            names = [s for s in g if not (isinstance(s, VarSym) and s.span.file == "<cell>")]
        for sym in cell:
            out.append(SessionVariable(sym.name, sym.uid, sym.type, True))
        for sym in sorted((s for s in names if isinstance(s, VarSym)), key=lambda s: s.uid):
            out.append(SessionVariable(sym.name, sym.uid, sym.type, False))
        return out

    def procedures(self) -> list[str]:
        """Names of the procedures (AL) or SUBRs (AML) the session defined."""
        if self.dialect == "al":
            from robolang.al.check import ProcSym

            return sorted(s.name for s in self._checker.scopes[-1].names.values() if isinstance(s, ProcSym))
        return sorted(s.name for s in self._checker.subrs.values())

    def words(self) -> list[str]:
        """Everything worth completing: keywords, built-ins, units, devices, variables."""
        if self.dialect == "al":
            from robolang.al.keywords import KEYWORDS
            from robolang.al.prelude import CONSTANTS, DEVICES, FUNCTIONS, UNIT_NAMES

            words = set(KEYWORDS) | set(FUNCTIONS) | set(DEVICES) | set(UNIT_NAMES)
            words |= {c.name for c in CONSTANTS.values()}
        else:
            from robolang.aml.parser import KEYWORDS as AML_KEYWORDS
            from robolang.aml.prelude import ROUTINES

            words = set(AML_KEYWORDS) | set(ROUTINES)
        words |= {v.name for v in self.variables()}
        words |= set(self.procedures())
        words.add("HERE")
        return sorted(words, key=str.lower)
