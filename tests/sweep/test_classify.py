"""A run's outcome class from its report, and the measured figures read from it."""

from __future__ import annotations

from typing import Any

import pytest

from robolang.sweep.case import classify
from robolang.sweep.measure import MeasureError, extract, parse_measure, parse_requirement


def _report(
    status: str = "ok",
    message: str = "",
    events: list[dict[str, Any]] | None = None,
    diagnostics: list[dict[str, Any]] | None = None,
) -> dict[str, Any]:
    return {
        "status": status,
        "message": message,
        "exit_code": 0 if status == "ok" else 3,
        "sim_time_s": 19.9,
        "objects": {"tornillo": {"position_mm": [457.2, 381.0, 63.6], "quaternion_xyzw": [0, 0, 0, 1]}},
        "arms": {"barm": {"joints": [10.0, -20.0, 30.0], "gripper_mm": 6.35}},
        "events": events or [],
        "diagnostics": diagnostics or [],
    }


PRINTS = [
    {"kind": "print", "line": 5, "text": "agarrado: la pinza mide 6.35 mm"},
    {"kind": "trace", "line": 6, "text": "MOVE"},
    {"kind": "print", "line": 9, "text": "empujando con -2.78 N y 1e-3 N"},
]


def test_ok_and_the_requirements() -> None:
    seated = parse_requirement("objects.tornillo.position_mm.z=62mm:65mm", ["tornillo"])
    assert classify(_report(), [seated]) == {"outcome": "ok", "code": "", "line": None, "message": ""}
    high = parse_requirement("objects.tornillo.position_mm.z=6.5cm:", ["tornillo"])
    assert (high.low, high.high) == (pytest.approx(65.0), None)
    assert classify(_report(), [high])["message"] == "objects.tornillo.position_mm.z = 63.6, not in 6.5cm:"
    missing = parse_requirement("objects.tornillo.position_mm.z=:1in", [])
    report = _report()
    report["objects"] = {}
    assert classify(report, [missing]) == {
        "outcome": "unmet",
        "code": "",
        "line": None,
        "message": "objects.tornillo.position_mm.z is not in the report",
    }


def test_a_task_whose_relations_do_not_hold_is_unmet() -> None:
    why = "B: (Bloque2_cara3 AGAINST Bloque3_cara1) does not: they are -80.0 mm apart"
    assert classify(_report(), task_lines=[why])["outcome"] == "unmet"


def test_abort_and_run_time_errors_name_their_line() -> None:
    aborted = _report(
        "aborted",
        "No hay agujero",
        events=[
            {"kind": "abort", "line": 38, "text": "No hay agujero"},
            {"kind": "stop", "line": 40, "text": "barm stops"},
        ],
    )
    assert classify(aborted) == {"outcome": "aborted", "code": "", "line": 38, "message": "No hay agujero"}
    error = _report(
        "error",
        "x",
        diagnostics=[
            {"severity": "warning", "code": "W101", "line": 2, "message": "w"},
            {"severity": "error", "code": "E719", "line": 13, "message": "barm's wrist sensor overloaded"},
        ],
    )
    assert classify(error) == {
        "outcome": "error",
        "code": "E719",
        "line": 13,
        "message": "barm's wrist sensor overloaded",
    }
    bare = _report("error", "it broke", events=[{"kind": "error", "line": 7, "text": "it broke"}])
    assert classify(bare) == {"outcome": "error", "code": "", "line": 7, "message": "it broke"}


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("objects.tornillo.position_mm.z", 63.6),
        ("objects.tornillo.position_mm.0", 457.2),
        ("objects.TORNILLO.position_mm.y", 381.0),
        ("arms.barm.joints.2", 30.0),
        ("arms.barm.joints.-1", 30.0),
        ("arms.barm.gripper_mm", 6.35),
        ("sim_time_s", 19.9),
        ("print.1", 6.35),
        ("print.-1", -2.78),
        ("print.2.2", 0.001),
        ("print.3", None),
        ("print.2.3", None),
        ("objects.nada.position_mm.z", None),
        ("arms.barm.joints.7", None),
        ("printed", "empujando con -2.78 N y 1e-3 N"),
    ],
)
def test_measures_read_the_report(field: str, value: object) -> None:
    assert extract(_report(events=PRINTS), parse_measure(field)) == value


@pytest.mark.parametrize(
    ("field", "message"),
    [
        (
            "peak",
            "--measure peak: the report has no field 'peak' (it has: sim_time_s, statements_executed, "
            "exit_code, objects, arms, final, print, printed)",
        ),
        ("print.0", "--measure print.0: write print.N (the N-th PRINT line's first number) or print.N.K"),
        (
            "objects.bolt.position_mm.z",
            "--measure objects.bolt.position_mm.z: the cell has no body 'bolt' (its bodies: tornillo)",
        ),
        (
            "objects..z",
            "--measure objects..z: write a dotted report field (e.g. objects.tornillo.position_mm.z)",
        ),
    ],
)
def test_bad_measures(field: str, message: str) -> None:
    with pytest.raises(MeasureError) as caught:
        parse_measure(field, ["tornillo"], ["barm"])
    assert str(caught.value) == message


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("sim_time_s=1mm:2mm", "--require sim_time_s=1mm:2mm: sim_time_s is in s, not length"),
        ("sim_time_s=3:2", "--require sim_time_s=3:2: LOW is above HIGH"),
        ("sim_time_s=:", "--require sim_time_s=:: write FIELD=LOW:HIGH (either bound may be left out)"),
        ("printed=a:b", "--require printed=a:b: printed is text; require a number (print.N)"),
    ],
)
def test_bad_requirements(text: str, message: str) -> None:
    with pytest.raises(MeasureError) as caught:
        parse_requirement(text)
    assert str(caught.value) == message
