"""The task-level language: source → Lark tree → task statements (see docs/pages/task-level.md).

A task file names its world (a workcell whose objects are modelled in GDP), describes world
states as relations between the objects' features — ``STATE B: (Bloque1_cara1 AGAINST Mesa)
(Bloque2_cara1 AGAINST Bloque1_cara3);`` — and asks for them (``ACHIEVE B;``) or states tasks
(``PLACE x ON y …;``, ``DRIVE IN …;``). Syntax errors are E920 diagnostics.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass, field
from pathlib import Path

from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedInput

from robolang.diagnostics import Diagnostic, RobolangError, error, warning
from robolang.frontend import load_grammar, node_span, syntax_error
from robolang.source import SourceFile, Span

KEYWORDS = frozenset("WORLD STATE ACHIEVE FROM PLACE ON SUCH THAT IS ALIGNED WITH DRIVE IN AT TORQUE USING "
                     "AGAINST EQ FEATURE".split())


@functools.cache
def task_parser() -> Lark:
    """The LALR parser for task files, built once per process."""
    return load_grammar("task", KEYWORDS, ("start",))


@dataclass(frozen=True)
class Name:
    """A name as written, with its place."""

    text: str
    span: Span


@dataclass(frozen=True)
class Relation:
    """``(left WORD right)``: AGAINST, ON, ALIGNED or IN."""

    left: Name
    word: str
    right: Name
    span: Span


@dataclass(frozen=True)
class State:
    """``STATE name: relations;``."""

    name: Name
    relations: tuple[Relation, ...]
    span: Span


@dataclass(frozen=True)
class Achieve:
    """``ACHIEVE goal [FROM start];``: from the world as it is (or as state ``start`` says)."""

    goal: Name
    start: Name | None
    span: Span


@dataclass(frozen=True)
class Place:
    """``PLACE obj ON support [SUCH THAT feature IS ALIGNED WITH feature];``."""

    obj: Name
    support: Name
    aligned: tuple[Name, Name] | None
    span: Span


@dataclass(frozen=True)
class Drive:
    """``DRIVE IN obj AT feature SUCH THAT TORQUE IS EQ amount unit USING tool;``."""

    obj: Name
    at: Name
    torque: float
    unit: Name
    tool: Name
    span: Span


Statement = Achieve | Place | Drive


@dataclass(frozen=True)
class TaskFile:
    """A parsed task file: its world, its states by name, its statements in order."""

    world: Name | None
    states: dict[str, State]
    statements: tuple[Statement, ...]
    source: SourceFile
    warnings: tuple[Diagnostic, ...] = ()
    features: dict[str, Name] = field(default_factory=dict)  # FEATURE names (lower case) → face


#: How task syntax errors name the tokens they expected.
_READABLE = {"SEMICOLON": "';'", "NAME": "a name", "LPAR": "'('", "RPAR": "')'", "COLON": "':'",
             "STRING": "a quoted cell name", "NUMBER": "a number"}


_BAD_CHARACTER = "task files name features with letters, digits and _; comments start with --"


def _syntax(exc: UnexpectedInput, source: SourceFile) -> Diagnostic:
    return syntax_error(exc, source, "E920", _READABLE, 6, lambda _ch: _BAD_CHARACTER, "a ';' missing?")


#: The largest torque a DRIVE IN may ask for, in its own unit.
MAX_AMOUNT = 1e6
_WHOLE = re.compile(r"\d+")
_FRACTION = re.compile(r"\d+([eE][-+]?\d+)?")


def _amount(amount: Tree[Token], source: SourceFile) -> tuple[float, Diagnostic | None]:
    """A DRIVE IN's torque amount, and W920 when it was written with a decimal comma.

    ``12.5``, ``1.25e1`` and the seed's ``12,5`` (digits, a comma, digits, an optional exponent:
    ``12,5e1`` is 125) are numbers; ``1e3,0`` or ``1.5,2`` are E920, an amount that is not
    positive or above :data:`MAX_AMOUNT` is E929.
    """
    span = node_span(source, amount)
    parts = [str(t) for t in amount.children if isinstance(t, Token)]
    comma = None
    if len(parts) > 1:
        whole, fraction = parts
        if not (_WHOLE.fullmatch(whole) and _FRACTION.fullmatch(fraction)):
            raise RobolangError([error(
                "E920", f"'{whole},{fraction}' is not a number: a decimal comma goes between the whole "
                "number and the digits of its fraction", span,
                hint="write the amount with a decimal point, like 12.5 or 1.25e1")])
        text = f"{whole}.{fraction}"
        value = float(text)
        comma = warning("W920", f"'{whole},{fraction}' read as {value:g} (a decimal comma)", span,
                        hint=f"write {text}")
    else:
        value = float(parts[0])
    if not 0 < value <= MAX_AMOUNT:
        shown = parts[0] if len(parts) == 1 else ",".join(parts)
        shown = shown if len(shown) <= 20 else f"{shown[:12]}… ({len(shown)} characters)"
        raise RobolangError([error("E929", f"the torque must be a positive amount up to {MAX_AMOUNT:.0f}, "
                                   f"not {shown}", span)])
    return value, comma


def parse(source: SourceFile) -> TaskFile:
    """Parse a task file; raises RobolangError (E920, E921) for syntax errors and repeated names."""
    try:
        tree = task_parser().parse(source.text, start="start")
    except UnexpectedInput as exc:
        raise RobolangError([_syntax(exc, source)]) from None
    world: Name | None = None
    states: dict[str, State] = {}
    statements: list[Statement] = []
    warnings: list[Diagnostic] = []
    features: dict[str, Name] = {}

    def name(tok: Token) -> Name:
        return _name(tok, source)

    for item in tree.children:
        assert isinstance(item, Tree)
        toks = [c for c in item.children if isinstance(c, Token) and c.type in ("NAME", "STRING")]
        if item.data == "world":
            if world is not None:
                raise RobolangError([error("E921", "a task file names one WORLD", node_span(source, item))])
            world = Name(str(toks[0])[1:-1], node_span(source, toks[0]))
        elif item.data == "state":
            st = _state(item, toks[0], source)
            key = st.name.text.lower()
            if key in states:
                raise RobolangError([error("E921", f"the state {st.name.text} is described twice",
                                           st.name.span, notes=((states[key].name.span, "first here"),))])
            states[key] = st
        elif item.data == "achieve":
            statements.append(Achieve(name(toks[0]), name(toks[1]) if len(toks) > 1 else None,
                                      node_span(source, item)))
        elif item.data == "place":
            aligned = (name(toks[2]), name(toks[3])) if len(toks) == 4 else None
            statements.append(Place(name(toks[0]), name(toks[1]), aligned, node_span(source, item)))
        elif item.data == "feature":
            alias, face = name(toks[0]), name(toks[1])
            if alias.text.lower() in features:
                raise RobolangError([error("E921", f"the feature {alias.text} is named twice", alias.span)])
            features[alias.text.lower()] = face
        elif item.data == "drive":
            drive, comma = _drive(item, toks, source)
            warnings.extend([comma] if comma is not None else [])
            statements.append(drive)
    return TaskFile(world, states, tuple(statements), source, tuple(warnings), features)


def _state(item: Tree[Token], name_tok: Token, source: SourceFile) -> State:
    """A STATE and its relations."""
    relations = []
    for rel in item.children:
        if isinstance(rel, Tree) and rel.data == "relation":
            left, word_tree, right = rel.children
            assert isinstance(left, Token) and isinstance(right, Token)
            assert isinstance(word_tree, Tree)
            word = str(word_tree.children[0]).upper()
            relations.append(Relation(_name(left, source), word, _name(right, source),
                                      node_span(source, rel)))
    return State(_name(name_tok, source), tuple(relations), node_span(source, item))


def _drive(item: Tree[Token], toks: list[Token], source: SourceFile) -> tuple[Drive, Diagnostic | None]:
    """A DRIVE IN statement, and the warning for a decimal comma in its amount (or None)."""
    amount = next(c for c in item.children if isinstance(c, Tree) and c.data == "amount")
    value, comma = _amount(amount, source)
    obj, at, unit, tool = (_name(t, source) for t in toks)
    return Drive(obj, at, value, unit, tool, node_span(source, item)), comma


def _name(tok: Token, source: SourceFile) -> Name:
    return Name(str(tok), node_span(source, tok))


def parse_file(path: Path) -> TaskFile:
    """Read and parse a task file; raises OSError if unreadable."""
    return parse(SourceFile.read(path))
