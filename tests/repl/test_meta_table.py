"""The REPL's meta-command table covers every command it lists."""

from __future__ import annotations

from robolang.repl import core


def test_every_listed_meta_command_has_a_handler() -> None:
    assert set(core._META) == {*core.META_COMMANDS, "q"}
    assert core._META["exit"] is core._META["quit"] is core._META["q"]
