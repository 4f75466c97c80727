"""The short fuzz run (fixed seeds, about a minute) and the bad inputs the fuzzer found before.

``test_fuzz_short`` fails listing every BUG case (see tests/fuzz/harness.py for what a BUG is),
each with its files saved under pytest's tmp_path and the command that reproduces it. The
regression cases below are named inputs that once crashed, hung or passed silently; each states
the exit code it must end with, and that stderr says why without a traceback. The long run is
``python tests/benchmarks/fuzz.py --cases 2000 --seed 1 --out DIR``.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.fuzz import harness, mutate
from tests.fuzz.mutate import PROGRAMS, Case

SEED = 20240601
#: The short run: in-process front-end cases, and subprocess runs, cells, replays and command lines.
SHORT = {"front": 300, "run": 12, "cell": 12, "csv": 6, "cli": 20}


@pytest.fixture(scope="module")
def trajectory() -> bytes:
    return mutate.trajectory_csv()


def test_fuzz_short(tmp_path: Path, trajectory: bytes) -> None:
    cases = mutate.cases(SEED, SHORT, trajectory)
    assert len(cases) == sum(SHORT.values())
    outcomes = harness.run_batch(cases, tmp_path / "cases")
    verdicts = {o.verdict for o in outcomes}
    assert harness.OK in verdicts and harness.EXPECTED in verdicts  # the mutants do reach both
    bugs = [o for o in outcomes if o.verdict == harness.BUG]
    assert not bugs, f"{len(bugs)} BUG case(s):\n" + harness.bug_report(outcomes, tmp_path / "bugs")


def test_mutator_is_deterministic(trajectory: bytes) -> None:
    counts = {"front": 30, "run": 5, "cell": 5, "csv": 5, "cli": 10}
    assert mutate.cases(7, counts, trajectory) == mutate.cases(7, counts, trajectory)
    assert mutate.cases(7, counts, trajectory) != mutate.cases(8, counts, trajectory)


def test_harness_classifies(tmp_path: Path) -> None:
    case = Case("cli", "strict JSON", ("check", "x.al"), report="r.json")
    (tmp_path / "r.json").write_text('{"t": NaN}', encoding="utf-8")
    verdict, why = harness.classify(case, 3, "", "x.al: run-time error", tmp_path)
    assert (verdict, why[:33]) == (harness.BUG, "--report is not strict JSON: NaN ")
    (tmp_path / "r.json").write_text('{"t": 1.5}', encoding="utf-8")
    assert harness.classify(case, 3, "", "x.al: run-time error", tmp_path) == (harness.EXPECTED, "")
    assert harness.classify(case, 70, "", "robolang: internal error", tmp_path)[0] == harness.BUG
    assert harness.classify(case, None, "", "", tmp_path)[1].startswith("timeout")
    assert harness.classify(case, -11, "", "", tmp_path)[1] == "killed by signal 11"
    assert harness.classify(case, 1, "", "", tmp_path)[1] == "exit 1 without a message on stderr"
    assert harness.classify(case, 0, "", "Traceback (most recent call last):", tmp_path)[0] == harness.BUG


# ------------------------------------------------------------------------------ regressions

RUN = ("--backend", "kinematic", "--max-sim-time", "20")
TORNILLO = (PROGRAMS / "cells" / "tornillo.toml").read_text(encoding="utf-8")
CELL_PROGRAM = ("p.al", b"BEGIN\n  MOVE barm TO bpark;\nEND\n")
CELL_FILES = tuple((p.name, p.read_bytes()) for p in sorted((PROGRAMS / "cells").glob("*.gdp")))
BAD_TITLE = TORNILLO.encode().replace(b'title = "', b'title = "\xff\xfe')  # not UTF-8
DEEP_AL = b"""BEGIN
  SCALAR PROCEDURE deep (SCALAR n);
  BEGIN
    IF n < 1 THEN RETURN(0);
    RETURN(deep(n - 1) + 1);
  END;
  PRINT(deep(300));
END
"""
DEEP_AML = b"""DEEP: SUBR(N);
  IF N LT 1 THEN RETURN(0);
  RETURN(DEEP(N - 1) + 1);
END;
DISPLAY(DEEP(300));
"""
POSE = ("--pose", "400", "100", "300", "180", "0", "0")


def _al(statement: str) -> bytes:
    return f"BEGIN\n  {statement}\nEND\n".encode()


def _run_al(statement: str, expect: tuple[int, ...]) -> Case:
    return Case("run-al", statement, ("run", "{dir}/s.al", *RUN, "--report", "{dir}/r.json"),
                (("s.al", _al(statement)),), mode="subprocess", timeout=120, report="r.json", expect=expect)


def _run(name: str, data: bytes, expect: tuple[int, ...]) -> Case:
    return Case("run", name, ("run", f"{{dir}}/{name}", *RUN), ((name, data),), mode="subprocess",
                timeout=120, expect=expect)


def _check_al(name: str, data: bytes, expect: tuple[int, ...] = (1,)) -> Case:
    return Case("al", name, ("check", "{dir}/s.al"), (("s.al", data),), expect=expect)


def _cell(name: str, old: str, new: str) -> Case:
    assert old in TORNILLO, old
    text = TORNILLO.replace(old, new, 1).encode()
    return _cell_bytes(name, text)


def _cell_bytes(name: str, text: bytes) -> Case:
    return Case("cell", name, ("run", "{dir}/p.al", "--cell", "{dir}/c.toml", *RUN),
                (*CELL_FILES, ("c.toml", text), CELL_PROGRAM), mode="subprocess", timeout=120, expect=(2,))


def _csv(name: str, value: str, trajectory: bytes) -> Case:
    lines = trajectory.decode().splitlines(keepends=True)
    cells = lines[5].split(",")
    cells[0] = value
    lines[5] = ",".join(cells)
    return Case("csv", name, ("replay", "{dir}/t.csv", "--backend", "kinematic"),
                (("t.csv", "".join(lines).encode()),), mode="subprocess", timeout=120, expect=(2,))


def _gdp(name: str, text: str) -> Case:
    return Case("gdp", name, ("model", "{dir}/m.gdp"), (("m.gdp", text.encode()),), expect=(1,))


TORNILLO_TASK = (PROGRAMS / "task" / "tornillo.task").read_text(encoding="utf-8")


def _regressions(trajectory: bytes) -> dict[str, tuple[Case, str]]:
    """Name → (case, a text stderr must contain)."""
    nested = "IF 1 < 2 THEN " * 5000
    return {
        "cell-head-diameter-negative": (_cell("head", "head = { diameter = 0.75", "head = { diameter = -1"),
                                        "head.diameter"),
        "cell-head-diameter-nan": (_cell("head nan", "head = { diameter = 0.75", "head = { diameter = nan"),
                                   "head.diameter"),
        "cell-base-nan": (_cell("base nan", "base = { xyz = [20, 0, 15] }", "base = { xyz = [nan, 0, 15] }"),
                          "c.toml:"),
        "cell-base-inf": (_cell("base inf", "base = { xyz = [20, 0, 15] }", "base = { xyz = [inf, 0, 15] }"),
                          "c.toml:"),
        "cell-color-names": (_cell("color", "color = [0.55, 0.6, 0.7]", 'color = ["red", "green", "blue"]'),
                             "color"),
        "cell-hole-at-one-value": (_cell("hole.at", "at = [0, 0] }", "at = [0] }"), "hole.at"),
        "cell-invalid-utf8": (_cell_bytes("utf-8", BAD_TITLE), "UTF-8"),
        "al-recursion-300": (_run("d.al", DEEP_AL, (3,)), "E708"),
        "aml-recursion-300": (_run("d.aml", DEEP_AML, (3,)), "E708"),
        "al-pause-1e308": (_run_al("PAUSE 1e308*seconds;", (3,)), "error"),
        "al-duration-1e30": (_run_al("MOVE barm TO bpark WITH DURATION = 1e30*seconds;", (3,)), "error"),
        "al-duration-negative": (_run_al("MOVE barm TO bpark WITH DURATION = -1*seconds;", (1, 3)), "error"),
        "al-departure-1e308": (_run_al("MOVE barm TO bpark WITH DEPARTURE = 1e308*zhat*inches;", (3,)),
                               "error"),
        "al-literal-1e999": (_check_al("1e999", _al("PRINT(1e999);")), "1e999"),
        "al-case-1e999": (_check_al("CASE 1e999", _al('CASE 1e999 OF BEGIN PRINT("a"); PRINT("b"); END;')),
                          "1e999"),
        "aml-speed-1e-308": (_run("s.aml", b"SPEED(1e-308);\nMOVE(<1, 2>, <10, 10>);\n", (1, 3)), "error"),
        "replay-t-1e308": (_csv("t = 1e308", "1e308", trajectory), "t.csv"),
        "replay-t-nan": (_csv("t = nan", "nan", trajectory), "t.csv"),
        "ik-near-1e308": (Case("cli", "ik --near", ("ik", "puma560", *POSE, "--near", "1e308", *"00000"),
                               expect=(2,)), "near"),
        "gdp-cylinder-1e400-facets": (_gdp("facets", "CALL SOLID(CYLIND, <<P>>, 30, 4.5, 1e400);\n"),
                                      "m.gdp:1"),
        "gdp-translate-400-digits": (_gdp("translate", "CALL SOLID(CUBO, <<B>>, 40, 40, 40);\n"
                                          f"CALL TRANSLATE(<<B>>, {'9' * 400}, 0, 0);\n"), "m.gdp:2"),
        "task-number-1e3-comma-0": (Case("task", "1e3,0", ("synth", "{dir}/t.task", "-o", "{dir}/t.al"),
                                         (("t.task", TORNILLO_TASK.replace("EQ 12,0", "EQ 1e3,0").encode()),),
                                         timeout=120, expect=(0, 1)), ""),
        "al-if-nested-5000": (Case("al", "nested IF", ("check", "{dir}/n.al"),
                                   (("n.al", _al(nested + 'PRINT("x");')),), mode="subprocess", timeout=120,
                                   expect=(1,)), "n.al"),
        "al-require-nul": (_check_al("REQUIRE NUL", _al('REQUIRE "a\x00b.al";')), "s.al:2"),
        "al-program-dev-zero": (Case("al", "/dev/zero", ("check", "/dev/zero", "--dialect", "al"),
                                     mode="subprocess", timeout=60, expect=(2,)), "/dev/zero"),
        "run-report-unwritable": (Case("cli", "--report /proc", ("run", str(PROGRAMS / "al" / "foo.al"), *RUN,
                                                                 "--report", "/proc/nope/r.json"),
                                       mode="subprocess", timeout=120, expect=(2,)), "/proc/nope"),
    }


REGRESSION_NAMES = sorted(_regressions(b"t_s,a\n0,0\n0,0\n0,0\n0,0\n0,0\n0,0\n"))
#: Regression cases that still fail (the lead removes a name when its fix lands).
NOT_FIXED: frozenset[str] = frozenset()


@pytest.mark.parametrize("name", [
    pytest.param(n, marks=pytest.mark.xfail(strict=False, reason="not fixed yet")) if n in NOT_FIXED else n
    for n in REGRESSION_NAMES
])
def test_regression(name: str, tmp_path: Path, trajectory: bytes) -> None:
    case, message = _regressions(trajectory)[name]
    outcome = harness.run_case(case, tmp_path)
    shown = f"{outcome.command}\nexit {outcome.returncode}\nstderr:\n{outcome.stderr[-3000:]}"
    assert outcome.returncode in case.expect, shown
    assert outcome.verdict != harness.BUG, f"{outcome.why}\n{shown}"
    assert outcome.stderr.strip() and "Traceback" not in outcome.stderr, shown
    assert message in outcome.stderr, shown


def _robolang(*args: str) -> list[str]:
    return [sys.executable, "-m", "robolang", *args]


def _env() -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": str(mutate.REPO)}


@pytest.mark.parametrize("stream", ["stderr", "json"])
def test_regression_check_into_head_keeps_exit_1(stream: str, tmp_path: Path) -> None:
    """``robolang check bad.al | head -1``: the closed pipe must not turn exit 1 into 0."""
    bad = tmp_path / "bad.al"
    bad.write_text("BEGIN\n" + "".join(f"  MOVE barm TO nowhere{i};\n" for i in range(3000)) + "END\n",
                   encoding="utf-8")
    command = " ".join(_robolang("check", str(bad)))
    command += " 2>&1 | head -1" if stream == "stderr" else " --json 2>/dev/null | head -1"
    proc = subprocess.run(["bash", "-c", f"set -o pipefail; {command}"], capture_output=True, text=True,
                          timeout=120, env=_env())
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert proc.stdout.splitlines() == ([f"{bad}:2:16: error[E202]: unknown name 'nowhere0'"]
                                        if stream == "stderr" else ["["]), proc.stdout


@pytest.mark.parametrize("command", ["check", "run"])
def test_regression_fifo_program_does_not_block(command: str, tmp_path: Path) -> None:
    fifo = tmp_path / "fifo.al"
    os.mkfifo(fifo)
    extra = RUN if command == "run" else ()
    try:
        proc = subprocess.run(_robolang(command, str(fifo), *extra), capture_output=True, text=True,
                              timeout=60, env=_env(), cwd=tmp_path, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        pytest.fail(f"robolang {command} on a FIFO blocked for 60 s")
    assert proc.returncode == 2, proc.stderr
    assert "fifo.al" in proc.stderr and "Traceback" not in proc.stderr
