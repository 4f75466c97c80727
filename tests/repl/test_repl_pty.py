"""The interactive REPL driven through a pseudo-terminal (pexpect): what a user at a terminal sees."""

from __future__ import annotations

import os
import re
import signal
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pexpect
import pytest

from tests.helpers import default_sigint

_ANSI = re.compile(r"\x1b\[[0-9;?]*[A-Za-z]|\x1b[=>]|\r")


def _plain(text: str) -> str:
    return _ANSI.sub("", text)


class Terminal:
    """A robolang REPL on a pty; ``expect`` matches against the output with escape codes removed."""

    def __init__(self, *args: str, cwd: Path, history: Path) -> None:
        env = dict(os.environ, PROMPT_TOOLKIT_NO_CPR="1", ROBOLANG_HISTORY=str(history), TERM="xterm")
        self.child = pexpect.spawn(sys.executable, ["-m", "robolang", "repl", *args], env=env, cwd=str(cwd),
                                   encoding="utf-8", timeout=30, dimensions=(40, 140),
                                   preexec_fn=default_sigint)
        self.seen = ""

    def expect(self, pattern: str, timeout: float = 30) -> str:
        """Wait until ``pattern`` (a regex) shows up in the plain output; returns the text up to it."""
        regex = re.compile(pattern)
        deadline = time.monotonic() + timeout
        while True:
            m = regex.search(self.seen)
            if m:
                before, self.seen = self.seen[: m.end()], self.seen[m.end():]
                return before
            if time.monotonic() > deadline:
                raise AssertionError(f"no {pattern!r} in the output; it ends with:\n{self.seen[-1500:]}")
            try:
                self.seen += _plain(self.child.read_nonblocking(4096, timeout=0.2))
            except pexpect.TIMEOUT:
                continue

    def prompt(self, dialect: str = "al") -> str:
        return self.expect(rf"{dialect}>")

    def line(self, text: str) -> None:
        self.child.send(text + "\r")

    def close(self) -> int:
        self.child.expect(pexpect.EOF, timeout=30)
        self.child.close()
        return int(self.child.exitstatus if self.child.exitstatus is not None else -1)


@pytest.fixture
def term(tmp_path: Path) -> Iterator[Terminal]:
    t = Terminal("--backend", "kinematic", cwd=tmp_path, history=tmp_path / "history")
    t.prompt()
    yield t
    if t.child.isalive():
        t.child.terminate(force=True)


def test_multi_line_input_continues_until_the_statement_is_complete(term: Terminal) -> None:
    term.line("BEGIN")
    term.expect(r"\.\.\.")  # the continuation prompt
    term.line('  PRINT("in the block");')
    term.line("END")
    term.expect("in the block")
    term.prompt()
    term.line("IF TRUE THEN")
    term.expect(r"\.\.\.")
    term.line('  PRINT("then branch")')
    term.expect("then branch")
    term.prompt()


def test_tab_completes_keywords_and_session_names(term: Terminal) -> None:
    term.line("FRAME pick_point; pick_point ← barm;")
    term.prompt()
    term.child.send("PRI")
    term.child.send("\t")
    term.expect("PRINT")
    term.child.send("(POS(pick_p")
    term.child.send("\t")
    term.expect("pick_point")
    term.line(") - POS(barm));")
    term.expect(r"\(0, 0, 0\) mm")
    term.prompt()


def test_an_error_does_not_end_the_session(term: Terminal) -> None:
    term.line("MOVE barm TO nowhere;")
    term.expect(r"<in 1>:1:14: error\[E202\]: unknown name 'nowhere'")
    term.prompt()
    term.line("MOVE barm TO FRAME(nilrot, VECTOR(5000, 0, 0)*mm);")
    term.expect(r"error\[E7\d\d\]")
    term.prompt()
    term.line("PRINT(6*7);")
    term.expect("42")
    term.prompt()
    term.child.sendeof()
    assert term.close() == 0


def test_ctrl_c_stops_a_long_motion_and_returns_to_the_prompt(term: Terminal) -> None:
    term.line("z0 ← ZCOMP(POS(barm));")
    term.prompt()
    term.line("MOVE barm TO barm*TRANS(nilrot, VECTOR(0, 0, 100)*mm) WITH DURATION = 30*seconds;")
    time.sleep(2.0)  # the REPL runs in real time: the arm is a few mm on its way
    term.child.sendintr()
    term.expect("interrupted: the arms decelerated to rest")
    term.prompt()
    term.line("PRINT(z0 - ZCOMP(POS(barm)));")
    shown = term.expect(r"(-?[\d.]+) mm")
    travelled = float(re.findall(r"(-?[\d.]+) mm", shown)[-1])
    assert 0.5 < travelled < 50.0  # part-way: neither at the start nor at the goal (100 mm)
    term.prompt()


def test_jog_mode_moves_the_selected_joint_by_the_step(term: Terminal) -> None:
    term.line(":jog")
    term.expect("JOG barm")
    term.child.send("2")
    term.child.send("+")
    term.child.send("+")
    time.sleep(1.0)
    term.child.send("h")  # HERE p1
    term.expect("taught p1")
    term.child.send("\r")
    term.prompt()
    term.line(":where")
    term.expect(r"J2 -35\.0°")  # -45° and two steps of 5°
    term.prompt()
    term.line(":teach")
    term.expect(r"1\. p1 \(barm\)")
    term.prompt()


def test_jog_mode_shows_a_limit_instead_of_passing_it(term: Terminal) -> None:
    term.line(":jog")
    term.expect("JOG barm")
    term.child.send("]")
    term.child.send("]")  # a 30° step
    for _ in range(12):
        term.child.send("3")
        term.child.send("+")
    term.expect("would reach")
    term.child.send("q")
    term.prompt()


def test_aml_guide_enters_jog_mode_and_returns_on_enter(tmp_path: Path) -> None:
    t = Terminal("--dialect", "aml", "--backend", "kinematic", cwd=tmp_path, history=tmp_path / "h")
    try:
        t.prompt("aml")
        t.line("GUIDE(<1>);")
        t.expect("GUIDE: joints 1")
        t.child.send("+")  # joint 1 of the RS-1 is a slide: one step of 10 mm
        time.sleep(1.0)
        t.child.send("\r")
        t.prompt("aml")
        t.line("PRINT(WHERE(1));")
        t.expect(r"\b10\b|0\.3937")  # AML shows the slide in inches: 10 mm = 0.3937 in
        t.prompt("aml")
    finally:
        if t.child.isalive():
            t.child.terminate(force=True)


def test_ctrl_d_closes_the_recording_and_keeps_the_history(tmp_path: Path) -> None:
    from robolang.recording.reader import read

    rec = tmp_path / "session.rrd"
    t = Terminal("--backend", "kinematic", "--record", str(rec), cwd=tmp_path, history=tmp_path / "history")
    t.prompt()
    t.line("MOVE barm TO barm*TRANS(nilrot, VECTOR(0, 0, 20)*mm);")
    t.prompt()
    t.child.sendeof()
    assert t.close() == 0
    times, _ = read(rec).series("/series/barm/q_actual")
    assert times[-1] > 0.2
    assert "MOVE barm TO barm*TRANS" in (tmp_path / "history").read_text(encoding="utf-8")


def test_sigterm_ends_the_session_with_143_and_a_closed_recording(tmp_path: Path) -> None:
    from robolang.recording.reader import read

    rec = tmp_path / "session.rrd"
    t = Terminal("--backend", "kinematic", "--record", str(rec), cwd=tmp_path, history=tmp_path / "history")
    t.prompt()
    t.line("MOVE barm TO barm*TRANS(nilrot, VECTOR(0, 0, 50)*mm) WITH DURATION = 20*seconds;")
    time.sleep(1.5)
    t.child.kill(signal.SIGTERM)
    assert t.close() == 143
    times, _ = read(rec).series("/series/barm/q_actual")
    # cut short (the move takes 20 s) with the recording closed and readable; how far it got
    # depends on the machine's speed (on a busy machine the signal can come before the first
    # tick), so only "it did not finish" is asserted
    assert len(times) >= 1 and 0.0 <= times[-1] < 20.0
