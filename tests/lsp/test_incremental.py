"""Re-parsing only the edited statements gives exactly the tree (spans included) of a full parse."""

from __future__ import annotations

import dataclasses
import random

import pytest

from robolang.al.loader import parse_source
from robolang.diagnostics import RobolangError
from robolang.frontend import front_end_pass
from robolang.lsp.incremental import StatementCache
from robolang.source import SourceFile, Span
from tests.conftest import REPO


def _shape(node: object, out: list[object]) -> list[object]:
    """Every node class, value and span of a tree, in order (spans are left out of ==)."""
    if isinstance(node, Span | str | int | float | bool) or node is None:
        out.append(node)
    elif isinstance(node, tuple):
        for item in node:
            _shape(item, out)
    elif dataclasses.is_dataclass(node):
        out.append(type(node).__name__)
        for f in dataclasses.fields(node):
            _shape(getattr(node, f.name), out)
    return out


def _edits(text: str, rng: random.Random) -> list[str]:
    lines = text.split("\n")
    out = []
    for _ in range(8):
        k = rng.randrange(len(lines))
        new = list(lines)
        choice = rng.randrange(5)
        if choice == 0:
            new.insert(k, "")
        elif choice == 1:
            new[k] = new[k] + "  "
        elif choice == 2:
            new[k] = new[k].replace("1", "17", 1)
        elif choice == 3:
            new.insert(k, "  x_nuevo ← 3*inches;")
        else:
            new[k] = new[k][: len(new[k]) // 2]  # often a syntax error: the cache must survive it
        out.append("\n".join(new))
        lines = new if choice != 4 and rng.random() < 0.5 else lines  # keep good texts only
    return out


@pytest.mark.parametrize("program", ["language_tour.al", "tornillo.al", "palletize.al"])
def test_incremental_parse_equals_a_full_parse(program: str) -> None:
    text = (REPO / "programs" / "al" / program).read_text(encoding="utf-8")
    cache = StatementCache()
    rng = random.Random(program)
    with front_end_pass():
        cache.parse(SourceFile("p.al", text))
        for new in _edits(text, rng):
            source = SourceFile("p.al", new)
            try:
                want = parse_source(source)
            except RobolangError as exc:
                with pytest.raises(RobolangError) as got:
                    cache.parse(source)
                assert got.value.diagnostics == exc.diagnostics
                continue
            got_program, got_warnings = cache.parse(source)
            assert _shape(got_program, []) == _shape(want[0], [])
            assert [(w.code, w.span) for w in got_warnings] == [(w.code, w.span) for w in want[1]]
    assert cache.reused > 0


def test_an_edit_inside_one_statement_is_incremental() -> None:
    text = (REPO / "programs" / "al" / "tornillo.al").read_text(encoding="utf-8")
    cache = StatementCache()
    with front_end_pass():
        cache.parse(SourceFile("t.al", text))
        cache.parse(SourceFile("t.al", text.replace("3*segundos", "4*segundos", 1)))
        cache.parse(
            SourceFile(
                "t.al",
                text.replace("3*segundos", "4*segundos", 1).replace(
                    "FRAME agarre;", "FRAME agarre;\n  FRAME otro;"
                ),
            )
        )
    assert cache.reused == 2


def test_a_labelled_monitor_in_a_case_arm_is_a_label_of_the_block() -> None:
    """The index takes the checker's rule for where labelled monitors belong (CASE arms too)."""
    from robolang.al import check_text
    from robolang.al.loader import load
    from robolang.lsp.index import build_index
    from robolang.source import SourceFile

    text = ("BEGIN SCALAR n; n ← 0;\n"
            "CASE n OF BEGIN bump: ON FORCE(zhat) > 10*ounces DO PRINT(\"b\") END;\n"
            "ENABLE bump END\n")
    checked = check_text(text, "<case>")
    assert not [d for d in checked.diagnostics if d.is_error]
    index = build_index("al", load(SourceFile("<case>", text)).program)
    labels = [d for d in index.definitions if d.kind == "label"]
    assert [(d.name, d.span.line) for d in labels] == [("bump", 2)]
