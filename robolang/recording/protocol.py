"""What the executor tells a recording (the Recorder protocol) and what it hands over (samples)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Protocol

from robolang.spatial.types import FloatArray

#: Samples per simulated second a recording gets (the control tick is decimated to it).
SAMPLE_RATE = 60.0


class Event(Protocol):
    """A run event as the executor reports it (``RunEvent``)."""

    @property
    def t_s(self) -> float:
        """Simulated time, s."""
        ...

    @property
    def file(self) -> str:
        """Source file."""
        ...

    @property
    def line(self) -> int:
        """Source line."""
        ...

    @property
    def kind(self) -> str:
        """trace, print, prompt, monitor, abort or error."""
        ...

    @property
    def text(self) -> str:
        """What happened."""
        ...


class Recorder(Protocol):
    """What the executor tells a recording: samples of the cell's state, events, the end."""

    def sample(self, t: float, step: int, arms: Mapping[str, ArmSample],
               objects: Mapping[str, FloatArray]) -> None:
        """The state at simulated time ``t`` (control tick ``step``)."""
        ...

    def event(self, event: Event) -> None:
        """A statement, PRINT, monitor trip, ABORT or error."""
        ...

    def monitors(self, t: float, values: Mapping[str, tuple[float, ...]]) -> None:
        """Watched values at time ``t``: name → (value, threshold) or (value, low, high)."""
        ...

    def close(self) -> None:
        """Write everything buffered and close the file (idempotent)."""
        ...


class ArmSample:
    """One arm's state in a sample (SI)."""

    __slots__ = ("commanded", "gripper", "joints", "wrench")

    def __init__(self, joints: FloatArray, commanded: FloatArray, wrench: FloatArray, gripper: float) -> None:
        self.joints = joints
        self.commanded = commanded
        self.wrench = wrench
        self.gripper = gripper


class NullRecorder:
    """Records nothing (the default)."""

    def sample(self, t: float, step: int, arms: Mapping[str, ArmSample],
               objects: Mapping[str, FloatArray]) -> None:
        """Nothing."""

    def event(self, event: Event) -> None:
        """Nothing."""

    def monitors(self, t: float, values: Mapping[str, tuple[float, ...]]) -> None:
        """Nothing."""

    def close(self) -> None:
        """Nothing."""
