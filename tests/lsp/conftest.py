"""A real ``robolang lsp`` over stdio for the tests of this folder, driven by pytest-lsp's client.

One server per test module (starting one costs about a second); the tests open documents by
their real paths under programs/ and wait for the diagnostics the server publishes.
"""

from __future__ import annotations

import asyncio
import sys
from pathlib import Path

import pytest_lsp
from lsprotocol import types as lsp
from pytest_lsp import ClientServerConfig, LanguageClient

from tests.conftest import REPO

PROGRAMS = REPO / "programs"


def uri(path: Path) -> str:
    """The file URI of a path."""
    return path.resolve().as_uri()


@pytest_lsp.fixture(
    scope="module",
    config=ClientServerConfig(server_command=[sys.executable, "-m", "robolang", "lsp"]),
)
async def client(lsp_client: LanguageClient):  # type: ignore[no-untyped-def]
    await lsp_client.initialize_session(
        lsp.InitializeParams(
            capabilities=pytest_lsp.client_capabilities("visual-studio-code"),
            root_uri=uri(REPO),
            initialization_options={"debounce_ms": 0},
        )
    )
    yield
    await lsp_client.shutdown_session()


async def open_and_wait(
    client: LanguageClient, path: Path, text: str | None = None, language: str = "al"
) -> list[lsp.Diagnostic]:
    """Open ``path`` (with ``text``, default the file's) and return the diagnostics published for it."""
    body = path.read_text(encoding="utf-8") if text is None else text
    client.diagnostics.pop(uri(path), None)
    client.text_document_did_open(
        lsp.DidOpenTextDocumentParams(
            lsp.TextDocumentItem(uri=uri(path), language_id=language, version=1, text=body)
        )
    )
    return await published(client, path)


async def published(client: LanguageClient, path: Path, timeout: float = 20.0) -> list[lsp.Diagnostic]:
    """Wait until the server has published diagnostics for ``path``; they are removed once read."""
    key = uri(path)
    async with asyncio.timeout(timeout):
        while key not in client.diagnostics:
            await client.wait_for_notification(lsp.TEXT_DOCUMENT_PUBLISH_DIAGNOSTICS)
    return list(client.diagnostics.pop(key))


def close(client: LanguageClient, path: Path) -> None:
    """Close a document."""
    client.text_document_did_close(lsp.DidCloseTextDocumentParams(lsp.TextDocumentIdentifier(uri(path))))
