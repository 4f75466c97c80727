"""Loads grammars/al.lark once and parses AL text into a Lark tree (syntax errors → Diagnostics)."""

from __future__ import annotations

import functools

from lark import Lark, Token, Tree

from robolang.al.keywords import KEYWORDS
from robolang.frontend import load_grammar, parse_or_raise
from robolang.source import SourceFile


@functools.cache
def al_parser() -> Lark:
    """The LALR parser for AL, built once per process (the parse table is cached on disk)."""
    return load_grammar("al", KEYWORDS, ("start", "expr", "stmt"))


def parse_tree(source: SourceFile, start: str = "start") -> Tree[Token]:
    """Parse ``source`` into a Lark tree; raises RobolangError with one syntax Diagnostic."""
    from robolang.al.syntax_errors import explain

    parser = al_parser()
    return parse_or_raise(parser, source, start, lambda exc: explain(exc, source, parser, start))
