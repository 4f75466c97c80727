"""The small protocol between the executor and a simulated (or real) workcell. SI throughout."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Protocol

from robolang.spatial.types import FloatArray


@dataclass(frozen=True)
class ArmContact:
    """An arm's link touching the cell.

    The link (``barm.link3``, ``barm.finger_left``), the other body, the normal force (N), the
    link's speed (m/s), how fast it moves into the other body (m/s; 0 when it moves away), and
    whether the link is part of the hand.
    """

    link: str
    other: str
    force: float
    speed: float
    approach: float
    hand: bool


@dataclass(frozen=True)
class PhysicsEvent:
    """Something the physics did that the run reports.

    ``kind`` (``slip``, ``moving``, ``penetration``, ``overload``), a sentence, and the run-time
    error code when it ends the run.
    """

    kind: str
    text: str
    code: str | None = None


class Backend(Protocol):
    """Everything the executor may ask of a workcell.

    Arms are named as in the cell (``barm``). The executor commands joint set-points and
    gripper targets, calls :meth:`step` once per control tick, and reads the state back.
    ``exact`` is True when the backend tracks commands exactly (no dynamics): the executor
    may then skip ticks on which nothing is watched.
    """

    exact: bool
    #: The stiffness (N/m) a contact under force control can be expected to have: the force
    #: loop's gain in contact is set for it (robolang.runtime.executor.compliance).
    contact_stiffness: float

    def joint_positions(self, arm: str) -> FloatArray:
        """The arm's measured joint values, shape (n,)."""
        ...

    def command(self, arm: str, q: FloatArray) -> None:
        """Joint set-point for the next step."""
        ...

    def command_gripper(self, arm: str, opening: float) -> None:
        """Move the fingers towards ``opening`` (m); they stop on contact."""
        ...

    def gripper(self, arm: str) -> tuple[float, bool]:
        """The finger opening (m) and whether the fingers are still moving."""
        ...

    def finger_positions(self, arm: str) -> tuple[float, float]:
        """Each finger's distance (m) from the hand's centre line: left (the hand's +y), right."""
        ...

    def step(self, dt: float) -> None:
        """Advance the world by ``dt`` seconds."""
        ...

    def wrench(self, arm: str) -> FloatArray:
        """Wrist force/torque (6,): what the environment exerts on the hand, tared.

        Station frame; the torque is about the tool point (N, N·m).
        """
        ...

    def pinch(self, arm: str) -> tuple[float, float]:
        """Left and right finger pinch forces (N)."""
        ...

    def peak_wrench(self, arm: str) -> tuple[float, float]:
        """The largest force (N) and torque (N·m) magnitude the wrist has read so far.

        Read after every control tick the backend advanced (an exact backend that jumps over
        unwatched ticks reads at the ticks it lands on).
        """
        ...

    def attach(self, arm: str, name: str, relation: FloatArray) -> None:
        """The program affixed frame ``name`` to the arm at ``relation`` (tool ← frame)."""
        ...

    def detach(self, name: str) -> None:
        """The program unfixed frame ``name``."""
        ...

    def arm_contacts(self) -> list[ArmContact]:
        """Contacts of the arms' links, palms and fingers with the cell after the last step."""
        ...

    def events(self) -> list[PhysicsEvent]:
        """What the physics reported since the last call."""
        ...

    def object_poses(self) -> Mapping[str, FloatArray]:
        """Poses (station ← object, 4x4) of the cell's bodies."""
        ...

    def close(self) -> None:
        """Release every resource (idempotent)."""
        ...
