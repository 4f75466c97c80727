"""Loads grammars/al.lark once and parses AL text into a Lark tree (syntax errors → Diagnostics).

The post-lexer here does the two things a grammar cannot: it makes keywords case-insensitive
(a NAME whose upper-case spelling is a keyword becomes that keyword), and it recognises the
seed's layout where a ``;`` ends a line but the statement goes on (``... TO A;`` newline
``WITH DURATION = 5*segundos;``, and ``ON c;`` newline ``DO ABORT(...)``).
"""

from __future__ import annotations

import functools
from collections.abc import Iterator

from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from robolang.diagnostics import Diagnostic, RobolangError
from robolang.resources import grammar_path
from robolang.source import SourceFile, Span

#: Reserved words of AL (upper case). They cannot be used as names.
KEYWORDS = frozenset(
    """BEGIN END IF THEN ELSE FOR STEP UNTIL DO WHILE CASE OF COBEGIN COEND RETURN SIGNAL WAIT
    PAUSE ABORT STOP ON DEFER ENABLE DISABLE MOVE TO VIA WHERE WITH DIRECTLY IN OPEN CLOSE CENTER
    AFFIX UNFIX AT RIGIDLY NONRIGIDLY FROM AND OR NOT WRT PRINT PROMPT REQUIRE SCALAR VECTOR ROT
    FRAME TRANS EVENT ARRAY PROCEDURE DIMENSION VALUE REFERENCE""".split()
)

_CONTINUES_ALWAYS = frozenset({"WITH", "VIA"})


class _KeywordsAndContinuations:
    """Post-lexer: keyword re-typing and the seed's ``;`` continuations (stateless per parse)."""

    always_accept = ("NAME",)

    def process(self, stream: Iterator[Token]) -> Iterator[Token]:
        pending_on = 0
        held: Token | None = None
        for tok in stream:
            if tok.type == "NAME":
                upper = tok.value.upper()
                if upper in KEYWORDS:
                    tok = Token.new_borrow_pos(upper, tok.value, tok)
            if held is not None:
                if tok.type in _CONTINUES_ALWAYS or (tok.type == "DO" and pending_on > 0):
                    held = Token.new_borrow_pos("CONT_SEMI", held.value, held)
                yield held
                held = None
            if tok.type == "ON":
                pending_on += 1
            elif tok.type == "DO" and pending_on > 0:
                pending_on -= 1
            if tok.type == "SEMICOLON":
                held = tok
                continue
            yield tok
        if held is not None:
            yield held


@functools.cache
def al_parser() -> Lark:
    """The cached LALR parser for AL (built once per process)."""
    return Lark.open(
        str(grammar_path("al")),
        parser="lalr",
        lexer="basic",
        postlex=_KeywordsAndContinuations(),
        propagate_positions=True,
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


def token_span(tok: Token, source: SourceFile) -> Span:
    """The span of one token."""
    line = tok.line if tok.line is not None else 1
    col = tok.column if tok.column is not None else 1
    end_line = tok.end_line if tok.end_line is not None else line
    end_col = tok.end_column if tok.end_column is not None else col + len(tok.value)
    return Span(source.name, line, col, end_line, end_col)


__all__ = [
    "KEYWORDS",
    "UnexpectedCharacters",
    "UnexpectedEOF",
    "UnexpectedToken",
    "al_parser",
    "parse_tree",
    "token_span",
]
