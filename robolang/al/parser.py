"""Loads grammars/al.lark once and parses AL text into a Lark tree (syntax errors → Diagnostics)."""

from __future__ import annotations

import functools

from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedInput

from robolang.al.keywords import KEYWORDS
from robolang.diagnostics import Diagnostic, RobolangError
from robolang.resources import grammar_path
from robolang.source import SourceFile


def _keyword(tok: Token) -> Token:
    """Lexer callback: a NAME spelt like a keyword (in any case) is that keyword.

    A dictionary look-up per name; Lark's own case-insensitive string terminals cost a regular
    expression match per name, which made lexing a third slower.
    """
    upper = tok.value.upper()
    if upper in KEYWORDS:
        tok.type = upper
    return tok


@functools.cache
def al_parser() -> Lark:
    """The LALR parser for AL, built once per process (the parse table is cached on disk)."""
    return Lark.open(
        str(grammar_path("al")),
        parser="lalr",
        lexer="basic",
        propagate_positions=True,
        lexer_callbacks={"NAME": _keyword},
        maybe_placeholders=False,
        start=["start", "expr", "stmt"],
        cache=True,  # a pickled parse table in the temp folder, keyed by a hash of the grammar
    )


def parse_tree(source: SourceFile, start: str = "start") -> Tree[Token]:
    """Parse ``source`` into a Lark tree; raises RobolangError with one syntax Diagnostic."""
    from robolang.al.syntax_errors import explain

    parser = al_parser()
    try:
        return parser.parse(source.text, start=start)
    except UnexpectedInput as exc:
        diagnostic: Diagnostic = explain(exc, source, parser, start)
        raise RobolangError([diagnostic]) from None
