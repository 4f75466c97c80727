"""Synthesis depends only on the task and the seed: not on the process, the CPU's SIMD path or the clock."""

from __future__ import annotations

import itertools
import os
import subprocess
import sys
import time

import pytest

from robolang.diagnostics import RobolangError
from robolang.source import SourceFile
from robolang.task import motion
from robolang.task.language import parse
from robolang.task.synth import synthesize
from tests.conftest import REPO

BOLT_ROUND_THE_WALL = REPO / "programs" / "task" / "tornillo_muro.task"
#: numpy's dispatch targets above the baseline, by the names of numpy 2.x (X86_V3: AVX2 and FMA3;
#: X86_V4: AVX-512) and of numpy 1.x; a name a version does not know is ignored.
NO_SIMD = ("X86_V3 X86_V4 AVX512_ICL AVX512_SPR "
           "AVX512F AVX512CD AVX512_SKX AVX512_CLX AVX512_CNL AVX2 FMA3")
ACTIVE_DISPATCH = ("from numpy._core import _multiarray_umath as m;"
                   "print(sorted(f for f in m.__cpu_dispatch__ if m.__cpu_features__.get(f)))")


def _synth_in_a_process(env: dict[str, str]) -> str:
    proc = subprocess.run([sys.executable, "-m", "robolang", "synth", str(BOLT_ROUND_THE_WALL)],
                          capture_output=True, text=True, timeout=300, env=env, cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout


def test_the_bolt_task_synthesises_the_same_al_in_two_processes_one_without_simd() -> None:
    plain = {k: v for k, v in os.environ.items() if k != "NPY_DISABLE_CPU_FEATURES"}
    scalar = {**plain, "NPY_DISABLE_CPU_FEATURES": NO_SIMD}
    # the variable does take numpy off its vector paths (where this CPU has any)
    active = subprocess.run([sys.executable, "-c", ACTIVE_DISPATCH], capture_output=True, text=True,
                            env=scalar, timeout=60, check=True)
    assert active.stdout.strip() == "[]", active.stdout
    first, second = _synth_in_a_process(plain), _synth_in_a_process(scalar)
    assert "free motion: RRT-Connect" in first and "VIA via1_1" in first  # the planner did run
    assert first == second


def _synth(name: str) -> str:
    return synthesize(parse(SourceFile.read(REPO / "programs" / "task" / f"{name}.task"))).program


def test_the_plan_does_not_read_the_clock_or_depend_on_what_was_planned_before(
        monkeypatch: pytest.MonkeyPatch) -> None:
    normal = _synth("tornillo_muro")
    ticks = itertools.count()
    # a machine a million times slower: every look at the clock finds an hour gone
    monkeypatch.setattr(time, "perf_counter", lambda: 3600.0 * next(ticks))
    monkeypatch.setattr(time, "monotonic", lambda: 3600.0 * next(ticks))
    monkeypatch.setattr(time, "time", lambda: 3600.0 * next(ticks))
    slow = _synth("tornillo_muro")
    assert next(ticks) > 0  # the clock was looked at (for the reported planning time only)
    assert slow == normal  # a wall-clock budget would have cut the planner short
    monkeypatch.undo()
    _synth("muro")  # three plans of another task in the same process, then the bolt's again
    assert _synth("tornillo_muro") == normal


def test_the_planners_budget_is_a_count_of_collision_checks(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(motion, "CHECK_BUDGET", 1)  # spent on the start: RRT-Connect stops at once
    with pytest.raises(RobolangError) as exc:
        synthesize(parse(SourceFile.read(BOLT_ROUND_THE_WALL)))
    d = exc.value.diagnostics[0]
    assert (d.code, d.span.line) == ("E928", 10)
    assert d.message == ("place tornillo (Punta) on Bloque: no collision-free path found (RRT-Connect, "
                         "3 attempts of 1 collision check each)")
