"""Explains AL syntax errors in words, from a catalogue of labelled bad examples.

Lark's LALR parser fails in a parser state; :meth:`UnexpectedInput.match_examples` finds the
catalogue entry whose examples fail in the same state on the same kind of token, so the user
reads "a MOVE needs TO" instead of a list of terminals. A test checks that every example still
gets its own label. Unmatched errors fall back to "unexpected X; expected …".
"""

from __future__ import annotations

import dataclasses
import difflib
import functools
import re

from lark import Lark, Token
from lark.exceptions import UnexpectedCharacters, UnexpectedInput, UnexpectedToken

from robolang.al.keywords import KEYWORDS
from robolang.checking.commas import decimal_comma_error
from robolang.diagnostics import Diagnostic, error
from robolang.frontend import (
    explain_unexpected,
    point_span as _point,
    unclosed_string,
    unexpected_token,
    unlexable,
)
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
    "E127": (
        "a declaration needs a name",
        None,
        (
            "SCALAR;",
            "FRAME",
            "DISTANCE SCALAR ;",
            "VECTOR;",
            "ROT;",
            "FRAME;",
            "TRANS;",
            "EVENT;",
            "SCALAR",
            "VECTOR",
            "ROT",
            "TRANS",
            "EVENT",
            "DISTANCE VECTOR;",
            "SCALAR a,;",
            "EVENT a,;",
        ),
    ),
    "E128": ("missing ']'", None, ("x <- a[1", "SCALAR ARRAY a[1:3;")),
    "E129": ("unclosed '|' (magnitude bars)", None, ("x <- |v", "x <- |v + w;")),
    "E135": (
        "only a MOVE takes WITH and VIA clauses",
        "end this statement with ';' and start the next one (or move the clause to a MOVE)",
        ("OPEN bhand TO 1*inches; WITH DURATION = 1*seconds", "x <- 1; WITH DURATION = 1*seconds"),
    ),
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


def _keyword_hint(word: str, allowed: set[str] | frozenset[str], cutoff: float = 0.8) -> str | None:
    """The hint "did you mean K?" for a word close to a keyword K that may stand here."""
    if word.upper() in KEYWORDS:
        return None
    candidates = sorted(k for k in KEYWORDS if k in allowed)
    close = difflib.get_close_matches(word.upper(), candidates, n=1, cutoff=cutoff)
    return f"did you mean {close[0]}?" if close else None


_EXPR_PREFIX = "__e ← "


def explain(exc: UnexpectedInput, source: SourceFile, parser: Lark, start: str) -> Diagnostic:
    """One Diagnostic for a Lark syntax error (``start`` is the rule that was parsed)."""
    if start == "expr":
        # The REPL parses lone expressions; they are explained as the same mistake inside an
        # assignment, so both get the catalogue's labels.
        wrapped = SourceFile(source.name, _EXPR_PREFIX + source.text, source.path)
        try:
            parser.parse(wrapped.text, start="start")
        except UnexpectedInput as inner:
            d = _explain_program(inner, wrapped, parser)
            return dataclasses.replace(d, span=_unshift(d.span, len(_EXPR_PREFIX)))
        return error("E100", "not an expression", source.end_span())
    if start == "stmt":
        try:
            parser.parse(source.text, start="start")
        except UnexpectedInput as inner:
            return _explain_program(inner, source, parser)
        return error(
            "E133",
            "one statement expected, but this is several",
            _point(source, *_where(exc)),
            hint="enter one statement at a time, or wrap them in BEGIN … END",
        )
    return _explain_program(exc, source, parser)


def _where(exc: UnexpectedInput) -> tuple[int, int]:
    return (getattr(exc, "line", 1) or 1, getattr(exc, "column", 1) or 1)


def _unshift(span: Span, by: int) -> Span:
    if span.line != 1:
        return span
    return Span(
        span.file,
        1,
        max(span.column - by, 1),
        span.end_line,
        max(span.end_column - by, 1) if span.end_line == 1 else span.end_column,
    )


def _explain_program(exc: UnexpectedInput, source: SourceFile, parser: Lark) -> Diagnostic:
    return explain_unexpected(exc, source, lambda e: _bad_character(e, source),
                              lambda e, span, acceptable: _bad_token(e, span, acceptable, source, parser))


def _bad_token(exc: UnexpectedToken, span: Span, acceptable: set[str], source: SourceFile,
               parser: Lark) -> Diagnostic:
    tok = exc.token
    before, after = _neighbours(source, parser, tok)
    prev = before[-1] if before else None
    special = _misplaced_token(source, tok, prev, after, acceptable, span)
    if special is not None:
        return special
    # A misspelt keyword: the unexpected word is close to a keyword that may stand here
    # (MOVE barm TOO …), or a statement starts with a word close to a statement keyword (MOEV …).
    word_hint = _keyword_hint(tok.value, acceptable, 0.75) if tok.type == "NAME" else None
    if word_hint is None and prev is not None and prev.type == "NAME":
        start_of_statement = len(before) < 2 or before[-2].type in _STATEMENT_BOUNDARY
        hint = _keyword_hint(prev.value, _STATEMENT_STARTS, 0.75) if start_of_statement else None
        if hint is not None:
            where = _point(source, prev.line or 1, prev.column or 1, len(prev.value))
            return error("E131", f"{prev.value!r} is not a keyword of AL", where, hint=hint)
    label = _label(exc, parser, tok, after, acceptable, word_hint)
    if label is not None:
        message, hint, _ = CATALOGUE[label]
        return error(label, message, span, hint=word_hint or hint)
    expected = (_readable(t) for t in acceptable if t not in ("CONT_SEMI", "SEMI_DO"))
    return unexpected_token(tok, expected, span, word_hint)


def _misplaced_token(source: SourceFile, tok: Token, prev: Token | None, after: Token | None,
                     acceptable: set[str], span: Span) -> Diagnostic | None:
    """A decimal comma, a ';' read as a continuation, or a reserved word used as a name."""
    if tok.type == "COMMA" and (comma := _decimal_comma(source, tok.start_pos)) is not None:
        return comma
    if tok.type == "CONT_SEMI":  # OPEN bhand; WITH … — the ';' was read as a continuation
        message, hint, _ = CATALOGUE["E135"]
        return error("E135", message, span, hint=hint)
    # A reserved word used as a name: in a name's place (after ←, a type word, a comma …) or
    # followed by what follows a name (← ( [ , :).
    if (
        tok.type in KEYWORDS
        and "NAME" in acceptable
        and (
            (prev is not None and prev.type in _NAME_CONTEXT)
            or (after is not None and after.type in _AFTER_NAME)
        )
    ):
        return _reserved(tok, span)
    if tok.type == "ASSIGN" and prev is not None and prev.type in KEYWORDS:  # begin ← 1
        return _reserved(prev, _point(source, prev.line or 1, prev.column or 1, len(prev.value)))
    return None


def _label(exc: UnexpectedToken, parser: Lark, tok: Token, after: Token | None, acceptable: set[str],
           word_hint: str | None) -> str | None:
    """The catalogue's code for this error (its examples, then the rules below), or None."""
    label, exact = _match_catalogue(exc, parser)
    if not exact or label in _REFINE:
        refined = _refine(exc, acceptable)
        if refined is not None:
            label = refined
        elif label in _REFINE:
            label = None  # the example was about another statement's missing keyword
    if label is None and tok.type == "$END":
        label = next((code for closer, code in (("END", "E115"), ("COEND", "E125"), ("UNTIL", "E126"))
                      if closer in acceptable), None)
    starts_statement = tok.type in _STATEMENT_STARTS or (
        tok.type == "NAME" and after is not None and after.type in ("ASSIGN", "LPAR", "LSQB", "COLON")
    )
    if label is None and "SEMICOLON" in acceptable and starts_statement and word_hint is None:
        label = "E110"
    if label is None and {"NAME", "NUMBER", "LPAR"} <= acceptable and not {"SEMICOLON", "$END"} & acceptable:
        label = "E117"  # an operand was expected: OPEN bhand TO <end of file>
    return label


# Tokens after which a word stands where a name is expected, and tokens that follow a name.
_NAME_CONTEXT = frozenset(
    {
        "ASSIGN",
        "COMMA",
        "SCALAR",
        "VECTOR",
        "ROT",
        "FRAME",
        "TRANS",
        "EVENT",
        "ARRAY",
        "PROCEDURE",
        "PLUS",
        "MINUS",
        "MULOP",
        "EQ",
        "RELOP",
        "LPAR",
        "LSQB",
        "ENABLE",
        "DISABLE",
        "SIGNAL",
        "WAIT",
        "DIMENSION",
        "VALUE",
        "REFERENCE",
    }
)
_AFTER_NAME = frozenset({"ASSIGN", "LPAR", "LSQB", "COMMA", "COLON"})
_STATEMENT_BOUNDARY = frozenset({"SEMICOLON", "SEMI_DO", "BEGIN", "THEN", "ELSE", "DO", "COBEGIN", "COLON"})


def _reserved(tok: Token, span: Span) -> Diagnostic:
    message, _, _ = CATALOGUE["E124"]
    return error("E124", message, span, hint=f"'{tok.value}' is reserved; choose another name")


def _bad_character(exc: UnexpectedCharacters, source: SourceFile) -> Diagnostic:
    ch, span = unlexable(exc, source)
    if ch == "'":
        return error("E103", "strings use double quotes", span, hint='write "text"')
    if ch == "{":
        return error(
            "E104", "a comment that is never closed: '{' without '}'", span, hint="close the comment with }"
        )
    if ch == '"':
        return unclosed_string(ch, span)
    return error("E103", f"unexpected character {ch!r}", span)


def _neighbours(source: SourceFile, parser: Lark, tok: Token) -> tuple[list[Token], Token | None]:
    """The tokens before ``tok`` and the one after it (lexed again: this is the error path)."""
    before: list[Token] = []
    after: Token | None = None
    end = tok.start_pos if tok.type != "$END" and tok.start_pos is not None else len(source.text)
    try:
        for t in parser.lex(source.text):
            if t.start_pos is not None and t.start_pos < end:
                before.append(t)
            elif t.start_pos is not None and t.start_pos > end:
                after = t
                break
    except UnexpectedInput:
        pass
    return before, after


def _decimal_comma(source: SourceFile, pos: int | None) -> Diagnostic | None:
    """The seed's decimal comma (``2,5 * pulgadas``) where a comma cannot stand."""
    if pos is None:
        return None
    before = re.search(r"(?<![\w.])(\d+)$", source.text[:pos])
    after = re.match(r"(\d+)", source.text[pos + 1 :])
    if not (before and after):
        return None
    return decimal_comma_error(
        source.name, *_line_col(source, before.start(1)), before.group(1), after.group(1)
    )


_STATEMENT_STARTS = frozenset(
    "MOVE OPEN CLOSE CENTER AFFIX UNFIX IF FOR WHILE DO CASE COBEGIN BEGIN ON DEFER SIGNAL WAIT PAUSE "
    "ABORT STOP PRINT PROMPT ENABLE DISABLE RETURN REQUIRE SCALAR VECTOR ROT FRAME TRANS EVENT "
    "DIMENSION PROCEDURE".split()
)
# Labels of the form "statement X needs keyword K after an expression". LALR shares the states
# of an expression in progress between all statements, so the example that matched (if any) may
# belong to another statement: the nearest statement keyword on the parser's value stack, and
# the keyword it still needs, decide.
_NEEDS = {
    "MOVE": ("TO", "E111"),
    "AFFIX": ("TO", "E122"),
    "UNFIX": ("FROM", "E123"),
    "IF": ("THEN", "E112"),
    "WHILE": ("DO", "E119"),
    "FOR": (None, "E118"),
    "ON": ("DO", "E120"),
}
_REFINE = frozenset(code for _, code in _NEEDS.values())


def _refine(exc: UnexpectedToken, acceptable: set[str]) -> str | None:
    stack = getattr(exc.state, "value_stack", None) or []
    for value in reversed(stack):
        if isinstance(value, Token) and value.type in _NEEDS:
            needed, code = _NEEDS[value.type]
            if needed is None or needed in acceptable:
                return code
            return None
    return None


def _line_col(source: SourceFile, offset: int) -> tuple[int, int]:
    before = source.text[:offset]
    return before.count("\n") + 1, offset - (before.rfind("\n") + 1) + 1


@functools.lru_cache(maxsize=4)
def _signatures(parser: Lark) -> tuple[tuple[str, object, frozenset[str], str], ...]:
    """Where each catalogue example fails: (code, LALR state, acceptable terminals, token type)."""
    out = []
    for code, (_, _, examples) in CATALOGUE.items():
        # LALR states differ for the first statement of a list and the later ones, and inside a
        # block: each example is also tried after another statement, at top level and in a block.
        variants = [v for text in examples for v in (text, "z_ <- 0; " + text, "BEGIN z_ <- 0; " + text)]
        for text in variants:
            try:
                parser.parse(text, start="start")
            except UnexpectedToken as ut:
                if ut.state is not None:
                    out.append((code, ut.state.position, frozenset(ut.accepts or ut.expected), ut.token.type))
            except UnexpectedInput:
                continue
    return tuple(out)


#: Labels that describe the unexpected token itself: they only match on the same token type.
_STRICT = frozenset({"E113", "E114", "E124", "E127"})


def _match_catalogue(exc: UnexpectedInput, parser: Lark) -> tuple[str | None, bool]:
    """The catalogue label whose examples fail in the same parser state.

    This is Lark's ``match_examples`` reimplemented: Lark's also compares stack depths and the
    acceptable tokens, which both depend on how deep in blocks the error is (END is acceptable
    inside BEGIN, the end of the file outside), and its debug logging breaks on Lark 1.3 when
    two examples share a state with different lookaheads. Here the LALR state and the token
    decide; equal acceptable sets are preferred.
    """
    if not isinstance(exc, UnexpectedToken) or exc.state is None:
        return None, False
    position = exc.state.position
    accepts = frozenset(exc.accepts or exc.expected)
    exact = fallback = None
    for code, state, ex_accepts, token_type in _signatures(parser):
        if state != position:
            continue
        if token_type == exc.token.type:
            if ex_accepts == accepts:
                return code, True
            exact = exact or code
        elif code not in _STRICT and (fallback is None or ex_accepts == accepts):
            fallback = code
    if exact is not None:
        return exact, True
    return fallback, False
