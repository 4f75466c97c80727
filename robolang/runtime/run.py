"""Run a checked program on a backend: build the backend and the recorders, execute, close all."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

from robolang.backends.kinematic import KinematicBackend
from robolang.backends.protocol import Backend
from robolang.diagnostics import Diagnostic
from robolang.ir import nodes as ir
from robolang.recording.protocol import Recorder
from robolang.runtime.executor import Executor, RunEvent, RunOptions, RunResult
from robolang.source import SourceFile
from robolang.workcell.cell import Cell

BACKENDS = ("bullet", "kinematic")


def execute(
    program: ir.Program,
    cell: Cell,
    backend: str = "kinematic",
    options: RunOptions | None = None,
    on_event: Callable[[RunEvent], None] | None = None,
    sources: dict[str, SourceFile] | None = None,
    gui: bool = False,
    save: Path | None = None,
    snapshot: Path | None = None,
    video: Path | None = None,
    fps: float = 10.0,
    trajectory: Path | None = None,
    camera: tuple[float, float, float] | None = None,
    check_diagnostics: tuple[Diagnostic, ...] = (),
) -> RunResult:
    """Run a checked program in ``cell`` on the named backend; the backend is always closed.

    ``save`` writes a rerun recording of the run there (with ``check_diagnostics``, the check's
    warnings); ``snapshot`` a PNG of the final scene and ``video`` a GIF of the run at ``fps``
    (both need the PyBullet backend; ``camera`` is yaw, pitch in degrees and distance in m,
    aimed at the cell's centre); ``trajectory`` the joint log. All are written however the run
    ends.
    """
    if (snapshot is not None or video is not None) and backend != "bullet":
        raise ValueError("pictures (snapshot, video) need the PyBullet backend")
    world = make_backend(cell, backend, gui)
    rate = getattr(world, "physics_hz", None)
    tick = (options or RunOptions()).tick_hz
    if rate is not None and not float(rate / tick).is_integer():
        world.close()
        raise ValueError(f"a control tick of {tick:g} Hz is not a whole number of the "
                         f"backend's {rate} Hz physics steps")
    parts: list[Recorder] = []
    view: Any = None
    try:
        if camera is not None and (video is not None or snapshot is not None):
            default = world.default_camera()  # type: ignore[attr-defined]
            view = replace(default, yaw=camera[0], pitch=camera[1], distance=camera[2])
        name = Path(program.files[0]).stem if program.files else "program"
        parts = _recorders(world, cell, name, save, video, fps, view, trajectory)
        recorder = _combined(parts, check_diagnostics)
        return Executor(program, world, cell, options, on_event, dict(sources or {}), recorder).run()
    finally:
        _finish(world, parts, snapshot, view)


def _recorders(world: Backend, cell: Cell, name: str, save: Path | None, video: Path | None, fps: float,
               view: Any, trajectory: Path | None) -> list[Recorder]:
    """The recorders a run writes to: rerun, video, joint log (each only if asked for)."""
    parts: list[Recorder] = []
    if save is not None:
        from robolang.recording.rerun_recorder import RerunRecorder

        parts.append(RerunRecorder(save, cell, name))
    if video is not None:
        from robolang.recording.pictures import VideoRecorder

        parts.append(VideoRecorder(world, video, fps, camera=view))  # type: ignore[arg-type]
    if trajectory is not None:
        from robolang.recording.trajectory_csv import CsvRecorder

        parts.append(CsvRecorder(trajectory, cell))
    return parts


def _combined(parts: list[Recorder], check_diagnostics: tuple[Diagnostic, ...]) -> Recorder | None:
    """One recorder for ``parts`` (None for none), told the check's warnings first."""
    if not parts:
        return None
    from robolang.recording.pictures import Recorders

    recorder = parts[0] if len(parts) == 1 else Recorders(*parts)
    for d in check_diagnostics:
        recorder.event(RunEvent(0.0, d.span.file, d.span.line, d.severity.value, f"{d.code}: {d.message}"))
    return recorder


def _finish(world: Backend, parts: list[Recorder], snapshot: Path | None, view: Any) -> None:
    """The snapshot, then every recorder closed (even if another fails), then the backend."""
    try:
        if snapshot is not None:
            from robolang.recording.pictures import save_png

            save_png(snapshot, world.render(640, 480, view))  # type: ignore[attr-defined]
    finally:
        try:
            if parts:
                from robolang.recording.pictures import Recorders

                Recorders(*parts).close()
        finally:
            world.close()


def make_backend(cell: Cell, backend: str, gui: bool = False) -> Backend:
    """A backend instance for ``cell`` by name."""
    if backend == "kinematic":
        return KinematicBackend(cell)
    if backend == "bullet":
        from robolang.backends.bullet import BulletBackend

        return BulletBackend(cell, gui=gui)
    raise ValueError(f"unknown backend {backend!r} (available: {', '.join(BACKENDS)})")
