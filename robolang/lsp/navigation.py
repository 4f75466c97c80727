"""Go to definition, find references, rename within a scope, and the outline (document symbols).

All four read the :class:`~robolang.lsp.index.Index`: a name's occurrences are those that the
scope rules resolve to the same declaration, so renaming a block's local ``x`` leaves another
block's ``x`` alone. A cell's frame has its definition in the cell file's ``[frames]`` table.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from lsprotocol import types as lsp

from robolang.lsp.cells import CellInfo
from robolang.lsp.index import Definition, Index, Use
from robolang.source import Span

_NAME = re.compile(r"[A-Za-z_][A-Za-z_0-9]*\Z")
#: How each kind of definition shows in the outline.
SYMBOL_KINDS = {
    "variable": lsp.SymbolKind.Variable,
    "array": lsp.SymbolKind.Array,
    "event": lsp.SymbolKind.Event,
    "procedure": lsp.SymbolKind.Function,
    "subr": lsp.SymbolKind.Function,
    "parameter": lsp.SymbolKind.Variable,
    "label": lsp.SymbolKind.Key,
    "dimension": lsp.SymbolKind.TypeParameter,
}

#: Turns a span into an LSP location (its file's URI and range), or None when it has no file.
Locate = Callable[[Span], "lsp.Location | None"]


def definition_of(index: Index, file: str, line: int, column: int) -> Definition | None:
    """The definition of the name at the place, or None."""
    use = index.at(file, line, column)
    return use.definition if use is not None else None


def cell_frame_location(cell: CellInfo | None, word: str) -> lsp.Location | None:
    """Where a predeclared cell frame is written in its cell file."""
    if cell is None or cell.path is None:
        return None
    number = cell.frame_lines.get(word.lower())
    if number is None:
        return None
    start = lsp.Position(number - 1, 0)
    return lsp.Location(cell.path.resolve().as_uri(), lsp.Range(start, lsp.Position(number - 1, len(word))))


def references(index: Index, definition: Definition, include_declaration: bool) -> list[Use]:
    """The occurrences of ``definition`` (its declaration first, if asked for)."""
    return [u for u in index.uses_of(definition) if include_declaration or u.role != "declaration"]


def rename_problem(new_name: str, dialect: str) -> str | None:
    """Why ``new_name`` cannot be a name in ``dialect``, or None."""
    from robolang.al.keywords import KEYWORDS as AL
    from robolang.aml.parser import KEYWORDS as AML

    if not _NAME.match(new_name):
        return f"'{new_name}' is not a name: letters, digits and _, not starting with a digit"
    if new_name.upper() in (AL if dialect == "al" else AML):
        return f"'{new_name}' is a reserved word"
    return None


def rename_edits(index: Index, definition: Definition, new_name: str) -> dict[str, list[Span]]:
    """The spans to rewrite, by file (a name used in a REQUIREd file is renamed there too)."""
    out: dict[str, list[Span]] = {}
    for use in index.uses_of(definition):
        out.setdefault(use.span.file, []).append(use.span)
    return out


def clash(index: Index, definition: Definition, new_name: str) -> Definition | None:
    """A definition of ``new_name`` in the same scope as ``definition`` (renaming would merge them)."""
    low = new_name.lower()
    for d in index.definitions:
        if d is not definition and d.name.lower() == low and d.scope == definition.scope:
            return d
    return None


def outline(index: Index, file: str, to_range: Callable[[Span], lsp.Range]) -> list[lsp.DocumentSymbol]:
    """The document's procedures (with their parameters and locals inside) and declarations."""
    mine = [d for d in index.definitions if d.span.file == file]
    procedures = {d.name.lower() for d in mine if d.kind in ("procedure", "subr")}
    inside: dict[str, list[lsp.DocumentSymbol]] = {name: [] for name in procedures}
    top: list[lsp.DocumentSymbol] = []
    for d in mine:
        if d.kind in ("procedure", "subr"):
            continue
        symbol = _symbol(d, to_range(d.span), to_range(d.span), None)
        owner = d.container.lower() if d.container else None
        (inside[owner] if owner in inside else top).append(symbol)
    for d in mine:
        if d.kind in ("procedure", "subr"):
            extent = _procedure_extent(index, d)
            whole = to_range(extent) if extent is not None else to_range(d.span)
            top.append(_symbol(d, whole, to_range(d.span), inside.get(d.name.lower(), [])))
    top.sort(key=lambda s: (s.selection_range.start.line, s.selection_range.start.character))
    return top


def _symbol(d: Definition, whole: lsp.Range, name: lsp.Range,
            children: list[lsp.DocumentSymbol] | None) -> lsp.DocumentSymbol:
    detail = ("implicit " if d.implicit else "") + d.kind
    kind = SYMBOL_KINDS.get(d.kind, lsp.SymbolKind.Variable)
    return lsp.DocumentSymbol(d.name, kind, whole, name, detail=detail, children=children)


def _procedure_extent(index: Index, d: Definition) -> Span | None:
    """A procedure's whole text: from its name to the end of its body's scope."""
    inner = [x for x in index.definitions if x.container == d.name and x.scope is not None]
    if not inner:
        return None
    scope = inner[0].scope
    assert scope is not None
    if (scope.end_line, scope.end_column) < (d.span.line, d.span.column):
        return None
    return Span(d.span.file, d.span.line, d.span.column, scope.end_line, scope.end_column)
