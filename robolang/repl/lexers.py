"""Pygments lexers for AL and AML: the REPL's highlighting, and the docs' (registered as plugins).

The word lists come from the dialects' own keyword sets and preludes, so the highlighting
cannot drift from what the parser accepts. pyproject.toml registers both under the
``pygments.lexers`` entry point: ``pygmentize -l al`` and ```` ```al ```` code blocks find them.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from typing import ClassVar

from pygments.lexer import RegexLexer, words
from pygments.token import Comment, Keyword, Name, Number, Operator, Punctuation, String, Text, Whitespace


def _longest_first(names: Iterable[str]) -> list[str]:
    """Names, longest first (so a word never stops a longer one that it begins)."""
    return sorted(names, key=len, reverse=True)


def _al_words() -> tuple[list[str], list[str], list[str], list[str]]:
    from robolang.al.keywords import KEYWORDS
    from robolang.al.prelude import CONSTANTS, DEVICES, FUNCTIONS, UNIT_NAMES

    constants = {c.name for c in CONSTANTS.values()} | set(CONSTANTS)
    return (_longest_first(KEYWORDS), _longest_first(FUNCTIONS),
            _longest_first(set(DEVICES) | constants), _longest_first(UNIT_NAMES))


def _aml_words() -> tuple[list[str], list[str]]:
    from robolang.aml.parser import KEYWORDS
    from robolang.aml.prelude import ROUTINES

    return _longest_first(KEYWORDS), _longest_first(ROUTINES)


_AL_KEYWORDS, _AL_FUNCTIONS, _AL_CONSTANTS, _AL_UNITS = _al_words()
_AML_KEYWORDS, _AML_ROUTINES = _aml_words()


def _words(names: list[str], token: object, suffix: str = r"\b") -> tuple[object, object]:
    """A rule for whole words from ``names``."""
    return words(names, prefix=r"\b", suffix=suffix), token


def _root(literals: list[tuple[str, object]], names: list[tuple[object, object]],
          operators: str) -> dict[str, list[object]]:
    """A dialect's token table: its comments and strings, numbers, its words, names, its operators."""
    return {
        "root": [
            (r"\s+", Whitespace),
            *literals,
            (r"\d+(\.\d*)?([eE][+-]?\d+)?|\.\d+([eE][+-]?\d+)?", Number),
            *names,
            (r"[A-Za-z_][A-Za-z_0-9]*", Name),
            (operators, Operator),
            (r"[;,:()\[\]]", Punctuation),
            (r".", Text),
        ],
    }


class AlLexer(RegexLexer):  # type: ignore[misc]  # pygments has no type hints
    """AL (Stanford, 1974–82) as robolang reads it: case-insensitive keywords, {comments}, ←."""

    name = "AL"
    aliases: ClassVar[list[str]] = ["al", "robolang-al"]
    filenames: ClassVar[list[str]] = ["*.al"]
    flags = re.IGNORECASE | re.MULTILINE
    tokens: ClassVar[dict[str, list[object]]] = _root(
        [(r"\{[^}]*\}", Comment.Multiline), (r"\bCOMMENT\b[^;]*;", Comment.Multiline),
         (r'"[^"\n]*"', String.Double)],
        [_words(_AL_KEYWORDS, Keyword), _words(_AL_FUNCTIONS, Name.Builtin, suffix=r"(?=\s*\()"),
         _words(_AL_CONSTANTS, Name.Constant), _words(_AL_UNITS, Keyword.Type)],
        r"←|:=|<-|→|->|⊗|≠|≤|≥|[-+*/^<>=~|&@]",
    )


class AmlLexer(RegexLexer):  # type: ignore[misc]
    """AML (IBM, 1982): SUBRs, aggregates <…>, ``--`` comments, 'strings'."""

    name = "AML"
    aliases: ClassVar[list[str]] = ["aml", "robolang-aml"]
    filenames: ClassVar[list[str]] = ["*.aml"]
    flags = re.IGNORECASE | re.MULTILINE
    tokens: ClassVar[dict[str, list[object]]] = _root(
        [(r"--[^\n]*", Comment.Single), (r"'([^']|'')*'", String.Single)],
        [_words(_AML_KEYWORDS, Keyword), _words(_AML_ROUTINES, Name.Builtin)],
        r"\$|[-+*/#<>=]",
    )
