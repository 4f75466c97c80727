"""Parses AML text: the fast table-driven path, and Lark's tree (syntax errors → Diagnostics)."""

from __future__ import annotations

import functools
import sys
from typing import TYPE_CHECKING

from lark import Lark, Token, Tree

from robolang.checking.lalr import FastParser, extract, shipped_tables, write_table
from robolang.frontend import load_grammar, parse_or_raise
from robolang.source import SourceFile

if TYPE_CHECKING:
    from robolang.aml import nodes as n

#: The reserved words of AML (upper case).
KEYWORDS = frozenset(
    "NEW STATIC SUBR END IF THEN ELSE WHILE DO REPEAT UNTIL BEGIN RETURN AND OR NOT LT LE EQ NE GE GT".split()
)


@functools.cache
def aml_parser() -> Lark:
    """Lark's LALR parser for AML (syntax errors, REPL inputs); built once, its table cached on disk."""
    return load_grammar("aml", KEYWORDS, ("start", "expr", "stmt"))


@functools.cache
def fast_parser() -> FastParser:
    """The fast parser of AML: the shipped tables, or (when stale) those of :func:`aml_parser`."""
    return FastParser(shipped_tables("aml") or extract(aml_parser(), "aml"), KEYWORDS)


def parse_tree(source: SourceFile, start: str = "start") -> Tree[Token]:
    """Parse ``source`` into a Lark tree; raises RobolangError with one syntax Diagnostic."""
    from robolang.aml.syntax_errors import explain

    parser = aml_parser()
    return parse_or_raise(parser, source, start, lambda exc: explain(exc, source, parser))


def parse_program(source: SourceFile) -> n.Program:
    """The nodes of one AML file; raises RobolangError on a syntax error (see the AL parser)."""
    from robolang.aml.transform import FastAmlTransformer, to_program
    from robolang.checking.lalr import FastPathFailed

    try:
        program: n.Program = fast_parser().parse(source.text, source.name, FastAmlTransformer(source))
    except FastPathFailed:
        return to_program(parse_tree(source), source)
    return program


if __name__ == "__main__":  # regenerate the shipped parse table: python -m robolang.aml.parser
    sys.stdout.write(f"wrote {write_table('aml', aml_parser())}\n")
