"""tests/benchmarks/robustness.py: its classifier on synthetic reports, its cell edits and seats."""

from __future__ import annotations

import importlib.util
import sys
import tomllib
from types import ModuleType
from typing import Any

import pytest

from tests.conftest import REPO


def _load() -> ModuleType:
    path = REPO / "tests" / "benchmarks" / "robustness.py"
    spec = importlib.util.spec_from_file_location("robustness_script", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up while the class is built
    spec.loader.exec_module(module)
    return module


rb = _load()
SEAT = rb.Seat("tornillo", 457.2, 381.0, 63.5, clearance_mm=1.27)


def _report(status: str = "ok", code: int = 0, message: str = "", at: tuple[float, float, float] | None =
            (457.2, 381.0, 63.5), diagnostics: list[dict[str, Any]] | None = None,
            events: list[dict[str, Any]] | None = None) -> dict[str, Any]:
    objects = {} if at is None else {"tornillo": {"position_mm": list(at), "quaternion_xyzw": [0, 0, 0, 1]}}
    return {"status": status, "exit_code": code, "message": message, "objects": objects,
            "diagnostics": diagnostics or [], "events": events or [], "sim_time_s": 19.6}


def test_a_bolt_on_the_axis_at_its_height_is_seated() -> None:
    o = rb.classify(_report(at=(457.9, 381.6, 64.9)), SEAT, 0)
    assert (o.kind, o.label) == ("seated", "seated")
    assert o.off_axis_mm == pytest.approx(0.921954, abs=1e-6)
    assert o.height_error_mm == pytest.approx(1.4, abs=1e-9)


def test_a_bolt_leaning_on_the_holes_wall_is_seated() -> None:
    # 1.10 mm off the axis: inside the 1.27 mm clearance (+ 0.5 mm margin), against the wall
    o = rb.classify(_report(at=(458.3, 381.0, 63.5)), SEAT, 0)
    assert (o.kind, o.off_axis_mm) == ("seated", pytest.approx(1.1, abs=1e-9))
    # 1.80 mm: beyond the clearance and its margin
    assert rb.classify(_report(at=(459.0, 381.0, 63.5)), SEAT, 0).kind == "ok but NOT seated"


@pytest.mark.parametrize(("at", "detail"), [
    ((459.2, 381.0, 63.5), "tornillo 2.00 mm from the axis, +0.00 mm from seated"),
    ((457.2, 381.0, 61.9), "tornillo 0.00 mm from the axis, -1.60 mm from seated"),
    ((635.0, 508.0, 12.7), "tornillo 218.50 mm from the axis, -50.80 mm from seated"),
])
def test_ok_with_the_bolt_elsewhere_is_the_forbidden_class(at: tuple[float, float, float],
                                                           detail: str) -> None:
    o = rb.classify(_report(at=at), SEAT, 0)
    assert (o.kind, o.label, o.detail) == ("ok but NOT seated", "ok but NOT seated", detail)


def test_ok_without_the_bolt_in_the_report_is_not_seated() -> None:
    o = rb.classify(_report(at=None), SEAT, 0)
    assert (o.kind, o.detail) == ("ok but NOT seated", "tornillo is not in the report's objects")


def test_an_abort_is_named_by_its_message() -> None:
    o = rb.classify(_report("aborted", 3, "No hay agujero", at=(459.6, 381.0, 89.0)), SEAT, 3)
    assert (o.kind, o.label) == ("aborted", "aborted: No hay agujero")
    assert o.off_axis_mm == pytest.approx(2.4, abs=1e-9)


def test_a_run_time_error_is_named_by_its_code_and_line() -> None:
    diagnostic = {"severity": "error", "code": "E719", "message": "barm's wrist sensor overloaded",
                  "line": 13}
    o = rb.classify(_report("error", 3, "barm's wrist sensor overloaded", diagnostics=[
        {"severity": "warning", "code": "W101", "line": 2, "message": "w"}, diagnostic]), None, 3)
    assert (o.kind, o.label, o.detail) == ("error", "error E719 line 13", "barm's wrist sensor overloaded")
    # without diagnostics, the error event says it
    o = rb.classify(_report("error", 3, "x", events=[
        {"kind": "print", "line": 3, "text": "hi"},
        {"kind": "error", "line": 40, "text": "error[E718]: tornillo is 2.0 mm inside barm"}]), SEAT, 3)
    assert (o.kind, o.label) == ("error", "error E718 line 40")


def test_no_report_or_another_exit_code_is_no_result() -> None:
    assert rb.classify(None, SEAT, 70).label == "no report (exit 70)"
    o = rb.classify(_report("error", 2, "bad cell"), SEAT, 2)
    assert (o.kind, o.label, o.detail) == ("no result", "exit 2 (error)", "bad cell")


def test_a_run_with_no_part_is_just_ok() -> None:
    assert rb.classify(_report(at=None), None, 0).label == "ok"


CELL = """name = "c"
length_unit = "in"

[[body]]
name = "bloque"
shape = "block_with_hole"
size = [3, 4, 3]
at = { xyz = [18, 15, 1.5], rotations = [["z", 90]] }
hole = { diameter = 0.6, depth = 1.5, at = [0.5, 0] }
stiffness_N_per_mm = 10        # soft
damping_N_s_per_mm = 0.1

[[body]]
name = "tornillo"
shape = "cylinder"
size = [0.5, 1.0]
at = { xyz = [25, 20, 0.5] }
friction = 0.6

[frames]
bloque = { xyz = [20, 15, 0], rotations = [["z", 90]] }
"""


def test_the_cell_edits_touch_only_the_named_body() -> None:
    moved = tomllib.loads(rb.shift_body(CELL, "bloque", 0.5 / 25.4, -1 / 25.4))
    assert moved["body"][0]["at"]["xyz"] == pytest.approx([18 + 0.5 / 25.4, 15 - 1 / 25.4, 1.5], abs=1e-12)
    assert moved["body"][1]["at"]["xyz"] == [25, 20, 0.5]
    assert moved["frames"]["bloque"]["xyz"] == [20, 15, 0]  # the program's belief is not moved
    edited = tomllib.loads(rb.set_body_number(rb.set_body_number(CELL, "tornillo", "friction", 1.5),
                                              "bloque", "friction", 0.1))
    assert [b.get("friction") for b in edited["body"]] == [0.1, 1.5]
    rigid = tomllib.loads(rb.remove_body_keys(CELL, "bloque", ("stiffness_N_per_mm", "damping_N_s_per_mm")))
    assert "stiffness_N_per_mm" not in rigid["body"][0] and "damping_N_s_per_mm" not in rigid["body"][0]
    with pytest.raises(ValueError, match="no \\[\\[body\\]\\] named nada"):
        rb.shift_body(CELL, "nada", 1, 0)


def test_the_seat_follows_the_block_and_its_turned_hole() -> None:
    seat = rb.seat_of(CELL, "tornillo")
    # the hole 0.5 in along the block's x, turned 90° about z: +0.5 in along the world's y
    assert (seat.x_mm, seat.y_mm, seat.z_mm) == pytest.approx((457.2, 393.7, 63.5), abs=1e-9)
    assert seat.clearance_mm == pytest.approx(1.27, abs=1e-9)
    peg = rb.seat_of(CELL, "tornillo", to_bottom=True)  # resting on the hole's bottom: 1.5 + 0.5 in
    assert peg.z_mm == pytest.approx(50.8, abs=1e-9)


def test_the_shipped_cells_give_the_documented_seats() -> None:
    bolt = rb.seat_of(rb.shipped(rb.TORNILLO_CELL), "tornillo")
    assert (bolt.x_mm, bolt.y_mm, bolt.z_mm) == pytest.approx((457.2, 381.0, 63.5), abs=1e-9)
    peg = rb.seat_of(rb.shipped(rb.PEG_CELL), "peg", to_bottom=True)
    assert (peg.x_mm, peg.y_mm, peg.z_mm) == pytest.approx((635.0, 635.0, 15.24), abs=1e-9)


def test_the_sensor_forces_are_read_from_the_print() -> None:
    report = _report(events=[{"kind": "print", "line": 5, "text": "fuerza: 0.0008 N -0.0176 N -1.2e-05 N"}])
    assert rb.sensor_forces(report) == (0.0008, -0.0176, -1.2e-05)
    assert rb.sensor_forces(_report()) is None
