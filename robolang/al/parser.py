"""Parses AL text: the fast table-driven path, and Lark's tree (syntax errors → Diagnostics)."""

from __future__ import annotations

import functools
import sys
from typing import TYPE_CHECKING

from lark import Lark, Token, Tree

from robolang.al.keywords import KEYWORDS
from robolang.checking.lalr import FastParser, extract, shipped_tables, write_table
from robolang.frontend import load_grammar, parse_or_raise
from robolang.source import SourceFile

if TYPE_CHECKING:
    from robolang.al import nodes as n
    from robolang.diagnostics import Diagnostic


@functools.cache
def al_parser() -> Lark:
    """Lark's LALR parser for AL (syntax errors, REPL inputs); built once, its table cached on disk."""
    return load_grammar("al", KEYWORDS, ("start", "expr", "stmt"))


@functools.cache
def fast_parser() -> FastParser:
    """The fast parser of AL: the shipped tables, or (when stale) those of :func:`al_parser`."""
    return FastParser(shipped_tables("al") or extract(al_parser(), "al"), KEYWORDS)


def parse_tree(source: SourceFile, start: str = "start") -> Tree[Token]:
    """Parse ``source`` into a Lark tree; raises RobolangError with one syntax Diagnostic."""
    from robolang.al.syntax_errors import explain

    parser = al_parser()
    return parse_or_raise(parser, source, start, lambda exc: explain(exc, source, parser, start))


def parse_program(source: SourceFile) -> tuple[n.Program, list[Diagnostic]]:
    """The nodes of one file and its syntactic warnings; raises RobolangError on a syntax error.

    The fast path builds the nodes as it parses; where it gives up (a syntax error, a
    diagnostic of the transformer, very deep nesting) Lark's tree path decides, so that the
    diagnostics are Lark's and the catalogue's.
    """
    from robolang.al.transform import FastAlTransformer, to_program
    from robolang.checking.lalr import FastPathFailed

    transformer = FastAlTransformer(source)
    try:
        program: n.Program = fast_parser().parse(source.text, source.name, transformer)
    except FastPathFailed:
        return to_program(parse_tree(source), source)
    return program, transformer.diagnostics


if __name__ == "__main__":  # regenerate the shipped parse table: python -m robolang.al.parser
    sys.stdout.write(f"wrote {write_table('al', al_parser())}\n")
