"""Hover, definition, references, rename, symbols, completion, tokens and code actions on shipped programs."""

from __future__ import annotations

import pytest
import pytest_asyncio
from lsprotocol import types as lsp
from pytest_lsp import LanguageClient

from tests.lsp.conftest import PROGRAMS, close, open_and_wait, published, uri

pytestmark = pytest.mark.asyncio(loop_scope="module")

TOUR = PROGRAMS / "al" / "language_tour.al"
HAND_OVER = PROGRAMS / "al" / "hand_over.al"


def _doc(path) -> lsp.TextDocumentIdentifier:  # type: ignore[no-untyped-def]
    return lsp.TextDocumentIdentifier(uri=uri(path))


async def _hover(client: LanguageClient, path, line: int, character: int) -> str:  # type: ignore[no-untyped-def]
    result = await client.text_document_hover_async(
        lsp.HoverParams(_doc(path), lsp.Position(line, character))
    )
    assert result is not None
    assert isinstance(result.contents, lsp.MarkupContent)
    return result.contents.value


@pytest_asyncio.fixture(scope="module", loop_scope="module")
async def tour(client: LanguageClient):  # type: ignore[no-untyped-def]
    assert await open_and_wait(client, TOUR) == []
    yield TOUR
    close(client, TOUR)
    await published(client, TOUR)


async def test_hover_shows_type_and_dimension(client: LanguageClient, tour) -> None:  # type: ignore[no-untyped-def]
    text = await _hover(client, tour, 33, 9)  # twice(delta)
    assert text == (
        "```al\nDISTANCE SCALAR delta\n```\n\nvariable, declared at line 7\n\ndimension: length · SI unit m"
    )
    text = await _hover(client, tour, 27, 3)  # v ← g*t
    assert text.startswith("```al\nVELOCITY SCALAR v\n```")
    assert text.endswith("dimension: velocity · SI unit m/s")


async def test_hover_on_a_procedure_a_unit_a_builtin_and_a_keyword(client: LanguageClient, tour) -> None:  # type: ignore[no-untyped-def]
    assert (await _hover(client, tour, 40, 21)).startswith(
        "```al\nSCALAR PROCEDURE hypot(DISTANCE SCALAR a, DISTANCE SCALAR b)\n```"
    )
    assert await _hover(client, tour, 30, 28) == (
        "```al\ninches\n```\n\nunit **in** of length: 1 inches = 0.0254 m"
    )
    assert await _hover(client, tour, 19, 12) == (
        "```al\nSQRT(scalar) → scalar (dimension halved)\n```\n\nthe square root (the dimension is halved)"
    )
    assert (await _hover(client, tour, 52, 3)).startswith("```al\nMOVE\n```\n\nMOVE subject TO destination")


async def test_definition_of_a_label_and_references_of_a_variable(client: LanguageClient, tour) -> None:  # type: ignore[no-untyped-def]
    found = await client.text_document_definition_async(
        lsp.DefinitionParams(_doc(tour), lsp.Position(53, 11))
    )  # DISABLE guard
    assert found == [lsp.Location(uri(tour), lsp.Range(lsp.Position(51, 2), lsp.Position(51, 7)))]
    refs = await client.text_document_references_async(
        lsp.ReferenceParams(
            context=lsp.ReferenceContext(include_declaration=True),
            text_document=_doc(tour),
            position=lsp.Position(6, 19),
        )
    )  # DISTANCE SCALAR delta
    assert refs is not None
    assert sorted((r.range.start.line, r.range.start.character) for r in refs) == [
        (6, 18),
        (32, 2),
        (33, 8),
        (34, 20),
    ]


async def test_rename_stays_in_the_procedure(client: LanguageClient, tour) -> None:  # type: ignore[no-untyped-def]
    edit = await client.text_document_rename_async(
        lsp.RenameParams(text_document=_doc(tour), position=lsp.Position(23, 4), new_name="dist")
    )  # d ← 2*d
    assert edit is not None and edit.changes is not None
    assert sorted(
        (e.range.start.line, e.range.start.character, e.new_text) for e in edit.changes[uri(tour)]
    ) == [(22, 45, "dist"), (23, 4, "dist"), (23, 10, "dist")]


async def test_document_symbols(client: LanguageClient, tour) -> None:  # type: ignore[no-untyped-def]
    symbols = await client.text_document_document_symbol_async(lsp.DocumentSymbolParams(_doc(tour)))
    assert symbols is not None
    names = [(s.name, s.kind) for s in symbols if isinstance(s, lsp.DocumentSymbol)]
    assert names[:4] == [
        ("jerk", lsp.SymbolKind.TypeParameter),
        ("g", lsp.SymbolKind.Variable),
        ("j", lsp.SymbolKind.Variable),
        ("delta", lsp.SymbolKind.Variable),
    ]
    hypot = next(s for s in symbols if isinstance(s, lsp.DocumentSymbol) and s.name == "hypot")
    assert hypot.kind == lsp.SymbolKind.Function
    assert [c.name for c in hypot.children or []] == ["a", "b"]
    assert ("guard", lsp.SymbolKind.Key) in names


async def test_events_have_references(client: LanguageClient) -> None:
    assert await open_and_wait(client, HAND_OVER) == []
    text = HAND_OVER.read_text(encoding="utf-8").split("\n")
    line = next(i for i, t in enumerate(text) if "EVENT ready" in t)
    refs = await client.text_document_references_async(
        lsp.ReferenceParams(
            context=lsp.ReferenceContext(include_declaration=False),
            text_document=_doc(HAND_OVER),
            position=lsp.Position(line, text[line].index("ready")),
        )
    )
    assert refs is not None
    assert [text[r.range.start.line].strip() for r in refs] == [
        t.strip() for t in text if "ready" in t and "EVENT" not in t
    ]
    close(client, HAND_OVER)
    await published(client, HAND_OVER)


async def test_completion_offers_cell_frames_units_and_names(client: LanguageClient, tmp_path) -> None:
    path = tmp_path / "nuevo.al"
    body = "{ cell: tornillo }\nFRAME agarre;\nMOVE barm TO tala"
    await open_and_wait(client, path, body)
    result = await client.text_document_completion_async(
        lsp.CompletionParams(_doc(path), lsp.Position(2, 17))
    )
    assert result is not None and not isinstance(result, list)
    assert [(i.label, i.kind) for i in result.items] == [
        ("taladro_bloque", lsp.CompletionItemKind.Variable)
    ]
    client.text_document_did_change(
        lsp.DidChangeTextDocumentParams(
            lsp.VersionedTextDocumentIdentifier(version=2, uri=uri(path)),
            [
                lsp.TextDocumentContentChangeWholeDocument(
                    text="{ cell: tornillo }\nFRAME agarre;\nX ← 2*pulg; ag"
                )
            ],
        )
    )
    await published(client, path)
    units = await client.text_document_completion_async(
        lsp.CompletionParams(_doc(path), lsp.Position(2, 10))
    )
    assert units is not None and not isinstance(units, list)
    assert [i.label for i in units.items] == ["pulgada", "pulgadas"]
    names = await client.text_document_completion_async(
        lsp.CompletionParams(_doc(path), lsp.Position(2, 14))
    )
    assert names is not None and not isinstance(names, list)
    assert [i.label for i in names.items][:1] == ["agarre"]
    close(client, path)
    await published(client, path)


async def _actions(client: LanguageClient, path, body: str) -> tuple[list[str], list[tuple]]:  # type: ignore[no-untyped-def]
    found = await open_and_wait(client, path, body)
    actions = await client.text_document_code_action_async(
        lsp.CodeActionParams(
            _doc(path), lsp.Range(lsp.Position(0, 0), lsp.Position(9, 0)), lsp.CodeActionContext(found)
        )
    )
    assert actions is not None
    summary = []
    for action in actions:
        assert isinstance(action, lsp.CodeAction) and action.edit is not None and action.edit.changes
        (edit,) = action.edit.changes[uri(path)]
        summary.append(
            (
                action.title,
                edit.range.start.line,
                edit.range.start.character,
                edit.range.end.character,
                edit.new_text,
            )
        )
    close(client, path)
    await published(client, path)
    return [str(d.code) for d in found], summary


async def test_code_actions_fix_a_typo_and_the_stray_semicolon(client: LanguageClient, tmp_path) -> None:
    body = (
        "BEGIN\n  FRAME feeder;\n  feeder ← FRAME(nilrot, VECTOR(25, 20, 0)*inches);\n"
        "  MOVE barm TO fedeer;\n  WITH DURATION = 2*seconds;\nEND\n"
    )
    codes, summary = await _actions(client, tmp_path / "arreglos.al", body)
    assert codes == ["E202", "W101"]
    assert summary == [("Change to 'feeder'", 3, 15, 21, "feeder"), ("Drop this ';'", 3, 21, 22, "")]


async def test_code_action_writes_the_decimal_point(client: LanguageClient) -> None:
    seed = PROGRAMS / "al" / "seed" / "03_sentencias_de_movimiento.al"
    body = seed.read_text(encoding="utf-8").replace("TO 2.5 *", "TO 2,5 *")
    codes, summary = await _actions(client, seed, body)
    assert codes == ["E102"]
    assert summary == [("Write 2.5", 13, 14, 17, "2.5")]


async def test_semantic_tokens_tell_variables_from_keywords_and_units(client: LanguageClient, tour) -> None:  # type: ignore[no-untyped-def]
    from robolang.lsp.tokens import TOKEN_TYPES

    result = await client.text_document_semantic_tokens_full_async(lsp.SemanticTokensParams(_doc(tour)))
    assert result is not None
    data = result.data
    line = col = 0
    decoded = {}
    for k in range(0, len(data), 5):
        line += data[k]
        col = data[k + 1] if data[k] else col + data[k + 1]
        decoded[(line, col)] = (data[k + 2], TOKEN_TYPES[data[k + 3]])
    assert decoded[(25, 2)] == (1, "variable")  # g ← 9.80665*m/s^2
    assert decoded[(25, 6)] == (7, "number")
    assert decoded[(25, 14)] == (1, "type")  # m
    assert decoded[(17, 2)] == (6, "keyword")  # SCALAR PROCEDURE hypot
    assert decoded[(17, 19)] == (5, "function")
    assert decoded[(17, 42)] == (1, "parameter")
