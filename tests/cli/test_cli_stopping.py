"""``robolang run`` when arms brake to rest: the closing line names the ABORT, --trace shows the stops."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from robolang.cli.commands.run import TerminalView
from robolang.runtime.executor import RunEvent
from tests.cli.conftest import Run
from tests.cli.test_cli_run import write

# the tool 8 in down (8 mm over the default cell's table, a kinematic [[surface]]), then a guarded
# inch down at the guarded speed: the table trips the monitor, whose ABORT (line 5) comes while
# the arm is still moving, so the arm brakes to rest after it and reports its stop at the MOVE (line 3)
GUARDED_ABORT = """BEGIN
  MOVE barm TO ⊗ - 8*zhat*inches WITH DURATION = 1*seconds;
  MOVE barm TO ⊗ - 1*zhat*inches
       ON FORCE(zhat) > 10*ounces DO
         ABORT("table felt");
END
"""

# a run-time error in one branch while the other one's MOVE is under way
ERROR_WHILE_MOVING = """BEGIN
  SCALAR z;
  z ← 0;
  COBEGIN
    MOVE barm TO ⊗ - 4*zhat*inches WITH DURATION = 2*seconds;
    BEGIN
      PAUSE 1*seconds;
      PRINT(1/z);
    END;
  COEND;
END
"""


def traced(line: str) -> tuple[float, str, str]:
    """A --trace line's time (s), ``file:line`` and text."""
    when, where, text = line.strip().split("  ", 2)
    assert when.endswith(" s")
    return float(when[:-2]), where, text


def test_an_abort_during_a_guarded_move_closes_with_the_aborts_line(run_cli: Run, tmp_path: Path) -> None:
    prog = write(tmp_path, "guard.al", GUARDED_ABORT)
    out = tmp_path / "r.json"
    proc = run_cli("run", prog, "--backend", "kinematic", "--report", str(out), expect=3)
    assert proc.stdout == ""  # without --trace the stop is not shown, as monitor trips are not
    lines = proc.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"{prog}: aborted at {prog}:5: table felt (")
    doc = json.loads(out.read_text(encoding="utf-8"))
    assert doc["status"] == "aborted" and doc["exit_code"] == 3
    # the ABORT's event first, the arm's stop when it is at rest: the last event is not the ABORT
    assert [(e["kind"], e["line"]) for e in doc["events"]] == [("monitor", 4), ("abort", 5), ("stop", 3)]
    abort, stop = doc["events"][1], doc["events"][2]
    assert stop["t_s"] > abort["t_s"] and stop["text"].startswith("barm stopped in ")


def test_trace_shows_the_stop_as_it_shows_a_monitor_trip(run_cli: Run, tmp_path: Path) -> None:
    prog = write(tmp_path, "guard.al", GUARDED_ABORT)
    proc = run_cli("run", prog, "--backend", "kinematic", "--trace", expect=3)
    lines = [traced(line) for line in proc.stdout.splitlines()]
    assert [where for _, where, _ in lines] == [f"{prog}:{n}" for n in (2, 3, 4, 5, 3)]
    (_, _, monitor), (t_abort, _, _), (t_stop, _, stop) = lines[2], lines[3], lines[4]
    assert monitor == "** monitor at line 4 fired"
    assert stop.startswith("** barm stopped in ") and stop.endswith(" N)")
    distance = float(stop.split()[4])  # ** barm stopped in X.X mm (peak force Y.Y N)
    assert 0.0 <= distance <= 1.0  # the guarded speed stops the tool within a millimetre
    assert t_stop > t_abort  # at rest after the ABORT
    assert proc.stderr.splitlines()[-1].startswith(f"{prog}: aborted at {prog}:5: table felt (")


def test_a_runtime_error_while_an_arm_moves_still_shows_its_place(run_cli: Run, tmp_path: Path) -> None:
    prog = write(tmp_path, "err.al", ERROR_WHILE_MOVING)
    out = tmp_path / "r.json"
    proc = run_cli("run", prog, "--backend", "kinematic", "--trace", "--report", str(out), expect=3)
    assert proc.stderr.startswith(f"{prog}:8:13: error[E705]: division by zero\n")
    assert proc.stderr.splitlines()[-1].startswith(f"{prog}: run-time error (")
    _, where, text = traced(proc.stdout.splitlines()[-1])
    assert where == f"{prog}:5" and text.startswith("** barm stopped in ")  # the braked MOVE's line
    doc = json.loads(out.read_text(encoding="utf-8"))
    events = [(e["kind"], e["line"]) for e in doc["events"] if e["kind"] != "trace"]
    assert events == [("error", 8), ("stop", 5)]
    assert doc["diagnostics"][0]["code"] == "E705" and doc["diagnostics"][0]["line"] == 8


@pytest.mark.parametrize("kind", ["stop", "slip", "moving", "monitor"])
def test_the_terminal_shows_the_marked_events_only_under_trace(
        kind: str, capsys: pytest.CaptureFixture[str]) -> None:
    event = RunEvent(1.25, "p.al", 7, kind, "bolt slipped in bhand")
    TerminalView(trace=False).event(event)
    assert capsys.readouterr() == ("", "")
    TerminalView(trace=True).event(event)
    assert capsys.readouterr() == ("    1.250 s  p.al:7  ** bolt slipped in bhand\n", "")


@pytest.mark.parametrize("kind", ["warning", "abort", "error"])
def test_warnings_aborts_and_errors_are_left_to_the_diagnostics_and_closing_line(
        kind: str, capsys: pytest.CaptureFixture[str]) -> None:
    TerminalView(trace=True).event(RunEvent(1.25, "p.al", 7, kind, "something"))
    assert capsys.readouterr() == ("", "")
