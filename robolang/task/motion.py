"""Motion planning for synthesis: collision checks in PyBullet, free paths with OMPL.

A :class:`Probe` is a second, never-stepped PyBullet world of the cell: the planner puts the
arm at a configuration and the objects where the plan has them (the held one in the hand) and
asks PyBullet for contacts closer than a margin. Free motion is first tried as the straight
joint path (checked every degree); when that collides, OMPL's RRT-Connect searches the joint
space with the same check, and OMPL's simplifier shortens the path (shortcutting and
smoothing). The result is a list of via configurations.

The plan depends only on its inputs and :data:`SEED`: OMPL's seed is set afresh before every
plan, and RRT-Connect and the simplifier stop on a count of collision checks
(:data:`CHECK_BUDGET`), never on the clock, so a slow or busy machine plans the same path.
"""

from __future__ import annotations

import gc
import itertools
import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from robolang.backends.bullet import BulletBackend
from robolang.backends.quiet import quiet_stdout
from robolang.kinematics.robot import Robot

with quiet_stdout():
    import pybullet as p
from robolang.spatial.types import FloatArray
from robolang.workcell.cell import Cell

#: Clearance the planner keeps between the arm (and what it holds) and everything else (m).
MARGIN = 0.01
#: Joint-space resolution of the collision checks along a path (rad).
STEP = math.radians(1.0)
#: OMPL's random seed, set afresh before every plan (see _rrt_connect).
SEED = 20261214
#: What one RRT-Connect attempt (and, separately, the simplification of its path) may spend:
#: collision checks, a count — never a time, so that the plan cannot depend on the machine.
CHECK_BUDGET = 10000
#: RRT-Connect attempts, each with its own budget, before the motion is declared impossible.
ATTEMPTS = 3


class PlanningError(Exception):
    """No collision-free path was found (the message says between what and why)."""


@dataclass(frozen=True)
class Path:
    """A planned free motion: configurations from start to goal, how it was found, the time taken."""

    waypoints: tuple[FloatArray, ...]
    method: str  # "straight" | "RRT-Connect"
    seconds: float


class Probe:
    """A PyBullet copy of the cell for collision queries (see the module doc); close it after."""

    def __init__(self, cell: Cell, arm: str) -> None:
        self.backend = BulletBackend(cell)
        self.arm = self.backend.arms[arm]
        self.c = self.backend.client
        self.held: tuple[int, FloatArray] | None = None  # (body uid, tool ← object)
        self.ignore: set[int] = set()
        self._opening = math.nan  # the fingers' opening last set (nan: not yet)

    def close(self) -> None:
        """Disconnect."""
        self.backend.close()

    def place_objects(self, poses: Mapping[str, FloatArray]) -> None:
        """Put the movable objects at ``poses`` (solid frames)."""
        for name, pose in poses.items():
            if name in self.backend.dynamic:
                self.backend.place_body(name, pose)

    def hold(self, name: str | None, tool_to_obj: FloatArray | None = None) -> None:
        """Carry object ``name`` (at ``tool_to_obj`` from the tool) in the checks, or nothing."""
        if name is None:
            self.held = None
            return
        assert tool_to_obj is not None
        self.held = (self.backend.dynamic[name], tool_to_obj)

    def _set(self, q: FloatArray, opening: float) -> None:
        p.resetJointStatesMultiDof(self.arm.uid, self.arm.joints, [[float(v)] for v in q],
                                   physicsClientId=self.c)  # one call: most of a check's cost was here
        if opening != self._opening:  # a plan keeps the hand's opening: set it when it changes
            half = [[opening / 2]] * len(self.arm.fingers)
            p.resetJointStatesMultiDof(self.arm.uid, self.arm.fingers, half, physicsClientId=self.c)
            self._opening = opening
        if self.held is not None:
            uid, rel = self.held
            self.backend.place_body(self.backend.names[uid], self.arm.robot.fk(q) @ rel)

    def collides(self, q: FloatArray, opening: float, ignore: str | None = None,
                 margin: float = MARGIN) -> str | None:
        """What the arm (or the held object) would touch at ``q``, or None when it is clear.

        ``ignore`` names an object left out (the one about to be grasped); ``margin`` is the
        clearance asked for (m).
        """
        self._set(q, opening)
        held = self.held[0] if self.held is not None else None
        for uid, name in self.backend.names.items():
            if uid == self.arm.uid or uid == held or name == ignore:
                continue
            if p.getClosestPoints(self.arm.uid, uid, margin, physicsClientId=self.c):
                return f"the arm would touch {name}"
            if held is not None and p.getClosestPoints(held, uid, margin / 2, physicsClientId=self.c):
                return f"the held {self.backend.names[held]} would touch {name}"
        return None

    def segment_clear(self, a: FloatArray, b: FloatArray, opening: float) -> str | None:
        """The first collision along the straight joint path a → b, or None."""
        n = max(1, math.ceil(float(np.max(np.abs(b - a))) / STEP))
        for k in range(n + 1):
            why = self.collides(a + (b - a) * (k / n), opening)
            if why is not None:
                return why
        return None


def free_path(probe: Probe, start: FloatArray, goal: FloatArray, opening: float,
              budget: int | None = None) -> Path:
    """A collision-free joint path start → goal (see the module doc); PlanningError if none.

    ``budget`` (default :data:`CHECK_BUDGET`) bounds each RRT-Connect attempt by collision
    checks, never by time: the path depends only on the inputs and :data:`SEED`, not on how
    fast or busy the machine is.
    """
    t0 = time.perf_counter()  # reported in Path.seconds only: no decision reads the clock
    for q, what in ((start, "start"), (goal, "goal")):
        why = probe.collides(q, opening)
        if why is not None:
            raise PlanningError(f"the {what} of the free motion is not clear: {why}")
    if probe.segment_clear(start, goal, opening) is None:
        return Path((start, goal), "straight", time.perf_counter() - t0)
    waypoints = _rrt_connect(probe, start, goal, opening, CHECK_BUDGET if budget is None else budget)
    return Path(tuple(waypoints), "RRT-Connect", time.perf_counter() - t0)


class _Budget:
    """A deterministic termination condition: true once ``limit`` collision checks were made."""

    def __init__(self, limit: int) -> None:
        self.limit = limit
        self.checks = 0

    def spent(self) -> bool:
        return self.checks >= self.limit


def _rrt_connect(probe: Probe, start: FloatArray, goal: FloatArray, opening: float,
                 budget: int) -> list[FloatArray]:
    from ompl import base as ob, geometric as og, util as ou

    ou.setLogLevel(ou.LogLevel.LOG_NONE)
    # Every call starts OMPL's seed sequence afresh, before anything below makes a sampler or the
    # simplifier (each takes the next seed of that sequence when it is made): the same problem
    # gets the same path whatever was planned before in this process. (OMPL logs that a seed
    # set after the first random number breaks determinism across a process's plans — which is
    # what re-seeding each plan restores; the log is off.)
    ou.RNG.setSeed(SEED)
    n = probe.arm.robot.dof
    space, bounds = _joint_space(probe.arm.robot)
    setup = og.SimpleSetup(space)
    count = _Budget(budget)

    def valid(state: object) -> bool:
        count.checks += 1
        q = np.array([state[i] for i in range(n)])  # type: ignore[index]
        return probe.collides(q, opening) is None

    setup.setStateValidityChecker(valid)
    info = setup.getSpaceInformation()
    info.setStateValidityCheckingResolution(STEP / (space.getMaximumExtent() or 1.0))
    a, b = space.allocState(), space.allocState()
    for i in range(n):
        a[i], b[i] = float(start[i]), float(goal[i])
    setup.setStartAndGoalStates(a, b)
    setup.setPlanner(og.RRTConnect(info))
    why = "no path"
    try:
        setup.setup()
        info.setStateValidityCheckingResolution(STEP / 2 / (space.getMaximumExtent() or 1.0))
        for _attempt in range(ATTEMPTS):  # RRT-Connect is randomised: a path that fails our check is retried
            setup.clear()
            count.checks = 0
            solved = setup.solve(ob.PlannerTerminationCondition(count.spent))
            if not solved or not setup.haveExactSolutionPath():
                why = (f"no collision-free path found (RRT-Connect, {ATTEMPTS} attempts of {budget} "
                       f"collision check{'' if budget == 1 else 's'} each)")
                continue
            raw = _states(setup.getSolutionPath(), n)
            count.checks = 0  # the simplifier has a budget of its own, as large
            setup.simplifySolution(ob.PlannerTerminationCondition(count.spent))
            for candidate in (_states(setup.getSolutionPath(), n), raw):
                # OMPL checks motions at its own resolution; ours is the one the run needs
                blocked = next((w for u, v in itertools.pairwise(candidate)
                                if (w := probe.segment_clear(u, v, opening)) is not None), None)
                if blocked is None:
                    return candidate
                why = f"the planned path is not clear: {blocked}"
    finally:
        del setup, space, bounds, a, b, info
        gc.collect()  # OMPL's bindings complain at exit about objects still alive
    raise PlanningError(why)


def _joint_space(robot: Robot) -> tuple[Any, Any]:
    """OMPL's space of the arm's joint values, bounded by its limits (and the bounds object)."""
    from ompl import base as ob

    space = ob.RealVectorStateSpace(robot.dof)
    bounds = ob.RealVectorBounds(robot.dof)
    for i, j in enumerate(robot.joints):
        bounds.setLow(i, float(j.lower))
        bounds.setHigh(i, float(j.upper))
    space.setBounds(bounds)
    return space, bounds


def _states(path: object, n: int) -> list[FloatArray]:
    count = path.getStateCount()  # type: ignore[attr-defined]
    return [np.array([path.getState(k)[i] for i in range(n)]) for k in range(count)]  # type: ignore[attr-defined]


def densify(waypoints: Sequence[FloatArray], step: float = math.radians(10.0)) -> list[FloatArray]:
    """Intermediate configurations every ``step`` along a path (for MOVE … VIA …)."""
    out = [waypoints[0]]
    for a, b in itertools.pairwise(waypoints):
        n = max(1, math.ceil(float(np.max(np.abs(b - a))) / step))
        out += [a + (b - a) * (k / n) for k in range(1, n + 1)]
    return out
