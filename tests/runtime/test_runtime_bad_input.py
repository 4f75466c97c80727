"""Run-time inputs a fuzzer found; each ends in a run-time diagnostic, never an internal error.

Deep recursion and nesting, inf/nan and absurd durations, huge aggregates and strings,
non-finite IK references, and reports with non-finite numbers.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from robolang.kinematics.robot import robot
from robolang.motion import trajectory as traj_mod
from robolang.runtime.report import json_safe, report
from tests.helpers import run_program_text

OVER = "FRAME(ROT(xhat, 180*deg), VECTOR(25, 20, 3)*inches)"
#: AL has no inf or nan literal (the checker refuses 1e999): programs make them at run time
INF_NAN = "SCALAR big, inf, nan;\nbig ← 1e308;\ninf ← big*10;\nnan ← inf - inf;\n"


def run(body: str, **kw: Any):  # type: ignore[no-untyped-def]
    return run_program_text(f"BEGIN\n{body}\nEND\n", **kw)


def aml(text: str, **kw: Any):  # type: ignore[no-untyped-def]
    return run_program_text(text, dialect="aml", **kw)


def failure(result) -> tuple[str, int, str]:  # type: ignore[no-untyped-def]
    """(code, line, message) of a run that ended in a run-time error."""
    assert result.status == "error" and result.exit_code == 3, (result.status, result.message)
    d = result.diagnostics[0]
    return d.code, d.span.line, d.message


def prints(result) -> list[str]:  # type: ignore[no-untyped-def]
    return [e.text for e in result.events if e.kind == "print"]


# ---- recursion and nesting ----------------------------------------------------------------

AL_DEPTH = """SCALAR PROCEDURE depth (SCALAR n);
BEGIN
  IF n <= 0 THEN RETURN(0);
  RETURN(1 + depth(n - 1));
END;
PRINT("depth ", depth({n}));"""

AML_DEPTH = """DEPTH: SUBR(N);
  IF N LT 1 THEN RETURN(0);
  RETURN(1 + DEPTH(N - 1));
END;
PRINT(DEPTH({n}));
"""


def test_al_recursion_reaches_the_documented_limit_of_200() -> None:
    r = run(AL_DEPTH.format(n=199))  # 200 nested calls
    assert r.status == "ok", r.message
    assert prints(r) == ["depth 199"]
    code, line, message = failure(run(AL_DEPTH.format(n=201)))
    assert (code, line) == ("E708", 5) and "nested more than 200 deep" in message


def test_aml_recursion_reaches_the_documented_limit_of_200() -> None:
    r = aml(AML_DEPTH.format(n=199))
    assert r.status == "ok", r.message
    assert prints(r) == ["199"]
    code, line, message = failure(aml(AML_DEPTH.format(n=201)))
    assert (code, line) == ("E708", 3) and "DEPTH" in message


def test_recursion_does_not_grow_pythons_stack() -> None:
    # 3000 nested AL calls would need ~20 000 Python frames if calls nested generators
    r = run(AL_DEPTH.format(n=2999), max_depth=3000)
    assert r.status == "ok", r.message
    assert prints(r) == ["depth 2999"]


def test_deeply_nested_statements_and_long_expressions_run() -> None:
    ifs = "SCALAR x;\nx ← 1;\n" + "IF x > 0 THEN " * 1000 + 'PRINT("deep");'
    assert prints(run(ifs)) == ["deep"]
    blocks = "BEGIN " * 1000 + 'PRINT("deep");' + " END" * 1000 + ";"
    assert prints(run(blocks)) == ["deep"]
    calls = ("SCALAR x;\nSCALAR PROCEDURE one;\nRETURN(1);\nx ← " + " + ".join(["one"] * 1500)
             + ";\nPRINT(x);")
    assert prints(run(calls)) == ["1500"]


def test_an_expression_deeper_than_the_stack_is_E717(monkeypatch: pytest.MonkeyPatch) -> None:
    from robolang.al import check_text
    from robolang.runtime import executor
    from robolang.runtime.run import execute
    from robolang.workcell.cell import load_cell

    text = ("BEGIN\nSCALAR x;\nSCALAR PROCEDURE one;\nRETURN(1);\nx ← " + " + ".join(["one"] * 600)
            + ";\nEND\n")
    checked = check_text(text, "deep.al")
    assert checked.program is not None
    monkeypatch.setattr(executor, "RECURSION_LIMIT", 0)  # keep Python's limit, made small here
    frames = 0
    f = sys._getframe()
    while f is not None:
        frames, f = frames + 1, f.f_back  # type: ignore[assignment]
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(frames + 300)
    try:
        r = execute(checked.program, load_cell("default"), "kinematic", sources=checked.sources)
    finally:
        sys.setrecursionlimit(old)
    code, line, message = failure(r)
    assert (code, line) == ("E717", 5) and "more deeply than the executor can follow" in message


# ---- time: PAUSE and durations ------------------------------------------------------------


def test_a_pause_longer_than_the_time_limit_is_E711_at_once() -> None:
    code, line, message = failure(run("PAUSE 1e308*seconds;"))
    assert (code, line) == ("E711", 2) and "longer than the limit of 3600 s" in message


def test_a_non_finite_pause_is_E705() -> None:
    for value in ("inf", "nan"):
        code, line, message = failure(run(INF_NAN + f"PAUSE {value}*seconds;"))
        assert (code, line) == ("E705", 6), message
        assert message == f"a PAUSE's time must be a finite number, not {value}"


def test_a_pause_that_ends_after_the_limit_runs_until_it() -> None:
    r = run("PAUSE 5*seconds;\nPAUSE 8*seconds;", max_sim_time=10.0)
    code, line, message = failure(r)
    assert (code, line) == ("E711", 3) and "more than 10 s of simulated time" in message
    assert 10.0 < r.sim_time <= 10.0 + 1 / 240 + 1e-9


@pytest.mark.parametrize(("duration", "code", "text"), [
    ("-1", "E705", "DURATION must be positive, not -1 s"),
    ("0", "E705", "DURATION must be positive, not 0 s"),
    ("1e30", "E711", "the MOVE would take 1e+30 s, longer than the limit of 3600 s"),
    ("inf", "E705", "DURATION must be a finite number, not inf"),
    ("nan", "E705", "DURATION must be a finite number, not nan"),
])
def test_bad_durations_are_errors_at_the_clause(duration: str, code: str, text: str) -> None:
    got = failure(run(INF_NAN + f"MOVE barm TO {OVER} WITH DURATION = {duration}*seconds;"))
    assert got[:2] == (code, 6) and got[2].startswith(text), got


def test_a_duration_beyond_the_planner_is_E703_and_at_most_a_huge_one_is_fine() -> None:
    code, _, message = failure(run(f"MOVE barm TO {OVER} WITH DURATION = 8000*seconds;",
                                   max_sim_time=20000.0))
    assert code == "E703" and "longest motion the planner makes (7600 s)" in message
    r = run(f"MOVE barm TO {OVER} WITH DURATION ≤ 1e30*seconds;")
    assert r.status == "ok", r.message


def test_a_huge_speed_factor_is_E711_and_a_non_finite_one_E703() -> None:
    code, line, message = failure(run(f"MOVE barm TO {OVER} WITH SPEED_FACTOR = 1e30;"))
    assert (code, line) == ("E711", 2) and message.startswith("the MOVE would take ")
    assert message.endswith(" s, longer than the limit of 3600 s of simulated time")
    code, _, message = failure(run(INF_NAN + "SPEED_FACTOR ← nan;\n" + f"MOVE barm TO {OVER};"))
    assert code == "E703" and message == "SPEED_FACTOR must be a positive number, not nan"


def test_a_tiny_aml_speed_is_a_planning_error() -> None:
    code, line, message = failure(aml("SPEED(1e-308);\nMOVE(<1>, <10>);\n"))
    assert (code, line) == ("E703", 2) and "SPEED" in message
    code, _, message = failure(aml("SPEED(1e-6);\nMOVE(<1>, <10>);\n"))
    assert code == "E703" and "7600 s" in message


# ---- non-finite and absurd values --------------------------------------------------------


def test_an_absurd_departure_is_out_of_reach() -> None:
    code, line, message = failure(run(f"MOVE barm TO {OVER} WITH DEPARTURE = 1e308*zhat*inches;"))
    assert (code, line) == ("E704", 2) and "far out of reach" in message


def test_non_finite_motion_values_are_E705() -> None:
    target = "FRAME(ROT(xhat, 180*deg), VECTOR(25, 20, nan)*inches)"
    assert failure(run(INF_NAN + f"MOVE barm TO {target};")) == (
        "E705", 6, "the target has an infinite or undefined (nan) coordinate")
    got = failure(run(INF_NAN + f"MOVE barm TO {OVER} WITH DEPARTURE = inf*zhat*inches;"))
    assert got == ("E705", 6, "an APPROACH or DEPARTURE has an infinite or undefined (nan) coordinate")
    got = failure(aml("A: NEW 1e308;\nB: NEW A*10 - A*10;\nMOVE(<1>, <B>);\n"))
    assert got == ("E705", 3, "a joint target must be a finite number, not nan")


def test_non_finite_selectors_indices_and_loop_bounds_are_E705() -> None:
    got = failure(run(INF_NAN + "CASE inf OF BEGIN PRINT(\"zero\"); END;"))
    assert got == ("E705", 6, "a CASE selector must be a finite number, not inf")
    got = failure(run(INF_NAN + "FRAME ARRAY f[1:3];\nf[nan] ← barm;"))
    assert got == ("E705", 7, "an index must be a finite number, not nan")
    got = failure(run(INF_NAN + "SCALAR i;\nFOR i ← 1 STEP 1 UNTIL nan DO PRINT(i);"))
    assert got == ("E705", 7, "a FOR loop's UNTIL must be a finite number, not nan")
    got = failure(aml("A: NEW <1, 2>;\nB: NEW 1e308;\nPRINT(A(B*10));\n"))
    assert got[:2] == ("E705", 3) and "an index must be a finite number, not inf" in got[2]


def test_inf_and_nan_print_without_warnings(capfd: pytest.CaptureFixture[str]) -> None:
    r = run(INF_NAN + 'PRINT(inf, " ", nan);')
    assert prints(r) == ["inf nan"]
    assert capfd.readouterr().err == ""  # numpy's overflow warnings are silenced in a run


# ---- aggregates and strings --------------------------------------------------------------


def test_an_aggregate_doubled_in_a_loop_stops_at_a_million_elements() -> None:
    r = aml("A: NEW <1>;\nWHILE 1 DO A = <A, A>;\n")
    code, line, message = failure(r)
    assert (code, line) == ("E705", 2) and "more than 1,000,000 elements" in message
    assert r.statements < 100  # 2^20 elements: twenty doublings, not the statement budget


def test_aggregates_nest_at_most_100_deep() -> None:
    r = aml("A: NEW <1>;\nWHILE 1 DO A = <A>;\n")
    code, _, message = failure(r)
    assert code == "E705" and message == "aggregates nest at most 100 deep"


def test_a_string_doubled_in_a_loop_stops_at_a_million_characters() -> None:
    code, line, message = failure(aml("S: NEW 'ab';\nWHILE 1 DO S = S + S;\n"))
    assert (code, line) == ("E705", 2)
    assert message == "the string would be longer than 1,000,000 characters"


# ---- the planner and IK on their own -----------------------------------------------------


def test_the_planner_refuses_non_finite_and_overlong_requests() -> None:
    puma = robot("puma560")
    limits = traj_mod.limits_of(puma)
    q0 = puma.posture("ready")
    q1 = q0 + 0.5
    for duration in (math.nan, math.inf, 1e30):
        with pytest.raises(traj_mod.TrajectoryError, match="a motion lasts at most 7600 s"):
            traj_mod.plan(np.array([q0, q1]), limits, duration)
    bad = q1.copy()
    bad[2] = math.nan
    with pytest.raises(traj_mod.TrajectoryError, match="infinite or undefined"):
        traj_mod.plan(np.array([q0, bad]), limits)
    with pytest.raises(traj_mod.TrajectoryError, match="SPEED"):
        traj_mod.plan(np.array([q0, q1]), traj_mod.limits_of(puma, 1e-308))


def test_ik_refuses_a_non_finite_or_absurd_near() -> None:
    puma = robot("puma560")
    q = puma.posture("ready")
    pose = puma.fk(q)
    for value, text in ((math.inf, "near must be finite joint values"),
                        (math.nan, "near must be finite joint values"),
                        (1e308, "too far from the joint ranges")):
        near = q.copy()
        near[3] = value
        with pytest.raises(ValueError, match=text):
            puma.ik(pose, near=near)
    assert puma.ik(pose, near=q).success


# ---- the report --------------------------------------------------------------------------


def _reject(name: str) -> float:
    raise ValueError(f"non-standard JSON constant {name}")


def test_the_report_has_no_nan_or_infinity() -> None:
    r = run(INF_NAN + 'PRINT(inf, nan);\nMOVE barm TO FRAME(nilrot, VECTOR(nan, 0, 0)*inches);')
    assert failure(r)[0] == "E705"
    # a run whose final state has non-finite numbers (a backend gone wrong) still reports
    arm = dict(r.arms["barm"])
    arm["joints"] = np.full(6, math.nan)
    arm["tool_frame"] = np.full((4, 4), math.inf)
    arm["gripper"] = math.nan
    broken = replace(r, sim_time=math.inf, arms={**r.arms, "barm": arm},
                     objects={"box": np.full((4, 4), math.nan)})
    doc = report(broken, "bad.al", "kinematic", "default")
    text = json.dumps(doc, allow_nan=False)
    back = json.loads(text, parse_constant=_reject)
    assert back["sim_time_s"] is None and back["final"]["joints"] == [None] * 6
    assert back["final"]["tool_frame"][0] == [None] * 4 and back["final"]["gripper_mm"] is None
    assert back["objects"]["box"] == {"position_mm": [None] * 3, "quaternion_xyzw": [None] * 4}
    assert back["status"] == "error" and back["diagnostics"][0]["code"] == "E705"
    assert json_safe({"a": (1.0, math.nan, np.float64(math.inf), "x")}) == {"a": [1.0, None, None, "x"]}


# ---- through the command line ------------------------------------------------------------


def test_the_cli_reports_these_as_run_time_errors(tmp_path: Path) -> None:
    cases = {
        "deep.al": ("BEGIN\n" + AL_DEPTH.format(n=201) + "\nEND\n", "E708"),
        "pause.al": ("BEGIN\n  PAUSE 1e308*seconds;\nEND\n", "E711"),
        "dur.al": (f"BEGIN\n  MOVE barm TO {OVER} WITH DURATION = 1e30*seconds;\nEND\n", "E711"),
        "agg.aml": ("A: NEW <1>;\nWHILE 1 DO A = <A, A>;\n", "E705"),
    }
    for name, (text, code) in cases.items():
        path = tmp_path / name
        path.write_text(text, encoding="utf-8")
        report_path = tmp_path / f"{name}.json"
        proc = subprocess.run(
            [sys.executable, "-m", "robolang", "run", str(path), "--backend", "kinematic",
             "--report", str(report_path)],
            capture_output=True, text=True, timeout=120)
        assert proc.returncode == 3, (name, proc.stderr)
        assert f"error[{code}]" in proc.stderr and "Traceback" not in proc.stderr, proc.stderr
        assert f"{name}:" in proc.stderr and "^" in proc.stderr  # position, source line, caret
        doc = json.loads(report_path.read_text(encoding="utf-8"), parse_constant=_reject)
        assert doc["diagnostics"][0]["code"] == code
