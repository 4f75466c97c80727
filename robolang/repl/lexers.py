"""Pygments lexers for AL and AML: the REPL's highlighting, and the docs' (registered as plugins).

The word lists come from the dialects' own keyword sets and preludes, so the highlighting
cannot drift from what the parser accepts. pyproject.toml registers both under the
``pygments.lexers`` entry point: ``pygmentize -l al`` and ```` ```al ```` code blocks find them.
"""

from __future__ import annotations

import re
from typing import ClassVar

from pygments.lexer import RegexLexer, words
from pygments.token import Comment, Keyword, Name, Number, Operator, Punctuation, String, Text, Whitespace


def _al_words() -> tuple[list[str], list[str], list[str], list[str]]:
    from robolang.al.keywords import KEYWORDS
    from robolang.al.prelude import CONSTANTS, DEVICES, FUNCTIONS, UNIT_NAMES

    constants = sorted({c.name for c in CONSTANTS.values()} | set(CONSTANTS), key=len, reverse=True)
    return (sorted(KEYWORDS, key=len, reverse=True), sorted(FUNCTIONS, key=len, reverse=True),
            sorted(set(DEVICES) | set(constants), key=len, reverse=True),
            sorted(UNIT_NAMES, key=len, reverse=True))


def _aml_words() -> tuple[list[str], list[str]]:
    from robolang.aml.parser import KEYWORDS
    from robolang.aml.prelude import ROUTINES

    return sorted(KEYWORDS, key=len, reverse=True), sorted(ROUTINES, key=len, reverse=True)


_AL_KEYWORDS, _AL_FUNCTIONS, _AL_CONSTANTS, _AL_UNITS = _al_words()
_AML_KEYWORDS, _AML_ROUTINES = _aml_words()


class AlLexer(RegexLexer):  # type: ignore[misc]  # pygments has no type hints
    """AL (Stanford, 1974–82) as robolang reads it: case-insensitive keywords, {comments}, ←."""

    name = "AL"
    aliases: ClassVar[list[str]] = ["al", "robolang-al"]
    filenames: ClassVar[list[str]] = ["*.al"]
    flags = re.IGNORECASE | re.MULTILINE
    tokens: ClassVar[dict[str, list[object]]] = {
        "root": [
            (r"\s+", Whitespace),
            (r"\{[^}]*\}", Comment.Multiline),
            (r"\bCOMMENT\b[^;]*;", Comment.Multiline),
            (r'"[^"\n]*"', String.Double),
            (r"\d+(\.\d*)?([eE][+-]?\d+)?|\.\d+([eE][+-]?\d+)?", Number),
            (words(_AL_KEYWORDS, prefix=r"\b", suffix=r"\b"), Keyword),
            (words(_AL_FUNCTIONS, prefix=r"\b", suffix=r"(?=\s*\()"), Name.Builtin),
            (words(_AL_CONSTANTS, prefix=r"\b", suffix=r"\b"), Name.Constant),
            (words(_AL_UNITS, prefix=r"\b", suffix=r"\b"), Keyword.Type),
            (r"[A-Za-z_][A-Za-z_0-9]*", Name),
            (r"←|:=|<-|→|->|⊗|≠|≤|≥|[-+*/^<>=~|&@]", Operator),
            (r"[;,:()\[\]]", Punctuation),
            (r".", Text),
        ],
    }


class AmlLexer(RegexLexer):  # type: ignore[misc]
    """AML (IBM, 1982): SUBRs, aggregates <…>, ``--`` comments, 'strings'."""

    name = "AML"
    aliases: ClassVar[list[str]] = ["aml", "robolang-aml"]
    filenames: ClassVar[list[str]] = ["*.aml"]
    flags = re.IGNORECASE | re.MULTILINE
    tokens: ClassVar[dict[str, list[object]]] = {
        "root": [
            (r"\s+", Whitespace),
            (r"--[^\n]*", Comment.Single),
            (r"'([^']|'')*'", String.Single),
            (r"\d+(\.\d*)?([eE][+-]?\d+)?|\.\d+([eE][+-]?\d+)?", Number),
            (words(_AML_KEYWORDS, prefix=r"\b", suffix=r"\b"), Keyword),
            (words(_AML_ROUTINES, prefix=r"\b", suffix=r"\b"), Name.Builtin),
            (r"[A-Za-z_][A-Za-z_0-9]*", Name),
            (r"\$|[-+*/#<>=]", Operator),
            (r"[;,:()\[\]]", Punctuation),
            (r".", Text),
        ],
    }
