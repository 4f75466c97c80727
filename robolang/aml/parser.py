"""Loads grammars/aml.lark once and parses AML text into a Lark tree (syntax errors → Diagnostics)."""

from __future__ import annotations

import functools

from lark import Lark, Token, Tree

from robolang.frontend import load_grammar, parse_or_raise
from robolang.source import SourceFile

#: The reserved words of AML (upper case).
KEYWORDS = frozenset(
    "NEW STATIC SUBR END IF THEN ELSE WHILE DO REPEAT UNTIL BEGIN RETURN AND OR NOT LT LE EQ NE GE GT".split()
)


@functools.cache
def aml_parser() -> Lark:
    """The LALR parser for AML, built once per process (the parse table is cached on disk)."""
    return load_grammar("aml", KEYWORDS, ("start", "expr", "stmt"))


def parse_tree(source: SourceFile, start: str = "start") -> Tree[Token]:
    """Parse ``source`` into a Lark tree; raises RobolangError with one syntax Diagnostic."""
    from robolang.aml.syntax_errors import explain

    parser = aml_parser()
    return parse_or_raise(parser, source, start, lambda exc: explain(exc, source, parser))
