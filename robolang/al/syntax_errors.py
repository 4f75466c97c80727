"""Explains AL syntax errors in words, from a catalogue of labelled bad examples.

Lark's LALR parser fails in a parser state; :meth:`UnexpectedInput.match_examples` finds the
catalogue entry whose examples fail in the same state on the same kind of token, so the user
reads "a MOVE needs TO" instead of a list of terminals. A test checks that every example still
gets its own label. Unmatched errors fall back to "unexpected X; expected …".
"""

from __future__ import annotations

import difflib
import functools
import re

from lark import Lark, Token
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from robolang.diagnostics import Diagnostic, error
from robolang.source import SourceFile, Span

#: code → (message, hint, examples). The examples are whole programs that fail at the spot
#: the message describes.
CATALOGUE: dict[str, tuple[str, str | None, tuple[str, ...]]] = {
    "E110": (
        "missing ';' between statements",
        "separate statements with ';'",
        (
            "x <- 1 y <- 2",
            "MOVE barm TO a MOVE barm TO b",
            "OPEN bhand TO 1*inches CLOSE bhand",
            "MOVE barm TO a\nOPEN bhand",
            "x <- 1 PRINT(x)",
            "SCALAR s x <- 1",
        ),
    ),
    "E111": (
        "a MOVE needs TO and a destination",
        "write MOVE barm TO destination",
        ("MOVE barm a", "MOVE barm;", "MOVE barm", "MOVE barm VIA a"),
    ),
    "E112": ("IF needs THEN", "write IF condition THEN statement", ("IF x > 1 x <- 2", "IF x > 1;")),
    "E113": (
        "no ';' before ELSE",
        "ELSE continues the IF statement; remove the ';' before it",
        ("IF x THEN y <- 1; ELSE y <- 2", "BEGIN IF x THEN y <- 1; ELSE y <- 2 END"),
    ),
    "E114": (
        "'=' compares; assignment is written ← (or <- or :=)",
        "write x ← value",
        ("x = 3", "x = 3;", "BEGIN x = 3 END"),
    ),
    "E115": (
        "BEGIN without END",
        "every BEGIN needs a matching END",
        ("BEGIN x <- 1;", "BEGIN x <- 1", "BEGIN BEGIN x <- 1 END"),
    ),
    "E116": (
        "missing ')'",
        "close every '(' you open",
        ("x <- (1 + 2", "x <- SIN(3*deg", "x <- VECTOR(1, 2, 3;", "PRINT(x;"),
    ),
    "E117": (
        "an expression is missing here",
        None,
        ("x <- ;", "x <- 3 * ;", "x <- 3 +", "MOVE barm TO ;", "x <- (", "x <- -;"),
    ),
    "E118": (
        "FOR needs: FOR v ← start STEP step UNTIL end DO statement",
        None,
        (
            "FOR i <- 1 UNTIL 3 DO x <- i",
            "FOR i = 1 STEP 1 UNTIL 3 DO x <- i",
            "FOR i <- 1 STEP 1 DO x <- i",
            "FOR i <- 1 STEP 1 UNTIL 3 x <- i",
        ),
    ),
    "E119": ("WHILE needs DO", "write WHILE condition DO statement", ("WHILE x < 3 x <- x + 1",)),
    "E120": (
        "an ON monitor needs DO and an action",
        "write ON condition DO statement",
        ('MOVE barm TO a ON FORCE(Z) > 1*oz ABORT("x")', "ON x > 1 STOP", "ON x > 1;"),
    ),
    "E121": (
        "WITH needs a clause, e.g. WITH DURATION = 3*seconds",
        None,
        ("MOVE barm TO a WITH;", "MOVE barm TO a WITH"),
    ),
    "E122": ("AFFIX needs TO", "write AFFIX frame TO frame [RIGIDLY]", ("AFFIX a barm", "AFFIX a;")),
    "E123": ("UNFIX needs FROM", "write UNFIX frame FROM frame", ("UNFIX a TO barm", "UNFIX a;")),
    "E124": (
        "a reserved word cannot be used as a name",
        "choose another name",
        ("to <- 3", "SCALAR from", "FRAME at, b", "SCALAR x, of"),
    ),
    "E125": (
        "COBEGIN without COEND",
        "close the parallel block with COEND",
        ("COBEGIN x <- 1; y <- 2", "COBEGIN x <- 1; y <- 2;"),
    ),
    "E126": (
        "DO without UNTIL",
        "write DO statements UNTIL condition",
        ("DO x <- 1", "DO x <- 1;", "BEGIN DO x <- 1 END"),
    ),
    "E127": ("a declaration needs a name", None, ("SCALAR;", "FRAME", "DISTANCE SCALAR ;")),
    "E128": ("missing ']'", None, ("x <- a[1", "SCALAR ARRAY a[1:3;")),
    "E129": ("unclosed '|' (magnitude bars)", None, ("x <- |v", "x <- |v + w;")),
    "E130": ("OPEN and CLOSE need a hand, e.g. OPEN bhand TO 2*inches", None, ("OPEN;", "CLOSE TO 1*inches")),
}

_READABLE = {
    "NAME": "a name",
    "NUMBER": "a number",
    "STRING": "a string",
    "SEMICOLON": "';'",
    "CONT_SEMI": "';'",
    "ASSIGN": "'←'",
    "LPAR": "'('",
    "RPAR": "')'",
    "LSQB": "'['",
    "RSQB": "']'",
    "COMMA": "','",
    "COLON": "':'",
    "EQ": "'='",
    "RELOP": "a comparison",
    "PLUS": "'+'",
    "MINUS": "'-'",
    "MULOP": "'*'",
    "POWOP": "'^'",
    "VBAR": "'|'",
    "CURRENT": "'⊗'",
    "$END": "the end of the file",
}


def _readable(term: str) -> str:
    return _READABLE.get(term, term if term.isupper() and term.isalpha() else f"'{term}'")


def _point(source: SourceFile, line: int, column: int, length: int = 1) -> Span:
    if line < 1:
        return source.end_span()
    return Span(source.name, line, column, line, column + max(length, 1))


def _keyword_hint(word: str) -> str | None:
    from robolang.al.parser import KEYWORDS

    if word.upper() in KEYWORDS:
        return None
    close = difflib.get_close_matches(word.upper(), sorted(KEYWORDS), n=1, cutoff=0.75)
    return f"did you mean {close[0]}?" if close else None


def explain(exc: UnexpectedInput, source: SourceFile, parser: Lark, start: str) -> Diagnostic:
    """One Diagnostic for a Lark syntax error."""
    if isinstance(exc, UnexpectedCharacters):
        pos = exc.pos_in_stream or 0
        ch = source.text[pos] if pos < len(source.text) else "?"
        span = _point(source, exc.line, exc.column)
        if ch == "'":
            return error("E103", "strings use double quotes", span, hint='write "text"')
        return error("E103", f"unexpected character {ch!r}", span)
    if isinstance(exc, UnexpectedToken):
        tok = exc.token
        at_end = tok.type == "$END"
        if at_end:
            span = source.end_span()
        else:
            span = _point(source, tok.line or 1, tok.column or 1, len(tok.value))
        # The seed's decimal comma: 2,5 * pulgadas.
        if tok.type == "COMMA" and tok.start_pos is not None:
            before = re.search(r"(\d+)$", source.text[: tok.start_pos])
            after = re.match(r"(\d+)", source.text[tok.start_pos + 1 :])
            if before and after:
                value = f"{before.group(1)}.{after.group(1)}"
                written = f"{before.group(1)},{after.group(1)}"
                span = _point(source, *_line_col(source, before.start(1)), len(written))
                return error(
                    "E102",
                    f"'{written}' is not a number: AL writes decimals with a point",
                    span,
                    hint=f"write {value}",
                )
        label = _match_catalogue(exc, parser, start)
        hint: str | None = None
        word_hint = None
        if tok.type == "NAME":
            word_hint = _keyword_hint(tok.value)
        if word_hint is None and tok.start_pos is not None:
            prev = re.search(r"([^\W\d]\w*)\s*$", source.text[: tok.start_pos])
            if prev:
                word_hint = _keyword_hint(prev.group(1))
                if word_hint:
                    span = _point(source, *_line_col(source, prev.start(1)), len(prev.group(1)))
                    return error("E131", f"{prev.group(1)!r} is not a keyword of AL", span, hint=word_hint)
        if label in _REFINE:
            label = _refine(exc, label)
        if label is not None:
            message, hint, _ = CATALOGUE[label]
            if word_hint:
                hint = word_hint
            return error(label, message, span, hint=hint)
        acceptable = set(exc.accepts or exc.expected)
        if "SEMICOLON" in acceptable and tok.type in _STATEMENT_STARTS:
            message, hint, _ = CATALOGUE["E110"]
            return error("E110", message, span, hint=hint)
        expected = sorted({_readable(t) for t in acceptable if t != "CONT_SEMI"})
        found = "the end of the file" if at_end else repr(tok.value)
        if len(expected) > 6:
            return error("E100", f"unexpected {found} here", span, hint=word_hint)
        return error("E100", f"unexpected {found}; expected {', '.join(expected)}", span, hint=word_hint)
    if isinstance(exc, UnexpectedEOF):
        return error("E100", "unexpected end of the file", source.end_span())
    return error("E100", str(exc).splitlines()[0], source.end_span())


_STATEMENT_STARTS = frozenset(
    "MOVE OPEN CLOSE CENTER AFFIX UNFIX IF FOR WHILE DO CASE COBEGIN BEGIN ON DEFER SIGNAL WAIT PAUSE "
    "ABORT STOP PRINT PROMPT ENABLE DISABLE RETURN REQUIRE SCALAR VECTOR ROT FRAME TRANS EVENT "
    "DIMENSION PROCEDURE".split()
)
# Labels whose LALR state is shared by several statements ("expression, then TO expected"):
# the nearest statement keyword on the parser's value stack decides.
_REFINE = {"E111", "E122"}
_BY_KEYWORD = {"MOVE": "E111", "AFFIX": "E122"}


def _refine(exc: UnexpectedToken, label: str) -> str:
    stack = getattr(exc.state, "value_stack", None) or []
    for value in reversed(stack):
        if isinstance(value, Token) and value.type in _BY_KEYWORD:
            return _BY_KEYWORD[value.type]
    return label


def _line_col(source: SourceFile, offset: int) -> tuple[int, int]:
    before = source.text[:offset]
    return before.count("\n") + 1, offset - (before.rfind("\n") + 1) + 1


@functools.lru_cache(maxsize=4)
def _signatures(parser: Lark, start: str) -> tuple[tuple[str, object, frozenset[str], str], ...]:
    """Where each catalogue example fails: (code, LALR state, acceptable terminals, token type)."""
    out = []
    for code, (_, _, examples) in CATALOGUE.items():
        for text in examples:
            try:
                parser.parse(text, start=start)
            except UnexpectedToken as ut:
                if ut.state is not None:
                    out.append((code, ut.state.position, frozenset(ut.accepts or ut.expected), ut.token.type))
            except UnexpectedInput:
                continue
    return tuple(out)


def _match_catalogue(exc: UnexpectedInput, parser: Lark, start: str) -> str | None:
    """The catalogue label whose examples fail in the same parser state.

    This is Lark's ``match_examples`` reimplemented: Lark's also compares stack depths, which
    differ inside nested blocks, and its debug logging breaks on Lark 1.3 when two examples
    share a state with different lookaheads.
    """
    if not isinstance(exc, UnexpectedToken) or exc.state is None:
        return None
    position = exc.state.position
    accepts = frozenset(exc.accepts or exc.expected)
    fallback = None
    for code, state, ex_accepts, token_type in _signatures(parser, start):
        if state != position or ex_accepts != accepts:
            continue
        if token_type == exc.token.type:
            return code
        fallback = fallback or code
    return fallback
