"""The server's state: open documents, what each was last checked to, and the workspace's cell.

A :class:`Workspace` knows each open document's text and version, its language (from the
extension: ``.al``, ``.aml``, ``.task``, ``.gdp``), the cell it is checked against (see
:mod:`.cells`), and its latest :class:`Checked` result; the name index is built from it when a
request first needs it. Checking is a pure function of the text, so it runs in a worker thread.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import unquote, urlparse

from robolang.diagnostics import Diagnostic, error
from robolang.lsp.analysis import Analysis, analyse_al, analyse_aml
from robolang.lsp.cells import CellCache, CellChoice, CellInfo
from robolang.lsp.incremental import StatementCache
from robolang.lsp.index import Index, build_index
from robolang.lsp.models import ModelSymbol, check_gdp, check_task
from robolang.source import SourceFile, Span

LANGUAGES = {".al": "al", ".aml": "aml", ".task": "task", ".gdp": "gdp"}


def path_of(uri: str) -> Path | None:
    """The local path of a ``file:`` URI (None for another scheme)."""
    parsed = urlparse(uri)
    if parsed.scheme != "file":
        return None
    return Path(unquote(parsed.path))


def language_of(uri: str, language_id: str | None = None) -> str | None:
    """The language of a document: its extension, else the client's language id."""
    suffix = Path(urlparse(uri).path).suffix.lower()
    return LANGUAGES.get(suffix) or (language_id if language_id in LANGUAGES.values() else None)


@dataclass
class Checked:
    """One document checked at one version."""

    version: int
    text: str
    diagnostics: tuple[Diagnostic, ...]
    analysis: Analysis | None = None
    cell: CellInfo | None = None
    symbols: list[ModelSymbol] = field(default_factory=list)
    _index: Index | None = None

    @property
    def index(self) -> Index:
        """The names and their uses (built on first use)."""
        if self._index is None:
            self._index = (
                build_index(self.analysis.dialect, self.analysis.program) if self.analysis else Index()
            )
        return self._index


class Workspace:
    """Open documents and their checks."""

    def __init__(self, cell: str | None = None) -> None:
        self.cell = cell
        self.cells = CellCache()
        self._caches: dict[str, StatementCache] = {}
        self._lock = threading.Lock()

    def name_of(self, uri: str) -> str:
        """How diagnostics name the document: its path, or the URI itself."""
        path = path_of(uri)
        return str(path) if path is not None else uri

    def check(self, uri: str, language: str, text: str, version: int) -> Checked:
        """Check ``text`` as document ``uri`` (thread-safe; one check of a document at a time)."""
        path = path_of(uri)
        source = SourceFile(self.name_of(uri), text, path)
        with self._lock:
            if language == "task":
                diagnostics, symbols = check_task(source)
                return Checked(version, text, diagnostics, symbols=symbols)
            if language == "gdp":
                diagnostics, symbols = check_gdp(source)
                return Checked(version, text, diagnostics, symbols=symbols)
            choice = self.cells.choose(text, language, source.name, path, self.cell)
            frames = choice.info.frames if choice.info is not None else ()
            if language == "al":
                cache = self._caches.setdefault(uri, StatementCache())
                analysis = analyse_al(source, frames, cache)
            else:
                robot = (choice.info.robot if choice.info is not None else None) or "rs1"
                analysis = analyse_aml(source, robot, frames)
            diagnostics = analysis.diagnostics + _cell_problem(choice, source)
            return Checked(version, text, diagnostics, analysis, choice.info)

    def forget(self, uri: str) -> None:
        """Drop what is kept for a closed document."""
        self._caches.pop(uri, None)


def _cell_problem(choice: CellChoice, source: SourceFile) -> tuple[Diagnostic, ...]:
    """An error at the cell comment when the cell it names cannot be loaded."""
    if choice.error is None:
        return ()
    span = choice.span or Span(source.name, 1, 1, 1, 1)
    return (
        error(
            "cell",
            f"cannot load the cell {choice.name!r}: {choice.error}",
            span,
            hint="name a shipped cell or a .toml cell file (relative to this file)",
        ),
    )
