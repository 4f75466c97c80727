"""The text-log level of each run event in a rerun recording: errors ERROR, warnings WARN, stops INFO."""

from __future__ import annotations

from pathlib import Path

from robolang.app import check_for_run
from robolang.recording.reader import Recording, read
from robolang.recording.rerun_recorder import RerunRecorder
from robolang.runtime.executor import RunEvent, RunOptions
from robolang.runtime.run import execute
from robolang.workcell.cell import load_cell
from tests.recording.test_recording import verify


def logged(rec: Recording, entity: str) -> list[tuple[str, str]]:
    """``(level, text)`` of a text-log entity, in time order (ties keep the order they were logged in)."""
    _, texts = rec._rows(entity, "TextLog:text")
    _, levels = rec._rows(entity, "TextLog:level")
    return [(str(_one(level)), str(_one(text))) for level, text in zip(levels, texts, strict=True)]


def _one(value: object) -> object:
    return value[0] if isinstance(value, list) else value


def test_each_event_kind_is_logged_at_its_level(tmp_path: Path) -> None:
    out = tmp_path / "levels.rrd"
    recorder = RerunRecorder(out, load_cell("default"), "levels")
    kinds = ["warning", "stop", "slip", "moving", "abort", "error", "note"]
    for i, kind in enumerate(kinds):
        recorder.event(RunEvent(0.5 * i, "p.al", 10 + i, kind, f"the {kind}"))
    recorder.event(RunEvent(4.0, "p.al", 20, "monitor", "monitor at line 20 fired"))
    recorder.close()
    verify(out)
    rec = read(out)
    assert logged(rec, "/log/diagnostics") == [
        ("WARN", "p.al:10  warning: the warning"),
        ("INFO", "p.al:11  stop: the stop"),
        ("WARN", "p.al:12  slip: the slip"),
        ("WARN", "p.al:13  moving: the moving"),
        ("ERROR", "p.al:14  abort: the abort"),
        ("ERROR", "p.al:15  error: the error"),
        ("INFO", "p.al:16  note: the note"),
    ]
    assert logged(rec, "/log/monitors") == [("WARN", "p.al:20  monitor at line 20 fired")]


def test_an_abort_during_a_guarded_move_records_the_abort_then_the_stop(tmp_path: Path) -> None:
    """A real run on the kinematic backend: the W303 warning, the ABORT, and the arm's stop after it."""
    prog = tmp_path / "prog.al"
    prog.write_text("""BEGIN
  MOVE barm TO ⊗ - 4*zhat*inches WITH DURATION = 1*seconds;
  MOVE barm TO ⊗ - 5*zhat*inches WITH DURATION = 1*seconds
       ON FORCE(zhat) > 10*ounces DO
         ABORT("table felt");
END
""", encoding="utf-8")
    cell = load_cell("default")
    program, diagnostics, sources = check_for_run(prog, "al", None, cell)
    assert program is not None and not any(d.is_error for d in diagnostics)
    out = tmp_path / "run.rrd"
    result = execute(program, cell, "kinematic", RunOptions(), sources=sources, save=out)
    assert result.status == "aborted" and result.message == "table felt"
    verify(out)
    entries = logged(read(out), "/log/diagnostics")
    assert [(level, text.split("  ", 1)[1].split(":", 1)[0]) for level, text in entries] == [
        ("WARN", "warning"), ("ERROR", "abort"), ("INFO", "stop")]
    warning, abort, stop = (text for _, text in entries)
    assert warning.startswith(f"{prog}:3  warning: warning[W303]: this guarded MOVE reaches ")
    assert abort == f"{prog}:5  abort: table felt"
    assert stop.startswith(f"{prog}:3  stop: barm stopped in ") and stop.endswith(" N)")
