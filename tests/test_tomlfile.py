"""robolang.tomlfile: reading a TOML file with its lines, finding keys, checking values."""

from __future__ import annotations

from pathlib import Path

import pytest

from robolang.tomlfile import (
    SIZE,
    Place,
    Range,
    checked,
    header_line,
    number_list,
    read_toml,
    table_lines,
    text_value,
    unknown_keys,
)


class _Bad(ValueError):
    pass


TEXT = ('name = "x"\n\n[[arm]]\nname = "barm"\nbase.xyz = [0, 0, 1]\n\n'
        '[frames]\nf = {}\n[[arm]]\nrobot = "p"\n')


def test_read_toml_gives_text_and_data(tmp_path: Path) -> None:
    path = tmp_path / "c.toml"
    path.write_text(TEXT, encoding="utf-8")
    text, data = read_toml(path, "cell file", _Bad)
    assert text == TEXT
    assert data["arm"][1]["robot"] == "p"


def test_read_toml_locates_invalid_utf8(tmp_path: Path) -> None:
    path = tmp_path / "c.toml"
    path.write_bytes(b'name = "x"\n\ntitle = "\xff"\n')
    expected = r"c\.toml:3: the cell file is not UTF-8 text \(invalid start byte at byte 21\)"
    with pytest.raises(_Bad, match=expected):
        read_toml(path, "cell file", _Bad)


def test_read_toml_missing_folder_and_invalid(tmp_path: Path) -> None:
    with pytest.raises(_Bad, match="no such robot model"):
        read_toml(tmp_path / "none.toml", "robot model", _Bad)
    with pytest.raises(_Bad, match="cannot read the robot model: it is a folder"):
        read_toml(tmp_path, "robot model", _Bad)
    path = tmp_path / "c.toml"
    path.write_text("a = \n", encoding="utf-8")
    with pytest.raises(_Bad, match=r"c\.toml(:1)?: invalid TOML: "):
        read_toml(path, "cell file", _Bad)


def test_place_finds_the_line_of_a_key_and_of_a_table() -> None:
    top = Place("c.toml", tuple(TEXT.splitlines()))
    assert table_lines(TEXT, "arm") == [3, 9]
    assert header_line(top, "frames") == 7
    arm = top.table(3, "arm barm")
    assert arm.key_line("name") == 4
    assert arm.key_line("base") == 5  # a dotted key
    assert arm.key_line("robot") == 3  # written in the next table: the table's own line
    assert arm.at("base") == "c.toml:5: arm barm"
    assert top.at("frames") == "c.toml:7"  # a top-level key written as its own table
    assert top.table(3, by_key=False).at("name") == "c.toml:3"


def test_checked_converts_and_refuses_with_the_value_as_written() -> None:
    assert checked(2, "f:1", "size", SIZE, 1e-3, "mm", error=_Bad) == pytest.approx(2e-3)
    with pytest.raises(_Bad, match=r"^f:1: size must be a size from 0\.1 mm to 1000 m, got -1 mm$"):
        checked(-1, "f:1", "size", SIZE, 1e-3, "mm", error=_Bad)
    with pytest.raises(_Bad, match=r"^f:1: size must be a number, got True$"):
        checked(True, "f:1", "size", SIZE, error=_Bad)
    with pytest.raises(_Bad, match=r"got 99999999…\(400 digits\)$"):
        checked(int("9" * 400), "f:1", "size", SIZE, error=_Bad)
    positive = Range(0.0, 1.0, "a positive fraction", open_low=True)
    assert not positive.admits(0.0) and positive.admits(1.0) and not positive.admits(float("nan"))


def test_number_list_text_value_and_unknown_keys() -> None:
    assert number_list([1, 2], (2, 3), "f:1: at is [x, y]", error=_Bad) == [1, 2]
    with pytest.raises(_Bad, match=r"^f:1: at is \[x, y\], got \[1\]$"):
        number_list([1], 2, "f:1: at is [x, y]", error=_Bad)
    assert text_value("barm", "f:1", "name", r"[a-z]+", "a name", error=_Bad) == "barm"
    with pytest.raises(_Bad, match=r"^f:1: name 'B-1' is not a name$"):
        text_value("B-1", "f:1", "name", r"[a-z]+", "a name", error=_Bad)
    with pytest.raises(_Bad, match=r"^f:1: name must be a string, got 3$"):
        text_value(3, "f:1", "name", error=_Bad)
    place = Place("c.toml", ("nmae = 1",))
    with pytest.raises(_Bad, match=r"^c\.toml:1: a cell file has no key 'nmae' \(did you mean 'name'\?\)$"):
        unknown_keys({"nmae": 1}, ("name", "title"), place, "a cell file", error=_Bad)
