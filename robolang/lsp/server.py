"""The language server's wiring: pygls features calling the modules that do the work.

Every document is checked in a worker thread, ``debounce`` seconds after the last change (so
that typing does not start a check per key); a request about a document (hover, definition …)
waits for the check of the text it is about. Positions are converted in the encoding the client
and server agreed on (UTF-16 unless the client offers UTF-8 or UTF-32).
"""

from __future__ import annotations

import asyncio
import contextlib
import re
from typing import Any

from lsprotocol import types as lsp
from pygls.lsp.server import LanguageServer

from robolang import __version__
from robolang.lsp import actions, completion, hover, navigation, tokens
from robolang.lsp.convert import document_diagnostics, file_uri
from robolang.lsp.documents import Checked, Workspace, language_of
from robolang.lsp.positions import column_of, span_range, text_lines
from robolang.source import Span

#: The word being typed: the name characters just before the cursor.
_TYPED = re.compile(r"[A-Za-z_][A-Za-z_0-9]*\Z")
#: The pause after the last change before a document is checked again (seconds).
DEBOUNCE = 0.15


class RobolangServer(LanguageServer):
    """The robolang language server (see the module doc); ``cell``: the workspace's default cell."""

    def __init__(self, cell: str | None = None, debounce: float = DEBOUNCE) -> None:
        super().__init__(
            "robolang", __version__, text_document_sync_kind=lsp.TextDocumentSyncKind.Incremental
        )
        self.space = Workspace(cell)
        self.debounce = debounce
        self.checked: dict[str, Checked] = {}
        self.languages: dict[str, str] = {}
        self.pending: dict[str, asyncio.Task[None]] = {}

    # ---- positions ---------------------------------------------------------------------
    @property
    def encoding(self) -> str:
        """The agreed position encoding (``utf-16``, ``utf-8`` or ``utf-32``)."""
        kind = self.workspace.position_encoding
        value = getattr(kind, "value", kind)
        return str(value) if value else "utf-16"

    def to_range(self, text: str, span: Span) -> lsp.Range:
        """The range of ``span`` in ``text``."""
        return span_range(span, text_lines(text), self.encoding)

    def location(self, checked: Checked, span: Span) -> lsp.Location | None:
        """Where ``span`` is: in a document or a file it REQUIREs."""
        sources = checked.analysis.sources if checked.analysis is not None else {}
        source = sources.get(span.file)
        if source is None or source.path is None:
            return None
        return lsp.Location(file_uri(source.path), self.to_range(source.text, span))

    # ---- checking ----------------------------------------------------------------------
    def schedule(self, uri: str, delay: float) -> None:
        """Check ``uri`` after ``delay`` seconds (a check already waiting is replaced)."""
        old = self.pending.pop(uri, None)
        if old is not None and not old.done():
            old.cancel()
        self.pending[uri] = asyncio.ensure_future(self._check(uri, delay))

    async def _check(self, uri: str, delay: float) -> None:
        if delay > 0:
            await asyncio.sleep(delay)
        document = self.workspace.get_text_document(uri)
        text, version = document.source, document.version or 0
        language = self.languages.get(uri)
        if language is None:
            return
        loop = asyncio.get_running_loop()
        checked = await loop.run_in_executor(
            self.thread_pool, self.space.check, uri, language, text, version
        )
        if self.workspace.get_text_document(uri).source != text:
            return  # changed meanwhile: the next check will publish
        self.checked[uri] = checked
        name = self.space.name_of(uri)
        found = document_diagnostics(checked.diagnostics, name, text, checked.analysis, self.encoding)
        self.text_document_publish_diagnostics(lsp.PublishDiagnosticsParams(uri, found, version))

    async def current(self, uri: str) -> Checked | None:
        """The check of the document's present text (waiting for one that is under way)."""
        for _ in range(20):
            task = self.pending.get(uri)
            if task is None or task.done():
                break
            with contextlib.suppress(asyncio.CancelledError):
                await asyncio.shield(task)
        return self.checked.get(uri)


def _at(ls: RobolangServer, uri: str, checked: Checked, pos: lsp.Position) -> tuple[str, int, int, str]:
    """The document's name, the 1-based line and column of ``pos``, and that line's text."""
    lines = text_lines(checked.text)
    line, column = column_of(lines, pos, ls.encoding)
    return ls.space.name_of(uri), line, column, lines[line - 1] if line - 1 < len(lines) else ""


def initialize(ls: RobolangServer, params: lsp.InitializeParams) -> None:
    """The client's options: ``cell`` (the workspace's cell) and ``debounce_ms``."""
    options: Any = params.initialization_options
    if isinstance(options, dict):
        if isinstance(options.get("cell"), str):
            ls.space.cell = options["cell"]
        if isinstance(options.get("debounce_ms"), int | float):
            ls.debounce = max(0.0, float(options["debounce_ms"]) / 1000)


def did_open(ls: RobolangServer, params: lsp.DidOpenTextDocumentParams) -> None:
    """Check a document as it is opened."""
    language = language_of(params.text_document.uri, params.text_document.language_id)
    if language is not None:
        ls.languages[params.text_document.uri] = language
        ls.schedule(params.text_document.uri, 0.0)


def did_change(ls: RobolangServer, params: lsp.DidChangeTextDocumentParams) -> None:
    """Check a document again after the debounce."""
    if params.text_document.uri in ls.languages:
        ls.schedule(params.text_document.uri, ls.debounce)


def did_save(ls: RobolangServer, params: lsp.DidSaveTextDocumentParams) -> None:
    """Check again what a saved file may be REQUIREd by."""
    for uri, language in ls.languages.items():  # a saved file may be REQUIREd by another
        if language == "al" or uri == params.text_document.uri:
            ls.schedule(uri, 0.0)


def did_close(ls: RobolangServer, params: lsp.DidCloseTextDocumentParams) -> None:
    """Forget a closed document and clear its diagnostics."""
    uri = params.text_document.uri
    task = ls.pending.pop(uri, None)
    if task is not None:
        task.cancel()
    ls.languages.pop(uri, None)
    ls.checked.pop(uri, None)
    ls.space.forget(uri)
    ls.text_document_publish_diagnostics(lsp.PublishDiagnosticsParams(uri, []))


async def on_hover(ls: RobolangServer, params: lsp.HoverParams) -> lsp.Hover | None:
    """The type, dimension or documentation of the word under the cursor."""
    uri = params.text_document.uri
    checked = await ls.current(uri)
    if checked is None or checked.analysis is None:
        return None
    name, line, column, line_text = _at(ls, uri, checked, params.position)
    found = hover.hover_text(
        checked.analysis,
        checked.index,
        checked.analysis.dialect,
        checked.cell,
        name,
        line_text,
        line,
        column,
    )
    if found is None:
        return None
    text, span = found
    return lsp.Hover(lsp.MarkupContent(lsp.MarkupKind.Markdown, text), ls.to_range(checked.text, span))


async def on_definition(ls: RobolangServer, params: lsp.DefinitionParams) -> list[lsp.Location] | None:
    """Where the name under the cursor is declared."""
    uri = params.text_document.uri
    checked = await ls.current(uri)
    if checked is None or checked.analysis is None:
        return None
    name, line, column, line_text = _at(ls, uri, checked, params.position)
    definition = navigation.definition_of(checked.index, name, line, column)
    if definition is not None:
        where = ls.location(checked, definition.span)
        return [where] if where is not None else None
    word = hover.word_at(line_text, column)
    frame = navigation.cell_frame_location(checked.cell, word[0]) if word else None
    return [frame] if frame is not None else None


async def on_references(ls: RobolangServer, params: lsp.ReferenceParams) -> list[lsp.Location] | None:
    """Every use of the name under the cursor."""
    uri = params.text_document.uri
    checked = await ls.current(uri)
    if checked is None or checked.analysis is None:
        return None
    name, line, column, _ = _at(ls, uri, checked, params.position)
    definition = navigation.definition_of(checked.index, name, line, column)
    if definition is None:
        return None
    uses = navigation.references(checked.index, definition, params.context.include_declaration)
    return [w for u in uses if (w := ls.location(checked, u.span)) is not None]


async def on_prepare_rename(ls: RobolangServer, params: lsp.PrepareRenameParams) -> lsp.Range | None:
    """The name to rename, if the cursor is on one the program declares."""
    uri = params.text_document.uri
    checked = await ls.current(uri)
    if checked is None or checked.analysis is None:
        return None
    name, line, column, _ = _at(ls, uri, checked, params.position)
    use = checked.index.at(name, line, column)
    if use is None or use.definition is None:
        return None
    return ls.to_range(checked.text, use.span)


async def on_rename(ls: RobolangServer, params: lsp.RenameParams) -> lsp.WorkspaceEdit | None:
    """Rename a declared name in its scope."""
    from pygls.exceptions import JsonRpcInvalidParams

    uri = params.text_document.uri
    checked = await ls.current(uri)
    if checked is None or checked.analysis is None:
        return None
    name, line, column, _ = _at(ls, uri, checked, params.position)
    definition = navigation.definition_of(checked.index, name, line, column)
    if definition is None:
        return None
    problem = navigation.rename_problem(params.new_name, checked.analysis.dialect)
    other = navigation.clash(checked.index, definition, params.new_name)
    if problem is None and other is not None:
        problem = f"'{params.new_name}' is already declared in the same scope (line {other.span.line})"
    if problem is not None:
        raise JsonRpcInvalidParams(problem)
    changes: dict[str, list[lsp.TextEdit]] = {}
    for spans in navigation.rename_edits(checked.index, definition, params.new_name).values():
        for span in spans:
            where = ls.location(checked, span)
            if where is not None:
                changes.setdefault(where.uri, []).append(lsp.TextEdit(where.range, params.new_name))
    return lsp.WorkspaceEdit(changes=changes)


async def on_symbols(ls: RobolangServer, params: lsp.DocumentSymbolParams) -> list[lsp.DocumentSymbol]:
    """The outline."""
    uri = params.text_document.uri
    checked = await ls.current(uri)
    if checked is None:
        return []

    def to_range(span: Span) -> lsp.Range:
        return ls.to_range(checked.text, span)

    if checked.analysis is None:
        return [
            lsp.DocumentSymbol(
                s.name,
                _MODEL_KINDS.get(s.kind, lsp.SymbolKind.Object),
                to_range(s.span),
                to_range(s.span),
                detail=s.kind,
            )
            for s in checked.symbols
        ]
    return navigation.outline(checked.index, ls.space.name_of(uri), to_range)


async def on_completion(ls: RobolangServer, params: lsp.CompletionParams) -> lsp.CompletionList | None:
    """The words that complete the one being typed."""
    uri = params.text_document.uri
    language = ls.languages.get(uri)
    if language not in ("al", "aml"):
        return None
    checked = await ls.current(uri)
    document = ls.workspace.get_text_document(uri)
    lines = text_lines(document.source)
    line, column = column_of(lines, params.position, ls.encoding)
    before = lines[line - 1][: column - 1] if line - 1 < len(lines) else ""
    typed = _TYPED.search(before)
    prefix = typed.group(0) if typed is not None else ""
    index = checked.index if checked is not None else None
    from robolang.lsp.index import Index

    items = completion.completions(
        language,
        index or Index(),
        checked.cell if checked else None,
        ls.space.name_of(uri),
        line,
        column,
        prefix,
    )
    return lsp.CompletionList(is_incomplete=False, items=items)


async def on_tokens(ls: RobolangServer, params: lsp.SemanticTokensParams) -> lsp.SemanticTokens:
    """The semantic tokens of a document."""
    uri = params.text_document.uri
    checked = await ls.current(uri)
    if checked is None or checked.analysis is None:
        return lsp.SemanticTokens(data=[])
    return lsp.SemanticTokens(
        data=tokens.encode(checked.text, checked.analysis.dialect, checked.index, ls.space.name_of(uri))
    )


def on_code_action(ls: RobolangServer, params: lsp.CodeActionParams) -> list[lsp.CodeAction]:
    """Quick fixes for the diagnostics in a range."""
    document = ls.workspace.get_text_document(params.text_document.uri)

    def text_of(rng: lsp.Range) -> str:
        return document.text_in_client_range(rng) if rng.start.line == rng.end.line else ""

    return actions.fixes(params.text_document.uri, list(params.context.diagnostics), text_of)


def build_server(cell: str | None = None, debounce: float = DEBOUNCE) -> RobolangServer:
    """A server with every feature registered."""
    server = RobolangServer(cell, debounce)
    legend = lsp.SemanticTokensLegend(list(tokens.TOKEN_TYPES), list(tokens.TOKEN_MODIFIERS))
    features: list[tuple[str, Any, Any]] = [
        (lsp.INITIALIZE, None, initialize),
        (lsp.TEXT_DOCUMENT_DID_OPEN, None, did_open),
        (lsp.TEXT_DOCUMENT_DID_CHANGE, None, did_change),
        (lsp.TEXT_DOCUMENT_DID_SAVE, None, did_save),
        (lsp.TEXT_DOCUMENT_DID_CLOSE, None, did_close),
        (lsp.TEXT_DOCUMENT_HOVER, None, on_hover),
        (lsp.TEXT_DOCUMENT_DEFINITION, None, on_definition),
        (lsp.TEXT_DOCUMENT_REFERENCES, None, on_references),
        (lsp.TEXT_DOCUMENT_PREPARE_RENAME, None, on_prepare_rename),
        (lsp.TEXT_DOCUMENT_RENAME, None, on_rename),
        (lsp.TEXT_DOCUMENT_DOCUMENT_SYMBOL, None, on_symbols),
        (lsp.TEXT_DOCUMENT_COMPLETION, lsp.CompletionOptions(trigger_characters=[]), on_completion),
        (lsp.TEXT_DOCUMENT_SEMANTIC_TOKENS_FULL, legend, on_tokens),
        (
            lsp.TEXT_DOCUMENT_CODE_ACTION,
            lsp.CodeActionOptions(code_action_kinds=[lsp.CodeActionKind.QuickFix]),
            on_code_action,
        ),
    ]
    for method, options, handler in features:
        server.feature(method, options)(handler)
    return server


_MODEL_KINDS = {
    "world": lsp.SymbolKind.Namespace,
    "feature": lsp.SymbolKind.Field,
    "state": lsp.SymbolKind.Enum,
    "procedure": lsp.SymbolKind.Function,
    "solid": lsp.SymbolKind.Object,
}


def serve(tcp: int | None = None, cell: str | None = None) -> None:
    """Run the server on stdio (or on ``tcp``, a port of localhost) until the client leaves."""
    server = build_server(cell)
    if tcp is not None:
        server.start_tcp("127.0.0.1", tcp)
    else:
        server.start_io()
