"""Pictures of a run without a display: a final snapshot (PNG) and a video (GIF) of the PyBullet scene.

Rendering uses PyBullet's TinyRenderer (software, headless); images are written with Pillow
(a dependency of rerun-sdk, declared in robolang's own dependencies).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from robolang.recording.protocol import ArmSample, Event
from robolang.spatial.types import FloatArray


class Renders(Protocol):
    """A backend that can draw its scene."""

    def render(self, width: int, height: int, camera: Any = None) -> np.ndarray:
        """RGB image (h, w, 3)."""
        ...


def save_png(path: Path, image: np.ndarray) -> None:
    """Write an RGB array as a PNG."""
    from PIL import Image

    Image.fromarray(image).save(path, format="PNG")


class VideoRecorder:
    """A recorder (see :mod:`robolang.recording.protocol`) that renders frames at ``fps`` of sim time."""

    def __init__(self, backend: Renders, path: Path, fps: float = 10.0, size: tuple[int, int] = (480, 360),
                 camera: Any = None) -> None:
        self.backend = backend
        self.path = path
        self.period = 1.0 / fps
        self.size = size
        self.camera = camera
        self.frames: list[np.ndarray] = []
        self._next = 0.0
        self._closed = False

    def sample(self, t: float, step: int, arms: Mapping[str, ArmSample],
               objects: Mapping[str, FloatArray]) -> None:
        """Render a frame when one is due."""
        if t + 1e-9 >= self._next:
            self.frames.append(self.backend.render(self.size[0], self.size[1], self.camera))
            self._next += self.period

    def event(self, event: Event) -> None:
        """Frames only."""

    def monitors(self, t: float, values: Mapping[str, tuple[float, ...]]) -> None:
        """Frames only."""

    def close(self) -> None:
        """Write the GIF (one frame per period; the last frame held a second)."""
        if self._closed or not self.frames:
            self._closed = True
            return
        self._closed = True
        from PIL import Image

        images = [Image.fromarray(f).convert("P", palette=Image.Palette.ADAPTIVE, colors=128)
                  for f in self.frames]
        durations = [round(self.period * 1000)] * len(images)
        durations[-1] = 1000
        images[0].save(self.path, save_all=True, append_images=images[1:], duration=durations, loop=0,
                       optimize=False)


class Recorders:
    """Several recorders as one."""

    def __init__(self, *recorders: Any) -> None:
        self.recorders = [r for r in recorders if r is not None]

    def sample(self, t: float, step: int, arms: Mapping[str, ArmSample],
               objects: Mapping[str, FloatArray]) -> None:
        """To each."""
        for r in self.recorders:
            r.sample(t, step, arms, objects)

    def event(self, event: Event) -> None:
        """To each."""
        for r in self.recorders:
            r.event(event)

    def monitors(self, t: float, values: Mapping[str, tuple[float, ...]]) -> None:
        """To each."""
        for r in self.recorders:
            r.monitors(t, values)

    def close(self) -> None:
        """Close each (all of them, even if one fails)."""
        errors = []
        for r in self.recorders:
            try:
                r.close()
            except Exception as exc:
                errors.append(exc)
        if errors:
            raise errors[0]
