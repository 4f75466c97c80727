"""Completion: keywords, built-ins, units (English, Spanish), the cell's devices and frames, names in scope.

The REPL's completer is the model (:meth:`robolang.session.incremental.IncrementalFrontEnd.words`):
the same tables, plus the names declared where the cursor is (a block's locals only inside it)
and the cell's frames and devices. Each item says what it is; built-ins and keywords carry their
one-line documentation.
"""

from __future__ import annotations

from lsprotocol import types as lsp

from robolang.lsp.cells import CellInfo
from robolang.lsp.index import Index
from robolang.lsp.words import (
    AL_CLAUSE_DOCS,
    AL_CONSTANT_DOCS,
    AL_FUNCTION_DOCS,
    AL_KEYWORD_DOCS,
    AML_KEYWORD_DOCS,
    AML_ROUTINE_DOCS,
)

K = lsp.CompletionItemKind
_DEFINITION_KINDS = {
    "variable": K.Variable,
    "array": K.Variable,
    "event": K.Event,
    "procedure": K.Function,
    "subr": K.Function,
    "parameter": K.Variable,
    "label": K.Reference,
    "dimension": K.TypeParameter,
}


def _al_words() -> list[tuple[str, lsp.CompletionItemKind, str]]:
    from robolang.al.keywords import KEYWORDS
    from robolang.al.prelude import CONSTANTS, DEVICES, DIMENSION_WORDS, FUNCTIONS, UNIT_NAMES, VARIABLES

    words = [(k, K.Keyword, AL_KEYWORD_DOCS.get(k, "keyword")) for k in KEYWORDS]
    words += [
        (f, K.Function, f"{FUNCTIONS[f]} — {AL_FUNCTION_DOCS.get(f, '')}")
        for f in FUNCTIONS
        if f not in KEYWORDS
    ]
    words += [
        (c.name if key == c.name.lower() else key, K.Constant, AL_CONSTANT_DOCS.get(key, "constant"))
        for key, c in CONSTANTS.items()
    ]
    words += [(d, K.Module, f"{info.kind} device") for d, info in DEVICES.items()]
    words += [(name, K.Unit, f"unit {u[0]}: {u[1]:.6g} SI ({u[2].name})") for name, u in UNIT_NAMES.items()]
    words += [(w.upper(), K.TypeParameter, f"dimension {d.name}") for w, d in DIMENSION_WORDS.items()]
    words += [(v.upper(), K.Variable, "predeclared variable") for v in VARIABLES]
    words += [(c, K.Property, doc) for c, doc in AL_CLAUSE_DOCS.items() if c != "SPEED_FACTOR"]
    return words


def _aml_words() -> list[tuple[str, lsp.CompletionItemKind, str]]:
    from robolang.aml.parser import KEYWORDS
    from robolang.aml.prelude import ARM_NAMES, GRIPPER_NAMES, SENSORS

    words = [(k, K.Keyword, AML_KEYWORD_DOCS.get(k, "keyword")) for k in KEYWORDS]
    words += [(r, K.Function, doc) for r, doc in AML_ROUTINE_DOCS.items()]
    words += [(s.name, K.Constant, f"sensor: {s.meaning}") for s in SENSORS.values()]
    words += [(g.upper(), K.Module, "the gripper") for g in sorted(GRIPPER_NAMES)]
    words += [(a.upper(), K.Module, "the whole arm") for a in sorted(ARM_NAMES)]
    return words


def completions(
    dialect: str, index: Index, cell: CellInfo | None, file: str, line: int, column: int, prefix: str
) -> list[lsp.CompletionItem]:
    """The items that start with ``prefix`` (any case), names in scope first."""
    low = prefix.lower()
    items: dict[str, lsp.CompletionItem] = {}

    def add(label: str, kind: lsp.CompletionItemKind, detail: str, rank: str) -> None:
        if label.lower().startswith(low) and label.lower() not in items:
            items[label.lower()] = lsp.CompletionItem(
                label, kind=kind, detail=detail, sort_text=rank + label.lower()
            )

    for d in reversed(index.visible(file, line, column)):
        if (d.span.line, d.span.column) == (line, column - len(prefix)):
            continue  # the word being typed is its own (implicit) declaration
        add(d.name, _DEFINITION_KINDS.get(d.kind, K.Variable), d.kind, "0")
    if cell is not None:
        for frame in cell.frames:
            add(frame, K.Variable, f"FRAME of the cell {cell.name}", "1")
        for device, what in cell.devices.items():
            add(device, K.Module, what, "1")
    for word, kind, detail in _al_words() if dialect == "al" else _aml_words():
        add(word, kind, detail, "2")
    return sorted(items.values(), key=lambda i: i.sort_text or i.label)
