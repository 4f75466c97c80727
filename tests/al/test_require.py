"""REQUIRE: textual inclusion relative to the including file, cycles, the folder rule, placement."""

from __future__ import annotations

from pathlib import Path

import pytest

from robolang.al import check_file, check_text
from robolang.ir import nodes as ir
from tests.al.util import report, walk

WORLD = "DISTANCE SCALAR width;\nwidth ← 2*inches;\n"


@pytest.fixture
def folder(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "world.al").write_text(WORLD, encoding="utf-8")
    return tmp_path


def write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def test_required_statements_are_spliced_in(folder: Path) -> None:
    write(folder / "main.al", 'REQUIRE "world.al";\nOPEN bhand TO width\n')
    checked = check_file(Path("main.al"))
    assert checked.ok and not checked.diagnostics, report(checked)
    assert checked.program is not None
    assert checked.program.files == ("main.al", "world.al")
    assert set(checked.sources) == {"main.al", "world.al"}
    declare, assign, hand = checked.program.body
    assert isinstance(declare, ir.Declare) and declare.var.name == "width"
    assert isinstance(assign, ir.Assign) and (assign.span.file, assign.span.line) == ("world.al", 2)
    assert isinstance(hand, ir.Hand) and (hand.span.file, hand.span.line) == ("main.al", 2)
    assert isinstance(hand.width, ir.Var) and hand.width.uid == declare.var.uid


def test_require_resolves_relative_to_the_including_file(folder: Path) -> None:
    write(folder / "lib" / "a.al", 'REQUIRE "b.al";\nDISTANCE SCALAR from_a;\n')
    write(folder / "lib" / "b.al", "DISTANCE SCALAR from_b;\n")
    write(folder / "main.al", 'REQUIRE "lib/a.al";\nfrom_a ← 1*inches; from_b ← 2*inches\n')
    checked = check_file(Path("main.al"))
    assert checked.ok, report(checked)
    assert set(checked.sources) == {"main.al", str(Path("lib/a.al")), str(Path("lib/b.al"))}


def test_a_file_required_twice_is_included_once(folder: Path) -> None:
    write(folder / "main.al", 'REQUIRE "world.al";\nREQUIRE "world.al";\nPRINT(width)\n')
    checked = check_file(Path("main.al"))
    assert checked.ok and not checked.diagnostics, report(checked)
    assert checked.program is not None
    assert [s.var.name for s in checked.program.body if isinstance(s, ir.Declare)] == ["width"]


def test_a_file_that_requires_itself(folder: Path) -> None:
    write(folder / "main.al", 'PRINT("x");\nREQUIRE "main.al"\n')
    [d] = check_file(Path("main.al")).diagnostics
    assert (d.code, d.span.file, d.span.line, d.span.column) == ("E503", "main.al", 2, 1)
    assert d.message == "REQUIRE 'main.al' includes itself (directly or through other files)"


def test_a_cycle_through_two_files_is_reported_where_it_closes(folder: Path) -> None:
    write(folder / "a.al", 'REQUIRE "b.al";\n')
    write(folder / "b.al", 'REQUIRE "a.al";\n')
    write(folder / "main.al", 'REQUIRE "a.al";\n')
    [d] = check_file(Path("main.al")).diagnostics
    assert (d.code, d.span.file) == ("E503", "b.al")


def test_require_may_not_leave_the_folder_unless_allowed(folder: Path) -> None:
    write(folder / "outside.al", "DISTANCE SCALAR far;\n")
    write(folder / "prog" / "main.al", 'REQUIRE "../outside.al";\nfar ← 1*inches\n')
    checked = check_file(Path("prog/main.al"))
    [d] = checked.diagnostics
    assert d.code == "E501" and d.hint == "move the file under the program's folder, or pass --allow-outside"
    allowed = check_file(Path("prog/main.al"), allow_outside=True)
    assert allowed.ok and not allowed.diagnostics, report(allowed)


def test_missing_and_unreadable_files(folder: Path) -> None:
    write(folder / "main.al", 'REQUIRE "nope.al";\n')
    [d] = check_file(Path("main.al")).diagnostics
    assert d.code == "E504" and "'nope.al'" in d.message and str(folder / "nope.al") in d.message
    (folder / "bad.al").write_bytes(b"\xff\xfe\x00")
    write(folder / "main2.al", 'REQUIRE "bad.al";\n')
    [d] = check_file(Path("main2.al")).diagnostics
    assert d.code == "E505" and d.span.file == "main2.al"


def test_a_syntax_error_in_a_required_file_names_that_file(folder: Path) -> None:
    write(folder / "broken.al", "FRAME f;\nf ← (bpark\n")
    write(folder / "main.al", 'REQUIRE "broken.al";\nPRINT(1)\n')
    checked = check_file(Path("main.al"))
    [d] = checked.diagnostics
    assert (d.code, d.span.file, d.span.line) == ("E116", "broken.al", 2)
    assert "broken.al" in checked.sources and checked.program is None


def test_require_in_the_outermost_block(folder: Path) -> None:
    write(folder / "main.al", 'BEGIN "main"\n  REQUIRE "world.al";\n  OPEN bhand TO width\nEND "main"\n')
    checked = check_file(Path("main.al"))
    assert checked.ok and not checked.diagnostics, report(checked)


@pytest.mark.parametrize(
    "text",
    [
        'BEGIN BEGIN REQUIRE "world.al" END END',
        'IF TRUE THEN REQUIRE "world.al"',
        'IF TRUE THEN BEGIN REQUIRE "world.al" END',
        'WHILE FALSE DO BEGIN REQUIRE "world.al" END',
        'PROCEDURE p; REQUIRE "world.al"; p()',
        'COBEGIN REQUIRE "world.al"; STOP COEND',
    ],
)
def test_require_deeper_inside_is_an_error(folder: Path, text: str) -> None:
    write(folder / "main.al", text)
    checked = check_file(Path("main.al"))
    assert [d.code for d in checked.diagnostics] == ["E502"], report(checked)
    d = checked.diagnostics[0]
    assert d.span.column == text.index("REQUIRE") + 1


def test_check_text_resolves_require_from_the_working_folder(folder: Path) -> None:
    checked = check_text('REQUIRE "world.al"; OPEN bhand TO width')
    assert checked.ok, report(checked)
    assert checked.program is not None
    [hand] = [s for s in walk(checked.program) if isinstance(s, ir.Hand)]
    assert isinstance(hand.width, ir.Var) and hand.width.name == "width"


def test_a_misplaced_require_after_an_include_without_requires_is_still_found(folder: Path) -> None:
    # world.al never says REQUIRE; the search for misplaced REQUIREs in main.al must go on after it.
    write(folder / "main.al", 'REQUIRE "world.al";\nIF TRUE THEN BEGIN REQUIRE "world.al" END;\n')
    checked = check_file(Path("main.al"))
    assert [(d.code, d.span.line, d.span.column) for d in checked.diagnostics] == [("E502", 2, 20)]
