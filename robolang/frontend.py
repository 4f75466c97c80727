"""What the AL, AML, GDP and task front ends share: Lark set-up, span conversion, syntax errors.

Each language keeps its own grammar and syntax tree; this module holds the few pieces that
would otherwise be written twice: loading a grammar with case-insensitive keywords, turning
Lark positions into :class:`~robolang.source.Span`, one diagnostic for a Lark syntax error, and
the recursion guard of a parse-and-check. It does not depend on the IR: what the AL and AML
checkers share is in :mod:`robolang.checking`.
"""

from __future__ import annotations

import contextlib
import difflib
import gc
import sys
from collections.abc import Callable, Iterable, Iterator, Mapping
from typing import Any

import lark
from lark import Lark, Token, Transformer, Tree
from lark.exceptions import UnexpectedCharacters, UnexpectedInput, UnexpectedToken, VisitError
from lark.tree import Meta

from robolang.diagnostics import Diagnostic, RobolangError, error
from robolang.resources import grammar_path, private_cache_file
from robolang.source import SourceFile, Span


def keyword_retyper(keywords: frozenset[str]) -> Callable[[Token], Token]:
    """A lexer callback: a NAME spelt like a keyword (in any case) becomes that keyword.

    A dictionary look-up per name; Lark's own case-insensitive string terminals cost a regular
    expression match per name, which made lexing a third slower.
    """

    def retype(tok: Token) -> Token:
        upper = tok.value.upper()
        if upper in keywords:
            tok.type = upper
        return tok

    return retype


def load_grammar(name: str, keywords: frozenset[str], starts: Iterable[str]) -> Lark:
    """The LALR parser of ``grammars/<name>.lark`` (its parse table is cached on disk).

    Building AL's table takes about a second, so Lark keeps it as a pickle, checked against a
    hash of the grammar and the options. A pickle runs code when it is read, so the cache file
    lives only in a folder that the user alone can write (:func:`private_cache_file`), never at
    Lark's default, a predictable path in the shared temp folder that another user could plant.
    """
    cache = private_cache_file(f"{name}.lark-{lark.__version__}.cache")
    return Lark.open(
        str(grammar_path(name)),
        parser="lalr",
        lexer="basic",
        propagate_positions=True,
        maybe_placeholders=False,
        lexer_callbacks={"NAME": keyword_retyper(keywords)},
        start=list(starts),
        cache=str(cache) if cache is not None else False,
    )


def parse_or_raise(parser: Lark, source: SourceFile, start: str,
                   explain: Callable[[UnexpectedInput], Diagnostic]) -> Tree[Token]:
    """``source`` parsed from the rule ``start``; a syntax error raises RobolangError with ``explain``'s."""
    try:
        return parser.parse(source.text, start=start)
    except UnexpectedInput as exc:
        raise RobolangError([explain(exc)]) from None


def meta_span(source: SourceFile, meta: Meta) -> Span:
    """The span of a rule's Lark meta (an empty rule: the end of the file)."""
    if getattr(meta, "empty", True):
        return source.end_span()
    return Span(source.name, meta.line, meta.column, meta.end_line, meta.end_column)


def token_span(source: SourceFile, tok: Token) -> Span:
    """The span of a token."""
    line = tok.line or 1
    col = tok.column or 1
    return Span(source.name, line, col, tok.end_line or line, tok.end_column or col + len(tok))


def node_span(source: SourceFile, node: Tree[Token] | Token) -> Span:
    """The span of a token or of a rule's tree."""
    return token_span(source, node) if isinstance(node, Token) else meta_span(source, node.meta)


def syntax_error(exc: UnexpectedInput, source: SourceFile, code: str, readable: Mapping[str, str],
                 listed: int, character_hint: Callable[[str], str | None], end_hint: str) -> Diagnostic:
    """One diagnostic for a Lark syntax error in a small language (GDP, task files).

    A character no token starts with (``character_hint`` may explain it), an unexpected token
    with up to ``listed`` of the expected ones in words (``readable``), or the end of the file.
    """
    if isinstance(exc, UnexpectedCharacters):
        span = Span(source.name, exc.line or 1, exc.column or 1, exc.line or 1, (exc.column or 1) + 1)
        ch = source.text[exc.pos_in_stream] if exc.pos_in_stream is not None else "?"
        return error(code, f"unexpected character {ch!r}", span, character_hint(ch))
    if isinstance(exc, UnexpectedToken) and exc.token.type != "$END":
        tok = exc.token
        want = [readable.get(w, w) for w in sorted(exc.accepts or exc.expected)][:listed]
        return error(code, f"unexpected '{tok}' here", token_span(source, tok),
                     f"expected {' or '.join(want)}" if want else None)
    return error(code, "the file ends in the middle of a statement", source.end_span(), hint=end_hint)


def point_span(source: SourceFile, line: int | None, column: int | None, length: int = 1) -> Span:
    """``length`` characters (at least one) at ``line``:``column``; no line: the end of the file."""
    if not line or line < 1:
        return source.end_span()
    col = column or 1
    return Span(source.name, line, col, line, col + max(length, 1))


def unlexable(exc: UnexpectedCharacters, source: SourceFile) -> tuple[str, Span]:
    """The character no token starts with ("?" past the end of the text) and its position."""
    pos = exc.pos_in_stream or 0
    ch = source.text[pos] if pos < len(source.text) else "?"
    return ch, point_span(source, exc.line, exc.column)


def unclosed_string(quote: str, span: Span) -> Diagnostic:
    """E105: a string opened by ``quote`` is never closed."""
    return error("E105", "a string that is never closed", span,
                 hint=f"a string ends with {quote} on the same line; write {quote * 2} for a quote inside it")


def explain_unexpected(exc: UnexpectedInput, source: SourceFile,
                       bad_character: Callable[[UnexpectedCharacters], Diagnostic],
                       bad_token: Callable[[UnexpectedToken, Span, set[str]], Diagnostic]) -> Diagnostic:
    """One diagnostic for a Lark error in an AL or AML program.

    A character no token starts with goes to ``bad_character``; an unexpected token to
    ``bad_token`` with its span (the end of the file for Lark's $END) and the terminals that
    could have stood there; anything else is the end of the file (E100).
    """
    if isinstance(exc, UnexpectedCharacters):
        return bad_character(exc)
    if not isinstance(exc, UnexpectedToken):
        return error("E100", "unexpected end of the file", source.end_span())
    tok = exc.token
    at_end = tok.type == "$END"
    span = source.end_span() if at_end else point_span(source, tok.line, tok.column, len(tok.value))
    return bad_token(exc, span, set(exc.accepts or exc.expected))


def unexpected_token(tok: Token, expected: Iterable[str], span: Span, hint: str | None = None) -> Diagnostic:
    """E100: ``tok`` is unexpected; the ``expected`` terminals (in words) are listed if six or fewer."""
    words = sorted(set(expected))
    found = "end of the file" if tok.type == "$END" else repr(tok.value)
    if len(words) > 6:
        return error("E100", f"unexpected {found} here", span, hint=hint)
    return error("E100", f"unexpected {found}; expected {', '.join(words)}", span, hint=hint)


class SpanTransformer(Transformer[Token, Any]):
    """A Lark transformer that knows its source file and makes spans of rules and tokens."""

    def __init__(self, source: SourceFile) -> None:
        super().__init__(visit_tokens=False)
        self.source = source

    def _span(self, meta: Meta) -> Span:
        return meta_span(self.source, meta)

    def _tok(self, tok: Token) -> Span:
        return token_span(self.source, tok)


class GivenSpans:
    """A mixin for a :class:`SpanTransformer` driven by :mod:`robolang.checking.lalr`.

    There a rule method's ``meta`` is already the rule's span (None for an empty rule, which
    Lark places at the end of the file), so nothing is converted.
    """

    source: SourceFile

    def _span(self, meta: Any) -> Span:
        span: Span = meta if meta is not None else self.source.end_span()
        return span


#: How deep the front ends may recurse (nested blocks, long operator chains). Python's default
#: of 1000 made a 500-term sum an internal error; much deeper would risk the C stack.
RECURSION_LIMIT = 6000


class TooDeep(Exception):
    """The program is nested more deeply than the front end can follow."""


@contextlib.contextmanager
def front_end_pass() -> Iterator[None]:
    """Run a parse-and-check with the garbage collector paused and a higher recursion limit.

    A front end allocates many small objects that all stay alive until it returns, so the
    cyclic collector only costs time (up to half of it on long programs). A RecursionError
    becomes :class:`TooDeep`, which the caller reports as a diagnostic.
    """
    collecting = gc.isenabled()
    limit = sys.getrecursionlimit()
    gc.disable()
    sys.setrecursionlimit(max(limit, RECURSION_LIMIT))
    try:
        yield
    except RecursionError:
        raise TooDeep from None
    except VisitError as exc:  # Lark wraps what a transformer's rule method raised
        if isinstance(exc.orig_exc, RecursionError):
            raise TooDeep from None
        raise
    finally:
        sys.setrecursionlimit(limit)
        if collecting:
            gc.enable()


def too_deep(source: SourceFile) -> Diagnostic:
    """E190: the diagnostic for a program nested beyond :data:`RECURSION_LIMIT`."""
    return error(
        "E190",
        "the program is nested too deeply to check",
        Span(source.name, 1, 1, 1, 2),
        hint="split long expressions and deeply nested blocks into smaller pieces",
    )


def with_article(text: str) -> str:
    """``text`` with its indefinite article: "a distance SCALAR", "an angle", "an EVENT"."""
    return ("an " if text[:1].lower() in "aeiou" else "a ") + text


def did_you_mean(
    word: str, candidates: Iterable[str], n: int = 3, show: Callable[[str], str] = str
) -> str | None:
    """The hint "did you mean 'x' or 'y'?" for names close to ``word`` (case-insensitive), or None."""
    close = difflib.get_close_matches(word.lower(), [c.lower() for c in candidates], n=n, cutoff=0.7)
    if not close:
        return None
    return "did you mean " + " or ".join(repr(show(c)) for c in close) + "?"


def by_position(diagnostics: Iterable[Diagnostic]) -> tuple[Diagnostic, ...]:
    """Diagnostics in reading order: by file (in the order first seen), line, column."""
    items = list(diagnostics)
    files: dict[str, int] = {}
    for d in items:
        files.setdefault(d.span.file, len(files))
    return tuple(sorted(items, key=lambda d: (files[d.span.file], d.span.line, d.span.column)))
