"""Semantic tokens: each word coloured by what it is, so that editors agree with the Pygments lexers.

The scan follows the REPL's lexers (:mod:`robolang.repl.lexers`: the same comment, string and
number rules, the same word tables) and adds what only the server knows: whether a name is a
variable, a parameter, a procedure, an event or a label of this program (from the
:class:`~robolang.lsp.index.Index`).
"""

from __future__ import annotations

import re
from collections.abc import Iterator

from robolang.lsp.index import Index

#: The legend, in the order the protocol numbers the types.
TOKEN_TYPES = (
    "keyword",
    "function",
    "variable",
    "parameter",
    "number",
    "string",
    "operator",
    "type",
    "enumMember",
    "event",
    "label",
    "comment",
)
TOKEN_MODIFIERS = ("declaration", "defaultLibrary")
_T = {name: i for i, name in enumerate(TOKEN_TYPES)}

_AL = re.compile(
    r"(?P<comment>\{[^}]*\}|\bCOMMENT\b[^;]*;)|(?P<string>\"[^\"\n]*\")"
    r"|(?P<number>\d+(\.\d*)?([eE][+-]?\d+)?|\.\d+([eE][+-]?\d+)?)|(?P<word>[A-Za-z_][A-Za-z_0-9]*)"
    r"|(?P<operator>←|:=|<-|→|->|⊗|≠|≤|≥|[-+*/^<>=~|&@])",
    re.IGNORECASE,
)
_AML = re.compile(
    r"(?P<comment>--[^\n]*)|(?P<string>'([^']|'')*')"
    r"|(?P<number>\d+(\.\d*)?([eE][+-]?\d+)?|\.\d+([eE][+-]?\d+)?)|(?P<word>[A-Za-z_][A-Za-z_0-9]*)"
    r"|(?P<operator>\$|[-+*/#<>=])"
)
_KIND = {
    "variable": "variable",
    "array": "variable",
    "event": "event",
    "procedure": "function",
    "subr": "function",
    "parameter": "parameter",
    "label": "label",
    "dimension": "type",
}


def _tables(dialect: str) -> tuple[frozenset[str], frozenset[str], frozenset[str], frozenset[str]]:
    """Keywords, functions (upper case), constants and units (lower case) of a dialect."""
    if dialect == "al":
        from robolang.al.keywords import KEYWORDS
        from robolang.al.prelude import CONSTANTS, DEVICES, FUNCTIONS, UNIT_NAMES

        return (
            KEYWORDS,
            frozenset(FUNCTIONS),
            frozenset(CONSTANTS) | frozenset(DEVICES),
            frozenset(UNIT_NAMES),
        )
    from robolang.aml.parser import KEYWORDS as AML_KEYWORDS
    from robolang.aml.prelude import ROUTINES, SENSORS

    return AML_KEYWORDS, frozenset(ROUTINES), frozenset(SENSORS), frozenset()


def _word_type(word: str, follows: str, dialect: str, tables: tuple[frozenset[str], ...]) -> int | None:
    keywords, functions, constants, units = tables
    up, low = word.upper(), word.lower()
    if up in keywords and not (up in functions and follows.startswith("(")):
        return _T["keyword"]
    if up in functions and (follows.startswith("(") or dialect == "aml"):
        return _T["function"]
    if low in constants:
        return _T["enumMember"]
    if low in units:
        return _T["type"]
    return None


def scan(text: str, dialect: str, index: Index, file: str) -> Iterator[tuple[int, int, int, int, int]]:
    """(line, start column, length, type, modifiers) of each token, 0-based, in code points."""
    pattern = _AL if dialect == "al" else _AML
    tables = _tables(dialect)
    uses = {(u.span.line, u.span.column): u for u in index.uses if u.span.file == file}
    for number, line in enumerate(text.split("\n")):
        for m in pattern.finditer(line):
            kind = m.lastgroup
            if kind == "comment" and "\n" in m.group(0):
                continue
            if kind != "word":
                yield number, m.start(), m.end() - m.start(), _T[kind or "operator"], 0
                continue
            use = uses.get((number + 1, m.start() + 1))
            if use is not None and use.definition is not None:
                mods = 1 if use.role == "declaration" else 0
                yield (
                    number,
                    m.start(),
                    m.end() - m.start(),
                    _T[_KIND.get(use.definition.kind, "variable")],
                    mods,
                )
                continue
            found = _word_type(m.group(0), line[m.end() :].lstrip(), dialect, tables)
            if found is not None:
                yield number, m.start(), m.end() - m.start(), found, 2


def _multiline_comments(text: str, dialect: str) -> list[tuple[int, int, int]]:
    """Brace comments over several lines, as one token per line (AL only)."""
    if dialect != "al":
        return []
    out = []
    for m in re.finditer(r"\{[^}]*\}", text):
        if "\n" not in m.group(0):
            continue
        start_line = text.count("\n", 0, m.start())
        col = m.start() - (text.rfind("\n", 0, m.start()) + 1)
        for k, part in enumerate(m.group(0).split("\n")):
            out.append((start_line + k, col if k == 0 else 0, len(part)))
    return out


def encode(text: str, dialect: str, index: Index, file: str) -> list[int]:
    """The protocol's relative encoding of every token (UTF-16 lengths)."""
    tokens = list(scan(text, dialect, index, file))
    tokens += [
        (ln, col, length, _T["comment"], 0) for ln, col, length in _multiline_comments(text, dialect)
    ]
    tokens.sort()
    lines = text.split("\n")
    data: list[int] = []
    last_line = last_col = 0
    for line, col, length, kind, mods in tokens:
        text_line = lines[line]
        ucol = len(text_line[:col].encode("utf-16-le")) // 2
        ulen = len(text_line[col : col + length].encode("utf-16-le")) // 2
        data += [line - last_line, ucol - (last_col if line == last_line else 0), ulen, kind, mods]
        last_line, last_col = line, ucol
    return data
