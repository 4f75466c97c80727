"""The kinematic backend: exact tracking, no physics, a scripted force from the cell's surfaces.

Joint set-points are reached exactly at the next step; the fingers move at the cell's finger
speed to the commanded opening (nothing stops them: there are no bodies to grasp); the wrist
sensor reports what the cell's ``[[surface]]`` planes would push on the tool point and on
every frame the program has affixed to the arm (the payload's tip): ``k · depth`` upwards for
each point below a surface, with the torque about the tool point. It is what golden tests and
``--backend kinematic`` use; the PyBullet backend replaces the scripted force with contacts.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from robolang.backends.protocol import ArmContact, PhysicsEvent
from robolang.spatial.types import FloatArray
from robolang.workcell.cell import Cell


class KinematicBackend:
    """A :class:`~robolang.backends.protocol.Backend` without dynamics (see the module doc)."""

    exact = True

    def __init__(self, cell: Cell) -> None:
        self.cell = cell
        # the stiffest scripted surface (the force a tool feels grows linearly with its depth)
        self.contact_stiffness = max((s.stiffness for s in cell.surfaces), default=2.0e4)
        self._q = {
            name: np.array(a.robot.posture(a.start), dtype=np.float64) for name, a in cell.arms.items()
        }
        self._grip = {name: a.hand_range[1] for name, a in cell.arms.items()}
        self._grip_target = dict(self._grip)
        self._attached: dict[str, tuple[str, FloatArray]] = {}
        self._wrench = {name: np.zeros(6) for name in cell.arms}
        self._q_next: dict[str, FloatArray] = {}
        self._stale: set[str] = set()  # arms whose wrench must be recomputed (lazily)
        self._peak = {name: (0.0, 0.0) for name in cell.arms}
        self.time = 0.0

    def joint_positions(self, arm: str) -> FloatArray:
        """The arm's joints (exactly the last command)."""
        return self._q[arm].copy()

    def command(self, arm: str, q: FloatArray) -> None:
        """Set-point, reached at the next step."""
        self._q_next[arm] = np.array(q, dtype=np.float64)

    def command_gripper(self, arm: str, opening: float) -> None:
        """Fingers move towards ``opening`` (clamped to the hand's range)."""
        lo, hi = self.cell.arms[arm].hand_range
        self._grip_target[arm] = min(max(opening, lo), hi)

    def gripper(self, arm: str) -> tuple[float, bool]:
        """Opening and whether the fingers are moving."""
        return self._grip[arm], abs(self._grip[arm] - self._grip_target[arm]) > 1e-12

    def finger_positions(self, arm: str) -> tuple[float, float]:
        """The fingers open symmetrically."""
        return self._grip[arm] / 2, self._grip[arm] / 2

    def step(self, dt: float) -> None:
        """Apply the set-points, move the fingers, recompute the scripted wrench."""
        for arm, q in self._q_next.items():
            self._q[arm] = q
        self._q_next.clear()
        for arm, spec in self.cell.arms.items():
            now, goal = self._grip[arm], self._grip_target[arm]
            travel = spec.finger_speed * dt
            self._grip[arm] = goal if abs(goal - now) <= travel else now + travel * np.sign(goal - now)
        self.time += dt
        self._stale = set(self.cell.arms) if self.cell.surfaces else set()
        for arm in list(self._stale):  # (only a cell with surfaces scripts a wrench)
            w = self.wrench(arm)
            f, t = float(np.linalg.norm(w[:3])), float(np.linalg.norm(w[3:]))
            peak = self._peak[arm]
            self._peak[arm] = (max(peak[0], f), max(peak[1], t))

    def _scripted_wrench(self, arm: str) -> FloatArray:
        tool = self.cell.arms[arm].robot.fk(self._q[arm])
        points = [tool[:3, 3]]
        points += [(tool @ rel)[:3, 3] for a, rel in self._attached.values() if a == arm]
        force = np.zeros(3)
        torque = np.zeros(3)
        for p in points:
            for s in self.cell.surfaces:
                depth = s.height - float(p[2])
                if depth > 0 and s.contains(float(p[0]), float(p[1])):
                    f = np.array([0.0, 0.0, s.stiffness * depth])
                    force += f
                    torque += np.cross(p - tool[:3, 3], f)
        return np.concatenate([force, torque])

    def wrench(self, arm: str) -> FloatArray:
        """The scripted wrench after the last step (computed when first asked for)."""
        if arm in self._stale:
            self._wrench[arm] = self._scripted_wrench(arm)
            self._stale.discard(arm)
        return self._wrench[arm].copy()

    def peak_wrench(self, arm: str) -> tuple[float, float]:
        """The largest scripted force and torque magnitude after a step."""
        return self._peak[arm]

    def pinch(self, arm: str) -> tuple[float, float]:
        """No bodies, no pinch."""
        return 0.0, 0.0

    def attach(self, arm: str, name: str, relation: FloatArray) -> None:
        """Remember the affixed frame as a contact point of the payload."""
        self._attached[name] = (arm, np.array(relation, dtype=np.float64))
        self._stale.add(arm)

    def detach(self, name: str) -> None:
        """Forget an affixed frame."""
        held = self._attached.pop(name, None)
        if held is not None:
            self._stale.add(held[0])

    def arm_contacts(self) -> list[ArmContact]:
        """Without bodies nothing collides."""
        return []

    def events(self) -> list[PhysicsEvent]:
        """No physics, no events."""
        return []

    def object_poses(self) -> Mapping[str, FloatArray]:
        """The kinematic cell has no bodies."""
        return {}

    def close(self) -> None:
        """Nothing to release."""
