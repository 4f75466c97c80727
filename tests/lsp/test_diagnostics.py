"""Diagnostics over the protocol: the checker's codes, messages and ranges; edits; REQUIREd files; cells."""

from __future__ import annotations

import pytest
from lsprotocol import types as lsp
from pytest_lsp import LanguageClient

from tests.lsp.conftest import PROGRAMS, close, open_and_wait, published, uri

pytestmark = pytest.mark.asyncio(loop_scope="module")

SEED3 = PROGRAMS / "al" / "seed" / "03_sentencias_de_movimiento.al"


def _summary(diagnostics: list[lsp.Diagnostic]) -> list[tuple[str, int, int, int, int, str]]:
    return [
        (
            str(d.code),
            d.range.start.line,
            d.range.start.character,
            d.range.end.line,
            d.range.end.character,
            d.message.split("\n")[0],
        )
        for d in diagnostics
    ]


async def test_seed_program_warnings_with_their_ranges(client: LanguageClient) -> None:
    found = await open_and_wait(client, SEED3)
    assert _summary(found) == [
        ("W101", 9, 14, 9, 15, "';' before WITH continues the statement (the seed's layout)"),
        ("W101", 10, 34, 10, 35, "';' before WITH continues the statement (the seed's layout)"),
    ]
    assert all(d.severity == lsp.DiagnosticSeverity.Warning for d in found)
    assert found[0].message.split("\n")[1] == (
        "hint: drop this ';' — a statement ends only at a ';' that is not followed by WITH"
    )
    close(client, SEED3)
    await published(client, SEED3)


async def test_an_edit_that_breaks_a_dimension_is_reported(client: LanguageClient) -> None:
    await open_and_wait(client, SEED3)
    # line 14 (0-based 13): "OPEN bhand TO 2.5 * pulgadas;" → an angle instead of a distance
    client.text_document_did_change(
        lsp.DidChangeTextDocumentParams(
            lsp.VersionedTextDocumentIdentifier(version=2, uri=uri(SEED3)),
            [
                lsp.TextDocumentContentChangePartial(
                    range=lsp.Range(lsp.Position(13, 20), lsp.Position(13, 28)), text="grad"
                )
            ],
        )
    )
    found = await published(client, SEED3)
    errors = [d for d in found if d.severity == lsp.DiagnosticSeverity.Error]
    assert _summary(errors) == [("E301", 13, 14, 13, 24, "OPEN … TO needs a distance, not an angle")]
    close(client, SEED3)
    await published(client, SEED3)


async def test_an_error_in_a_required_file_shows_at_the_require_line(
    client: LanguageClient, tmp_path
) -> None:
    (tmp_path / "puntos.al").write_text(
        "FRAME A;\nA ← FRAME(nilrot, VECTOR(1, 2, 3)*grad);\n", encoding="utf-8"
    )
    main = tmp_path / "main.al"
    text = 'PRINT("start");\nREQUIRE "puntos.al";\nMOVE barm TO A;\n'
    main.write_text(text, encoding="utf-8")
    found = await open_and_wait(client, main, text)
    assert [
        (str(d.code), d.range.start.line, d.range.start.character, d.range.end.character) for d in found
    ] == [("E301", 1, 0, 19)]
    assert found[0].message.startswith("in ")
    assert (
        found[0]
        .message.split("\n")[0]
        .endswith("puntos.al:2:19: the position of a FRAME must be a distance vector, not a angle vector")
    )
    related = found[0].related_information or []
    assert related and related[0].location.uri == uri(tmp_path / "puntos.al")
    assert related[0].location.range.start == lsp.Position(1, 18)
    close(client, main)
    await published(client, main)


async def test_a_cell_comment_predeclares_the_cells_frames(client: LanguageClient, tmp_path) -> None:
    body = "MOVE barm TO taladro_bloque;\n"
    without = tmp_path / "sin_celda.al"
    found = await open_and_wait(client, without, body)
    assert [(str(d.code), d.message.split("\n")[0]) for d in found] == [
        ("E202", "unknown name 'taladro_bloque'")
    ]
    close(client, without)
    await published(client, without)
    with_cell = tmp_path / "con_celda.al"
    assert await open_and_wait(client, with_cell, "{ cell: tornillo }\n" + body) == []
    close(client, with_cell)
    await published(client, with_cell)


async def test_an_unknown_cell_is_an_error_at_its_comment(client: LanguageClient, tmp_path) -> None:
    path = tmp_path / "otra.aml"
    found = await open_and_wait(client, path, "-- cell: no_such_cell\nX = 1;\n", language="aml")
    assert [
        (str(d.code), d.range.start.line, d.range.start.character, d.range.end.character) for d in found
    ] == [("cell", 0, 9, 21)]
    assert "unknown cell 'no_such_cell'" in found[0].message
    close(client, path)
    await published(client, path)


async def test_task_and_gdp_files_are_checked(client: LanguageClient) -> None:
    task = PROGRAMS / "task" / "tornillo.task"
    found = await open_and_wait(client, task, language="task")
    assert [(str(d.code), d.severity, d.message.split("\n")[0]) for d in found] == [
        ("W920", lsp.DiagnosticSeverity.Warning, "'12,0' read as 12 (a decimal comma)")
    ]
    close(client, task)
    await published(client, task)
    gdp = PROGRAMS / "gdp" / "tornillo.gdp"
    assert await open_and_wait(client, gdp, language="gdp") == []
    broken = (PROGRAMS / "gdp" / "tornillo.gdp").read_text(encoding="utf-8").replace("END Perno;", "")
    client.text_document_did_change(
        lsp.DidChangeTextDocumentParams(
            lsp.VersionedTextDocumentIdentifier(version=2, uri=uri(gdp)),
            [lsp.TextDocumentContentChangeWholeDocument(text=broken)],
        )
    )
    found = await published(client, gdp)
    assert [str(d.code) for d in found] == ["E900"]
    close(client, gdp)
    await published(client, gdp)
