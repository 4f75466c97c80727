"""Explains AML syntax errors in words (the rules follow AL's catalogue codes where they agree)."""

from __future__ import annotations

from lark import Lark, Token
from lark.exceptions import UnexpectedCharacters, UnexpectedInput, UnexpectedToken

from robolang.diagnostics import Diagnostic, error
from robolang.frontend import explain_unexpected, unclosed_string, unexpected_token, unlexable
from robolang.source import SourceFile, Span

_READABLE = {
    "NAME": "a name",
    "NUMBER": "a number",
    "STRING": "a string",
    "SEMICOLON": "';'",
    "LPAR": "'('",
    "RPAR": "')'",
    "COMMA": "','",
    "COLON": "':'",
    "EQ_SYM": "'='",
    "MORETHAN": "'>'",
    "LESSTHAN": "'<'",
    "$END": "the end of the file",
    "ADDOP": "'+' or '-'",
    "MULOP": "'*' or '/'",
    "NE_SYM": "'<>'",
    "DOLLAR": "'$'",
}
_STATEMENT_WORDS = frozenset({"IF", "WHILE", "REPEAT", "BEGIN", "RETURN", "NAME", "LPAR"})


def explain(exc: UnexpectedInput, source: SourceFile, parser: Lark) -> Diagnostic:
    """One Diagnostic for a Lark syntax error in an AML file."""
    return explain_unexpected(exc, source, lambda e: _bad_character(e, source), _bad_token)


def _bad_token(exc: UnexpectedToken, span: Span, acceptable: set[str]) -> Diagnostic:
    known = _known_mistake(exc.token, acceptable, span)
    if known is not None:
        return known
    return unexpected_token(exc.token, (_READABLE.get(t, t) for t in acceptable), span)


def _bad_character(exc: UnexpectedCharacters, source: SourceFile) -> Diagnostic:
    ch, span = unlexable(exc, source)
    if ch == '"':
        return error("E103", "AML strings use single quotes", span, hint="write 'text'")
    if ch == "'":
        return unclosed_string(ch, span)
    if ch in "{}":
        return error("E103", f"unexpected character {ch!r}", span, hint="AML comments start with --")
    return error("E103", f"unexpected character {ch!r}", span)


def _known_mistake(tok: Token, acceptable: set[str], span: Span) -> Diagnostic | None:
    """The catalogued mistake an unexpected token shows (in the order they are tried), or None."""
    from robolang.aml.parser import KEYWORDS

    at_end = tok.type == "$END"
    if tok.type == "IF" and {"NAME", "NUMBER"} <= acceptable:
        return error(
            "E137",
            "an IF expression inside an operation needs parentheses",
            span,
            hint="write (IF c THEN a ELSE b)",
        )
    if tok.type == "ADDOP" and "RPAR" in acceptable and "COMMA" not in acceptable:
        return error(
            "E116",
            "missing ')'",
            span,
            hint="in the command form (NAME arg arg) a negative number needs parentheses: (F (-1))",
        )
    if tok.type in KEYWORDS and "NAME" in acceptable:
        return error(
            "E124",
            "a reserved word cannot be used as a name",
            span,
            hint=f"'{tok.value}' is reserved; choose another name",
        )
    if "SEMICOLON" in acceptable and (tok.type in _STATEMENT_WORDS or tok.type in KEYWORDS or at_end):
        if not (at_end and "END" in acceptable):
            return error(
                "E110",
                "missing ';' at the end of the statement",
                span,
                hint="every AML statement ends with ';'",
            )
    if at_end and "END" in acceptable:
        return error("E115", "SUBR or BEGIN without END", span, hint="close it with END;")
    if "MORETHAN" in acceptable and "RPAR" not in acceptable and "COMMA" in acceptable:
        return error("E136", "an aggregate '<' without its closing '>'", span, hint="write <a, b, c>")
    if "RPAR" in acceptable and tok.type not in ("NAME", "NUMBER"):
        return error("E116", "missing ')'", span, hint="close every '(' you open")
    if {"NAME", "NUMBER"} <= acceptable:
        return error("E117", "an expression is missing here", span)
    return None
