"""What a run is given and what it returns: RunOptions, RunEvent, RunResult, StepResult."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from robolang.diagnostics import Diagnostic
from robolang.source import Span
from robolang.spatial.types import FloatArray


@dataclass(frozen=True)
class RunOptions:
    """How a run goes: control tick, runaway limits, operator answers, tracing."""

    tick_hz: float = 240.0
    max_sim_time: float = 3600.0
    max_statements: int = 2_000_000
    max_depth: int = 200
    answers: tuple[str, ...] = ()
    read_line: Callable[[str], str] | None = None
    trace: bool = False
    #: called about once per simulated second with (sim time, the statement being run)
    progress: Callable[[float, Span], None] | None = None
    #: pace the simulation: simulated seconds per wall-clock second (0: as fast as it goes).
    #: The REPL runs at 1, so that Ctrl-C can stop a motion half-way and a GUI shows it live.
    pace: float = 0.0
    #: AML GUIDE(joints): the operator jogs (arm, 1-based joints; () = all) and confirms
    guide: Callable[[str, tuple[int, ...]], None] | None = None


@dataclass(frozen=True, slots=True)
class RunEvent:
    """Something the run reports: a PRINT, a PROMPT, a monitor trip, a trace line, the end."""

    t_s: float
    file: str
    line: int
    kind: str  # "print" | "prompt" | "monitor" | "trace" | "abort" | "error" | "warning" | "stop"
    #            | "slip" | "moving" (the last two from the physics)
    text: str


@dataclass
class RunResult:
    """What happened: status, message, exit code, clock, and where everything ended up."""

    status: str  # "ok" | "aborted" | "error"
    message: str
    exit_code: int
    sim_time: float
    statements: int
    events: list[RunEvent]
    diagnostics: list[Diagnostic]
    arms: dict[str, dict[str, Any]] = field(default_factory=dict)
    objects: dict[str, FloatArray] = field(default_factory=dict)


@dataclass(frozen=True)
class StepResult:
    """What one REPL input did: status as for a run, and the events it produced."""

    status: str  # "ok" | "aborted" | "error" | "interrupted"
    message: str
    exit_code: int
    diagnostics: tuple[Diagnostic, ...]
    events: tuple[RunEvent, ...]
